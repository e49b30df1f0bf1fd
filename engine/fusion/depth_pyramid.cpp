#include "engine/fusion/depth_pyramid.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace headscan::fusion {

int depthToMetres(const DepthImage& raw, DepthMap& out) {
  out.resize(raw.width(), raw.height());
  const float scale = static_cast<float>(1.0 / raw.units_per_metre);
  const float lo = static_cast<float>(raw.intrinsics.min_depth_m);
  const float hi = static_cast<float>(raw.intrinsics.max_depth_m);
  const std::size_t count = std::min(raw.data.size(), out.data.size());
  // In parallel: a serial pass over the frame is time that the second core
  // waits through (every frame).
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, count, 8192), 0,
      [&](const tbb::blocked_range<std::size_t>& r, int valid) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const float d = raw.data[i] * scale;
          const bool ok = d >= lo && d <= hi && raw.data[i] != 0;
          out.data[i] = ok ? d : 0.0f;
          valid += ok;
        }
        return valid;
      },
      [](int a, int b) { return a + b; });
}

void removeDepthEdges(const DepthMap& in, float jump_per_m, DepthMap& out, float keep_smooth,
                      bool near_side_only, float near_min_gap, DepthMap* strict) {
  out.resize(in.width, in.height);
  if (strict) strict->resize(in.width, in.height);
  const int W = in.width, H = in.height;
  if (!(jump_per_m > 0)) {
    std::copy(in.data.begin(), in.data.end(), out.data.begin());
    if (strict) std::copy(in.data.begin(), in.data.end(), strict->data.begin());
    return;
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, H), [&](const tbb::blocked_range<int>& rows) {
    for (int v = rows.begin(); v < rows.end(); ++v) {
      const float* r = in.row(v);
      float* o = out.row(v);
      float* so = strict ? strict->row(v) : nullptr;
      for (int u = 0; u < W; ++u) {
        const float d = r[u];
        o[u] = d;
        if (so) so[u] = d;
        if (!(d > 0)) continue;
        const float lim = jump_per_m * d;
        const float tol = keep_smooth * lim;
        const float gap = near_min_gap * lim;
        // A missing neighbour is no edge: holes come from grazing angles and
        // range limits, and the surface next to them is fine.
        const auto jumps = [&](float n) { return n > 0 && std::fabs(n - d) > lim; };
        const auto at = [&](int uu, int vv) {
          return uu >= 0 && vv >= 0 && uu < W && vv < H ? in.row(vv)[uu] : 0.0f;
        };
        // d continued by its own surface on side s of an axis: two pixels
        // there, no jump, on one line with d.
        const auto line = [&](int du, int dv, int s) {
          const float c1 = at(u + s * du, v + s * dv), c2 = at(u + 2 * s * du, v + 2 * s * dv);
          if (!(c1 > 0) || !(c2 > 0) || jumps(c1)) return false;
          return std::fabs(d - (2.0f * c1 - c2)) <= tol;
        };
        // Per axis: 0 no jump, 1 kept by the far side's line, -1 dropped,
        // 2 (near_side_only) a jump to a farther pixel on both sides.
        const auto axis = [&](int du, int dv) {
          const float a = at(u - du, v - dv), b = at(u + du, v + dv);
          const bool ja = jumps(a), jb = jumps(b);
          if (!ja && !jb) return 0;
          if (!(tol > 0)) return -1;
          if (near_side_only) {
            // The far side of a step is no measurement of the surface behind
            // it alone: a ray a pixel off the rim (lateral blur) measures the
            // background along a line of sight that passes through the
            // occluder, and fusing it carves the occluder's rim. A mix lies
            // behind the near surface too.
            if ((ja && a < d) || (jb && b < d)) return -1;
            // In front of a near background a mix (uniform between the two
            // depths) passes the line test too often to be told from the rim.
            if ((ja && a - d < gap) || (jb && b - d < gap)) return -1;
            // The rim's outermost pixel, background on both sides (the top
            // of a crown whose neighbours' rays missed it): judged on the
            // other axis.
            if (ja && jb) return 2;
          } else if (ja && jb) {
            return -1;
          }
          return line(du, dv, ja ? 1 : -1) ? 1 : -1;
        };
        const int ax = axis(1, 0), ay = axis(0, 1);
        if (so && (ax != 0 || ay != 0)) so[u] = 0.0f;
        if (ax < 0 || ay < 0) {
          o[u] = 0.0f;
        } else if (ax == 2 || ay == 2) {
          // Nearer than the pixels across its jumps: kept only when its own
          // surface continues it along the other axis.
          const int du = ax == 2 ? 0 : 1, dv = ax == 2 ? 1 : 0;
          const int other = ax == 2 ? ay : ax;
          if (!(other == 1 || (other == 0 && (line(du, dv, 1) || line(du, dv, -1))))) o[u] = 0.0f;
        }
      }
    }
  });
}

namespace {

// The filter's weights, once per call: spatial weights of the (2r+1)^2
// window and range weights from a table in 0.1-sigma steps (no exp per
// neighbour: 25 exps a pixel cost more than the whole filter).
struct BilateralWeights {
  static constexpr int kTable = 31;  // 0 .. 3 sigma
  int r = 0;
  int side = 0;
  std::array<float, 17 * 17> spatial{};
  // Padded to 32 so that a gather of index kTable stays inside.
  alignas(32) std::array<float, 32> range{};
  float to_index = 0;

  explicit BilateralWeights(const FilterParams& params) {
    r = params.radius_px;
    side = 2 * r + 1;
    const float ss = static_cast<float>(params.sigma_space_px);
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        spatial[(dy + r) * side + dx + r] = std::exp(-(dx * dx + dy * dy) / (2 * ss * ss));
    for (int i = 0; i <= kTable; ++i) {
      const float x = i / 10.0f;
      range[i] = i == kTable ? 0.0f : std::exp(-0.5f * x * x);
    }
    to_index = 10.0f / static_cast<float>(params.sigma_depth_m);
  }
};

// One output pixel: the reference arithmetic that the vector path repeats
// lane by lane (same operations in the same order, so the same bits).
inline float bilateralPixel(const DepthMap& in, const BilateralWeights& bw, int u, int v) {
  const float d0 = in.row(v)[u];
  if (!(d0 > 0)) return 0.0f;
  const int r = bw.r, W = in.width, H = in.height;
  float sw = 0, sd = 0;
  const int y0 = std::max(0, v - r), y1 = std::min(H - 1, v + r);
  const int x0 = std::max(0, u - r), x1 = std::min(W - 1, u + r);
  for (int y = y0; y <= y1; ++y) {
    const float* nrow = in.row(y);
    const float* srow = bw.spatial.data() + (y - v + r) * bw.side + r - u;
    for (int x = x0; x <= x1; ++x) {
      const float d = nrow[x];
      // Clamped as a float first: the index stays in the table for any depth.
      const int idx = static_cast<int>(
          std::min(static_cast<float>(BilateralWeights::kTable), std::fabs(d - d0) * bw.to_index));
      const float w = d > 0 ? srow[x] * bw.range[idx] : 0.0f;
      sw += w;
      sd += w * d;
    }
  }
  return sd / sw;
}

#if defined(__x86_64__) && defined(__GNUC__)
#define HEADSCAN_BILATERAL_AVX2 1
// Pixels [u0, u1) of row v, 8 at a time, all at least r from every border
// (so every window is whole, as in bilateralPixel's interior). The table
// lookup is a gather: without one the filter cannot be vectorised, and the
// scalar loop cost about 8 ms of processor time a frame. No FMA: each
// product is rounded before its sum, as in the scalar code (-ffp-contract
// is off in ISO C++ mode).
__attribute__((target("avx2"))) void bilateralRowAvx2(const DepthMap& in,
                                                      const BilateralWeights& bw, int v, int u0,
                                                      int u1, float* orow) {
  const int r = bw.r;
  const __m256 sign = _mm256_set1_ps(-0.0f);
  const __m256 zero = _mm256_setzero_ps();
  const __m256 to_index = _mm256_set1_ps(bw.to_index);
  const __m256 last = _mm256_set1_ps(static_cast<float>(BilateralWeights::kTable));
  const float* irow = in.row(v);
  for (int u = u0; u < u1; u += 8) {
    const __m256 d0 = _mm256_loadu_ps(irow + u);
    __m256 sw = zero, sd = zero;
    for (int dy = -r; dy <= r; ++dy) {
      const float* nrow = in.row(v + dy) + u;
      const float* srow = bw.spatial.data() + (dy + r) * bw.side + r;
      for (int dx = -r; dx <= r; ++dx) {
        const __m256 d = _mm256_loadu_ps(nrow + dx);
        const __m256 diff = _mm256_andnot_ps(sign, _mm256_sub_ps(d, d0));
        const __m256i idx = _mm256_cvttps_epi32(_mm256_min_ps(_mm256_mul_ps(diff, to_index), last));
        const __m256 rw = _mm256_i32gather_ps(bw.range.data(), idx, 4);
        __m256 w = _mm256_mul_ps(_mm256_set1_ps(srow[dx]), rw);
        w = _mm256_and_ps(w, _mm256_cmp_ps(d, zero, _CMP_GT_OQ));
        sw = _mm256_add_ps(sw, w);
        sd = _mm256_add_ps(sd, _mm256_mul_ps(w, d));
      }
    }
    // Pixels without a measurement stay 0 (their 0 / 0 is discarded).
    const __m256 out = _mm256_and_ps(_mm256_div_ps(sd, sw), _mm256_cmp_ps(d0, zero, _CMP_GT_OQ));
    _mm256_storeu_ps(orow + u, out);
  }
}
#endif

}  // namespace

void bilateralFilter(const DepthMap& in, const FilterParams& params, DepthMap& out,
                     bool vectorised) {
  out.resize(in.width, in.height);
  const BilateralWeights bw(params);
  const int r = bw.r;
  const int W = in.width, H = in.height;
#ifdef HEADSCAN_BILATERAL_AVX2
  static const bool has_avx2 = __builtin_cpu_supports("avx2");
  const bool simd = vectorised && has_avx2;
#else
  const bool simd = false;
  (void)vectorised;
#endif
  tbb::parallel_for(tbb::blocked_range<int>(0, H), [&](const tbb::blocked_range<int>& rows) {
    for (int v = rows.begin(); v < rows.end(); ++v) {
      float* orow = out.row(v);
      int u = 0;
#ifdef HEADSCAN_BILATERAL_AVX2
      if (simd && v >= r && v + r < H && W >= 2 * r + 8) {
        for (; u < r; ++u)
          orow[u] = bilateralPixel(in, bw, u, v);
        const int u1 = r + (W - 2 * r) / 8 * 8;
        bilateralRowAvx2(in, bw, v, r, u1, orow);
        u = u1;
      }
#endif
      for (; u < W; ++u)
        orow[u] = bilateralPixel(in, bw, u, v);
    }
  });
}

void halveDepth(const DepthMap& in, float sigma_depth_m, DepthMap& out) {
  out.resize(in.width / 2, in.height / 2);
  const float max_diff = 3 * sigma_depth_m;
  tbb::parallel_for(tbb::blocked_range<int>(0, out.height),
                    [&](const tbb::blocked_range<int>& rows) {
                      for (int v = rows.begin(); v < rows.end(); ++v) {
                        for (int u = 0; u < out.width; ++u) {
                          const float c[4] = {in(2 * u, 2 * v), in(2 * u + 1, 2 * v),
                                              in(2 * u, 2 * v + 1), in(2 * u + 1, 2 * v + 1)};
                          float ref = 0;
                          for (float d : c)
                            if (d > 0) {
                              ref = d;
                              break;
                            }
                          float sum = 0;
                          int cnt = 0;
                          for (float d : c)
                            if (d > 0 && std::fabs(d - ref) <= max_diff) {
                              sum += d;
                              ++cnt;
                            }
                          out(u, v) = cnt ? sum / cnt : 0.0f;
                        }
                      }
                    });
}

void computeVertexMap(const DepthMap& depth, const PinholeF& K, PointMap& vertices) {
  vertices.resize(depth.width, depth.height);
  const float ifx = 1.0f / K.fx, ify = 1.0f / K.fy;
  tbb::parallel_for(
      tbb::blocked_range<int>(0, depth.height), [&](const tbb::blocked_range<int>& rows) {
        for (int v = rows.begin(); v < rows.end(); ++v) {
          const float* drow = depth.row(v);
          Eigen::Vector3f* vrow = vertices.row(v);
          for (int u = 0; u < depth.width; ++u) {
            const float d = drow[u];
            vrow[u] = d > 0 ? Eigen::Vector3f((u - K.cx) * ifx * d, (v - K.cy) * ify * d, d)
                            : invalidPoint();
          }
        }
      });
}

void computeNormalMap(const PointMap& V, float max_jump_m, PointMap& normals) {
  normals.resize(V.width, V.height);
  tbb::parallel_for(tbb::blocked_range<int>(0, V.height), [&](const tbb::blocked_range<int>& rows) {
    for (int v = rows.begin(); v < rows.end(); ++v) {
      Eigen::Vector3f* nrow = normals.row(v);
      for (int u = 0; u < V.width; ++u) {
        nrow[u] = invalidPoint();
        if (u < 1 || v < 1 || u + 1 >= V.width || v + 1 >= V.height) continue;
        const Eigen::Vector3f& p = V(u, v);
        const Eigen::Vector3f& px = V(u + 1, v);
        const Eigen::Vector3f& mx = V(u - 1, v);
        const Eigen::Vector3f& py = V(u, v + 1);
        const Eigen::Vector3f& my = V(u, v - 1);
        if (!isValid(p) || !isValid(px) || !isValid(py) || !isValid(mx) || !isValid(my)) continue;
        if (std::fabs(px.z() - p.z()) > max_jump_m || std::fabs(py.z() - p.z()) > max_jump_m ||
            std::fabs(mx.z() - p.z()) > max_jump_m || std::fabs(my.z() - p.z()) > max_jump_m)
          continue;
        Eigen::Vector3f n = (px - mx).cross(py - my);
        const float len = n.norm();
        if (len < 1e-12f) continue;
        n /= len;
        if (n.dot(p) > 0) n = -n;
        nrow[u] = n;
      }
    }
  });
}

void DepthPyramid::build(const CameraIntrinsics& intrinsics, int level_count, float sigma_depth_m) {
  levels = std::clamp(level_count, 1, kMaxLevels);
  for (int l = 0; l < levels; ++l) {
    camera[l] = PinholeF::from(intrinsics.downsampled(l));
    if (l > 0) halveDepth(depth[l - 1], sigma_depth_m, depth[l]);
    computeVertexMap(depth[l], camera[l], vertices[l]);
    // A depth edge: a step of more than 4 cm between neighbours (doubling per level).
    computeNormalMap(vertices[l], 0.04f * static_cast<float>(1 << l), normals[l]);
  }
}

}  // namespace headscan::fusion
