// The closed loop in lockstep: the skill runs at the command rate (the model's period, 100 Hz)
// on the measured TCP pose, and its command is held for period / dt physics steps (1 kHz) of a
// fresh Simulation. One thread, no clock: the same model, scene and settings give bitwise the
// same trace (docs/experiments.md).
#pragma once

#include <string>
#include <vector>

#include "incontact/host/any_skill.hpp"
#include "incontact/port/limits.hpp"
#include "incontact/sim/simulation.hpp"

namespace incontact::experiment {

// What of the skill's command reaches the robot (the paper's conditions, Table I).
enum class Feed {
  pose_only,   // 1: x*, q*; F_cmd = 0; constant stiffness
  pose_force,  // 2: x*, q*, f* feed-forward; constant stiffness
  full,        // 3, 4a, 4b, handle: x*, q*, f*, k_c(t) (eq. 20)
};

struct LoopSettings {
  Feed feed = Feed::full;
  int ticks = 0;  // command periods to run
  sim::Vec6 constant_stiffness = (sim::Vec6() << 2000, 2000, 2000, 200, 200, 200).finished();
  // The board's safety limits (port/limits.hpp), applied to every command as the FRI path
  // does, so that both paths send the same commands; set the wrench envelope from the model.
  bool apply_limits = true;
  port::LimitsConfig<double> limits;
};

// What of the skill's command the condition sends (settings.feed), in place.
void apply_feed(const LoopSettings& settings, ImpedanceCommand<double>& command);

// One command period: what was measured at its start and what was commanded from it.
struct TraceRow {
  double t = 0;
  Pose<double> measured;
  sim::Vec6 measured_wrench = sim::Vec6::Zero();  // tool on environment, base frame
  ImpedanceCommand<double> command;               // as sent to the robot (after the limits)
  std::vector<double> belief;                     // h_t
  unsigned status = 0;                            // step_status bits
  sim::SceneState scene;
};

// Runs the loop; false with a message if the simulation stops with an error or the period is
// not a whole number of physics steps (rows hold what was recorded up to then).
bool run_closed_loop(host::AnySkill& skill, const sim::SimulationConfig& config, const LoopSettings& settings,
                     std::vector<TraceRow>& rows, std::string& error);

// CSV: t, measured pose and wrench, commanded pose, wrench, stiffness, damping, status, scene,
// h_1..h_N. Numbers in the shortest round-trip form (bitwise comparable).
bool write_trace_csv(const std::string& path, const std::vector<TraceRow>& rows, std::string& error);

}  // namespace incontact::experiment
