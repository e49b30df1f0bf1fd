#pragma once
// Surface sampling of a triangle mesh, as Metro and MeshLab's "Hausdorff
// Distance" filter do it (Cignoni, Rocchini, Scopigno, "Metro: measuring
// error on simplified surfaces", CGF 1998): the samples of the mesh whose
// distance to another surface is measured.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/mesh.h"
#include "engine/core/progress.h"

namespace headscan::compare {

enum class Sampling {
  Vertex,  // mesh vertices (all, or a seeded random subset of `samples`)
  Edge,    // points on the unique edges, `samples` spread by edge length
  Face,    // area-uniform random points on the faces (stratified by area), `samples` of them
  Metro,   // all vertices plus `samples` points, half on edges, half on faces
};

/// "vertex", "edge", "face", "metro". @throws InputError naming `field` otherwise.
Sampling parseSampling(const std::string& name, const std::string& field = "sampling");
const char* samplingName(Sampling sampling);

struct SamplingParams {
  Sampling method = Sampling::Vertex;  // default: MeshLab's SampleVert
  /// Number of samples. Vertex: 0 or >= vertex count takes every vertex (as
  /// MeshLab does), fewer takes a random subset. Edge/Face/Metro: 0 means
  /// "as many as the mesh has vertices". Unitless count.
  std::size_t samples = 0;
  std::uint64_t seed = 0;  // same seed and mesh give the same samples
};

/// The samples: positions in the mesh's units; for each, the vertex it is
/// (or -1 when it lies on an edge or inside a face).
struct SurfaceSamples {
  std::vector<Vec3d> points;
  std::vector<int> vertex;
};

/// Samples `mesh` by `params`. Unreferenced vertices are sampled too by the
/// vertex method (MeshLab does the same).
/// @throws InputError when the mesh has no faces, non-finite coordinates or
///         face indices out of range; Cancelled when progress is cancelled.
SurfaceSamples sampleSurface(const TriangleMesh& mesh, const SamplingParams& params,
                             const Progress& progress = Progress());

/// Validates a mesh given as a comparison input: at least one face, finite
/// coordinates, indices in range, and not every face of zero area.
/// Returns the number of zero-area faces (callers warn about them).
/// @throws InputError whose source is `name`.
std::size_t validateMesh(const TriangleMesh& mesh, const std::string& name);

}  // namespace headscan::compare
