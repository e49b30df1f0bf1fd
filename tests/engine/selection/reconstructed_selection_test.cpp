// The selection on RECONSTRUCTED meshes, not the simulator's scene: simulate
// a scan (few frames), reconstruct it with `headscan reconstruct` as it is
// (coarse 4 mm voxels), select with `headscan select`, and measure against
// the simulator's ground truth (engine/selection/selection_score.h):
//  - >= 99 % of the subject's visible area above the cut is kept, a visible
//    sample counting as kept when the selected mesh has a point within 5 mm
//    (the 4 mm voxels' own error is about a millimetre; see docs/print.md),
//  - <= 1 % of the selected area lies farther than 5 mm from the subject.
// The selected mesh is first aligned rigidly onto the subject: the
// reconstruction's world sits about 10 mm off the simulator's (its tracking
// error, not the selection's), which alone would put half the samples out.
// The full 300-frame, 2 mm figures for every head are bench_selection's.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/io/mesh_io.h"
#include "engine/selection/selection_score.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

namespace fs = std::filesystem;

std::string q(const fs::path& p) {
  return test::quoted(p);
}

struct Scan {
  fs::path session, reconstruction, selected;
  nlohmann::json selection;  // the select verb's --json
  TriangleMesh subject, visible;
};

// simulate -> reconstruct -> select --world, through the built executable.
Scan scanAndSelect(const std::string& name, const std::string& scene,
                   const std::string& subjectArgs, const std::string& reconstructArgs) {
  const fs::path dir = test::scratchDir("reconstructed_selection_" + name);
  Scan s;
  s.session = dir / "session";
  s.reconstruction = dir / "reconstruction.ply";
  s.selected = dir / "selected.ply";
  auto r = test::runCli("simulate --scene " + scene + " --frames 90 " + subjectArgs + " --out " +
                        q(s.session));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = test::runCli("reconstruct " + q(s.session) + " --voxel 0.004 " + reconstructArgs + " --out " +
                   q(s.reconstruction));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = test::runCli("select " + q(s.reconstruction) + " --session " + q(s.session) + " --mode " +
                   scene + " --world --json --out " + q(s.selected));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code == 0) s.selection = nlohmann::json::parse(r.out);
  s.subject = readMesh(s.session / "groundtruth" / "subject.ply");
  s.visible = readMesh(s.session / "groundtruth" / "visible.ply");
  return s;
}

SelectionScore score(const Scan& s, double cut_z) {
  SelectionScoreParams p;
  p.tolerance_m = 0.005;
  p.samples = 60000;
  const TriangleMesh rec = readMesh(s.reconstruction);
  return scoreSelection(readMesh(s.selected), s.subject, s.visible, Eigen::Vector3d::UnitZ(), cut_z,
                        p, &rec);
}

void expectGood(const SelectionScore& sc) {
  // The reconstruction itself must hold the subject, or the test says nothing.
  EXPECT_GE(sc.visible_reconstructed, 0.99);
  EXPECT_GE(sc.visible_kept, 0.99);
  EXPECT_LE(sc.other_fraction, 0.01);
  EXPECT_GT(sc.visible_samples, 10000u);
  // The alignment only undoes the reconstruction's frame offset.
  EXPECT_LT(sc.align_shift_m, 0.03);
  EXPECT_LT(sc.align_angle_deg, 2.0);
}

// Table scene: the volume is 0.768 m so that it holds the table top under a
// bust (the default 0.512 m cube centred on the head stops 7 cm above it, and
// Algorithm 1 then has no table to find).
TEST(SelectionReconstructed, TableSceneWithTheBuiltInBust) {
  const Scan s = scanAndSelect("table_bust", "table", "", "--size 0.768");
  ASSERT_TRUE(s.selection.contains("selection"));
  const auto& sel = s.selection["selection"];
  // The support is the table top (z = 0.75 in the simulator's world).
  EXPECT_GT(sel["plane_normal"][2].get<double>(), 0.995);
  EXPECT_NEAR(sel["plane_origin"][2].get<double>(), 0.75, 0.02);
  const double cut = s.subject.bounds().min.z() + 0.015 + 0.005;  // clearance + tolerance
  const SelectionScore sc = score(s, cut);
  expectGood(sc);
}

TEST(SelectionReconstructed, SeatedSceneWithTheBuiltInBust) {
  const Scan s = scanAndSelect("seated_bust", "seated", "", "");
  ASSERT_TRUE(s.selection.contains("selection"));
  const double crown = s.subject.bounds().max.z();
  EXPECT_NEAR(s.selection["selection"]["plane_origin"][2].get<double>(), crown, 0.03);
  const SelectionScore sc = score(s, crown - 0.30 + 0.005);  // offset_head + tolerance
  expectGood(sc);
}

// A real scan (Max Planck bust, MPI Informatik) scaled to a 0.23 m head.
TEST(SelectionReconstructed, TableSceneWithARealHeadScan) {
  const fs::path head = test::dataDir() / "heads" / "max-planck.obj";
  ASSERT_TRUE(fs::exists(head)) << head;
  const Scan s = scanAndSelect("table_max_planck", "table",
                               "--subject " + q(head) + " --subject-height 0.23", "--size 0.768");
  ASSERT_TRUE(s.selection.contains("selection"));
  EXPECT_NEAR(s.selection["selection"]["plane_origin"][2].get<double>(), 0.75, 0.02);
  const SelectionScore sc = score(s, s.subject.bounds().min.z() + 0.015 + 0.005);
  expectGood(sc);
}

}  // namespace
}  // namespace headscan
