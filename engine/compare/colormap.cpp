#include "engine/compare/colormap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace headscan::compare {

namespace {

struct Stop {
  double t;
  double r, g, b;
};

Rgb8 ramp(double t, const Stop* stops, std::size_t n) {
  t = std::clamp(t, 0.0, 1.0);
  std::size_t i = 1;
  while (i < n - 1 && t > stops[i].t)
    ++i;
  const Stop& a = stops[i - 1];
  const Stop& b = stops[i];
  const double u = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  auto mix = [u](double x, double y) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(x + u * (y - x), 0.0, 1.0) * 255.0));
  };
  return Rgb8(mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b));
}

// Slightly muted primaries so that shading on the rendered views still reads.
constexpr std::array<Stop, 5> kSequential{{{0.00, 0.10, 0.20, 0.85},
                                           {0.25, 0.05, 0.75, 0.90},
                                           {0.50, 0.15, 0.80, 0.25},
                                           {0.75, 0.95, 0.85, 0.10},
                                           {1.00, 0.85, 0.10, 0.10}}};
constexpr std::array<Stop, 5> kDiverging{{{0.00, 0.02, 0.19, 0.58},
                                          {0.25, 0.40, 0.65, 0.95},
                                          {0.50, 0.95, 0.95, 0.95},
                                          {0.75, 0.96, 0.55, 0.40},
                                          {1.00, 0.65, 0.02, 0.12}}};

}  // namespace

Rgb8 distanceColour(double value, double lo, double hi) {
  if (!std::isfinite(value)) return Rgb8(128, 128, 128);
  const double span = hi - lo;
  const double t = span > 0.0 ? (value - lo) / span : 0.0;
  if (lo < 0.0) return ramp(t, kDiverging.data(), kDiverging.size());
  return ramp(t, kSequential.data(), kSequential.size());
}

ColourRange colourRange(const std::vector<float>& values, double percentile) {
  std::vector<float> magnitudes;
  magnitudes.reserve(values.size());
  bool negative = false;
  for (float v : values) {
    if (!std::isfinite(v)) continue;
    negative = negative || v < 0.0f;
    magnitudes.push_back(std::abs(v));
  }
  ColourRange range;
  if (magnitudes.empty()) return range;
  const auto k = static_cast<std::size_t>(
      std::clamp(percentile, 0.0, 1.0) * static_cast<double>(magnitudes.size() - 1) + 0.5);
  std::nth_element(magnitudes.begin(), magnitudes.begin() + static_cast<std::ptrdiff_t>(k),
                   magnitudes.end());
  double p = magnitudes[k];
  if (!(p > 0.0)) p = *std::max_element(magnitudes.begin(), magnitudes.end());
  if (!(p > 0.0)) p = 1.0;  // identical meshes: any non-empty range shows all blue
  // Round up to 1, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 times a power of ten, so a
  // colour bar with six labels reads in round steps.
  const double decade = std::pow(10.0, std::floor(std::log10(p)));
  for (double m : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0}) {
    if (m * decade >= p * (1.0 - 1e-9)) {
      p = m * decade;
      break;
    }
  }
  range.lo = negative ? -p : 0.0;
  range.hi = p;
  return range;
}

void colourByDistance(TriangleMesh& mesh, const std::vector<float>& values,
                      const ColourRange& range) {
  mesh.colors.resize(mesh.vertices.size());
  mesh.quality.resize(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const double v = i < values.size() ? values[i] : std::nan("");
    mesh.colors[i] = distanceColour(v, range.lo, range.hi);
    mesh.quality[i] = static_cast<float>(v);
  }
}

}  // namespace headscan::compare
