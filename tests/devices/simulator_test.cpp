// The whole simulator: scenes keep the subject in view, a session holds what
// a live scan writes plus ground truth, and the same seed gives the same bytes.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "devices/sim/simulator.h"
#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "engine/session/session.h"
#include "engine/subject/procedural_bust.h"
#include "tests/support/test_support.h"

namespace headscan::sim {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A small stand-in subject: a head-sized sphere on a neck-sized box.
TriangleMesh smallSubject() {
  TriangleMesh m = makeSphere({0, 0, 0.2}, 0.1, 24);
  m.append(makeBox({-0.05, -0.05, 0}, {0.05, 0.05, 0.12}));
  return m;
}

// Fraction of kept frames in which every subject vertex projects inside the
// image at a depth inside the camera's range.
double fractionFullyInView(const ScanSimulation& sim) {
  const CameraIntrinsics& K = sim.options().intrinsics;
  const TriangleMesh& subject = sim.scene().subject();
  int inside = 0;
  for (int i = 0; i < sim.frameCount(); ++i) {
    const Pose Tcw = sim.cameraPose(sim.frameTime(i)).inverse();
    bool all = true;
    for (const auto& v : subject.vertices) {
      const Eigen::Vector3d p = Tcw * v.cast<double>();
      if (p.z() < K.min_depth_m || p.z() > K.max_depth_m) {
        all = false;
        break;
      }
      const Eigen::Vector2d uv = K.project(p);
      if (uv.x() < 0 || uv.y() < 0 || uv.x() > K.width - 1 || uv.y() > K.height - 1) {
        all = false;
        break;
      }
    }
    inside += all;
  }
  return static_cast<double>(inside) / sim.frameCount();
}

TEST(Simulator, EverySceneKeepsTheBustFullyInView) {
  BustParams bp;
  bp.voxel_m = 0.004;  // coarse: only the outline matters here
  const TriangleMesh bust = makeProceduralBust(bp);
  for (SceneKind kind : {SceneKind::Table, SceneKind::Seated}) {
    SimulationOptions o;
    o.scene = kind;
    o.frames = 120;
    const ScanSimulation sim(o, bust, bp.head_height_m, "procedural bust");
    EXPECT_GE(fractionFullyInView(sim), 0.9) << toString(kind);
    // The scene is what its name says.
    const AxisBox b = sim.scene().subject().bounds();
    if (kind == SceneKind::Table) {
      EXPECT_NEAR(b.min.z(), 0.75, 1e-3);
    } else {
      EXPECT_NEAR(b.max.z(), 1.25, 1e-3);
    }
    EXPECT_LT(std::abs(b.center().x()), 0.05);
  }
}

TEST(Simulator, RealHeadScansStayInViewToo) {
  const auto file = test::dataDir() / "heads" / "max-planck.obj";
  if (!std::filesystem::exists(file)) FAIL() << "no " << file;
  SimulationOptions o;
  o.subject_file = file;
  o.subject_height_m = 0.30;
  o.frames = 60;
  SubjectChoice s = loadSubject(o);
  EXPECT_NEAR(s.mesh.bounds().size().z(), 0.30, 1e-4);
  for (SceneKind kind : {SceneKind::Table, SceneKind::Seated}) {
    o.scene = kind;
    const ScanSimulation sim(o, s.mesh, s.head_height_m, s.source);
    EXPECT_GE(fractionFullyInView(sim), 0.9) << toString(kind);
  }
}

TEST(Simulator, FramesAreSpreadOverTheLoopOnTheCameraClock) {
  SimulationOptions o;
  o.frames = 300;
  const ScanSimulation sim(o, smallSubject(), 0.2, "test");
  ASSERT_EQ(sim.frameCount(), 300);
  // One loop plus the overlap, the loop following from the wheel speeds.
  EXPECT_NEAR(sim.loopPeriod(), 127.3 / 0.99, 0.5);
  EXPECT_NEAR(sim.duration(), sim.loopPeriod() * (1 + 15.0 / 360), 1e-9);
  EXPECT_EQ(sim.frameTick(0), 0);
  for (int i = 0; i < sim.frameCount(); ++i) {
    // Timestamps stay on the 30 Hz camera clock.
    EXPECT_NEAR(sim.frameTime(i) * 30.0, static_cast<double>(sim.frameTick(i)), 1e-9);
    if (i > 0) {
      EXPECT_NEAR(static_cast<double>(sim.frameTick(i) - sim.frameTick(i - 1)),
                  static_cast<double>(sim.frameTick(299)) / 299, 1.0);
    }
  }
  EXPECT_NEAR(sim.frameTime(299), sim.duration(), 1.0 / 30);
  // The IMU covers the whole run at 100 Hz.
  EXPECT_NEAR(static_cast<double>(sim.imu().samples.size()), sim.duration() * 100, 2);
}

TEST(Simulator, SessionHoldsFramesSamplesAndGroundTruth) {
  SimulationOptions o;
  o.frames = 6;
  o.duration_s = 6.0;
  const ScanSimulation sim(o, smallSubject(), 0.2, "test");
  const auto dir = test::scratchDir("sim-session") / "s";
  const SimulationSummary sum = writeSimulatedSession(sim, dir);
  EXPECT_EQ(sum.frames, 6);
  const Session s = Session::open(dir);
  EXPECT_EQ(s.frameCount(), 6);
  EXPECT_EQ(s.manifest().device, "sim-kinect2");
  EXPECT_TRUE(s.manifest().complete);
  // The reconstruction finds the wheel geometry for odometry in the manifest.
  const WheelGeometry g = wheelGeometryFromJson(s.manifest().robot, "manifest");
  EXPECT_EQ(g.ticks_per_rev, 663);
  EXPECT_NEAR(circleRadius(g, s.manifest().robot["left_rpm"].get<double>(),
                           s.manifest().robot["right_rpm"].get<double>()),
              1.0, 1e-9);
  EXPECT_TRUE(s.manifest().sensor.contains("imu"));
  EXPECT_EQ(s.manifest().scene["kind"], "table");
  EXPECT_EQ(s.imu().size(), sim.imu().samples.size());
  EXPECT_EQ(s.odometry().size(), sim.trajectory().odometry().size());
  ASSERT_TRUE(s.hasGroundTruth());
  for (int i = 0; i < s.frameCount(); ++i) {
    EXPECT_NEAR(s.frame(i).t, sim.frameTime(i), 1e-6);
    const Pose truth = sim.cameraPose(sim.frameTime(i));
    EXPECT_LT(translationDistanceBetween(*s.groundTruthPose(i), truth), 1e-6);
    // The stored frame is what the camera measured: the subject's depth
    // near the image centre is about the 1 m radius less the head's radius.
    const DepthImage d = s.loadDepth(i);
    ASSERT_EQ(d.width(), 512);
    int valid = 0;
    for (auto v : d.data)
      valid += v > 0;
    EXPECT_GT(valid, 512 * 424 / 2);
  }
  // The IMU samples between two frames are those of the real time between them.
  int between = 0;
  for (const auto& m : s.imu())
    between += m.t > s.frame(1).t && m.t <= s.frame(2).t;
  EXPECT_NEAR(between, (s.frame(2).t - s.frame(1).t) * 100, 1.5);
  // Ground-truth meshes in world coordinates; the visible part is a real subset.
  const TriangleMesh subject = readMesh(s.groundTruthSubjectMesh());
  const TriangleMesh visible = readMesh(s.groundTruthVisibleMesh());
  EXPECT_EQ(subject.faces.size(), sim.scene().subject().faces.size());
  EXPECT_NEAR(subject.bounds().min.z(), 0.75, 1e-4);
  EXPECT_GT(visible.faces.size(), subject.faces.size() / 10);
  EXPECT_LT(visible.faces.size(), subject.faces.size());
  EXPECT_EQ(sum.visible_triangles, visible.faces.size());
}

TEST(Simulator, IsADepthSource) {
  SimulationOptions o;
  o.frames = 3;
  o.duration_s = 2.0;
  const ScanSimulation sim(o, smallSubject(), 0.2, "test");
  SimulatedKinect camera(sim);
  DepthSource& source = camera;
  EXPECT_EQ(source.frameCount(), 3);
  EXPECT_EQ(source.frameRate(), 30.0);
  EXPECT_EQ(source.unitsPerMetre(), 1000.0);
  EXPECT_EQ(source.intrinsics().width, 512);
  EXPECT_EQ(source.serial(), "sim-table-seed1");
  int count = 0;
  while (auto f = source.next()) {
    EXPECT_EQ(f->index, count);
    EXPECT_DOUBLE_EQ(f->t, sim.frameTime(count));
    ASSERT_TRUE(f->ground_truth.has_value());
    EXPECT_LT(translationDistanceBetween(*f->ground_truth, sim.cameraPose(f->t)), 1e-12);
    EXPECT_EQ(f->depth.data.size(), 512u * 424u);
    ++count;
  }
  EXPECT_EQ(count, 3);
  EXPECT_FALSE(source.next().has_value());
}

TEST(Simulator, SameSeedSameBytes) {
  SimulationOptions o;
  o.frames = 3;
  o.duration_s = 3.0;
  o.seed = 17;
  const auto root = test::scratchDir("sim-determinism");
  auto record = [&](std::uint64_t seed, const std::string& name) {
    o.seed = seed;
    const ScanSimulation sim(o, smallSubject(), 0.2, "test");
    writeSimulatedSession(sim, root / name);
    return root / name;
  };
  const auto a = record(17, "a");
  const auto b = record(17, "b");
  const auto c = record(18, "c");
  int compared = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const auto rel = std::filesystem::relative(e.path(), a);
    ASSERT_TRUE(std::filesystem::exists(b / rel)) << rel;
    EXPECT_EQ(slurp(e.path()), slurp(b / rel)) << rel;
    ++compared;
  }
  EXPECT_GE(compared, 8);
  EXPECT_NE(slurp(a / "imu.csv"), slurp(c / "imu.csv"));
  EXPECT_NE(slurp(a / "depth" / "000001.png"), slurp(c / "depth" / "000001.png"));
}

TEST(Simulator, BadOptionsAreInputErrors) {
  SimulationOptions o;
  o.frames = -3;
  EXPECT_THROW(o.validate(), InputError);
  o.frames = 1;
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  o.subject_height_m = 12.0;
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  o.subject_file = test::scratchDir("sim-bad") / "missing.ply";
  EXPECT_THROW(loadSubject(o), InputError);
  EXPECT_THROW(sceneKindFromString("garden"), InputError);
}

// A file's up axis: a head-like box 0.2 wide, 0.3 deep, 0.5 high along z with
// a nose at +y stands upright with z_up (only scaled), and lies on its back
// when read as +Y up (the mannequin.ply bug: its face looked at the ceiling).
TEST(Simulator, ZUpFilesStandUpright) {
  TriangleMesh m = makeBox({-0.1, -0.15, 0}, {0.1, 0.15, 0.5});
  m.append(makeBox({-0.01, 0.15, 0.3}, {0.01, 0.2, 0.33}));  // the nose
  const TriangleMesh up = uprightSubject(m, 0.25, "box", true);
  const AxisBox b = up.bounds();
  EXPECT_NEAR(b.size().z(), 0.25, 1e-6);
  EXPECT_NEAR(b.size().x(), 0.1, 1e-6);
  EXPECT_NEAR(b.size().y(), 0.35 * 0.5, 1e-6);
  EXPECT_NEAR(b.min.z(), 0, 1e-6);
  // The nose still points along +y, at 0.3 to 0.33 of the height.
  for (const auto& v : up.vertices)
    if (v.y() > b.max.y() - 1e-6) {
      EXPECT_GE(v.z(), 0.3 * 0.5 - 1e-6);
      EXPECT_LE(v.z(), 0.33 * 0.5 + 1e-6);
    }
  const TriangleMesh lying = uprightSubject(m, 0.25, "box");
  EXPECT_NEAR(lying.bounds().size().z(), 0.25, 1e-6);
  EXPECT_NEAR(lying.bounds().size().y(), 0.25 * 0.5 / 0.35, 1e-6);  // its height lies along y
}

// visible.ply's faces are the subject's own, with only the vertices they use.
TEST(Simulator, KeptFacesAreTheSubjectsFacesRenumbered) {
  TriangleMesh m = makeBox({0, 0, 0}, {1, 1, 1});
  m.computeVertexNormals();
  std::vector<std::uint8_t> keep(m.faces.size(), 0);
  keep[3] = keep[7] = 1;
  const TriangleMesh k = keptFaces(m, keep);
  ASSERT_EQ(k.faces.size(), 2u);
  EXPECT_LE(k.vertices.size(), 6u);
  ASSERT_TRUE(k.hasNormals());
  const std::size_t kept[2] = {3, 7};
  for (int f = 0; f < 2; ++f)
    for (int c = 0; c < 3; ++c) {
      const auto src = static_cast<std::size_t>(m.faces[kept[f]][c]);
      const auto dst = static_cast<std::size_t>(k.faces[static_cast<std::size_t>(f)][c]);
      EXPECT_EQ(k.vertices[dst], m.vertices[src]);
      EXPECT_EQ(k.normals[dst], m.normals[src]);
    }
  EXPECT_TRUE(keptFaces(m, std::vector<std::uint8_t>(m.faces.size(), 0)).empty());
}

}  // namespace
}  // namespace headscan::sim
