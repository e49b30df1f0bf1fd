#pragma once
// The boundary between the report and its VTK view renderer.
//
// VTK (and the X, OpenGL and font libraries it brings) is about a hundred
// shared libraries; loading and relocating them costs a command tenths of a
// second before it does anything. So the renderer is a module of its own,
// `headscan_report_views.so`, built beside the `headscan` executable and
// opened with dlopen only when a report asks for views. Both sides are built
// from this tree by the same compiler in the same build, so C++ types cross
// the boundary; the entry point itself is `extern "C"` so that dlsym finds it
// by a plain name, and it never lets an exception out.

#include <string>
#include <vector>

#include "engine/core/mesh.h"

namespace headscan::report {

/// Bumped whenever RenderViewsRequest or RenderViewsResult change, so that a
/// stale module left beside a newer executable is refused, not misread.
inline constexpr int kRenderViewsAbi = 2;

struct RenderViewsRequest {
  int abi = kRenderViewsAbi;
  /// The mesh to draw: vertex quality = distance in mm (coloured through
  /// `lut_rgb`), optional vertex normals for smooth shading.
  const TriangleMesh* mesh = nullptr;
  double range_lo_mm = 0.0, range_hi_mm = 1.0;  // colour-bar range, millimetres
  double colour_percentile = 0.99;              // which percentile range_hi_mm is, for the legend
  /// 256 RGB triples (0..255) from range_lo_mm to range_hi_mm: the report's
  /// colour map, computed by the caller so that the module needs no engine code.
  std::vector<unsigned char> lut_rgb;
  std::string dir;  // where view_<name>.png go (exists)
  std::string name_a, name_b;
  int image_size = 1000;  // pixels, height of each view
  char up_axis = 0;       // 'y', 'z', or 0: the taller of the two
};

struct RenderViewsResult {
  std::vector<std::string> files;  // the PNGs written, front, left, right, back
  std::string error;               // set when rendering failed (nothing thrown)
};

}  // namespace headscan::report

/// The module's entry point, looked up by this name. Returns 0 on success,
/// 1 with `result->error` set on failure, 2 when `request->abi` is not the
/// module's kRenderViewsAbi.
extern "C" int headscan_render_distance_views(const headscan::report::RenderViewsRequest* request,
                                              headscan::report::RenderViewsResult* result);
