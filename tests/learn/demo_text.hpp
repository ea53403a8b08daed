// Synthetic demonstration CSV text (docs/demo-format.md) of a press-like task: approach, press
// down with ~15 N, release, retreat; each demonstration with its own timing and noise.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "synthetic.hpp"

namespace incontact::learn::test {

inline std::string press_demo_csv(std::uint64_t seed, int samples, bool wrench = false) {
  Random rng(seed);
  std::string s = wrench ? "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz\n" : "t,x,y,z,qw,qx,qy,qz,fx,fy,fz\n";
  const double press_begin = 0.4 + 0.05 * rng.uniform(), press_end = 0.7 + 0.05 * rng.uniform();
  char line[320];
  for (int k = 0; k < samples; ++k) {
    const double u = static_cast<double>(k) / (samples - 1);
    const double down = u < press_begin ? u / press_begin : (u < press_end ? 1.0 : 1.0 - (u - press_end) / (1 - press_end));
    const double x = 0.5 + 0.1 * u + 1e-4 * rng.normal();
    const double y = 0.1 * std::sin(3 * u) + 1e-4 * rng.normal();
    const double z = 0.3 - 0.05 * down + 1e-4 * rng.normal();
    const double angle = 0.3 * u + 1e-3 * rng.normal();
    const bool contact = u >= press_begin && u < press_end;
    const double fz = contact ? -15.0 + 0.8 * rng.normal() : 0.1 * rng.normal();
    const double fx = 0.1 * rng.normal();
    const int n = std::snprintf(line, sizeof line, "%.2f,%.6f,%.6f,%.6f,%.9f,%.9f,0,%.9f,%.4f,0,%.4f", 0.01 * k, x,
                                y, z, std::cos(angle / 2), 0.0, std::sin(angle / 2), fx, fz);
    s.append(line, static_cast<std::size_t>(n));
    if (wrench) {
      const int m = std::snprintf(line, sizeof line, ",0,%.4f,0", contact ? 0.5 * fz * 0.1 : 0.0);
      s.append(line, static_cast<std::size_t>(m));
    }
    s += '\n';
  }
  return s;
}

}  // namespace incontact::learn::test
