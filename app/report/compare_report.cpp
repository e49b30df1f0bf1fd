#include "app/report/compare_report.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "engine/core/error.h"
#include "engine/io/mesh_io.h"

namespace headscan::report {

namespace fs = std::filesystem;
using nlohmann::json;

double millimetresPerUnit(const std::string& units) {
  if (units == "mm") return 1.0;
  if (units == "m") return 1000.0;
  throw InputError(std::string("--units"), "unknown unit '" + units + "' (expected m or mm)");
}

namespace {

json statsJson(const compare::DistanceStats& s, double mm, double diagonal) {
  auto percent = [diagonal](double v) { return diagonal > 0.0 ? 100.0 * v / diagonal : 0.0; };
  return json{
      {"samples", s.samples},
      {"ignored", s.ignored},
      {"min", s.min},
      {"max", s.max},
      {"mean", s.mean},
      {"rms", s.rms},
      {"mm",
       {{"min", s.min * mm}, {"max", s.max * mm}, {"mean", s.mean * mm}, {"rms", s.rms * mm}}},
      {"percent_of_diagonal",
       {{"min", percent(s.min)},
        {"max", percent(s.max)},
        {"mean", percent(s.mean)},
        {"rms", percent(s.rms)}}}};
}

json alignmentJson(const compare::AlignResult& a) {
  const Eigen::Matrix4d m = a.transform.matrix();
  json matrix = json::array();
  for (int r = 0; r < 4; ++r)
    matrix.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return json{
      {"coarse", a.coarse},
      {"iterations", a.iterations},
      {"converged", a.converged},
      {"scale", a.transform.scale},
      {"rotation_deg", a.transform.angle() * 180.0 / M_PI},
      {"translation",
       {a.transform.translation.x(), a.transform.translation.y(), a.transform.translation.z()}},
      {"matrix_a_to_b", matrix},
      {"rms_point_to_plane", a.rms_point_to_plane},
      {"rms_point_to_point", a.rms_point_to_point},
      {"kept_fraction", a.kept_fraction}};
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw InputError(file, "cannot be written");
  out << text;
  if (!out) throw InputError(file, "writing failed (disk full?)");
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string htmlEscape(const std::string& in) {
  std::string out;
  for (char c : in) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string histogramCsv(const compare::ComparisonResult& r, double mm) {
  std::ostringstream s;
  s << "direction,bin_low_mm,bin_high_mm,count,fraction\n";
  auto rows = [&s, mm](const char* name, const compare::DirectionalDistances& d) {
    std::size_t total = 0;
    for (std::size_t c : d.histogram.counts)
      total += c;
    for (std::size_t i = 0; i < d.histogram.counts.size(); ++i) {
      const double lo = (d.histogram.lower + d.histogram.bin_width * static_cast<double>(i)) * mm;
      s << name << ',' << lo << ',' << lo + d.histogram.bin_width * mm << ','
        << d.histogram.counts[i] << ','
        << (total ? static_cast<double>(d.histogram.counts[i]) / static_cast<double>(total) : 0.0)
        << '\n';
    }
  };
  rows("a_to_b", r.a_to_b);
  if (r.b_to_a.stats.samples > 0) rows("b_to_a", r.b_to_a);
  return s.str();
}

// A small SVG bar chart of the A->B histogram, so the HTML needs no script.
std::string histogramSvg(const compare::DirectionalDistances& d, double mm) {
  const int w = 640, h = 220, left = 50, bottom = 30;
  std::size_t peak = 1;
  for (std::size_t c : d.histogram.counts)
    peak = std::max(peak, c);
  std::ostringstream s;
  s << "<svg width='" << w << "' height='" << h
    << "' xmlns='http://www.w3.org/2000/svg' font-family='sans-serif' "
    << "font-size='11'>";
  const std::size_t n = d.histogram.counts.size();
  const double bw =
      static_cast<double>(w - left - 10) / static_cast<double>(std::max<std::size_t>(1, n));
  for (std::size_t i = 0; i < n; ++i) {
    const double bh = static_cast<double>(h - bottom - 10) *
                      static_cast<double>(d.histogram.counts[i]) / static_cast<double>(peak);
    s << "<rect x='" << left + bw * static_cast<double>(i) << "' y='" << h - bottom - bh
      << "' width='" << bw * 0.9 << "' height='" << bh << "' fill='#4a7bd0'/>";
  }
  s << "<line x1='" << left << "' y1='" << h - bottom << "' x2='" << w - 10 << "' y2='"
    << h - bottom << "' stroke='black'/>";
  for (int k = 0; k <= 4; ++k) {
    const double x = left + (w - left - 10) * k / 4.0;
    const double v = d.histogram.bin_width * static_cast<double>(n) * mm * k / 4.0;
    s << "<text x='" << x << "' y='" << h - bottom + 15 << "' text-anchor='middle'>" << fixed(v, 3)
      << "</text>";
  }
  s << "<text x='" << (w + left) / 2 << "' y='" << h - 2
    << "' text-anchor='middle'>distance A to B (mm)</text>";
  s << "<text x='12' y='" << (h - bottom) / 2 << "' transform='rotate(-90 12 " << (h - bottom) / 2
    << ")' text-anchor='middle'>samples</text></svg>";
  return s.str();
}

std::string html(const json& j, const compare::ComparisonResult& r,
                 const std::vector<fs::path>& views, const CompareReportOptions& o,
                 const std::vector<std::string>& warnings, double mm) {
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>headscan compare: "
    << htmlEscape(o.name_a) << " vs " << htmlEscape(o.name_b)
    << "</title>\n<style>body{font-family:sans-serif;margin:2em;color:#222}"
    << "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:4px "
       "10px;text-align:right}"
    << "th{background:#eee}td:first-child{text-align:left}.views "
       "img{width:45%;margin:0.5%;border:1px solid #ddd}"
    << ".note{color:#666;font-size:90%}</style></head><body>\n";
  s << "<h1>Accuracy comparison</h1>\n<p><b>A</b> (sampled): " << htmlEscape(o.name_a)
    << "<br><b>B</b> (reference): " << htmlEscape(o.name_b) << "</p>\n";
  const double diag = r.bbox_diagonal_a;
  s << "<table><tr><th rowspan=2>direction</th><th colspan=3>distance (mm)</th><th colspan=3>% of "
       "bounding-box "
       "diagonal of A ("
    << fixed(diag * mm, 1) << " mm)</th><th rowspan=2>samples</th></tr>\n"
    << "<tr><th>mean</th><th>max</th><th>RMS</th><th>mean</th><th>max</th><th>RMS</th></tr>\n";
  auto row = [&](const char* name, const compare::DistanceStats& st) {
    auto pc = [diag](double v) { return diag > 0.0 ? 100.0 * v / diag : 0.0; };
    s << "<tr><td>" << name << "</td><td>" << fixed(st.mean * mm, 3) << "</td><td>"
      << fixed(st.max * mm, 3) << "</td><td>" << fixed(st.rms * mm, 3) << "</td><td>"
      << fixed(pc(st.mean), 3) << "</td><td>" << fixed(pc(st.max), 3) << "</td><td>"
      << fixed(pc(st.rms), 3) << "</td><td>" << st.samples << "</td></tr>\n";
  };
  row("A &rarr; B", r.a_to_b.stats);
  if (r.b_to_a.stats.samples > 0) row("B &rarr; A", r.b_to_a.stats);
  s << "</table>\n<p>Two-sided Hausdorff distance: <b>" << fixed(r.hausdorff * mm, 3) << " mm</b> ("
    << fixed(diag > 0 ? 100.0 * r.hausdorff / diag : 0.0, 3)
    << " % of the diagonal). Sampling: " << htmlEscape(o.sampling) << ".</p>\n";
  if (o.exact_a_to_b) {
    s << "<p>Over every point, to " << fixed(o.exact_tolerance * mm, 3) << " mm: <b>"
      << fixed(j["exact_max"]["hausdorff"].get<double>() * mm, 3) << " mm</b> (A &rarr; B "
      << fixed(o.exact_a_to_b->distance * mm, 3) << " mm";
    if (o.exact_b_to_a) s << ", B &rarr; A " << fixed(o.exact_b_to_a->distance * mm, 3) << " mm";
    s << "; the samples' maximum can only fall short of it).</p>\n";
  }
  if (j.contains("alignment") && !j["alignment"].is_null()) {
    const json& a = j["alignment"];
    s << "<h2>Alignment</h2><p>Coarse: " << a["coarse"].get<std::string>()
      << "; ICP iterations: " << a["iterations"].get<int>()
      << (a["converged"].get<bool>() ? " (converged)" : " (not converged)") << "; rotation "
      << fixed(a["rotation_deg"].get<double>(), 3) << "&deg;, scale "
      << fixed(a["scale"].get<double>(), 6) << ", translation ("
      << fixed(a["translation"][0].get<double>(), 4) << ", "
      << fixed(a["translation"][1].get<double>(), 4) << ", "
      << fixed(a["translation"][2].get<double>(), 4) << ") " << htmlEscape(o.units)
      << "; residual RMS point-to-plane " << fixed(a["rms_point_to_plane"].get<double>() * mm, 4)
      << " mm over " << fixed(100.0 * a["kept_fraction"].get<double>(), 1)
      << "% of the samples.</p>\n";
  }
  s << "<h2>Distance of A to B</h2>\n";
  if (views.empty()) {
    s << "<p class='note'>No views were rendered (no X display; run under <code>xvfb-run "
         "-a</code>).</p>\n";
  } else {
    s << "<div class='views'>";
    for (const fs::path& v : views)
      s << "<img src='" << v.filename().string() << "' alt='" << v.stem().string() << "'>";
    s << "</div>\n<p class='note'>Blue is close to B, red is far; colours saturate at the "
      << fixed(100.0 * o.colour_percentile, 0)
      << "th percentile of the per-vertex distances.</p>\n";
  }
  s << "<h2>Histogram (A &rarr; B)</h2>\n" << histogramSvg(r.a_to_b, mm) << "\n";
  if (!warnings.empty()) {
    s << "<h2>Warnings</h2><ul>";
    for (const auto& w : warnings)
      s << "<li>" << htmlEscape(w) << "</li>";
    s << "</ul>\n";
  }
  s << "<p class='note'>Files: stats.json, histogram.csv, a_distance.ply (vertex quality = "
       "distance in mm). "
       "Written by headscan compare.</p>\n</body></html>\n";
  return s.str();
}

}  // namespace

json comparisonJson(const compare::ComparisonResult& r, const compare::AlignResult* align,
                    const CompareReportOptions& o) {
  const double mm = millimetresPerUnit(o.units);
  json j;
  j["a"] = o.name_a;
  j["b"] = o.name_b;
  j["units"] = o.units;
  j["sampling"] = {{"method", o.sampling}, {"requested_samples", o.requested_samples}};
  j["a_to_b"] = statsJson(r.a_to_b.stats, mm, r.bbox_diagonal_a);
  j["b_to_a"] =
      r.b_to_a.stats.samples > 0 ? statsJson(r.b_to_a.stats, mm, r.bbox_diagonal_a) : json(nullptr);
  j["hausdorff"] = r.hausdorff;
  j["hausdorff_mm"] = r.hausdorff * mm;
  j["bbox_diagonal"] = r.bbox_diagonal_a;
  j["bbox_diagonal_of"] = "A (the sampled mesh, as MeshLab)";
  j["bbox_diagonal_b"] = r.bbox_diagonal_b;
  j["signed_per_vertex"] = r.is_signed;
  j["alignment"] = align ? alignmentJson(*align) : json(nullptr);
  j["warnings"] = r.warnings;
  if (o.exact_a_to_b) {
    const auto& ab = *o.exact_a_to_b;
    const double h = std::max(ab.distance, o.exact_b_to_a ? o.exact_b_to_a->distance : 0.0);
    auto where = [](const compare::DirectedHausdorff& d) {
      return json::array({d.where.x(), d.where.y(), d.where.z()});
    };
    j["exact_max"] = {{"a_to_b", ab.distance},
                      {"a_to_b_at", where(ab)},
                      {"b_to_a", o.exact_b_to_a ? json(o.exact_b_to_a->distance) : json(nullptr)},
                      {"b_to_a_at", o.exact_b_to_a ? where(*o.exact_b_to_a) : json(nullptr)},
                      {"hausdorff", h},
                      {"tolerance", o.exact_tolerance},
                      {"mm", {{"hausdorff", h * mm}, {"tolerance", o.exact_tolerance * mm}}}};
  }
  return j;
}

ReportFiles writeCompareReport(const fs::path& dir, const TriangleMesh& a,
                               const compare::ComparisonResult& result,
                               const compare::AlignResult* align,
                               const CompareReportOptions& options, const Progress& progress) {
  const double mm = millimetresPerUnit(options.units);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(dir, "the report directory cannot be created: " + ec.message());
  if (result.vertex_distance_a.size() != a.vertices.size())
    throw InputError(std::string("report"),
                     "per-vertex distances of A are missing (compare with per_vertex on)");

  ReportFiles files;
  files.warnings = result.warnings;
  const json j = comparisonJson(result, align, options);
  files.stats_json = dir / "stats.json";
  writeText(files.stats_json, j.dump(2) + "\n");
  files.histogram_csv = dir / "histogram.csv";
  writeText(files.histogram_csv, histogramCsv(result, mm));
  progress.report(0.1, "report");

  // The coloured copy of A: distance in mm as quality, the report colour map as colour.
  TriangleMesh coloured = a;
  std::vector<float> distance_mm(result.vertex_distance_a.size());
  for (std::size_t i = 0; i < distance_mm.size(); ++i)
    distance_mm[i] = static_cast<float>(result.vertex_distance_a[i] * mm);
  const compare::ColourRange range = compare::colourRange(distance_mm, options.colour_percentile);
  compare::colourByDistance(coloured, distance_mm, range);
  coloured.computeVertexNormals();
  files.coloured_ply = dir / "a_distance.ply";
  MeshWriteOptions wo;
  wo.comment = "headscan compare: vertex quality = distance to " + options.name_b + " in mm";
  writeMesh(files.coloured_ply, coloured, wo);
  progress.report(0.3, "report");
  progress.checkCancelled();

  files.views = renderDistanceViews(coloured, range, dir, options);
  if (files.views.empty())
    files.warnings.push_back(
        "no X display: the PNG views were not rendered (run under xvfb-run -a)");
  progress.report(0.9, "report");
  files.html = dir / "report.html";
  writeText(files.html, html(j, result, files.views, options, files.warnings, mm));
  progress.report(1.0, "report");
  return files;
}

}  // namespace headscan::report
