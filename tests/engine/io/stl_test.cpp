// STL: ASCII and binary, binary recognised by size even when its header
// starts with "solid", corners welded into shared vertices, scale on write.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "tests/engine/io/io_test_util.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

TEST(StlTest, AsciiCubeIsWeldedAndWatertight) {
  const auto dir = test::scratchDir("stl_ascii");
  const TriangleMesh cube = test::unitCube();
  std::string text = "solid cube made by hand\n";
  for (const auto& f : cube.faces) {
    text += "  facet normal 0 0 0\n    outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const Vec3f& v = cube.vertices[f[k]];
      text += "      vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
              std::to_string(v.z()) + "\n";
    }
    text += "    endloop\n  endfacet\n";
  }
  text += "endsolid cube\n";
  test::writeBytes(dir / "cube.stl", text);
  const TriangleMesh m = readMesh(dir / "cube.stl");
  EXPECT_EQ(m.vertices.size(), 8u);  // 36 corners welded
  EXPECT_EQ(m.faces.size(), 12u);
  const MeshStats s = computeMeshStats(m);
  EXPECT_TRUE(s.watertight);
  EXPECT_NEAR(s.volume, 1.0, 1e-12);
}

TEST(StlTest, BinaryWhoseHeaderSaysSolid) {
  const auto dir = test::scratchDir("stl_solid_header");
  const TriangleMesh cube = test::unitCube();
  std::string b = "solid this is binary anyway";
  b.resize(80, ' ');
  test::appendRaw<std::uint32_t>(b, static_cast<std::uint32_t>(cube.faces.size()));
  for (const auto& f : cube.faces) {
    for (int k = 0; k < 3; ++k)
      test::appendRaw<float>(b, 0.0f);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k)
        test::appendRaw<float>(b, cube.vertices[f[c]][k]);
    test::appendRaw<std::uint16_t>(b, 0);
  }
  test::writeBytes(dir / "solid.stl", b);
  const TriangleMesh m = readMesh(dir / "solid.stl");
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_TRUE(test::sameTriangles(m, cube));
  // Vertices are numbered by first use: the first face's corners are 0 1 2.
  EXPECT_EQ(m.faces[0], Vec3i(0, 1, 2));
}

TEST(StlTest, RoundTripBinaryAndAsciiWithScale) {
  const auto dir = test::scratchDir("stl_roundtrip");
  TriangleMesh m = test::unitCube();
  for (auto& v : m.vertices)
    v = v * 0.2345678f - Vec3f(0.1f, -0.0f, 0.3f);
  for (bool binary : {true, false}) {
    const auto file = dir / (binary ? "b.stl" : "a.stl");
    MeshWriteOptions opt;
    opt.binary = binary;
    writeMesh(file, m, opt);
    if (binary) {
      const std::string bytes = test::readBytes(file);
      EXPECT_EQ(bytes.size(), 84u + 50u * 12u);
      EXPECT_NE(bytes.substr(0, 5), "solid");
    }
    const TriangleMesh r = readMesh(file);
    EXPECT_EQ(r.vertices.size(), m.vertices.size()) << file;
    EXPECT_TRUE(test::sameTriangles(r, m)) << file;
    opt.scale = 1000.0;  // metres to millimetres, as the print stage writes
    writeMesh(file, m, opt);
    const TriangleMesh mm = readMesh(file);
    EXPECT_TRUE(test::sameTriangles(mm, m, 1000.0f)) << file;
    EXPECT_NEAR(computeMeshStats(mm).volume, computeMeshStats(m).volume * 1e9,
                1e-5 * std::abs(computeMeshStats(m).volume) * 1e9);
  }
}

}  // namespace
}  // namespace headscan
