// Marching cubes on analytic fields: a sphere's and a torus's signed distance
// (closed, right genus, right area and volume, outward), random noise (every
// ambiguous case, still manifold), a validity mask (open only where masked),
// and every one of the 256 cell configurations on its own.

#include "engine/meshing/marching_cubes.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <functional>
#include <random>

#include "engine/core/error.h"
#include "tests/engine/meshing/mesh_topology.h"

namespace headscan {
namespace {

struct Field {
  Eigen::Vector3i dims;
  Eigen::Vector3d origin;
  double voxel;
  std::vector<float> values;
  std::vector<std::uint8_t> valid;
  ScalarGridView view() const {
    ScalarGridView v;
    v.dims = dims;
    v.origin = origin;
    v.voxel = voxel;
    v.values = values.data();
    v.valid = valid.empty() ? nullptr : valid.data();
    return v;
  }
};

Field sample(const Eigen::Vector3i& dims, const Eigen::Vector3d& origin, double voxel,
             const std::function<double(const Eigen::Vector3d&)>& f) {
  Field field{dims, origin, voxel, {}, {}};
  field.values.resize(static_cast<std::size_t>(dims.prod()));
  for (int z = 0; z < dims.z(); ++z)
    for (int y = 0; y < dims.y(); ++y)
      for (int x = 0; x < dims.x(); ++x)
        field.values[static_cast<std::size_t>(x + dims.x() * (y + dims.y() * z))] =
            static_cast<float>(f(origin + voxel * Eigen::Vector3d(x, y, z)));
  return field;
}

Field sphereField(double radius, double voxel, const Eigen::Vector3d& centre) {
  const int n = static_cast<int>(std::ceil(2.0 * (radius + 3 * voxel) / voxel)) + 1;
  // An origin off the lattice of the centre so samples do not sit symmetrically.
  const Eigen::Vector3d origin = centre - Eigen::Vector3d::Constant(radius + 3 * voxel) +
                                 Eigen::Vector3d(0.13, 0.29, 0.41) * voxel;
  return sample(Eigen::Vector3i::Constant(n), origin, voxel,
                [&](const Eigen::Vector3d& p) { return (p - centre).norm() - radius; });
}

TEST(MarchingCubes, SphereIsClosedWithRightAreaVolumeAndOutwardNormals) {
  const double r = 0.1;
  const Eigen::Vector3d c(0.02, -0.03, 0.05);
  const Field field = sphereField(r, 0.004, c);
  const TriangleMesh mesh = marchingCubes(field.view());
  ASSERT_FALSE(mesh.empty());
  const auto t = test::computeTopology(mesh);
  EXPECT_EQ(t.boundary_edges, 0u);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
  EXPECT_EQ(t.misoriented_edges, 0u);
  EXPECT_EQ(t.degenerate_faces, 0u);
  EXPECT_EQ(t.unused_vertices, 0u);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler, 2);
  EXPECT_NEAR(t.area, 4.0 * M_PI * r * r, 0.01 * 4.0 * M_PI * r * r);
  const double v = 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(t.volume, v, 0.01 * v);  // positive: the faces point outwards
  // Every face normal and every vertex normal points away from the centre.
  ASSERT_TRUE(mesh.hasNormals());
  std::size_t inward = 0;
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d a = mesh.vertices[f[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[f[1]].cast<double>();
    const Eigen::Vector3d cc = mesh.vertices[f[2]].cast<double>();
    if ((b - a).cross(cc - a).dot((a + b + cc) / 3.0 - c) <= 0) ++inward;
  }
  EXPECT_EQ(inward, 0u);
  double worst = 1.0;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d radial = (mesh.vertices[i].cast<double>() - c).normalized();
    worst = std::min(worst, radial.dot(mesh.normals[i].cast<double>()));
    // Vertices lie on the sphere to a small fraction of a voxel.
    EXPECT_NEAR((mesh.vertices[i].cast<double>() - c).norm(), r, 0.1 * field.voxel);
  }
  EXPECT_GT(worst, 0.99);
}

TEST(MarchingCubes, TorusHasGenusOne) {
  const double R = 0.3, rr = 0.1;
  const Field field = sample(Eigen::Vector3i(90, 90, 32), Eigen::Vector3d(-0.445, -0.445, -0.155),
                             0.01, [&](const Eigen::Vector3d& p) {
                               const double q = std::hypot(p.x(), p.y()) - R;
                               return std::hypot(q, p.z()) - rr;
                             });
  const TriangleMesh mesh = marchingCubes(field.view());
  const auto t = test::computeTopology(mesh);
  EXPECT_TRUE(t.closedManifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler, 0);
  const double area = 4.0 * M_PI * M_PI * R * rr;
  EXPECT_NEAR(t.area, area, 0.01 * area);
}

// Noise exercises every configuration and both outcomes of each ambiguous
// face; the surface must still be manifold and consistently oriented, and
// open only where it meets the grid's border.
TEST(MarchingCubes, RandomNoiseStaysManifold) {
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    Field field{Eigen::Vector3i(17, 19, 23), Eigen::Vector3d::Zero(), 1.0, {}, {}};
    field.values.resize(static_cast<std::size_t>(field.dims.prod()));
    for (auto& v : field.values)
      v = u(rng);
    const TriangleMesh mesh = marchingCubes(field.view(), {0.0f, false});
    const auto t = test::computeTopology(mesh);
    EXPECT_EQ(t.non_manifold_edges, 0u) << seed;
    EXPECT_EQ(t.non_manifold_vertices, 0u) << seed;
    EXPECT_EQ(t.misoriented_edges, 0u) << seed;
    EXPECT_EQ(t.degenerate_faces, 0u) << seed;
    EXPECT_GT(t.boundary_edges, 0u);
    auto onBorder = [&](int v) {
      const Eigen::Vector3f p = mesh.vertices[v];
      for (int a = 0; a < 3; ++a)
        if (p[a] == 0.0f || p[a] == float(field.dims[a] - 1)) return true;
      return false;
    };
    for (auto [a, b] : t.boundary) {
      EXPECT_TRUE(onBorder(a) && onBorder(b)) << "open edge inside the grid, seed " << seed;
    }
  }
}

// Each configuration alone in the middle of an all-outside grid is a closed
// surface, whatever the corner magnitudes say about its ambiguous faces.
TEST(MarchingCubes, EveryConfigurationIsClosed) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> mag(0.05f, 1.0f);
  for (int config = 1; config < 256; ++config) {
    for (int trial = 0; trial < 8; ++trial) {
      Field field{
          Eigen::Vector3i(4, 4, 4), Eigen::Vector3d::Zero(), 1.0, std::vector<float>(64, 1.0f), {}};
      for (int c = 0; c < 8; ++c) {
        const int x = 1 + (c & 1), y = 1 + ((c >> 1) & 1), z = 1 + ((c >> 2) & 1);
        const float m = mag(rng);
        field.values[static_cast<std::size_t>(x + 4 * (y + 4 * z))] = (config >> c) & 1 ? -m : m;
      }
      const TriangleMesh mesh = marchingCubes(field.view(), {0.0f, false});
      const auto t = test::computeTopology(mesh);
      ASSERT_TRUE(t.closedManifold()) << "config " << config << " trial " << trial;
      EXPECT_EQ(t.degenerate_faces, 0u);
      EXPECT_GT(t.volume, 0.0) << "config " << config;
    }
  }
}

TEST(MarchingCubes, MaskLeavesSurfaceOpenOnlyWhereMasked) {
  const double r = 0.1;
  Field field = sphereField(r, 0.005, Eigen::Vector3d::Zero());
  field.valid.assign(field.values.size(), 1);
  // Mask out the samples beyond x = 0.05: the cap there disappears.
  const double cut = 0.05;
  for (int z = 0; z < field.dims.z(); ++z)
    for (int y = 0; y < field.dims.y(); ++y)
      for (int x = 0; x < field.dims.x(); ++x)
        if (field.origin.x() + field.voxel * x > cut)
          field.valid[static_cast<std::size_t>(x + field.dims.x() * (y + field.dims.y() * z))] = 0;
  const TriangleMesh mesh = marchingCubes(field.view());
  const auto t = test::computeTopology(mesh);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.misoriented_edges, 0u);
  EXPECT_EQ(t.unused_vertices, 0u);
  ASSERT_GT(t.boundary_edges, 0u);
  for (const auto& v : mesh.vertices)
    EXPECT_LE(v.x(), cut + 1e-6);
  // The open rim lies in the last valid cells before the cut.
  for (auto [a, b] : t.boundary) {
    EXPECT_GT(mesh.vertices[a].x(), cut - 2 * field.voxel);
    EXPECT_GT(mesh.vertices[b].x(), cut - 2 * field.voxel);
  }
  // One open cap: a disk (Euler characteristic 1), one rim loop.
  EXPECT_EQ(t.euler, 1);
  EXPECT_EQ(t.components, 1u);
}

TEST(MarchingCubes, NonFiniteSamplesAreSkippedLikeMaskedOnes) {
  Field field = sphereField(0.1, 0.01, Eigen::Vector3d::Zero());
  field.values[field.values.size() / 2 + 10 * static_cast<std::size_t>(field.dims.x())] = NAN;
  const TriangleMesh mesh = marchingCubes(field.view());
  for (const auto& v : mesh.vertices)
    EXPECT_TRUE(v.allFinite());
  const auto t = test::computeTopology(mesh);
  EXPECT_EQ(t.non_manifold_edges, 0u);
}

TEST(MarchingCubes, SameResultOnOneThreadAndMany) {
  const Field field = sphereField(0.1, 0.003, Eigen::Vector3d::Zero());
  const TriangleMesh many = marchingCubes(field.view());
  TriangleMesh one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = marchingCubes(field.view());
  }
  ASSERT_EQ(many.faces.size(), one.faces.size());
  ASSERT_EQ(many.vertices.size(), one.vertices.size());
  for (std::size_t i = 0; i < many.faces.size(); ++i)
    ASSERT_EQ(many.faces[i], one.faces[i]);
  for (std::size_t i = 0; i < many.vertices.size(); ++i)
    ASSERT_EQ(many.vertices[i], one.vertices[i]);
}

TEST(MarchingCubes, IsoValueSelectsTheLevelSet) {
  const Field field = sphereField(0.1, 0.004, Eigen::Vector3d::Zero());
  const auto t = test::computeTopology(marchingCubes(field.view(), {-0.02f, false}));
  const double area = 4.0 * M_PI * 0.08 * 0.08;
  EXPECT_NEAR(t.area, area, 0.01 * area);
}

class CancelNow : public ProgressSink {
 public:
  void report(double, std::string_view) override {}
  bool cancelled() const override { return true; }
};

class Recorder : public ProgressSink {
 public:
  void report(double f, std::string_view) override {
    std::lock_guard<std::mutex> lock(m);
    last = std::max(last, f);
  }
  std::mutex m;
  double last = 0;
};

TEST(MarchingCubes, CancelStopsAndProgressReachesOne) {
  const Field field = sphereField(0.1, 0.01, Eigen::Vector3d::Zero());
  CancelNow cancel;
  EXPECT_THROW(marchingCubes(field.view(), {}, Progress(&cancel)), Cancelled);
  Recorder rec;
  marchingCubes(field.view(), {}, Progress(&rec));
  EXPECT_DOUBLE_EQ(rec.last, 1.0);
}

TEST(MarchingCubes, RejectsBadGrids) {
  std::vector<float> values(8, 1.0f);
  ScalarGridView v;
  v.dims = Eigen::Vector3i(2, 2, 1);
  v.values = values.data();
  EXPECT_THROW(marchingCubes(v), InputError);
  v.dims = Eigen::Vector3i(2, 2, 2);
  v.values = nullptr;
  EXPECT_THROW(marchingCubes(v), InputError);
  v.values = values.data();
  v.voxel = 0.0;
  EXPECT_THROW(marchingCubes(v), InputError);
  v.voxel = 1.0;
  EXPECT_TRUE(marchingCubes(v).empty());  // all outside: nothing, no error
}

}  // namespace
}  // namespace headscan
