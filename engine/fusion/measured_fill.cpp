#include "engine/fusion/measured_fill.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>

#include "engine/meshing/hole_filling.h"

namespace headscan::fusion {

FaceMeasurements::FaceMeasurements(const TriangleMesh& mesh, std::size_t first_face,
                                   const MeshFillParams& params)
    : first_(std::min(first_face, mesh.faces.size())), params_(params) {
  const std::size_t n = mesh.faces.size() - first_;
  centre_.resize(n);
  normal_.resize(n);
  count_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& f = mesh.faces[first_ + i];
    const Eigen::Vector3f a = mesh.vertices[static_cast<std::size_t>(f[0])];
    const Eigen::Vector3f b = mesh.vertices[static_cast<std::size_t>(f[1])];
    const Eigen::Vector3f c = mesh.vertices[static_cast<std::size_t>(f[2])];
    centre_[i] = (a + b + c) / 3.0f;
    const Eigen::Vector3f cr = (b - a).cross(c - a);
    const float len = cr.norm();
    normal_[i] = len > 0 ? Eigen::Vector3f(cr / len) : Eigen::Vector3f::Zero();
  }
}

void FaceMeasurements::addFrame(const DepthMap& depth, const PinholeF& K,
                                const Pose& T_world_camera) {
  if (depth.width != K.width || depth.height != K.height) return;
  const Eigen::Isometry3f T_cw = T_world_camera.inverse().cast<float>();
  const float cos_max = static_cast<float>(std::cos(params_.max_incidence_deg * M_PI / 180.0));
  const float tol = static_cast<float>(params_.tolerance_m);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, centre_.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i < r.end(); ++i) {
                        const Eigen::Vector3f p = T_cw * centre_[i];
                        if (!(p.z() > 0)) continue;
                        // The face must turn towards the camera: the ray to
                        // it runs against its normal.
                        const Eigen::Vector3f n = T_cw.linear() * normal_[i];
                        if (-n.dot(p) < cos_max * p.norm()) continue;
                        const float fu = K.fx * p.x() / p.z() + K.cx;
                        const float fv = K.fy * p.y() / p.z() + K.cy;
                        const int u = static_cast<int>(std::lround(fu));
                        const int v = static_cast<int>(std::lround(fv));
                        if (u < 0 || v < 0 || u >= K.width || v >= K.height) continue;
                        const float d = depth.row(v)[u];
                        if (d > 0 && std::fabs(d - p.z()) <= tol) ++count_[i];
                      }
                    });
}

std::size_t FaceMeasurements::removeUnmeasured(TriangleMesh& mesh) const {
  std::size_t kept = first_;
  for (std::size_t i = first_; i < mesh.faces.size(); ++i)
    if (i - first_ < count_.size() && count_[i - first_] >= params_.min_frames)
      mesh.faces[kept++] = mesh.faces[i];
  const std::size_t removed = mesh.faces.size() - kept;
  mesh.faces.resize(kept);
  return removed;
}

MeshFillReport fillMeasuredHoles(TriangleMesh& mesh, const MeshFillParams& params,
                                 const PinholeF& K,
                                 const std::function<bool(DepthMap&, Pose&)>& next_frame,
                                 int frame_count, const Progress& progress) {
  MeshFillReport report;
  if (!(params.max_hole_m > 0) || mesh.faces.empty()) return report;
  const std::size_t first = mesh.faces.size();
  HoleFillParams hp;
  hp.max_diameter = params.max_hole_m;
  const HoleFillReport filled = fillHoles(mesh, hp, progress.sub(0.0, 0.5));
  report.holes = filled.holes;
  report.filled = filled.filled;
  report.faces_added = filled.faces_added;
  if (filled.faces_added == 0) return report;
  FaceMeasurements measured(mesh, first, params);
  DepthMap depth;
  Pose T = Pose::Identity();
  const Progress frames = progress.sub(0.5, 1.0);
  for (int i = 0; next_frame(depth, T); ++i) {
    frames.checkCancelled();
    measured.addFrame(depth, K, T);
    frames.report(frame_count > 0 ? std::min(1.0, (i + 1.0) / frame_count) : 0.0,
                  "measured hole filling");
  }
  report.faces_measured = filled.faces_added - measured.removeUnmeasured(mesh);
  return report;
}

}  // namespace headscan::fusion
