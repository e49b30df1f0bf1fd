// Metro-style sampling: counts, reproducibility, samples lie on the surface.

#include <gtest/gtest.h>

#include <set>

#include "engine/compare/distance.h"
#include "engine/compare/sampling.h"
#include "engine/core/error.h"
#include "tests/engine/compare/test_meshes.h"

namespace headscan::compare {
namespace {

TEST(Sampling, VertexTakesAllOrADistinctSubset) {
  const TriangleMesh mesh = test::icosphere(3);
  SamplingParams p;
  p.method = Sampling::Vertex;
  EXPECT_EQ(sampleSurface(mesh, p).points.size(), mesh.vertices.size());
  p.samples = mesh.vertices.size() * 2;  // more than there are: all of them, as MeshLab
  EXPECT_EQ(sampleSurface(mesh, p).points.size(), mesh.vertices.size());
  p.samples = 100;
  const SurfaceSamples s = sampleSurface(mesh, p);
  ASSERT_EQ(s.points.size(), 100u);
  EXPECT_EQ(std::set<int>(s.vertex.begin(), s.vertex.end()).size(), 100u);
  for (std::size_t i = 0; i < s.points.size(); ++i)
    EXPECT_EQ(s.points[i], mesh.vertices[s.vertex[i]].cast<double>());
}

TEST(Sampling, SameSeedSameSamplesOtherSeedOthers) {
  const TriangleMesh mesh = test::icosphere(3);
  SamplingParams p;
  p.method = Sampling::Face;
  p.samples = 1000;
  p.seed = 11;
  const auto a = sampleSurface(mesh, p).points;
  const auto b = sampleSurface(mesh, p).points;
  EXPECT_EQ(a, b);
  p.seed = 12;
  EXPECT_NE(a, sampleSurface(mesh, p).points);
}

TEST(Sampling, EdgeAndFaceSamplesLieOnTheSurfaceInTheAskedNumber) {
  const TriangleMesh mesh = test::icosphere(3);
  const TriangleIndex index(mesh);
  for (Sampling method : {Sampling::Edge, Sampling::Face}) {
    SamplingParams p;
    p.method = method;
    p.samples = 5000;
    const SurfaceSamples s = sampleSurface(mesh, p);
    // Edge counts are exact in expectation only.
    EXPECT_NEAR(static_cast<double>(s.points.size()), 5000.0,
                method == Sampling::Edge ? 150.0 : 0.0);
    for (const Vec3d& q : s.points)
      EXPECT_LT(index.closest(q).distance, 1e-6);
  }
}

TEST(Sampling, FaceSamplesFollowArea) {
  // Two squares, the second four times the area: it gets about 4/5 of the samples.
  TriangleMesh mesh = test::gridPatch(1, 1.0);
  TriangleMesh big = test::gridPatch(1, 2.0, 5.0);
  mesh.append(big);
  SamplingParams p;
  p.method = Sampling::Face;
  p.samples = 20000;
  std::size_t on_big = 0;
  for (const Vec3d& q : sampleSurface(mesh, p).points)
    on_big += q.z() > 1.0;
  EXPECT_NEAR(static_cast<double>(on_big) / 20000.0, 0.8, 0.01);
}

TEST(Sampling, MetroTakesVerticesEdgesAndFaces) {
  const TriangleMesh mesh = test::icosphere(2);
  SamplingParams p;
  p.method = Sampling::Metro;
  p.samples = 2000;
  const SurfaceSamples s = sampleSurface(mesh, p);
  std::size_t vertices = 0;
  for (int v : s.vertex)
    vertices += v >= 0;
  EXPECT_EQ(vertices, mesh.vertices.size());
  EXPECT_NEAR(static_cast<double>(s.points.size() - vertices), 2000.0, 100.0);
}

TEST(Sampling, NamesRoundTripAndUnknownIsAnError) {
  for (Sampling m : {Sampling::Vertex, Sampling::Edge, Sampling::Face, Sampling::Metro})
    EXPECT_EQ(parseSampling(samplingName(m)), m);
  EXPECT_THROW(parseSampling("montecarlo", "--sampling"), InputError);
}

}  // namespace
}  // namespace headscan::compare
