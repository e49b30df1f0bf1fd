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

/// Drops the pixels on either side of a depth discontinuity: a pixel whose
/// 4-neighbour differs by more than `jump_per_m` x its depth. Time-of-flight
/// cameras mix foreground and background at such edges (flying pixels:
/// Fankhauser et al. 2015, Corti et al. 2016), and the foreground's rim is
/// seen at grazing incidence, the noisiest measurement; both would be fused
/// as surface. `out` may not alias `in`. jump_per_m <= 0 copies.
void removeDepthEdges(const DepthMap& in, float jump_per_m, DepthMap& out);

/// Edge-preserving bilateral filter (Tomasi & Manduchi 1998). Missing pixels
/// stay missing and do not contribute; neighbours farther than 3 sigma_depth
/// in depth are ignored, so depth edges are not smeared.
void bilateralFilter(const DepthMap& in, const FilterParams& params, DepthMap& out);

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
