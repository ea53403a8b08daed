// A skill stand-in for session tests: records seeds, and commands a slow descent from the
// seeded pose with a fixed stiffness, or whatever `next` says when set.
#pragma once

#include <optional>

#include "incontact/port/session.hpp"

namespace incontact::port::test {

struct FakeSkill {
  using Scalar = double;
  int seeds = 0;
  int commands = 0;
  int commands_since_seed = 0;
  Pose<double> seeded{};
  Measurement<double> last_measurement{};
  std::optional<ImpedanceCommand<double>> next;

  void seed(const Pose<double>& mirrored) {
    ++seeds;
    seeded = mirrored;
    commands_since_seed = 0;
  }
  ImpedanceCommand<double> command(const Measurement<double>& m) {
    ++commands;
    ++commands_since_seed;
    last_measurement = m;
    if (next) return *next;
    ImpedanceCommand<double> c;
    c.pose = seeded;
    c.pose.position(2) -= 0.001 * commands_since_seed;  // 0.1 m/s at 10 ms
    c.stiffness << 1000, 1000, 1000, 100, 100, 100;
    c.damping.setConstant(0.7);
    c.wrench.setZero();
    return c;
  }
};

}  // namespace incontact::port::test
