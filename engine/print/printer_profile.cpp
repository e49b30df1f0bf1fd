#include "engine/print/printer_profile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/core/error.h"

#ifndef HEADSCAN_PRINTERS_SOURCE_DIR
#define HEADSCAN_PRINTERS_SOURCE_DIR "resources/printers"
#endif

namespace headscan {

namespace {

InputError err(const std::string& source, const std::string& reason) {
  return InputError(source, reason);
}

double number(const nlohmann::json& j, const char* field, const std::string& source) {
  if (!j.contains(field)) throw err(source, std::string("missing field '") + field + "'");
  if (!j[field].is_number())
    throw err(source, std::string("field '") + field + "' must be a number");
  const double v = j[field].get<double>();
  if (!std::isfinite(v)) throw err(source, std::string("field '") + field + "' is not finite");
  return v;
}

std::string fmt(double v, int digits = 1) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

nlohmann::json PrinterProfile::toJson() const {
  nlohmann::json slicer = nlohmann::json::object();
  for (const auto& [k, v] : prusa_slicer_options)
    slicer[k] = v;
  return {{"id", id},
          {"name", name},
          {"technology", technology},
          {"build_volume_mm", {build_volume_mm.x(), build_volume_mm.y(), build_volume_mm.z()}},
          {"nozzle_diameter_mm", nozzle_diameter_mm},
          {"layer_height_mm",
           {{"min", min_layer_height_mm},
            {"max", max_layer_height_mm},
            {"default", default_layer_height_mm}}},
          {"filament_diameter_mm", filament_diameter_mm},
          {"slicer", {{"prusa-slicer", slicer}}}};
}

PrinterProfile PrinterProfile::fromJson(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw err(source, "a printer profile must be a JSON object");
  PrinterProfile p;
  for (const char* f : {"id", "name"}) {
    if (!j.contains(f) || !j[f].is_string() || j[f].get<std::string>().empty())
      throw err(source, std::string("field '") + f + "' must be a non-empty string");
  }
  p.id = j["id"].get<std::string>();
  p.name = j["name"].get<std::string>();
  if (p.id.find_first_of("/ \\") != std::string::npos)
    throw err(source, "field 'id' must not contain '/', '\\' or spaces");
  if (j.contains("technology")) {
    if (!j["technology"].is_string()) throw err(source, "field 'technology' must be a string");
    p.technology = j["technology"].get<std::string>();
  }
  if (!j.contains("build_volume_mm") || !j["build_volume_mm"].is_array() ||
      j["build_volume_mm"].size() != 3)
    throw err(source, "field 'build_volume_mm' must be [x, y, z] in millimetres");
  for (int i = 0; i < 3; ++i) {
    const auto& v = j["build_volume_mm"][i];
    if (!v.is_number()) throw err(source, "field 'build_volume_mm' must hold numbers");
    p.build_volume_mm[i] = v.get<double>();
    if (!(p.build_volume_mm[i] > 0 && p.build_volume_mm[i] <= 5000))
      throw err(source, "field 'build_volume_mm' sides must be in (0, 5000] mm");
  }
  p.nozzle_diameter_mm = number(j, "nozzle_diameter_mm", source);
  if (!(p.nozzle_diameter_mm > 0 && p.nozzle_diameter_mm <= 5))
    throw err(source, "field 'nozzle_diameter_mm' must be in (0, 5] mm");
  if (!j.contains("layer_height_mm") || !j["layer_height_mm"].is_object())
    throw err(source, "field 'layer_height_mm' must be {\"min\", \"max\", \"default\"}");
  const auto& lh = j["layer_height_mm"];
  p.min_layer_height_mm = number(lh, "min", source + " layer_height_mm");
  p.max_layer_height_mm = number(lh, "max", source + " layer_height_mm");
  p.default_layer_height_mm = number(lh, "default", source + " layer_height_mm");
  if (!(p.min_layer_height_mm > 0 && p.min_layer_height_mm <= p.default_layer_height_mm &&
        p.default_layer_height_mm <= p.max_layer_height_mm && p.max_layer_height_mm <= 2))
    throw err(source, "field 'layer_height_mm' needs 0 < min <= default <= max <= 2 mm");
  if (j.contains("filament_diameter_mm")) {
    p.filament_diameter_mm = number(j, "filament_diameter_mm", source);
    if (!(p.filament_diameter_mm > 0 && p.filament_diameter_mm < 5))
      throw err(source, "field 'filament_diameter_mm' must be in (0, 5) mm");
  }
  if (j.contains("slicer")) {
    const auto& s = j["slicer"];
    if (!s.is_object()) throw err(source, "field 'slicer' must be an object");
    if (s.contains("prusa-slicer")) {
      const auto& ps = s["prusa-slicer"];
      if (!ps.is_object()) throw err(source, "field 'slicer.prusa-slicer' must be an object");
      for (auto it = ps.begin(); it != ps.end(); ++it) {
        if (it.key().empty() || it.key().find_first_not_of(
                                    "abcdefghijklmnopqrstuvwxyz0123456789-_") != std::string::npos)
          throw err(source, "slicer option '" + it.key() + "' is not a PrusaSlicer option name");
        if (it->is_string())
          p.prusa_slicer_options[it.key()] = it->get<std::string>();
        else if (it->is_number() || it->is_boolean())
          p.prusa_slicer_options[it.key()] = it->dump();
        else
          throw err(source, "slicer option '" + it.key() + "' must be a string, number or boolean");
      }
    }
  }
  p.source = source;
  return p;
}

PrinterProfile loadPrinterProfile(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file, "no such printer profile file");
  std::ifstream in(file);
  if (!in) throw InputError(file, "cannot read the printer profile");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, std::string("malformed JSON: ") + e.what());
  }
  PrinterProfile p = PrinterProfile::fromJson(j, file.string());
  p.source = file;
  return p;
}

std::filesystem::path printerProfileDirectory() {
  if (const char* env = std::getenv("HEADSCAN_PRINTERS_DIR"); env && *env) return env;
  return HEADSCAN_PRINTERS_SOURCE_DIR;
}

std::vector<PrinterProfile> listPrinterProfiles(const std::filesystem::path& dir) {
  std::vector<PrinterProfile> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw InputError(dir, "no printer profile folder");
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".json") out.push_back(loadPrinterProfile(e.path()));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return out;
}

PrinterProfile findPrinterProfile(const std::string& id_or_path, const std::filesystem::path& dir) {
  const std::filesystem::path asPath(id_or_path);
  std::error_code ec;
  if (asPath.extension() == ".json" || std::filesystem::is_regular_file(asPath, ec))
    return loadPrinterProfile(asPath);
  std::string known;
  for (const auto& p : listPrinterProfiles(dir)) {
    if (p.id == id_or_path) return p;
    known += (known.empty() ? "" : ", ") + p.id;
  }
  throw err("printer", "no printer profile '" + id_or_path + "' (known: " + known + ")");
}

std::string toString(ScaleMode mode) {
  switch (mode) {
    case ScaleMode::Fit:
      return "fit";
    case ScaleMode::Height:
      return "height";
    case ScaleMode::LifeSize:
      return "life-size";
    case ScaleMode::Paper:
      return "paper";
  }
  return "fit";
}

std::string ScaleDecision::describe() const {
  return fmt(size_mm.x()) + " x " + fmt(size_mm.y()) + " x " + fmt(size_mm.z()) + " mm (scale " +
         fmt(factor, 4) + (rotate_90 ? ", turned 90 degrees" : "") + ")";
}

ScaleDecision chooseScale(const Eigen::Vector3d& model_size_m, const PrinterProfile& printer,
                          const ScaleParams& params) {
  if (!model_size_m.allFinite() || (model_size_m.array() <= 0).any())
    throw err("model", "the model has no extent to scale");
  const Eigen::Vector3d vol = printer.build_volume_mm;
  const Eigen::Vector3d model_mm = model_size_m * 1000.0;
  ScaleDecision d;
  auto fitsAt = [&](double f, bool rot, double margin) {
    const Eigen::Vector3d s = model_mm * f;
    const double sx = rot ? s.y() : s.x(), sy = rot ? s.x() : s.y();
    const double eps = 1e-9;
    return sx <= vol.x() - 2 * margin + eps && sy <= vol.y() - 2 * margin + eps &&
           s.z() <= vol.z() - margin + eps;
  };
  switch (params.mode) {
    case ScaleMode::Fit: {
      if (!(params.margin_mm >= 0)) throw err("--margin", "the margin must be >= 0 mm");
      const double ax = vol.x() - 2 * params.margin_mm, ay = vol.y() - 2 * params.margin_mm,
                   az = vol.z() - params.margin_mm;
      if (ax <= 0 || ay <= 0 || az <= 0)
        throw err("--margin",
                  "a margin of " + fmt(params.margin_mm) + " mm leaves no room in " + printer.id);
      const double straight = std::min({ax / model_mm.x(), ay / model_mm.y(), az / model_mm.z()});
      const double turned = std::min({ax / model_mm.y(), ay / model_mm.x(), az / model_mm.z()});
      d.rotate_90 = turned > straight * (1 + 1e-9);
      d.factor = std::max(straight, turned);
      break;
    }
    case ScaleMode::Height:
      if (!(params.height_mm > 0 && std::isfinite(params.height_mm)))
        throw err("--height", "the height must be a positive number of millimetres");
      d.factor = params.height_mm / model_mm.z();
      break;
    case ScaleMode::LifeSize:
      d.factor = 1.0;
      break;
    case ScaleMode::Paper: {
      if (!(params.loop_extent_m > 0 && std::isfinite(params.loop_extent_m)))
        throw err("--paper-scale", "needs the camera loop's extent (the session's camera poses)");
      const double lvol_m = std::min(vol.x(), vol.y()) / 1000.0;
      d.factor = lvol_m / params.loop_extent_m;
      break;
    }
  }
  if (params.mode != ScaleMode::Fit)
    d.rotate_90 = !fitsAt(d.factor, false, 0) && fitsAt(d.factor, true, 0);
  d.size_mm = model_mm * d.factor;
  if (d.rotate_90) std::swap(d.size_mm.x(), d.size_mm.y());
  d.fits = fitsAt(d.factor, d.rotate_90, 0);
  return d;
}

double loopExtent(const std::vector<Eigen::Vector3d>& camera_positions) {
  if (camera_positions.empty()) return 0;
  Eigen::Vector3d lo = camera_positions.front(), hi = lo;
  for (const auto& p : camera_positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return std::max(hi.x() - lo.x(), hi.y() - lo.y());
}

}  // namespace headscan
