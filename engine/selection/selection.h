#pragma once
// Cutting the subject out of a room-sized reconstruction (the paper's
// Algorithms 1 and 2, Zhang et al., "Development of an Automatic 3D Human
// Head Scanning-Printing System").
//
//  - Table (Algorithm 1): the support plane is found by RANSAC among the
//    near-horizontal planes below the camera loop (the floor excluded); the
//    prism over the convex hull of the plane's inliers and of the cameras
//    projected on it, from just above the plane up to the highest camera,
//    holds the subject.
//  - Seated (Algorithm 2): the k reconstruction points nearest the centroid
//    of the camera poses are the crown; a plane fitted to them is the
//    "virtual plane"; the prism from it down by `offset_head_m`, bounded by
//    the camera loop, holds the head and bust.
//
// The result is a `Selection`: a small value (plane, polygon, heights) that a
// GUI can show and edit and that `cropMesh`/`selectPoints` re-apply at once.
// Both the selection and its parameters round-trip through JSON so that the
// session records them (writeStageRecord(dir, "select", ...)).
//
// Frames: `Selection::planeFromWorld()` maps world to the plane frame, in
// which the plane is z = 0 with +z towards the cameras ("up"). After
// selection the engine works in that frame (design sketch: "the world is
// z-up with the support plane as z = const").

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/camera.h"
#include "engine/core/mesh.h"
#include "engine/core/progress.h"
#include "engine/session/session.h"

namespace headscan {

enum class SelectionMode { Table, Seated };
std::string toString(SelectionMode mode);
/// @throws InputError (source "mode") unless `name` is "table" or "seated".
SelectionMode selectionModeFromString(const std::string& name);

/// Parameters of both algorithms. Metres and degrees; defaults suit a Kinect
/// v2 scan of a head from about 1 m (the paper's set-up).
struct SelectionParams {
  // --- Table (Algorithm 1) ---
  /// RANSAC inlier band (half-width) of a plane. Kinect v2 noise at 1 m is
  /// a few millimetres; 1 cm also absorbs a slightly warped table top.
  double plane_distance_threshold_m = 0.01;
  /// Largest angle between a candidate plane's normal and "up" (the camera
  /// loop's axis, or the camera's -y for a single camera).
  double max_plane_tilt_deg = 20.0;
  int ransac_iterations = 1000;
  /// With a camera loop, RANSAC looks only at points inside the loop's
  /// radius times this factor (and below the loop).
  double support_search_radius_factor = 1.0;
  /// Planes with fewer inliers than this fraction of the (sub-sampled)
  /// points are ignored; the search stops at the first such plane.
  double min_plane_fraction = 0.01;
  int max_planes = 8;
  /// A candidate this much (or more) below another candidate parallel to it
  /// (within `parallel_tolerance_deg`) is the floor.
  double floor_gap_m = 0.25;
  /// Floor and table, or a slab's top and underside, are parallel; a plane
  /// RANSAC lays through a curved surface (a bust's chest or shoulders, in a
  /// reconstruction whose volume holds no floor) is tilted from the table by
  /// ten degrees or more and must not make the table look like a floor.
  double parallel_tolerance_deg = 5.0;
  /// The support's cluster must span at least this much in the plane (a
  /// table, not the tangent cap under a round object).
  double min_support_extent_m = 0.2;
  /// The prism starts this far above the support plane, so the table top
  /// (noise included) stays out; the bust loses only this much of its base.
  double table_clearance_m = 0.015;
  /// Extra height of the prism above the highest camera.
  double top_margin_m = 0.05;
  /// RANSAC runs on at most this many points (evenly sub-sampled).
  std::size_t max_ransac_points = 150000;

  // --- Seated (Algorithm 2) ---
  /// Depth of the bust below the crown (the paper's offset_head).
  double offset_head_m = 0.30;
  /// k nearest points to the loop centroid that form the crown; 0: chosen
  /// from the point spacing so that they cover a disc of `crown_radius_m`
  /// (k scales with the reconstruction's resolution).
  int crown_k = 0;
  double crown_radius_m = 0.04;
  /// The prism reaches this far above the fitted crown plane (the top of the
  /// head is curved, so part of it lies above the plane), or higher, see
  /// `head_top_radius_m`.
  double crown_margin_m = 0.05;
  /// The head may rise higher above the crown plane than `crown_margin_m`:
  /// the k points nearest the loop's centroid are the crown only when the
  /// camera loop is near the top of the head; with the loop lower (a taller
  /// sitter, a tall cap, nefertiti's rises 3.6 cm over its crown plane) they
  /// lie round the head at the loop's height and a fixed margin would cut
  /// its top off. So the points within this distance of the crown's axis
  /// are followed upward from the plane while no height gap between them
  /// exceeds `head_top_gap_m`, and the prism's top is at least that gap
  /// above the highest of them. Something above the head but apart from it
  /// (a lamp, a ceiling) breaks the chain and is not reached. 0: the fixed
  /// margin alone.
  double head_top_radius_m = 0.15;
  double head_top_gap_m = 0.02;
  /// How far the camera-loop polygon is shrunk (positive) or grown before it
  /// bounds the seated prism. The loop is about 1 m from the head: growing it
  /// would never help, shrinking it keeps walls and furniture out.
  double loop_inset_m = 0.0;
  /// The virtual plane's normal: true takes the least-squares normal of the
  /// crown points (the paper's fit); false (default) keeps the plane through
  /// the crown points level with the camera loop, because a 4 cm cap's fitted
  /// normal tilts by several degrees with the head's shape, and the bust's
  /// base cut, parallel to this plane, would tilt with it.
  bool fit_crown_normal = false;

  // --- Both, on meshes ---
  /// Keep only the connected component holding the subject (the largest by
  /// area among those crossing the prism's axis region); false keeps every
  /// face inside the prism.
  bool keep_subject_component = true;
  /// Components smaller than this fraction of the subject's area are dropped
  /// even when `keep_subject_component` is false.
  double min_component_fraction = 0.0;
  /// With `keep_subject_component`: the subject's fragments are kept too,
  /// components that come within this distance of the subject's component
  /// and are each at most `max_fragment_fraction` of its area. Surface seen
  /// only at grazing incidence (the top of a head above the camera loop)
  /// comes out of the TSDF as specks a few voxels across, separate from the
  /// head: measured on a 300-frame seated nefertiti at 2 mm, 0.65 % of the
  /// visible area above the cut lay in 280 such specks at the cap's top,
  /// all within 1 cm of the head. 0 keeps the subject's component alone.
  double fragment_gap_m = 0.01;
  /// See `fragment_gap_m`: a larger separate component near the subject
  /// (a chair's back, a table edge) is not the subject's.
  double max_fragment_fraction = 0.02;

  nlohmann::json toJson() const;
  /// Missing fields keep their defaults. @throws InputError naming `source`
  /// and the field for a wrong type or an out-of-range value.
  static SelectionParams fromJson(const nlohmann::json& j, const std::string& source);
  /// Empty when valid, otherwise what is wrong (field named).
  std::string validate() const;
};

/// A prism over a plane: everything whose plane-frame coordinates (x, y) lie
/// in `polygon` and whose height z lies in [bottom_m, top_m].
struct Selection {
  SelectionMode mode = SelectionMode::Table;
  /// A point of the plane and its unit normal (towards the cameras).
  Eigen::Vector3d plane_origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();
  /// The plane frame's x axis (unit, in the plane); y = normal x x_axis.
  Eigen::Vector3d plane_x_axis = Eigen::Vector3d::UnitX();
  /// Convex polygon, counter-clockwise, plane-frame (x, y) in metres.
  std::vector<Eigen::Vector2d> polygon;
  /// Heights above the plane (plane frame z). Table: [clearance, highest
  /// camera + margin]. Seated: [-offset_head, crown margin or above the head's top].
  double bottom_m = 0.0;
  double top_m = 1.0;
  /// Where the subject is in the plane frame (x, y): the camera loop's
  /// centre, used to pick the subject's component.
  Eigen::Vector2d subject_xy = Eigen::Vector2d::Zero();
  /// Number of inliers of the support plane (table) or crown points (seated).
  std::size_t support_points = 0;

  /// World -> plane frame (plane z = 0, normal +z).
  Eigen::Isometry3d planeFromWorld() const;
  Eigen::Isometry3d worldFromPlane() const { return planeFromWorld().inverse(); }
  /// True when the world point lies in the prism (boundary included).
  bool contains(const Eigen::Vector3d& world) const;
  bool containsPlaneFrame(const Eigen::Vector3d& p) const;
  /// Seated: the bust's depth below the crown plane (= -bottom_m).
  double offsetHead() const { return -bottom_m; }
  void setOffsetHead(double offset_m) { bottom_m = -offset_m; }

  /// Empty when usable, otherwise what is wrong.
  std::string validate() const;
  nlohmann::json toJson() const;
  /// @throws InputError naming `source` and the field (e.g. "polygon").
  static Selection fromJson(const nlohmann::json& j, const std::string& source);
};

/// The camera positions of a set of poses (T_world_camera translations).
std::vector<Eigen::Vector3d> cameraPositions(const std::vector<Pose>& poses);

/// "Up" for a set of camera poses: the normal of the plane of the camera loop
/// (least squares), signed to agree with the cameras' image up (-y); for
/// fewer than three poses or a degenerate loop, the mean of the cameras' -y.
/// @throws InputError when `poses` is empty.
Eigen::Vector3d upFromPoses(const std::vector<Pose>& poses);

/// Algorithm 1 on a point cloud (world frame).
/// @throws InputError when there are no points or poses, or no plane below
/// the cameras satisfies the parameters (message says which). Cancelled.
Selection selectTable(const std::vector<Vec3f>& points, const std::vector<Pose>& poses,
                      const SelectionParams& params = {}, const Progress& progress = Progress());

/// Algorithm 2 on a point cloud (world frame). `point_spacing_m` is the
/// typical distance between neighbouring points (for k); 0 estimates it.
/// The prism's top follows the head above the crown plane
/// (`head_top_radius_m`).
/// @throws InputError for no points/poses or fewer than 3 crown points.
Selection selectSeated(const std::vector<Vec3f>& points, const std::vector<Pose>& poses,
                       const SelectionParams& params = {}, double point_spacing_m = 0.0,
                       const Progress& progress = Progress());

/// Runs the algorithm of `mode` on the mesh: Table on `max_ransac_points`
/// points sampled uniformly by area, Seated on the vertices (the median edge
/// length is the point spacing). `frame_points` (Table only, world frame,
/// may be empty): points of the session's own depth frames
/// (sessionFramePoints) that RANSAC sees beside the mesh's when the mesh
/// alone holds no table (its InputError is caught once): the table round
/// a 0.23 m head lies mostly outside a 0.512 m volume, and the part inside
/// is seen at more than the Kinect's 75 degree incidence limit, so the
/// reconstruction alone may hold no table to find.
Selection selectOnMesh(const TriangleMesh& mesh, const std::vector<Pose>& poses, SelectionMode mode,
                       const SelectionParams& params = {}, const Progress& progress = Progress(),
                       const std::vector<Vec3f>& frame_points = {});

/// World points of `frames` depth frames of `session` spread evenly over
/// those that have a pose in `poses` (by FrameRecord::index; the estimated
/// poses of the reconstruction, so the points lie in the mesh's world),
/// every `stride_px`-th pixel along both axes, only those within half the
/// camera loop's radius of its axis (the ring round the subject, where its
/// support is; not the floor and walls beyond). Unreadable frames are
/// skipped. @throws InputError when `frames` or `stride_px` is below 1.
std::vector<Vec3f> sessionFramePoints(const Session& session, const std::map<int, Pose>& poses,
                                      int frames = 8, int stride_px = 4,
                                      const Progress& progress = Progress());

/// `count` points spread uniformly over the mesh's area (fixed seed).
std::vector<Vec3f> sampleByArea(const TriangleMesh& mesh, std::size_t count);

/// Indices of the points inside the selection's prism.
std::vector<std::size_t> selectPoints(const std::vector<Vec3f>& points, const Selection& selection);

struct CropReport {
  std::size_t faces_in_prism = 0;  // faces with all three vertices inside
  std::size_t faces_kept = 0;      // after the component step
  std::size_t components_in_prism = 0;
  std::size_t fragments_kept = 0;  // components kept beside the subject's (fragment_gap_m)
  double area_kept = 0.0;          // mesh units squared
};

/// Applies a selection to a mesh: keeps the faces whose three vertices lie in
/// the prism, then (params.keep_subject_component) the connected component
/// holding the subject and its small fragments near it (fragment_gap_m). The result is in the world
/// frame unless `to_plane_frame`, in which case it is in the plane frame (z up, plane at z = 0).
/// Unused vertices are dropped; attributes kept.
/// @throws InputError when the selection is invalid or nothing is left.
TriangleMesh cropMesh(const TriangleMesh& mesh, const Selection& selection,
                      const SelectionParams& params = {}, bool to_plane_frame = false,
                      CropReport* report = nullptr);

/// Stage record for the session: {"params", "selection", "history", "result"}.
/// `previous` (a record read back from the session, or null) contributes its
/// selection and history so that a review can undo an edit.
nlohmann::json makeSelectionRecord(const SelectionParams& params, const Selection& selection,
                                   const nlohmann::json& result,
                                   const nlohmann::json& previous = nullptr,
                                   std::size_t max_history = 20);

}  // namespace headscan
