#pragma once
// The accuracy report of `headscan compare --report DIR` (and of the studio's
// compare panel): stats.json, histogram.csv, a PLY of A coloured by its
// distance to B (quality and colour, readable by MeshLab), four PNG views
// with a colour bar in millimetres, and report.html with the table of Zhang
// et al. (Table 1: mean / max / RMS in mm and in % of the bounding-box
// diagonal, each direction). Rendering uses VTK offscreen; the engine stays
// free of it.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/compare/alignment.h"
#include "engine/compare/colormap.h"
#include "engine/compare/distance.h"
#include "engine/compare/hausdorff.h"
#include "engine/core/mesh.h"
#include "engine/core/progress.h"

namespace headscan::report {

struct CompareReportOptions {
  std::string name_a = "A";  // shown in the report (usually the file names)
  std::string name_b = "B";
  std::string units = "mm";  // the inputs' units (B's, after alignment): "m" or "mm"
  std::string sampling;      // how A and B were sampled, for the record
  std::size_t requested_samples = 0;
  double colour_percentile = 0.99;  // top of the colour range (fraction of |distance|)
  int image_size = 1000;            // pixels, square views
  /// Which axis is up in the views: 'y', 'z', or 0 to guess (the taller of y and z).
  char up_axis = 0;
  /// Each direction's largest distance over every point (compare --exact-max),
  /// when searched; B -> A only both ways. In the JSON as "exact_max".
  std::optional<compare::DirectedHausdorff> exact_a_to_b, exact_b_to_a;
  double exact_tolerance = 0;  // inputs' units
};

/// Millimetres per unit of `units` ("mm" 1, "m" 1000). @throws InputError otherwise.
double millimetresPerUnit(const std::string& units);

/// The result as JSON, in the inputs' units, with the figures also in mm and
/// in % of A's bounding-box diagonal (MeshLab's convention: the sampled mesh's).
/// `align` may be null when no alignment ran.
nlohmann::json comparisonJson(const compare::ComparisonResult& result,
                              const compare::AlignResult* align,
                              const CompareReportOptions& options);

struct ReportFiles {
  std::filesystem::path stats_json, histogram_csv, coloured_ply, html;
  std::vector<std::filesystem::path> views;  // empty when no display was available
  std::vector<std::string> warnings;
};

/// Writes the whole report into `dir` (created if needed). `a` is A as it was
/// compared (after alignment), with one distance per vertex in
/// `result.vertex_distance_a`.
/// @throws InputError when the directory or a file cannot be written;
///         Cancelled when progress is cancelled.
ReportFiles writeCompareReport(const std::filesystem::path& dir, const TriangleMesh& a,
                               const compare::ComparisonResult& result,
                               const compare::AlignResult* align,
                               const CompareReportOptions& options,
                               const Progress& progress = Progress());

/// Renders `mesh` (vertex quality = distance in mm) with the report colour map
/// from the front, left, right and back into `dir`/view_<name>.png, each with
/// a colour bar in millimetres. Needs an X display (run under `xvfb-run -a`):
/// without one it renders nothing and returns an empty list. The rendering is
/// done by the VTK module headscan_report_views.so, loaded on the first call
/// (render_module.h), so a process that writes no views never loads VTK.
/// @throws InputError when the module cannot be found or loaded, or a PNG
///         cannot be written.
std::vector<std::filesystem::path> renderDistanceViews(const TriangleMesh& mesh,
                                                       const compare::ColourRange& range_mm,
                                                       const std::filesystem::path& dir,
                                                       const CompareReportOptions& options);

/// Where renderDistanceViews looks for its module: $HEADSCAN_REPORT_MODULE alone
/// when it is set; otherwise, in order, beside the executable (the build tree's app/),
/// <exe>/../lib/headscan/ (an installed tree), and the path this build wrote it to.
std::vector<std::filesystem::path> renderModuleCandidates();

}  // namespace headscan::report
