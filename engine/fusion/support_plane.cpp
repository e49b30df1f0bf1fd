#include "engine/fusion/support_plane.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

#include "engine/core/error.h"

namespace headscan::fusion {
namespace {

struct PlaneFit {
  Eigen::Vector3d normal;
  double offset;
};

// Least-squares plane through `pts` (the smallest principal axis), its
// normal on the side of `up`.
std::optional<PlaneFit> fitPlane(const std::vector<Eigen::Vector3d>& pts,
                                 const Eigen::Vector3d& up) {
  if (pts.size() < 3) return std::nullopt;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : pts)
    c += p;
  c /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : pts)
    cov += (p - c) * (p - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  if (es.info() != Eigen::Success) return std::nullopt;
  Eigen::Vector3d n = es.eigenvectors().col(0);
  if (n.dot(up) < 0) n = -n;
  return PlaneFit{n, -n.dot(c)};
}

void collectInliers(const std::vector<Eigen::Vector3d>& pts, const PlaneFit& plane, double band,
                    std::vector<Eigen::Vector3d>& out) {
  out.clear();
  for (const Eigen::Vector3d& p : pts)
    if (std::fabs(plane.normal.dot(p) + plane.offset) < band) out.push_back(p);
}

// The inliers' largest spread along two axes of the plane.
double extentInPlane(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& n) {
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  double lo1 = INFINITY, hi1 = -INFINITY, lo2 = INFINITY, hi2 = -INFINITY;
  for (const Eigen::Vector3d& p : pts) {
    lo1 = std::min(lo1, p.dot(e1)), hi1 = std::max(hi1, p.dot(e1));
    lo2 = std::min(lo2, p.dot(e2)), hi2 = std::max(hi2, p.dot(e2));
  }
  return pts.empty() ? 0.0 : std::max(hi1 - lo1, hi2 - lo2);
}

}  // namespace

std::optional<LevelPlane> findLevelPlane(const DepthImage& depth, const CameraIntrinsics& in,
                                         const Eigen::Vector3d& up_guess_camera,
                                         const LevelPlaneParams& params) {
  const Eigen::Vector3d up = up_guess_camera.normalized();
  const int stride = std::max(1, params.pixel_stride);
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(static_cast<std::size_t>(depth.width() / stride + 1) *
              static_cast<std::size_t>(depth.height() / stride + 1));
  for (int v = 0; v < depth.height(); v += stride)
    for (int u = 0; u < depth.width(); u += stride) {
      if (depth.at(u, v) == 0) continue;
      const double z = depth.metres(u, v);
      if (z < in.min_depth_m || z > in.max_depth_m) continue;
      pts.push_back(in.unproject(u, v, z));
    }
  if (static_cast<int>(pts.size()) < params.min_inliers) return std::nullopt;

  const double cos_max = std::cos(params.max_tilt_deg * M_PI / 180.0);
  std::mt19937 rng(params.seed);
  std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
  PlaneFit best{up, 0};
  int best_count = 0;
  for (int it = 0; it < params.iterations; ++it) {
    const Eigen::Vector3d& a = pts[pick(rng)];
    const Eigen::Vector3d& b = pts[pick(rng)];
    const Eigen::Vector3d& c = pts[pick(rng)];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    n.normalize();
    if (n.dot(up) < 0) n = -n;
    if (n.dot(up) < cos_max) continue;
    const double d = -n.dot(a);
    int count = 0;
    for (const Eigen::Vector3d& p : pts)
      count += std::fabs(n.dot(p) + d) < params.inlier_m;
    if (count > best_count) best = {n, d}, best_count = count;
  }
  if (best_count < params.min_inliers) return std::nullopt;

  // Refine by least squares on the inliers, the band narrowed each pass to
  // 3 robust sigmas of the residuals (never under `min_band_m`): the
  // sampled plane's tilt is only as good as its three points, and the
  // fixed band also takes in what lies just above the plane (a subject's
  // base, a table's edge), which tilts the fit by up to a degree.
  std::vector<Eigen::Vector3d> inliers;
  collectInliers(pts, best, params.inlier_m, inliers);
  double band = params.inlier_m;
  for (int pass = 0; pass < params.refine_passes; ++pass) {
    const auto fit = fitPlane(inliers, up);
    if (!fit || fit->normal.dot(up) < cos_max) return std::nullopt;
    best = *fit;
    std::vector<double> r;
    r.reserve(inliers.size());
    for (const Eigen::Vector3d& p : inliers)
      r.push_back(std::fabs(best.normal.dot(p) + best.offset));
    std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
    band = std::clamp(3 * 1.4826 * r[r.size() / 2], params.min_band_m, params.inlier_m);
    collectInliers(pts, best, band, inliers);
    if (inliers.size() < 3) return std::nullopt;
  }
  if (static_cast<int>(inliers.size()) < params.min_inliers) return std::nullopt;
  LevelPlane out;
  out.normal = best.normal;
  out.offset_m = best.offset;
  out.inliers = static_cast<int>(inliers.size());
  double se = 0;
  for (const Eigen::Vector3d& p : inliers)
    se += std::pow(best.normal.dot(p) + best.offset, 2);
  out.rms_m = std::sqrt(se / static_cast<double>(inliers.size()));
  out.extent_m = extentInPlane(inliers, best.normal);
  if (out.extent_m < params.min_extent_m) return std::nullopt;
  return out;
}

std::vector<CameraUpSample> measureCameraUp(const Session& session,
                                            const Eigen::Vector3d& up_guess_camera, int frames,
                                            const LevelPlaneParams& params,
                                            const Progress& progress) {
  std::vector<CameraUpSample> out;
  const int n = session.frameCount();
  if (n == 0 || frames <= 0) return out;
  const int count = std::min(frames, n);
  for (int k = 0; k < count; ++k) {
    progress.checkCancelled();
    // Evenly over the session, first and last included.
    const int i = count == 1 ? 0 : static_cast<int>(std::lround(k * (n - 1.0) / (count - 1.0)));
    DepthImage d;
    try {
      d = session.loadDepth(i);
    } catch (const InputError&) {
      continue;  // the reconstruction reports the unreadable frame itself
    }
    if (const auto plane =
            findLevelPlane(d, session.manifest().intrinsics, up_guess_camera, params))
      out.push_back({session.frame(i).t, plane->normal});
    progress.report(static_cast<double>(k + 1) / count, "camera tilt");
  }
  return out;
}

}  // namespace headscan::fusion
