#include "devices/sim/depth_renderer.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "devices/sim/random.h"
#include "engine/core/error.h"

namespace headscan::sim {

namespace {

constexpr int kTile = 4;  // 4 x 4 pixels = one 16-wide packet

// Keys that separate the independent draws of one pixel.
enum Draw : std::uint64_t {
  kLateral = 1,
  kAxial = 3,
  kFlyChance = 5,
  kFlyMix = 6,
  kWeakReturn = 7
};

void embreeError(void* user, RTCError code, const char* message) {
  auto* last = static_cast<std::string*>(user);
  *last =
      "Embree error " + std::to_string(static_cast<int>(code)) + ": " + (message ? message : "");
}

}  // namespace

struct DepthRenderer::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::string lastError;
  // Per part, per face reflectivity relative to skin; empty: all 1.
  std::vector<std::vector<float>> reflectivity;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

DepthRenderer::DepthRenderer(const Scene& scene, const CameraIntrinsics& intrinsics,
                             const KinectNoiseParams& noise)
    : impl_(std::make_unique<Impl>()), intrinsics_(intrinsics), noise_(noise) {
  if (const std::string why = intrinsics.validate(); !why.empty())
    throw InputError(std::string("intrinsics"), why);
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) throw std::runtime_error("Embree: rtcNewDevice failed");
  rtcSetDeviceErrorFunction(impl_->device, embreeError, &impl_->lastError);
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  for (std::size_t p = 0; p < scene.parts.size(); ++p) {
    const TriangleMesh& m = scene.parts[p].mesh;
    RTCGeometry g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
    auto* f = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.faces.size()));
    if (!v || !f) throw std::runtime_error("Embree: buffer allocation failed: " + impl_->lastError);
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
      for (int k = 0; k < 3; ++k)
        v[3 * i + k] = m.vertices[i][k];
    for (std::size_t i = 0; i < m.faces.size(); ++i)
      for (int k = 0; k < 3; ++k)
        f[3 * i + k] = static_cast<unsigned>(m.faces[i][k]);
    rtcCommitGeometry(g);
    // Geometry IDs are the part indices, so a hit names its part directly.
    rtcAttachGeometryByID(impl_->scene, g, static_cast<unsigned>(p));
    rtcReleaseGeometry(g);
    const auto& refl = scene.parts[p].reflectivity;
    if (!refl.empty() && refl.size() != m.faces.size())
      throw InputError("scene part " + scene.parts[p].name,
                       "reflectivity must have one value per face");
    impl_->reflectivity.push_back(refl);
  }
  rtcCommitScene(impl_->scene);
  if (!impl_->lastError.empty()) throw std::runtime_error(impl_->lastError);
}

DepthRenderer::~DepthRenderer() = default;

double DepthRenderer::trueDepth(const Pose& T, double u, double v) const {
  const CameraIntrinsics& K = intrinsics_;
  const Eigen::Vector3d d = T.linear() * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1);
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(T.translation().x());
  rh.ray.org_y = static_cast<float>(T.translation().y());
  rh.ray.org_z = static_cast<float>(T.translation().z());
  rh.ray.dir_x = static_cast<float>(d.x());
  rh.ray.dir_y = static_cast<float>(d.y());
  rh.ray.dir_z = static_cast<float>(d.z());
  rh.ray.tnear = static_cast<float>(K.min_depth_m);
  rh.ray.tfar = static_cast<float>(K.max_depth_m);
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  // The camera-frame direction has z = 1, so the ray parameter is the depth.
  return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? 0.0 : static_cast<double>(rh.ray.tfar);
}

void DepthRenderer::render(const Pose& T, std::uint64_t seed, std::uint64_t frame_key,
                           RenderBuffers& out) const {
  const CameraIntrinsics& K = intrinsics_;
  const int W = K.width;
  const int H = K.height;
  const std::size_t n = static_cast<std::size_t>(W) * H;
  if (out.depth_m.size() != n) {
    out.depth_m.assign(n, 0.f);
    out.clean_m.assign(n, 0.f);
    out.sigma_m.assign(n, 0.f);
    out.part.assign(n, -1);
    out.face.assign(n, -1);
    out.mixed.assign(n, 0);
  }
  const KinectNoiseParams& nz = noise_;
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f o = T.translation().cast<float>();
  const float cosMax =
      static_cast<float>(std::cos(nz.max_incidence_deg * 3.14159265358979323846 / 180.0));
  const std::uint64_t frameSeed = hashKey(seed, frame_key, 0xD5);
  const float axialScale = static_cast<float>(nz.axial_scale);
  const float minAmp = static_cast<float>(nz.min_relative_amplitude);
  const int tilesX = (W + kTile - 1) / kTile;
  const int tilesY = (H + kTile - 1) / kTile;

  // Pass 1: one ray per pixel (jittered when lateral noise is on); true
  // depth, the axial sigma from range and incidence, dropout at grazing angles.
  tbb::parallel_for(tbb::blocked_range<int>(0, tilesY), [&](const tbb::blocked_range<int>& rows) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    float dirLen[16];
    for (int ty = rows.begin(); ty != rows.end(); ++ty) {
      for (int tx = 0; tx < tilesX; ++tx) {
        for (int k = 0; k < 16; ++k) {
          const int u = tx * kTile + (k & 3);
          const int v = ty * kTile + (k >> 2);
          valid[k] = (u < W && v < H) ? -1 : 0;
          double pu = u;
          double pv = v;
          if (nz.lateral && valid[k]) {
            const PixelDraws draws(frameSeed, static_cast<std::uint64_t>(v) * W + u);
            float nu, nv;
            draws.normalPair(kLateral, nu, nv);
            pu += nz.lateral_sigma_px * nu;
            pv += nz.lateral_sigma_px * nv;
          }
          const Eigen::Vector3f dc(static_cast<float>((pu - K.cx) / K.fx),
                                   static_cast<float>((pv - K.cy) / K.fy), 1.f);
          const Eigen::Vector3f d = R * dc;
          dirLen[k] = dc.norm();
          rh.ray.org_x[k] = o.x();
          rh.ray.org_y[k] = o.y();
          rh.ray.org_z[k] = o.z();
          rh.ray.dir_x[k] = d.x();
          rh.ray.dir_y[k] = d.y();
          rh.ray.dir_z[k] = d.z();
          rh.ray.tnear[k] = static_cast<float>(K.min_depth_m);
          rh.ray.tfar[k] = static_cast<float>(K.max_depth_m);
          rh.ray.time[k] = 0.f;
          rh.ray.mask[k] = 0xFFFFFFFFu;
          rh.ray.id[k] = static_cast<unsigned>(k);
          rh.ray.flags[k] = 0;
          rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, impl_->scene, &ctx, &rh);
        for (int k = 0; k < 16; ++k) {
          if (!valid[k]) continue;
          const int u = tx * kTile + (k & 3);
          const int v = ty * kTile + (k >> 2);
          const std::size_t i = static_cast<std::size_t>(v) * W + u;
          out.part[i] = -1;
          out.face[i] = -1;
          out.clean_m[i] = 0.f;
          out.sigma_m[i] = 0.f;
          if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
          const float z = rh.ray.tfar[k];
          const Eigen::Vector3f ng(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]);
          const Eigen::Vector3f d(rh.ray.dir_x[k], rh.ray.dir_y[k], rh.ray.dir_z[k]);
          const float cosInc = std::abs(ng.dot(d)) / std::max(ng.norm() * d.norm(), 1e-20f);
          if (nz.grazing_dropout && cosInc < cosMax) continue;
          // A weakly reflecting face (dark hair): amplitude k cos(theta)
          // against the confidence threshold, and shot noise 1 / sqrt(k).
          float noiseGain = 1.f;
          const auto& refl = impl_->reflectivity[rh.hit.geomID[k]];
          if (!refl.empty()) {
            const float kr = refl[rh.hit.primID[k]];
            if (kr < 1.f) {
              const float amp = kr * cosInc;
              if (amp < 2 * minAmp) {
                if (amp < minAmp) continue;
                const PixelDraws draws(frameSeed, i);
                if (draws.uniform(kWeakReturn) > (amp - minAmp) / minAmp) continue;
              }
              noiseGain = 1.f / std::sqrt(kr);
            }
          }
          out.clean_m[i] = z;
          out.part[i] = static_cast<std::int32_t>(rh.hit.geomID[k]);
          out.face[i] = static_cast<std::int32_t>(rh.hit.primID[k]);
          if (nz.axial) {
            // kinectAxialSigmaM in float, inlined: this runs for every pixel.
            // sigma is along the ray (a range noise); the image stores z.
            const float theta = std::min(std::acos(std::min(1.f, cosInc)), 1.5697963f);
            const float g = theta / (1.5707963f - theta);
            const float r = z * dirLen[k];
            const float mm = 1.5f - 0.5f * r + 0.3f * r * r + 0.1f * r * std::sqrt(r) * g * g;
            out.sigma_m[i] = noiseGain * axialScale * 1e-3f * mm / dirLen[k];
          }
        }
      }
    }
  });

  // Pass 2: flying pixels, multipath bias, axial noise, quantisation; reads
  // the clean depths of pass 1 only, so the order of rows does not matter.
  const float flyT = static_cast<float>(nz.flying_threshold_m);
  const int mr = std::max(1, nz.multipath_radius_px);
  tbb::parallel_for(tbb::blocked_range<int>(0, H), [&](const tbb::blocked_range<int>& rows) {
    for (int v = rows.begin(); v != rows.end(); ++v) {
      for (int u = 0; u < W; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * W + u;
        const float z0 = out.clean_m[i];
        out.mixed[i] = 0;
        if (z0 <= 0.f) {
          out.depth_m[i] = 0.f;
          continue;
        }
        double z = z0;
        const PixelDraws draws(frameSeed, i);
        if (nz.flying_pixels) {
          // The neighbour across the largest jump: a ToF pixel that straddles
          // an edge integrates both surfaces and reports a depth in between.
          float best = 0.f;
          float zn = 0.f;
          const int du[4] = {1, -1, 0, 0};
          const int dv[4] = {0, 0, 1, -1};
          for (int k = 0; k < 4; ++k) {
            const int uu = u + du[k];
            const int vv = v + dv[k];
            if (uu < 0 || vv < 0 || uu >= W || vv >= H) continue;
            const float zz = out.clean_m[static_cast<std::size_t>(vv) * W + uu];
            if (zz <= 0.f) continue;
            const float jump = std::abs(zz - z0);
            if (jump > best) {
              best = jump;
              zn = zz;
            }
          }
          if (best > flyT && draws.uniform(kFlyChance) < nz.flying_probability) {
            const double a = draws.uniform(kFlyMix);
            z = z0 + a * (zn - z0);
            out.mixed[i] = 1;
          }
        }
        if (nz.multipath && u >= mr && v >= mr && u + mr < W && v + mr < H) {
          // Concavity: how far the pixel lies behind the mean of its four
          // neighbours at radius mr (positive in a corner seen from inside).
          const float a = out.clean_m[i - mr];
          const float b = out.clean_m[i + mr];
          const float c = out.clean_m[i - static_cast<std::size_t>(mr) * W];
          const float d = out.clean_m[i + static_cast<std::size_t>(mr) * W];
          if (a > 0 && b > 0 && c > 0 && d > 0) {
            const double mean = 0.25 * (a + b + c + d);
            const double concave = z0 - mean;
            const double spread =
                std::max({std::abs(a - z0), std::abs(b - z0), std::abs(c - z0), std::abs(d - z0)});
            if (concave > 0 && spread < flyT)
              z += std::min(nz.multipath_gain * concave, nz.multipath_max_m);
          }
        }
        if (nz.axial) z += out.sigma_m[i] * draws.normal(kAxial);
        if (nz.quantise && nz.quantum_m > 0) z = std::round(z / nz.quantum_m) * nz.quantum_m;
        out.depth_m[i] = z > 0 ? static_cast<float>(z) : 0.f;
      }
    }
  });
}

namespace {

// The face of part `part` that pixel k measured cleanly, or -1.
int cleanlyMeasuredFace(const RenderBuffers& b, std::size_t k, int part) {
  if (b.part[k] != part || b.face[k] < 0 || b.mixed[k] || !(b.depth_m[k] > 0)) return -1;
  return b.face[k];
}

std::size_t pixelCount(const RenderBuffers& b) {
  return std::min({b.part.size(), b.face.size(), b.mixed.size(), b.depth_m.size()});
}

}  // namespace

void markCleanlySeenFaces(const RenderBuffers& b, int part, std::vector<std::uint8_t>& seen) {
  for (std::size_t k = 0, n = pixelCount(b); k < n; ++k) {
    const int f = cleanlyMeasuredFace(b, k, part);
    if (f >= 0 && static_cast<std::size_t>(f) < seen.size()) seen[static_cast<std::size_t>(f)] = 1;
  }
}

void countCleanlySeenFaces(const RenderBuffers& b, int part, std::vector<int>& pixels) {
  for (std::size_t k = 0, n = pixelCount(b); k < n; ++k) {
    const int f = cleanlyMeasuredFace(b, k, part);
    if (f >= 0 && static_cast<std::size_t>(f) < pixels.size())
      ++pixels[static_cast<std::size_t>(f)];
  }
}

void DepthRenderer::toDepthImage(const RenderBuffers& b, DepthImage& out) const {
  const std::size_t n = static_cast<std::size_t>(intrinsics_.width) * intrinsics_.height;
  if (out.data.size() != n) out = DepthImage::zeros(intrinsics_, 1000.0);
  out.intrinsics = intrinsics_;
  out.units_per_metre = 1000.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double mm = std::round(b.depth_m[i] * 1000.0);
    out.data[i] = static_cast<std::uint16_t>(std::clamp(mm, 0.0, 65535.0));
  }
}

}  // namespace headscan::sim
