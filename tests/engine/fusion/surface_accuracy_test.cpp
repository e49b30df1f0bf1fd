// The accuracy metric's support cut (a table ring round the subject's base
// is not the subject) and its maximum (the farthest point, not sample).
#include <gtest/gtest.h>

#include <limits>

#include "engine/fusion/reconstruction.h"
#include "engine/meshing/primitives.h"

namespace headscan::fusion {
namespace {

struct Scene {
  TriangleMesh subject;         // a ball resting on the table top z = 0.75
  TriangleMesh reconstruction;  // the ball 0.5 mm too large, and the table round it
  AxisBox region;
};

Scene ballOnTable() {
  Scene s;
  const double r = 0.08, table = 0.75;
  const Vec3d centre(0, 0, table + r);
  s.subject = icosphere(5, r, centre);
  s.reconstruction = icosphere(5, r + 0.0005, centre);
  s.reconstruction.append(
      heightFieldGrid(81, 0.005, {-0.2, -0.2}, [table](double, double) { return table; }));
  s.region.extend(Eigen::Vector3d(-0.25, -0.25, table - 0.05));
  s.region.extend(Eigen::Vector3d(0.25, 0.25, table + 0.3));
  return s;
}

TEST(SurfaceAccuracy, TableRingNearTheBaseCountsWithoutTheSupportCut) {
  const Scene s = ballOnTable();
  const SurfaceAccuracy acc =
      surfaceAccuracy(s.reconstruction, s.subject, s.subject, s.region, 0.02);
  // The table within 2 cm of the ball lies up to about 2 cm from its surface.
  EXPECT_GT(acc.max_m, 0.01);
  EXPECT_GT(acc.max_reconstruction_to_truth_m, 0.01);
}

TEST(SurfaceAccuracy, SupportCutLeavesTheSubjectsOwnError) {
  const Scene s = ballOnTable();
  const SurfaceAccuracy with_table = surfaceAccuracy(s.reconstruction, s.subject, s.subject,
                                                     s.region, 0.02, Pose::Identity(), 0.75);
  EXPECT_NEAR(with_table.mean_m, 0.0005, 0.0001);
  // The cut keeps whole faces, so the two rims at the cut differ by up to an
  // edge of the ball's mesh (about 3 mm here): the max is the rim, never the table.
  EXPECT_LT(with_table.max_m, 0.0035);
  // The same figures as a reconstruction that never had the table.
  const TriangleMesh ball_only = icosphere(5, 0.0805, Vec3d(0, 0, 0.83));
  const SurfaceAccuracy without_table =
      surfaceAccuracy(ball_only, s.subject, s.subject, s.region, 0.02, Pose::Identity(), 0.75);
  EXPECT_NEAR(with_table.mean_m, without_table.mean_m, 2e-5);
  EXPECT_NEAR(with_table.max_m, without_table.max_m, 1e-4);
}

TEST(SurfaceAccuracy, SupportCutIsAHeightInTheGroundTruthsWorld) {
  // The reconstruction's frame is 3 cm higher than the truth's: the cut
  // follows the alignment, not the reconstruction's own z.
  Scene s = ballOnTable();
  for (Vec3f& v : s.reconstruction.vertices)
    v.z() += 0.03f;
  s.region.min.z() += 0.03;
  s.region.max.z() += 0.03;
  Pose T_truth_rec = Pose::Identity();
  T_truth_rec.translation() = Eigen::Vector3d(0, 0, -0.03);
  const SurfaceAccuracy acc =
      surfaceAccuracy(s.reconstruction, s.subject, s.subject, s.region, 0.02, T_truth_rec, 0.75);
  EXPECT_NEAR(acc.mean_m, 0.0005, 0.0001);
  EXPECT_LT(acc.max_m, 0.0035);
}

TEST(SurfaceAccuracy, MaxIsTheFarthestPointNotTheFarthestSample) {
  // One vertex of the 0.5 mm too large ball pushed 4 mm further out: its six
  // faces hold under 0.01 % of the area, so few of the 200k samples land near
  // its tip, but the max is the tip, in both the total and its direction.
  Scene s = ballOnTable();
  TriangleMesh ball = icosphere(5, 0.0805, Vec3d(0, 0, 0.83));
  std::size_t top = 0;
  for (std::size_t i = 0; i < ball.vertices.size(); ++i)
    if (ball.vertices[i].z() > ball.vertices[top].z()) top = i;
  const Vec3d c(0, 0, 0.83);
  const Vec3d tip = c + (ball.vertices[top].cast<double>() - c).normalized() * 0.0845;
  ball.vertices[top] = tip.cast<float>();
  const SurfaceAccuracy acc =
      surfaceAccuracy(ball, s.subject, s.subject, s.region, 0.02, Pose::Identity(), 0.75);
  // The tip lies 4.5 mm out from the ball of radius 8 cm, less the chord's
  // sag of the subject's faces there (under 0.05 mm).
  EXPECT_NEAR(acc.max_m, 0.0045, 0.00006);
  EXPECT_EQ(acc.max_m, acc.max_reconstruction_to_truth_m);
  EXPECT_LT((acc.worst_point_m - tip).norm(), 1e-6);
  EXPECT_NEAR(acc.mean_m, 0.0005, 0.0001);
}

}  // namespace
}  // namespace headscan::fusion
