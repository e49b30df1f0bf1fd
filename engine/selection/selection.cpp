// Selection value type, JSON, the seated algorithm and the mesh crop. The
// PCL parts (RANSAC, hulls, prism extraction) are in selection_pcl.cpp.

#include "engine/selection/selection.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "engine/core/error.h"
#include "engine/selection/selection_internal.h"

namespace headscan {

namespace {

nlohmann::json vec3Json(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

Eigen::Vector3d vec3FromJson(const nlohmann::json& j, const std::string& source,
                             const std::string& field) {
  if (!j.is_array() || j.size() != 3)
    throw inputError(source, "field '" + field + "' must be an array of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!j[i].is_number()) throw inputError(source, "field '" + field + "' must hold numbers");
    v[i] = j[i].get<double>();
  }
  if (!v.allFinite()) throw inputError(source, "field '" + field + "' is not finite");
  return v;
}

template <typename T>
void readField(const nlohmann::json& j, const char* name, T& value, const std::string& source) {
  if (!j.contains(name)) return;
  const auto& f = j.at(name);
  if constexpr (std::is_same_v<T, bool>) {
    if (!f.is_boolean())
      throw inputError(source, std::string("field '") + name + "' must be true or false");
  } else {
    if (!f.is_number())
      throw inputError(source, std::string("field '") + name + "' must be a number");
    if constexpr (std::is_integral_v<T>) {
      if (!f.is_number_integer())
        throw inputError(source, std::string("field '") + name + "' must be an integer");
    }
  }
  value = f.get<T>();
}

// Signed area (twice) of the polygon; positive when counter-clockwise.
double signedArea2(const std::vector<Eigen::Vector2d>& poly) {
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a;
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

std::string toString(SelectionMode mode) {
  return mode == SelectionMode::Table ? "table" : "seated";
}

SelectionMode selectionModeFromString(const std::string& name) {
  if (name == "table") return SelectionMode::Table;
  if (name == "seated") return SelectionMode::Seated;
  throw inputError("mode", "'" + name + "' is neither 'table' nor 'seated'");
}

// ---------------------------------------------------------------- params

nlohmann::json SelectionParams::toJson() const {
  return {{"plane_distance_threshold_m", plane_distance_threshold_m},
          {"max_plane_tilt_deg", max_plane_tilt_deg},
          {"ransac_iterations", ransac_iterations},
          {"min_plane_fraction", min_plane_fraction},
          {"max_planes", max_planes},
          {"support_search_radius_factor", support_search_radius_factor},
          {"floor_gap_m", floor_gap_m},
          {"parallel_tolerance_deg", parallel_tolerance_deg},
          {"min_support_extent_m", min_support_extent_m},
          {"table_clearance_m", table_clearance_m},
          {"top_margin_m", top_margin_m},
          {"max_ransac_points", max_ransac_points},
          {"offset_head_m", offset_head_m},
          {"crown_k", crown_k},
          {"crown_radius_m", crown_radius_m},
          {"crown_margin_m", crown_margin_m},
          {"head_top_radius_m", head_top_radius_m},
          {"head_top_gap_m", head_top_gap_m},
          {"loop_inset_m", loop_inset_m},
          {"fit_crown_normal", fit_crown_normal},
          {"keep_subject_component", keep_subject_component},
          {"min_component_fraction", min_component_fraction},
          {"fragment_gap_m", fragment_gap_m},
          {"max_fragment_fraction", max_fragment_fraction}};
}

SelectionParams SelectionParams::fromJson(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw inputError(source, "selection parameters must be a JSON object");
  SelectionParams p;
  readField(j, "plane_distance_threshold_m", p.plane_distance_threshold_m, source);
  readField(j, "max_plane_tilt_deg", p.max_plane_tilt_deg, source);
  readField(j, "ransac_iterations", p.ransac_iterations, source);
  readField(j, "min_plane_fraction", p.min_plane_fraction, source);
  readField(j, "max_planes", p.max_planes, source);
  readField(j, "support_search_radius_factor", p.support_search_radius_factor, source);
  readField(j, "floor_gap_m", p.floor_gap_m, source);
  readField(j, "parallel_tolerance_deg", p.parallel_tolerance_deg, source);
  readField(j, "min_support_extent_m", p.min_support_extent_m, source);
  readField(j, "table_clearance_m", p.table_clearance_m, source);
  readField(j, "top_margin_m", p.top_margin_m, source);
  readField(j, "max_ransac_points", p.max_ransac_points, source);
  readField(j, "offset_head_m", p.offset_head_m, source);
  readField(j, "crown_k", p.crown_k, source);
  readField(j, "crown_radius_m", p.crown_radius_m, source);
  readField(j, "crown_margin_m", p.crown_margin_m, source);
  readField(j, "head_top_radius_m", p.head_top_radius_m, source);
  readField(j, "head_top_gap_m", p.head_top_gap_m, source);
  readField(j, "loop_inset_m", p.loop_inset_m, source);
  readField(j, "fit_crown_normal", p.fit_crown_normal, source);
  readField(j, "keep_subject_component", p.keep_subject_component, source);
  readField(j, "min_component_fraction", p.min_component_fraction, source);
  readField(j, "fragment_gap_m", p.fragment_gap_m, source);
  readField(j, "max_fragment_fraction", p.max_fragment_fraction, source);
  if (const std::string why = p.validate(); !why.empty()) throw inputError(source, why);
  return p;
}

std::string SelectionParams::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(plane_distance_threshold_m)) return "plane_distance_threshold_m must be > 0";
  if (!(max_plane_tilt_deg > 0 && max_plane_tilt_deg < 90))
    return "max_plane_tilt_deg must be in (0, 90)";
  if (ransac_iterations < 1) return "ransac_iterations must be >= 1";
  if (!(min_plane_fraction > 0 && min_plane_fraction < 1))
    return "min_plane_fraction must be in (0, 1)";
  if (max_planes < 1) return "max_planes must be >= 1";
  if (!positive(support_search_radius_factor)) return "support_search_radius_factor must be > 0";
  if (!(std::isfinite(min_support_extent_m) && min_support_extent_m >= 0))
    return "min_support_extent_m must be >= 0";
  if (!positive(floor_gap_m)) return "floor_gap_m must be > 0";
  if (!(parallel_tolerance_deg >= 0 && parallel_tolerance_deg < 90))
    return "parallel_tolerance_deg must be in [0, 90)";
  if (!(std::isfinite(table_clearance_m) && table_clearance_m >= 0))
    return "table_clearance_m must be >= 0";
  if (!(std::isfinite(top_margin_m) && top_margin_m >= 0)) return "top_margin_m must be >= 0";
  if (max_ransac_points < 100) return "max_ransac_points must be >= 100";
  if (!positive(offset_head_m) || offset_head_m > 2.0) return "offset_head_m must be in (0, 2] m";
  if (crown_k < 0) return "crown_k must be >= 0 (0: from crown_radius_m)";
  if (!positive(crown_radius_m)) return "crown_radius_m must be > 0";
  if (!(std::isfinite(crown_margin_m) && crown_margin_m >= 0)) return "crown_margin_m must be >= 0";
  if (!std::isfinite(loop_inset_m)) return "loop_inset_m must be finite";
  if (!(std::isfinite(head_top_radius_m) && head_top_radius_m >= 0 && head_top_radius_m <= 1))
    return "head_top_radius_m must be in [0, 1] m";
  if (!(head_top_gap_m > 0 && head_top_gap_m <= 0.2)) return "head_top_gap_m must be in (0, 0.2] m";
  if (!(min_component_fraction >= 0 && min_component_fraction < 1))
    return "min_component_fraction must be in [0, 1)";
  if (!(std::isfinite(fragment_gap_m) && fragment_gap_m >= 0 && fragment_gap_m <= 0.1))
    return "fragment_gap_m must be in [0, 0.1] m";
  if (!(max_fragment_fraction >= 0 && max_fragment_fraction <= 1))
    return "max_fragment_fraction must be in [0, 1]";
  return {};
}

// ---------------------------------------------------------------- selection

Eigen::Isometry3d Selection::planeFromWorld() const {
  const Eigen::Vector3d z = plane_normal.normalized();
  Eigen::Vector3d x = plane_x_axis - plane_x_axis.dot(z) * z;
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;  // rows: plane axes in world
  R.row(0) = x.transpose();
  R.row(1) = y.transpose();
  R.row(2) = z.transpose();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = -R * plane_origin;
  return T;
}

bool Selection::containsPlaneFrame(const Eigen::Vector3d& p) const {
  if (p.z() < bottom_m || p.z() > top_m) return false;
  const Eigen::Vector2d q = p.head<2>();
  // Convex and counter-clockwise: inside iff left of (or on) every edge.
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % polygon.size()];
    if (cross2(b - a, q - a) < -1e-12) return false;
  }
  return true;
}

bool Selection::contains(const Eigen::Vector3d& world) const {
  return containsPlaneFrame(planeFromWorld() * world);
}

std::string Selection::validate() const {
  if (!plane_origin.allFinite() || !plane_normal.allFinite() || !plane_x_axis.allFinite())
    return "plane is not finite";
  if (plane_normal.norm() < 1e-9) return "plane_normal is zero";
  if ((plane_x_axis - plane_x_axis.dot(plane_normal.normalized()) * plane_normal.normalized())
          .norm() < 1e-9)
    return "plane_x_axis is parallel to the normal";
  if (polygon.size() < 3) return "polygon needs at least 3 vertices";
  for (const auto& p : polygon)
    if (!p.allFinite()) return "polygon has a non-finite vertex";
  if (signedArea2(polygon) <= 0) return "polygon must be counter-clockwise with non-zero area";
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % polygon.size()];
    const auto& c = polygon[(i + 2) % polygon.size()];
    if (cross2(b - a, c - b) < -1e-12) return "polygon is not convex";
  }
  if (!std::isfinite(bottom_m) || !std::isfinite(top_m) || !(bottom_m < top_m))
    return "bottom_m must be below top_m";
  if (!subject_xy.allFinite()) return "subject_xy is not finite";
  return {};
}

nlohmann::json Selection::toJson() const {
  nlohmann::json poly = nlohmann::json::array();
  for (const auto& p : polygon)
    poly.push_back({p.x(), p.y()});
  return {{"mode", toString(mode)},
          {"plane_origin", vec3Json(plane_origin)},
          {"plane_normal", vec3Json(plane_normal)},
          {"plane_x_axis", vec3Json(plane_x_axis)},
          {"polygon", poly},
          {"bottom_m", bottom_m},
          {"top_m", top_m},
          {"subject_xy", {subject_xy.x(), subject_xy.y()}},
          {"support_points", support_points}};
}

Selection Selection::fromJson(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw inputError(source, "selection must be a JSON object");
  for (const char* f :
       {"mode", "plane_origin", "plane_normal", "plane_x_axis", "polygon", "bottom_m", "top_m"})
    if (!j.contains(f)) throw inputError(source, std::string("selection has no field '") + f + "'");
  Selection s;
  if (!j["mode"].is_string()) throw inputError(source, "field 'mode' must be a string");
  try {
    s.mode = selectionModeFromString(j["mode"].get<std::string>());
  } catch (const InputError& e) {
    throw inputError(source, "field 'mode': " + e.reason());
  }
  s.plane_origin = vec3FromJson(j["plane_origin"], source, "plane_origin");
  s.plane_normal = vec3FromJson(j["plane_normal"], source, "plane_normal");
  s.plane_x_axis = vec3FromJson(j["plane_x_axis"], source, "plane_x_axis");
  if (!j["polygon"].is_array()) throw inputError(source, "field 'polygon' must be an array");
  for (const auto& p : j["polygon"]) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw inputError(source, "field 'polygon' must hold [x, y] pairs of numbers");
    s.polygon.emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  readField(j, "bottom_m", s.bottom_m, source);
  readField(j, "top_m", s.top_m, source);
  if (j.contains("subject_xy")) {
    const auto& q = j["subject_xy"];
    if (!q.is_array() || q.size() != 2 || !q[0].is_number() || !q[1].is_number())
      throw inputError(source, "field 'subject_xy' must be [x, y]");
    s.subject_xy = {q[0].get<double>(), q[1].get<double>()};
  }
  readField(j, "support_points", s.support_points, source);
  s.plane_normal.normalize();
  if (const std::string why = s.validate(); !why.empty()) throw inputError(source, why);
  return s;
}

// ---------------------------------------------------------------- helpers

std::vector<Eigen::Vector3d> cameraPositions(const std::vector<Pose>& poses) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(poses.size());
  for (const auto& p : poses)
    out.push_back(p.translation());
  return out;
}

Eigen::Vector3d upFromPoses(const std::vector<Pose>& poses) {
  if (poses.empty()) throw inputError("camera poses", "no camera poses to orient the selection");
  Eigen::Vector3d imageUp = Eigen::Vector3d::Zero();
  for (const auto& p : poses)
    imageUp -= p.linear().col(1);
  if (imageUp.norm() < 1e-9) imageUp = Eigen::Vector3d::UnitZ();
  imageUp.normalize();
  if (poses.size() < 3) return imageUp;
  const auto pos = cameraPositions(poses);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : pos)
    c += p;
  c /= static_cast<double>(pos.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pos)
    cov += (p - c) * (p - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d ev = es.eigenvalues();
  // A loop needs two spread directions; a line or a point says nothing.
  if (ev[2] <= 1e-8 || ev[1] < 0.05 * ev[2]) return imageUp;
  Eigen::Vector3d n = es.eigenvectors().col(0);
  if (n.dot(imageUp) < 0) n = -n;
  return n.normalized();
}

namespace selection_detail {

Eigen::Vector3d perpendicularAxis(const Eigen::Vector3d& n, const Eigen::Vector3d& hint) {
  Eigen::Vector3d x = hint - hint.dot(n) * n;
  if (x.norm() < 1e-6) {
    x = Eigen::Vector3d::UnitX() - n.x() * n;
    if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - n.y() * n;
  }
  return x.normalized();
}

std::vector<Eigen::Vector2d> convexHull2d(std::vector<Eigen::Vector2d> pts) {
  // Andrew's monotone chain; counter-clockwise, collinear points dropped.
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Eigen::Vector2d> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross2(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0)
      --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(h[k - 1] - h[k - 2], pts[i - 1] - h[k - 2]) <= 0)
      --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

std::vector<Eigen::Vector2d> offsetConvexPolygon(const std::vector<Eigen::Vector2d>& poly,
                                                 double inset) {
  if (inset == 0 || poly.size() < 3) return poly;
  // Move each edge inwards by `inset` and intersect neighbouring edges.
  const std::size_t n = poly.size();
  std::vector<Eigen::Vector2d> pts, dirs;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d d = (poly[(i + 1) % n] - poly[i]).normalized();
    const Eigen::Vector2d inward(-d.y(), d.x());
    pts.push_back(poly[i] + inset * inward);
    dirs.push_back(d);
  }
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const double den = cross2(dirs[i], dirs[j]);
    if (std::abs(den) < 1e-12) continue;
    const double t = cross2(pts[j] - pts[i], dirs[j]) / den;
    out.push_back(pts[i] + t * dirs[i]);
  }
  out = convexHull2d(out);
  if (out.size() < 3 || signedArea2(out) <= 0) return {};
  return out;
}

double medianEdgeLength(const TriangleMesh& mesh) {
  if (mesh.faces.empty()) return 0;
  std::vector<double> lengths;
  const std::size_t step = std::max<std::size_t>(1, mesh.faces.size() / 20000);
  for (std::size_t f = 0; f < mesh.faces.size(); f += step) {
    const auto& t = mesh.faces[f];
    lengths.push_back((mesh.vertices[t[0]] - mesh.vertices[t[1]]).norm());
  }
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}

}  // namespace selection_detail

using namespace selection_detail;

// ---------------------------------------------------------------- Algorithm 2

Selection selectSeated(const std::vector<Vec3f>& points, const std::vector<Pose>& poses,
                       const SelectionParams& params, double point_spacing_m,
                       const Progress& progress) {
  if (const std::string why = params.validate(); !why.empty())
    throw inputError("selection parameters", why);
  if (points.empty()) throw inputError("reconstruction", "no points to select from");
  if (poses.size() < 3)
    throw inputError("camera poses",
                     "seated selection needs the camera loop (at least 3 poses), got " +
                         std::to_string(poses.size()));
  progress.report(0.0, "select seated");
  const Eigen::Vector3d up = upFromPoses(poses);
  const auto cams = cameraPositions(poses);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& c : cams)
    centroid += c;
  centroid /= static_cast<double>(cams.size());

  if (point_spacing_m <= 0) point_spacing_m = estimatePointSpacing(points);
  std::size_t k = params.crown_k > 0 ? static_cast<std::size_t>(params.crown_k)
                                     : static_cast<std::size_t>(std::lround(
                                           M_PI * params.crown_radius_m * params.crown_radius_m /
                                           std::max(point_spacing_m * point_spacing_m, 1e-12)));
  k = std::clamp<std::size_t>(k, 3, points.size());
  if (points.size() < 3) throw inputError("reconstruction", "fewer than 3 points for the crown");

  std::vector<std::pair<float, std::size_t>> d(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    d[i] = {static_cast<float>((points[i].cast<double>() - centroid).squaredNorm()), i};
  progress.checkCancelled();
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k - 1), d.end());

  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < k; ++i)
    c += points[d[i].second].cast<double>();
  c /= static_cast<double>(k);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < k; ++i) {
    const Eigen::Vector3d q = points[d[i].second].cast<double>() - c;
    cov += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Vector3d n = es.eigenvectors().col(0);
  if (!n.allFinite() || n.norm() < 0.5) n = up;
  if (n.dot(up) < 0) n = -n;
  n.normalize();
  if (!params.fit_crown_normal) n = up;

  Selection s;
  s.mode = SelectionMode::Seated;
  s.plane_origin = c;
  s.plane_normal = n;
  s.plane_x_axis = perpendicularAxis(n, poses.front().linear().col(0));
  s.bottom_m = -params.offset_head_m;
  s.top_m = params.crown_margin_m;
  s.support_points = k;
  const Eigen::Isometry3d T = s.planeFromWorld();
  if (params.head_top_radius_m > 0) {
    // The head above the crown plane (see head_top_radius_m): heights of
    // the points over the plane near the crown's axis, followed up from
    // the plane until a gap.
    const double r2 = params.head_top_radius_m * params.head_top_radius_m;
    std::vector<double> rise;
    for (const Vec3f& p : points) {
      const Eigen::Vector3d q = T * p.cast<double>();
      if (q.z() > 0 && q.head<2>().squaredNorm() <= r2) rise.push_back(q.z());
    }
    progress.checkCancelled();
    std::sort(rise.begin(), rise.end());
    double top = 0;
    for (double h : rise) {
      if (h - top > params.head_top_gap_m) break;
      top = h;
    }
    s.top_m = std::max(s.top_m, top + params.head_top_gap_m);
  }
  std::vector<Eigen::Vector2d> loop;
  for (const auto& cam : cams)
    loop.push_back((T * cam).head<2>());
  s.polygon = offsetConvexPolygon(convexHull2d(loop), params.loop_inset_m);
  if (s.polygon.size() < 3)
    throw inputError("camera poses", "the camera loop encloses no area (loop_inset_m too large?)");
  s.subject_xy = (T * centroid).head<2>();
  progress.report(1.0, "select seated");
  return s;
}

std::vector<Vec3f> sampleByArea(const TriangleMesh& mesh, std::size_t count) {
  std::vector<double> cdf(mesh.faces.size());
  double total = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    total += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                       .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]])
                       .norm();
    cdf[f] = total;
  }
  std::vector<Vec3f> out;
  if (total <= 0 || count == 0) return mesh.vertices;
  out.reserve(count);
  // Deterministic (a fixed seed): the same mesh gives the same selection.
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  auto next = [&] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  };
  for (std::size_t i = 0; i < count; ++i) {
    const double r = next() * total;
    const std::size_t f = std::min<std::size_t>(
        std::lower_bound(cdf.begin(), cdf.end(), r) - cdf.begin(), cdf.size() - 1);
    double a = next(), b = next();
    if (a + b > 1) {
      a = 1 - a;
      b = 1 - b;
    }
    const auto& t = mesh.faces[f];
    const Vec3f& p0 = mesh.vertices[t[0]];
    out.push_back(p0 + static_cast<float>(a) * (mesh.vertices[t[1]] - p0) +
                  static_cast<float>(b) * (mesh.vertices[t[2]] - p0));
  }
  return out;
}

Selection selectOnMesh(const TriangleMesh& mesh, const std::vector<Pose>& poses, SelectionMode mode,
                       const SelectionParams& params, const Progress& progress,
                       const std::vector<Vec3f>& frame_points) {
  if (mesh.vertices.empty()) throw inputError("mesh", "the mesh has no vertices");
  if (mode == SelectionMode::Table) {
    // RANSAC counts points, so a mesh is sampled by area: vertex density
    // follows tessellation (a finely meshed bust base would outvote a coarsely
    // meshed table top), area follows what the camera saw.
    std::vector<Vec3f> points = sampleByArea(mesh, params.max_ransac_points);
    if (frame_points.empty()) return selectTable(points, poses, params, progress);
    // The frames only when the mesh holds no table: their dense points on a
    // bust's shoulders (0.2 m over the table, as wide as a support) would
    // otherwise win as the top of a slab.
    try {
      return selectTable(points, poses, params, progress);
    } catch (const InputError&) {
      points.insert(points.end(), frame_points.begin(), frame_points.end());
      return selectTable(points, poses, params, progress);
    }
  }
  return selectSeated(mesh.vertices, poses, params, medianEdgeLength(mesh), progress);
}

constexpr double kFramePointRadiusFraction = 0.5;

std::vector<Vec3f> sessionFramePoints(const Session& session, const std::map<int, Pose>& poses,
                                      int frames, int stride_px, const Progress& progress) {
  if (frames < 1) throw inputError("frames", "must be at least 1");
  if (stride_px < 1) throw inputError("stride_px", "must be at least 1");
  std::vector<int> posed;
  for (int i = 0; i < session.frameCount(); ++i)
    if (poses.count(session.frame(i).index)) posed.push_back(i);
  std::vector<Vec3f> out;
  if (posed.empty()) return out;
  // Only the ring round the subject: the support touches the subject, and
  // the floor and walls that a frame sees beyond a table would outnumber the
  // table's own points (RANSAC then never proposes the table).
  std::vector<Pose> loop;
  for (const auto& [index, p] : poses)
    loop.push_back(p);
  const std::vector<Eigen::Vector3d> cams = cameraPositions(loop);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& c : cams)
    centre += c;
  centre /= static_cast<double>(cams.size());
  const Eigen::Vector3d up = upFromPoses(loop);
  double radius = 0;
  for (const auto& c : cams)
    radius += ((c - centre) - up.dot(c - centre) * up).norm();
  radius = std::max(radius / static_cast<double>(cams.size()), 0.3);
  const double max_r = kFramePointRadiusFraction * radius;
  const CameraIntrinsics& in = session.manifest().intrinsics;
  const int n = std::min<int>(frames, static_cast<int>(posed.size()));
  for (int k = 0; k < n; ++k) {
    progress.checkCancelled();
    const int i = posed[static_cast<std::size_t>(k) * posed.size() / static_cast<std::size_t>(n)];
    DepthImage d;
    try {
      d = session.loadDepth(i);
    } catch (const InputError&) {
      continue;  // a damaged frame costs its points, not the selection
    }
    const Pose& T = poses.at(session.frame(i).index);
    for (int v = 0; v < d.height(); v += stride_px)
      for (int u = 0; u < d.width(); u += stride_px)
        if (d.at(u, v) > 0) {
          const Eigen::Vector3d p = T * in.unproject(u, v, d.metres(u, v));
          const Eigen::Vector3d r = p - centre;
          if ((r - up.dot(r) * up).norm() <= max_r) out.push_back(p.cast<float>());
        }
    progress.report(static_cast<double>(k + 1) / n, "frame points");
  }
  return out;
}

// ---------------------------------------------------------------- crop

TriangleMesh cropMesh(const TriangleMesh& mesh, const Selection& selection,
                      const SelectionParams& params, bool to_plane_frame, CropReport* report) {
  if (const std::string why = selection.validate(); !why.empty())
    throw inputError("selection", why);
  const Eigen::Isometry3d T = selection.planeFromWorld();
  const std::size_t nv = mesh.vertices.size();
  std::vector<Eigen::Vector3d> local(nv);
  std::vector<char> inside(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    local[i] = T * mesh.vertices[i].cast<double>();
    inside[i] = selection.containsPlaneFrame(local[i]) ? 1 : 0;
  }
  std::vector<std::size_t> faces;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    if (inside[t[0]] && inside[t[1]] && inside[t[2]]) faces.push_back(f);
  }
  CropReport rep;
  rep.faces_in_prism = faces.size();
  if (faces.empty()) throw inputError("selection", "no part of the mesh lies inside the selection");

  // Components by shared vertices (union-find over vertices of kept faces).
  std::vector<std::size_t> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t f : faces) {
    const auto& t = mesh.faces[f];
    const std::size_t a = find(t[0]);
    parent[find(t[1])] = a;
    parent[find(t[2])] = a;
  }
  struct Comp {
    double area = 0;
    AxisBox box;  // plane frame
  };
  std::vector<long> compIndex(nv, -1);
  std::vector<Comp> comps;
  std::vector<long> faceComp(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const auto& t = mesh.faces[faces[i]];
    const std::size_t r = find(t[0]);
    if (compIndex[r] < 0) {
      compIndex[r] = static_cast<long>(comps.size());
      comps.emplace_back();
    }
    Comp& c = comps[compIndex[r]];
    c.area += 0.5 * (local[t[1]] - local[t[0]]).cross(local[t[2]] - local[t[0]]).norm();
    for (int k = 0; k < 3; ++k)
      c.box.extend(local[t[k]]);
    faceComp[i] = compIndex[r];
  }
  rep.components_in_prism = comps.size();
  std::vector<char> keepComp(comps.size(), 1);
  if (params.keep_subject_component || params.min_component_fraction > 0) {
    // The subject: the largest component over the loop centre, or the
    // largest of all when none is (a subject off-centre).
    long best = -1;
    for (int pass = 0; pass < 2 && best < 0; ++pass) {
      for (std::size_t c = 0; c < comps.size(); ++c) {
        const auto& b = comps[c].box;
        const bool over =
            selection.subject_xy.x() >= b.min.x() && selection.subject_xy.x() <= b.max.x() &&
            selection.subject_xy.y() >= b.min.y() && selection.subject_xy.y() <= b.max.y();
        if ((pass == 1 || over) && (best < 0 || comps[c].area > comps[best].area))
          best = static_cast<long>(c);
      }
    }
    for (std::size_t c = 0; c < comps.size(); ++c) {
      if (params.keep_subject_component)
        keepComp[c] = static_cast<long>(c) == best;
      else
        keepComp[c] = comps[c].area >= params.min_component_fraction * comps[best].area;
    }
    if (params.keep_subject_component && params.fragment_gap_m > 0 && comps.size() > 1 &&
        best >= 0) {
      // The subject's fragments (see fragment_gap_m): its vertices hashed in
      // cells of the gap, so a fragment's vertex looks at 27 cells only.
      const double gap = params.fragment_gap_m, gap2 = gap * gap;
      const auto cellOf = [gap](const Eigen::Vector3d& p) {
        return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / gap)),
                               static_cast<int>(std::floor(p.y() / gap)),
                               static_cast<int>(std::floor(p.z() / gap)));
      };
      // 21 bits a coordinate: cells of >= 1 mm over +-1 km.
      const auto key = [](const Eigen::Vector3i& c) {
        const auto u = [](int v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
        return (u(c.x()) << 42) | (u(c.y()) << 21) | u(c.z());
      };
      std::vector<char> candidate(comps.size(), 0);
      AxisBox reach = comps[best].box;
      reach.min -= Eigen::Vector3d::Constant(gap);
      reach.max += Eigen::Vector3d::Constant(gap);
      bool any = false;
      for (std::size_t c = 0; c < comps.size(); ++c) {
        const AxisBox& b = comps[c].box;
        candidate[c] = static_cast<long>(c) != best &&
                       comps[c].area <= params.max_fragment_fraction * comps[best].area &&
                       (b.min.array() <= reach.max.array()).all() &&
                       (b.max.array() >= reach.min.array()).all();
        any = any || candidate[c];
      }
      if (any) {
        std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
        std::vector<char> hashed(nv, 0);
        for (std::size_t i = 0; i < faces.size(); ++i) {
          if (faceComp[i] != best) continue;
          for (int k = 0; k < 3; ++k) {
            const std::size_t v = static_cast<std::size_t>(mesh.faces[faces[i]][k]);
            if (!hashed[v]) {
              hashed[v] = 1;
              grid[key(cellOf(local[v]))].push_back(v);
            }
          }
        }
        const auto nearSubject = [&](const Eigen::Vector3d& p) {
          const Eigen::Vector3i c = cellOf(p);
          for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dz = -1; dz <= 1; ++dz) {
                const auto it = grid.find(key(c + Eigen::Vector3i(dx, dy, dz)));
                if (it == grid.end()) continue;
                for (std::size_t v : it->second)
                  if ((local[v] - p).squaredNorm() <= gap2) return true;
              }
          return false;
        };
        for (std::size_t i = 0; i < faces.size(); ++i) {
          const long c = faceComp[i];
          if (!candidate[c] || keepComp[c]) continue;
          for (int k = 0; k < 3 && !keepComp[c]; ++k)
            if (nearSubject(local[mesh.faces[faces[i]][k]])) {
              keepComp[c] = 1;
              ++rep.fragments_kept;
            }
        }
      }
    }
  }

  TriangleMesh out;
  std::vector<int> remap(nv, -1);
  const bool normals = mesh.hasNormals(), colors = mesh.hasColors(), quality = mesh.hasQuality();
  const Eigen::Matrix3d R = T.linear();
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (!keepComp[faceComp[i]]) continue;
    const auto& t = mesh.faces[faces[i]];
    Vec3i nt;
    for (int k = 0; k < 3; ++k) {
      const int v = t[k];
      if (remap[v] < 0) {
        remap[v] = static_cast<int>(out.vertices.size());
        out.vertices.push_back(to_plane_frame ? local[v].cast<float>() : mesh.vertices[v]);
        if (normals)
          out.normals.push_back(to_plane_frame ? (R * mesh.normals[v].cast<double>()).cast<float>()
                                               : mesh.normals[v]);
        if (colors) out.colors.push_back(mesh.colors[v]);
        if (quality) out.quality.push_back(mesh.quality[v]);
      }
      nt[k] = remap[v];
    }
    out.faces.push_back(nt);
  }
  for (std::size_t c = 0; c < comps.size(); ++c)
    if (keepComp[c]) rep.area_kept += comps[c].area;
  rep.faces_kept = out.faces.size();
  if (report) *report = rep;
  return out;
}

// ---------------------------------------------------------------- record

nlohmann::json makeSelectionRecord(const SelectionParams& params, const Selection& selection,
                                   const nlohmann::json& result, const nlohmann::json& previous,
                                   std::size_t max_history) {
  nlohmann::json history = nlohmann::json::array();
  if (previous.is_object()) {
    if (previous.contains("history") && previous["history"].is_array())
      history = previous["history"];
    if (previous.contains("selection")) history.push_back(previous["selection"]);
  }
  while (history.size() > max_history)
    history.erase(history.begin());
  return {{"params", params.toJson()},
          {"selection", selection.toJson()},
          {"history", history},
          {"result", result}};
}

}  // namespace headscan
