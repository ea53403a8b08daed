// The scripted kinesthetic demonstrator (`incontact teach`): the robot in gravity compensation
// while a simulated hand applies a wrench at the flange (a spring-damper pulling the TCP along
// a task script). The F/T sensor sits between flange and tool, so it records only the
// tool-environment wrench, as in the paper's Fig. 2.
//
// Button: approach from start_tcp, press down until the click, hold, retreat.
// Handle: approach the lever's grip from above, turn it down to the stop, hold, let it return,
// retreat. Each demonstration draws (seeded) variations: timing per phase +-20%, path (contact
// point and a lateral bulge of a few mm, a small tilt) and force (press speed / depth +-20%);
// optionally a stretch of its whole length and an offset of the F/T sensor (docs/simulator.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "incontact/sim/recording.hpp"
#include "incontact/sim/simulation.hpp"

namespace incontact::sim {

struct TeachOptions {
  double sample_period = 0.01;  // s: the demonstration rate, 100 Hz
  SensorSettings sensor = default_sensor();
  PhysicsSettings physics;
  double variability = 1.0;    // scales every variation of the documented model
  double push_force = 22.5;    // N, the button press held on the stopped cap (paper: 20-25 N)
  double force_spread = 0.2;   // half-range of the press force (button) / depth (handle) factor
  double tempo_spread = 0;  // half-range of a stretch of the whole demonstration, on top of tempo
  double ft_offset = 0;        // N: half-range of a constant offset per force axis of the sensor
  static SensorSettings default_sensor() {
    SensorSettings s;
    s.force_noise = 0.15;   // N
    s.torque_noise = 0.006; // Nm
    s.force_drift = 0.2;    // N
    s.torque_drift = 0.008; // Nm
    return s;
  }
};

struct Demonstration {
  std::vector<DemoSample> samples;  // at sample_period, t = k * sample_period
  bool success = false;             // clicked and released / reached the stop and returned
  std::string summary;              // one line: what happened (peak force, duration, ...)
  std::string error;                // non-empty if the simulation stopped with an error
};

// One demonstration, number `index` (0-based) of a set drawn with `seed`.
Demonstration demonstrate(const SceneConfig& scene, std::uint64_t seed, int index,
                          const TeachOptions& options = TeachOptions());

}  // namespace incontact::sim
