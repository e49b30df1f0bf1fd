#include <vector>

#include "engine/fusion/tsdf_volume.h"
#include "engine/meshing/marching_cubes.h"

namespace headscan::fusion {

TriangleMesh extractMesh(const TsdfVolume& volume, const Progress& progress) {
  std::vector<float> sdf;
  std::vector<std::uint8_t> valid;
  ScalarGridView grid;
  volume.exportGrid(sdf, valid, grid.dims, grid.origin);
  progress.checkCancelled();
  if (grid.dims.minCoeff() < 2) return {};
  grid.voxel = volume.voxelSize();
  grid.values = sdf.data();
  grid.valid = valid.data();
  MarchingCubesParams mc;
  mc.iso = 0.0f;
  mc.compute_normals = true;
  return marchingCubes(grid, mc, progress);
}

}  // namespace headscan::fusion
