// icosphere: counts, closed genus-0 manifold, outward, vertices on the
// sphere, area and volume approaching the sphere's, bad arguments refused.

#include "engine/meshing/primitives.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "tests/engine/meshing/mesh_topology.h"

namespace headscan {
namespace {

TEST(Icosphere, CountsAndTopologyAtEveryLevel) {
  for (int n = 0; n <= 4; ++n) {
    const TriangleMesh m = icosphere(n);
    const std::size_t p = std::size_t(1) << (2 * n);  // 4^n
    EXPECT_EQ(m.vertices.size(), 10 * p + 2) << n;
    EXPECT_EQ(m.faces.size(), 20 * p) << n;
    const test::Topology t = test::computeTopology(m);
    EXPECT_TRUE(t.closedManifold()) << n;
    EXPECT_EQ(t.euler, 2) << n;  // genus 0
    EXPECT_EQ(t.components, 1u) << n;
    EXPECT_EQ(t.degenerate_faces, 0u) << n;
    EXPECT_EQ(t.unused_vertices, 0u) << n;
    EXPECT_GT(t.volume, 0.0) << n;  // outward
  }
}

TEST(Icosphere, VerticesLieOnTheSphereAndAreaVolumeConverge) {
  const double r = 0.37;
  const Vec3d c(1.0, -2.0, 0.5);
  double previous_gap = 1.0;
  for (int n = 1; n <= 5; ++n) {
    const TriangleMesh m = icosphere(n, r, c);
    for (const Vec3f& v : m.vertices)
      ASSERT_NEAR((v.cast<double>() - c).norm(), r, 1e-6) << n;
    const test::Topology t = test::computeTopology(m);
    const double sphere_volume = 4.0 / 3.0 * M_PI * r * r * r;
    // Inscribed: a little less area and volume, the gap shrinking about 4x a level.
    EXPECT_LT(t.volume, sphere_volume) << n;
    EXPECT_LT(t.area, 4.0 * M_PI * r * r) << n;
    const double gap = 1.0 - t.volume / sphere_volume;
    EXPECT_LT(gap, previous_gap / 3.0) << n;
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 2e-3);  // level 5: within 0.2% of the sphere's volume
}

TEST(Icosphere, BadArgumentsAreRefused) {
  EXPECT_THROW(icosphere(-1), InputError);
  EXPECT_THROW(icosphere(11), InputError);
  EXPECT_THROW(icosphere(2, 0.0), InputError);
  EXPECT_THROW(icosphere(2, -1.0), InputError);
  EXPECT_THROW(icosphere(2, std::nan("")), InputError);
  EXPECT_THROW(icosphere(2, 1.0, Vec3d(0.0, INFINITY, 0.0)), InputError);
}

}  // namespace
}  // namespace headscan

namespace headscan {
namespace {

TEST(HeightFieldGrid, CountsHeightsAndUpwardWinding) {
  const TriangleMesh m =
      heightFieldGrid(4, 0.5, {1.0, -1.0}, [](double x, double y) { return x + 2 * y; });
  ASSERT_EQ(m.vertices.size(), 16u);
  ASSERT_EQ(m.faces.size(), 18u);
  EXPECT_FLOAT_EQ(m.vertices[5].x(), 1.5f);
  EXPECT_FLOAT_EQ(m.vertices[5].y(), -0.5f);
  EXPECT_FLOAT_EQ(m.vertices[5].z(), 0.5f);
  const TriangleMesh flat = heightFieldGrid(3, 1.0, {0, 0}, [](double, double) { return 0.0; });
  for (const Vec3i& f : flat.faces) {
    const Vec3f n = (flat.vertices[f[1]] - flat.vertices[f[0]])
                        .cross(flat.vertices[f[2]] - flat.vertices[f[0]]);
    EXPECT_GT(n.z(), 0.0f);
  }
  EXPECT_THROW(heightFieldGrid(1, 1.0, {0, 0}, [](double, double) { return 0.0; }), InputError);
  EXPECT_THROW(heightFieldGrid(3, 0.0, {0, 0}, [](double, double) { return 0.0; }), InputError);
}

}  // namespace
}  // namespace headscan
