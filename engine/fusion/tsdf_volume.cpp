#include "engine/fusion/tsdf_volume.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <sys/mman.h>
#include <unistd.h>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <new>

#include "engine/core/error.h"

namespace headscan::fusion {

namespace detail {
namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
std::size_t mappedBytes(std::size_t bytes) {
  const std::size_t unit =
      bytes >= kHugePage ? kHugePage : static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  return (std::max<std::size_t>(bytes, 1) + unit - 1) / unit * unit;
}
}  // namespace

void* allocateVoxelMemory(std::size_t bytes) {
  const std::size_t len = mappedBytes(bytes);
  if (len < kHugePage) {
    void* p = mmap(nullptr, len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    return p;
  }
  // Map one huge page more than needed and trim both ends to a 2 MiB
  // boundary: the kernel backs only aligned 2 MiB ranges with huge pages.
  void* raw =
      mmap(nullptr, len + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (start + kHugePage - 1) / kHugePage * kHugePage;
  if (aligned > start) munmap(raw, aligned - start);
  const std::uintptr_t tail = aligned + len, end = start + len + kHugePage;
  if (end > tail) munmap(reinterpret_cast<void*>(tail), end - tail);
  void* p = reinterpret_cast<void*>(aligned);
  // Only a hint: where the kernel has no huge pages (or THP is off) the
  // memory is ordinary and everything works the same, a little slower.
  madvise(p, len, MADV_HUGEPAGE);
  return p;
}

void freeVoxelMemory(void* p, std::size_t bytes) {
  if (p) munmap(p, mappedBytes(bytes));
}
}  // namespace detail

TsdfVolume::TsdfVolume(const VolumeParams& params, const TsdfOptions& options)
    : params_(params), options_(options) {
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
  std::fill(near_.begin(), near_.end(), NearVoxel{});
  frame_bricks_.clear();
}

std::size_t TsdfVolume::memoryBytes() const {
  return voxels_.size() * sizeof(Voxel) + near_.capacity() * sizeof(NearVoxel) +
         observed_.size() * 2 + frame_bricks_.capacity() * sizeof(int);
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
          const std::uint16_t* wrow = pixel_weight_.data() + static_cast<std::size_t>(v) * K.width;
          for (int u = 0; u < K.width; u += kStride) {
            const float d = drow[u];
            if (!(d > 0) || wrow[u] == 0) continue;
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

void TsdfVolume::computePixelWeights(const DepthMap& depth, const PinholeF& K) {
  const std::size_t n = static_cast<std::size_t>(K.width) * K.height;
  if (pixel_weight_.size() != n) {
    // Once per image size, never per frame.
    pixel_weight_.assign(n, 0);
    pixel_cos_.assign(n, 1.0f);
  }
  const int W = K.width, H = K.height;
  if (!options_.incidence_weighting) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 8192),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i < r.end(); ++i) {
                          pixel_weight_[i] = depth.data[i] > 0 ? kWeightUnit : 0;
                          pixel_cos_[i] = 1.0f;
                        }
                      });
    return;
  }
  const int r = std::max(1, options_.normal_radius_px);
  const float cos_max = static_cast<float>(std::cos(options_.max_incidence_deg * M_PI / 180.0));
  const float ifx = 1.0f / K.fx, ify = 1.0f / K.fy;
  // The noise term's angle factor g^2 = (theta / (pi/2 - theta))^2 of
  // incidenceWeight as a table over cos(theta) (no acos per pixel).
  constexpr int kTable = 256;
  std::array<float, kTable + 1> g2{};
  for (int i = 0; i <= kTable; ++i) {
    const float theta = std::acos(static_cast<float>(i) / kTable);
    const float g = theta / std::max(1e-3f, 1.5707963f - theta);
    g2[i] = g * g;
  }
  constexpr float kCos75 = 0.258819f;
  tbb::parallel_for(tbb::blocked_range<int>(0, H), [&](const tbb::blocked_range<int>& rows) {
    for (int v = rows.begin(); v < rows.end(); ++v) {
      const float* drow = depth.row(v);
      const float* up = depth.row(std::max(0, v - r));
      const float* dn = depth.row(std::min(H - 1, v + r));
      const bool has_up = v - r >= 0, has_dn = v + r < H;
      std::uint16_t* wrow = pixel_weight_.data() + static_cast<std::size_t>(v) * W;
      float* crow = pixel_cos_.data() + static_cast<std::size_t>(v) * W;
      const float ry = (v - K.cy) * ify;
      for (int u = 0; u < W; ++u) {
        wrow[u] = 0;
        crow[u] = 1.0f;
        const float d = drow[u];
        if (!(d > 0)) continue;
        // A neighbour belongs to the same surface when its depth is within
        // 5 % a pixel of offset (a surface at 80 degrees climbs about that).
        const float lim = 0.05f * d * static_cast<float>(r);
        const auto same = [&](float e) { return e > 0 && std::fabs(e - d) < lim; };
        // Depth derivatives per pixel: central where both neighbours are on
        // the surface, one sided next to a hole or an edge.
        const auto slope = [&](bool in0, float d0, bool in1, float d1, float& out) {
          const bool ok0 = in0 && same(d0), ok1 = in1 && same(d1);
          if (ok0 && ok1)
            out = (d1 - d0) / (2.0f * r);
          else if (ok1)
            out = (d1 - d) / r;
          else if (ok0)
            out = (d - d0) / r;
          else
            return false;
          return true;
        };
        float zu, zv;
        if (!slope(u - r >= 0, u - r >= 0 ? drow[u - r] : 0.0f, u + r < W,
                   u + r < W ? drow[u + r] : 0.0f, zu) ||
            !slope(has_up, up[u], has_dn, dn[u], zv)) {
          // No neighbour on its surface in one direction: a lone return,
          // mostly where grazing incidence dropped the pixels round it (the
          // crown seen from the side). Fused as a 75-degree measurement
          // rather than dropped: dropping them opened the crown (igea,
          // truth to reconstruction 10.8 -> 17.0 mm).
          wrow[u] = static_cast<std::uint16_t>(std::clamp(
              static_cast<int>(roundNearest(incidenceWeight(d, 1.3089969f) * kWeightUnit)), 1,
              kWeightUnit));
          crow[u] = kCos75;
          continue;
        }
        // For a pinhole camera the normal of z(u, v) is, up to scale,
        // n = (-fx z_u, -fy z_v, fx z_u rx + fy z_v ry + z) with the ray
        // r = (rx, ry, 1), and n . r = z: cos(theta) = z / (|n| |r|).
        const float rx = (u - K.cx) * ifx;
        const float a = K.fx * zu, b = K.fy * zv;
        const float c3 = a * rx + b * ry + d;
        const float c = d / std::sqrt((a * a + b * b + c3 * c3) * (rx * rx + ry * ry + 1.0f));
        if (!(c >= cos_max)) continue;
        // incidenceWeight(d, theta) with the table's g^2.
        const float base = 1.5f - 0.5f * d + 0.3f * d * d;
        const float sig =
            base + 0.1f * d * std::sqrt(d) * g2[static_cast<int>(std::min(1.0f, c) * kTable)];
        const float w = (base * base) / (sig * sig);
        wrow[u] = static_cast<std::uint16_t>(
            std::clamp(static_cast<int>(roundNearest(w * kWeightUnit)), 1, kWeightUnit));
        crow[u] = c;
      }
    }
  });
}

namespace {

#if defined(__x86_64__) && defined(__GNUC__)
#define HEADSCAN_INTEGRATE_AVX2 1
bool haveAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

// The pixels (v W + u, or -1 where the voxel is behind the camera or
// projects outside the image) of the 8 voxels row + i dx, i = 0..7, with
// the scalar loop's operations lane by lane: no FMA (each product rounded,
// as in the scalar code), cvtps rounds to nearest even as lrintf does. Where
// a lane's coordinate is out of int's range or NaN, the scalar loop's
// lrintf-then-int would wrap differently from cvtps: false, and that row is
// left to the scalar loop (it does not happen for voxels in front of a
// camera that is outside the voxel's plane).
__attribute__((target("avx2"))) bool projectBrickRowAvx2(const Eigen::Vector3f& row,
                                                         const Eigen::Vector3f& dx,
                                                         const PinholeF& K, int* pixels) {
  const __m256 lane = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 x =
      _mm256_add_ps(_mm256_set1_ps(row.x()), _mm256_mul_ps(_mm256_set1_ps(dx.x()), lane));
  const __m256 y =
      _mm256_add_ps(_mm256_set1_ps(row.y()), _mm256_mul_ps(_mm256_set1_ps(dx.y()), lane));
  const __m256 z =
      _mm256_add_ps(_mm256_set1_ps(row.z()), _mm256_mul_ps(_mm256_set1_ps(dx.z()), lane));
  // The scalar loop skips z <= 0: "not less or equal" keeps what it keeps.
  const __m256 front = _mm256_cmp_ps(z, _mm256_setzero_ps(), _CMP_NLE_UQ);
  const __m256 inv_z = _mm256_div_ps(_mm256_set1_ps(1.0f), z);
  const __m256 uf = _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(_mm256_set1_ps(K.fx), x), inv_z),
                                  _mm256_set1_ps(K.cx));
  const __m256 vf = _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(_mm256_set1_ps(K.fy), y), inv_z),
                                  _mm256_set1_ps(K.cy));
  const __m256 abs_mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  const __m256 lim = _mm256_set1_ps(2147483648.0f);
  const __m256 big = _mm256_or_ps(_mm256_cmp_ps(_mm256_and_ps(uf, abs_mask), lim, _CMP_NLT_UQ),
                                  _mm256_cmp_ps(_mm256_and_ps(vf, abs_mask), lim, _CMP_NLT_UQ));
  if (_mm256_movemask_ps(_mm256_and_ps(front, big)) != 0) return false;
  const __m256i u = _mm256_cvtps_epi32(uf), v = _mm256_cvtps_epi32(vf);
  const __m256i minus1 = _mm256_set1_epi32(-1);
  const __m256i in_u = _mm256_and_si256(_mm256_cmpgt_epi32(u, minus1),
                                        _mm256_cmpgt_epi32(_mm256_set1_epi32(K.width), u));
  const __m256i in_v = _mm256_and_si256(_mm256_cmpgt_epi32(v, minus1),
                                        _mm256_cmpgt_epi32(_mm256_set1_epi32(K.height), v));
  const __m256i keep = _mm256_and_si256(_mm256_castps_si256(front), _mm256_and_si256(in_u, in_v));
  const __m256i pix = _mm256_add_epi32(_mm256_mullo_epi32(v, _mm256_set1_epi32(K.width)), u);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(pixels), _mm256_blendv_epi8(minus1, pix, keep));
  return true;
}
#endif

}  // namespace

void TsdfVolume::weighRims(const DepthMap& depth, const DepthMap& strict, float rim_weight) {
  const std::size_t n = std::min(depth.data.size(), pixel_weight_.size());
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, 8192), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          if (pixel_weight_[i] == 0 || strict.data[i] > 0) continue;
          pixel_weight_[i] =
              static_cast<std::uint16_t>(std::max(1L, std::lround(pixel_weight_[i] * rim_weight)));
        }
      });
}

void TsdfVolume::integrate(const DepthMap& depth, const PinholeF& K, const Pose& T,
                           const DepthMap* strict, float rim_weight) {
  if (strict && (strict->width != depth.width || strict->height != depth.height))
    throw InputError(std::string("TSDF integration"),
                     "the strict depth map is " + std::to_string(strict->width) + " x " +
                         std::to_string(strict->height) + ", the depth map " +
                         std::to_string(depth.width) + " x " + std::to_string(depth.height));
  if (!(rim_weight > 0.0f && rim_weight <= 1.0f))
    throw InputError(std::string("TSDF integration"),
                     "rim weight " + std::to_string(rim_weight) + " is not in (0, 1]");
  const bool track_near = options_.mesh_near_voxels > 0;
  // Once, when the option first asks for it: never per frame.
  if (track_near && near_.size() != voxels_.size()) near_.assign(voxels_.size(), NearVoxel{});
  computePixelWeights(depth, K);
  if (strict && rim_weight < 1.0f) weighRims(depth, *strict, rim_weight);
  markBricks(depth, K, T);
  // Camera coordinates of voxel centres: p_c = R^T (origin + vs * i - t).
  const Eigen::Matrix3f Rt = T.linear().transpose().cast<float>();
  const Eigen::Vector3f tc = -(Rt * T.translation().cast<float>());
  const Eigen::Vector3f dx = Rt.col(0) * vs_, dy = Rt.col(1) * vs_, dz = Rt.col(2) * vs_;
  const Eigen::Vector3f base = Rt * origin_ + tc;
  const float inv_mu = 1.0f / mu_;
  const auto max_w = static_cast<std::uint16_t>(
      std::min<long>(65535L, static_cast<long>(params_.max_weight) * kWeightUnit));
  const bool p2p = options_.point_to_plane;
  const std::uint16_t* pw = pixel_weight_.data();
  const float* pc_cos = pixel_cos_.data();
  const int W = K.width, H = K.height;
  const float* dep = depth.data.data();
  const int nb = nb_;
  Voxel* vox = voxels_.data();
  NearVoxel* near = track_near ? near_.data() : nullptr;
  const float near_m = static_cast<float>(options_.mesh_near_voxels) * vs_;
  // Camera axes in world coordinates (rows of R^T): the world direction of
  // a camera-frame ray pc is R pc.
  const Eigen::Matrix3f Rw = T.linear().cast<float>();
#ifdef HEADSCAN_INTEGRATE_AVX2
  const bool simd = options_.vectorised && haveAvx2();
#endif
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, frame_bricks_.size(), 4),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t bi = r.begin(); bi < r.end(); ++bi) {
          const int b = frame_bricks_[bi];
          const int bx = b % nb, by = (b / nb) % nb, bz = b / (nb * nb);
          const int x0 = bx * kBrick, y0 = by * kBrick, z0 = bz * kBrick;
          // The brick's voxels are contiguous (index()): x, then y, then z.
          const std::size_t brick0 = static_cast<std::size_t>(b) << 9;
          Voxel* bvox = vox + brick0;
          NearVoxel* bnear = near ? near + brick0 : nullptr;
          int local = 0;
          for (int z = z0; z < z0 + kBrick; ++z) {
            for (int y = y0; y < y0 + kBrick; ++y, local += kBrick) {
              const Eigen::Vector3f row = base + dx * static_cast<float>(x0) +
                                          dy * static_cast<float>(y) + dz * static_cast<float>(z);
              int pixels[kBrick];
#ifdef HEADSCAN_INTEGRATE_AVX2
              const bool projected = simd && projectBrickRowAvx2(row, dx, K, pixels);
#else
              const bool projected = false;
#endif
              for (int i = 0; i < kBrick; ++i) {
                const Eigen::Vector3f pc = row + dx * static_cast<float>(i);
                std::size_t pix;
                if (projected) {
                  if (pixels[i] < 0) continue;
                  pix = static_cast<std::size_t>(pixels[i]);
                } else {
                  if (pc.z() <= 0) continue;
                  const float inv_z = 1.0f / pc.z();
                  const int u = static_cast<int>(roundNearest(K.fx * pc.x() * inv_z + K.cx));
                  const int v = static_cast<int>(roundNearest(K.fy * pc.y() * inv_z + K.cy));
                  if (u < 0 || v < 0 || u >= W || v >= H) continue;
                  pix = static_cast<std::size_t>(v) * W + u;
                }
                const float d = dep[pix];
                if (!(d > 0) || pw[pix] == 0) continue;
                float f;
                const float sdf = p2p ? (d - pc.z()) * pc_cos[pix] : d - pc.z();
                if (!tsdfSample(sdf, inv_mu, f)) continue;
                Voxel& cell = bvox[local + i];
                cell = updateVoxel(cell, f, max_w, pw[pix]);
                // One brick per task, so no other thread writes this record.
                if (bnear && std::fabs(sdf) <= near_m) {
                  NearVoxel& c = bnear[local + i];
                  if (c.hits == 255) continue;
                  ++c.hits;
                  // The mean ray of the first 32 near samples: enough to tell
                  // front from back, and most near samples then cost one add.
                  if (c.hits <= 32) {
                    const Eigen::Vector3f dw = Rw * (pc * (127.0f / pc.norm()));
                    const float a = 1.0f / static_cast<float>(c.hits);
                    for (int k = 0; k < 3; ++k)
                      c.dir[k] = static_cast<std::int8_t>(roundNearest(
                          std::clamp(c.dir[k] + a * (dw[k] - c.dir[k]), -127.0f, 127.0f)));
                  }
                }
              }
            }
          }
        }
      });
}

Eigen::Vector3f TsdfVolume::nearViewDirection(int x, int y, int z) const {
  if (near_.empty()) return Eigen::Vector3f::Zero();
  const NearVoxel& c = near_[index(x, y, z)];
  return Eigen::Vector3f(c.dir[0], c.dir[1], c.dir[2]) * (1.0f / 127.0f);
}

namespace {

// std::floor, exactly, for |x| < 2^31 (grid coordinates): std::floor is a
// library call without SSE4.1. Outside that range (and for NaN) the result
// is INT_MIN, which every caller's bounds check rejects, as it rejected
// std::floor's value cast to int.
[[gnu::always_inline]] inline int floorToInt(float x) {
#if defined(__x86_64__)
  const int i = _mm_cvttss_si32(_mm_set_ss(x));
  return i - (x < static_cast<float>(i) ? 1 : 0);
#else
  return static_cast<int>(std::floor(x));
#endif
}

// The voxel (x, y, z) of a brick-major volume (TsdfVolume::index).
[[gnu::always_inline]] inline const Voxel* voxelAt(const Voxel* voxels, int nb, int x, int y,
                                                   int z) {
  const std::size_t brick =
      static_cast<std::size_t>(x >> 3) +
      static_cast<std::size_t>(nb) *
          (static_cast<std::size_t>(y >> 3) + static_cast<std::size_t>(nb) * (z >> 3));
  return voxels + (brick << 9) + ((x & 7) | ((y & 7) << 3) | ((z & 7) << 6));
}

// Trilinear TSDF at grid point g of a brick-major volume of n^3 voxels, nb
// bricks a side; false where a corner was never observed or outside.
// Inlined into the raycast's march, which calls it 7 times or more a pixel.
[[gnu::always_inline]] inline bool sampleBrickGrid(const Voxel* voxels, int n, int nb,
                                                   const Eigen::Vector3f& g, float& f) {
  const int x = floorToInt(g.x()), y = floorToInt(g.y()), z = floorToInt(g.z());
  if (x < 0 || y < 0 || z < 0 || x >= n - 1 || y >= n - 1 || z >= n - 1) return false;
  const Voxel* c[8];
  c[0] = voxelAt(voxels, nb, x, y, z);
  if ((x & 7) != 7 && (y & 7) != 7 && (z & 7) != 7) {
    // All 8 corners in one brick (343 of 512 cells).
    c[1] = c[0] + 1;
    c[2] = c[0] + 8;
    c[3] = c[0] + 9;
    c[4] = c[0] + 64;
    c[5] = c[0] + 65;
    c[6] = c[0] + 72;
    c[7] = c[0] + 73;
  } else {
    c[1] = voxelAt(voxels, nb, x + 1, y, z);
    c[2] = voxelAt(voxels, nb, x, y + 1, z);
    c[3] = voxelAt(voxels, nb, x + 1, y + 1, z);
    c[4] = voxelAt(voxels, nb, x, y, z + 1);
    c[5] = voxelAt(voxels, nb, x + 1, y, z + 1);
    c[6] = voxelAt(voxels, nb, x, y + 1, z + 1);
    c[7] = voxelAt(voxels, nb, x + 1, y + 1, z + 1);
  }
  float v[8];
  for (int i = 0; i < 8; ++i) {
    if (c[i]->weight == 0) return false;
    v[i] = decodeTsdf(c[i]->tsdf);
  }
  f = trilinear(v, g.x() - static_cast<float>(x), g.y() - static_cast<float>(y),
                g.z() - static_cast<float>(z));
  return true;
}

}  // namespace

bool TsdfVolume::sampleGrid(const Eigen::Vector3f& g, float& f) const {
  return sampleBrickGrid(voxels_.data(), n_, nb_, g, f);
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
  const Voxel* vox = voxels_.data();
  const int n = n_, nb = nb_;
  constexpr float kMargin = 0.01f;  // voxels
  const auto insideWithMargin = [&](const Eigen::Vector3f& g) {
    return g.x() >= lo.x() + kMargin && g.y() >= lo.y() + kMargin && g.z() >= lo.z() + kMargin &&
           g.x() <= hi.x() - kMargin && g.y() <= hi.y() - kMargin && g.z() <= hi.z() - kMargin;
  };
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
        if (use_hint) {
          // The surface was just integrated along this ray near the measured
          // depth; pixels without a measurement are left out (the next
          // frame's ICP needs the model where this frame saw it).
          const float h = (*hint)(u, v);
          if (!(h > 0)) continue;
          const float sh = h * ray_len * inv_vs;
          const float a = sh - 1.5f * mu_vox, b = sh + 1.5f * mu_vox;
          if (a >= 0 && insideWithMargin(og + dg * a) && insideWithMargin(og + dg * b)) {
            // Both ends inside the volume (nearly every pixel): clipping to
            // the volume's box cannot shorten [a, b], so it is skipped; the
            // margin is far above the clip's rounding, so s0, s1 are the
            // same bits as with the clip.
            s0 = a;
            s1 = b;
          } else {
            if (!clipRay(og, dg, lo, hi, s0, s1)) continue;
            s0 = std::max(s0, a);
            s1 = std::min(s1, b);
            if (s0 >= s1) continue;
          }
        } else if (!clipRay(og, dg, lo, hi, s0, s1)) {
          continue;
        }
        float s = s0;
        float f_prev = 0, s_prev = 0;
        bool have_prev = false;
        while (s < s1) {
          const Eigen::Vector3f g = og + dg * s;
          float f;
          if (!sampleBrickGrid(vox, n, nb, g, f)) {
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
            if (sampleBrickGrid(vox, n, nb, gz + Eigen::Vector3f(1, 0, 0), fxp) &&
                sampleBrickGrid(vox, n, nb, gz - Eigen::Vector3f(1, 0, 0), fxm) &&
                sampleBrickGrid(vox, n, nb, gz + Eigen::Vector3f(0, 1, 0), fyp) &&
                sampleBrickGrid(vox, n, nb, gz - Eigen::Vector3f(0, 1, 0), fym) &&
                sampleBrickGrid(vox, n, nb, gz + Eigen::Vector3f(0, 0, 1), fzp) &&
                sampleBrickGrid(vox, n, nb, gz - Eigen::Vector3f(0, 0, 1), fzm)) {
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
  const int min_w =
      std::max(1, static_cast<int>(std::ceil(options_.mesh_min_weight * kWeightUnit - 1e-6)));
  tbb::parallel_for(0, dims.z(), [&](int z) {
    for (int y = 0; y < dims.y(); ++y) {
      for (int x = 0; x < dims.x(); ++x) {
        const Voxel& vx = voxel(v0.x() + x, v0.y() + y, v0.z() + z);
        const std::size_t i =
            static_cast<std::size_t>(x) + dims.x() * (y + static_cast<std::size_t>(dims.y()) * z);
        sdf_m[i] = decodeTsdf(vx.tsdf) * mu_;
        valid[i] = vx.weight >= min_w ? 1 : 0;
      }
    }
  });
  if (options_.mesh_near_voxels > 0) {
    // Keep a voxel only when a measured-near voxel lies in its 3 x 3 x 3
    // neighbourhood: then every cell with a measured-near corner keeps all
    // 8 corners. With the direction test that voxel's mean ray must also
    // meet the surface here (the TSDF gradient, pointing to free space) from
    // the front. Read straight from near_ (the whole volume), so voxels just
    // outside the exported box count too; judged on the unchanged mask.
    const int need = std::max(1, options_.mesh_min_near_samples);
    const bool by_dir = options_.mesh_max_view_angle_deg > 0;
    const float cos_view =
        static_cast<float>(std::cos(options_.mesh_max_view_angle_deg * M_PI / 180.0));
    const std::vector<std::uint8_t> was = valid;
    const int nx = dims.x(), ny = dims.y(), nz = dims.z();
    const std::size_t sy = static_cast<std::size_t>(nx), sz = sy * ny;
    tbb::parallel_for(0, nz, [&](int z) {
      const int gz = v0.z() + z;
      for (int y = 0; y < ny; ++y) {
        const int gy = v0.y() + y;
        for (int x = 0; x < nx; ++x) {
          const std::size_t i = x + sy * y + sz * z;
          if (!was[i]) continue;
          const int gx = v0.x() + x;
          // The surface normal here, when the TSDF has a gradient (none in
          // flat carved space, where any near voxel will do).
          Eigen::Vector3f g = Eigen::Vector3f::Zero();
          if (by_dir) {
            const int c[3] = {x, y, z};
            const int lim[3] = {nx, ny, nz};
            const std::size_t st[3] = {1, sy, sz};
            for (int a = 0; a < 3; ++a) {
              const bool lo = c[a] > 0 && was[i - st[a]];
              const bool hi = c[a] + 1 < lim[a] && was[i + st[a]];
              if (lo && hi)
                g[a] = 0.5f * (sdf_m[i + st[a]] - sdf_m[i - st[a]]);
              else if (hi)
                g[a] = sdf_m[i + st[a]] - sdf_m[i];
              else if (lo)
                g[a] = sdf_m[i] - sdf_m[i - st[a]];
            }
          }
          const float gn = g.norm();
          const bool judge = by_dir && gn > 0.1f * vs_;
          bool found = false;
          for (int c = std::max(0, gz - 1); c <= std::min(n_ - 1, gz + 1) && !found; ++c)
            for (int b = std::max(0, gy - 1); b <= std::min(n_ - 1, gy + 1) && !found; ++b)
              for (int a = std::max(0, gx - 1); a <= std::min(n_ - 1, gx + 1); ++a) {
                const NearVoxel& nv = near_[index(a, b, c)];
                if (nv.hits < need) continue;
                if (judge) {
                  const Eigen::Vector3f d(nv.dir[0], nv.dir[1], nv.dir[2]);
                  const float dn = d.norm();
                  // The ray runs against the normal: -d . g >= cos |d| |g|.
                  if (!(dn > 0) || -d.dot(g) < cos_view * dn * gn) continue;
                }
                found = true;
                break;
              }
          if (!found) valid[i] = 0;
        }
      }
    });
  }
  if (!(options_.mesh_max_gradient > 0)) return;
  // Steep crossings out (TsdfOptions::mesh_max_gradient), judged on the
  // unchanged mask so the order of voxels does not matter.
  const std::vector<std::uint8_t> was = valid;
  const float band = 1.5f * vs_;
  const float gmax2 = static_cast<float>(options_.mesh_max_gradient * options_.mesh_max_gradient);
  const int nx = dims.x(), ny = dims.y(), nz = dims.z();
  const std::size_t sx = 1, sy = static_cast<std::size_t>(nx), sz = sy * ny;
  tbb::parallel_for(0, nz, [&](int z) {
    for (int y = 0; y < ny; ++y) {
      for (int x = 0; x < nx; ++x) {
        const std::size_t i = x + sy * y + sz * z;
        if (!was[i] || std::fabs(sdf_m[i]) > band) continue;
        const int c[3] = {x, y, z};
        const int n[3] = {nx, ny, nz};
        const std::size_t st[3] = {sx, sy, sz};
        float g2 = 0;
        for (int a = 0; a < 3; ++a) {
          const bool lo = c[a] > 0 && was[i - st[a]], hi = c[a] + 1 < n[a] && was[i + st[a]];
          float g = 0;
          if (lo && hi)
            g = (sdf_m[i + st[a]] - sdf_m[i - st[a]]) * 0.5f;
          else if (hi)
            g = sdf_m[i + st[a]] - sdf_m[i];
          else if (lo)
            g = sdf_m[i] - sdf_m[i - st[a]];
          g2 += g * g;
        }
        if (g2 > gmax2 * vs_ * vs_) valid[i] = 0;
      }
    }
  });
}

}  // namespace headscan::fusion
