#!/usr/bin/python3
"""Open3D 0.16 peer for bench_fusion: the loop people assemble from Open3D's
legacy pipeline on the same session frames -- point-to-plane ICP (frame to
frame, on voxel-downsampled clouds with estimated normals) and
ScalableTSDFVolume integration -- timed per frame. Writes the mesh and prints
one JSON line: {"frames", "median_ms_per_frame", "median_icp_ms",
"median_integrate_ms", "poses": [[16 floats] ...]}.

Usage: open3d_peer.py SESSION_DIR OUT_MESH --voxel 0.002 --trunc 0.008
       --depth-trunc 1.6 --first-pose 16 floats (row-major) [--frames N]
"""
import argparse
import csv
import json
import os
import sys
import time

import numpy as np
import open3d as o3d


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("session")
    ap.add_argument("out_mesh")
    ap.add_argument("--voxel", type=float, default=0.002)
    ap.add_argument("--trunc", type=float, default=0.008)
    ap.add_argument("--depth-trunc", type=float, default=1.6)
    ap.add_argument("--first-pose", type=float, nargs=16, required=True)
    ap.add_argument("--frames", type=int, default=0)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()

    with open(os.path.join(a.session, "manifest.json")) as f:
        manifest = json.load(f)
    k = manifest["intrinsics"]
    scale = float(manifest.get("depth_units_per_metre", 1000.0))
    intr = o3d.camera.PinholeCameraIntrinsic(int(k["width"]), int(k["height"]), k["fx"], k["fy"],
                                             k["cx"], k["cy"])
    files = []
    with open(os.path.join(a.session, "frames.csv")) as f:
        for row in csv.DictReader(f):
            files.append(os.path.join(a.session, row["file"]))
    if a.frames > 0:
        files = files[: a.frames]

    vol = o3d.pipelines.integration.ScalableTSDFVolume(
        voxel_length=a.voxel, sdf_trunc=a.trunc,
        color_type=o3d.pipelines.integration.TSDFVolumeColorType.NoColor)
    pose = np.array(a.first_pose).reshape(4, 4)
    prev = None
    motion = np.eye(4)
    poses, total, icp_ms, integ_ms, cpu_ms = [], [], [], [], []
    crit = o3d.pipelines.registration.ICPConvergenceCriteria(max_iteration=20)
    for path in files:
        depth = o3d.io.read_image(path)
        t0 = time.perf_counter()
        c0 = time.process_time()
        gray = o3d.geometry.Image(np.zeros((int(k["height"]), int(k["width"]), 3), np.uint8))
        rgbd = o3d.geometry.RGBDImage.create_from_color_and_depth(
            gray, depth, depth_scale=scale, depth_trunc=a.depth_trunc,
            convert_rgb_to_intensity=False)
        cloud = o3d.geometry.PointCloud.create_from_depth_image(
            depth, intr, depth_scale=scale, depth_trunc=a.depth_trunc)
        cloud = cloud.voxel_down_sample(0.005)
        cloud.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=0.02, max_nn=30))
        t1 = time.perf_counter()
        if prev is not None:
            # T maps the current camera frame into the previous one.
            reg = o3d.pipelines.registration.registration_icp(
                cloud, prev, 0.02, motion,
                o3d.pipelines.registration.TransformationEstimationPointToPlane(), crit)
            motion = reg.transformation
            pose = pose @ motion
        t2 = time.perf_counter()
        vol.integrate(rgbd, intr, np.linalg.inv(pose))
        t3 = time.perf_counter()
        cpu_ms.append((time.process_time() - c0) * 1000)
        prev = cloud
        poses.append(pose.reshape(-1).tolist())
        total.append((t3 - t0) * 1000)
        icp_ms.append((t2 - t1) * 1000)
        integ_ms.append((t3 - t2) * 1000)
    mesh = vol.extract_triangle_mesh()
    o3d.io.write_triangle_mesh(a.out_mesh, mesh)
    print(json.dumps({"frames": len(files), "median_ms_per_frame": float(np.median(total)),
                      "median_icp_ms": float(np.median(icp_ms)),
                      "median_integrate_ms": float(np.median(integ_ms)),
                      "median_cpu_ms": float(np.median(cpu_ms)), "poses": poses}))


if __name__ == "__main__":
    sys.exit(main())
