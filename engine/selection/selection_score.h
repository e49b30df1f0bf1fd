#pragma once
// How well a selection kept a known subject: the measure the simulator's
// ground truth (groundtruth/subject.ply, visible.ply) makes possible.
//
//  - visible_kept: the fraction of the subject's visible area above the cut
//    that the selected mesh covers, a visible-surface sample counting as
//    kept when the selected mesh has a point within `tolerance_m` of it;
//  - other_fraction: the fraction of the selected mesh's area farther than
//    `tolerance_m` from the subject (table, chair, walls, or reconstruction
//    error that large) and, when the rest of the person is given (the
//    seated scene's torso, groundtruth/person.ply), from the person too: a
//    bust cut 0.30 m under the crown of a head-only subject holds the
//    person's chest, which is the person, not "anything else".
//
// The selected mesh may first be aligned rigidly onto the subject (trimmed
// point-to-plane ICP, engine/compare): the reconstruction's world frame
// drifts from the simulator's by its tracking error (centimetres over a
// loop), which is not the selection's doing; the alignment moves the whole
// selected mesh, so it changes where it lies, never what was kept. The
// reconstruction, when given, is moved the same way, and the share of the
// visible area it covers says what a perfect selection could have kept.
// The alignment's target is the subject and the rest of the person
// together, so a kept chest is matched to the chest and does not pull the
// head off (measured: 9-12 degrees on seated head-only scans otherwise).

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "engine/core/mesh.h"
#include "engine/core/progress.h"

namespace headscan {

struct SelectionScoreParams {
  /// Metres. A visible sample is kept when the selection has a point this
  /// close; a selected sample is "other" when the subject has none this close.
  double tolerance_m = 0.005;
  /// Area-uniform samples taken of each mesh (fixed seed).
  std::size_t samples = 100000;
  /// Align the selected mesh onto the subject first (see above). Measured
  /// on 90-frame table and seated busts: the reconstruction sits about 10 mm
  /// and 0.4 degrees off the simulator's world (its ATE, after trajectory
  /// alignment, is under a millimetre), which alone puts half of a 5 mm
  /// tolerance's samples out.
  bool align = true;
  /// Pairs ICP keeps (closest first): the selection may hold other things.
  double align_trim_fraction = 0.8;
  /// Keep the samples that failed (visible ones not kept, selected ones that
  /// are other), after the alignment, for a look at where they are.
  bool keep_failed_samples = false;
};

struct SelectionScore {
  double visible_kept = 0.0;           // fraction, see above
  double visible_reconstructed = 0.0;  // the same for the whole reconstruction (1 when not given)
  double other_fraction = 0.0;         // fraction of the selected area, see above
  /// Fraction of the selected area near the rest of the person (not the
  /// subject): kept and not counted as other (0 without `person`).
  double person_fraction = 0.0;
  std::size_t visible_samples = 0;  // visible samples above the cut
  std::size_t selected_samples = 0;
  /// The alignment applied (identity when `align` is false): how far it moves
  /// the subject's centre (metres), its rotation (degrees) and the RMS point
  /// distance of ICP's pairs (metres).
  double align_shift_m = 0.0;
  double align_angle_deg = 0.0;
  double align_rms_m = 0.0;
  /// With keep_failed_samples (world frame, the simulator's): the visible
  /// samples not kept, the selected samples that are other, and the visible
  /// samples that the whole reconstruction misses too (with a
  /// reconstruction given): those no selection could have kept.
  std::vector<Vec3d> missed_samples, other_samples, unreconstructed_samples;
};

/// Scores `selected` (world frame, the reconstruction's) against the
/// ground-truth `subject` and its `visible` faces (world frame, the
/// simulator's). Only visible area whose height `up . p` is at least
/// `cut_height_m` counts (the part above the selection's cut).
/// `reconstruction` (optional, world frame) gives visible_reconstructed.
/// `person` (optional, world frame, the simulator's): the rest of the person
/// the subject belongs to; see above.
/// @throws InputError (naming "selected", "subject", "visible",
/// "reconstruction" or "person") for empty or unusable meshes, a non-finite
/// or zero `up`, a tolerance that is not positive, no visible area above the
/// cut. @throws Cancelled.
SelectionScore scoreSelection(const TriangleMesh& selected, const TriangleMesh& subject,
                              const TriangleMesh& visible, const Eigen::Vector3d& up,
                              double cut_height_m, const SelectionScoreParams& params = {},
                              const TriangleMesh* reconstruction = nullptr,
                              const Progress& progress = Progress(),
                              const TriangleMesh* person = nullptr);

}  // namespace headscan
