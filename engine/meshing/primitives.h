#pragma once
// Meshes built in code: test subjects with known answers (PMP's habit) and
// the analytic pairs of the comparison bench.

#include "engine/core/mesh.h"

namespace headscan {

/// A sphere of `radius` about `center`, made by subdividing the regular
/// icosahedron `subdivisions` times (each step splits every triangle in four
/// at its edge midpoints) and projecting every vertex onto the sphere.
/// The mesh is closed, two-manifold, genus 0 and outward-oriented, with
/// 10 * 4^n + 2 vertices and 20 * 4^n faces; every vertex lies on the sphere
/// (to float rounding) and the faces are nearly equilateral.
/// @pre 0 <= subdivisions <= 10 (10 is already 10 million vertices) and
///      radius finite and > 0.
/// @throws InputError (source "icosphere") otherwise.
TriangleMesh icosphere(int subdivisions, double radius = 1.0, const Vec3d& center = Vec3d::Zero());

}  // namespace headscan
