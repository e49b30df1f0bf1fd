#pragma once
// Reproducible random numbers for the simulator. Everything is derived from
// the user's seed by hashing (SplitMix64 finaliser), so the same seed gives
// the same session byte for byte whatever the number of threads: a pixel's
// noise depends on (seed, frame, pixel, draw), never on the order in which
// threads reach it. Box-Muller is done here rather than with
// std::normal_distribution, whose output differs between standard libraries.

#include <cmath>
#include <cstdint>

namespace headscan::sim {

inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

inline std::uint64_t hashKey(std::uint64_t a, std::uint64_t b, std::uint64_t c = 0,
                             std::uint64_t d = 0) {
  return mix64(mix64(mix64(mix64(a) ^ b) ^ c) ^ d);
}

/// Uniform in (0, 1), never 0 (safe for log).
inline double uniformFromBits(std::uint64_t bits) {
  return (static_cast<double>(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

/// A standard normal from a key (one Box-Muller draw from two hashes).
inline double normalFromKey(std::uint64_t key) {
  const double u1 = uniformFromBits(mix64(key));
  const double u2 = uniformFromBits(mix64(key ^ 0xD1B54A32D192ED03ull));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

/// Per-pixel draws: one key per pixel and frame, then cheap derived draws.
/// Float Box-Muller (logf, sqrtf, sincosf) is accurate to float precision,
/// far finer than any noise it feeds, and several times faster per pixel.
struct PixelDraws {
  std::uint64_t key;
  explicit PixelDraws(std::uint64_t frame_key, std::uint64_t pixel)
      : key(mix64(frame_key ^ (pixel * 0xD6E8FEB86659FD93ull))) {}
  float uniform(std::uint64_t draw) const {
    // 24 random bits, centred in their cell so the result is never 0 or 1.
    return (static_cast<float>(mix64(key + draw * 0x9E3779B97F4A7C15ull) >> 40) + 0.5f) *
           (1.0f / 16777216.0f);
  }
  /// Two independent standard normals from draws `draw` and `draw + 1`.
  void normalPair(std::uint64_t draw, float& a, float& b) const {
    const float r = std::sqrt(-2.0f * std::log(uniform(draw)));
    const float phi = 6.2831853f * uniform(draw + 1);
    a = r * std::cos(phi);
    b = r * std::sin(phi);
  }
  float normal(std::uint64_t draw) const {
    return std::sqrt(-2.0f * std::log(uniform(draw))) * std::cos(6.2831853f * uniform(draw + 1));
  }
};

/// A sequential generator for the robot and IMU (one stream per purpose).
class Rng {
 public:
  explicit Rng(std::uint64_t seed, std::uint64_t stream) : state_(hashKey(seed, stream, 0x5EED)) {}
  std::uint64_t bits() { return mix64(state_ += 0x9E3779B97F4A7C15ull); }
  double uniform() { return uniformFromBits(bits()); }
  double normal() {
    if (haveSpare_) {
      haveSpare_ = false;
      return spare_;
    }
    const double u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(6.283185307179586 * u2);
    haveSpare_ = true;
    return r * std::cos(6.283185307179586 * u2);
  }

 private:
  std::uint64_t state_;
  double spare_ = 0;
  bool haveSpare_ = false;
};

}  // namespace headscan::sim
