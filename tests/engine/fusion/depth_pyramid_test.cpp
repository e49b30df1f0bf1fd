#include "engine/fusion/depth_pyramid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "synthetic_scene.h"

namespace headscan::fusion {
namespace {

// A w x h depth map (metres) with depth f(u, v).
template <class F>
DepthMap filledDepth(int w, int h, F f) {
  DepthMap d;
  d.resize(w, h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      d(u, v) = f(u, v);
  return d;
}

// An occlusion edge: a board at 1.0 m (u < 200, its depth growing 1 mm a
// column) before a wall at 1.5 m.
DepthMap boardBeforeWall() {
  return filledDepth(400, 100, [](int u, int) { return u < 200 ? 1.0f + 0.001f * u : 1.5f; });
}

TEST(DepthPyramid, BilateralFilterSmoothsNoiseAndKeepsEdges) {
  // Two planes, 1.0 and 1.3 m, split at u = 256, with 3 mm noise.
  DepthMap in;
  in.resize(512, 424);
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.003f);
  for (int v = 0; v < in.height; ++v)
    for (int u = 0; u < in.width; ++u)
      in(u, v) = (u < 256 ? 1.0f : 1.3f) + noise(rng);
  in(100, 100) = 0;  // a hole stays a hole
  FilterParams fp;
  DepthMap out;
  bilateralFilter(in, fp, out);
  double se_in = 0, se_out = 0;
  int n = 0;
  for (int v = 10; v < 414; ++v)
    for (int u = 10; u < 246; ++u) {
      if (u == 100 && v == 100) continue;
      se_in += (in(u, v) - 1.0) * (in(u, v) - 1.0);
      se_out += (out(u, v) - 1.0) * (out(u, v) - 1.0);
      ++n;
    }
  EXPECT_LT(std::sqrt(se_out / n), 0.5 * std::sqrt(se_in / n));
  EXPECT_EQ(out(100, 100), 0.0f);
  // Next to the edge, neither side leaks into the other.
  for (int v = 10; v < 414; ++v) {
    EXPECT_NEAR(out(255, v), 1.0f, 0.01f);
    EXPECT_NEAR(out(256, v), 1.3f, 0.01f);
  }
}

TEST(DepthPyramid, VectorisedBilateralFilterGivesTheSameBitsAsThePerPixelLoop) {
  // A noisy slanted surface with a step, holes and a ragged border: every
  // kind of window (edge, hole, border) in both paths.
  DepthMap in;
  in.resize(203, 61);  // not a multiple of the 8-pixel lanes
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 0.004f);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (int v = 0; v < in.height; ++v)
    for (int u = 0; u < in.width; ++u) {
      const float d = (u < 90 ? 0.8f : 1.1f) + 0.002f * v + noise(rng);
      in(u, v) = uniform(rng) < 0.08f ? 0.0f : d;
    }
  for (int radius : {2, 3}) {
    FilterParams fp;
    fp.radius_px = radius;
    DepthMap fast, plain;
    bilateralFilter(in, fp, fast, true);
    bilateralFilter(in, fp, plain, false);
    ASSERT_EQ(fast.data.size(), plain.data.size());
    int differing = 0, filtered = 0;
    for (std::size_t i = 0; i < plain.data.size(); ++i) {
      differing += std::memcmp(&fast.data[i], &plain.data[i], sizeof(float)) != 0;
      filtered += plain.data[i] > 0 && plain.data[i] != in.data[i];
    }
    EXPECT_EQ(differing, 0) << "radius " << radius;
    EXPECT_GT(filtered, in.width * in.height / 2) << "the filter must have done something";
  }
}

TEST(DepthPyramid, VertexAndNormalMapsOfAPlane) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, 0.1, -1).normalized();
  test::Scene scene;
  scene.planes.push_back({n, n.dot(Eigen::Vector3d(0, 0, 1.0))});
  const CameraIntrinsics K = test::testCamera();
  DepthPyramid p;
  depthToMetres(scene.render(K, Pose::Identity()), p.depth[0]);
  p.build(K, 3, 0.02f);
  ASSERT_EQ(p.levels, 3);
  for (int l = 0; l < 3; ++l) {
    EXPECT_EQ(p.vertices[l].width, K.width >> l);
    int valid = 0;
    for (std::size_t i = 0; i < p.vertices[l].data.size(); ++i) {
      if (!isValid(p.normals[l].data[i])) continue;
      ++valid;
      EXPECT_NEAR(n.dot(p.vertices[l].data[i].cast<double>()), scene.planes[0].offset, 2e-4);
      EXPECT_GT(p.normals[l].data[i].cast<double>().dot(n), 0.995) << "level " << l;
    }
    EXPECT_GT(valid, p.vertices[l].data.size() * 9 / 10);
  }
}

TEST(DepthPyramid, DepthOutsideTheCameraRangeIsDropped) {
  CameraIntrinsics K = test::testCamera();
  DepthImage raw = DepthImage::zeros(K);
  raw.data[0] = 200;    // 0.2 m: nearer than 0.3 m
  raw.data[1] = 1000;   // 1 m
  raw.data[2] = 60000;  // 60 m
  DepthMap m;
  EXPECT_EQ(depthToMetres(raw, m), 1);
  EXPECT_EQ(m.data[0], 0.0f);
  EXPECT_FLOAT_EQ(m.data[1], 1.0f);
  EXPECT_EQ(m.data[2], 0.0f);
}

// An occlusion edge: a board at 1.0 m (u < 200, tilted: depth grows 1 mm a
// column) before a wall at 1.5 m, with one flying pixel at (200, 50) whose
// depth lies between the two. Every pixel next to the step is dropped with
// keep_smooth 0 (the default); with 1 the clean pixels on both sides, which
// continue their own surfaces, are kept and the mixed one is still dropped.
TEST(DepthPyramid, DepthEdgesDropMixedPixelsAndKeepCleanOnes) {
  DepthMap in = boardBeforeWall();
  in(200, 50) = 1.25f;  // a mix of the board and the wall
  DepthMap both, kept;
  removeDepthEdges(in, 0.02f, both);  // the default: keep_smooth 0
  removeDepthEdges(in, 0.02f, kept, 1.0f);
  for (int v = 1; v < in.height - 1; ++v) {
    if (v >= 49 && v <= 51) continue;  // beside the mixed pixel
    EXPECT_EQ(both(199, v), 0.0f) << v;
    EXPECT_EQ(both(200, v), 0.0f) << v;
    EXPECT_EQ(kept(199, v), in(199, v)) << v;  // the board's rim
    EXPECT_EQ(kept(200, v), in(200, v)) << v;  // the wall beside it
    EXPECT_EQ(kept(100, v), in(100, v)) << v;  // away from the edge
  }
  EXPECT_EQ(kept(200, 50), 0.0f);  // the mix: a jump on both sides
  EXPECT_EQ(both(200, 50), 0.0f);
  // A pixel whose far side does not continue it (a spike) is dropped too.
  in(100, 20) = 1.06f;
  removeDepthEdges(in, 0.02f, kept, 1.0f);
  EXPECT_EQ(kept(100, 20), 0.0f);
}

// The same edge with near_side_only: the board's rim (the near side, which
// continues its own surface) is kept; the wall's pixels beside the step (the
// far side, whose ray may have passed the board's rim) and the mix are
// dropped, and so is a far-side pixel that continues the wall's line.
TEST(DepthPyramid, NearSideOnlyKeepsTheOccludersRimAndDropsTheFarSide) {
  DepthMap in = boardBeforeWall();
  in(200, 50) = 1.25f;  // a mix of the board and the wall
  in(150, 30) = 1.12f;  // a spike on the board
  DepthMap near, both;
  removeDepthEdges(in, 0.02f, near, 1.0f, true);
  removeDepthEdges(in, 0.02f, both, 1.0f, false);
  for (int v = 1; v < in.height - 1; ++v) {
    if (v >= 49 && v <= 51) continue;
    EXPECT_EQ(near(199, v), in(199, v)) << v;  // the board's rim
    EXPECT_EQ(near(200, v), 0.0f) << v;        // the wall beside it
    EXPECT_EQ(both(200, v), in(200, v)) << v;  // kept by the two-sided rule
  }
  EXPECT_EQ(near(200, 50), 0.0f);  // the mix
  EXPECT_EQ(near(150, 30), 0.0f);  // the spike: a jump on both sides
  // A step seen the other way round (the wall on the left): the rim is the
  // board's first column.
  in = filledDepth(400, 100, [](int u, int) { return u < 200 ? 1.5f : 1.0f + 0.001f * (400 - u); });
  removeDepthEdges(in, 0.02f, near, 1.0f, true);
  EXPECT_EQ(near(200, 20), in(200, 20));
  EXPECT_EQ(near(199, 20), 0.0f);
  // keep_smooth 0 drops both sides whatever near_side_only says.
  removeDepthEdges(in, 0.02f, near, 0.0f, true);
  EXPECT_EQ(near(200, 20), 0.0f);
}

// The top of a crown against the far wall: a surface at 1.0 m rising 5 mm a
// row towards its rim at v = 50, above it the wall at 3 m; in the rim's row
// the pixels beside (100, 50) missed the crown (lateral blur) and read the
// wall. That rim pixel, background on both sides along u, is kept with
// near_side_only because the crown continues it along v; a mix in the same
// place (between crown and wall) and a pixel with nothing below it are not.
TEST(DepthPyramid, NearSideOnlyKeepsACrownsOutermostPixel) {
  DepthMap in =
      filledDepth(200, 100, [](int, int v) { return v < 50 ? 3.0f : 1.0f + 0.005f * (v - 50); });
  for (int u = 0; u < in.width; ++u)
    if (u % 2) in(u, 50) = 3.0f;  // every other rim pixel missed the crown
  DepthMap near, both;
  removeDepthEdges(in, 0.02f, near, 1.0f, true);
  removeDepthEdges(in, 0.02f, both, 1.0f, false);
  EXPECT_EQ(near(100, 50), in(100, 50));
  EXPECT_EQ(both(100, 50), 0.0f);  // the two-sided rule: a jump on both sides
  EXPECT_EQ(near(101, 50), 0.0f);  // the wall read through the rim: far side
  EXPECT_EQ(near(100, 49), 0.0f);  // the wall above the rim: far side
  EXPECT_EQ(near(100, 60), in(100, 60));
  in(100, 50) = 1.6f;  // a mix of crown and wall instead
  removeDepthEdges(in, 0.02f, near, 1.0f, true);
  EXPECT_EQ(near(100, 50), 0.0f);
  in(100, 50) = 1.0f;
  in(100, 51) = 3.0f;  // nothing of the crown below it: an isolated return
  removeDepthEdges(in, 0.02f, near, 1.0f, true);
  EXPECT_EQ(near(100, 50), 0.0f);
}

// near_min_gap: the board's rim before a NEAR background (4 cm behind: a
// jump, but less than 3 x the 2 % threshold) is dropped, before the far wall
// (50 cm) kept; with 0 both are kept. Why: mixes of the rim and a near
// background (uniform between the two depths, as the simulator makes them)
// pass the rim's line test in a good fraction of cases and would be kept as
// the rim, before the far wall hardly ever.
TEST(DepthPyramid, NearSideMinGapDropsRimsBeforeANearBackground) {
  const auto scene = [](float background) {
    return filledDepth(400, 100, [=](int u, int) { return u < 200 ? 1.0f : background; });
  };
  DepthMap out;
  for (const float bg : {1.04f, 1.5f}) {
    const DepthMap in = scene(bg);
    removeDepthEdges(in, 0.02f, out, 1.0f, true, 0.0f);
    EXPECT_EQ(out(199, 50), in(199, 50)) << bg;
    removeDepthEdges(in, 0.02f, out, 1.0f, true, 3.0f);
    EXPECT_EQ(out(199, 50), bg > 1.1f ? in(199, 50) : 0.0f) << bg;
    EXPECT_EQ(out(100, 50), in(100, 50)) << bg;  // away from the step
  }
  // Mixes in the rim's column (every other row, so each has the board's rim
  // pixel above and below it), uniform between the board and the background.
  std::mt19937 rng(7);
  const auto keptMixes = [&](float bg, float gap) {
    DepthMap in = scene(bg);
    std::uniform_real_distribution<float> mix(1.0f, bg);
    for (int v = 2; v < in.height - 2; v += 2)
      in(199, v) = mix(rng);
    removeDepthEdges(in, 0.02f, out, 1.0f, true, gap);
    int kept = 0, n = 0;
    for (int v = 2; v < in.height - 2; v += 2, ++n)
      kept += out(199, v) > 0 && std::fabs(out(199, v) - 1.0f) > 0.005f;  // off the board
    return static_cast<double>(kept) / n;
  };
  EXPECT_GT(keptMixes(1.045f, 0.0f), 0.15);  // a near background: many mixes pass
  EXPECT_EQ(keptMixes(1.045f, 3.0f), 0.0);
  EXPECT_LT(keptMixes(3.0f, 3.0f), 0.05);  // the far wall: hardly any
}

// The strict map that removeDepthEdges writes in the same pass is the
// two-sided rule's output (what tracking uses), and asking for it changes
// nothing in `out`.
TEST(DepthPyramid, StrictOutputIsTheTwoSidedRule) {
  DepthMap in = boardBeforeWall();
  in(200, 50) = 1.25f;  // a mix
  for (int u = 0; u < in.width; u += 3)
    in(u, 10) = 3.0f;  // a ragged row
  DepthMap out, strict, alone, two_sided;
  removeDepthEdges(in, 0.02f, out, 1.0f, true, 3.0f, &strict);
  removeDepthEdges(in, 0.02f, alone, 1.0f, true, 3.0f);
  removeDepthEdges(in, 0.02f, two_sided, 0.0f);
  EXPECT_EQ(out.data, alone.data);
  EXPECT_EQ(strict.data, two_sided.data);
  int rims = 0;
  for (std::size_t i = 0; i < out.data.size(); ++i)
    rims += out.data[i] > 0 && !(strict.data[i] > 0);
  EXPECT_GT(rims, 90);  // the board's rim column at least
}

}  // namespace
}  // namespace headscan::fusion
