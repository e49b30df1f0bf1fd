// The simulated Kinect against analytic depth: planes and spheres at known
// poses, each noise effect alone, compared with the model it implements.

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "devices/sim/depth_renderer.h"
#include "devices/sim/kinect_noise.h"
#include "devices/sim/scene.h"

namespace headscan::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Scene sceneOf(std::vector<TriangleMesh> meshes) {
  Scene s;
  for (auto& m : meshes)
    s.parts.push_back({"part", std::move(m)});
  return s;
}

// A square plane through (0, 0, z0) (camera frame = world frame here) whose
// normal is -z tilted by `tilt` about the y axis.
TriangleMesh tiltedPlane(double z0, double tilt, double half = 3.0) {
  const Eigen::Vector3d a(std::cos(tilt), 0, std::sin(tilt));
  const Eigen::Vector3d b(0, 1, 0);
  return makeQuad(Eigen::Vector3d(0, 0, z0) - half * a - half * b, 2 * half * b, 2 * half * a);
}

// The analytic depth of that plane at pixel (u, v): the ray (x, y, 1) meets
// the plane n . p = n . (0, 0, z0), n = (-sin t, 0, cos t).
double planeDepth(const CameraIntrinsics& K, double z0, double tilt, double u, double v) {
  (void)v;
  const double x = (u - K.cx) / K.fx;
  return z0 * std::cos(tilt) / (std::cos(tilt) - std::sin(tilt) * x);
}

struct PatchStats {
  double mean = 0;
  double stddev = 0;      // of measured - analytic depth (metres)
  double normalised = 0;  // std of the residual divided by the model's sigma at each pixel
  int count = 0;
};

// The model's axial sigma for the plane at pixel (u, v), computed here from
// the analytic geometry: sigma_z is a range noise, so it maps onto depth by
// z / range, with the incidence angle between the ray and the plane normal.
double modelSigmaAt(const CameraIntrinsics& K, double z0, double tilt, double u, double v) {
  const Eigen::Vector3d d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1);
  const Eigen::Vector3d n(-std::sin(tilt), 0, std::cos(tilt));
  const double z = planeDepth(K, z0, tilt, u, v);
  const double range = z * d.norm();
  const double theta = std::acos(std::abs(n.dot(d.normalized())));
  return kinectAxialSigmaM(range, theta) * z / range;
}

// Residuals (measured - analytic) over a central patch.
PatchStats residuals(const RenderBuffers& b, const CameraIntrinsics& K, double z0, double tilt,
                     int half) {
  std::vector<double> r, q;
  for (int v = static_cast<int>(K.cy) - half; v <= static_cast<int>(K.cy) + half; ++v)
    for (int u = static_cast<int>(K.cx) - half; u <= static_cast<int>(K.cx) + half; ++u) {
      const float d = b.depth_m[static_cast<std::size_t>(v) * K.width + u];
      if (d <= 0) continue;
      r.push_back(d - planeDepth(K, z0, tilt, u, v));
      q.push_back(r.back() / modelSigmaAt(K, z0, tilt, u, v));
    }
  PatchStats s;
  s.count = static_cast<int>(r.size());
  if (r.size() < 2) return s;
  auto stddev = [](const std::vector<double>& x, double* meanOut) {
    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
    double ss = 0;
    for (double y : x)
      ss += (y - mean) * (y - mean);
    if (meanOut) *meanOut = mean;
    return std::sqrt(ss / (x.size() - 1));
  };
  s.stddev = stddev(r, &s.mean);
  s.normalised = stddev(q, nullptr);
  return s;
}

TEST(DepthRenderer, PlaneWithoutNoiseIsAnalytic) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  for (double tilt : {0.0, 0.5, 1.0}) {
    DepthRenderer r(sceneOf({tiltedPlane(1.2, tilt, 10.0)}), K, KinectNoiseParams::off());
    RenderBuffers b;
    r.render(Pose::Identity(), 1, 0, b);
    double worst = 0;
    int valid = 0;
    for (int v = 0; v < K.height; v += 3)
      for (int u = 0; u < K.width; u += 3) {
        const float d = b.depth_m[static_cast<std::size_t>(v) * K.width + u];
        const double truth = planeDepth(K, 1.2, tilt, u, v);
        if (truth < K.min_depth_m || truth > K.max_depth_m) continue;
        ASSERT_GT(d, 0) << "pixel " << u << "," << v << " tilt " << tilt;
        worst = std::max(worst, std::abs(d - truth));
        ++valid;
      }
    EXPECT_GT(valid, 10000);
    EXPECT_LT(worst, 2e-5) << "tilt " << tilt;  // float precision only
  }
}

TEST(DepthRenderer, QuantisedPlaneIsWithinHalfAMillimetre) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  KinectNoiseParams n = KinectNoiseParams::off();
  n.quantise = true;
  DepthRenderer r(sceneOf({tiltedPlane(1.0, 0.4)}), K, n);
  RenderBuffers b;
  r.render(Pose::Identity(), 1, 0, b);
  DepthImage img;
  r.toDepthImage(b, img);
  double worst = 0;
  for (int v = 0; v < K.height; v += 2)
    for (int u = 0; u < K.width; u += 2) {
      const double truth = planeDepth(K, 1.0, 0.4, u, v);
      if (truth < 0.6 || truth > 4.0) continue;
      ASSERT_GT(img.at(u, v), 0);
      worst = std::max(worst, std::abs(img.metres(u, v) - truth));
      const double mm = b.depth_m[static_cast<std::size_t>(v) * K.width + u] * 1000.0;
      EXPECT_LT(std::abs(mm - std::round(mm)), 1e-3);
    }
  EXPECT_LE(worst, 0.0005 + 1e-6);
  EXPECT_GT(worst, 0.0003);  // quantisation really happens
}

TEST(DepthRenderer, SphereAtKnownPoseIsAnalytic) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  // A fine sphere seen from a camera that is rotated and moved: the depth of
  // a ray is the first intersection with the exact sphere, up to the
  // tessellation's sagitta (radius * (1 - cos(pi / (2 * rings)))).
  const Eigen::Vector3d c(0.3, -0.2, 0.9);
  const double radius = 0.15;
  const int rings = 200;
  const Pose T = lookAt(Eigen::Vector3d(1.4, 0.5, 1.3), c);
  DepthRenderer r(sceneOf({makeSphere(c, radius, rings)}), K, KinectNoiseParams::off());
  RenderBuffers b;
  r.render(T, 1, 0, b);
  const double sagitta = radius * (1 - std::cos(kPi / rings));
  int hits = 0;
  double worst = 0;
  const Eigen::Vector3d cc = T.inverse() * c;  // centre in the camera frame
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1);
      // |t d - cc|^2 = r^2, nearest root
      const double A = d.squaredNorm(), B = -2 * d.dot(cc), C = cc.squaredNorm() - radius * radius;
      const double disc = B * B - 4 * A * C;
      const float got = b.depth_m[static_cast<std::size_t>(v) * K.width + u];
      if (disc < 0) {
        EXPECT_EQ(got, 0.f);
        continue;
      }
      const double t = (-B - std::sqrt(disc)) / (2 * A);
      // Skip the silhouette, where tessellation decides hit or miss.
      if (disc < 1e-3 * B * B) continue;
      ASSERT_GT(got, 0) << u << "," << v;
      worst = std::max(worst, std::abs(got - t));
      ++hits;
    }
  EXPECT_GT(hits, 3000);
  EXPECT_LT(worst, 4 * sagitta + 1e-4);
}

TEST(DepthRenderer, AxialNoiseAtOneMetreFacingMatchesFankhauser) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  KinectNoiseParams n = KinectNoiseParams::off();
  n.axial = true;
  DepthRenderer r(sceneOf({tiltedPlane(1.0, 0.0)}), K, n);
  RenderBuffers b;
  double sum = 0;
  int frames = 0;
  for (std::uint64_t f = 0; f < 4; ++f) {
    r.render(Pose::Identity(), 7, f, b);
    const PatchStats s = residuals(b, K, 1.0, 0.0, 40);
    ASSERT_GT(s.count, 6000);
    EXPECT_LT(std::abs(s.mean), 1e-4);
    sum += s.stddev;
    ++frames;
  }
  const double model = kinectAxialSigmaM(1.0, 0.0);
  EXPECT_NEAR(model, 0.0013, 1e-9);  // 1.5 - 0.5 + 0.3 mm
  EXPECT_NEAR(sum / frames, model, 0.1 * model);
}

TEST(DepthRenderer, AxialNoiseGrowsWithAngleAsTheModelSays) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  KinectNoiseParams n = KinectNoiseParams::off();
  n.axial = true;
  double previous = 0;
  for (double deg : {0.0, 30.0, 50.0, 65.0, 72.0}) {
    const double tilt = deg * kPi / 180;
    DepthRenderer r(sceneOf({tiltedPlane(1.0, tilt)}), K, n);
    RenderBuffers b;
    double raw = 0, normalised = 0;
    for (std::uint64_t f = 0; f < 4; ++f) {
      r.render(Pose::Identity(), 3, f, b);
      const PatchStats s = residuals(b, K, 1.0, tilt, 10);
      ASSERT_GT(s.count, 400);
      raw += s.stddev / 4;
      normalised += s.normalised / 4;
    }
    // Measured noise over the model's sigma at each pixel: 1 within 10 %.
    EXPECT_NEAR(normalised, 1.0, 0.1) << deg << " deg";
    // And at the patch centre the raw figure follows the model's growth.
    EXPECT_NEAR(raw, kinectAxialSigmaM(1.0, tilt), 0.15 * kinectAxialSigmaM(1.0, tilt)) << deg;
    EXPECT_GT(raw, previous) << deg << " deg";
    previous = raw;
  }
}

TEST(DepthRenderer, NoReturnBeyondTheGrazingAngle) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  KinectNoiseParams n = KinectNoiseParams::off();
  n.grazing_dropout = true;
  for (auto [deg, expectReturns] : {std::pair{70.0, true}, std::pair{80.0, false}}) {
    DepthRenderer r(sceneOf({tiltedPlane(1.5, deg * kPi / 180, 10.0)}), K, n);
    RenderBuffers b;
    r.render(Pose::Identity(), 1, 0, b);
    // Along the centre column the incidence angle equals the tilt.
    int valid = 0;
    for (int v = 150; v < 260; ++v)
      valid += b.depth_m[static_cast<std::size_t>(v) * K.width + static_cast<int>(K.cx)] > 0;
    if (expectReturns)
      EXPECT_EQ(valid, 110) << deg;
    else
      EXPECT_EQ(valid, 0) << deg;
  }
}

TEST(DepthRenderer, LateralNoiseMovesEdgesByAboutItsSigma) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  // A box edge in front of a wall: without lateral noise the edge column is
  // crisp; with it, pixels near the edge flip between the two depths.
  auto scene = [] {
    return sceneOf(
        {makeQuad({-5, -5, 2.0}, {10, 0, 0}, {0, 10, 0}), makeBox({-1, -1, 0.9}, {0.0, 1, 1.0})});
  };
  KinectNoiseParams n = KinectNoiseParams::off();
  DepthRenderer crisp(scene(), K, n);
  n.lateral = true;
  n.lateral_sigma_px = 1.0;
  DepthRenderer jitter(scene(), K, n);
  RenderBuffers a, b;
  crisp.render(Pose::Identity(), 1, 0, a);
  jitter.render(Pose::Identity(), 1, 0, b);
  int differ2 = 0, differFar = 0, rows = 0;
  const int edgeU = static_cast<int>(std::round(K.cx));  // x = 0 at u = cx
  for (int v = 100; v < 300; ++v, ++rows)
    for (int u = 0; u < K.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * K.width + u;
      if (std::abs(a.depth_m[i] - b.depth_m[i]) > 0.5) {
        if (std::abs(u - edgeU) <= 2) ++differ2;
        if (std::abs(u - edgeU) > 6) ++differFar;
      }
    }
  // With sigma = 1 px about 1/3 of the pixels next to the edge flip; none 6 px away.
  EXPECT_GT(differ2, rows / 2);
  EXPECT_EQ(differFar, 0);
}

TEST(DepthRenderer, FlyingPixelsOnlyAtDiscontinuities) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  auto scene = [] {
    return sceneOf({makeQuad({-5, -5, 2.0}, {10, 0, 0}, {0, 10, 0}),
                    makeBox({-0.2, -0.2, 0.9}, {0.2, 0.2, 1.0})});
  };
  KinectNoiseParams n = KinectNoiseParams::off();
  n.flying_pixels = true;
  DepthRenderer r(scene(), K, n);
  RenderBuffers b;
  r.render(Pose::Identity(), 5, 0, b);
  int between = 0, away = 0;
  for (int v = 1; v + 1 < K.height; ++v)
    for (int u = 1; u + 1 < K.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * K.width + u;
      const float d = b.depth_m[i];
      const bool mixed = d > 0.905f && d < 1.995f;
      if (!mixed) continue;
      ++between;
      // A mixed pixel must have a neighbour on the other surface.
      bool edge = false;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du)
          edge |= std::abs(b.clean_m[i + dv * K.width + du] - b.clean_m[i]) > 0.5f;
      away += !edge;
    }
  EXPECT_GT(between, 100);  // the box's outline is ~4 * 146 px long; half of it flies
  EXPECT_EQ(away, 0);
  n.flying_pixels = false;
  DepthRenderer clean(scene(), K, n);
  clean.render(Pose::Identity(), 5, 0, b);
  int cleanBetween = 0;
  for (float d : b.depth_m)
    cleanBetween += d > 1.005f && d < 1.995f;
  EXPECT_EQ(cleanBetween, 0);
}

TEST(DepthRenderer, MultipathLengthensConcaveCornersOnly) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  // A corner (two walls at 90 degrees, seen from inside along its bisector)
  // and, for contrast, a flat wall.
  const double s = std::sqrt(0.5);
  TriangleMesh corner = makeQuad({0, -2, 1.2}, {0, 4, 0}, {-2 * s, 0, -2 * s});
  corner.append(makeQuad({0, -2, 1.2}, {2 * s, 0, -2 * s}, {0, 4, 0}));
  KinectNoiseParams n = KinectNoiseParams::off();
  DepthRenderer plain(sceneOf({corner}), K, n);
  n.multipath = true;
  DepthRenderer bent(sceneOf({corner}), K, n);
  RenderBuffers a, b;
  plain.render(Pose::Identity(), 1, 0, a);
  bent.render(Pose::Identity(), 1, 0, b);
  // At the fold the bias is positive (longer), bounded by multipath_max_m.
  const int u0 = static_cast<int>(std::round(K.cx));
  double atFold = 0, onFace = 0;
  for (int v = 180; v < 230; ++v) {
    atFold += b.depth_m[static_cast<std::size_t>(v) * K.width + u0] -
              a.depth_m[static_cast<std::size_t>(v) * K.width + u0];
    onFace += std::abs(b.depth_m[static_cast<std::size_t>(v) * K.width + u0 + 60] -
                       a.depth_m[static_cast<std::size_t>(v) * K.width + u0 + 60]);
  }
  atFold /= 50;
  onFace /= 50;
  EXPECT_GT(atFold, 0.001);
  EXPECT_LE(atFold, n.multipath_max_m + 1e-6);
  EXPECT_LT(onFace, 1e-4);
  // A flat wall gets no bias.
  DepthRenderer wall(sceneOf({tiltedPlane(1.0, 0.3)}), K, n);
  wall.render(Pose::Identity(), 1, 0, b);
  n.multipath = false;
  DepthRenderer wall0(sceneOf({tiltedPlane(1.0, 0.3)}), K, n);
  wall0.render(Pose::Identity(), 1, 0, a);
  double worst = 0;
  for (std::size_t i = 0; i < a.depth_m.size(); ++i)
    worst = std::max(worst, static_cast<double>(std::abs(a.depth_m[i] - b.depth_m[i])));
  EXPECT_LT(worst, 1e-5);
}

TEST(DepthRenderer, SameSeedSameFrameDifferentSeedDifferent) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  DepthRenderer r(sceneOf({tiltedPlane(1.0, 0.2), makeSphere({0, 0, 0.8}, 0.1, 40)}), K,
                  KinectNoiseParams::kinect2());
  RenderBuffers a, b, c;
  r.render(Pose::Identity(), 9, 3, a);
  r.render(Pose::Identity(), 9, 3, b);
  r.render(Pose::Identity(), 10, 3, c);
  EXPECT_EQ(a.depth_m, b.depth_m);
  EXPECT_NE(a.depth_m, c.depth_m);
}

}  // namespace
}  // namespace headscan::sim

// The ground truth's "seen" rule (markCleanlySeenFaces): a face counts only
// where the sensor returned a clean depth for it.
namespace headscan::sim {
namespace {

std::vector<std::uint8_t> seenFaces(const DepthRenderer& r, std::size_t faces) {
  RenderBuffers b;
  r.render(Pose::Identity(), 4, 0, b);
  std::vector<std::uint8_t> seen(faces, 0);
  markCleanlySeenFaces(b, 0, seen);
  return seen;
}

TEST(SeenRule, AFaceSeenHeadOnCountsOneBeyondTheGrazingAngleDoesNot) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  KinectNoiseParams n = KinectNoiseParams::kinect2();
  n.lateral = false;  // the faces' pixels stay where the geometry puts them
  for (auto [deg, expectSeen] :
       {std::pair{0.0, true}, std::pair{60.0, true}, std::pair{80.0, false}}) {
    // 10 cm across at 1.5 m: every ray meets it within 2 degrees of the tilt.
    const TriangleMesh plane = tiltedPlane(1.5, deg * kPi / 180, 0.05);
    const DepthRenderer r(sceneOf({plane}), K, n);
    const auto seen = seenFaces(r, plane.faces.size());
    for (std::size_t f = 0; f < seen.size(); ++f)
      EXPECT_EQ(seen[f] != 0, expectSeen) << deg << " deg, face " << f;
  }
}

TEST(SeenRule, AFaceHitOnlyByFlyingPixelsIsNotSeen) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  // A board at 0.9 m whose right edge runs through pixel column 254, with a
  // wall at 2 m behind. The board's last 1.5 mm is a face of its own: only
  // column 254 hits it, and every pixel of that column has the wall as its
  // right neighbour, 1.1 m away: with flying pixels certain there, the strip
  // is hit only by mixed pixels, which measure neither surface.
  const double z = 0.9;
  const double xe = z * (254 - K.cx) / K.fx;  // column 254's ray on the board
  TriangleMesh board =
      makeQuad({-1.0, -1.0, z}, {0, 2.0, 0}, {xe - 0.001 + 1.0, 0, 0});        // faces 0, 1
  board.append(makeQuad({xe - 0.001, -1.0, z}, {0, 2.0, 0}, {0.0015, 0, 0}));  // faces 2, 3
  const TriangleMesh wall = makeQuad({-5, -5, 2.0}, {10, 0, 0}, {0, 10, 0});
  KinectNoiseParams n = KinectNoiseParams::off();
  n.flying_pixels = true;
  n.flying_probability = 1.0;
  const DepthRenderer mixing(sceneOf({board, wall}), K, n);
  auto seen = seenFaces(mixing, board.faces.size());
  EXPECT_TRUE(seen[0] || seen[1]) << "the board itself is seen";
  EXPECT_FALSE(seen[2] || seen[3]) << "the strip was hit by mixed pixels only";
  // The same strip without the mixing is seen: what the rule leaves out is
  // the mix, not the edge.
  n.flying_pixels = false;
  const DepthRenderer clean(sceneOf({board, wall}), K, n);
  seen = seenFaces(clean, board.faces.size());
  EXPECT_TRUE(seen[2] || seen[3]);
}

// The counted rule agrees with the marked one and counts pixels: a face seen
// head-on across many pixels counts them, one beyond the grazing angle none.
TEST(SeenRule, CountsAreThePixelsThatMarkAFaceSeen) {
  const CameraIntrinsics K = CameraIntrinsics::kinectV2();
  KinectNoiseParams n = KinectNoiseParams::kinect2();
  n.lateral = false;
  for (double deg : {0.0, 80.0}) {
    const TriangleMesh plane = tiltedPlane(1.5, deg * kPi / 180, 0.05);
    // A wall behind it, part 1, fills the rest of the image.
    const DepthRenderer r(sceneOf({plane, tiltedPlane(3.0, 0.0, 5.0)}), K, n);
    RenderBuffers b;
    r.render(Pose::Identity(), 4, 0, b);
    std::vector<std::uint8_t> seen(plane.faces.size(), 0);
    markCleanlySeenFaces(b, 0, seen);
    std::vector<int> pixels(plane.faces.size(), 0);
    countCleanlySeenFaces(b, 0, pixels);
    std::vector<int> wall(2, 0);
    countCleanlySeenFaces(b, 1, wall);
    EXPECT_GT(wall[0] + wall[1], 100000) << "the wall's pixels count for the wall";
    int total = 0;
    for (std::size_t f = 0; f < pixels.size(); ++f) {
      EXPECT_EQ(pixels[f] > 0, seen[f] != 0) << deg << " deg, face " << f;
      total += pixels[f];
    }
    // 10 cm at 1.5 m is about 24 pixels across; the two faces share them.
    if (deg == 0.0) {
      EXPECT_GT(total, 400);
      EXPECT_LT(total, 900);
    } else {
      EXPECT_EQ(total, 0);
    }
  }
}

}  // namespace
}  // namespace headscan::sim
