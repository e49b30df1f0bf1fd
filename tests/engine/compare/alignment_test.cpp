// Alignment: Umeyama in closed form, then ICP on a real head scan moved by a
// known rotation and translation (and unit change) must come back.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/compare/alignment.h"
#include "engine/compare/distance.h"
#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "tests/engine/compare/test_meshes.h"
#include "tests/support/test_support.h"

namespace headscan::compare {
namespace {

constexpr double kDeg = M_PI / 180.0;

Similarity knownMotion(double scale) {
  Similarity t;
  t.scale = scale;
  t.rotation = Eigen::AngleAxisd(10.0 * kDeg, Eigen::Vector3d(0.3, 1.0, 0.2).normalized())
                   .toRotationMatrix();
  t.translation = Eigen::Vector3d(30.0, -40.0, 0.0) * scale;  // 50 mm, in A's units
  return t;
}

// Nefertiti is in millimetres at true scale (data README).
TriangleMesh nefertiti() {
  return readMesh(test::dataDir() / "heads" / "nefertiti-nefertitihack-lowres.obj");
}

void expectRecovers(const Similarity& found, const Similarity& truth, double mm_in_b) {
  const Similarity error = found * truth;  // identity when found = truth^-1
  EXPECT_LT(error.angle() / kDeg, 0.1);
  const Similarity inverse = truth.inverse();
  EXPECT_LT((found.translation - inverse.translation).norm(), 0.1 * mm_in_b);
  EXPECT_NEAR(found.scale / inverse.scale, 1.0, 1e-4);
}

TEST(Umeyama, RecoversASimilarityFromPointPairs) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Similarity truth = knownMotion(2.5);
  std::vector<Eigen::Vector3d> from, to;
  for (int i = 0; i < 6; ++i) {
    from.emplace_back(u(rng), u(rng), u(rng));
    to.push_back(truth.apply(from.back()));
  }
  const Similarity s = umeyama(from, to, true);
  EXPECT_NEAR(s.scale, 2.5, 1e-9);
  EXPECT_LT((s.rotation - truth.rotation).norm(), 1e-9);
  EXPECT_LT((s.translation - truth.translation).norm(), 1e-9);
  // Without scale it still finds the rotation.
  EXPECT_LT((umeyama(from, to, false).rotation - truth.rotation).norm(), 1e-9);
}

TEST(Umeyama, TooFewOrCollinearPairsAreClearErrors) {
  EXPECT_THROW(umeyama({{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {1, 0, 0}}, false), InputError);
  try {
    umeyama({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, false);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("collinear"), std::string::npos);
  }
}

TEST(Alignment, IcpRecoversTenDegreesAndFiveCentimetresOfARealHead) {
  const TriangleMesh b = nefertiti();
  TriangleMesh a = b;
  const Similarity truth = knownMotion(1.0);
  applySimilarity(a, truth);
  const AlignResult r = alignMeshes(a, b);
  EXPECT_TRUE(r.converged);
  expectRecovers(r.transform, truth, 1.0);
  EXPECT_LT(r.rms_point_to_point, 0.01);  // mm
}

TEST(Alignment, IcpRecoversMetresAgainstMillimetresWithScale) {
  const TriangleMesh b = nefertiti();
  TriangleMesh a = b;
  const Similarity truth = knownMotion(0.001);
  applySimilarity(a, truth);
  AlignParams p;
  p.scale = true;
  const AlignResult r = alignMeshes(a, b, p);
  EXPECT_NEAR(r.transform.scale, 1000.0, 0.1);
  expectRecovers(r.transform, truth, 1.0);
}

TEST(Alignment, PointPairsThenTrimmedIcpAlignAPartialScan) {
  // A is the front half of the head only (a partial scan), moved; trimming
  // keeps ICP on the overlap.
  const TriangleMesh b = nefertiti();
  const AxisBox box = b.bounds();
  TriangleMesh a = b;
  a.faces.clear();
  for (const Vec3i& f : b.faces) {
    if (b.vertices[f[0]].z() > box.center().z()) a.faces.push_back(f);
  }
  const Similarity truth = knownMotion(1.0);
  applySimilarity(a, truth);
  AlignParams p;
  p.coarse = CoarseAlignment::PointPairs;
  std::mt19937 rng(5);
  for (int i = 0; i < 4; ++i) {
    const Vec3i& f =
        a.faces[std::uniform_int_distribution<std::size_t>(0, a.faces.size() - 1)(rng)];
    const Eigen::Vector3d pb = b.vertices[f[0]].cast<double>();
    // Picked by hand: a couple of millimetres off.
    const Eigen::Vector3d pa = truth.apply(pb + Eigen::Vector3d(1.5, -1.0, 2.0));
    p.point_pairs.emplace_back(pa, pb);
  }
  const AlignResult r = alignMeshes(a, b, p);
  EXPECT_EQ(r.coarse, "point-pairs");
  expectRecovers(r.transform, truth, 1.0);
}

TEST(Alignment, BadParamsAreClearErrors) {
  const TriangleMesh s = test::icosphere(2);
  AlignParams p;
  p.trim_fraction = 0.0;
  EXPECT_THROW(alignMeshes(s, s, p), InputError);
  p = {};
  p.coarse = CoarseAlignment::PointPairs;  // no pairs given
  EXPECT_THROW(alignMeshes(s, s, p), InputError);
  EXPECT_THROW(alignMeshes(TriangleMesh{}, s), InputError);
}

TEST(Similarity, ComposesAndInverts) {
  const Similarity t = knownMotion(3.0);
  const Eigen::Vector3d x(0.1, 0.2, 0.3);
  EXPECT_LT((t.inverse().apply(t.apply(x)) - x).norm(), 1e-12);
  EXPECT_LT(((t * t).apply(x) - t.apply(t.apply(x))).norm(), 1e-9);
  EXPECT_NEAR(t.angle(), 10.0 * kDeg, 1e-12);
}

}  // namespace
}  // namespace headscan::compare
