#pragma once
// Meshes built in code for the comparison tests (PMP's habit): spheres by
// icosahedron subdivision, flat grid patches.

#include "engine/core/mesh.h"
#include "engine/meshing/primitives.h"

namespace headscan::test {

/// Spheres come from the engine's helper (engine/meshing/primitives.h), the
/// one the MeshLab bench also uses.
using ::headscan::icosphere;

/// A flat n x n grid of squares (two triangles each) of side `size` in the
/// plane z = `z`, corner at the origin, normal +z.
inline TriangleMesh gridPatch(int n, double size, double z = 0.0) {
  TriangleMesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      mesh.vertices.push_back(Vec3f(static_cast<float>(size * i / n),
                                    static_cast<float>(size * j / n), static_cast<float>(z)));
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

}  // namespace headscan::test
