// `headscan make-head`: writes the procedural bust in the asked format and
// units, reports it (text and --json), and refuses bad options with one line.

#include <gtest/gtest.h>

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

/// The command line for the shell: words joined by spaces (built with a
/// stream; GCC 12 warns wrongly on some chains of string + at -O3).
std::string args(std::initializer_list<std::string> words) {
  std::ostringstream s;
  for (const auto& w : words)
    s << w << ' ';
  return s.str();
}
std::string quoted(const std::filesystem::path& p) {
  std::ostringstream s;
  s << '\'' << p.string() << '\'';
  return s.str();
}

TEST(CliMakeHead, WritesAWatertightBustAndReportsItAsJson) {
  const auto dir = test::scratchDir("cli_make_head_json");
  const auto file = dir / "bust.ply";
  const auto r = test::runCli(args({"make-head --out", quoted(file), "--voxel 0.003 --json -q"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("file").get<std::string>(), file.string());
  EXPECT_EQ(j.at("units").get<std::string>(), "m");
  EXPECT_DOUBLE_EQ(j.at("height_m").get<double>(), 0.23);
  EXPECT_TRUE(j.at("watertight").get<bool>());
  EXPECT_EQ(j.at("components").get<int>(), 1);
  // What was written is what was reported.
  const TriangleMesh mesh = readMesh(file);
  EXPECT_EQ(mesh.vertices.size(), j.at("vertices").get<std::size_t>());
  EXPECT_EQ(mesh.faces.size(), j.at("faces").get<std::size_t>());
  const MeshStats stats = computeMeshStats(mesh);
  EXPECT_TRUE(stats.watertight);
  EXPECT_NEAR(stats.bounds.size().z() * 1000.0, j.at("size_mm")[2].get<double>(), 0.01);
  EXPECT_GT(stats.bounds.size().z(), 0.4);  // metres: a bust of 0.23 m head, with chest
  EXPECT_LT(stats.bounds.size().z(), 0.5);
}

TEST(CliMakeHead, StlIsInMillimetresAndSeedHeightApply) {
  const auto dir = test::scratchDir("cli_make_head_stl");
  const auto file = dir / "bust.stl";
  const auto r = test::runCli(args(
      {"make-head --out", quoted(file), "--voxel 0.003 --seed 4 --height 0.25 --no-shoulders"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("vertices"), std::string::npos);
  EXPECT_NE(r.out.find("mm"), std::string::npos);
  const TriangleMesh mesh = readMesh(file);
  const AxisBox box = mesh.bounds();
  // Head and neck only: about 0.25 m chin to crown plus the neck, in millimetres.
  EXPECT_GT(box.size().z(), 250.0);
  EXPECT_LT(box.size().z(), 400.0);
  EXPECT_LT(box.size().x(), 0.9 * 250.0);
  EXPECT_TRUE(computeMeshStats(mesh).watertight);
}

TEST(CliMakeHead, RefusesBadOptions) {
  const auto dir = test::scratchDir("cli_make_head_bad");
  auto expectError = [](const std::string& args, const std::string& needle) {
    const auto r = test::runCli(args);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
  };
  const std::string out = quoted(dir / "x.ply");
  expectError("make-head", "--out");
  expectError(args({"make-head --out", out, "--height -1"}), "--height");
  expectError(args({"make-head --out", out, "--voxel 0"}), "--voxel");
  expectError(args({"make-head --out", out, "--voxel 0.5"}), "--voxel");
  expectError(args({"make-head --out", quoted(dir / "x.xyz")}), "unknown mesh format");
  expectError(args({"make-head --out", quoted(dir / "no/such/dir/x.ply"), "--voxel 0.01"}),
              "x.ply");
  EXPECT_FALSE(std::filesystem::exists(dir / "x.ply"));
}

}  // namespace
}  // namespace headscan
