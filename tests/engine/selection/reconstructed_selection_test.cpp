// The selection on RECONSTRUCTED meshes, not the simulator's scene: simulate
// a short scan (45 frames), reconstruct it with `headscan reconstruct` in the
// default volume's place and size (0.512 m; 4 mm voxels, 128^3, instead of
// 2 mm, 256^3, so that it runs in seconds: the volume is placed by its side,
// not by its voxel), select with `headscan select`, and measure against the
// simulator's ground truth (engine/selection/selection_score.h):
//  - >= 99 % of the subject's visible area above the cut is kept, a visible
//    sample counting as kept when the selected mesh has a point within 5 mm
//    (the 4 mm voxels' own error is about a millimetre; see docs/print.md),
//  - <= 1 % of the selected area lies farther than 5 mm from the subject
//    (seated: from the person, subject and torso; see docs/print.md).
// The selected mesh is first aligned rigidly onto the subject: the
// reconstruction's world sits about 10 mm off the simulator's (its tracking
// error, not the selection's), which alone would put half the samples out.
// The full 300-frame, 2 mm figures for every head are bench_selection's.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/progress.h"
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
  nlohmann::json selection;               // the select verb's --json
  TriangleMesh subject, visible, person;  // person: seated scenes only
  AxisBox reconstructionBounds;
};

// simulate -> reconstruct -> select --world, through the built executable.
Scan scanAndSelect(const std::string& name, const std::string& scene,
                   const std::string& subjectArgs = "") {
  const fs::path dir = test::scratchDir("reconstructed_selection_" + name);
  Scan s;
  s.session = dir / "session";
  s.reconstruction = dir / "reconstruction.ply";
  s.selected = dir / "selected.ply";
  auto r = test::runCli("simulate --scene " + scene + " --frames 45 " + subjectArgs + " --out " +
                        q(s.session));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = test::runCli("reconstruct " + q(s.session) + " --voxel 0.004 --size 0.512 --out " +
                   q(s.reconstruction));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = test::runCli("select " + q(s.reconstruction) + " --session " + q(s.session) + " --mode " +
                   scene + " --world --json --out " + q(s.selected));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code == 0) s.selection = nlohmann::json::parse(r.out);
  s.subject = readMesh(s.session / "groundtruth" / "subject.ply");
  s.visible = readMesh(s.session / "groundtruth" / "visible.ply");
  if (scene == "seated") s.person = readMesh(s.session / "groundtruth" / "person.ply");
  return s;
}

SelectionScore score(const Scan& s, double cut_z) {
  SelectionScoreParams p;
  p.tolerance_m = 0.005;
  p.samples = 60000;
  const TriangleMesh rec = readMesh(s.reconstruction);
  return scoreSelection(readMesh(s.selected), s.subject, s.visible, Eigen::Vector3d::UnitZ(), cut_z,
                        p, &rec, Progress(), s.person.faces.empty() ? nullptr : &s.person);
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

// Table scene with the default volume: centred on the head it stopped 7 cm
// above the table under the bust; placeVolume now finds the table top in the
// first frame and lowers the volume onto it, so Algorithm 1 has a table.
TEST(SelectionReconstructed, TableSceneWithTheBuiltInBust) {
  const Scan s = scanAndSelect("table_bust", "table");
  ASSERT_TRUE(s.selection.contains("selection"));
  const auto& sel = s.selection["selection"];
  // The support is the table top (z = 0.75 in the simulator's world).
  EXPECT_GT(sel["plane_normal"][2].get<double>(), 0.995);
  EXPECT_NEAR(sel["plane_origin"][2].get<double>(), 0.75, 0.02);
  const AxisBox b = readMesh(s.reconstruction).bounds();
  // The volume holds the whole bust, from its base on the table (it stopped
  // 7 cm above it when centred on the head) to the crown.
  EXPECT_LT(b.min.z(), s.subject.bounds().min.z() + 0.02);
  EXPECT_GT(b.max.z(), s.subject.bounds().max.z() - 0.01);
  const double cut = s.subject.bounds().min.z() + 0.015 + 0.005;  // clearance + tolerance
  const SelectionScore sc = score(s, cut);
  expectGood(sc);
}

TEST(SelectionReconstructed, SeatedSceneWithTheBuiltInBust) {
  const Scan s = scanAndSelect("seated_bust", "seated");
  ASSERT_TRUE(s.selection.contains("selection"));
  const double crown = s.subject.bounds().max.z();
  EXPECT_NEAR(s.selection["selection"]["plane_origin"][2].get<double>(), crown, 0.03);
  const SelectionScore sc = score(s, crown - 0.30 + 0.005);  // offset_head + tolerance
  expectGood(sc);
}

// A real scan (Max Planck bust, MPI Informatik) scaled to a 0.23 m head. The
// camera is only 0.2 m above the table here: inside the 0.512 m volume the
// table is seen at 75-81 degrees, past the Kinect's incidence limit, so the
// reconstruction holds almost no table; select finds it in the session's
// depth frames (--frame-points, default 8).
TEST(SelectionReconstructed, TableSceneWithARealHeadScan) {
  const fs::path head = test::dataDir() / "heads" / "max-planck.obj";
  ASSERT_TRUE(fs::exists(head)) << head;
  const Scan s =
      scanAndSelect("table_max_planck", "table", "--subject " + q(head) + " --subject-height 0.23");
  ASSERT_TRUE(s.selection.contains("selection"));
  EXPECT_NEAR(s.selection["selection"]["plane_origin"][2].get<double>(), 0.75, 0.02);
  const SelectionScore sc = score(s, s.subject.bounds().min.z() + 0.015 + 0.005);
  expectGood(sc);
}

// A head-only scan (Nefertiti, a head with a short neck, 0.23 m in all)
// seated on the simulated person: the 0.30 m bust reaches 7 cm into the
// torso under it. The torso is the person's chest, kept as a bust keeps it;
// scored against subject + person it is not "other", and the alignment onto
// both is not pulled off by it (it was 9 degrees onto the head alone).
TEST(SelectionReconstructed, SeatedSceneWithAHeadOnlyScan) {
  const fs::path head = test::dataDir() / "heads" / "nefertiti-nefertitihack-lowres.obj";
  ASSERT_TRUE(fs::exists(head)) << head;
  const Scan s = scanAndSelect("seated_nefertiti", "seated",
                               "--subject " + q(head) + " --subject-height 0.23");
  ASSERT_TRUE(s.selection.contains("selection"));
  ASSERT_FALSE(s.person.faces.empty());
  const double crown = s.subject.bounds().max.z();
  const SelectionScore sc = score(s, crown - 0.30 + 0.005);
  expectGood(sc);
  // The torso really is in the selection (what the person column counts).
  EXPECT_GT(sc.person_fraction, 0.05);
}

}  // namespace
}  // namespace headscan
