// headscan run on the main job's session shape (a simulated table scan of
// the built-in bust), kept short: 60 frames, 4 mm voxels, a 128-sample
// repair grid. From frames to a sliced bust: the size in millimetres and the
// print time are printed, the STL is one closed part for admesh and
// PrusaSlicer, and it fits the printer.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

namespace fs = std::filesystem;

std::string q(const fs::path& p) {
  return test::quoted(p);
}

std::string shell(const std::string& cmd) {
  return test::runShell(cmd).out;
}

bool haveTool(const std::string& name) {
  return shell("command -v " + name + " >/dev/null && echo yes").find("yes") == 0;
}

TEST(CliRun, TableScanToASlicedBust) {
  ASSERT_TRUE(haveTool("prusa-slicer")) << "prusa-slicer not installed (scripts/install-deps)";
  ASSERT_TRUE(haveTool("admesh")) << "admesh not installed (scripts/install-deps)";
  const fs::path dir = test::scratchDir("cli_run_table");
  const fs::path session = dir / "session", out = dir / "out";
  auto r = test::runCli("simulate --scene table --frames 60 -q --out " + q(session));
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // The size in mm and the print time are printed.
  r = test::runCli("run " + q(session) + " --printer prusa-mk4 --voxel 0.004 --resolution 128 " +
                   "--height 60 -q --out " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(" mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" to print"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("layers"), std::string::npos) << r.out;
  for (const char* f : {"reconstruction.ply", "bust.ply", "bust.stl", "bust.gcode"})
    EXPECT_TRUE(fs::exists(out / f)) << f;

  // The figures as numbers: the run's record in the session.
  std::ifstream manifest(session / "manifest.json");
  const auto m = nlohmann::json::parse(manifest);
  ASSERT_TRUE(m["stages"].contains("run")) << m["stages"].dump();
  const auto& j = m["stages"]["run"];
  EXPECT_EQ(j["mode"], "table");
  EXPECT_EQ(j["printer"], "prusa-mk4");
  EXPECT_TRUE(j["watertight"].get<bool>());
  EXPECT_NEAR(j["size_mm"][2].get<double>(), 60.0, 0.5);  // --height 60
  EXPECT_GT(j["size_mm"][0].get<double>(), 30.0);         // a bust, not a sliver
  EXPECT_GT(j["print_time_s"].get<double>(), 60.0);
  EXPECT_GT(j["layers"].get<int>(), 200);  // 60 mm at 0.2 mm layers
  EXPECT_GT(j["filament_g"].get<double>(), 1.0);

  // The STL: one closed part in millimetres, fitting the MK4 (250 x 210 x 220).
  const fs::path stl = out / "bust.stl";
  const MeshStats st = computeMeshStats(readMesh(stl));
  EXPECT_TRUE(st.watertight);
  EXPECT_EQ(st.components, 1u);
  EXPECT_GT(st.volume, 0.0);
  EXPECT_NEAR(st.bounds.size().z(), 60.0, 0.5);
  EXPECT_LE(st.bounds.size().x(), 250.0);
  EXPECT_LE(st.bounds.size().y(), 210.0);
  const std::string ad = shell("admesh " + q(stl));
  EXPECT_NE(ad.find("Total disconnected facets        :     0"), std::string::npos) << ad;
  EXPECT_NE(ad.find("Number of parts       :     1"), std::string::npos) << ad;
  const std::string info = shell("prusa-slicer --info " + q(stl));
  EXPECT_NE(info.find("manifold = yes"), std::string::npos) << info;
  EXPECT_NE(info.find("number_of_parts =  1"), std::string::npos) << info;
  EXPECT_EQ(info.find("open_edges"), std::string::npos) << info;
}

TEST(CliRun, BadOptionsAreClearErrors) {
  const fs::path dir = test::scratchDir("cli_run_bad");
  auto r = test::runCli("run " + q(dir / "missing") + " --out " + q(dir / "out"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  r = test::runCli("run " + q(dir) + " --voxel=-1 --out " + q(dir / "out"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--voxel"), std::string::npos) << r.err;
  r = test::runCli("run " + q(dir) + " --printer no-such-printer --out " + q(dir / "out"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no-such-printer"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace headscan
