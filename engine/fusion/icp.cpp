#include "engine/fusion/icp.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>

#include "engine/fusion/tsdf_kernels.h"

namespace headscan::fusion {
namespace {

// What one frame point needs to find and weigh its model point.
struct Matching {
  Eigen::Matrix3f R;  // frame camera -> world (the pose being refined)
  Eigen::Vector3f t;
  Eigen::Matrix3f Rm;  // world -> model camera
  Eigen::Vector3f tm;
  PinholeF K;
  const PointMap* MV;
  const PointMap* MN;
  float max_d2, min_cos, huber_delta;
};

// The point-to-plane row of one frame point: 0 when it has no model point,
// 1 when the model has one but it is rejected (distance, normal angle), 2
// for an inlier with Jacobian J, residual and IRLS weight w.
[[gnu::always_inline]] inline int matchPoint(const Matching& m, const Eigen::Vector3f& vc,
                                             const Eigen::Vector3f& nc, float J[6], float& res,
                                             float& w) {
  if (!isValid(vc) || !isValid(nc)) return 0;
  const Eigen::Vector3f p = m.R * vc + m.t;
  const Eigen::Vector3f pm = m.Rm * p + m.tm;
  if (pm.z() <= 0) return 0;
  const int mu = static_cast<int>(roundNearest(m.K.fx * pm.x() / pm.z() + m.K.cx));
  const int mv = static_cast<int>(roundNearest(m.K.fy * pm.y() / pm.z() + m.K.cy));
  if (mu < 0 || mv < 0 || mu >= m.K.width || mv >= m.K.height) return 0;
  const Eigen::Vector3f& q = (*m.MV)(mu, mv);
  const Eigen::Vector3f& nq = (*m.MN)(mu, mv);
  if (!isValid(q) || !isValid(nq)) return 0;
  const Eigen::Vector3f d = p - q;
  if (d.squaredNorm() > m.max_d2) return 1;
  if ((m.R * nc).dot(nq) < m.min_cos) return 1;
  res = nq.dot(d);
  const Eigen::Vector3f c = p.cross(nq);
  // IRLS weight of the Huber loss: quadratic inside delta, linear outside.
  const float ar = std::fabs(res);
  w = m.huber_delta > 0 && ar > m.huber_delta ? m.huber_delta / ar : 1.0f;
  J[0] = c.x();
  J[1] = c.y();
  J[2] = c.z();
  J[3] = nq.x();
  J[4] = nq.y();
  J[5] = nq.z();
  return 2;
}

// Sums of one row in float: the upper triangle of J^T W J (21), -J^T W r
// (6), r^2, inliers, points with a model point.
struct RowSums {
  float a[21] = {}, b[6] = {}, e = 0;
  int cnt = 0, valid = 0;
};

void accumulateRow(const Matching& m, const Eigen::Vector3f* vrow, const Eigen::Vector3f* nrow,
                   int width, int stride, RowSums& s) {
  for (int u = 0; u < width; u += stride) {
    float J[6], res, w;
    const int k = matchPoint(m, vrow[u], nrow[u], J, res, w);
    if (k == 0) continue;
    ++s.valid;  // the model has something here to agree or disagree with
    if (k == 1) continue;
    int idx = 0;
    for (int i = 0; i < 6; ++i) {
      const float wJ = w * J[i];
      for (int j = i; j < 6; ++j)
        s.a[idx++] += wJ * J[j];
      s.b[i] -= wJ * res;
    }
    s.e += res * res;
    ++s.cnt;
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
#define HEADSCAN_ICP_AVX2 1
bool haveAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

// accumulateRow with the 21 + 6 sums in AVX2 lanes: each sum gets the same
// product (w J_i rounded, times J_j rounded) added in the same order as in
// the scalar loop (no FMA), so the same bits; the scalar loop spent most
// of its time moving the 27 sums between registers and memory.
__attribute__((target("avx2"))) void accumulateRowAvx2(const Matching& m,
                                                       const Eigen::Vector3f* vrow,
                                                       const Eigen::Vector3f* nrow, int width,
                                                       int stride, RowSums& s) {
  // Lane k of the three sum vectors holds a[k] = sum of wJ_i J_j for the
  // k-th (i, j), j >= i, in the scalar loop's order; lanes 21-23 unused
  // (index 6: J's zero lane).
  const __m256i i0 = _mm256_setr_epi32(0, 0, 0, 0, 0, 0, 1, 1);
  const __m256i j0 = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 1, 2);
  const __m256i i1 = _mm256_setr_epi32(1, 1, 1, 2, 2, 2, 2, 3);
  const __m256i j1 = _mm256_setr_epi32(3, 4, 5, 2, 3, 4, 5, 3);
  const __m256i i2 = _mm256_setr_epi32(3, 3, 4, 4, 5, 6, 6, 6);
  const __m256i j2 = _mm256_setr_epi32(4, 5, 4, 5, 5, 6, 6, 6);
  __m256 a0 = _mm256_setzero_ps(), a1 = a0, a2 = a0, b = a0;
  for (int u = 0; u < width; u += stride) {
    float J[6], res, w;
    const int k = matchPoint(m, vrow[u], nrow[u], J, res, w);
    if (k == 0) continue;
    ++s.valid;
    if (k == 1) continue;
    const __m256 jv = _mm256_setr_ps(J[0], J[1], J[2], J[3], J[4], J[5], 0.0f, 0.0f);
    const __m256 wj = _mm256_mul_ps(_mm256_set1_ps(w), jv);
    a0 = _mm256_add_ps(
        a0, _mm256_mul_ps(_mm256_permutevar8x32_ps(wj, i0), _mm256_permutevar8x32_ps(jv, j0)));
    a1 = _mm256_add_ps(
        a1, _mm256_mul_ps(_mm256_permutevar8x32_ps(wj, i1), _mm256_permutevar8x32_ps(jv, j1)));
    a2 = _mm256_add_ps(
        a2, _mm256_mul_ps(_mm256_permutevar8x32_ps(wj, i2), _mm256_permutevar8x32_ps(jv, j2)));
    b = _mm256_sub_ps(b, _mm256_mul_ps(wj, _mm256_set1_ps(res)));
    s.e += res * res;
    ++s.cnt;
  }
  alignas(32) float lanes[32];
  _mm256_store_ps(lanes, a0);
  _mm256_store_ps(lanes + 8, a1);
  _mm256_store_ps(lanes + 16, a2);
  _mm256_store_ps(lanes + 24, b);
  for (int i = 0; i < 21; ++i)
    s.a[i] = lanes[i];
  for (int i = 0; i < 6; ++i)
    s.b[i] = lanes[24 + i];
}
#endif

}  // namespace

void PointToPlaneSums::add(const PointToPlaneSums& o) {
  for (int i = 0; i < 21; ++i)
    ata[i] += o.ata[i];
  for (int i = 0; i < 6; ++i)
    atb[i] += o.atb[i];
  err += o.err;
  count += o.count;
  valid += o.valid;
}

PointToPlaneSums pointToPlaneSums(const PointMap& V, const PointMap& N, int stride,
                                  const ModelView& model, const Pose& T, float max_dist,
                                  float min_cos, float huber_delta, bool vectorised) {
  Matching m;
  m.R = T.linear().cast<float>();
  m.t = T.translation().cast<float>();
  const Pose Tm_inv = model.pose.inverse();
  m.Rm = Tm_inv.linear().cast<float>();
  m.tm = Tm_inv.translation().cast<float>();
  m.K = model.camera;
  m.MV = model.vertices;
  m.MN = model.normals;
  m.max_d2 = max_dist * max_dist;
  m.min_cos = min_cos;
  m.huber_delta = huber_delta;
#ifdef HEADSCAN_ICP_AVX2
  const bool simd = vectorised && haveAvx2();
#else
  (void)vectorised;
#endif
  const int rows = (V.height + stride - 1) / stride;
  return tbb::parallel_reduce(
      tbb::blocked_range<int>(0, rows), PointToPlaneSums{},
      [&](const tbb::blocked_range<int>& r, PointToPlaneSums acc) {
        // Float accumulation within a row, double across rows: exact enough
        // and twice as fast as double everywhere.
        for (int rv = r.begin(); rv < r.end(); ++rv) {
          const int v = rv * stride;
          RowSums s;
#ifdef HEADSCAN_ICP_AVX2
          if (simd)
            accumulateRowAvx2(m, V.row(v), N.row(v), V.width, stride, s);
          else
#endif
            accumulateRow(m, V.row(v), N.row(v), V.width, stride, s);
          for (int i = 0; i < 21; ++i)
            acc.ata[i] += s.a[i];
          for (int i = 0; i < 6; ++i)
            acc.atb[i] += s.b[i];
          acc.err += s.e;
          acc.count += s.cnt;
          acc.valid += s.valid;
        }
        return acc;
      },
      [](PointToPlaneSums x, const PointToPlaneSums& y) {
        x.add(y);
        return x;
      });
}

namespace {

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
      const PointToPlaneSums s =
          pointToPlaneSums(frame.vertices[l], frame.normals[l], stride, model, T, max_dist, min_cos,
                           static_cast<float>(params.huber_delta_m));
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
