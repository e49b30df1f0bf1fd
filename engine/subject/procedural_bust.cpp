// The procedural bust as a signed distance function built from ellipsoids,
// capsules and round cones joined by smooth unions and carved by smooth
// subtractions (Inigo Quilez's distance-function catalogue and polynomial
// smooth minimum), then meshed by marching cubes.
//
// Everything is modelled for a reference head of 0.23 m chin to crown and
// scaled as a whole. Symmetric parts are modelled once, for x >= 0, and
// evaluated at (|x|, y, z). A seed other than 0 varies proportions by a few
// per cent; the result is then rescaled about the base so that its chin to
// crown is exactly `head_height_m` again (measured on the function itself).
//
// Meshing evaluates the function on a coarse grid first and only refines the
// coarse cells the surface can pass through: a 1-Lipschitz bound says a cell
// whose corner is farther from the surface than the cell's diagonal holds no
// surface, and its fine samples take the coarse values (right sign, which is
// all marching cubes needs away from the surface).

#include "engine/subject/procedural_bust.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <sys/mman.h>
#include <cstdlib>
#include <new>

#include "engine/core/error.h"
#include "engine/meshing/marching_cubes.h"

namespace headscan {

namespace {

using V3 = Eigen::Vector3d;

// ---- distance primitives ---------------------------------------------------

/// Ellipsoid bound (Quilez): exact on the surface, a close estimate near it.
double ellipsoid(const V3& p, const V3& r) {
  const double k0 = (p.array() / r.array()).matrix().norm();
  const double k1 = (p.array() / (r.array() * r.array())).matrix().norm();
  if (k1 == 0.0) return -r.minCoeff();
  return k0 * (k0 - 1.0) / k1;
}

double sphere(const V3& p, double r) {
  return p.norm() - r;
}

double capsule(const V3& p, const V3& a, const V3& b, double r) {
  const V3 pa = p - a, ba = b - a;
  const double h = std::clamp(pa.dot(ba) / ba.squaredNorm(), 0.0, 1.0);
  return (pa - ba * h).norm() - r;
}

/// A cone with rounded ends of radius r1 at a and r2 at b (Quilez's round cone).
double roundCone(const V3& p, const V3& a, const V3& b, double r1, double r2) {
  const V3 ba = b - a;
  const double l2 = ba.squaredNorm();
  const double rr = r1 - r2;
  const double a2 = l2 - rr * rr;
  const double il2 = 1.0 / l2;
  const V3 pa = p - a;
  const double y = pa.dot(ba);
  const double z = y - l2;
  const double x2 = (pa * l2 - ba * y).squaredNorm();
  const double y2 = y * y * l2;
  const double z2 = z * z * l2;
  const double k = (rr > 0 ? 1.0 : -1.0) * rr * rr * x2;
  if ((z > 0 ? 1.0 : -1.0) * a2 * z2 > k) return std::sqrt(x2 + z2) * il2 - r2;
  if ((y > 0 ? 1.0 : -1.0) * a2 * y2 < k) return std::sqrt(x2 + y2) * il2 - r1;
  return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - r1;
}

/// Polynomial smooth minimum with blend radius k (Quilez).
double smin(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}
/// Smooth subtraction of b from a.
double ssub(double a, double b, double k) {
  return -smin(-a, b, k);
}

// ---- the shape ---------------------------------------------------------------

/// A deterministic value in [-1, 1] for (seed, slot), the same on every
/// platform (splitmix64), unlike the standard distributions.
double variation(std::uint32_t seed, int slot) {
  if (seed == 0) return 0.0;
  std::uint64_t z = (static_cast<std::uint64_t>(seed) << 32) + static_cast<std::uint64_t>(slot) +
                    0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) / double(1ull << 52) * 2.0 - 1.0;
}

/// Proportions of one subject, reference units (metres for a 0.23 m head).
struct Shape {
  double cranium_width = 1, cranium_length = 1, face_width = 1, jaw_width = 1, chin = 1;
  double nose_length = 1, nose_width = 1, eye_spacing = 1, lips = 1, ears = 1;
  double neck = 1, shoulders = 1, brow = 1;
  bool shoulders_on = true;
  // Height of the base in model units: 0 under the chest; with the head and
  // neck only, the neck is cut 8 to 9 cm below the chin.
  double base_z = 0.0;
  V3 ear_centre = V3(0.075, -0.012, 0.332);
  Eigen::Matrix3d ear_frame = Eigen::Matrix3d::Identity();  // world to ear axes
  double scale = 1.0;  // reference units to metres, chin to crown calibrated
};

Shape makeShape(const BustParams& params) {
  Shape s;
  auto vary = [&](int slot, double amount) { return 1.0 + amount * variation(params.seed, slot); };
  s.cranium_width = vary(1, 0.05);
  s.cranium_length = vary(2, 0.04);
  s.face_width = vary(3, 0.06);
  s.jaw_width = vary(4, 0.10);
  s.chin = vary(5, 0.15);
  s.nose_length = vary(6, 0.15);
  s.nose_width = vary(7, 0.15);
  s.eye_spacing = vary(8, 0.06);
  s.lips = vary(9, 0.20);
  s.ears = vary(10, 0.12);
  s.neck = vary(11, 0.10);
  s.shoulders = vary(12, 0.08);
  s.brow = vary(13, 0.25);
  s.shoulders_on = params.shoulders;
  s.base_z = params.shoulders ? 0.0 : 0.13;
  s.ear_centre = V3(0.075 * s.cranium_width, -0.012, 0.332);
  // Turned 20 degrees out at the back, leaning back 15 degrees.
  s.ear_frame = (Eigen::AngleAxisd(-0.26, V3::UnitX()) * Eigen::AngleAxisd(0.35, V3::UnitZ()))
                    .toRotationMatrix();
  return s;
}

/// Distance from p to the box [lo, hi] (0 inside): a lower bound of the
/// distance to anything inside the box.
double boxDistance(const V3& p, const V3& lo, const V3& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
}

/// Whether a group of features inside the sphere (centre, radius) can change
/// the current distance d when it joins with blend radii up to k: a union
/// needs a member closer than d + k, a carving one closer than k - d, and
/// every member is at least |p - centre| - radius away.
bool groupMatters(const V3& p, const V3& centre, double radius, double d, double k) {
  return (p - centre).norm() - radius < std::abs(d) + k;
}

/// The head alone (cranium, face, ears), reference units.
double headDistance(const Shape& s, const V3& p) {
  const V3 q(std::abs(p.x()), p.y(), p.z());
  const double cw = s.cranium_width, cl = s.cranium_length, fw = s.face_width;

  // Cranium, with a fuller forehead and the occiput behind.
  double d = ellipsoid(p - V3(0, -0.012, 0.345), V3(0.074 * cw, 0.097 * cl, 0.100));
  d = smin(d, ellipsoid(p - V3(0, 0.030, 0.362), V3(0.064 * cw, 0.062, 0.066)), 0.03);
  d = smin(d, ellipsoid(p - V3(0, -0.052 * cl, 0.325), V3(0.064 * cw, 0.058, 0.066)), 0.03);
  // Temples a little flatter than the skull's widest part.
  d = ssub(d, ellipsoid(q - V3(0.083 * cw, 0.055, 0.345), V3(0.014, 0.03, 0.03)), 0.02);

  // Midface (maxilla and cheeks) and cheekbones.
  d = smin(d, ellipsoid(p - V3(0, 0.038, 0.298), V3(0.056 * fw, 0.056, 0.060)), 0.028);
  d = smin(d, ellipsoid(q - V3(0.049 * fw, 0.054, 0.318), V3(0.018, 0.022, 0.012)), 0.016);

  // Jaw from the angles below the ears to the chin, and the chin itself.
  const double jw = s.jaw_width;
  d = smin(d, capsule(q, V3(0.050 * jw, -0.006, 0.262), V3(0.017 * jw, 0.074, 0.233), 0.0125),
           0.022);
  d = smin(d,
           ellipsoid(p - V3(0, 0.076 + 0.004 * (s.chin - 1), 0.237),
                     V3(0.021 * jw, 0.017 * s.chin, 0.021)),
           0.018);
  // Cheeks between the cheekbones and the jaw.
  d = smin(d, ellipsoid(q - V3(0.036 * fw, 0.052, 0.282), V3(0.019, 0.028, 0.028)), 0.018);

  // Brow ridge over the eyes.
  const double es = s.eye_spacing;
  d = smin(d, capsule(q, V3(0.0, 0.083, 0.362), V3(0.045 * es, 0.072, 0.364), 0.009 * s.brow),
           0.014);

  // Eye sockets carved, eyeballs set in them, a fold of upper lid over each.
  const V3 eye(0.032 * es, 0.0725, 0.340);
  if (groupMatters(q, V3(eye.x(), 0.085, eye.z()), 0.03, d, 0.01)) {
    d = ssub(d, ellipsoid(q - V3(eye.x(), 0.093, eye.z()), V3(0.020, 0.019, 0.0140)), 0.01);
    d = smin(d, sphere(q - eye, 0.0125), 0.003);
    d = smin(d,
             capsule(q, V3(eye.x() - 0.009, eye.y() + 0.006, eye.z() + 0.0085),
                     V3(eye.x() + 0.009, eye.y() + 0.004, eye.z() + 0.0085), 0.0022),
             0.004);
  }

  // Nose: bridge to tip as a round cone, wings beside the tip, nostrils under.
  const double nl = s.nose_length, nw = s.nose_width;
  const V3 root(0, 0.084, 0.344);
  const V3 tip(0, 0.084 + 0.029 * nl, 0.344 - 0.047 * nl);
  if (groupMatters(p, 0.5 * (root + tip), 0.05, d, 0.012)) {
    d = smin(d, roundCone(p, root, tip, 0.0075 * nw, 0.0100 * nw), 0.012);
    d = smin(d,
             ellipsoid(q - V3(0.0135 * nw, tip.y() - 0.014, tip.z() - 0.005),
                       V3(0.008 * nw, 0.009, 0.007)),
             0.008);
    d = ssub(d,
             ellipsoid(q - V3(0.0072 * nw, tip.y() - 0.008, tip.z() - 0.0105),
                       V3(0.0033 * nw, 0.005, 0.003)),
             0.002);
  }

  // Lips, and the line of the mouth between them.
  const double lp = s.lips;
  if (groupMatters(p, V3(0, 0.09, 0.263), 0.035, d, 0.007)) {
    d = smin(d, ellipsoid(p - V3(0, 0.091, 0.270), V3(0.0215, 0.0085 * lp, 0.006 * lp)), 0.007);
    d = smin(d, ellipsoid(p - V3(0, 0.088, 0.2575), V3(0.019, 0.0095 * lp, 0.007 * lp)), 0.007);
    d = ssub(d, ellipsoid(p - V3(0, 0.099, 0.2638), V3(0.022, 0.012, 0.0014)), 0.0015);
  }

  // Ears: an upright oval turned out at the back, the concha hollowed out of
  // its outer face.
  const double ea = s.ears;
  if (groupMatters(q, s.ear_centre, 0.045, d, 0.008)) {
    const V3 e = s.ear_frame * (q - s.ear_centre);
    double ear = ellipsoid(e, V3(0.009, 0.017 * ea, 0.031 * ea));
    // The lobe below, the deep concha by the ear hole, the shallower fossa above it.
    ear =
        smin(ear, ellipsoid(e - V3(-0.001, 0.002, -0.025 * ea), V3(0.006, 0.009 * ea, 0.009 * ea)),
             0.006);
    ear = ssub(ear, ellipsoid(e - V3(0.008, 0.003, -0.006 * ea), V3(0.005, 0.009 * ea, 0.011 * ea)),
               0.003);
    ear =
        ssub(ear, ellipsoid(e - V3(0.0085, -0.001, 0.010 * ea), V3(0.0035, 0.008 * ea, 0.010 * ea)),
             0.003);
    d = smin(d, ear, 0.008);
  }
  return d;
}

/// Neck, shoulders and upper chest, reference units.
double bodyDistance(const Shape& s, const V3& p) {
  const V3 q(std::abs(p.x()), p.y(), p.z());
  const double n = s.neck;
  // Neck: slightly elliptical, leaning forward a little; without shoulders it
  // runs down through the base, which cuts it flat.
  const V3 pn(p.x() / n, p.y() / (1.06 * n), p.z());
  const double neckBottom = s.shoulders_on ? 0.10 : -0.06;
  double d = capsule(pn, V3(0, -0.018 / 1.06, neckBottom), V3(0, -0.012 / 1.06, 0.30), 0.047) * n;
  if (!s.shoulders_on) return d;
  const double sw = s.shoulders;
  // Everything below is inside this box (widths scaled by sw).
  const double lb = boxDistance(q, V3(0, -0.13, -0.01), V3(0.235 * sw, 0.115, 0.225));
  if (lb > std::abs(d) + 0.045) return d;
  // Chest and back, shoulders with trapezius, deltoids, pectorals.
  double b = ellipsoid(p - V3(0, -0.012, 0.055), V3(0.165 * sw, 0.105, 0.135));
  b = smin(b, capsule(q, V3(0.035, -0.022, 0.165), V3(0.150 * sw, -0.020, 0.150), 0.042), 0.05);
  b = smin(b, sphere(q - V3(0.172 * sw, -0.015, 0.118), 0.050), 0.04);
  // (kept clear of the midline, where mirroring would crease them)
  b = smin(b, ellipsoid(q - V3(0.072 * sw, 0.040, 0.085), V3(0.062, 0.055, 0.060)), 0.04);
  // The arms are cut off where a bust ends.
  b = ssub(b, 0.205 * sw - q.x(), 0.01);
  return smin(d, b, 0.045);
}

double referenceDistance(const Shape& s, const V3& p) {
  // The head lies in this box (for every seed's proportions); far from it
  // the head cannot change the body's distance, and the other way round.
  constexpr double kHeadBlend = 0.018;
  const V3 q(std::abs(p.x()), p.y(), p.z());
  const double headBound = boxDistance(q, V3(0, -0.125, 0.195), V3(0.105, 0.145, 0.465));
  double d;
  if (headBound > 0.02) {
    d = bodyDistance(s, p);
    if (headBound < std::abs(d) + kHeadBlend) d = smin(headDistance(s, p), d, kHeadBlend);
  } else {
    d = smin(headDistance(s, p), bodyDistance(s, p), kHeadBlend);
  }
  return std::max(d, s.base_z - p.z());  // the flat base
}

double shapeDistance(const Shape& s, const V3& p) {
  // The model's base plane z = base_z is the bust frame's z = 0.
  return s.scale * referenceDistance(s, p / s.scale + V3(0, 0, s.base_z));
}

/// Where the surface crosses the vertical line through (x, y) going down from
/// `zTop` (reference units); bisection on the first sign change.
double firstCrossingDown(const Shape& s, double x, double y, double zTop, double zBottom) {
  const double step = 0.0005;
  double prevZ = zTop;
  double prev = referenceDistance(s, V3(x, y, zTop));
  for (double z = zTop - step; z >= zBottom; z -= step) {
    const double d = referenceDistance(s, V3(x, y, z));
    if ((d < 0) != (prev < 0)) {
      double lo = z, hi = prevZ;  // d(lo) and d(hi) differ in sign
      for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        if ((referenceDistance(s, V3(x, y, mid)) < 0) == (d < 0))
          lo = mid;
        else
          hi = mid;
      }
      return 0.5 * (lo + hi);
    }
    prev = d;
    prevZ = z;
  }
  return zBottom;
}

/// The lowest point of the chin: going up from below the jaw, in front of the neck.
double chinBottomZ(const Shape& s, double y) {
  const double step = 0.0005;
  double prevZ = 0.15;
  double prev = referenceDistance(s, V3(0, y, prevZ));
  for (double z = prevZ + step; z < 0.32; z += step) {
    const double d = referenceDistance(s, V3(0, y, z));
    if ((d < 0) != (prev < 0) && d < 0) {
      double lo = prevZ, hi = z;  // outside at lo, inside at hi
      for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (referenceDistance(s, V3(0, y, mid)) < 0)
          hi = mid;
        else
          lo = mid;
      }
      return 0.5 * (lo + hi);
    }
    prev = d;
    prevZ = z;
  }
  return 0.15;
}

constexpr double kReferenceChinY = 0.078;  // the chin column, reference units

struct Calibrated {
  Shape shape;
  double crown_y = 0, crown_z = 0, chin_z = 0;  // reference units, before scaling
};

Calibrated calibrate(const BustParams& params) {
  if (!(params.head_height_m > 0.0) || !std::isfinite(params.head_height_m) ||
      params.head_height_m > 5.0)
    throw InputError(std::string("bust parameters"),
                     "head_height_m must be positive and at most 5 m (got " +
                         std::to_string(params.head_height_m) + ")");
  Calibrated c;
  c.shape = makeShape(params);
  // The crown: the highest surface point on the midline.
  double best = -1;
  for (double y = -0.05; y <= 0.05; y += 0.0025) {
    const double z = firstCrossingDown(c.shape, 0.0, y, 0.6, 0.3);
    if (z > best) {
      best = z;
      c.crown_y = y;
    }
  }
  c.crown_z = best;
  c.chin_z = chinBottomZ(c.shape, kReferenceChinY);
  const double height = c.crown_z - c.chin_z;
  c.shape.scale = params.head_height_m / height;
  return c;
}

/// Calibration costs a few thousand evaluations; callers of the per-point
/// function evaluate many points with the same parameters, so keep the last.
std::shared_ptr<const Calibrated> cachedCalibration(const BustParams& params) {
  static std::mutex mutex;
  static BustParams last;
  static std::shared_ptr<const Calibrated> cached;
  std::lock_guard<std::mutex> lock(mutex);
  if (!cached || last.head_height_m != params.head_height_m || last.seed != params.seed ||
      last.shoulders != params.shoulders) {
    cached = std::make_shared<const Calibrated>(calibrate(params));
    last = params;
  }
  return cached;
}

AxisBox boundsOf(const Shape& s) {
  AxisBox box;
  const double half = s.shoulders_on ? 0.215 * s.shoulders : 0.11;
  box.extend(s.scale * V3(-half, -0.135, 0.0));
  box.extend(s.scale * V3(half, 0.15, 0.47 - s.base_z));
  return box;
}

}  // namespace

double bustSignedDistance(const BustParams& params, const Eigen::Vector3d& p) {
  return shapeDistance(cachedCalibration(params)->shape, p);
}

BustLandmarks bustLandmarks(const BustParams& params) {
  const auto calibrated = cachedCalibration(params);
  const Calibrated& c = *calibrated;
  const Shape& s = c.shape;
  BustLandmarks l;
  l.crown = s.scale * V3(0, c.crown_y, c.crown_z - s.base_z);
  l.chin = s.scale * V3(0, kReferenceChinY, c.chin_z - s.base_z);
  const V3 tip(0, 0.084 + 0.029 * s.nose_length, 0.344 - 0.047 * s.nose_length);
  l.nose_tip = s.scale * V3(0, tip.y() + 0.0105 * s.nose_width, tip.z() - s.base_z);
  l.right_eye = s.scale * V3(0.032 * s.eye_spacing, 0.0725 + 0.0125, 0.340 - s.base_z);
  l.left_eye = s.scale * V3(-0.032 * s.eye_spacing, 0.0725 + 0.0125, 0.340 - s.base_z);
  l.head_height_m = params.head_height_m;
  return l;
}

AxisBox bustBounds(const BustParams& params) {
  return boundsOf(cachedCalibration(params)->shape);
}

namespace {

/// The samples of the grid: never zero-filled (every sample is written by
/// one of the three levels) and, on Linux, in transparent huge pages, so
/// that the 50 to 100 MB of a default bust take a few dozen page faults
/// instead of about 20,000 (start-up of the studio, issue 7).
class SampleBuffer {
 public:
  explicit SampleBuffer(std::size_t n) {
    constexpr std::size_t kHuge = std::size_t(2) << 20;
    bytes_ = (n * sizeof(float) + kHuge - 1) / kHuge * kHuge;
    data_ = static_cast<float*>(std::aligned_alloc(kHuge, bytes_));
    if (!data_) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    madvise(data_, bytes_, MADV_HUGEPAGE);  // advice only: no huge pages is fine
#endif
  }
  ~SampleBuffer() {
    std::free(data_);
  }
  SampleBuffer(const SampleBuffer&) = delete;
  SampleBuffer& operator=(const SampleBuffer&) = delete;
  float* data() {
    return data_;
  }

 private:
  float* data_ = nullptr;
  std::size_t bytes_ = 0;
};

struct LevelContext {
  const Shape& shape;
  V3 origin;
  double voxel;
  Eigen::Vector3i dims;
  float* values;
  const Progress& progress;
  std::atomic<bool>& stop;
  std::atomic<int>& planesDone;
  int totalPlanes;
};

/// One level of the coarse-to-fine sampling: every Step-th sample not
/// already done by the coarser level (Step = 4 evaluates all of its
/// lattice). A sample of a finer level lies at Step from the corners of the
/// coarser cell round it on each axis where it is off the coarser lattice
/// and at 0 on the others, so all its corners are at one distance,
/// Step * sqrt(number of off-lattice axes) voxels. The bound and its sign
/// are taken corner by corner, in the same order and with the same float
/// operations as the per-sample formula |d(x)| >= |d(c)| - |x - c|, so the
/// values (and the mesh) do not depend on how the loops are arranged; Step
/// is a compile-time constant so that the lattice tests are masks, not
/// divisions.
template <int Step>
void sampleLevel(const LevelContext& c) {
  constexpr int kParent = 2 * Step;
  // Band (voxels) inside which a bounded sample is evaluated anyway.
  constexpr double kBandInVoxels = Step == 2 ? 4.0 : Step == 1 ? 1.5 : 0.0;
  const float band = static_cast<float>(kBandInVoxels * c.voxel);
  // Corner distance (metres) by number of off-lattice axes.
  float cornerDistance[4];
  for (int k = 0; k < 4; ++k)
    cornerDistance[k] = static_cast<float>(c.voxel * std::sqrt(double(k * Step * Step)));
  const int nx = c.dims.x(), ny = c.dims.y(), nz = c.dims.z();
  const std::size_t sx = static_cast<std::size_t>(nx);
  const std::size_t sxy = sx * static_cast<std::size_t>(ny);
  float* const values = c.values;
  tbb::parallel_for(tbb::blocked_range<int>(0, nz), [&](const tbb::blocked_range<int>& r) {
    for (int z = r.begin(); z != r.end(); ++z) {
      if (z % Step != 0) continue;
      if (c.stop.load(std::memory_order_relaxed)) return;
      if (c.progress.cancelled()) {
        c.stop = true;
        return;
      }
      const bool zOff = Step < 4 && (z % kParent) != 0;
      const int z0 = z / kParent * kParent;
      const std::size_t zs[2] = {sxy * std::size_t(z0),
                                 sxy * std::size_t(zOff ? z0 + kParent : z0)};
      for (int y = 0; y < ny; y += Step) {
        float* const row = values + sxy * std::size_t(z) + sx * std::size_t(y);
        const double py = c.origin.y() + c.voxel * y;
        const double pz = c.origin.z() + c.voxel * z;
        if constexpr (Step == 4) {
          for (int x = 0; x < nx; x += Step)
            row[x] =
                static_cast<float>(shapeDistance(c.shape, V3(c.origin.x() + c.voxel * x, py, pz)));
          continue;
        }
        const bool yOff = (y % kParent) != 0;
        const int y0 = y / kParent * kParent;
        const std::size_t ys[2] = {sx * std::size_t(y0),
                                   sx * std::size_t(yOff ? y0 + kParent : y0)};
        // The four corner rows, in the order of the per-sample formula
        // (bit 1 of the corner index: y, bit 2: z).
        const float* corner[4];
        for (int k = 0; k < 4; ++k)
          corner[k] = values + zs[(k >> 1) & 1] + ys[k & 1];
        const int offAxesYZ = int(yOff) + int(zOff);
        // On the coarser lattice in y and z, the even x are done already.
        const int xStart = offAxesYZ == 0 ? Step : 0;
        const int xStride = offAxesYZ == 0 ? kParent : Step;
        for (int x = xStart; x < nx; x += xStride) {
          const bool xOff = (x % kParent) != 0;
          const int x0 = x / kParent * kParent;
          const int xs[2] = {x0, xOff ? x0 + kParent : x0};
          const float d = cornerDistance[offAxesYZ + int(xOff)];
          float bound = -1.0f, sign = 1.0f;
          for (int k = 0; k < 8; ++k) {
            const float v = corner[k >> 1][xs[k & 1]];
            const float b = std::abs(v) - d;
            if (b > bound) {
              bound = b;
              sign = v < 0 ? -1.0f : 1.0f;
            }
          }
          row[x] = bound >= band ? sign * bound
                                 : static_cast<float>(shapeDistance(
                                       c.shape, V3(c.origin.x() + c.voxel * x, py, pz)));
        }
      }
      const int done = ++c.planesDone;
      if ((done & 7) == 0) c.progress.report(0.7 * double(done) / c.totalPlanes, "procedural bust");
    }
  });
}

}  // namespace

TriangleMesh makeProceduralBust(const BustParams& params, const Progress& progress) {
  if (!(params.voxel_m > 0.0) || !std::isfinite(params.voxel_m))
    throw InputError(std::string("bust parameters"), "voxel_m must be positive and finite");
  const auto calibrated = cachedCalibration(params);
  const Shape& s = calibrated->shape;
  const double voxel = params.voxel_m;
  const AxisBox box = boundsOf(s);
  // Three samples of margin round the box; z starts below the base so the
  // base is a closed face, half a voxel off the lattice so no sample sits on
  // it. Sizes are rounded up to 4k + 1 samples for the coarse levels.
  const V3 origin = box.min - V3(3 * voxel, 3 * voxel, 3.5 * voxel);
  const V3 extent = box.max + V3::Constant(3 * voxel) - origin;
  Eigen::Vector3i dims = (extent / voxel).array().ceil().cast<int>() + 1;
  for (int a = 0; a < 3; ++a)
    dims[a] = (dims[a] + 2) / 4 * 4 + 1;
  const double samples = double(dims.x()) * dims.y() * dims.z();
  // Values, marching cubes' planes and the mesh: about 6 bytes a sample.
  if (samples > 2.5e8)
    throw InputError(std::string("bust parameters"),
                     "voxel_m " + std::to_string(voxel) + " is too fine for this size (" +
                         std::to_string(static_cast<long long>(samples)) + " samples)");

  // Evaluated coarse to fine: every 4th sample, then every 2nd, then all.
  // A sample whose distance the coarser level's corners bound away from the
  // surface (|d(x)| >= |d(c)| - |x - c|, the function being 1-Lipschitz)
  // keeps that bound, with the corners' sign, instead of being evaluated.
  // Marching cubes reads magnitudes only on edges the surface crosses, whose
  // ends are within a voxel of it and so always evaluated.
  SampleBuffer values(static_cast<std::size_t>(samples));
  std::atomic<bool> stop{false};
  std::atomic<int> planesDone{0};
  const int totalPlanes = dims.z() + (dims.z() + 1) / 2 + (dims.z() - 1) / 4 + 1;
  const LevelContext level{s,        origin, voxel,      dims,       values.data(),
                           progress, stop,   planesDone, totalPlanes};
  sampleLevel<4>(level);
  if (stop) throw Cancelled();
  sampleLevel<2>(level);
  if (stop) throw Cancelled();
  sampleLevel<1>(level);
  if (stop) throw Cancelled();

  ScalarGridView grid;
  grid.dims = dims;
  grid.origin = origin;
  grid.voxel = voxel;
  grid.values = values.data();
  MarchingCubesParams mc;
  mc.compute_normals = false;  // the far samples are only coarse: take normals from the faces
  TriangleMesh mesh = marchingCubes(grid, mc, progress.sub(0.7, 0.95));
  mesh.computeVertexNormals();
  progress.report(1.0, "procedural bust");
  return mesh;
}

}  // namespace headscan
