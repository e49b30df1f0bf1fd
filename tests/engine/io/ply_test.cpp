// PLY: ASCII and both binary byte orders, extra properties of every type,
// list faces with unusual count/index types, polygons, triangle strips, and
// exact round trips of everything the writer stores.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "tests/engine/io/io_test_util.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

using test::appendRaw;

TEST(PlyTest, AsciiWithExtraPropertiesAndQuads) {
  const auto dir = test::scratchDir("ply_ascii");
  // A unit cube as six quads; the vertex element carries properties of
  // several types before, between and after x y z, and a list.
  std::string text =
      "ply\nformat ascii 1.0\ncomment made by a test\nobj_info nothing\n"
      "element vertex 8\n"
      "property uchar flag\nproperty double x\nproperty list uchar int tags\n"
      "property float y\nproperty short s\nproperty float z\nproperty uchar red\n"
      "property uchar green\nproperty uchar blue\nproperty float quality\n"
      "element face 6\nproperty list uchar uint vertex_indices\nproperty int material\n"
      "end_header\n";
  const TriangleMesh cube = test::unitCube();
  for (int i = 0; i < 8; ++i) {
    const Vec3f& v = cube.vertices[i];
    text += "7 " + std::to_string(v.x()) + " 2 10 -11 " + std::to_string(v.y()) + " -300 " +
            std::to_string(v.z()) + " " + std::to_string(i * 30) + " 1 2 " + std::to_string(i) +
            ".5\n";
  }
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads)
    text += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) +
            " " + std::to_string(q[3]) + " 99\n";
  test::writeBytes(dir / "cube.ply", text);

  MeshReadReport report;
  const TriangleMesh m = readMesh(dir / "cube.ply", &report);
  EXPECT_EQ(report.format, "ply");
  EXPECT_TRUE(report.warnings.empty());
  ASSERT_EQ(m.vertices.size(), 8u);
  ASSERT_EQ(m.faces.size(), 12u);
  for (int i = 0; i < 8; ++i)
    EXPECT_EQ(m.vertices[i], cube.vertices[i]);
  ASSERT_TRUE(m.hasColors());
  ASSERT_TRUE(m.hasQuality());
  EXPECT_EQ(m.colors[3], Rgb8(90, 1, 2));
  EXPECT_FLOAT_EQ(m.quality[5], 5.5f);
  const MeshStats s = computeMeshStats(m);
  EXPECT_TRUE(s.watertight);
  EXPECT_NEAR(s.volume, 1.0, 1e-12);
  EXPECT_NEAR(s.area, 6.0, 1e-12);
}

// Binary body of the same cube in either byte order, with odd types:
// double positions, a char property, ushort count and short indices.
std::string binaryCube(bool bigEndian) {
  std::string s = std::string("ply\nformat ") +
                  (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 8\nproperty double x\nproperty char c\n"
                  "property double y\nproperty double z\nproperty float nx\nproperty float ny\n"
                  "property float nz\nelement edge 2\nproperty int vertex1\nproperty int vertex2\n"
                  "element face 12\nproperty list ushort short vertex_indices\nend_header\n";
  const TriangleMesh cube = test::unitCube();
  for (const auto& v : cube.vertices) {
    appendRaw<double>(s, v.x(), bigEndian);
    appendRaw<std::int8_t>(s, -5, bigEndian);
    appendRaw<double>(s, v.y(), bigEndian);
    appendRaw<double>(s, v.z(), bigEndian);
    const Vec3f n = (v - Vec3f::Constant(0.5f)).normalized();
    for (int k = 0; k < 3; ++k)
      appendRaw<float>(s, n[k], bigEndian);
  }
  for (int e = 0; e < 2; ++e) {
    appendRaw<std::int32_t>(s, e, bigEndian);
    appendRaw<std::int32_t>(s, e + 1, bigEndian);
  }
  for (const auto& f : cube.faces) {
    appendRaw<std::uint16_t>(s, 3, bigEndian);
    for (int k = 0; k < 3; ++k)
      appendRaw<std::int16_t>(s, static_cast<std::int16_t>(f[k]), bigEndian);
  }
  return s;
}

TEST(PlyTest, BinaryBothByteOrders) {
  const auto dir = test::scratchDir("ply_binary");
  const TriangleMesh cube = test::unitCube();
  for (bool be : {false, true}) {
    const auto file = dir / (be ? "be.ply" : "le.ply");
    test::writeBytes(file, binaryCube(be));
    const TriangleMesh m = readMesh(file);
    ASSERT_EQ(m.vertices.size(), 8u) << file;
    EXPECT_EQ(m.vertices, cube.vertices) << file;
    EXPECT_EQ(m.faces, cube.faces) << file;
    ASSERT_TRUE(m.hasNormals());
    EXPECT_NEAR(m.normals[7].x(), 1.0 / std::sqrt(3.0), 1e-6);
  }
}

TEST(PlyTest, TriangleStripsAlternateWindingAndRestart) {
  const auto dir = test::scratchDir("ply_strip");
  // A 3 x 3 grid of vertices in the z = 0 plane:
  //   6 7 8
  //   3 4 5
  //   0 1 2
  // Strip 3 0 4 1 5 2 covers the lower row with 4 triangles, all
  // counter-clockwise seen from +z once the odd ones are flipped. After -1 a
  // second strip covers the upper row and ends on a repeated vertex, whose
  // degenerate triangle must be dropped.
  std::string s =
      "ply\nformat ascii 1.0\nelement vertex 9\nproperty float x\nproperty float y\n"
      "property float z\nelement tristrips 1\nproperty list int int vertex_indices\n"
      "end_header\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n0 2 0\n1 2 0\n2 2 0\n"
      "14 3 0 4 1 5 2 -1 6 3 7 4 8 5 5\n";
  test::writeBytes(dir / "strip.ply", s);
  const TriangleMesh m = readMesh(dir / "strip.ply");
  ASSERT_EQ(m.faces.size(), 8u);
  EXPECT_EQ(m.faces[0], Vec3i(3, 0, 4));
  EXPECT_EQ(m.faces[1], Vec3i(4, 0, 1));  // odd: first two swapped
  for (const auto& f : m.faces) {
    const Vec3f n =
        (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]);
    EXPECT_GT(n.z(), 0.0f) << f.transpose();
  }
  const MeshStats st = computeMeshStats(m);
  EXPECT_EQ(st.degenerate_faces, 0u);
  EXPECT_EQ(st.inconsistent_orientation_edges, 0u);
  EXPECT_NEAR(st.area, 4.0, 1e-6);
  EXPECT_EQ(st.boundary_edges, 8u);
  EXPECT_EQ(st.components, 1u);
}

TEST(PlyTest, RoundTripKeepsEverythingExactly) {
  const auto dir = test::scratchDir("ply_roundtrip");
  TriangleMesh m = test::unitCube();
  // Values that print with many digits, to catch any lossy formatting.
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    m.vertices[i] += Vec3f(0.1f, 1.0f / 3.0f, -2.7182817f) * static_cast<float>(i + 1) * 1e-3f;
  m.computeVertexNormals();
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    m.colors.emplace_back(static_cast<std::uint8_t>(i * 31), 7, 255);
    m.quality.push_back(std::nextafter(static_cast<float>(i) / 7.0f, 1e9f));
  }
  for (bool binary : {true, false}) {
    const auto file = dir / (binary ? "bin.ply" : "ascii.ply");
    MeshWriteOptions opt;
    opt.binary = binary;
    opt.comment = "round trip\nwith a newline";
    writeMesh(file, m, opt);
    const std::string head = test::readBytes(file).substr(0, 400);
    EXPECT_NE(head.find("property float quality"), std::string::npos);
    const TriangleMesh r = readMesh(file);
    EXPECT_EQ(r.vertices, m.vertices) << file;
    EXPECT_EQ(r.faces, m.faces) << file;
    EXPECT_EQ(r.normals, m.normals) << file;
    EXPECT_EQ(r.colors, m.colors) << file;
    EXPECT_EQ(r.quality, m.quality) << file;
  }
}

TEST(PlyTest, ScaleMultipliesPositions) {
  const auto dir = test::scratchDir("ply_scale");
  const TriangleMesh m = test::unitCube();
  MeshWriteOptions opt;
  opt.scale = 1000.0;
  writeMesh(dir / "mm.ply", m, opt);
  const TriangleMesh r = readMesh(dir / "mm.ply");
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    EXPECT_EQ(r.vertices[i], m.vertices[i] * 1000.0f);
}

TEST(PlyTest, PointCloudPlyAndDetection) {
  const auto dir = test::scratchDir("ply_cloud");
  PointCloud c;
  c.points = {Vec3f(1, 2, 3), Vec3f(-1, 0.5f, 7), Vec3f(0, 0, 0)};
  c.colors = {Rgb8(1, 2, 3), Rgb8(4, 5, 6), Rgb8(7, 8, 9)};
  writePointCloud(dir / "c.ply", c);
  EXPECT_TRUE(isPointCloudFile(dir / "c.ply"));
  const PointCloud r = readPointCloud(dir / "c.ply");
  EXPECT_EQ(r.points, c.points);
  EXPECT_EQ(r.colors, c.colors);
  EXPECT_FALSE(r.hasNormals());
  writeMesh(dir / "m.ply", test::unitCube());
  EXPECT_FALSE(isPointCloudFile(dir / "m.ply"));
  EXPECT_TRUE(isPointCloudFile(dir / "x.pcd"));
  // Detection reads only the header: a cloud larger than what it reads
  // (64 KiB) is still recognised.
  PointCloud big;
  for (int i = 0; i < 20000; ++i)
    big.points.emplace_back(static_cast<float>(i), 0.0f, 1.0f);
  writePointCloud(dir / "big.ply", big);
  ASSERT_GT(std::filesystem::file_size(dir / "big.ply"), 200000u);
  EXPECT_TRUE(isPointCloudFile(dir / "big.ply"));
  EXPECT_EQ(readPointCloud(dir / "big.ply").points, big.points);
}

}  // namespace
}  // namespace headscan
