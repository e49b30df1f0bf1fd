#include "engine/print/slicer.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "engine/core/error.h"
#include "engine/print/process.h"

namespace headscan {

using print_detail::findExecutable;
using print_detail::runProcess;

namespace {

InputError err(const std::string& source, const std::string& reason) {
  return InputError(source, reason);
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string lastLines(const std::string& text, int n) {
  std::size_t pos = text.size();
  int found = 0;
  while (pos > 0 && found <= n) {
    pos = text.rfind('\n', pos - 1);
    if (pos == std::string::npos) {
      pos = 0;
      break;
    }
    ++found;
  }
  return text.substr(pos);
}

// PrusaSlicer logs "[trace]"/"[debug]" lines to stderr: drop them for messages.
std::string withoutLogLines(const std::string& text) {
  std::stringstream in(text), out;
  std::string line;
  while (std::getline(in, line))
    if (line.find("] [trace]") == std::string::npos &&
        line.find("] [debug]") == std::string::npos && line.find("] [info]") == std::string::npos)
      out << line << '\n';
  return out.str();
}

}  // namespace

bool slicerAvailable(const std::string& executable) {
  return !findExecutable(executable).empty();
}

double parsePrintTime(const std::string& text) {
  static const std::regex part(R"((\d+)\s*([dhms]))");
  double total = 0;
  bool any = false;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), part); it != std::sregex_iterator();
       ++it) {
    const double v = std::stod((*it)[1].str());
    switch ((*it)[2].str()[0]) {
      case 'd':
        total += v * 86400;
        break;
      case 'h':
        total += v * 3600;
        break;
      case 'm':
        total += v * 60;
        break;
      case 's':
        total += v;
        break;
    }
    any = true;
  }
  return any ? total : -1.0;
}

SliceResult parsePrusaGcode(const std::filesystem::path& gcode) {
  std::ifstream in(gcode);
  if (!in) throw InputError(gcode, "cannot read the G-code");
  SliceResult r;
  r.gcode = gcode;
  bool haveFilament = false, haveTime = false;
  std::string line;
  auto valueAfter = [](const std::string& l) {
    const auto eq = l.find('=');
    return eq == std::string::npos ? std::string() : l.substr(eq + 1);
  };
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != ';') continue;
    if (line.rfind(";LAYER_CHANGE", 0) == 0) {
      ++r.layers;
    } else if (line.rfind(";Z:", 0) == 0) {
      r.max_z_mm = std::max(r.max_z_mm, std::atof(line.c_str() + 3));
    } else if (line.rfind("; filament used [mm] =", 0) == 0) {
      r.filament_mm = std::atof(valueAfter(line).c_str());
      haveFilament = true;
    } else if (line.rfind("; filament used [cm3] =", 0) == 0) {
      r.filament_cm3 = std::atof(valueAfter(line).c_str());
    } else if (line.rfind("; total filament used [g] =", 0) == 0 ||
               line.rfind("; filament used [g] =", 0) == 0) {
      r.filament_g = std::atof(valueAfter(line).c_str());
    } else if (line.rfind("; estimated printing time (normal mode) =", 0) == 0) {
      std::string t = valueAfter(line);
      t.erase(0, t.find_first_not_of(' '));
      r.print_time_text = t;
      r.print_time_s = parsePrintTime(t);
      haveTime = r.print_time_s >= 0;
    }
  }
  if (!haveFilament || !haveTime || r.layers == 0)
    throw InputError(
        gcode,
        "no PrusaSlicer summary (layers, filament used, estimated printing time) in the G-code");
  return r;
}

SliceResult sliceWithPrusaSlicer(const std::filesystem::path& stl, const PrinterProfile& printer,
                                 const std::filesystem::path& gcode, const SliceParams& params,
                                 const Progress& progress) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(stl, ec))
    throw InputError(stl, "no such STL file to slice");
  const double layer =
      params.layer_height_mm > 0 ? params.layer_height_mm : printer.default_layer_height_mm;
  if (layer < printer.min_layer_height_mm - 1e-9 || layer > printer.max_layer_height_mm + 1e-9)
    throw err("--layer-height", num(layer) + " mm is outside " + printer.id + "'s range [" +
                                    num(printer.min_layer_height_mm) + ", " +
                                    num(printer.max_layer_height_mm) + "] mm");
  if (!(params.fill_density >= 0 && params.fill_density <= 1))
    throw err("--infill", "must be in [0, 1]");
  if (!slicerAvailable(params.executable))
    throw err("slicer",
              "'" + params.executable + "' is not installed (Debian package prusa-slicer)");
  const auto& v = printer.build_volume_mm;
  std::vector<std::string> argv = {params.executable, "--export-gcode", "--output", gcode.string()};
  auto opt = [&](const std::string& k, const std::string& val) {
    argv.push_back("--" + k);
    argv.push_back(val);
  };
  opt("bed-shape",
      "0x0," + num(v.x()) + "x0," + num(v.x()) + "x" + num(v.y()) + ",0x" + num(v.y()));
  opt("max-print-height", num(v.z()));
  opt("nozzle-diameter", num(printer.nozzle_diameter_mm));
  opt("filament-diameter", num(printer.filament_diameter_mm));
  opt("filament-density", num(params.filament_density_g_cm3));
  opt("layer-height", num(layer));
  opt("first-layer-height", num(std::min(layer * 1.5, printer.max_layer_height_mm)));
  opt("fill-density", num(params.fill_density * 100) + "%");
  opt("center", num(v.x() / 2) + "," + num(v.y() / 2));
  if (params.supports) {
    argv.push_back("--support-material");
    argv.push_back("--support-material-auto");
  }
  for (const auto& [k, val] : printer.prusa_slicer_options)
    opt(k, val);
  for (const auto& a : params.extra_args)
    argv.push_back(a);
  argv.push_back(stl.string());
  progress.report(0.0, "slice");
  std::filesystem::path log = gcode;
  log += ".log";
  const auto r = runProcess(argv, log, params.timeout_s, [&] { return progress.cancelled(); });
  if (progress.cancelled()) throw Cancelled();
  if (r.not_found) throw err("slicer", "cannot start '" + params.executable + "'");
  if (r.timed_out)
    throw err("slicer", "PrusaSlicer ran past " + num(params.timeout_s) + " s on " + stl.string());
  if (r.exit_code != 0 || !std::filesystem::is_regular_file(gcode, ec))
    throw err("slicer", "PrusaSlicer failed on " + stl.string() + " (exit " +
                            std::to_string(r.exit_code) +
                            "): " + lastLines(withoutLogLines(r.output), 4));
  std::filesystem::remove(log, ec);
  progress.report(1.0, "slice");
  return parsePrusaGcode(gcode);
}

SlicerMeshInfo slicerMeshInfo(const std::filesystem::path& stl, const std::string& executable) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(stl, ec)) throw InputError(stl, "no such STL file");
  if (!slicerAvailable(executable)) throw err("slicer", "'" + executable + "' is not installed");
  std::filesystem::path log = stl;
  log += ".info.log";
  const auto r = runProcess({executable, "--info", stl.string()}, log, 300);
  std::filesystem::remove(log, ec);
  if (r.exit_code != 0)
    throw err("slicer", "prusa-slicer --info failed on " + stl.string() + ": " +
                            lastLines(withoutLogLines(r.output), 4));
  SlicerMeshInfo info;
  std::stringstream in(r.output);
  std::string line;
  bool any = false;
  while (std::getline(in, line)) {
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq);
    std::string val = line.substr(eq + 3);
    val.erase(0, val.find_first_not_of(' '));
    if (key == "manifold") {
      info.manifold = val.rfind("yes", 0) == 0;
      any = true;
    } else if (key == "number_of_facets")
      info.facets = std::atoi(val.c_str());
    else if (key == "number_of_parts")
      info.parts = std::atoi(val.c_str());
    else if (key == "open_edges")
      info.open_edges = std::atoi(val.c_str());
    else if (key == "size_x")
      info.size_mm[0] = std::atof(val.c_str());
    else if (key == "size_y")
      info.size_mm[1] = std::atof(val.c_str());
    else if (key == "size_z")
      info.size_mm[2] = std::atof(val.c_str());
    else if (key == "volume")
      info.volume_mm3 = std::atof(val.c_str());
  }
  if (!any)
    throw err("slicer", "prusa-slicer --info printed no 'manifold' line for " + stl.string());
  return info;
}

}  // namespace headscan
