#include "engine/fusion/fusion_params.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "engine/core/error.h"

namespace headscan::fusion {
namespace {

TEST(FusionParams, DefaultsAreTheIssueAndTheMeasuredPoseFusion) {
  const FusionParams p;
  EXPECT_EQ(p.validate(), "");
  EXPECT_EQ(p.volume.resolution, 256);
  EXPECT_DOUBLE_EQ(p.volume.voxel_size_m, 0.002);
  // The hardware motion as a prior inside ICP, no absolute blend afterwards
  // (docs/fusion.md: measured better than the paper's 0.8 / 0.2).
  EXPECT_TRUE(p.pose.use_hardware);
  EXPECT_TRUE(p.pose.prior_in_icp);
  EXPECT_DOUBLE_EQ(p.pose.hardware_weight, 0.0);
  // Holes closed where measured, up to a crown's size, within the sensor's
  // 75-degree limit (docs/fusion.md, "Measured hole filling").
  EXPECT_DOUBLE_EQ(p.fill.max_hole_m, 0.12);
  EXPECT_DOUBLE_EQ(p.fill.max_incidence_deg, 75.0);
  // 256^3 voxels of 4 bytes: 64 MiB, within the 150 MB budget.
  EXPECT_LE(256.0 * 256 * 256 * 4, 150e6);
}

TEST(FusionParams, RoundTripsThroughJson) {
  FusionParams p;
  p.volume.voxel_size_m = 0.003;
  p.volume.origin_m = Eigen::Vector3d(0.1, -0.2, 0.9);
  p.icp.iterations[2] = 7;
  p.pose.mode = BlendMode::Relative;
  p.pose.icp_weight = 0.6;
  p.pose.prior_in_icp = false;
  p.pose.prior_sigma_translation_m = 0.01;
  p.pose.prior_sigma_scale = 1.5;
  p.pose.absolute_prior_scale = 0.7;
  p.pose.absolute_prior_tilt = true;
  p.icp.huber_delta_m = 0.004;
  p.filter.edge_keep_near = 0.5;
  p.filter.edge_near_min_gap = 2.5;
  p.filter.edge_near_weight = 0.5;
  p.fill.max_hole_m = 0.05;
  p.fill.tolerance_m = 0.003;
  p.fill.max_incidence_deg = 70;
  p.fill.min_frames = 2;
  const FusionParams q = FusionParams::fromJson(p.toJson(), "test");
  EXPECT_EQ(q.toJson(), p.toJson());
  EXPECT_TRUE(q.volume.origin_m.isApprox(p.volume.origin_m));
  // An unplaced volume stays unplaced.
  const FusionParams r = FusionParams::fromJson(FusionParams().toJson(), "test");
  EXPECT_FALSE(r.volume.origin_m.allFinite());
}

// The parameters in `j` are rejected with an InputError whose message names
// `source` and every one of `names` (the field).
void expectRejected(const nlohmann::json& j, const std::string& source,
                    std::initializer_list<const char*> names) {
  try {
    FusionParams::fromJson(j, source);
    ADD_FAILURE() << "accepted: " << j.dump();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(source), std::string::npos) << what;
    for (const char* name : names)
      EXPECT_NE(what.find(name), std::string::npos) << what;
  }
}

TEST(FusionParams, BadFieldsNameTheField) {
  expectRejected({{"volume", {{"resolution", 100}}}}, "manifest.json", {"volume.resolution"});
  EXPECT_THROW(FusionParams::fromJson({{"icp", {{"max_distance_m", "far"}}}}, "m"), InputError);
  EXPECT_THROW(FusionParams::fromJson({{"pose", {{"mode", "sideways"}}}}, "m"), InputError);
  EXPECT_THROW(FusionParams::fromJson({{"pose", {{"prior_sigma_rotation_deg", 0}}}}, "m"),
               InputError);
  EXPECT_THROW(FusionParams::fromJson({{"icp", {{"huber_delta_m", -1}}}}, "m"), InputError);
  expectRejected({{"pose", {{"prior_sigma_scale", -1}}}}, "--params", {"pose.prior_sigma_scale"});
  expectRejected({{"pose", {{"absolute_prior_scale", -0.1}}}}, "--params",
                 {"pose.absolute_prior_scale"});
  EXPECT_THROW(FusionParams::fromJson({{"pose", {{"icp_weight", 0}, {"hardware_weight", 0}}}}, "m"),
               InputError);
  expectRejected({{"filter", {{"edge_keep_near", -1}}}}, "--params", {"filter.edge_keep_near"});
  expectRejected({{"filter", {{"edge_near_min_gap", -0.5}}}}, "--params",
                 {"filter.edge_near_min_gap"});
  for (const double w : {0.0, 1.5})
    expectRejected({{"filter", {{"edge_near_weight", w}}}}, "--params",
                   {"filter.edge_near_weight"});
  for (const double m : {-0.01, 2.0})
    expectRejected({{"fill", {{"max_hole_m", m}}}}, "--params", {"fill.max_hole_m"});
  expectRejected({{"fill", {{"tolerance_m", 0}}}}, "--params", {"fill.tolerance_m"});
  for (const double a : {0.0, 91.0})
    expectRejected({{"fill", {{"max_incidence_deg", a}}}}, "--params", {"fill.max_incidence_deg"});
  expectRejected({{"fill", {{"min_frames", 0}}}}, "--params", {"fill.min_frames"});
  // 0 turns the filling off and is valid.
  EXPECT_EQ(FusionParams::fromJson({{"fill", {{"max_hole_m", 0}}}}, "--params").fill.max_hole_m,
            0.0);
}

}  // namespace
}  // namespace headscan::fusion
