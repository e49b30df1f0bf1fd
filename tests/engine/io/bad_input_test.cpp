// The broken-file corpus: every file is made here, in a scratch directory,
// and every case asserts the specific reason and that the message names the
// file. None may crash, hang or allocate for counts the file cannot hold.

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "engine/io/mesh_io.h"
#include "tests/engine/io/io_test_util.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

using test::expectInputError;
using test::writeBytes;

class BadInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratchDir(std::string("bad_input_") +
                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  std::filesystem::path file(const std::string& name, const std::string& bytes) {
    const auto p = dir_ / name;
    writeBytes(p, bytes);
    return p;
  }
  void expectMeshError(const std::filesystem::path& p, const std::string& what) {
    expectInputError([&] { readMesh(p); }, p, what);
  }
  std::filesystem::path dir_;
};

const char* kPlyHead =
    "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\n"
    "property float y\nproperty float z\nelement face 12\n"
    "property list uchar int vertex_indices\nend_header\n";

std::string binaryCubePly() {
  std::string s = kPlyHead;
  const TriangleMesh c = test::unitCube();
  for (const auto& v : c.vertices)
    for (int k = 0; k < 3; ++k)
      test::appendRaw<float>(s, v[k]);
  for (const auto& f : c.faces) {
    test::appendRaw<std::uint8_t>(s, 3);
    for (int k = 0; k < 3; ++k)
      test::appendRaw<std::int32_t>(s, f[k]);
  }
  return s;
}

TEST_F(BadInputTest, EmptyFiles) {
  for (const char* name : {"e.ply", "e.obj", "e.stl", "e.off"})
    expectMeshError(file(name, ""), "empty file");
  const auto pcd = file("e.pcd", "");
  expectInputError([&] { readPointCloud(pcd); }, pcd, "empty file");
}

TEST_F(BadInputTest, TruncatedHeaders) {
  expectMeshError(file("h.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"),
                  "truncated header");
  expectMeshError(file("h.off", "OFF\n# only a comment\n"), "truncated header");
  expectMeshError(file("h.stl", std::string("\0\0\0binary", 9)), "truncated header");
  const auto pcd = file("h.pcd", "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n");
  expectInputError([&] { readPointCloud(pcd); }, pcd, "truncated header");
}

TEST_F(BadInputTest, TruncatedBodies) {
  const std::string cube = binaryCubePly();
  // Cut in the middle of the faces: more than the minimal size the header
  // implies (1 byte per face), so this is found while reading, not before.
  expectMeshError(file("b.ply", cube.substr(0, cube.size() - 6 * 13 - 5)), "truncated body");
  expectMeshError(file("a.ply",
                       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                       "property float y\nproperty float z\nelement face 1\n"
                       "property list uchar int vertex_indices\nend_header\n"
                       "0 0 0\n1 0 0\n0 1 0\n3 0 1\n"),
                  "truncated body");
  expectMeshError(file("b.off",
                       "OFF\n4 2 0\n0.000000 0.000000 0.000000\n1.000000 0.000000 0.000000\n"
                       "0.000000 1.000000 0.000000\n0.000000 0.000000 1.000000\n3 0 1 2\n"),
                  "truncated body");
  expectMeshError(
      file("b.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"),
      "truncated body");
  // A PCD whose compressed block is cut short.
  const auto real = test::dataDir() / "pointclouds" / "pcl_test" / "milk.pcd";
  if (std::filesystem::exists(real)) {
    const std::string bytes = test::readBytes(real);
    const auto cut = file("cut.pcd", bytes.substr(0, bytes.size() / 2));
    expectInputError([&] { readPointCloud(cut); }, cut, "truncated body");
  }
}

TEST_F(BadInputTest, CountsLargerThanTheFileAllocateNothing) {
  // Limit the address space while reading: a reader that reserved for the
  // declared counts (gigabytes) would throw bad_alloc instead of InputError.
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_AS, &old), 0);
  std::string huge = binaryCubePly();
  huge.replace(huge.find("vertex 8"), 8, "vertex 4000000000");
  const auto ply = file("huge.ply", huge);
  std::string hugeFaces = binaryCubePly();
  hugeFaces.replace(hugeFaces.find("face 12"), 7, "face 900000000");
  const auto plyFaces = file("hugefaces.ply", hugeFaces);
  const auto off = file("huge.off", "OFF\n1000000000 2000000000 0\n0 0 0\n");
  const auto pcd = file("huge.pcd",
                        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                        "WIDTH 500000000\nHEIGHT 1\nPOINTS 500000000\nDATA binary\n0123456789ab");
  const rlimit capped{std::min<rlim_t>(old.rlim_cur, 4ULL << 30), old.rlim_max};
  ASSERT_EQ(setrlimit(RLIMIT_AS, &capped), 0);
  expectMeshError(ply, "more than the file holds");
  expectMeshError(plyFaces, "more than the file holds");
  expectMeshError(off, "more than the file holds");
  expectInputError([&] { readPointCloud(pcd); }, pcd, "bytes follow the header");
  setrlimit(RLIMIT_AS, &old);
}

TEST_F(BadInputTest, NonFiniteCoordinates) {
  const std::string tri = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  expectMeshError(file("nan.ply",
                       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                       "property float y\nproperty float z\n" +
                           tri + "0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"),
                  "non-finite coordinate");
  expectMeshError(file("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n"),
                  "non-finite coordinate");
  // A point cloud keeps its finite points and says how many it dropped.
  const auto cloud =
      file("nan_cloud.ply",
           "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
           "property float y\nproperty float z\nend_header\n0 0 0\nnan 0 0\n1 -inf 2\n");
  MeshReadReport report;
  const PointCloud c = readPointCloud(cloud, &report);
  EXPECT_EQ(c.points.size(), 1u);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("dropped 2 of 3"), std::string::npos) << report.warnings[0];
  EXPECT_NE(report.warnings[0].find(cloud.string()), std::string::npos);
}

TEST_F(BadInputTest, FaceIndicesOutOfRange) {
  std::string ply = binaryCubePly();
  // The last index of the last face becomes 99.
  const std::int32_t bad = 99;
  std::memcpy(ply.data() + ply.size() - 4, &bad, 4);
  expectMeshError(file("idx.ply", ply), "out of range");
  expectMeshError(file("idx.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "out of range");
  expectMeshError(file("neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"), "out of range");
  expectMeshError(file("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "face index 0");
  expectMeshError(file("idx.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), "out of range");
}

// Found by tests/fuzz/fuzz_ply: indices beyond int's range (and NaN in a
// float-typed list) were cast to int, which is undefined; now they are
// reported as out of range like any other bad index.
TEST_F(BadInputTest, PlyIndicesBeyondIntAreOutOfRange) {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar ";
  const std::string verts = "end_header\n0 0 0\n1 0 0\n0 1 0\n";
  expectMeshError(file("low.ply", head + "int vertex_indices\n" + verts + "3 0 1 -9999999999\n"),
                  "out of range");
  expectMeshError(file("exp.ply", head + "int vertex_indices\n" + verts + "3 0 1 -1e300\n"),
                  "out of range");
  expectMeshError(file("high.ply", head + "int vertex_indices\n" + verts + "3 0 1 1e300\n"),
                  "out of range");
  expectMeshError(file("nan.ply", head + "float vertex_indices\n" + verts + "3 0 1 nan\n"),
                  "out of range");
  // A list length beyond uint64 (an ASCII count "1.5e71"): converting it was
  // undefined too.
  expectMeshError(file("count.ply", head + "int vertex_indices\n" + verts + "1.5e71 0 1 2\n"),
                  "truncated body: a list of more than 10^15 items");
  expectMeshError(file("count2.ply", head + "int vertex_indices\n" + verts + "40 0 1 2\n"),
                  "truncated body: a list of 40 items");
  expectMeshError(file("strip.ply",
                       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                       "property float y\nproperty float z\nelement tristrips 1\n"
                       "property list int int vertex_indices\n" +
                           verts + "3 0 1 -3000000000\n"),
                  "out of range");
}

// Found by tests/fuzz/fuzz_pcd: a double coordinate beyond float's range was
// checked for finiteness before its conversion to float, so the cloud got an
// infinite point. It is dropped like a NaN one now.
TEST_F(BadInputTest, PcdDoubleBeyondFloatRangeIsDropped) {
  std::string pcd =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\n"
      "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA binary\n";
  for (double v : {0.5, 1.0, 2.0, 1e300, 0.0, 1.0, -0.25, 3.0, 1.5})
    test::appendRaw<double>(pcd, v);
  const auto p = file("far.pcd", pcd);
  MeshReadReport report;
  const PointCloud c = readPointCloud(p, &report);
  ASSERT_EQ(c.points.size(), 2u);
  for (const Vec3f& v : c.points)
    EXPECT_TRUE(v.allFinite());
  EXPECT_FLOAT_EQ(c.points[1].x(), -0.25f);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("dropped 1 of 3"), std::string::npos) << report.warnings[0];
}

// Found by tests/fuzz/fuzz_pcd: PCL was handed headers whose TYPE and SIZE
// disagree (a field PCL converts with another size than the layout gives it)
// and the heap was found corrupted behind such runs. Our header check refuses
// them, naming the field, before PCL sees the file.
TEST_F(BadInputTest, PcdFieldsPclWouldMisreadAreRefused) {
  auto pcd = [&](const std::string& name, const std::string& fields, const std::string& size,
                 const std::string& type, const std::string& count, const std::string& points) {
    return file(name, "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type +
                          "\nCOUNT " + count + "\nWIDTH 2\nHEIGHT 1\nPOINTS " + points +
                          "\nDATA ascii\n1 2 3\n4 5 6\n");
  };
  const auto zero = pcd("zero.pcd", "x y z", "4 4 0", "F F B", "1 1 1", "2");
  expectInputError([&] { readPointCloud(zero); }, zero, "field 'z' has TYPE 'B' and SIZE 0");
  const auto f2 = pcd("f2.pcd", "x y z", "4 4 2", "F F F", "1 1 1", "2");
  expectInputError([&] { readPointCloud(f2); }, f2, "field 'z' has TYPE 'F' and SIZE 2");
  const auto three = pcd("three.pcd", "x y z", "4 4 3", "F F U", "1 1 1", "2");
  expectInputError([&] { readPointCloud(three); }, three, "SIZE 3");
  const auto fewer = pcd("fewer.pcd", "x y", "4 4 4", "F F F", "1 1 1", "2");
  expectInputError([&] { readPointCloud(fewer); }, fewer, "different numbers of fields (2, 3, 3)");
  const auto none = pcd("count0.pcd", "x y z", "4 4 4", "F F F", "1 0 1", "2");
  expectInputError([&] { readPointCloud(none); }, none, "field 'y' has COUNT 0");
  const auto pts = pcd("points.pcd", "x y z", "4 4 4", "F F F", "1 1 1", "3");
  expectInputError([&] { readPointCloud(pts); }, pts, "POINTS 3 is not WIDTH x HEIGHT (2 x 1)");
  // Bytes that are not text in a header line (fuzz_pcd: PCL asked for a
  // 100-TB string behind such a VIEWPOINT line), and a VIEWPOINT that is not
  // 7 numbers.
  const auto bin = file("viewpoint.pcd",
                        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                        "WIDTH 2\nHEIGHT 1\nVIEWPOINT \xff\xff\xff\xff"
                        "0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n");
  expectInputError([&] { readPointCloud(bin); }, bin, "a byte that is not text");
  const auto vp = file("viewpoint6.pcd",
                       "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                       "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 nan\nPOINTS 2\nDATA ascii\n"
                       "1 2 3\n4 5 6\n");
  expectInputError([&] { readPointCloud(vp); }, vp, "bad VIEWPOINT line");
  // A body that starts with a header keyword: PCL's header reader would
  // take it for one (fuzz_pcd: a 1e18-byte allocation inside PCL).
  const auto again = file("again.pcd",
                          "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                          "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n# c\n\nPOINTSnan n8\n1 2 3\n");
  expectInputError([&] { readPointCloud(again); }, again, "'POINTS' after the DATA line");
  // A NUL in an ascii body (fuzz_pcd: PCL's ascii reader crashed on it).
  const auto nul = file("nul.pcd", std::string("VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                               "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n0.5") +
                                       std::string(1, '\0') + "1 2 3\n4 5 6\n");
  expectInputError([&] { readPointCloud(nul); }, nul, "a byte that is not text in the ascii body");
  // A header line starting with a blank ends PCL's header (fuzz_pcd: a null
  // pointer in PCL's reader followed).
  const auto blank = file("blank.pcd",
                          "\t \nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                          "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n");
  expectInputError([&] { readPointCloud(blank); }, blank, "starts with a blank");
  // The same header with consistent fields reads.
  EXPECT_EQ(readPointCloud(pcd("good.pcd", "x y z", "4 4 8", "F F F", "1 1 1", "2")).points.size(),
            2u);
}

TEST_F(BadInputTest, ZeroAreaFacesWarnAndLoad) {
  const auto p = file("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 4\nf 1 2 3\n");
  MeshReadReport report;
  const TriangleMesh m = readMesh(p, &report);
  EXPECT_EQ(m.faces.size(), 2u);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("1 zero-area faces"), std::string::npos) << report.warnings[0];
  EXPECT_NE(report.warnings[0].find(p.string()), std::string::npos);
}

TEST_F(BadInputTest, DirectoryMissingAndNotADirectoryParent) {
  std::filesystem::create_directories(dir_ / "folder.ply");
  expectMeshError(dir_ / "folder.ply", "is a directory");
  expectMeshError(dir_ / "missing.obj", "no such file");
  // A path through a regular file: the parent is not a directory (ENOTDIR).
  const auto plain = file("plain.ply", binaryCubePly());
  expectMeshError(plain / "inner.ply", "Not a directory");
}

TEST_F(BadInputTest, NoReadPermission) {
  // Tests usually run as root, for whom mode 000 does not stop reading. Then
  // a child process drops to user "nobody" (65534) and tries; otherwise the
  // test itself is the unprivileged reader. The file lives in a fresh /tmp
  // directory that nobody may traverse, so only the file's mode refuses.
  char tmpl[] = "/tmp/headscan-perm-XXXXXX";
  ASSERT_NE(::mkdtemp(tmpl), nullptr);
  const std::filesystem::path d(tmpl);
  ::chmod(d.c_str(), 0755);
  const auto p = d / "secret.ply";
  writeBytes(p, binaryCubePly());
  ::chmod(p.c_str(), 0000);
  auto check = [&]() -> int {
    try {
      readMesh(p);
      return 2;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      return msg.find(p.string()) != std::string::npos &&
                     msg.find("Permission denied") != std::string::npos
                 ? 0
                 : 3;
    } catch (...) {
      return 4;
    }
  };
  int result = -1;
  if (::geteuid() != 0) {
    result = check();
  } else {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(5);
      ::_exit(check());
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    result = WEXITSTATUS(status);
  }
  std::filesystem::remove_all(d);
  EXPECT_EQ(result, 0)
      << "2: read it anyway, 3: wrong message, 4: other exception, 5: setuid failed";
}

TEST_F(BadInputTest, UnknownExtension) {
  expectMeshError(file("mesh.xyz", "1 2 3\n"), "unknown extension '.xyz'");
  expectMeshError(file("noext", "1 2 3\n"), "unknown extension (none)");
  const auto cloud = file("cloud.las", "LASF");
  expectInputError([&] { readPointCloud(cloud); }, cloud, "unknown extension");
  expectInputError([&] { writeMesh(dir_ / "out.3ds", test::unitCube()); }, dir_ / "out.3ds",
                   "unknown extension");
}

TEST_F(BadInputTest, BinaryStlWithWrongTriangleCount) {
  std::string b(80, '\0');
  test::appendRaw<std::uint32_t>(b, 5);  // says 5, holds 2
  b.append(100, '\0');
  expectMeshError(file("count.stl", b), "binary STL triangle count 5 needs 334 bytes");
}

TEST_F(BadInputTest, PlyUnsupportedFormatAndOtherHeaderFaults) {
  std::string s = binaryCubePly();
  s.replace(s.find("binary_little_endian"), 20, "binary_middle_endian");
  expectMeshError(file("fmt.ply", s), "unsupported PLY format 'binary_middle_endian'");
  expectMeshError(file("magic.ply", "PLY\n"), "not a PLY file");
  std::string t = binaryCubePly();
  t.replace(t.find("property float y"), 16, "property real8 y");
  expectMeshError(file("type.ply", t), "unknown property type 'real8'");
}

TEST_F(BadInputTest, GarbageNumbers) {
  expectMeshError(file("g.obj", "v 0 0 0\nv 1 x 0\n"), "bad vertex coordinate 'x' on line 2");
  expectMeshError(file("g.ply",
                       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                       "property float y\nproperty float z\nend_header\n0 zz 0\n"),
                  "bad number 'zz'");
  expectMeshError(file("g.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 q\n"),
                  "bad number 'q'");
  expectMeshError(file("cloud.ply",
                       "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                       "property float y\nproperty float z\nend_header\n0 0 0\n1 1 1\n"),
                  "no faces");
}

TEST_F(BadInputTest, RandomBytesNeverCrash) {
  // Deterministic junk in every format: each read ends in InputError.
  std::uint64_t state = 12345;
  for (int round = 0; round < 40; ++round) {
    std::string junk(static_cast<std::size_t>(50 + round * 37), '\0');
    for (char& c : junk) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      c = static_cast<char>(state >> 56);
    }
    const std::string prefix[] = {
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float "
        "y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n",
        "OFF\n3 1 0\n", "solid x\n", "", "v 1 2 3\nf "};
    const char* ext[] = {".ply", ".off", ".stl", ".stl", ".obj"};
    for (int k = 0; k < 5; ++k) {
      const auto p = file("junk" + std::to_string(round) + ext[k], prefix[k] + junk);
      try {
        readMesh(p);
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos);
      }
    }
  }
}

}  // namespace
}  // namespace headscan
