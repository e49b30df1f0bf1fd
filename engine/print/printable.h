#pragma once
// A printable bust from a selected reconstruction: one closed, manifold,
// outward-oriented shell with a flat base.
//
// Method (volumetric repair, after Nooruddin & Turk, "Simplification and
// repair of polygonal models using volumetric techniques", IEEE TVCG 2003):
// the mesh is scan-converted on a regular grid along x, y and z; each sample
// gets five inside/outside votes from the parity of the surface crossings
// between it and infinity (+x, -x, +y, -y and from above: from below would
// enter through the open cut under a bust), and is inside when three or more
// agree, so a hole or a stray sheet flips one vote, not the result. Then:
// the half-space below the cut is emptied (the flat base, parallel to the
// support plane z = const), enclosed voids are filled, only the largest solid
// piece is kept (islands go), optionally the solid is hollowed to a wall
// thickness with a drain hole through the base (a distance transform gives
// the depth), and marching cubes (engine/meshing) rebuilds the surface. The
// sample values are signed distances along the grid axes to the crossings,
// so the rebuilt surface passes where the input did, within a voxel.
//
// Input frame: z up, the support plane (or the plane of the cut) horizontal,
// as selection leaves it. Units: whatever the mesh is in (metres inside the
// engine, at print size once scaled), and every length below in the same.

#include <cstddef>
#include <optional>

#include "engine/core/mesh.h"
#include "engine/core/progress.h"

namespace headscan {

struct PrintableParams {
  /// Grid samples along the model's longest side (the voxel follows); ignored
  /// when `voxel` > 0.
  int resolution = 256;
  double voxel = 0.0;
  /// The base is cut this far above the model's lowest point, so the cut
  /// passes through everything (a ragged reconstruction bottom) and the base
  /// is flat. Ignored when `cut_z` is set.
  double base_cut = 0.003;
  std::optional<double> cut_z;  // absolute height of the cut
  /// > 0: hollow to this wall thickness (base included) with a drain hole.
  double wall_thickness = 0.0;
  /// The drain hole through the base (required when hollowing: a sealed
  /// void cannot drain resin or powder and confuses slicers).
  double drain_hole_diameter = 0.006;
  /// Move the result so that its base is at z = 0 and its box is centred on
  /// x = y = 0.
  bool place_on_bed = true;
};

struct PrintableReport {
  double voxel = 0.0;
  int dims[3] = {0, 0, 0};
  double cut_z = 0.0;                // in the input's frame
  std::size_t voids_filled = 0;      // samples of enclosed voids made solid
  std::size_t island_samples = 0;    // samples of smaller solid pieces removed
  std::size_t disputed_samples = 0;  // samples whose votes were not unanimous
  bool hollowed = false;
  double drain_hole_x = 0.0, drain_hole_y = 0.0;     // output frame
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // added to input positions (place_on_bed)
};

/// Builds the printable shell. @throws InputError when the mesh is empty or
/// not finite, the parameters are out of range (resolution < 16 or > 1024,
/// a negative thickness, hollowing without a drain hole), nothing remains
/// above the cut, or the wall is so thick that no cavity is left (the
/// message says so; print it solid). @throws Cancelled.
TriangleMesh makePrintable(const TriangleMesh& mesh, const PrintableParams& params = {},
                           PrintableReport* report = nullptr,
                           const Progress& progress = Progress());

}  // namespace headscan
