#pragma once
// Scenes built in code for the selection and print tests: the procedural
// bust standing on a table (Algorithm 1's case) or on a seated torso
// (Algorithm 2's), with a floor, walls and a chair, every surface finely
// triangulated so that its vertices sample it like a reconstruction would,
// and each face labelled with the part it belongs to (0 = the subject).

#include <string>
#include <vector>

#include "engine/core/camera.h"
#include "engine/core/mesh.h"

namespace headscan {
struct BustParams;
}

namespace headscan::test {

struct LabelledScene {
  TriangleMesh mesh;
  std::vector<int> face_label;     // 0: subject
  std::vector<std::string> names;  // per label
  std::vector<Pose> poses;         // the camera loop
  double support_z = 0;            // table top, or the bust's base when seated
  double crown_z = 0;              // top of the subject
};

/// A rectangle from `origin` spanned by `a` and `b`, cut into cells of about
/// `spacing`; normal a x b.
TriangleMesh gridQuad(const Eigen::Vector3d& origin, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b, double spacing);
/// Closed box of grid quads, outward normals.
TriangleMesh gridBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double spacing);
/// `n` cameras on a circle of `radius` at `height`, all looking at `target`.
std::vector<Pose> cameraLoop(const Eigen::Vector3d& target, double radius, double height, int n);

/// The bust (its frame: base at z = 0, axis on x = y = 0) on a 1.2 x 0.8 m
/// table at 0.75 m, in a room (floor, two walls, a chair outside 1.3 m).
LabelledScene makeTableScene(const TriangleMesh& bust);
/// The bust on a torso on a chair, crown at 1.25 m, in the same room.
LabelledScene makeSeatedScene(const TriangleMesh& bust);
/// The procedural bust at a coarse resolution (fast enough for tests).
const TriangleMesh& testBust();
/// The parameters testBust() was made with.
const BustParams& testBustParams();

/// Area of the faces of `label` (or of every label but 0 when label < 0)
/// whose centroid lies above `min_z`, restricted to faces flagged in `keep`
/// when it is not empty.
double labelArea(const LabelledScene& s, int label, double min_z,
                 const std::vector<char>& keep = {});

/// Faces of `s.mesh` that a crop kept, found by matching face centroids.
std::vector<char> keptFaces(const LabelledScene& s, const TriangleMesh& cropped);

}  // namespace headscan::test
