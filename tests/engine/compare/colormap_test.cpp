// The report colour map: ends, the diverging centre, NaN, the robust range.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/compare/colormap.h"

namespace headscan::compare {
namespace {

TEST(Colormap, SequentialGoesFromBlueToRed) {
  const Rgb8 lo = distanceColour(0.0, 0.0, 1.0);
  const Rgb8 hi = distanceColour(1.0, 0.0, 1.0);
  EXPECT_GT(lo.z(), lo.x());
  EXPECT_GT(hi.x(), hi.z());
  EXPECT_EQ(distanceColour(5.0, 0.0, 1.0), hi);  // clamped
}

TEST(Colormap, DivergingIsNeutralAtZero) {
  const Rgb8 zero = distanceColour(0.0, -1.0, 1.0);
  EXPECT_GT(zero.minCoeff(), 230);
  EXPECT_GT(distanceColour(-1.0, -1.0, 1.0).z(), 100);
  EXPECT_GT(distanceColour(1.0, -1.0, 1.0).x(), 100);
}

TEST(Colormap, NanIsGrey) {
  EXPECT_EQ(distanceColour(std::nan(""), 0.0, 1.0), Rgb8(128, 128, 128));
}

TEST(Colormap, RangeIgnoresTheTopPercent) {
  std::vector<float> v(1000);
  for (int i = 0; i < 1000; ++i)
    v[i] = static_cast<float>(i) / 1000.0f;
  v[999] = 100.0f;
  const ColourRange r = colourRange(v, 0.99);
  EXPECT_EQ(r.lo, 0.0);
  EXPECT_NEAR(r.hi, 1.0, 1e-9);  // the 99th percentile, 0.989, rounded up to a round number
  std::vector<float> w = v;
  for (float& x : w)
    x *= 0.7f;  // 99th percentile 0.69: 0.8 is the next round number
  EXPECT_NEAR(colourRange(w, 0.99).hi, 0.8, 1e-9);
  v[0] = -0.5f;
  EXPECT_NEAR(colourRange(v, 0.99).lo, -colourRange(v, 0.99).hi, 0.0);
}

TEST(Colormap, ColourByDistanceStoresQualityAndColour) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.faces = {{0, 1, 2}};
  colourByDistance(mesh, {0.0f, 0.5f, 1.0f}, {0.0, 1.0});
  ASSERT_TRUE(mesh.hasColors());
  ASSERT_TRUE(mesh.hasQuality());
  EXPECT_EQ(mesh.quality[1], 0.5f);
  EXPECT_EQ(mesh.colors[2], distanceColour(1.0, 0.0, 1.0));
}

}  // namespace
}  // namespace headscan::compare
