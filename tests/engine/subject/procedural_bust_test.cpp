// The procedural bust: a closed, manifold, outward surface of one piece at
// the default resolution, with the asked chin-to-crown height, its face along
// +y, a flat base at z = 0, deterministic per seed, and clean by admesh too.

#include "engine/subject/procedural_bust.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <regex>
#include <string>

#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "tests/engine/meshing/mesh_topology.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

const TriangleMesh& defaultBust() {
  static const TriangleMesh mesh = makeProceduralBust();
  return mesh;
}

/// Chin to crown measured on the mesh: the crown is its highest vertex, the
/// chin the lowest vertex near the midline column through the chin landmark
/// within 3 cm of it (lower down, the column meets the chest).
double measuredHeadHeight(const TriangleMesh& mesh, const BustLandmarks& l, double tolerance) {
  double top = -1e9, chin = 1e9;
  for (const auto& v : mesh.vertices) {
    top = std::max(top, double(v.z()));
    if (std::abs(v.x()) < tolerance && std::abs(v.y() - l.chin.y()) < tolerance &&
        std::abs(v.z() - l.chin.z()) < 0.03)
      chin = std::min(chin, double(v.z()));
  }
  return top - chin;
}

TEST(ProceduralBust, DefaultIsOneClosedManifoldOutwardPiece) {
  const TriangleMesh& mesh = defaultBust();
  EXPECT_GE(mesh.faces.size(), 100000u);
  const auto t = test::computeTopology(mesh);
  EXPECT_EQ(t.boundary_edges, 0u);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
  EXPECT_EQ(t.misoriented_edges, 0u);
  EXPECT_EQ(t.degenerate_faces, 0u);
  EXPECT_EQ(t.unused_vertices, 0u);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler, 2);  // no handles: a sphere's topology
  // engine/io's statistics agree.
  const MeshStats stats = computeMeshStats(mesh);
  EXPECT_TRUE(stats.watertight);
  EXPECT_EQ(stats.components, 1u);
  EXPECT_EQ(stats.non_manifold_vertices, 0u);
  EXPECT_EQ(stats.degenerate_faces, 0u);
  EXPECT_NEAR(stats.volume, t.volume, 1e-6 * t.volume);
  EXPECT_GT(t.volume, 0.0);
  // A bust of this size holds several litres and has a fraction of a square metre.
  EXPECT_GT(t.volume, 0.004);
  EXPECT_LT(t.volume, 0.03);
  EXPECT_GT(t.area, 0.15);
  EXPECT_LT(t.area, 0.6);
  // Vertex normals point out: the top of the head faces up, the nose forward.
  ASSERT_TRUE(mesh.hasNormals());
  std::size_t top = 0, front = 0;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (mesh.vertices[i].z() > mesh.vertices[top].z()) top = i;
    if (mesh.vertices[i].y() > mesh.vertices[front].y()) front = i;
  }
  EXPECT_GT(mesh.normals[top].z(), 0.9f);
  EXPECT_GT(mesh.normals[front].y(), 0.5f);
}

TEST(ProceduralBust, HasTheAskedChinToCrownHeight) {
  const BustParams params;
  const BustLandmarks l = bustLandmarks(params);
  EXPECT_NEAR(l.crown.z() - l.chin.z(), 0.23, 1e-6);
  const double h = measuredHeadHeight(defaultBust(), l, 0.003);
  EXPECT_NEAR(h, 0.23, 0.02 * 0.23);
  std::printf("measured chin to crown on the mesh: %.2f mm\n", 1000 * h);
  // The chin landmark sits on the surface and the chin column has nothing
  // below it down to the chest (it is the lowest point there).
  EXPECT_NEAR(bustSignedDistance(params, l.chin), 0.0, 1e-4);
  EXPECT_NEAR(bustSignedDistance(params, l.crown), 0.0, 1e-4);
  EXPECT_GT(bustSignedDistance(params, l.chin - Eigen::Vector3d(0, 0, 0.01)), 0.0);
}

TEST(ProceduralBust, HeightParameterScalesEverything) {
  BustParams small;
  small.voxel_m = 0.003;
  BustParams big = small;
  big.head_height_m = 0.30;
  const TriangleMesh a = makeProceduralBust(small);
  const TriangleMesh b = makeProceduralBust(big);
  EXPECT_NEAR(measuredHeadHeight(b, bustLandmarks(big), 0.005), 0.30, 0.02 * 0.30);
  const double ratio = b.bounds().size().z() / a.bounds().size().z();
  EXPECT_NEAR(ratio, 0.30 / 0.23, 0.02);
  EXPECT_NEAR(b.bounds().size().x() / a.bounds().size().x(), 0.30 / 0.23, 0.03);
}

TEST(ProceduralBust, FrameFaceAlongPlusYBaseAtZeroSymmetric) {
  const TriangleMesh& mesh = defaultBust();
  const AxisBox box = mesh.bounds();
  EXPECT_NEAR(box.min.z(), 0.0, 2e-4);                // the flat base
  EXPECT_NEAR(box.min.x() + box.max.x(), 0.0, 2e-3);  // left and right alike
  const AxisBox expected = bustBounds(BustParams());
  EXPECT_TRUE((box.min.array() >= expected.min.array() - 1e-9).all());
  EXPECT_TRUE((box.max.array() <= expected.max.array() + 1e-9).all());
  // Many vertices lie on the base plane (a flat cut, not a rounded bottom).
  std::size_t onBase = 0;
  for (const auto& v : mesh.vertices)
    onBase += std::abs(v.z()) < 1e-4 ? 1 : 0;
  EXPECT_GT(onBase, 1000u);
  // The most forward point of the head is the nose tip, on the midline.
  const BustLandmarks l = bustLandmarks(BustParams());
  Eigen::Vector3f front = mesh.vertices[0];
  for (const auto& v : mesh.vertices)
    if (v.z() > l.chin.z() && v.y() > front.y()) front = v;
  EXPECT_NEAR(front.x(), 0.0, 0.004);
  EXPECT_NEAR((front.cast<double>() - l.nose_tip).norm(), 0.0, 0.006);
  // Eyes either side of the midline, above the nose tip, below the crown.
  EXPECT_LT(l.left_eye.x(), -0.02);  // facing +y, z up: the subject's left is -x
  EXPECT_GT(l.right_eye.x(), 0.02);
  EXPECT_GT(l.left_eye.z(), l.nose_tip.z());
  EXPECT_LT(l.left_eye.z(), l.crown.z());
  // Ears: the head is widest there, well beyond the eyes, on both sides.
  double headLeft = 0, headRight = 0;
  for (const auto& v : mesh.vertices) {
    if (v.z() < l.chin.z() + 0.05) continue;
    headLeft = std::max(headLeft, double(v.x()));
    headRight = std::min(headRight, double(v.x()));
  }
  EXPECT_GT(headLeft, 0.075);
  EXPECT_LT(headRight, -0.075);
}

TEST(ProceduralBust, SignedDistanceAgreesWithTheMesh) {
  const BustParams params;
  const TriangleMesh& mesh = defaultBust();
  for (std::size_t i = 0; i < mesh.vertices.size(); i += 997)
    EXPECT_NEAR(bustSignedDistance(params, mesh.vertices[i].cast<double>()), 0.0,
                0.5 * params.voxel_m);
  EXPECT_LT(bustSignedDistance(params, Eigen::Vector3d(0, 0, 0.34)), -0.05);  // in the skull
  EXPECT_GT(bustSignedDistance(params, Eigen::Vector3d(0, 0, 0.6)), 0.1);     // above it
  EXPECT_GT(bustSignedDistance(params, Eigen::Vector3d(0, 0, -0.01)), 0.0);   // below the base
}

TEST(ProceduralBust, SameSeedSameMeshOtherSeedsDiffer) {
  BustParams p;
  p.voxel_m = 0.003;
  const TriangleMesh a = makeProceduralBust(p);
  const TriangleMesh b = makeProceduralBust(p);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.faces.size(), b.faces.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    ASSERT_EQ(a.vertices[i], b.vertices[i]);
  for (std::size_t i = 0; i < a.faces.size(); ++i)
    ASSERT_EQ(a.faces[i], b.faces[i]);
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    BustParams q = p;
    q.seed = seed;
    const TriangleMesh c = makeProceduralBust(q);
    const auto t = test::computeTopology(c);
    EXPECT_TRUE(t.closedManifold()) << "seed " << seed;
    EXPECT_EQ(t.components, 1u) << "seed " << seed;
    EXPECT_NEAR(measuredHeadHeight(c, bustLandmarks(q), 0.005), 0.23, 0.02 * 0.23)
        << "seed " << seed;
    // Other proportions: the shape differs somewhere by millimetres.
    double largest = 0;
    for (std::size_t i = 0; i < a.vertices.size(); i += 101)
      largest = std::max(largest, std::abs(bustSignedDistance(q, a.vertices[i].cast<double>())));
    EXPECT_GT(largest, 0.002) << "seed " << seed;
  }
}

TEST(ProceduralBust, HeadAndNeckOnly) {
  BustParams p;
  p.voxel_m = 0.003;
  p.shoulders = false;
  const TriangleMesh mesh = makeProceduralBust(p);
  const auto t = test::computeTopology(mesh);
  EXPECT_TRUE(t.closedManifold());
  EXPECT_EQ(t.components, 1u);
  const AxisBox box = mesh.bounds();
  EXPECT_LT(box.size().x(), 0.22);  // no shoulders
  EXPECT_NEAR(box.min.z(), 0.0, 3e-4);
}

class CancelAfter : public ProgressSink {
 public:
  void report(double f, std::string_view) override { last = f; }
  bool cancelled() const override { return last > 0.3; }
  double last = 0;
};

TEST(ProceduralBust, CancelStops) {
  CancelAfter sink;
  BustParams p;
  p.voxel_m = 0.003;
  EXPECT_THROW(makeProceduralBust(p, Progress(&sink)), Cancelled);
}

TEST(ProceduralBust, RejectsBadParameters) {
  BustParams p;
  p.voxel_m = 0.0;
  EXPECT_THROW(makeProceduralBust(p), InputError);
  p.voxel_m = std::nan("");
  EXPECT_THROW(makeProceduralBust(p), InputError);
  p.voxel_m = 1e-6;  // a grid of ~10^14 samples
  EXPECT_THROW(makeProceduralBust(p), InputError);
  BustParams h;
  h.head_height_m = -0.2;
  EXPECT_THROW(bustSignedDistance(h, Eigen::Vector3d::Zero()), InputError);
  h.head_height_m = std::numeric_limits<double>::infinity();
  EXPECT_THROW(makeProceduralBust(h), InputError);
}

long admeshField(const std::string& report, const std::string& label, int column = 0) {
  const std::regex re(label + R"(\s*:\s*(-?\d+)(?:\s+(-?\d+))?)");
  std::smatch m;
  if (!std::regex_search(report, m, re)) return -1;
  return std::stol(m[1 + column].str());
}

TEST(ProceduralBust, AdmeshFindsNothingToFix) {
  if (std::system("command -v admesh > /dev/null 2>&1") != 0)
    FAIL() << "admesh not installed (scripts/install-deps installs it)";
  const auto dir = test::scratchDir("bust_admesh");
  const auto stl = dir / "bust.stl";
  // The way make-head writes it for a printer: binary STL in millimetres.
  MeshWriteOptions options;
  options.scale = 1000.0;
  writeMesh(stl, defaultBust(), options);
  const std::string command = "admesh " + stl.string() + " 2>&1";
  std::string report;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe))
      report.append(buffer, n);
    ASSERT_EQ(pclose(pipe), 0) << report;
  }
  ASSERT_NE(report.find("Results produced by ADMesh"), std::string::npos) << report;
  EXPECT_EQ(admeshField(report, "Number of facets", 0), long(defaultBust().faces.size()));
  EXPECT_EQ(admeshField(report, "Total disconnected facets", 0), 0) << report;
  EXPECT_EQ(admeshField(report, "Number of parts"), 1) << report;
  EXPECT_EQ(admeshField(report, "Degenerate facets"), 0) << report;
  EXPECT_EQ(admeshField(report, "Edges fixed"), 0) << report;
  EXPECT_EQ(admeshField(report, "Facets removed"), 0) << report;
  EXPECT_EQ(admeshField(report, "Facets added"), 0) << report;
  EXPECT_EQ(admeshField(report, "Facets reversed"), 0) << report;
  EXPECT_EQ(admeshField(report, "Backwards edges"), 0) << report;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(report, m, std::regex(R"(Volume\s*:\s*([0-9.]+))"))) << report;
  const double volumeMm3 = std::stod(m[1].str());
  EXPECT_NEAR(volumeMm3, test::computeTopology(defaultBust()).volume * 1e9, 1e-3 * volumeMm3);
}

}  // namespace
}  // namespace headscan
