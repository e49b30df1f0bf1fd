// directedHausdorff against distances known in closed form and against
// brute force, on meshes built here.

#include "engine/compare/hausdorff.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/compare/distance.h"
#include "engine/core/error.h"
#include "tests/engine/compare/test_meshes.h"

namespace headscan::compare {
namespace {

constexpr double kTol = 1e-5;

TEST(DirectedHausdorff, ParallelPlanesAreTheirOffsetApart) {
  // A 10 cm grid 4 mm above a wider one, their vertices not over each other.
  TriangleMesh a = test::gridPatch(37, 0.1, 0.004);
  TriangleMesh b = test::gridPatch(50, 0.14);
  for (auto& v : b.vertices)
    v -= Vec3f(0.02f, 0.02f, 0.0f);
  const DirectedHausdorff h = directedHausdorff(a, b, kTol);
  EXPECT_GE(h.distance, 0.004 - 1e-6);
  EXPECT_LE(h.distance, 0.004 + 1e-6);
  // Every point lies at the maximum here, the worst case for the search: the
  // convexity bound settles a piece over one triangle of B at once, and
  // only pieces across B's edges are split further (to about
  // sqrt(2 x 4 mm x tolerance) = 0.3 mm). Measured: 30 queries a vertex.
  EXPECT_LT(h.queries, 60 * a.vertices.size());
}

TEST(DirectedHausdorff, FindsASpikeThatRandomSamplesMiss) {
  TriangleMesh a = test::gridPatch(60, 0.1);
  const int spike = 30 * 61 + 30;
  a.vertices[spike].z() = 0.005f;
  const TriangleMesh b = test::gridPatch(60, 0.1);
  const DirectedHausdorff h = directedHausdorff(a, b, kTol);
  EXPECT_NEAR(h.distance, 0.005, 1e-6);
  EXPECT_NEAR((h.where - a.vertices[spike].cast<double>()).norm(), 0.0, 1e-6);
  // 1000 area-uniform samples on 7200 faces: the spike's six faces hold
  // under 0.1 % of the area, and their samples lie below its tip.
  DistanceParams dp;
  dp.sampling.method = Sampling::Face;
  dp.sampling.samples = 1000;
  dp.both_directions = false;
  dp.per_vertex = false;
  EXPECT_LT(compareMeshes(a, b, dp).a_to_b.stats.max, 0.0045);
}

TEST(DirectedHausdorff, FindsAMaximumInsideAFace) {
  // One large triangle; the other surface is three small triangles at its
  // corners. Every vertex of A lies on B, the farthest point is inside.
  TriangleMesh a;
  a.vertices = {Vec3f(0, 0, 0), Vec3f(0.1f, 0, 0), Vec3f(0.05f, 0.08f, 0)};
  a.faces = {Vec3i(0, 1, 2)};
  TriangleMesh b;
  const float e = 0.002f;
  for (const Vec3f& c : a.vertices) {
    const int k = static_cast<int>(b.vertices.size());
    b.vertices.push_back(c + Vec3f(-e, -e, 0.001f));
    b.vertices.push_back(c + Vec3f(e, -e, 0.001f));
    b.vertices.push_back(c + Vec3f(0, e, 0.001f));
    b.faces.push_back(Vec3i(k, k + 1, k + 2));
  }
  const DirectedHausdorff h = directedHausdorff(a, b, kTol);
  // Brute force on a fine barycentric grid: a lower bound within its
  // spacing (distance is 1-Lipschitz).
  const TriangleIndex index(b);
  const int n = 600;
  double brute = 0;
  const Vec3d p0 = a.vertices[0].cast<double>(), p1 = a.vertices[1].cast<double>(),
              p2 = a.vertices[2].cast<double>();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const Vec3d p = p0 + (p1 - p0) * i / n + (p2 - p0) * j / n;
      brute = std::max(brute, index.closest(p).distance);
    }
  const double spacing = 0.1 / n;
  EXPECT_GT(brute, 0.04);  // far inside, where no vertex is
  EXPECT_LE(brute, h.distance + kTol);
  EXPECT_LE(h.distance, brute + spacing);
}

TEST(DirectedHausdorff, BoundsTheLargestOfManySamplesOnASphere) {
  // A dented sphere against the round one: the distance varies smoothly,
  // the search's answer is at least every sample's.
  TriangleMesh a = icosphere(4, 0.1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> dent(0.0f, 0.003f);
  for (auto& v : a.vertices)
    v *= 1.0f - dent(rng) / 0.1f;
  const TriangleMesh b = icosphere(5, 0.1);
  const DirectedHausdorff h = directedHausdorff(a, b, kTol);
  DistanceParams dp;
  dp.sampling.method = Sampling::Metro;
  dp.sampling.samples = 400000;
  dp.both_directions = false;
  dp.per_vertex = false;
  const double sampled = compareMeshes(a, b, dp).a_to_b.stats.max;
  EXPECT_GE(h.distance + kTol, sampled);
  EXPECT_LT(h.distance, 0.0031);
}

TEST(DirectedHausdorff, BadInputIsNamed) {
  const TriangleMesh a = test::gridPatch(2, 0.1);
  EXPECT_THROW(directedHausdorff(a, a, 0.0), InputError);
  EXPECT_THROW(directedHausdorff(a, a, std::nan("")), InputError);
  EXPECT_THROW(directedHausdorff(TriangleMesh{}, a, kTol), InputError);
  try {
    directedHausdorff(a, TriangleMesh{}, kTol);
    FAIL() << "an empty B was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("B"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace headscan::compare
