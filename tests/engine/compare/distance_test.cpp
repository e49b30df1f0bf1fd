// Distances between meshes: analytic cases (spheres, shifted planes, a mesh
// against a part of itself), the BVH against brute force, and bad input.

#include <gtest/gtest.h>

#include <random>

#include "engine/compare/closest_point.h"
#include "engine/compare/distance.h"
#include "engine/core/error.h"
#include "tests/engine/compare/test_meshes.h"

namespace headscan::compare {
namespace {

using test::gridPatch;
using test::icosphere;

DistanceParams withSampling(Sampling method, std::size_t samples = 0) {
  DistanceParams p;
  p.sampling.method = method;
  p.sampling.samples = samples;
  p.sampling.seed = 7;
  return p;
}

TEST(Distance, SphereAgainstLargerSphereGivesTheRadiusDifference) {
  const double r = 1.0, d = 0.05;
  const TriangleMesh a = icosphere(5, r);
  const TriangleMesh b = icosphere(5, r + d);
  for (Sampling method : {Sampling::Vertex, Sampling::Edge, Sampling::Face, Sampling::Metro}) {
    SCOPED_TRACE(samplingName(method));
    const ComparisonResult res = compareMeshes(a, b, withSampling(method, 50000));
    for (const DistanceStats* s : {&res.a_to_b.stats, &res.b_to_a.stats}) {
      EXPECT_GT(s->samples, 1000u);
      EXPECT_NEAR(s->mean, d, 1e-3 * d);
      EXPECT_NEAR(s->rms, d, 1e-3 * d);
      EXPECT_NEAR(s->min, d, 1e-3 * d);
      EXPECT_NEAR(s->max, d, 1e-3 * d);
    }
    EXPECT_NEAR(res.hausdorff, d, 1e-3 * d);
    EXPECT_NEAR(res.bbox_diagonal_a, 2.0 * r * std::sqrt(3.0), 0.02);
  }
}

TEST(Distance, SignedDistanceIsNegativeInsideAClosedReference) {
  DistanceParams p = withSampling(Sampling::Vertex);
  p.signed_distance = true;
  const ComparisonResult inner = compareMeshes(icosphere(4, 1.0), icosphere(4, 1.1), p);
  ASSERT_TRUE(inner.is_signed);
  ASSERT_EQ(inner.vertex_distance_a.size(), icosphere(4, 1.0).vertices.size());
  // Level 4: the faces round a vertex tilt by about 1.6 degrees, so a vertex
  // is d cos(tilt) from the other sphere, 0.1% short of d.
  for (float v : inner.vertex_distance_a)
    EXPECT_NEAR(v, -0.1, 2e-4);
  const ComparisonResult outer = compareMeshes(icosphere(4, 1.1), icosphere(4, 1.0), p);
  for (float v : outer.vertex_distance_a)
    EXPECT_NEAR(v, 0.1, 2e-4);
  // An open reference has no inside: the distances stay unsigned and a warning says why.
  TriangleMesh open = icosphere(4, 1.1);
  open.faces.pop_back();
  const ComparisonResult unsig = compareMeshes(icosphere(4, 1.0), open, p);
  EXPECT_FALSE(unsig.is_signed);
  ASSERT_FALSE(unsig.warnings.empty());
  EXPECT_NE(unsig.warnings.back().find("not closed"), std::string::npos);
}

TEST(Distance, PlanePatchAgainstShiftedPatch) {
  const double d = 0.0123;
  const TriangleMesh a = gridPatch(40, 0.5, 0.0);
  const TriangleMesh b = gridPatch(40, 0.5, d);
  for (Sampling method : {Sampling::Vertex, Sampling::Face}) {
    const ComparisonResult res = compareMeshes(a, b, withSampling(method, 20000));
    EXPECT_NEAR(res.a_to_b.stats.min, d, 1e-6);
    EXPECT_NEAR(res.a_to_b.stats.max, d, 1e-6);
    EXPECT_NEAR(res.b_to_a.stats.mean, d, 1e-6);
    EXPECT_NEAR(res.hausdorff, d, 1e-6);
  }
  // Shifted sideways by a quarter of the patch as well: the overhang of B
  // finds A's rim, so B->A grows while the overlap keeps the minimum at d.
  TriangleMesh side = gridPatch(40, 0.5, d);
  for (Vec3f& v : side.vertices)
    v.x() += 0.125f;
  const ComparisonResult res = compareMeshes(a, side, withSampling(Sampling::Vertex));
  EXPECT_NEAR(res.a_to_b.stats.min, d, 1e-6);
  EXPECT_NEAR(res.b_to_a.stats.max, std::hypot(0.125, d), 1e-5);
  EXPECT_NEAR(res.a_to_b.stats.max, std::hypot(0.125, d), 1e-5);
}

TEST(Distance, MeshAgainstASubsetOfItself) {
  const TriangleMesh whole = icosphere(4, 1.0);
  TriangleMesh half = whole;
  half.faces.clear();
  for (const Vec3i& f : whole.faces) {
    const Vec3f c = (whole.vertices[f[0]] + whole.vertices[f[1]] + whole.vertices[f[2]]) / 3.0f;
    if (c.z() > 0.0f) half.faces.push_back(f);
  }
  DistanceParams p = withSampling(Sampling::Face, 20000);
  p.per_vertex = false;
  const ComparisonResult res = compareMeshes(half, whole, p);
  EXPECT_LT(res.a_to_b.stats.max, 1e-6);  // every part of the half lies on the whole
  // The south pole of the whole is about sqrt(2) from the rim of the half.
  EXPECT_NEAR(res.b_to_a.stats.max, std::sqrt(2.0), 0.03);
  EXPECT_GT(res.b_to_a.stats.mean, 0.2);
  EXPECT_NEAR(res.hausdorff, res.b_to_a.stats.max, 0.0);
  EXPECT_EQ(res.b_to_a.stats.samples, 20000u);
}

TEST(Distance, BvhClosestPointEqualsBruteForce) {
  TriangleMesh mesh = icosphere(3, 1.0);
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  for (Vec3f& v : mesh.vertices)
    v += Vec3f(noise(rng), noise(rng), noise(rng));
  const TriangleIndex index(mesh);
  std::uniform_real_distribution<double> box(-2.0, 2.0);
  for (int i = 0; i < 500; ++i) {
    const Vec3d p(box(rng), box(rng), box(rng));
    double best = std::numeric_limits<double>::infinity();
    for (const Vec3i& f : mesh.faces) {
      const auto tp = detail::closestOnTriangle(p, mesh.vertices[f[0]].cast<double>(),
                                                mesh.vertices[f[1]].cast<double>(),
                                                mesh.vertices[f[2]].cast<double>());
      best = std::min(best, (tp.point - p).norm());
    }
    const TriangleIndex::Hit hit = index.closest(p);
    ASSERT_GE(hit.face, 0);
    EXPECT_NEAR(hit.distance, best, 1e-9);
    EXPECT_NEAR((hit.point - p).norm(), hit.distance, 1e-9);
  }
}

TEST(Distance, MaxDistanceIgnoresFarSamplesAsMeshLabDoes) {
  const TriangleMesh a = gridPatch(10, 1.0, 0.0);
  TriangleMesh b = gridPatch(10, 1.0, 0.0);
  for (Vec3f& v : b.vertices) {
    if (v.x() > 0.55f) v.z() = 0.5f;  // lift part of B
  }
  DistanceParams p = withSampling(Sampling::Vertex);
  p.max_distance = 0.2;
  const ComparisonResult res = compareMeshes(a, b, p);
  EXPECT_GT(res.a_to_b.stats.ignored, 0u);
  EXPECT_LE(res.a_to_b.stats.max, 0.2);
  EXPECT_EQ(res.a_to_b.stats.samples + res.a_to_b.stats.ignored, a.vertices.size());
}

TEST(Distance, HistogramCountsEverySample) {
  const ComparisonResult res =
      compareMeshes(icosphere(3, 1.0), gridPatch(10, 1.0, 0.0), withSampling(Sampling::Vertex));
  std::size_t total = 0;
  for (std::size_t c : res.a_to_b.histogram.counts)
    total += c;
  EXPECT_EQ(total, res.a_to_b.stats.samples);
  EXPECT_EQ(res.a_to_b.histogram.counts.size(), 32u);
  EXPECT_NEAR(res.a_to_b.histogram.bin_width * 32, res.a_to_b.stats.max, 1e-9);
}

TEST(Distance, EmptyMeshIsAClearError) {
  const TriangleMesh empty;
  try {
    compareMeshes(empty, icosphere(2));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "A");
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos);
  }
  EXPECT_THROW(compareMeshes(icosphere(2), empty), InputError);
}

TEST(Distance, NanCoordinateIsAClearError) {
  TriangleMesh b = icosphere(2);
  b.vertices[5].y() = std::numeric_limits<float>::quiet_NaN();
  try {
    compareMeshes(icosphere(2), b);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "B");
    EXPECT_NE(std::string(e.what()).find("vertex 5"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos);
  }
}

TEST(Distance, DegenerateTrianglesAreReportedAndSkipped) {
  // Only degenerate faces: nothing to measure against.
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  flat.faces = {{0, 1, 2}, {1, 2, 3}, {0, 0, 1}};
  try {
    compareMeshes(icosphere(2), flat);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("degenerate"), std::string::npos);
  }
  // A few among good faces: warned about, and the distance is unchanged.
  TriangleMesh b = icosphere(3, 1.1);
  b.faces.push_back({0, 0, 1});
  b.faces.push_back({2, 2, 2});
  const ComparisonResult res = compareMeshes(icosphere(3, 1.0), b, withSampling(Sampling::Vertex));
  ASSERT_FALSE(res.warnings.empty());
  EXPECT_NE(res.warnings.front().find("2 zero-area faces"), std::string::npos);
  EXPECT_NEAR(res.a_to_b.stats.mean, 0.1, 1e-3);
}

TEST(Distance, FaceIndexOutOfRangeIsAClearError) {
  TriangleMesh b = icosphere(1);
  b.faces.push_back({0, 1, 999});
  EXPECT_THROW(compareMeshes(icosphere(1), b), InputError);
}

class CancelAtOnce : public ProgressSink {
 public:
  void report(double, std::string_view) override {}
  bool cancelled() const override { return true; }
};

TEST(Distance, CancelStopsTheWork) {
  CancelAtOnce sink;
  EXPECT_THROW(compareMeshes(icosphere(4), icosphere(4, 1.1), {}, Progress(&sink)), Cancelled);
}

}  // namespace
}  // namespace headscan::compare
