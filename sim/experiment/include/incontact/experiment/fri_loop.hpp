// The closed loop through the FRI path, in real time: `incontact robot` (the simulated KRC and
// arm) runs as its own process and this process is the remote side over loopback UDP: the same
// port::Session, port::SkillRate and limits as `incontact controller`, with the condition's
// feed (closed_loop.hpp). One trace row per skill step, from the measurement datagrams (float
// on the wire) and the replies as sent (docs/experiments.md, "The FRI path").
#pragma once

#include <string>
#include <vector>

#include "incontact/experiment/closed_loop.hpp"

namespace incontact::experiment {

struct FriSettings {
  std::string cli;           // the `incontact` executable
  std::string scene = "button";
  double z_offset = 0;       // m, the button's displacement
  int period_ms = 10;        // friOpen(T)
  std::string robot_log;     // the robot process's output
  double ready_timeout = 10; // s
  long sensor_seed = -1;     // >= 0: the demonstrations' wrist sensor, seeded (robot --sensor-seed)
  std::vector<std::string> scene_options;  // robot arguments: --click-force 20 ... (sim::SceneChanges)
};

// What the robot process reported (its summary line).
struct FriOutcome {
  bool completed = false;   // the KRL program ran to friClose
  int fri_starts = 0;
  int fallbacks = 0;
  int clicks = 0;
  double max_travel = 0;    // m
  bool reached_stop = false;
  double max_lever_angle = 0;  // rad
  unsigned link_losses = 0;    // the remote's watchdog
  unsigned skill_steps = 0;
  unsigned cycles_commanded = 0;
};

// Runs settings.ticks skill periods in CMD; false with a message if the robot could not be
// started or did not complete (rows hold what was recorded).
bool run_fri_loop(host::AnySkill& skill, const LoopSettings& settings, const FriSettings& fri,
                  std::vector<TraceRow>& rows, FriOutcome& outcome, std::string& error);

}  // namespace incontact::experiment
