#pragma once
// Per-frame preprocessing of KinectFusion (Newcombe et al. 2011, sec. 3.2):
// depth in metres, bilateral filter, a pyramid of depth, vertex and normal
// maps (camera frame). All buffers are owned by `DepthPyramid` and reused.

#include "engine/core/camera.h"
#include "engine/fusion/fusion_params.h"
#include "engine/fusion/image.h"

namespace headscan::fusion {

/// Raw 16-bit depth to metres; values outside [min_depth, max_depth] of the
/// image's intrinsics become 0 (no measurement). Returns the number of valid pixels.
int depthToMetres(const DepthImage& raw, DepthMap& out);

/// Drops flying pixels at depth discontinuities: a pixel whose 4-neighbour
/// differs by more than `jump_per_m` x its depth (a jump) is dropped unless
/// it continues the surface on the side away from the jump. Time-of-flight
/// cameras mix foreground and background at such edges (flying pixels:
/// Fankhauser et al. 2015, Corti et al. 2016): the mixed depth lies between
/// the two surfaces, on neither, and would be fused as surface.
/// With `keep_smooth` > 0 a pixel with a jump on one side only (per image
/// axis) is kept when its two pixels on the other side exist, do not jump,
/// and predict it by linear extrapolation within keep_smooth x jump_per_m x
/// its depth: a clean return on the near or far side of an occlusion edge
/// (a mix lies off both lines). A jump on both sides of an axis drops it.
/// keep_smooth = 0 (the default) drops every pixel next to a jump, both
/// sides of the step. 1 (tolerance = the jump threshold) lowered the
/// ground-truth-pose floor's truth-to-reconstruction max but raised the
/// tracked bust's ATE 1.13 -> 1.41 mm (docs/fusion.md, "Where the max error
/// comes from", 5.), so it is not the default on its own.
/// With `near_side_only` (and keep_smooth > 0; the pipeline's
/// FilterParams::edge_keep_near) only the near side of a step is kept: a
/// pixel with a jump to a NEARER neighbour (the far side, whose ray may have
/// passed the occluder's rim, or a mix) is dropped; one whose jumps all go to
/// farther neighbours is kept when its own surface continues it by the line
/// test on one side, and also when it has a farther neighbour on both sides
/// of one axis (the rim's outermost pixel, whose neighbours' rays missed
/// the occluder) provided the other axis's line test holds.
/// With `near_min_gap` > 0 (near_side_only) a near-side pixel is kept only
/// where every farther neighbour across its jumps lies at least near_min_gap
/// x jump_per_m x its depth behind it: a mix of the rim and a NEAR
/// background (the neck a few centimetres behind an overhang's edge) lies
/// within the line test's tolerance of the rim's line in a good fraction of
/// cases (tolerance / gap) and would be kept as the rim, while against a far
/// background (the wall behind a crown) it hardly ever is.
/// `out` may not alias `in`. jump_per_m <= 0 copies.
/// `strict` (optional, may alias neither) receives in the same pass the map
/// with both sides of every step dropped (what keep_smooth 0 gives): what
/// tracking uses while the integration gets `out` (KinectFusion::processFrame).
void removeDepthEdges(const DepthMap& in, float jump_per_m, DepthMap& out, float keep_smooth = 0.0f,
                      bool near_side_only = false, float near_min_gap = 0.0f,
                      DepthMap* strict = nullptr);

/// Edge-preserving bilateral filter (Tomasi & Manduchi 1998). Missing pixels
/// stay missing and do not contribute; neighbours farther than 3 sigma_depth
/// in depth are ignored, so depth edges are not smeared. `vectorised`
/// (default) filters the interior 8 pixels at a time with AVX2 where the
/// processor has it, with the same arithmetic in the same order as the
/// per-pixel loop (false), so both give the same bits (tested).
void bilateralFilter(const DepthMap& in, const FilterParams& params, DepthMap& out,
                     bool vectorised = true);

/// Half resolution: the mean of the 2x2 block's depths that lie within
/// 3 sigma_depth of the block's first valid one (KinectFusion's pyrDown).
void halveDepth(const DepthMap& in, float sigma_depth_m, DepthMap& out);

/// Vertex map v(u) = d(u) K^-1 (u, 1) in the camera frame.
void computeVertexMap(const DepthMap& depth, const PinholeF& K, PointMap& vertices);
/// Normals by the cross product of central differences (centred on the
/// pixel, unlike forward differences), facing the camera;
/// invalid where a neighbour is missing or the step in depth is larger than
/// `max_jump_m` (a depth edge).
void computeNormalMap(const PointMap& vertices, float max_jump_m, PointMap& normals);

struct DepthPyramid {
  static constexpr int kMaxLevels = 3;
  int levels = 0;
  PinholeF camera[kMaxLevels];
  DepthMap depth[kMaxLevels];  // level 0 is the filtered full-resolution map
  PointMap vertices[kMaxLevels];
  PointMap normals[kMaxLevels];

  /// Builds levels 1.. from `depth[0]` (already filtered) and fills vertex
  /// and normal maps of every level.
  void build(const CameraIntrinsics& intrinsics, int level_count, float sigma_depth_m);
};

}  // namespace headscan::fusion
