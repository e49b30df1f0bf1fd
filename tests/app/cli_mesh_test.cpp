// `headscan mesh-info` and `headscan convert`, run as a user runs them.
#include <algorithm>
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/io/mesh_io.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

TEST(CliMeshTest, MeshInfoOnIgea) {
  const auto igea = test::dataDir() / "heads" / "igea.ply";
  if (!std::filesystem::exists(igea)) FAIL() << "missing " << igea;
  const auto r = test::runCli("mesh-info '" + igea.string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"].get<std::size_t>(), 134345u);
  EXPECT_GT(j["faces"].get<std::size_t>(), 260000u);
  EXPECT_LT(j["faces"].get<std::size_t>(), 270000u);
  for (const char* key : {"bbox_min", "bbox_max", "bbox_diagonal", "area", "volume", "components",
                          "boundary_edges", "non_manifold_edges", "watertight"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["bbox_min"].size(), 3u);
  EXPECT_GT(j["bbox_diagonal"].get<double>(), 0.0);
}

TEST(CliMeshTest, MeshInfoTextAndPointCloud) {
  const auto dir = test::scratchDir("cli_mesh_text");
  PointCloud c;
  c.points = {Vec3f(0, 0, 0), Vec3f(1, 2, 3)};
  writePointCloud(dir / "c.ply", c);
  const auto j = test::runCli("mesh-info '" + (dir / "c.ply").string() + "' --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const auto v = nlohmann::json::parse(j.out);
  EXPECT_EQ(v["points"].get<int>(), 2);
  EXPECT_DOUBLE_EQ(v["bbox_diagonal"].get<double>(), std::sqrt(14.0));
  const auto pcd = test::dataDir() / "pointclouds" / "pcl_test" / "milk.pcd";
  if (std::filesystem::exists(pcd)) {
    const auto t = test::runCli("mesh-info '" + pcd.string() + "'");
    ASSERT_EQ(t.exit_code, 0) << t.err;
    EXPECT_NE(t.out.find("points"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("13704"), std::string::npos) << t.out;
  }
}

TEST(CliMeshTest, BrokenFileGivesOneLineReasonAndNonZeroExit) {
  const auto dir = test::scratchDir("cli_mesh_broken");
  const auto bad = dir / "broken.ply";
  {
    std::ofstream out(bad);
    out << "ply\nformat ascii 1.0\nelement vertex 3\n";
  }
  const auto r = test::runCli("mesh-info '" + bad.string() + "' --json");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("truncated header"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bad.string()), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CliMeshTest, ConvertRoundTripWithScale) {
  const auto dir = test::scratchDir("cli_convert");
  // A tetrahedron written as OBJ, converted to STL in millimetres, back to PLY.
  TriangleMesh m;
  m.vertices = {Vec3f(0, 0, 0), Vec3f(0.1f, 0, 0), Vec3f(0, 0.1f, 0), Vec3f(0, 0, 0.1f)};
  m.faces = {Vec3i(0, 2, 1), Vec3i(0, 1, 3), Vec3i(0, 3, 2), Vec3i(1, 2, 3)};
  writeMesh(dir / "t.obj", m);
  auto r = test::runCli("convert '" + (dir / "t.obj").string() + "' '" + (dir / "t.stl").string() +
                        "' --scale 1000 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::runCli("convert '" + (dir / "t.stl").string() + "' '" + (dir / "t.ply").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const TriangleMesh back = readMesh(dir / "t.ply");
  ASSERT_EQ(back.faces.size(), 4u);
  ASSERT_EQ(back.vertices.size(), 4u);
  for (std::size_t f = 0; f < 4; ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(back.vertices[back.faces[f][k]], m.vertices[m.faces[f][k]] * 1000.0f);
  const auto info = test::runCli("mesh-info '" + (dir / "t.ply").string() + "' --json");
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_TRUE(j["watertight"].get<bool>());
  EXPECT_NEAR(j["volume"].get<double>(), 1e6 / 6.0, 1e-2);  // (100 mm)^3 / 6

  // A point cloud only goes to PLY; anything else is refused with a reason.
  const auto bad =
      test::runCli("convert '" + (dir / "t.obj").string() + "' '" + (dir / "t.xyz").string() + "'");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("unknown extension"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace headscan
