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
