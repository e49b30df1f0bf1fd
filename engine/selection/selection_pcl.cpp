// Algorithm 1 (head on a table) with PCL: RANSAC planes (SACSegmentation),
// Euclidean clusters of the plane inliers, the convex hull (ConvexHull) and
// the prism (ExtractPolygonalPrismData). The only translation unit of the
// selection stage that includes PCL (each one costs ~12 s to compile).

#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/convex_hull.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "engine/core/error.h"
#include "engine/selection/selection.h"
#include "engine/selection/selection_internal.h"

namespace headscan {

using namespace selection_detail;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

namespace {

// A table top's points lie within this fraction of the RANSAC band of its
// plane (RMS); a plane through a curved surface fills the band evenly.
constexpr double kFlatSupportRmsFraction = 0.45;

Cloud::Ptr toCloud(const std::vector<Vec3f>& points, std::size_t maxPoints) {
  auto cloud = Cloud::Ptr(new Cloud);
  const std::size_t step = std::max<std::size_t>(1, (points.size() + maxPoints - 1) / maxPoints);
  cloud->reserve(points.size() / step + 1);
  for (std::size_t i = 0; i < points.size(); i += step) {
    const auto& p = points[i];
    if (p.allFinite()) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  cloud->width = static_cast<std::uint32_t>(cloud->size());
  cloud->height = 1;
  return cloud;
}

struct Candidate {
  Eigen::Vector3d normal;  // towards up
  double d = 0;            // normal . x + d = 0
  double height = 0;       // mean up . x of the inliers
  double camHeight = 0;    // the lowest camera's height above the plane
  std::vector<Eigen::Vector3d> inliers;
  bool floor = false;
  std::vector<Eigen::Vector3d> support;  // the cluster under the subject
  double support_rms = 0;                // of its distances to the plane
  Eigen::Vector3d axisPoint = Eigen::Vector3d::Zero();
};

// Where the subject stands on a plane: below the loop's centre, or where a
// single camera's optical axis meets the plane.
Eigen::Vector3d subjectAxisPoint(const Candidate& c, const std::vector<Pose>& poses, bool loop) {
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (const auto& p : poses)
    o += p.translation();
  o /= static_cast<double>(poses.size());
  if (!loop) {
    const Eigen::Vector3d z = poses.front().linear().col(2);
    const double den = c.normal.dot(z);
    if (std::abs(den) > 1e-6) {
      const double t = -(c.normal.dot(o) + c.d) / den;
      if (t > 0) return o + t * z;
    }
  }
  return o - (c.normal.dot(o) + c.d) * c.normal;
}

}  // namespace

double estimatePointSpacing(const std::vector<Vec3f>& points) {
  if (points.size() < 2) return 0.0;
  auto cloud = toCloud(points, points.size());
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  const std::size_t samples = std::min<std::size_t>(cloud->size(), 2000);
  const std::size_t step = std::max<std::size_t>(1, cloud->size() / samples);
  std::vector<double> nn;
  pcl::Indices idx;
  std::vector<float> d2;
  for (std::size_t i = 0; i < cloud->size(); i += step) {
    if (tree.nearestKSearch((*cloud)[i], 2, idx, d2) == 2) nn.push_back(std::sqrt(d2[1]));
  }
  if (nn.empty()) return 0.0;
  std::nth_element(nn.begin(), nn.begin() + nn.size() / 2, nn.end());
  return nn[nn.size() / 2];
}

Selection selectTable(const std::vector<Vec3f>& points, const std::vector<Pose>& poses,
                      const SelectionParams& params, const Progress& progress) {
  if (const std::string why = params.validate(); !why.empty())
    throw inputError("selection parameters", why);
  if (points.empty()) throw inputError("reconstruction", "no points to select from");
  const Eigen::Vector3d up = upFromPoses(poses);  // throws for no poses
  const auto cams = cameraPositions(poses);
  bool loop = false;
  if (cams.size() >= 3) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& p : cams)
      c += p;
    c /= static_cast<double>(cams.size());
    double r = 0;
    for (const auto& p : cams)
      r = std::max(r, (p - c).norm());
    loop = r > 0.1;  // a camera that barely moved is one viewpoint
  }

  progress.report(0.0, "select table: planes");
  // With a loop, the support lies inside it and below it: RANSAC then sees
  // the table, the floor under it and the subject rather than a room in
  // which a 1 m^2 table top is a few percent of the points (and would never
  // be sampled).
  std::vector<Vec3f> region;
  const std::vector<Vec3f>* source = &points;
  if (loop) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& p : cams)
      c += p;
    c /= static_cast<double>(cams.size());
    double r = 0;
    for (const auto& p : cams) {
      const Eigen::Vector3d q = (p - c) - (p - c).dot(up) * up;
      r = std::max(r, q.norm());
    }
    r *= params.support_search_radius_factor;
    for (const auto& p : points) {
      const Eigen::Vector3d q = p.cast<double>() - c;
      if (q.dot(up) < -0.02 && (q - q.dot(up) * up).norm() <= r) region.push_back(p);
    }
    source = &region;
  }
  Cloud::Ptr rest = toCloud(*source, params.max_ransac_points);
  const std::size_t total = rest->size();
  if (total < 10) throw inputError("reconstruction", "fewer than 10 finite points to select from");

  std::vector<Candidate> candidates;
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(params.plane_distance_threshold_m);
  seg.setMaxIterations(params.ransac_iterations);
  seg.setAxis(up.cast<float>());
  seg.setEpsAngle(params.max_plane_tilt_deg * M_PI / 180.0);
  for (int k = 0; k < params.max_planes; ++k) {
    progress.checkCancelled();
    progress.report(0.6 * k / params.max_planes, "select table: planes");
    if (rest->size() < 3) break;
    seg.setInputCloud(rest);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coef;
    seg.segment(inliers, coef);
    if (inliers.indices.size() < std::max<std::size_t>(3, params.min_plane_fraction * total)) break;
    Candidate c;
    c.normal = Eigen::Vector3d(coef.values[0], coef.values[1], coef.values[2]);
    c.d = coef.values[3];
    const double len = c.normal.norm();
    c.normal /= len;
    c.d /= len;
    if (c.normal.dot(up) < 0) {
      c.normal = -c.normal;
      c.d = -c.d;
    }
    std::vector<char> isIn(rest->size(), 0);
    for (int i : inliers.indices)
      isIn[i] = 1;
    auto next = Cloud::Ptr(new Cloud);
    next->reserve(rest->size() - inliers.indices.size());
    double h = 0;
    for (std::size_t i = 0; i < rest->size(); ++i) {
      const auto& p = (*rest)[i];
      if (isIn[i]) {
        c.inliers.emplace_back(p.x, p.y, p.z);
        h += up.dot(c.inliers.back());
      } else {
        next->push_back(p);
      }
    }
    c.height = h / static_cast<double>(c.inliers.size());
    c.camHeight = std::numeric_limits<double>::infinity();
    for (const auto& cam : cams)
      c.camHeight = std::min(c.camHeight, c.normal.dot(cam) + c.d);
    next->width = static_cast<std::uint32_t>(next->size());
    next->height = 1;
    rest = next;
    candidates.push_back(std::move(c));
  }

  if (std::getenv("HEADSCAN_DEBUG_SELECTION"))
    for (const auto& c : candidates)
      std::fprintf(stderr, "plane n=(%.3f %.3f %.3f) height=%.3f camHeight=%.3f inliers=%zu\n",
                   c.normal.x(), c.normal.y(), c.normal.z(), c.height, c.camHeight,
                   c.inliers.size());
  // Below the cameras only: the subject stands on the support, the cameras
  // look at it from above (heights along each plane's own normal, so that a
  // single pitched camera, whose -y is not "up", is judged right).
  std::erase_if(candidates, [&](const Candidate& c) { return c.camHeight < 0.05; });
  if (candidates.empty())
    throw inputError("reconstruction",
                     "no near-horizontal plane below the cameras (try a larger max_plane_tilt_deg "
                     "or plane_distance_threshold_m)");
  progress.report(0.6, "select table: support");
  for (auto& c : candidates) {
    progress.checkCancelled();
    c.axisPoint = subjectAxisPoint(c, poses, loop);
    // The plane's inliers include far things at the same height (a stripe of
    // a wall); the support is the cluster of inliers nearest the subject.
    auto cloud = Cloud::Ptr(new Cloud);
    for (const auto& p : c.inliers)
      cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    cloud->width = static_cast<std::uint32_t>(cloud->size());
    cloud->height = 1;
    std::vector<Vec3f> asF;
    asF.reserve(c.inliers.size());
    for (const auto& p : c.inliers)
      asF.push_back(p.cast<float>());
    const double spacing = estimatePointSpacing(asF);
    const double tol = std::max(4.0 * spacing, 2.0 * params.plane_distance_threshold_m);
    auto tree = pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(cloud);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(tol);
    ec.setMinClusterSize(std::max<int>(3, static_cast<int>(0.005 * cloud->size())));
    ec.setMaxClusterSize(std::numeric_limits<int>::max());
    ec.setSearchMethod(tree);
    ec.setInputCloud(cloud);
    std::vector<pcl::PointIndices> clusters;
    ec.extract(clusters);
    // The support is the nearest cluster that is wide: the tangent cap under
    // a round object is not a table, and neither is a sliver of table top
    // that the TSDF left beside a small head's base (both measured: a 0.23 m
    // head on a reconstructed table has such slivers nearer its axis than
    // the table top round it).
    const Eigen::Vector3d ax = perpendicularAxis(c.normal, Eigen::Vector3d::UnitX());
    const Eigen::Vector3d ay = c.normal.cross(ax);
    double bestDist = std::numeric_limits<double>::infinity();
    const pcl::PointIndices* near = nullptr;
    for (const auto& cl : clusters) {
      Eigen::Vector2d lo(1e30, 1e30), hi(-1e30, -1e30);
      double dist = std::numeric_limits<double>::infinity();
      for (int i : cl.indices) {
        const Eigen::Vector3d& p = c.inliers[i];
        const Eigen::Vector2d uv(ax.dot(p), ay.dot(p));
        lo = lo.cwiseMin(uv);
        hi = hi.cwiseMax(uv);
        Eigen::Vector3d q = p - c.axisPoint;
        q -= q.dot(c.normal) * c.normal;
        dist = std::min(dist, q.norm());
      }
      if ((hi - lo).maxCoeff() < params.min_support_extent_m) continue;
      if (dist < bestDist) {
        bestDist = dist;
        near = &cl;
      }
    }
    if (!near) continue;
    double se = 0;
    for (int i : near->indices) {
      c.support.push_back(c.inliers[i]);
      se += std::pow(c.normal.dot(c.inliers[i]) + c.d, 2);
    }
    c.support_rms = std::sqrt(se / static_cast<double>(c.support.size()));
  }
  // The lowest plane is the floor when a parallel plane well above it is a
  // table: wide enough to stand on and flat. RANSAC also lays near-level
  // planes through the shoulders or the crown, whose points spread evenly
  // over the whole band (RMS about band / sqrt(3): 5.8 mm for 1 cm, against
  // 1.2 mm for a reconstructed table top, measured); one of those 30 cm over
  // the table made the table look like a floor.
  const double flat_rms = kFlatSupportRmsFraction * params.plane_distance_threshold_m;
  if (candidates.size() > 1) {
    auto lowest =
        std::max_element(candidates.begin(), candidates.end(),
                         [](const auto& a, const auto& b) { return a.camHeight < b.camHeight; });
    const double cosParallel = std::cos(params.parallel_tolerance_deg * M_PI / 180.0);
    for (const auto& c : candidates)
      if (!c.support.empty() && c.support_rms <= flat_rms &&
          c.camHeight < lowest->camHeight - params.floor_gap_m &&
          c.normal.dot(lowest->normal) >= cosParallel)
        lowest->floor = true;
  }
  Candidate* best = nullptr;
  for (auto& c : candidates)
    if (!c.floor && !c.support.empty() && (!best || c.support.size() > best->support.size()))
      best = &c;
  if (std::getenv("HEADSCAN_DEBUG_SELECTION"))
    for (const auto& c : candidates)
      std::fprintf(stderr, "plane height=%.3f support=%zu rms=%.4f%s%s\n", c.height,
                   c.support.size(), c.support_rms, c.floor ? " floor" : "",
                   &c == best ? " best" : "");
  // The top of a slab is what things stand on: a plane just above the best
  // one (within floor_gap_m, parallel to it, about as large) wins, since the
  // lower one can only be a slab's underside or a shelf below the support.
  if (best) {
    const double cosTilt = std::cos(params.parallel_tolerance_deg * M_PI / 180.0);
    Candidate* top = best;
    for (auto& c : candidates) {
      if (&c == best || c.support.empty() || c.normal.dot(best->normal) < cosTilt) continue;
      if (c.camHeight < top->camHeight && c.camHeight > best->camHeight - params.floor_gap_m &&
          c.support.size() >= 0.5 * best->support.size())
        top = &c;
    }
    best = top;
  }
  if (!best)
    throw inputError("reconstruction",
                     "no table plane below the cameras wide enough to stand on (only the floor, or "
                     "patches narrower than min_support_extent_m)");

  Selection s;
  s.mode = SelectionMode::Table;
  s.plane_normal = best->normal;
  s.plane_origin = best->axisPoint;
  s.plane_x_axis = perpendicularAxis(best->normal, poses.front().linear().col(0));
  s.support_points = best->support.size();
  const Eigen::Isometry3d T = s.planeFromWorld();

  // The polygon: convex hull of the support and the cameras on the plane.
  progress.report(0.8, "select table: hull");
  auto flat = Cloud::Ptr(new Cloud);
  double camTop = -std::numeric_limits<double>::infinity();
  for (const auto& p : best->support) {
    const Eigen::Vector3d q = T * p;
    flat->push_back(pcl::PointXYZ(q.x(), q.y(), 0.f));
  }
  for (const auto& c : cams) {
    const Eigen::Vector3d q = T * c;
    camTop = std::max(camTop, q.z());
    flat->push_back(pcl::PointXYZ(q.x(), q.y(), 0.f));
  }
  flat->width = static_cast<std::uint32_t>(flat->size());
  flat->height = 1;
  pcl::ConvexHull<pcl::PointXYZ> hull;
  hull.setDimension(2);
  hull.setInputCloud(flat);
  Cloud hullPoints;
  hull.reconstruct(hullPoints);
  std::vector<Eigen::Vector2d> poly;
  for (const auto& p : hullPoints)
    poly.emplace_back(p.x, p.y);
  // PCL's hull order is not documented to be counter-clockwise: normalise.
  s.polygon = convexHull2d(poly);
  if (s.polygon.size() < 3)
    throw inputError("reconstruction", "the support plane's hull has no area");
  s.bottom_m = params.table_clearance_m;
  s.top_m = std::max(camTop, s.bottom_m + 0.01) + params.top_margin_m;
  s.subject_xy = (T * best->axisPoint).head<2>();
  progress.report(1.0, "select table");
  return s;
}

std::vector<std::size_t> selectPoints(const std::vector<Vec3f>& points,
                                      const Selection& selection) {
  if (const std::string why = selection.validate(); !why.empty())
    throw inputError("selection", why);
  // The paper's route: into the plane frame, prism over the hull at z = 0,
  // heights along +z (the viewpoint above the plane fixes the normal's sign).
  const Eigen::Isometry3d T = selection.planeFromWorld();
  auto cloud = Cloud::Ptr(new Cloud);
  std::vector<std::size_t> back;
  cloud->reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    const Eigen::Vector3d q = T * points[i].cast<double>();
    cloud->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
    back.push_back(i);
  }
  cloud->width = static_cast<std::uint32_t>(cloud->size());
  cloud->height = 1;
  auto hull = Cloud::Ptr(new Cloud);
  for (const auto& p : selection.polygon)
    hull->push_back(pcl::PointXYZ(p.x(), p.y(), 0.f));
  hull->width = static_cast<std::uint32_t>(hull->size());
  hull->height = 1;
  pcl::ExtractPolygonalPrismData<pcl::PointXYZ> prism;
  prism.setInputCloud(cloud);
  prism.setInputPlanarHull(hull);
  prism.setHeightLimits(selection.bottom_m, selection.top_m);
  prism.setViewPoint(0.f, 0.f, 1e4f);
  pcl::PointIndices inside;
  prism.segment(inside);
  std::vector<std::size_t> out;
  out.reserve(inside.indices.size());
  for (int i : inside.indices)
    out.push_back(back[i]);
  return out;
}

}  // namespace headscan
