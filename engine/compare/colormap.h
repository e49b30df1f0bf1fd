#pragma once
// The colour map of distance reports, shared by the PLY colours and the
// rendered views so both read the same way.

#include <cstdint>
#include <vector>

#include "engine/core/mesh.h"

namespace headscan::compare {

/// Colour of `value` in [lo, hi] (clamped). Unsigned ranges (lo >= 0) use a
/// blue-cyan-green-yellow-red ramp (CloudCompare's default for distances,
/// what metrology readers expect: blue is close, red far); ranges that cross
/// zero use a diverging blue-white-red map centred on zero (inside blue,
/// outside red). NaN gives grey.
Rgb8 distanceColour(double value, double lo, double hi);

/// The colour range a report uses for `values`: [0, p] for unsigned values
/// where p is the `percentile` (0..1) of them, so that a few outliers do not
/// wash the map out; [-p, p] of |values| when some are negative. p is rounded
/// up to a round number (1, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 times a power of ten).
struct ColourRange {
  double lo = 0.0;
  double hi = 1.0;
};
ColourRange colourRange(const std::vector<float>& values, double percentile = 0.99);

/// Colours every vertex of `mesh` by `values` (one per vertex) and stores
/// the values as vertex quality.
void colourByDistance(TriangleMesh& mesh, const std::vector<float>& values,
                      const ColourRange& range);

}  // namespace headscan::compare
