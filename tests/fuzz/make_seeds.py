#!/usr/bin/env python3
"""Writes the seed corpora and dictionaries of the libFuzzer harnesses.

Usage: make_seeds.py OUT_DIR [--data SHARED_DATA_DIR]

OUT_DIR/<harness>/ gets small valid (and a few nearly valid) inputs of each
format, and OUT_DIR/<harness>.dict the format's keywords, so that the fuzzer
starts from files the readers accept and mutates them into every kind of
damage. Nothing here is committed as binary: every seed is built by this
script. With --data, headers and list excerpts of the real files in
../shared/data (PCD field layouts, TUM depth and ground-truth lines) are
taken as well, kept short; the real files themselves are never copied.
"""

import argparse
import math
import os
import random
import struct
import zlib

SEP = b"\x1e"  # part separator of the multi-file harnesses (fuzz_support.h)


def write(out, name, data):
    os.makedirs(out, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)


def write_dict(path, words):
    with open(path, "w") as f:
        for w in words:
            esc = "".join(c if 32 <= ord(c) < 127 and c not in '"\\' else "\\x%02x" % ord(c)
                          for c in w)
            f.write('"%s"\n' % esc)


# A unit cube: 8 vertices, 6 quads, 12 triangles (outward).
CUBE_V = [(float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)) for i in range(8)]
CUBE_Q = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
CUBE_T = [t for q in CUBE_Q for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]


# ---- PLY --------------------------------------------------------------------------------

def ply_seeds(out):
    head = "ply\nformat ascii 1.0\ncomment made by make_seeds.py\nelement vertex 8\n" \
           "property float x\nproperty float y\nproperty float z\nelement face 6\n" \
           "property list uchar int vertex_indices\nend_header\n"
    body = "".join("%g %g %g\n" % v for v in CUBE_V) + \
        "".join("4 %d %d %d %d\n" % q for q in CUBE_Q)
    write(out, "ascii_quads.ply", head + body)

    def binary(fmt, endian, extra_props=True):
        props = ["float x", "float y", "float z"]
        if extra_props:
            props += ["float nx", "float ny", "float nz", "uchar red", "uchar green",
                      "uchar blue", "float quality", "double confidence"]
        h = "ply\nformat %s 1.0\nobj_info cube\nelement vertex 8\n" % fmt
        h += "".join("property %s\n" % p for p in props)
        h += "element face 12\nproperty list uchar int vertex_indices\n"
        h += "element edge 0\nproperty int vertex1\nproperty int vertex2\nend_header\n"
        b = bytearray(h.encode())
        for i, v in enumerate(CUBE_V):
            b += struct.pack(endian + "3f", *v)
            if extra_props:
                b += struct.pack(endian + "3f3Bfd", 0.0, 0.0, 1.0, 255, i * 30, 7, 0.5, 1.0)
        for t in CUBE_T:
            b += struct.pack(endian + "B3i", 3, *t)
        return bytes(b)

    write(out, "binary_le.ply", binary("binary_little_endian", "<"))
    write(out, "binary_be.ply", binary("binary_big_endian", ">"))
    write(out, "binary_le_plain.ply", binary("binary_little_endian", "<", False))

    # One tristrips element with -1 restarts, as Cyberware scans (igea.ply) store it.
    strip = [0, 1, 2, 3, -1, 4, 5, 6, 7, -1, 0, 4, 2, 6]
    h = "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\n" \
        "property float y\nproperty float z\nelement tristrips 1\n" \
        "property list int int vertex_indices\nend_header\n"
    b = bytearray(h.encode())
    for v in CUBE_V:
        b += struct.pack("<3f", *v)
    b += struct.pack("<i", len(strip)) + struct.pack("<%di" % len(strip), *strip)
    write(out, "tristrips.ply", bytes(b))

    # Vertices only (a point cloud), ushort and float colours, uint indices.
    h = "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n" \
        "property double z\nproperty ushort red\nproperty ushort green\nproperty ushort blue\n" \
        "end_header\n0 0 0 65535 0 0\n1 0 0 0 65535 0\n0 1 0 0 0 65535\n"
    write(out, "cloud.ply", h)
    h = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n" \
        "property float z\nproperty float diffuse_red\nproperty float diffuse_green\n" \
        "property float diffuse_blue\nelement face 1\nproperty list uint8 uint32 vertex_index\n" \
        "end_header\n0 0 0 1 0 0\n1 0 0 0 1 0\n0 1 0 0 0 1\n3 0 1 2\n"
    write(out, "float_colours.ply", h)


PLY_DICT = ["ply", "format", "ascii", "binary_little_endian", "binary_big_endian", "1.0",
            "comment", "obj_info", "element", "vertex", "face", "tristrips", "edge",
            "property", "list", "char", "uchar", "short", "ushort", "int", "uint", "float",
            "double", "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32",
            "float64", "vertex_indices", "vertex_index", "x", "y", "z", "nx", "ny", "nz",
            "red", "green", "blue", "quality", "end_header", "\n", "-1", "nan", "inf",
            "1e308", "-2147483649", "4294967295", "\xff\xff\xff\xff", "\x00\x00\x00\x00"]


# ---- OBJ --------------------------------------------------------------------------------

def obj_seeds(out):
    v = "".join("v %g %g %g\n" % p for p in CUBE_V)
    write(out, "quads.obj", "# cube\nmtllib cube.mtl\no cube\n" + v +
          "usemtl skin\ns 1\n" + "".join("f %d %d %d %d\n" % tuple(i + 1 for i in q)
                                         for q in CUBE_Q))
    vt = "vt 0 0\nvt 1 0\nvt 1 1\n"
    vn = "vn 0 0 1\n"
    write(out, "corners.obj", v + vt + vn +
          "".join("f %d/1/1 %d/2/1 %d/3/1\n" % tuple(i + 1 for i in t) for t in CUBE_T[:6]) +
          "".join("f %d//1 %d//1 %d//1\n" % tuple(i + 1 for i in t) for t in CUBE_T[6:]))
    write(out, "negative.obj", v + "".join("f %d %d %d\n" % tuple(i - 8 for i in t)
                                           for t in CUBE_T))
    write(out, "colours.obj", "".join("v %g %g %g 0.5 0.25 1\n" % p for p in CUBE_V) +
          "".join("f %d %d %d\n" % tuple(i + 1 for i in t) for t in CUBE_T) + "l 1 2\np 3\n")


OBJ_DICT = ["v ", "vt ", "vn ", "f ", "g ", "o ", "s ", "l ", "p ", "#", "mtllib",
            "usemtl", "/", "//", "-1", "0", "\r\n", "nan", "1e39", "-9223372036854775809"]


# ---- STL --------------------------------------------------------------------------------

def stl_seeds(out):
    facets = []
    for t in CUBE_T:
        facets.append("facet normal 0 0 0\n outer loop\n" +
                      "".join("  vertex %g %g %g\n" % CUBE_V[i] for i in t) +
                      " endloop\nendfacet\n")
    write(out, "ascii.stl", "solid cube\n" + "".join(facets) + "endsolid cube\n")
    write(out, "two_solids.stl", "solid a\n" + "".join(facets[:6]) + "endsolid a\nsolid b\n" +
          "".join(facets[6:]) + "endsolid b\n")

    def binary(header):
        b = bytearray(header.ljust(80, b"\0")[:80])
        b += struct.pack("<I", len(CUBE_T))
        for t in CUBE_T:
            b += struct.pack("<3f", 0, 0, 0)
            for i in t:
                b += struct.pack("<3f", *CUBE_V[i])
            b += b"\0\0"
        return bytes(b)

    write(out, "binary.stl", binary(b"binary cube"))
    write(out, "binary_solid_header.stl", binary(b"solid but binary"))


STL_DICT = ["solid", "endsolid", "facet", "normal", "outer", "loop", "vertex", "endloop",
            "endfacet", "\x0c\x00\x00\x00", "\xff\xff\xff\xff", "nan", "-0"]


# ---- OFF --------------------------------------------------------------------------------

def off_seeds(out):
    v = "".join("%g %g %g\n" % p for p in CUBE_V)
    f = "".join("4 %d %d %d %d\n" % q for q in CUBE_Q)
    write(out, "cube.off", "OFF\n# a comment\n8 6 0\n" + v + f)
    write(out, "inline_counts.off", "OFF 8 12 18\n" + v +
          "".join("3 %d %d %d 255 0 0\n" % t for t in CUBE_T))
    write(out, "coff.off", "COFF\n8 6 0\n" +
          "".join("%g %g %g 255 128 0 255\n" % p for p in CUBE_V) + f)
    write(out, "noff.off", "NOFF\n8 6 0\n" + "".join("%g %g %g 0 0 1\n" % p for p in CUBE_V) + f)
    write(out, "stcnoff.off", "STCNOFF\n8 6 0\n" +
          "".join("%g %g %g 0 0 1 0.5 0.5 0.5 1 0 0\n" % p for p in CUBE_V) + f)


OFF_DICT = ["OFF", "COFF", "NOFF", "CNOFF", "STOFF", "4OFF", "nOFF", "BINARY", "#", "3 ", "4 "]


# ---- PCD --------------------------------------------------------------------------------

def lzf_literal(data):
    """LZF with literal runs only (control byte n < 32: n + 1 literal bytes): valid LZF
    that PCL's decompressor accepts, with no compression to write."""
    out = bytearray()
    for i in range(0, len(data), 32):
        chunk = data[i:i + 32]
        out.append(len(chunk) - 1)
        out += chunk
    return bytes(out)


def pcd(fields, sizes, types, counts, width, height, data, values):
    """A PCD file; `values` gives one list per point with sum(counts) numbers."""
    n = width * height
    h = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
    h += "FIELDS %s\nSIZE %s\nTYPE %s\nCOUNT %s\n" % (
        " ".join(fields), " ".join(map(str, sizes)), " ".join(types), " ".join(map(str, counts)))
    h += "WIDTH %d\nHEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA %s\n" % (
        width, height, n, data)
    codes = {("F", 4): "f", ("F", 8): "d", ("U", 1): "B", ("U", 2): "H", ("U", 4): "I",
             ("I", 1): "b", ("I", 2): "h", ("I", 4): "i", ("U", 8): "Q", ("I", 8): "q"}
    per = [(codes[(t, s)], c) for t, s, c in zip(types, sizes, counts)]

    def cast(code, v):
        return v if code in "fd" else int(v) if not (isinstance(v, float) and math.isnan(v)) \
            else 0

    if data == "ascii":
        lines = []
        for p in values:
            k = 0
            toks = []
            for code, c in per:
                for _ in range(c):
                    v = cast(code, p[k])
                    toks.append(("%g" % v) if code in "fd" else str(v))
                    k += 1
            lines.append(" ".join(toks))
        return (h + "\n".join(lines) + "\n").encode()
    if data == "binary":
        b = bytearray(h.encode())
        for p in values:
            k = 0
            for code, c in per:
                for _ in range(c):
                    b += struct.pack("<" + code, cast(code, p[k]))
                    k += 1
        return bytes(b)
    # binary_compressed: the fields one after the other (structure of arrays), then LZF.
    soa = bytearray()
    k0 = 0
    for code, c in per:
        for p in values:
            for j in range(c):
                soa += struct.pack("<" + code, cast(code, p[k0 + j]))
        k0 += c
    comp = lzf_literal(bytes(soa))
    return h.encode() + struct.pack("<II", len(comp), len(soa)) + comp


def pcd_seeds(out, data_dir):
    rnd = random.Random(8)
    pts = [[rnd.uniform(-1, 1), rnd.uniform(-1, 1), rnd.uniform(0.5, 2)] for _ in range(6)]
    rgb = [struct.unpack("<f", struct.pack("<I", 0x00FF8040 + i))[0] for i in range(6)]
    xyz = (["x", "y", "z"], [4, 4, 4], ["F", "F", "F"], [1, 1, 1])
    for data in ("ascii", "binary", "binary_compressed"):
        write(out, "xyz_%s.pcd" % data, pcd(*xyz, 6, 1, data, pts))
    # rgb packed in a float, normals and curvature, as PCL's PointXYZRGBNormal.
    f = ["x", "y", "z", "rgb", "normal_x", "normal_y", "normal_z", "curvature"]
    vals = [p + [rgb[i], 0.0, 0.0, 1.0, 0.1] for i, p in enumerate(pts)]
    write(out, "xyzrgbnormal_binary.pcd",
          pcd(f, [4] * 8, ["F"] * 8, [1] * 8, 6, 1, "binary", vals))
    write(out, "xyzrgbnormal_compressed.pcd",
          pcd(f, [4] * 8, ["F"] * 8, [1] * 8, 3, 2, "binary_compressed", vals))
    # Organised, with NaN for missing depth, a double field, a uint rgba, a COUNT > 1.
    nan = float("nan")
    vals = [[nan, nan, nan, 0xFF00FF00, 1, 2, 3] if i % 3 == 0 else p + [0xFF102030, 1, 2, 3]
            for i, p in enumerate(pts)]
    write(out, "organised_rgba_ascii.pcd",
          pcd(["x", "y", "z", "rgba", "h"], [4, 4, 4, 4, 8], ["F", "F", "F", "U", "F"],
              [1, 1, 1, 1, 3], 3, 2, "ascii", vals))
    write(out, "double_xyz_binary.pcd",
          pcd(["x", "y", "z", "i"], [8, 8, 8, 2], ["F", "F", "F", "I"], [1, 1, 1, 1], 6, 1,
              "binary", [p + [7] for p in pts]))

    # The field layouts of the real PCL test captures, with a few generated points.
    if data_dir:
        folder = os.path.join(data_dir, "pointclouds", "pcl_test")
        for name in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
            if not name.endswith(".pcd"):
                continue
            head = {}
            with open(os.path.join(folder, name), "rb") as fh:
                for raw in fh.read(4096).split(b"\n"):
                    w = raw.decode("ascii", "replace").split()
                    if w and w[0] in ("FIELDS", "SIZE", "TYPE", "COUNT", "DATA"):
                        head[w[0]] = w[1:]
                    if w and w[0] == "DATA":
                        break
            if not all(k in head for k in ("FIELDS", "SIZE", "TYPE")):
                continue
            sizes = [int(s) for s in head["SIZE"]]
            counts = [int(c) for c in head.get("COUNT", ["1"] * len(sizes))]
            vals = [[rnd.uniform(0, 2) for _ in range(sum(counts))] for _ in range(4)]
            try:
                write(out, "real_layout_" + name, pcd(head["FIELDS"], sizes, head["TYPE"], counts,
                                                      2, 2, head["DATA"][0], vals))
            except (KeyError, struct.error):
                pass  # a layout this generator does not know; the others cover it


PCD_DICT = ["VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT",
            "POINTS", "DATA", "ascii", "binary", "binary_compressed", "rgb", "rgba",
            "normal_x", "normal_y", "normal_z", "x y z", "F", "U", "I", "0.7", ".PCD v0.7",
            "nan", "4294967295", "\xff\xff\xff\xff"]


# ---- session ------------------------------------------------------------------------------

def png16(width, height, pixels):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + \
            struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    raw = b"".join(b"\0" + b"".join(struct.pack(">H", pixels[y * width + x])
                                    for x in range(width)) for y in range(height))
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 16,
                                                             0, 0, 0, 0)) + \
        chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def manifest(width=4, height=3, complete=True, extra=""):
    return ('{\n  "format": "headscan-session",\n  "format_version": 1,\n'
            '  "device": "sim-kinect2",\n  "serial": "fuzz",\n'
            '  "intrinsics": {"width": %d, "height": %d, "fx": 3.5, "fy": 3.5,\n'
            '                 "cx": 1.5, "cy": 1.0, "min_depth_m": 0.5, "max_depth_m": 4.5},\n'
            '  "depth_units_per_metre": 1000.0,\n  "frame_rate_hz": 30.0,\n'
            '  "clock_offset_s": -0.0125,\n'
            '  "robot": {"ticks_per_rev": 663, "left_rpm": 13, "right_rpm": 16},\n'
            '  "sensor": {"imu_rate_hz": 100, "noise": [1e-3, 2.5e-2, null, true, "x"]},\n'
            '  "scene": {"subject": "procedural-bust", "seed": 1},\n'
            '  "stages": {"reconstruct": {"voxel_size_m": 0.002, "icp_weight": 0.8}}%s,\n'
            '  "complete": %s\n}\n') % (width, height, extra, "true" if complete else "false")


def manifest_seeds(out):
    write(out, "full.json", manifest())
    write(out, "kinect.json", manifest(512, 424, False))
    write(out, "minimal.json", '{"format_version": 1, "intrinsics": {"width": 1, "height": 1, '
          '"fx": 1, "fy": 1, "cx": 0, "cy": 0}, "depth_units_per_metre": 5000}')
    write(out, "unicode.json", manifest(extra=',\n  "note": "t\\u00eate \\ud83d\\ude00"'))
    write(out, "newer.json", manifest().replace('"format_version": 1', '"format_version": 2'))


MANIFEST_DICT = ['"format"', '"headscan-session"', '"format_version"', '"device"', '"serial"',
                 '"intrinsics"', '"width"', '"height"', '"fx"', '"fy"', '"cx"', '"cy"',
                 '"min_depth_m"', '"max_depth_m"', '"depth_units_per_metre"',
                 '"frame_rate_hz"', '"clock_offset_s"', '"robot"', '"sensor"', '"scene"',
                 '"stages"', '"complete"', "true", "false", "null", "1e400", "-1e400",
                 "18446744073709551615", "9223372036854775808", "-9223372036854775809",
                 "\\u0000", "\\ud800", "[", "]", "{", "}", ":", ","]


def session_seeds(out):
    frames = "index,timestamp_s,file\n0,0,depth/000000.png\n1,0.03333333333333333," \
             "depth/000001.png\n2,0.0667,depth/000002.png\n"
    imu = "t,gx,gy,gz,ax,ay,az,mx,my,mz\n" + "".join(
        "%r,0.01,-0.02,0.5,0.1,-9.81,0.2,20,-5,40\n" % (i / 100) for i in range(5))
    odo = "t,left_ticks,right_ticks\n" + "".join(
        "%r,%d,%d\n" % (i / 50, 10 * i, 12 * i) for i in range(4))
    poses = "# frame tx ty tz qx qy qz qw\n0 0 0 0 0 0 0 1\n1 0.01 0 -0.002 0 0.0087 0 " \
            "0.99996\n"
    tracking = "frame,state,icp_residual_m,inlier_ratio,reason\n0,good,0.001,0.9,\n" \
               "1,lost,0.02,0.1,too few inliers, 12 of 120\n"
    png = png16(4, 3, [i * 1000 for i in range(12)])
    parts = [manifest(), frames, imu, odo, poses, poses, tracking, png]
    write(out, "whole.bin", SEP.join(p.encode() if isinstance(p, str) else p for p in parts))
    # A writer killed mid-line: cut-off last lines, complete: false, no estimates.
    cut = [manifest(complete=False), frames + "3,0.1,depth/0000", imu + "0.05,0.01",
           odo + "0.08,40", poses + "2 0.0"]
    write(out, "killed.bin", SEP.join(p.encode() for p in cut))
    # Only a manifest (no CSV files yet) and a manifest with a wrong-size frame.
    write(out, "manifest_only.bin", manifest().encode())
    write(out, "wrong_size_png.bin", SEP.join([manifest().encode(), b"index,timestamp_s,file\n"
                                               b"1,0,depth/000001.png\n", b"", b"", b"", b"",
                                               b"", png16(3, 4, [7] * 12)]))


SESSION_DICT = ["index,timestamp_s,file\n", "t,gx,gy,gz,ax,ay,az,mx,my,mz\n",
                "t,left_ticks,right_ticks\n", "frame,state,icp_residual_m,inlier_ratio,reason\n",
                "depth/000000.png", "depth/000001.png", "../", "/", "good", "lost",
                "recovered", "rejected", "\x1e", ",", "\r\n", "nan", "inf", "1e400",
                "9223372036854775808", "IEND", "IHDR", "IDAT"]


# ---- TUM ----------------------------------------------------------------------------------

def tum_seeds(out, data_dir):
    depth = "# depth maps\n# timestamp filename\n1341841873.273820 depth/1.png\n" \
            "1341841873.305901 depth/2.png\n1341841873.341018 depth/3.png\n"
    gt = "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n" \
         "1341841873.2751 -2.1837 0.6821 1.4854 -0.2651 0.7889 -0.5183 0.1970\n" \
         "1341841873.3051 -2.1802 0.6824 1.4860 -0.2631 0.7903 -0.5176 0.1958\n"
    write(out, "synthetic.bin", (depth + "\x1e" + gt).encode())
    write(out, "depth_only.bin", depth.encode())
    if data_dir:
        seq = os.path.join(data_dir, "rgbd", "tum_fr3_teddy")
        try:
            with open(os.path.join(seq, "depth.txt")) as f:
                dlines = f.read().splitlines()[:24]
            with open(os.path.join(seq, "groundtruth.txt")) as f:
                glines = f.read().splitlines()[:40]
        except OSError:
            return
        # The real lines, with two of the listed frames renamed to the PNGs the
        # harness provides, so that present, missing and associated frames all occur.
        body = [l for l in dlines if l.startswith("#")]
        entries = [l for l in dlines if l and not l.startswith("#")]
        for i, l in enumerate(entries):
            w = l.split()
            if i in (2, 5) and len(w) == 2:
                l = "%s depth/%d.png" % (w[0], 1 if i == 2 else 2)
            body.append(l)
        write(out, "real_excerpt.bin",
              ("\n".join(body) + "\n\x1e" + "\n".join(glines) + "\n").encode())


TUM_DICT = ["# ", "depth/", ".png", "depth/1.png", "depth/2.png", "\x1e", " ", "\t",
            "1341841873.", "nan", "1e400", "../", "0 0 0 0 0 0 1"]


# ---- protocol -------------------------------------------------------------------------------

def crc16(data, crc=0xFFFF):
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else crc << 1
            crc &= 0xFFFF
    return crc


def frame(kind, seq, t_us, payload):
    body = struct.pack("<BBHI", len(payload), kind, seq, t_us) + payload
    return b"\xa5\x5a" + body + struct.pack("<H", crc16(body))


def protocol_seeds(out):
    assert crc16(b"123456789") == 0x29B1
    hello = struct.pack("<4B8sI4H3f2H", 1, 1, 0, 0, b"HSCAN-01", 0xC0FFEE, 100, 50, 663, 250,
                        1.2e-4, 5.9e-3, 0.092, 32500, 180000 // 1000)
    imu = struct.pack("<9h", 10, -20, 300, 16, -980, 40, 200, -50, 400)
    odo = struct.pack("<2i", 1234, -5678)
    status = struct.pack("<2B6hH", 1, 0, 1300, 1600, 1290, 1610, 120, 140, 0)
    ack = struct.pack("<BHB", 0x11, 7, 0)
    speeds = struct.pack("<2h", 1300, 1600)
    stream = frame(0x01, 0, 1000, hello) + b"".join(
        frame(0x02, i, 1000 + 10000 * i, imu) + frame(0x03, i, 1500 + 20000 * i, odo)
        for i in range(4)) + frame(0x04, 0, 90000, status) + frame(0x05, 0, 91000, ack)
    # The first byte chooses the chunk sizes the stream is fed in (fuzz_protocol.cpp).
    write(out, "stream_whole.bin", b"\x00" + stream)
    write(out, "stream_bytewise.bin", b"\x01" + stream)
    write(out, "stream_chunks.bin", b"\x07" + stream)
    host = frame(0x10, 0, 0, b"\x01") + frame(0x11, 1, 10, speeds) + frame(0x13, 2, 20, speeds) + \
        frame(0x14, 3, 30, b"") + frame(0x15, 4, 40, b"") + frame(0x16, 5, 50, b"") + \
        frame(0x12, 6, 60, b"")
    write(out, "host_commands.bin", b"\x03" + host)
    damaged = bytearray(stream)
    damaged[20] ^= 0x40          # a bit flip: one CRC error
    damaged[60:64] = b""         # dropped bytes
    write(out, "stream_damaged.bin", b"\x05" + b"garbage\xa5" + bytes(damaged) +
          b"\xa5\x5a\xff\x02")     # an impossible length at the end


PROTOCOL_DICT = ["\xa5\x5a", "\xa5\x5a\x12\x02", "\xa5\x5a\x08\x03", "\xa5\x5a\x28\x01",
                 "\xa5\x5a\x10\x04", "\xa5\x5a\x04\x05", "\xa5\x5a\x00\x15", "\xff\xff"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--data", help="../shared/data, for real headers and list excerpts")
    a = ap.parse_args()
    d = a.data if a.data and os.path.isdir(a.data) else None
    gens = {
        "fuzz_ply": (ply_seeds, PLY_DICT), "fuzz_obj": (obj_seeds, OBJ_DICT),
        "fuzz_stl": (stl_seeds, STL_DICT), "fuzz_off": (off_seeds, OFF_DICT),
        "fuzz_pcd": (lambda o: pcd_seeds(o, d), PCD_DICT),
        "fuzz_manifest": (manifest_seeds, MANIFEST_DICT),
        "fuzz_session": (session_seeds, SESSION_DICT + MANIFEST_DICT),
        "fuzz_tum": (lambda o: tum_seeds(o, d), TUM_DICT),
        "fuzz_protocol": (protocol_seeds, PROTOCOL_DICT),
    }
    for name, (gen, words) in gens.items():
        gen(os.path.join(a.out, name))
        write_dict(os.path.join(a.out, name + ".dict"), words)
    print("make_seeds: %d corpora in %s" % (len(gens), a.out))


if __name__ == "__main__":
    main()
