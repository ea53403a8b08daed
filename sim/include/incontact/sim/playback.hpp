// Open-loop playback of a recorded command sequence (`incontact simulate`): each command is
// held from its time stamp to the next one's, and the arm, the F/T sensor and the scene are
// recorded once per command, just before the command is applied (the measurement a skill
// would compute that command from).
#pragma once

#include <string>
#include <vector>

#include "incontact/sim/simulation.hpp"

namespace incontact::sim {

struct TimedCommand {
  double t = 0;  // s, increasing
  Command command;
};

struct RecordRow {
  double t = 0;
  Pose<double> pose;            // measured TCP pose
  Vec6 wrench = Vec6::Zero();   // tool on environment, base frame (project convention)
  SceneState scene;
};

// Plays `commands` on a fresh Simulation(config). The hold time of command k is
// t[k+1] - t[k] (the last one is held for the previous period), rounded to whole physics
// steps (at least one). Returns false with a message if the simulation stops with an error;
// `rows` then holds what was recorded up to it.
bool play_commands(const SimulationConfig& config, const std::vector<TimedCommand>& commands,
                   std::vector<RecordRow>& rows, std::string& error);

// Header `t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz,button_travel,clicked,click_count,lever_angle,at_stop`.
bool write_recording_csv(const std::string& path, const std::vector<RecordRow>& rows, std::string& error);

}  // namespace incontact::sim
