#pragma once
// The per-voxel and per-sample arithmetic of the TSDF, as small pure inline
// functions. Every loop (integration, raycast, meshing, a later GPU backend)
// calls these and nothing else touches the voxel encoding (InfiniTAM's
// ITMSceneReconstructionEngine_Shared.h habit).
//
// Conventions: the TSDF is positive in front of the surface (free space seen
// by the camera), negative behind it, stored normalised by the truncation
// distance mu into [-1, 1] as int16. A voxel with weight 0 was never observed.

#include <algorithm>
#include <cmath>
#include <cstdint>
#if defined(__x86_64__) || defined(_M_X64)
#include <xmmintrin.h>
#endif

// Forced inline: the raycast calls trilinear 10 or more times a pixel and
// GCC left it out of line, a call each time.
#if defined(__GNUC__)
#define HEADSCAN_KERNEL inline __attribute__((always_inline))
#else
#define HEADSCAN_KERNEL inline
#endif

namespace headscan::fusion {

/// 4 bytes: 256^3 voxels take 64 MiB.
struct Voxel {
  std::int16_t tsdf = kTsdfMax;
  std::uint16_t weight = 0;
  static constexpr std::int16_t kTsdfMax = 32767;
};
static_assert(sizeof(Voxel) == 4, "voxels must stay compact");

/// Rounds to the nearest integer, ties to even: std::lrintf under the default
/// rounding mode, bit for bit (a long, as lrintf gives). std::lrintf itself
/// is a library call here (it may set errno, so GCC does not inline it
/// without -fno-math-errno), and the integration and ICP loops round twice
/// or more per voxel or pixel: the calls cost about a tenth of the
/// integration.
HEADSCAN_KERNEL long roundNearest(float f) {
#if defined(__x86_64__) || defined(_M_X64)
  return _mm_cvtss_si64(_mm_set_ss(f));
#else
  return std::lrintf(f);
#endif
}

HEADSCAN_KERNEL float decodeTsdf(std::int16_t v) {
  return static_cast<float>(v) * (1.0f / 32767.0f);
}
HEADSCAN_KERNEL std::int16_t encodeTsdf(float f) {
  f = std::clamp(f, -1.0f, 1.0f);
  return static_cast<std::int16_t>(roundNearest(f * 32767.0f));
}

/// The signed distance sdf (metres, measured depth minus the voxel's depth
/// along the optical axis) becomes a normalised TSDF sample, or nothing when
/// the voxel lies more than mu behind the measured surface (occluded, unknown).
HEADSCAN_KERNEL bool tsdfSample(float sdf_m, float inv_truncation, float& tsdf) {
  const float f = sdf_m * inv_truncation;
  if (f < -1.0f) return false;
  tsdf = f > 1.0f ? 1.0f : f;
  return true;
}

/// Voxel weights are fixed point: a measurement at normal incidence adds
/// kWeightUnit (one frame), a noisier one less (incidenceWeight).
constexpr int kWeightUnit = 16;

/// The weighted running average of KinectFusion (Newcombe et al. 2011,
/// eq. 11-12; Curless & Levoy 1996) with measurement weight `w` (fixed point,
/// kWeightUnit = one frame at normal incidence) and the weight truncated at
/// W_alpha = `max_weight` (same units): F <- (W F + w f) / (W + w),
/// W <- min(W + w, W_alpha), so that once W reaches W_alpha the average
/// forgets old frames (a moving average, which lets the model follow a
/// moving subject). w = 1 with max_weight in frames is the unweighted form.
HEADSCAN_KERNEL Voxel updateVoxel(Voxel v, float tsdf, std::uint16_t max_weight,
                                  std::uint16_t w = 1) {
  const float W = static_cast<float>(v.weight);
  const float wf = static_cast<float>(w);
  const float f = (decodeTsdf(v.tsdf) * W + tsdf * wf) / (W + wf);
  v.tsdf = encodeTsdf(f);
  v.weight = static_cast<std::uint16_t>(std::min<int>(v.weight + w, max_weight));
  return v;
}

/// The Kinect v2's axial noise relative to normal incidence at the same range,
/// (sigma_z(z, 0) / sigma_z(z, theta))^2, from Fankhauser et al. (ICAR 2015):
/// sigma_z = 1.5 - 0.5 z + 0.3 z^2 + 0.1 z^1.5 theta^2 / (pi/2 - theta)^2 mm
/// (z in metres). The inverse-variance weight of a measurement seen at
/// incidence theta: 1 at 0 degrees, 0.58 at 60, 0.12 at 75 (1 m). `theta_rad`
/// in [0, pi/2); 0 beyond 89 degrees.
inline float incidenceWeight(float z_m, float theta_rad) {
  if (!(theta_rad < 1.553f)) return 0.0f;
  const float g = theta_rad / (1.5707963f - theta_rad);
  const float base = 1.5f - 0.5f * z_m + 0.3f * z_m * z_m;
  const float s = base + 0.1f * z_m * std::sqrt(z_m) * g * g;
  return (base * base) / (s * s);
}

/// Trilinear interpolation of the 8 corners c[0..7] (index bit 0 = +x,
/// bit 1 = +y, bit 2 = +z) at fractions (fx, fy, fz) in [0, 1].
HEADSCAN_KERNEL float trilinear(const float c[8], float fx, float fy, float fz) {
  const float x00 = c[0] + (c[1] - c[0]) * fx;
  const float x10 = c[2] + (c[3] - c[2]) * fx;
  const float x01 = c[4] + (c[5] - c[4]) * fx;
  const float x11 = c[6] + (c[7] - c[6]) * fx;
  const float y0 = x00 + (x10 - x00) * fy;
  const float y1 = x01 + (x11 - x01) * fy;
  return y0 + (y1 - y0) * fz;
}

/// Raycast step (metres along the ray) at a sample whose interpolated
/// normalised TSDF is `tsdf`: far from the surface the TSDF says how far it is
/// at least (times a safety factor, as the TSDF is a projective distance);
/// never less than `min_step_m`, about a voxel, so the zero crossing is
/// bracketed by two samples.
HEADSCAN_KERNEL float raycastStep(float tsdf, float truncation_m, float min_step_m) {
  return std::max(min_step_m, 0.8f * tsdf * truncation_m);
}

/// The zero crossing between samples (t0, f0 > 0) and (t1, f1 < 0) by linear
/// interpolation, exact for a planar surface inside the band.
HEADSCAN_KERNEL float refineZeroCrossing(float t0, float f0, float t1, float f1) {
  return t0 + (t1 - t0) * f0 / (f0 - f1);
}

}  // namespace headscan::fusion
