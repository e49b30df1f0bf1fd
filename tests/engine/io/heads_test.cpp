// The real heads of ../shared/data/heads load with the counts their README
// documents, and igea.ply's triangle strips decode to a consistently oriented
// surface (a wrong winding alternation would flip every other triangle).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "tests/engine/io/io_test_util.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

struct HeadCase {
  const char* file;
  std::size_t vertices;
  std::size_t faces;
};

class HeadsTest : public ::testing::TestWithParam<HeadCase> {};

TEST_P(HeadsTest, LoadsWithDocumentedCounts) {
  const HeadCase c = GetParam();
  const auto path = test::dataDir() / "heads" / c.file;
  if (!std::filesystem::exists(path)) FAIL() << "missing " << path;
  MeshReadReport report;
  const TriangleMesh m = readMesh(path, &report);
  EXPECT_EQ(m.vertices.size(), c.vertices);
  EXPECT_EQ(m.faces.size(), c.faces);
  const MeshStats s = computeMeshStats(m);
  EXPECT_GT(s.area, 0.0);
  EXPECT_GT(s.bounds.diagonal(), 0.0);
  EXPECT_GE(s.components, 1u);
}

INSTANTIATE_TEST_SUITE_P(Heads, HeadsTest,
                         ::testing::Values(HeadCase{"max-planck.obj", 10000, 19996},
                                           HeadCase{"nefertiti-nefertitihack-lowres.obj", 35002,
                                                    70000},
                                           HeadCase{"demosthenes-low-res.obj", 8394, 16719},
                                           HeadCase{"mannequin.ply", 11335, 22653}),
                         [](const auto& info) {
                           std::string n = info.param.file;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

TEST(HeadsTest, MannequinKeepsColoursAndNormals) {
  const auto path = test::dataDir() / "heads" / "mannequin.ply";
  if (!std::filesystem::exists(path)) FAIL() << "missing " << path;
  const TriangleMesh m = readMesh(path);
  ASSERT_TRUE(m.hasNormals());
  ASSERT_TRUE(m.hasColors());
  // Its normals are stored unit length (Easy3D writes them so).
  for (std::size_t i = 0; i < m.normals.size(); i += 997)
    EXPECT_NEAR(m.normals[i].norm(), 1.0f, 1e-3f);
  // Colours are stored as floats 0..1 after x y z: check the first and last
  // vertex against the raw bytes (header layout: x y z r g b nx ny nz floats).
  const std::string bytes = test::readBytes(path);
  const std::size_t body = bytes.find("end_header\n") + 11;
  for (const std::size_t v : {std::size_t{0}, m.vertices.size() - 1}) {
    float raw[9];
    std::memcpy(raw, bytes.data() + body + v * 36, sizeof raw);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(m.vertices[v][k], raw[k]);
      EXPECT_EQ(m.colors[v][k], static_cast<int>(std::lround(raw[3 + k] * 255.0f)));
      EXPECT_EQ(m.normals[v][k], raw[6 + k]);
    }
  }
}

TEST(HeadsTest, IgeaTriangleStripsDecodeToAnOrientedSurface) {
  const auto path = test::dataDir() / "heads" / "igea.ply";
  if (!std::filesystem::exists(path)) FAIL() << "missing " << path;
  const TriangleMesh m = readMesh(path);
  EXPECT_EQ(m.vertices.size(), 134345u);
  // About 268k triangles: twice the vertices of a disc-like surface.
  EXPECT_GT(m.faces.size(), 260000u);
  EXPECT_LT(m.faces.size(), 270000u);
  const MeshStats s = computeMeshStats(m);
  // Strips drop their swap triangles; none may survive as degenerate faces.
  EXPECT_EQ(s.degenerate_faces, 0u);
  // Alternating the winding right leaves (almost) every interior edge used
  // once in each direction; getting it wrong makes a third of them clash.
  EXPECT_LT(s.inconsistent_orientation_edges, s.faces / 1000);
  EXPECT_EQ(s.components, 1u);
}

}  // namespace
}  // namespace headscan
