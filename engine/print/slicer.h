#pragma once
// Slicing through PrusaSlicer's command line and reading what it reports:
// `prusa-slicer --info` (size, manifold, parts) on the STL, and the layers,
// filament and estimated print time from the G-code it writes.

#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/progress.h"
#include "engine/print/printer_profile.h"

namespace headscan {

struct SliceParams {
  std::string executable = "prusa-slicer";  // name in PATH or a path
  bool supports = true;                     // auto-generated supports (the chin, the ears)
  double layer_height_mm = 0.0;             // 0: the printer profile's default
  double fill_density = 0.15;               // infill fraction in [0, 1]
  double filament_density_g_cm3 = 1.24;     // PLA, for the weight estimate
  double timeout_s = 900.0;
  std::vector<std::string> extra_args;  // passed on as they are
};

struct SliceResult {
  std::filesystem::path gcode;
  int layers = 0;
  double filament_mm = 0.0;
  double filament_cm3 = 0.0;
  double filament_g = 0.0;
  double print_time_s = 0.0;
  std::string print_time_text;  // as the slicer wrote it, e.g. "7h 2m 11s"
  double max_z_mm = 0.0;        // height of the last layer
};

/// True when the slicer can be started.
bool slicerAvailable(const std::string& executable = "prusa-slicer");

/// Slices `stl` (millimetres) for `printer` into `gcode`, centred on the bed.
/// @throws InputError when the STL is missing, the layer height is outside
/// the profile's limits, the slicer is not installed, fails (its last lines
/// in the message), runs past the timeout, or writes G-code without the
/// summary comments. @throws Cancelled.
SliceResult sliceWithPrusaSlicer(const std::filesystem::path& stl, const PrinterProfile& printer,
                                 const std::filesystem::path& gcode, const SliceParams& params = {},
                                 const Progress& progress = Progress());

/// Reads layers (";LAYER_CHANGE" markers), filament and time from PrusaSlicer
/// G-code. @throws InputError when the file is unreadable or has no summary.
SliceResult parsePrusaGcode(const std::filesystem::path& gcode);

/// Parses a PrusaSlicer print-time text ("1d 2h 3m 4s", "18m 8s") into seconds;
/// negative when it is not one.
double parsePrintTime(const std::string& text);

struct SlicerMeshInfo {
  bool manifold = false;
  int facets = 0;
  int parts = 0;
  int open_edges = 0;  // when reported (a non-manifold mesh)
  double size_mm[3] = {0, 0, 0};
  double volume_mm3 = 0.0;
};

/// `prusa-slicer --info stl`. @throws InputError when the slicer is missing or fails.
SlicerMeshInfo slicerMeshInfo(const std::filesystem::path& stl,
                              const std::string& executable = "prusa-slicer");

}  // namespace headscan
