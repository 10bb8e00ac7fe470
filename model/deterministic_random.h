#pragma once
// A small deterministic generator (splitmix64) for the phantoms: they must be the same bytes
// everywhere, which the standard library's distributions do not promise.
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

namespace tc {

class DeterministicRandom {
 public:
  explicit DeterministicRandom(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo = 0.0, double hi = 1.0) { return lo + (hi - lo) * (static_cast<double>(next() >> 11) * 0x1.0p-53); }
  glm::dvec3 unitVector() {
    const double z = uniform(-1, 1), phi = uniform(0, 6.283185307179586), r = std::sqrt(1 - z * z);
    return {r * std::cos(phi), r * std::sin(phi), z};
  }

 private:
  std::uint64_t s_;
};

}  // namespace tc
