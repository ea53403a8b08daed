// The project's one seeded random source (simulator noise and variations, fault injection,
// test data and fixtures): splitmix64, uniform on the OPEN interval (0, 1), Box-Muller normals.
// Its bits are the same on every platform, unlike the std::*_distribution outputs (their
// algorithms are implementation-defined). Pure, header-only, no heap.
#pragma once

#include <cmath>
#include <cstdint>

namespace incontact {

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}

  // splitmix64 (Steele, Lea, Flood, OOPSLA 2014): 64 random bits per call.
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in (0, 1): the top 53 bits of next(), at the centre of their 2^-53 bin, so never
  // exactly 0 (a logarithm of it is finite) nor 1.
  double uniform() { return (static_cast<double>(next() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi] (next() modulo the range: for small ranges the bias is ~2^-60).
  int integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }
  // Standard normal: Box-Muller, the cosine branch, two uniforms per draw.
  double normal() {
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace incontact
