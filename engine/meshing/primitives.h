#pragma once
// Meshes built in code: test subjects with known answers (PMP's habit) and
// the analytic pairs of the comparison bench.

#include <functional>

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

/// A height field: `n` x `n` vertices spaced `spacing` apart from `origin`
/// (x, y) with z = height(x, y), two triangles a cell, wound counter-clockwise
/// seen from +z; (n - 1)^2 * 2 faces, open (its border is a boundary).
/// @pre n >= 2, spacing finite and > 0. @throws InputError (source
/// "heightFieldGrid") otherwise.
TriangleMesh heightFieldGrid(int n, double spacing, const Eigen::Vector2d& origin,
                             const std::function<double(double, double)>& height);

}  // namespace headscan
