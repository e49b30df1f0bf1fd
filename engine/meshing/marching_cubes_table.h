#pragma once
// Internal: the marching cubes case table, derived at start-up from one rule
// (see marching_cubes_table.cpp). Shared by marching_cubes.cpp and its tests.

#include <array>
#include <cstdint>

namespace headscan::mc_detail {

/// Corner c of a cell sits at (c & 1, (c >> 1) & 1, (c >> 2) & 1).
/// Edge e joins kEdgeCorners[e][0] and kEdgeCorners[e][1] along axis kEdgeAxis[e]
/// (the first corner has the smaller coordinate).
extern const std::array<std::array<int, 2>, 12> kEdgeCorners;
extern const std::array<int, 12> kEdgeAxis;

/// Face f is the cube face where corner bit (f / 2) equals (f % 2).
/// kFaceCorners lists its corners as (u, v) = (0,0), (1,0), (0,1), (1,1) with u, v
/// the face's two in-plane axes in increasing order: both cells sharing the face
/// see the same corners in the same order.
extern const std::array<std::array<int, 4>, 6> kFaceCorners;

/// Up to 12 triangles: a loop of n crossings gives n - 2 (n round a centre
/// vertex), and a cell has at most 12 crossings.
struct CaseEntry {
  std::uint8_t triangle_count = 0;
  /// 3 ids per triangle: 0..11 the crossing on that edge, 12 + k the k-th
  /// centre vertex, which sits at the mean of the crossings in centre_edges[k].
  std::array<std::uint8_t, 36> edges{};
  std::uint8_t centre_count = 0;
  std::array<std::uint16_t, 4> centre_edges{};  // bit e: crossing on edge e
};

struct CaseTable {
  /// Faces of a configuration with two diagonal corners inside and two outside.
  std::array<std::uint8_t, 256> ambiguous_faces{};
  /// entries[config * 64 + connected] where bit f of `connected` (only bits of
  /// ambiguous faces are used) says that face f joins its two inside corners.
  std::array<CaseEntry, 256 * 64> entries{};
  const CaseEntry& entry(int config, int connected) const {
    return entries[static_cast<std::size_t>(config) * 64 +
                   static_cast<std::size_t>(connected & ambiguous_faces[config])];
  }
};

/// The table, built once on first use (thread-safe).
const CaseTable& caseTable();

}  // namespace headscan::mc_detail
