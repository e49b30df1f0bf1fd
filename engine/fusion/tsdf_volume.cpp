#include "engine/fusion/tsdf_volume.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>

#include "engine/core/error.h"

namespace headscan::fusion {

TsdfVolume::TsdfVolume(const VolumeParams& params) : params_(params) {
  FusionParams check;
  check.volume = params;
  const std::string why = check.validate();
  if (!why.empty()) throw InputError(std::string("reconstruction parameters"), why);
  if (!params.origin_m.allFinite())
    throw InputError(std::string("reconstruction parameters"),
                     "volume.origin_m is not set (volume not placed)");
  n_ = params.resolution;
  nb_ = n_ / kBrick;
  vs_ = static_cast<float>(params.voxel_size_m);
  mu_ = static_cast<float>(params.truncation_m);
  origin_ = params.origin_m.cast<float>();
  voxels_.assign(static_cast<std::size_t>(n_) * n_ * n_, Voxel{});
  observed_.assign(static_cast<std::size_t>(nb_) * nb_ * nb_, 0);
  frame_mark_.assign(observed_.size(), 0);
  frame_bricks_.reserve(observed_.size());
}

void TsdfVolume::reset() {
  std::fill(voxels_.begin(), voxels_.end(), Voxel{});
  std::fill(observed_.begin(), observed_.end(), 0);
  frame_bricks_.clear();
}

std::size_t TsdfVolume::memoryBytes() const {
  return voxels_.size() * sizeof(Voxel) + observed_.size() * 2 +
         frame_bricks_.capacity() * sizeof(int);
}

int TsdfVolume::observedBrickCount() const {
  int c = 0;
  for (auto o : observed_)
    c += o != 0;
  return c;
}

void TsdfVolume::markBricks(const DepthMap& depth, const PinholeF& K, const Pose& T) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  const float inv_vs = 1.0f / vs_;
  // Every second pixel: at 0.5 m a pixel is 1.4 mm, a brick 16 mm.
  constexpr int kStride = 2;
  const float max_step_vox = 0.5f * kBrick;
  std::uint8_t* marks = frame_mark_.data();
  const int nb = nb_;
  tbb::parallel_for(
      tbb::blocked_range<int>(0, (K.height + kStride - 1) / kStride),
      [&](const tbb::blocked_range<int>& rows) {
        for (int rv = rows.begin(); rv < rows.end(); ++rv) {
          const int v = rv * kStride;
          const float* drow = depth.row(v);
          for (int u = 0; u < K.width; u += kStride) {
            const float d = drow[u];
            if (!(d > 0)) continue;
            const Eigen::Vector3f ray((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0f);
            const Eigen::Vector3f a = ((R * (ray * (d - mu_)) + t) - origin_) * inv_vs;
            const Eigen::Vector3f b = ((R * (ray * (d + mu_)) + t) - origin_) * inv_vs;
            const int steps = 1 + static_cast<int>((b - a).norm() / max_step_vox);
            const Eigen::Vector3f step = (b - a) / static_cast<float>(steps);
            Eigen::Vector3f g = a;
            for (int s = 0; s <= steps; ++s, g += step) {
              const int bx = static_cast<int>(std::floor((g.x() + 0.5f) / kBrick));
              const int by = static_cast<int>(std::floor((g.y() + 0.5f) / kBrick));
              const int bz = static_cast<int>(std::floor((g.z() + 0.5f) / kBrick));
              if (bx < 0 || by < 0 || bz < 0 || bx >= nb || by >= nb || bz >= nb) continue;
              std::atomic_ref<std::uint8_t>(marks[bx + nb * (by + nb * bz)])
                  .store(1, std::memory_order_relaxed);
            }
          }
        }
      });
  frame_bricks_.clear();
  const int total = nb_ * nb_ * nb_;
  for (int i = 0; i < total; ++i) {
    if (marks[i]) {
      frame_bricks_.push_back(i);
      marks[i] = 0;
      observed_[i] = 1;
    }
  }
}

void TsdfVolume::integrate(const DepthMap& depth, const PinholeF& K, const Pose& T) {
  markBricks(depth, K, T);
  // Camera coordinates of voxel centres: p_c = R^T (origin + vs * i - t).
  const Eigen::Matrix3f Rt = T.linear().transpose().cast<float>();
  const Eigen::Vector3f tc = -(Rt * T.translation().cast<float>());
  const Eigen::Vector3f dx = Rt.col(0) * vs_, dy = Rt.col(1) * vs_, dz = Rt.col(2) * vs_;
  const Eigen::Vector3f base = Rt * origin_ + tc;
  const float inv_mu = 1.0f / mu_;
  const auto max_w = static_cast<std::uint16_t>(params_.max_weight);
  const int W = K.width, H = K.height;
  const float* dep = depth.data.data();
  const int nb = nb_, n = n_;
  Voxel* vox = voxels_.data();
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, frame_bricks_.size(), 4),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t bi = r.begin(); bi < r.end(); ++bi) {
          const int b = frame_bricks_[bi];
          const int bx = b % nb, by = (b / nb) % nb, bz = b / (nb * nb);
          const int x0 = bx * kBrick, y0 = by * kBrick, z0 = bz * kBrick;
          for (int z = z0; z < z0 + kBrick; ++z) {
            for (int y = y0; y < y0 + kBrick; ++y) {
              const Eigen::Vector3f row = base + dx * static_cast<float>(x0) +
                                          dy * static_cast<float>(y) + dz * static_cast<float>(z);
              Voxel* vrow =
                  vox + static_cast<std::size_t>(n) * (y + static_cast<std::size_t>(n) * z);
              for (int i = 0; i < kBrick; ++i) {
                const Eigen::Vector3f pc = row + dx * static_cast<float>(i);
                if (pc.z() <= 0) continue;
                const float inv_z = 1.0f / pc.z();
                const int u = static_cast<int>(std::lrintf(K.fx * pc.x() * inv_z + K.cx));
                const int v = static_cast<int>(std::lrintf(K.fy * pc.y() * inv_z + K.cy));
                if (u < 0 || v < 0 || u >= W || v >= H) continue;
                const float d = dep[static_cast<std::size_t>(v) * W + u];
                if (!(d > 0)) continue;
                float f;
                if (!tsdfSample(d - pc.z(), inv_mu, f)) continue;
                Voxel& cell = vrow[x0 + i];
                cell = updateVoxel(cell, f, max_w);
              }
            }
          }
        }
      });
}

bool TsdfVolume::sampleGrid(const Eigen::Vector3f& g, float& f) const {
  const float fx0 = std::floor(g.x()), fy0 = std::floor(g.y()), fz0 = std::floor(g.z());
  const int x = static_cast<int>(fx0), y = static_cast<int>(fy0), z = static_cast<int>(fz0);
  if (x < 0 || y < 0 || z < 0 || x >= n_ - 1 || y >= n_ - 1 || z >= n_ - 1) return false;
  const std::size_t sx = 1, sy = static_cast<std::size_t>(n_), sz = sy * sy;
  const Voxel* p = voxels_.data() + x + sy * y + sz * z;
  const Voxel* c[8] = {p,      p + sx,      p + sy,      p + sx + sy,
                       p + sz, p + sx + sz, p + sy + sz, p + sx + sy + sz};
  float v[8];
  for (int i = 0; i < 8; ++i) {
    if (c[i]->weight == 0) return false;
    v[i] = decodeTsdf(c[i]->tsdf);
  }
  f = trilinear(v, g.x() - fx0, g.y() - fy0, g.z() - fz0);
  return true;
}

bool TsdfVolume::sample(const Eigen::Vector3f& p_world, float& tsdf) const {
  return sampleGrid((p_world - origin_) / vs_, tsdf);
}

namespace {

// Ray [s0, s1] of o + s d inside the box [lo, hi]; false when it misses.
bool clipRay(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& lo,
             const Eigen::Vector3f& hi, float& s0, float& s1) {
  for (int a = 0; a < 3; ++a) {
    if (std::fabs(d[a]) < 1e-12f) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    float ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    s0 = std::max(s0, ta);
    s1 = std::min(s1, tb);
  }
  return s0 < s1;
}

}  // namespace

void TsdfVolume::raycast(const Pose& T, const PinholeF& K, const DepthMap* hint, PointMap& vertices,
                         PointMap& normals) const {
  vertices.resize(K.width, K.height);
  normals.resize(K.width, K.height);
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f o_w = T.translation().cast<float>();
  const float inv_vs = 1.0f / vs_;
  // The ray in grid units: g(s) = og + s * dg, s in voxels along the unit direction.
  const Eigen::Vector3f og = (o_w - origin_) * inv_vs;
  const Eigen::Vector3f lo = Eigen::Vector3f::Zero();
  const Eigen::Vector3f hi = Eigen::Vector3f::Constant(static_cast<float>(n_ - 1) - 1e-3f);
  const float mu_vox = mu_ * inv_vs;
  const bool use_hint = hint && hint->width == K.width && hint->height == K.height;
  tbb::parallel_for(tbb::blocked_range<int>(0, K.height), [&](const tbb::blocked_range<int>& r) {
    for (int v = r.begin(); v < r.end(); ++v) {
      Eigen::Vector3f* vrow = vertices.row(v);
      Eigen::Vector3f* nrow = normals.row(v);
      for (int u = 0; u < K.width; ++u) {
        vrow[u] = invalidPoint();
        nrow[u] = invalidPoint();
        const Eigen::Vector3f ray_c((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0f);
        const float ray_len = ray_c.norm();
        const Eigen::Vector3f dg = R * (ray_c / ray_len);
        float s0 = 0, s1 = 1e9f;
        if (!clipRay(og, dg, lo, hi, s0, s1)) continue;
        if (use_hint) {
          // The surface was just integrated along this ray near the measured
          // depth; pixels without a measurement are left out (the next
          // frame's ICP needs the model where this frame saw it).
          const float h = (*hint)(u, v);
          if (!(h > 0)) continue;
          const float sh = h * ray_len * inv_vs;
          s0 = std::max(s0, sh - 1.5f * mu_vox);
          s1 = std::min(s1, sh + 1.5f * mu_vox);
          if (s0 >= s1) continue;
        }
        float s = s0;
        float f_prev = 0, s_prev = 0;
        bool have_prev = false;
        while (s < s1) {
          const Eigen::Vector3f g = og + dg * s;
          float f;
          if (!sampleGrid(g, f)) {
            have_prev = false;
            const int bx = static_cast<int>(g.x() + 0.5f) / kBrick;
            const int by = static_cast<int>(g.y() + 0.5f) / kBrick;
            const int bz = static_cast<int>(g.z() + 0.5f) / kBrick;
            if (bx >= 0 && by >= 0 && bz >= 0 && bx < nb_ && by < nb_ && bz < nb_ &&
                !brickObserved(bx, by, bz)) {
              // Jump to where the ray leaves this unobserved brick.
              const Eigen::Vector3f blo(bx * kBrick - 0.5f, by * kBrick - 0.5f, bz * kBrick - 0.5f);
              const Eigen::Vector3f bhi = blo + Eigen::Vector3f::Constant(kBrick);
              float e0 = -1e9f, e1 = 1e9f;
              if (clipRay(og, dg, blo, bhi, e0, e1) && e1 > s) {
                s = e1 + 0.01f;
                continue;
              }
            }
            s += 1.0f;
            continue;
          }
          if (have_prev && f_prev > 0 && f < 0) {
            const float sz = refineZeroCrossing(s_prev, f_prev, s, f);
            const Eigen::Vector3f gz = og + dg * sz;
            float fxp, fxm, fyp, fym, fzp, fzm;
            if (sampleGrid(gz + Eigen::Vector3f(1, 0, 0), fxp) &&
                sampleGrid(gz - Eigen::Vector3f(1, 0, 0), fxm) &&
                sampleGrid(gz + Eigen::Vector3f(0, 1, 0), fyp) &&
                sampleGrid(gz - Eigen::Vector3f(0, 1, 0), fym) &&
                sampleGrid(gz + Eigen::Vector3f(0, 0, 1), fzp) &&
                sampleGrid(gz - Eigen::Vector3f(0, 0, 1), fzm)) {
              const Eigen::Vector3f grad(fxp - fxm, fyp - fym, fzp - fzm);
              const float gn = grad.norm();
              if (gn > 1e-6f) {
                vrow[u] = origin_ + gz * vs_;
                nrow[u] = grad / gn;
              }
            }
            break;
          }
          if (have_prev && f_prev < 0 && f > 0) break;  // left a back face: not visible
          f_prev = f;
          s_prev = s;
          have_prev = true;
          s += std::max(1.0f, raycastStep(f, mu_vox, 1.0f));
        }
      }
    }
  });
}

void TsdfVolume::exportGrid(std::vector<float>& sdf_m, std::vector<std::uint8_t>& valid,
                            Eigen::Vector3i& dims, Eigen::Vector3d& grid_origin) const {
  Eigen::Vector3i bmin = Eigen::Vector3i::Constant(nb_), bmax = Eigen::Vector3i::Constant(-1);
  for (int bz = 0; bz < nb_; ++bz)
    for (int by = 0; by < nb_; ++by)
      for (int bx = 0; bx < nb_; ++bx)
        if (brickObserved(bx, by, bz)) {
          bmin = bmin.cwiseMin(Eigen::Vector3i(bx, by, bz));
          bmax = bmax.cwiseMax(Eigen::Vector3i(bx, by, bz));
        }
  if (bmax.x() < 0) {
    dims.setZero();
    sdf_m.clear();
    valid.clear();
    grid_origin = origin_.cast<double>();
    return;
  }
  const Eigen::Vector3i v0 = bmin * kBrick;
  dims = (bmax - bmin + Eigen::Vector3i::Ones()) * kBrick;
  grid_origin = origin_.cast<double>() + v0.cast<double>() * static_cast<double>(vs_);
  const std::size_t total = static_cast<std::size_t>(dims.x()) * dims.y() * dims.z();
  sdf_m.assign(total, 0.0f);
  valid.assign(total, 0);
  tbb::parallel_for(0, dims.z(), [&](int z) {
    for (int y = 0; y < dims.y(); ++y) {
      for (int x = 0; x < dims.x(); ++x) {
        const Voxel& vx = voxel(v0.x() + x, v0.y() + y, v0.z() + z);
        const std::size_t i =
            static_cast<std::size_t>(x) + dims.x() * (y + static_cast<std::size_t>(dims.y()) * z);
        sdf_m[i] = decodeTsdf(vx.tsdf) * mu_;
        valid[i] = vx.weight > 0 ? 1 : 0;
      }
    }
  });
}

}  // namespace headscan::fusion
