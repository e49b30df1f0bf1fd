#pragma once
// Mesh statistics as `headscan mesh-info` reports them.

#include "engine/core/mesh.h"

namespace headscan {

struct MeshStats {
  std::size_t vertices = 0;
  std::size_t faces = 0;
  AxisBox bounds;
  double area = 0.0;                      // in the mesh's units squared
  double volume = 0.0;                    // signed (divergence theorem); meaningful when watertight
  std::size_t components = 0;             // connected by shared vertices, over faces
  std::size_t boundary_edges = 0;         // edges with one face
  std::size_t non_manifold_edges = 0;     // edges with three or more faces
  std::size_t non_manifold_vertices = 0;  // vertices whose faces form more than one fan
  std::size_t degenerate_faces = 0;       // zero area or repeated index
  std::size_t inconsistent_orientation_edges = 0;  // both faces use the edge in the same direction
  bool watertight = false;  // no boundary, non-manifold edges or inconsistently oriented edges
};

/// All of MeshStats in O(F log F) (edges are sorted, about 0.3 s per million
/// faces here). Faces with an index out of range count as degenerate and are
/// otherwise ignored; never throws. Volume is the divergence-theorem sum of
/// signed tetrahedra, positive for an outward-oriented closed mesh, in the
/// mesh's units cubed.
MeshStats computeMeshStats(const TriangleMesh& mesh);

/// Labels faces by connected component (faces sharing a vertex), numbered
/// 0.. in order of each component's first face; a face with an index out of
/// range gets -1. Returns the number of components.
std::size_t labelFaceComponents(const TriangleMesh& mesh, std::vector<int>& faceLabel);

}  // namespace headscan
