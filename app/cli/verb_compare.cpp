// headscan compare A B: the distance of mesh A (sampled) to mesh B (the
// reference searched), both ways, optionally after aligning A onto B, with
// an HTML/PNG report (MeshLab's "Hausdorff Distance": SampledMesh = A,
// TargetMesh = B).

#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "app/cli/verb.h"
#include "app/report/compare_report.h"
#include "engine/compare/alignment.h"
#include "engine/compare/distance.h"
#include "engine/compare/hausdorff.h"
#include "engine/core/error.h"
#include "engine/io/mesh_io.h"

namespace headscan::cli {

namespace {

// "ax ay az bx by bz" per line; '#' starts a comment.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> readPairs(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(std::filesystem::path(file), "cannot be opened");
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pairs;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream s(line);
    double v[6];
    int n = 0;
    while (n < 6 && s >> v[n])
      ++n;
    if (n == 0 && s.eof()) continue;
    std::string rest;
    if (n != 6 || (s >> rest))
      throw InputError(
          std::filesystem::path(file),
          "line " + std::to_string(number) + ": expected six numbers (x y z on A, x y z on B)");
    pairs.emplace_back(Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector3d(v[3], v[4], v[5]));
  }
  return pairs;
}

class CompareVerb : public Verb {
 public:
  std::string name() const override { return "compare"; }
  std::string summary() const override {
    return "Distance of mesh A to reference mesh B both ways (Hausdorff, mean, RMS), optional "
           "alignment, "
           "HTML/PNG report";
  }
  void configure(CLI::App& command) override {
    command.add_option("A", a_, "Sampled mesh (e.g. our scan)")->required();
    command.add_option("B", b_, "Reference mesh searched for closest points (e.g. a laser scan)")
        ->required();
    command.add_flag("--align", align_,
                     "Align A onto B first: principal axes, then trimmed point-to-plane ICP");
    command.add_flag("--scale", scale_,
                     "Align with a uniform scale too (implies --align), e.g. m against mm");
    command.add_option(
        "--pairs", pairs_,
        "Coarse alignment from point pairs instead of principal axes (implies --align): "
        "a text file, one 'ax ay az bx by bz' per line, at least 3");
    command
        .add_option("--sampling", sampling_,
                    "How A (and B) are sampled: vertex, edge, face or metro")
        ->capture_default_str();
    command
        .add_option("--samples", samples_,
                    "Samples per mesh (vertex: 0 = all vertices; others: 0 = as many as vertices)")
        ->capture_default_str();
    command.add_option("--seed", seed_, "Random seed of the sampling")->capture_default_str();
    command.add_option(
        "--max-dist", max_dist_,
        "Ignore samples farther than this from the other mesh (inputs' units; MeshLab's MaxDist)");
    command.add_option("--units", units_, "Units of the inputs (B's after --scale): m or mm")
        ->capture_default_str();
    command.add_flag("--signed", signed_,
                     "Signed per-vertex distances (outside positive) when B is closed");
    command.add_flag("--exact-max", exact_max_,
                     "Also search each direction's largest distance over every point of the "
                     "sampled surface, to 0.01 mm (the samples' max only bounds it from below)");
    command.add_flag("--one-way", one_way_,
                     "Only A to B (what one MeshLab Hausdorff run computes)");
    command.add_option("--trim", trim_, "ICP: fraction of closest pairs kept each step, (0, 1]")
        ->capture_default_str();
    command.add_option("--report", report_,
                       "Write stats.json, histogram.csv, a_distance.ply, PNG views, report.html");
    command.add_option("--up", up_, "Up axis of the report views: y or z (default: the taller)");
  }

  int run(Console& console) override {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    const double mm = report::millimetresPerUnit(units_);
    if (up_ != "" && up_ != "y" && up_ != "z")
      throw InputError(std::string("--up"), "expected y or z");
    compare::DistanceParams params;
    params.sampling.method = compare::parseSampling(sampling_, "--sampling");
    params.sampling.samples = samples_;
    params.sampling.seed = seed_;
    params.both_directions = !one_way_;
    params.signed_distance = signed_;
    params.per_vertex = !report_.empty() || signed_;
    if (max_dist_ > 0.0)
      params.max_distance = max_dist_;
    else if (max_dist_ < 0.0)
      throw InputError(std::string("--max-dist"), "must be positive");

    MeshReadReport read_a, read_b;
    TriangleMesh a = readMesh(a_, &read_a);
    const TriangleMesh b = readMesh(b_, &read_b);
    for (const auto& w : read_a.warnings)
      console.warn(w);
    for (const auto& w : read_b.warnings)
      console.warn(w);
    const auto t_read = clock::now();

    std::optional<compare::AlignResult> aligned;
    if (align_ || scale_ || !pairs_.empty()) {
      compare::AlignParams ap;
      ap.scale = scale_;
      ap.trim_fraction = trim_;
      if (!pairs_.empty()) {
        ap.coarse = compare::CoarseAlignment::PointPairs;
        ap.point_pairs = readPairs(pairs_);
      }
      aligned = compare::alignMeshes(a, b, ap, Progress(&console, 0.0, 0.4));
      compare::applySimilarity(a, aligned->transform);
    }
    const auto t_align = clock::now();
    const double start = aligned ? 0.4 : 0.0, end = report_.empty() ? 1.0 : 0.9;
    const double compared = exact_max_ ? start + 0.75 * (end - start) : end;
    const compare::ComparisonResult result =
        compare::compareMeshes(a, b, params, Progress(&console, start, compared));
    // 0.01 mm in the inputs' units; MaxDist does not apply to a maximum.
    const double tolerance = 0.01 / mm;
    std::optional<compare::DirectedHausdorff> exact_ab, exact_ba;
    if (exact_max_) {
      const double half = one_way_ ? end : 0.5 * (compared + end);
      exact_ab = compare::directedHausdorff(a, b, tolerance, Progress(&console, compared, half));
      if (!one_way_)
        exact_ba = compare::directedHausdorff(b, a, tolerance, Progress(&console, half, end));
    }
    const auto t_compare = clock::now();
    console.finishProgress();
    for (const auto& w : result.warnings)
      console.warn(w);

    report::CompareReportOptions options;
    options.name_a = std::filesystem::path(a_).filename().string();
    options.name_b = std::filesystem::path(b_).filename().string();
    options.units = units_;
    options.sampling = sampling_;
    options.requested_samples = samples_;
    options.up_axis = up_.empty() ? 0 : up_[0];
    options.exact_a_to_b = exact_ab;
    options.exact_b_to_a = exact_ba;
    options.exact_tolerance = tolerance;
    nlohmann::json j = report::comparisonJson(result, aligned ? &*aligned : nullptr, options);
    if (!report_.empty()) {
      const report::ReportFiles files = report::writeCompareReport(
          report_, a, result, aligned ? &*aligned : nullptr, options, Progress(&console, 0.9, 1.0));
      console.finishProgress();
      for (std::size_t i = result.warnings.size(); i < files.warnings.size(); ++i)
        console.warn(files.warnings[i]);
      j["report"] = {{"html", files.html.string()}, {"views", files.views.size()}};
    }
    auto seconds = [](auto from, auto to) {
      return std::chrono::duration<double>(to - from).count();
    };
    j["seconds"] = {{"read", seconds(t0, t_read)},
                    {"align", seconds(t_read, t_align)},
                    {"distance", seconds(t_align, t_compare)},
                    {"total", seconds(t0, clock::now())}};
    if (console.json()) {
      console.result(j);
      return 0;
    }
    const double diag = result.bbox_diagonal_a;
    auto pc = [diag](double v) { return diag > 0.0 ? 100.0 * v / diag : 0.0; };
    auto line = [&](const char* name, const compare::DistanceStats& s) {
      console.text(std::string(name) + "  mean " + fixed(s.mean * mm, 4) + " mm (" +
                   fixed(pc(s.mean), 3) + "%)  max " + fixed(s.max * mm, 4) + " mm (" +
                   fixed(pc(s.max), 3) + "%)  RMS " + fixed(s.rms * mm, 4) + " mm (" +
                   fixed(pc(s.rms), 3) + "%)  min " + fixed(s.min * mm, 4) + " mm  samples " +
                   std::to_string(s.samples));
    };
    if (aligned) {
      console.text("alignment (" + aligned->coarse + " + ICP, " +
                   std::to_string(aligned->iterations) + " iterations): rotation " +
                   fixed(aligned->transform.angle() * 180.0 / M_PI, 3) + " deg, scale " +
                   fixed(aligned->transform.scale, 6) + ", residual RMS " +
                   fixed(aligned->rms_point_to_plane * mm, 4) + " mm");
    }
    line("A->B", result.a_to_b.stats);
    if (!one_way_) line("B->A", result.b_to_a.stats);
    console.text("Hausdorff " + fixed(result.hausdorff * mm, 4) + " mm (" +
                 fixed(pc(result.hausdorff), 3) + "% of A's bounding-box diagonal, " +
                 fixed(diag * mm, 2) + " mm)");
    if (exact_ab) {
      std::string text = "exact max: A->B " + fixed(exact_ab->distance * mm, 4) + " mm";
      if (exact_ba) text += ", B->A " + fixed(exact_ba->distance * mm, 4) + " mm";
      console.text(text + " (to 0.01 mm)");
    }
    if (!report_.empty())
      console.text("report: " + (std::filesystem::path(report_) / "report.html").string());
    return 0;
  }

 private:
  std::string a_, b_, pairs_, report_, up_;
  std::string sampling_ = "vertex";
  std::string units_ = "m";
  std::size_t samples_ = 0;
  std::uint64_t seed_ = 0;
  double max_dist_ = 0.0;
  double trim_ = 0.9;
  bool align_ = false, scale_ = false, signed_ = false, one_way_ = false, exact_max_ = false;
};

}  // namespace

HEADSCAN_REGISTER_VERB(CompareVerb);

}  // namespace headscan::cli
