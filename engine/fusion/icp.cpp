#include "engine/fusion/icp.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>

#include "engine/fusion/tsdf_kernels.h"

namespace headscan::fusion {
namespace {

// Upper triangle of J^T J (21), J^T r (6), sum r^2, count.
struct Normals {
  double ata[21] = {};
  double atb[6] = {};
  double err = 0;
  int count = 0;
  int valid = 0;  // points that found a model point (before rejection)

  void add(const Normals& o) {
    for (int i = 0; i < 21; ++i)
      ata[i] += o.ata[i];
    for (int i = 0; i < 6; ++i)
      atb[i] += o.atb[i];
    err += o.err;
    count += o.count;
    valid += o.valid;
  }
};

Normals accumulate(const PointMap& V, const PointMap& N, int stride, const ModelView& model,
                   const Pose& T, float max_dist, float min_cos, float huber_delta) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  const Pose Tm_inv = model.pose.inverse();
  const Eigen::Matrix3f Rm = Tm_inv.linear().cast<float>();
  const Eigen::Vector3f tm = Tm_inv.translation().cast<float>();
  const PinholeF& K = model.camera;
  const PointMap& MV = *model.vertices;
  const PointMap& MN = *model.normals;
  const float max_d2 = max_dist * max_dist;
  const int rows = (V.height + stride - 1) / stride;
  return tbb::parallel_reduce(
      tbb::blocked_range<int>(0, rows), Normals{},
      [&](const tbb::blocked_range<int>& r, Normals acc) {
        // Float accumulation within a row, double across rows: exact enough
        // and twice as fast as double everywhere.
        for (int rv = r.begin(); rv < r.end(); ++rv) {
          const int v = rv * stride;
          float a[21] = {}, b[6] = {}, e = 0;
          int cnt = 0, valid = 0;
          const Eigen::Vector3f* vrow = V.row(v);
          const Eigen::Vector3f* nrow = N.row(v);
          for (int u = 0; u < V.width; u += stride) {
            const Eigen::Vector3f& vc = vrow[u];
            const Eigen::Vector3f& nc = nrow[u];
            if (!isValid(vc) || !isValid(nc)) continue;
            const Eigen::Vector3f p = R * vc + t;
            const Eigen::Vector3f pm = Rm * p + tm;
            if (pm.z() <= 0) continue;
            const int mu = static_cast<int>(roundNearest(K.fx * pm.x() / pm.z() + K.cx));
            const int mv = static_cast<int>(roundNearest(K.fy * pm.y() / pm.z() + K.cy));
            if (mu < 0 || mv < 0 || mu >= K.width || mv >= K.height) continue;
            const Eigen::Vector3f& q = MV(mu, mv);
            const Eigen::Vector3f& nq = MN(mu, mv);
            if (!isValid(q) || !isValid(nq)) continue;
            ++valid;  // the model has something here to agree or disagree with
            const Eigen::Vector3f d = p - q;
            if (d.squaredNorm() > max_d2) continue;
            if ((R * nc).dot(nq) < min_cos) continue;
            const float res = nq.dot(d);
            const Eigen::Vector3f c = p.cross(nq);
            // IRLS weight of the Huber loss: quadratic inside delta, linear outside.
            const float ar = std::fabs(res);
            const float w = huber_delta > 0 && ar > huber_delta ? huber_delta / ar : 1.0f;
            const float J[6] = {c.x(), c.y(), c.z(), nq.x(), nq.y(), nq.z()};
            int k = 0;
            for (int i = 0; i < 6; ++i) {
              const float wJ = w * J[i];
              for (int j = i; j < 6; ++j)
                a[k++] += wJ * J[j];
              b[i] -= wJ * res;
            }
            e += res * res;
            ++cnt;
          }
          for (int i = 0; i < 21; ++i)
            acc.ata[i] += a[i];
          for (int i = 0; i < 6; ++i)
            acc.atb[i] += b[i];
          acc.err += e;
          acc.count += cnt;
          acc.valid += valid;
        }
        return acc;
      },
      [](Normals x, const Normals& y) {
        x.add(y);
        return x;
      });
}

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// The prior as a quadratic in the update x = [w, t] (T <- [R(w), t] T):
// information Lambda and the update e that would reach the prior exactly.
// The prior's sigmas are for a rotation about the camera centre c and for
// the centre's displacement, which is t + w x c = t - [c]x w: so
// Lambda = M^T diag(1/sr^2, 1/st^2) M with M = [[I, 0], [-[c]x, I]].
void priorTerm(const IcpPrior& prior, const Pose& T, Mat6& info, Vec6& e) {
  const Eigen::Matrix3d Rd = prior.pose.linear() * T.linear().transpose();
  const Eigen::AngleAxisd aa(Rd);
  e.head<3>() = aa.axis() * aa.angle();
  e.tail<3>() = prior.pose.translation() - Rd * T.translation();
  Mat6 M = Mat6::Identity();
  M.block<3, 3>(3, 0) = -skew(T.translation());
  Vec6 d;
  d.head<3>() = prior.sigma_rotation_rad.array().square().inverse();
  d.tail<3>() = prior.sigma_translation_m.array().square().inverse();
  info = M.transpose() * d.asDiagonal() * M;
}

}  // namespace

IcpResult alignFrameToModel(const DepthPyramid& frame, const ModelView& model, const Pose& initial,
                            const IcpParams& params, const IcpPrior* prior,
                            const IcpPrior* anchor) {
  IcpResult result;
  result.pose = initial;
  Pose T = initial;
  const float min_cos = static_cast<float>(std::cos(params.max_normal_angle_deg * M_PI / 180.0));
  const int levels = std::min(params.levels, frame.levels);
  bool any_solved = false;
  for (int l = levels - 1; l >= 0; --l) {
    const int stride = l == 0 ? params.finest_stride : 1;
    // Coarser levels see coarser points: allow proportionally larger gaps.
    const float max_dist = static_cast<float>(params.max_distance_m);
    for (int it = 0; it < params.iterations[l]; ++it) {
      const Normals s = accumulate(frame.vertices[l], frame.normals[l], stride, model, T, max_dist,
                                   min_cos, static_cast<float>(params.huber_delta_m));
      ++result.iterations;
      if (l == 0) {
        result.inliers = s.count;
        result.inlier_ratio = s.valid > 0 ? static_cast<double>(s.count) / s.valid : 0.0;
        result.rms_residual_m = s.count > 0 ? std::sqrt(s.err / s.count) : 0.0;
      }
      if (s.count < 50) {
        if (l == 0) {
          result.solved = false;
          result.pose = T;
          return result;
        }
        break;
      }
      Mat6 A;
      Vec6 b;
      int k = 0;
      const double inv_var = 1.0 / (params.point_sigma_m * params.point_sigma_m);
      for (int i = 0; i < 6; ++i) {
        for (int j = i; j < 6; ++j)
          A(i, j) = A(j, i) = s.ata[k++] * inv_var;
        b[i] = s.atb[i] * inv_var;
      }
      for (const IcpPrior* term : {prior, anchor}) {
        if (!term) continue;
        Mat6 info;
        Vec6 e;
        priorTerm(*term, T, info, e);
        A += info;
        b += info * e;
      }
      const Eigen::LDLT<Mat6> ldlt(A);
      if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) break;
      // A rank-deficient system (a plane alone: sliding is free) has a tiny
      // pivot; its solution is meaningless along that direction.
      const auto D = ldlt.vectorD();
      if (D.minCoeff() <= 1e-9 * D.maxCoeff()) break;
      const Vec6 x = ldlt.solve(b);
      if (!x.allFinite()) break;
      const Eigen::Vector3d w = x.head<3>();
      Pose dT = Pose::Identity();
      const double angle = w.norm();
      if (angle > 1e-12) dT.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
      dT.translation() = x.tail<3>();
      T = dT * T;
      any_solved = true;
      if (angle < params.convergence_rotation_rad &&
          x.tail<3>().norm() < params.convergence_translation_m)
        break;
    }
  }
  result.pose = T;
  result.solved = any_solved && result.inliers >= 50;
  return result;
}

}  // namespace headscan::fusion
