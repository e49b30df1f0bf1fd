// OFF: comments, counts on the OFF line or the next, polygons, colours.

#include <gtest/gtest.h>

#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "tests/engine/io/io_test_util.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

TEST(OffTest, QuadsCommentsAndCountsOnTheNextLine) {
  const auto dir = test::scratchDir("off_quads");
  const TriangleMesh cube = test::unitCube();
  std::string text = "OFF\n# the unit cube\n\n8 6 12\n";
  for (const auto& v : cube.vertices)
    text += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) +
            "  # corner\n";
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads)
    text += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) +
            " " + std::to_string(q[3]) + " 255 0 0\n";  // a face colour, ignored
  test::writeBytes(dir / "cube.off", text);
  const TriangleMesh m = readMesh(dir / "cube.off");
  EXPECT_EQ(m.vertices, cube.vertices);
  EXPECT_EQ(m.faces, cube.faces);
  EXPECT_TRUE(computeMeshStats(m).watertight);
}

TEST(OffTest, ColouredCountsOnTheOffLine) {
  const auto dir = test::scratchDir("off_coff");
  test::writeBytes(dir / "tri.off",
                   "COFF 3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 1.0 0 1\n0 1 0 0 0 128 255\n3 0 1 2\n");
  const TriangleMesh m = readMesh(dir / "tri.off");
  ASSERT_TRUE(m.hasColors());
  EXPECT_EQ(m.colors[0], Rgb8(255, 0, 0));
  EXPECT_EQ(m.colors[1], Rgb8(0, 255, 0));  // decimals are 0..1
  EXPECT_EQ(m.colors[2], Rgb8(0, 0, 128));
}

TEST(OffTest, RoundTripExact) {
  const auto dir = test::scratchDir("off_roundtrip");
  TriangleMesh m = test::unitCube();
  for (auto& v : m.vertices)
    v = v * 3.14159274f + Vec3f(1e-8f, 2e-8f, 3e-8f);
  writeMesh(dir / "c.off", m);
  const TriangleMesh r = readMesh(dir / "c.off");
  EXPECT_EQ(r.vertices, m.vertices);
  EXPECT_EQ(r.faces, m.faces);
}

}  // namespace
}  // namespace headscan
