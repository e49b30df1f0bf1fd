#pragma once
// The scenes the simulator scans, built from triangle meshes in world
// coordinates (z up, metres, the subject's neck axis on x = y = 0, the face
// looking along +y):
//  - table:  a head model standing on a table (top 1.2 x 0.8 m at 0.75 m) in a
//            room (floor, four walls, ceiling) with clutter (a chair, boxes) within 2 m;
//  - seated: a person on a chair: the bust on a torso with thighs and shins,
//            head top at 1.25 m, no table.
// The robot circles at 1 m round the axis, so all clutter stands outside
// 1.3 m and never blocks the view of the subject.

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/mesh.h"

namespace headscan::sim {

enum class SceneKind { Table, Seated };
std::string toString(SceneKind kind);
/// @throws InputError naming the option when `name` is neither "table" nor "seated".
SceneKind sceneKindFromString(const std::string& name);

struct ScenePart {
  std::string name;
  TriangleMesh mesh;  // world coordinates
  /// Near-infrared reflectivity of each face relative to skin; empty: 1 for
  /// every face (the noise model's reference surface). See hair.h.
  std::vector<float> reflectivity;
};

struct Scene {
  SceneKind kind = SceneKind::Table;
  std::vector<ScenePart> parts;                           // parts[0] is the subject
  Eigen::Vector3d look_target = Eigen::Vector3d::Zero();  // where the camera aims (head centre)
  double sensor_height_m = 1.1;  // camera height on the tripod above the floor
  double support_z_m = 0;        // table top (table) or the bust's base (seated)

  const TriangleMesh& subject() const { return parts.front().mesh; }
  std::size_t triangleCount() const;
  nlohmann::json describe() const;
};

/// Builds a scene round `subject`, which must stand upright in its own frame:
/// z up, base at z = 0, neck axis on x = y = 0 (the procedural bust's frame;
/// see uprightSubject for meshes from files). `head_height_m` is the subject's
/// chin-to-crown height, used to aim the camera at the head's centre.
/// @throws InputError when the subject is empty or not finite.
Scene buildScene(SceneKind kind, TriangleMesh subject, double head_height_m);

/// A scanned head from a file (+Y up, any scale, as the files of
/// shared/data/heads are) turned upright in the subject frame: +Y becomes +z,
/// the front (+z of the file) becomes +y, scaled so that its full height is
/// `height_m`, its base on z = 0 and its bounding box centred on x = y = 0.
/// `z_up`: the file is already +Z up with its front towards +y (as
/// mannequin.ply is), so it is only scaled and centred.
/// @throws InputError (naming `source`) for an empty or degenerate mesh or a
/// height outside (0.05, 3] m.
TriangleMesh uprightSubject(TriangleMesh mesh, double height_m, const std::string& source,
                            bool z_up = false);

/// Closed axis-aligned box (12 triangles, outward normals).
TriangleMesh makeBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max);
/// UV sphere with `rings` x 2*`rings` cells, outward, for tests and props.
TriangleMesh makeSphere(const Eigen::Vector3d& centre, double radius, int rings);
/// A rectangle in the plane through `origin` spanned by `a` and `b`
/// (two triangles, normal a x b).
TriangleMesh makeQuad(const Eigen::Vector3d& origin, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b);

}  // namespace headscan::sim
