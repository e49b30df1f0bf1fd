#pragma once
// Printer profiles (JSON files in resources/printers/) and the choice of the
// print scale.
//
// A profile file:
//   { "id": "prusa-mk4", "name": "Original Prusa MK4", "technology": "fdm",
//     "build_volume_mm": [250, 210, 220], "nozzle_diameter_mm": 0.4,
//     "layer_height_mm": {"min": 0.05, "max": 0.3, "default": 0.2},
//     "filament_diameter_mm": 1.75,
//     "slicer": {"prusa-slicer": {"option": "value", ...}} }   (optional)
//
// Scale modes: the paper's rule sf = l_vol / d_loop (d_loop the largest x or
// y extent of the camera loop, l_vol the build volume's shorter side), fit
// into the build volume with a margin (the default), a given height in
// millimetres, or life size.

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/mesh.h"

namespace headscan {

struct PrinterProfile {
  std::string id;
  std::string name;
  std::string technology = "fdm";  // "fdm" or "material-jetting"/"fdm-soluble" etc., informative
  Eigen::Vector3d build_volume_mm = Eigen::Vector3d::Zero();  // x, y, z
  double nozzle_diameter_mm = 0.4;
  double min_layer_height_mm = 0.05;
  double max_layer_height_mm = 0.3;
  double default_layer_height_mm = 0.2;
  double filament_diameter_mm = 1.75;
  /// Extra PrusaSlicer options ("--key value"), from "slicer": {"prusa-slicer": {...}}.
  std::map<std::string, std::string> prusa_slicer_options;
  std::filesystem::path source;  // the file it came from

  nlohmann::json toJson() const;
  /// @throws InputError naming `source` and the field that is missing, of the
  /// wrong type or out of range (a build volume side <= 0 or > 5000 mm, a
  /// layer range that does not hold the default, a nozzle outside (0, 5] mm).
  static PrinterProfile fromJson(const nlohmann::json& j, const std::string& source);
};

/// Reads one profile file. @throws InputError for a missing or malformed file.
PrinterProfile loadPrinterProfile(const std::filesystem::path& file);
/// The folder of bundled profiles: $HEADSCAN_PRINTERS_DIR when set, else
/// resources/printers of the source tree this was built from.
std::filesystem::path printerProfileDirectory();
/// Every profile in `dir` (sorted by id). @throws InputError for a bad file.
std::vector<PrinterProfile> listPrinterProfiles(
    const std::filesystem::path& dir = printerProfileDirectory());
/// A path to a .json file, or the id of a bundled profile.
/// @throws InputError listing the known ids when nothing matches.
PrinterProfile findPrinterProfile(const std::string& id_or_path,
                                  const std::filesystem::path& dir = printerProfileDirectory());

enum class ScaleMode { Fit, Height, LifeSize, Paper };
std::string toString(ScaleMode mode);

struct ScaleParams {
  ScaleMode mode = ScaleMode::Fit;
  double margin_mm = 10.0;  // Fit: kept free on every side of the build volume (and above)
  double height_mm = 0.0;   // Height: the printed height
  /// Paper: d_loop, the camera loop's largest x or y extent (metres).
  double loop_extent_m = 0.0;
};

struct ScaleDecision {
  double factor = 1.0;                                // print size / model size
  Eigen::Vector3d size_mm = Eigen::Vector3d::Zero();  // printed size (x, y, z)
  bool rotate_90 = false;        // turn 90 degrees about z to fit (x and y swapped)
  bool fits = false;             // inside the build volume (without the margin)
  std::string describe() const;  // "152.3 x 120.0 x 200.0 mm (scale 0.812)"
};

/// The scale for a model whose extent (metres, z up) is `model_size_m`.
/// Fit always fits (the margin is respected); the other modes report
/// `fits` = false when the result is too large, which the caller refuses.
/// @throws InputError for a non-positive size, height, margin that leaves no
/// room, or a Paper mode without a loop extent.
ScaleDecision chooseScale(const Eigen::Vector3d& model_size_m, const PrinterProfile& printer,
                          const ScaleParams& params);

/// d_loop of the paper: the largest extent in x or y of the camera positions
/// (in the frame they are given in; z up after selection).
double loopExtent(const std::vector<Eigen::Vector3d>& camera_positions);

}  // namespace headscan
