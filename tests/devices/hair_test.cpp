// Hair on the simulated subject (hair.h): the cap's shape, the weak and noisy
// returns of a dark material against the model, and nothing changed when off.

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "devices/sim/depth_renderer.h"
#include "devices/sim/hair.h"
#include "devices/sim/simulator.h"
#include "engine/core/error.h"
#include "engine/subject/procedural_bust.h"

namespace headscan::sim {
namespace {

// A facing plane 1 m in front of the camera (camera frame = world frame).
Scene planeScene(float reflectivity) {
  Scene s;
  s.parts.push_back(
      {"plane",
       makeQuad(Eigen::Vector3d(-3, -3, 1.0), Eigen::Vector3d(0, 6, 0), Eigen::Vector3d(6, 0, 0)),
       {}});
  if (reflectivity != 1.0f)
    s.parts[0].reflectivity.assign(s.parts[0].mesh.faces.size(), reflectivity);
  return s;
}

struct Stats {
  int returns = 0;
  int pixels = 0;
  double stddev = 0;
};

// Returns and the depth's spread over a central 101 x 101 patch, from `frames`
// independent frames.
Stats patchStats(const DepthRenderer& r, int frames) {
  const CameraIntrinsics& K = r.intrinsics();
  std::vector<double> res;
  Stats st;
  RenderBuffers b;
  for (int f = 0; f < frames; ++f) {
    r.render(Pose::Identity(), 7, static_cast<std::uint64_t>(f), b);
    for (int v = static_cast<int>(K.cy) - 50; v <= static_cast<int>(K.cy) + 50; ++v)
      for (int u = static_cast<int>(K.cx) - 50; u <= static_cast<int>(K.cx) + 50; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * K.width + u;
        ++st.pixels;
        if (b.depth_m[i] <= 0) continue;
        ++st.returns;
        res.push_back(b.depth_m[i] - 1.0);
      }
  }
  if (res.size() > 1) {
    const double mean = std::accumulate(res.begin(), res.end(), 0.0) / res.size();
    double ss = 0;
    for (double x : res)
      ss += (x - mean) * (x - mean);
    st.stddev = std::sqrt(ss / (res.size() - 1));
  }
  return st;
}

KinectNoiseParams axialOnly() {
  KinectNoiseParams n = KinectNoiseParams::off();
  n.axial = true;
  n.grazing_dropout = true;
  return n;
}

TEST(Hair, AReflectivityOfOneIsTheReferenceSurfaceExactly) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  const KinectNoiseParams n = KinectNoiseParams::kinect2();
  Scene with_ones = planeScene(1.0f);
  with_ones.parts[0].reflectivity.assign(with_ones.parts[0].mesh.faces.size(), 1.0f);
  DepthRenderer a(planeScene(1.0f), K, n), b(with_ones, K, n);
  RenderBuffers ba, bb;
  a.render(Pose::Identity(), 3, 11, ba);
  b.render(Pose::Identity(), 3, 11, bb);
  EXPECT_EQ(ba.depth_m, bb.depth_m);
  EXPECT_EQ(ba.sigma_m, bb.sigma_m);
}

TEST(Hair, DarkMaterialHasShotNoiseOfOneOverSqrtReflectivity) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  const Stats skin = patchStats(DepthRenderer(planeScene(1.0f), K, axialOnly()), 4);
  // k = 0.25 facing: amplitude 0.25 > 2 x 0.1, so every pixel returns, noise x 2.
  const Stats dark = patchStats(DepthRenderer(planeScene(0.25f), K, axialOnly()), 4);
  EXPECT_EQ(skin.returns, skin.pixels);
  EXPECT_EQ(dark.returns, dark.pixels);
  EXPECT_NEAR(skin.stddev, kinectAxialSigmaM(1.0, 0.0), 0.1 * kinectAxialSigmaM(1.0, 0.0));
  EXPECT_NEAR(dark.stddev / skin.stddev, 2.0, 0.1);
}

TEST(Hair, WeakReturnsThinOutBelowTwiceTheThresholdAndVanishBelowIt) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  // Amplitude 0.15 = 1.5 x the threshold: half the pixels return.
  const Stats half = patchStats(DepthRenderer(planeScene(0.15f), K, axialOnly()), 2);
  EXPECT_NEAR(static_cast<double>(half.returns) / half.pixels, 0.5, 0.03);
  // Amplitude 0.08 < 0.1: none.
  const Stats none = patchStats(DepthRenderer(planeScene(0.08f), K, axialOnly()), 2);
  EXPECT_EQ(none.returns, 0);
}

TEST(Hair, CapIsASphereOverTheBackAndTopAndLeavesTheFace) {
  BustParams bp;
  const TriangleMesh bust = makeProceduralBust(bp);
  Scene s = buildScene(SceneKind::Table, bust, bp.head_height_m);
  const TriangleMesh before = s.parts[0].mesh;
  HairParams hp;
  hp.enabled = true;
  const HairCap cap = applyHair(s, hp, bp.head_height_m);
  const TriangleMesh& after = s.parts[0].mesh;
  ASSERT_EQ(after.vertices.size(), before.vertices.size());
  ASSERT_EQ(s.parts[0].reflectivity.size(), after.faces.size());
  EXPECT_GT(cap.radius_m, 0.08);
  EXPECT_LT(cap.radius_m, 0.14);
  int back = 0, back_on_sphere = 0, face = 0, face_moved = 0, inward = 0;
  for (std::size_t i = 0; i < after.vertices.size(); ++i) {
    const Eigen::Vector3d p0 = before.vertices[i].cast<double>() - cap.centre_m;
    const Eigen::Vector3d p1 = after.vertices[i].cast<double>() - cap.centre_m;
    if (p1.norm() < p0.norm() - 1e-6) ++inward;
    const double horiz = std::hypot(p0.x(), p0.y());
    const double elevation = std::atan2(p0.z(), horiz) * 180 / 3.14159265358979;
    // The hairline as hair.h defines it: forehead high, nape low.
    const double line = hp.hairline_back_deg + (hp.hairline_front_deg - hp.hairline_back_deg) *
                                                   0.5 * (1 + p0.y() / std::max(horiz, 1e-12));
    // Above the hairline's blend: on the cap sphere.
    if (elevation > line + 0.5 * hp.blend_deg + 0.5) {
      ++back;
      back_on_sphere += std::abs(p1.norm() - cap.radius_m) < 1e-4;
    }
    // Below it (the face, the ears' lower parts, the neck's front): untouched.
    if (elevation < line - 0.5 * hp.blend_deg - 0.5) {
      ++face;
      face_moved += (p1 - p0).norm() > 1e-7;
    }
  }
  EXPECT_EQ(inward, 0);
  ASSERT_GT(back, 1000);
  EXPECT_EQ(back_on_sphere, back);
  ASSERT_GT(face, 1000);
  EXPECT_EQ(face_moved, 0);
  // The hair's faces carry its reflectivity, the rest the skin's.
  std::size_t dark = 0;
  for (float r : s.parts[0].reflectivity)
    dark += std::abs(r - hp.reflectivity) < 1e-6;
  EXPECT_EQ(dark, cap.hair_faces);
  EXPECT_GT(cap.hair_faces, after.faces.size() / 10);
  EXPECT_LT(cap.hair_faces, after.faces.size() / 2);
}

TEST(Hair, SessionRecordsItAndOffLeavesTheManifestWithoutIt) {
  SimulationOptions o;
  o.frames = 2;
  TriangleMesh subject = makeSphere({0, 0, 0.2}, 0.1, 24);
  subject.append(makeBox({-0.05, -0.05, 0}, {0.05, 0.05, 0.12}));
  {
    const ScanSimulation off(o, subject, 0.23, "test");
    EXPECT_FALSE(off.manifest().scene.contains("hair"));
    EXPECT_TRUE(off.scene().parts[0].reflectivity.empty());
  }
  o.hair.enabled = true;
  const ScanSimulation on(o, subject, 0.23, "test");
  const nlohmann::json m = on.manifest().scene;
  ASSERT_TRUE(m.contains("hair"));
  EXPECT_DOUBLE_EQ(m["hair"]["reflectivity"].get<double>(), o.hair.reflectivity);
  EXPECT_GT(m["hair"]["cap_radius_m"].get<double>(), 0.1);
  EXPECT_GT(m["hair"]["hair_faces"].get<int>(), 0);
}

TEST(Hair, BadParametersNameTheField) {
  HairParams p;
  p.reflectivity = 0;
  try {
    p.validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hair.reflectivity"), std::string::npos) << e.what();
  }
  p = HairParams{};
  p.blend_deg = -1;
  EXPECT_THROW(p.validate(), InputError);
  SimulationOptions o;
  o.hair.enabled = true;
  o.hair.thickness_m = NAN;
  EXPECT_THROW(o.validate(), InputError);
}

}  // namespace
}  // namespace headscan::sim
