// The closed loop through the FRI path, in real time: `incontact robot` (the simulated KRC and
// arm) runs as its own process and this process is the remote side over loopback UDP: the same
// port::Session, port::SkillRate and limits as `incontact controller`, with the condition's
// feed (closed_loop.hpp). One trace row per skill step, from the measurement datagrams (float
// on the wire) and the replies as sent (docs/experiments.md, "The FRI path").
// With FriSettings::remote the remote side is a process of its own instead (`incontact
// controller`, natively or a board's binary under QEMU), the full command at its defaults; the
// rows then come from the robot's trace (docs/porting.md, "Hardware in the loop").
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
  // The remote side's command line (e.g. {"qemu-aarch64", "build/aarch64/bin/incontact",
  // "controller"}), run with --model, --port 0 and --idle-exit appended; empty: this process.
  std::vector<std::string> remote;
  std::string model;          // the model file the remote loads (with `remote`)
  std::string remote_log;     // the remote process's output (with `remote`)
  // Faults (fri_faults.hpp): robot options (--drop ... --fault-origin ...), their seed, the
  // KRL's friStart attempts (restarts after a fallback) and a stall of this process's remote
  // side for stall_ms at its first measured contact (not with `remote`).
  std::vector<std::string> robot_options;
  long fault_seed = 1;
  int max_starts = 1;
  double stall_ms = 0;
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
  // The KRC's round trip, a measurement sent -> its answer received (the robot's timing line), s.
  double answer_p50 = 0, answer_p99 = 0, answer_p999 = 0, answer_max = 0;
  unsigned sent = 0, answered = 0, misses = 0;  // the KRC's measurements, answers in time, misses
  bool sim_failed = false;     // the simulation stopped on an error (a blow-up)
  double peak_force = 0;       // N, the largest |f| of the arm's F/T wrench
  double max_tcp_speed = 0;    // m/s
  double fault_origin_at = -1; // s since friOpen when the robot's fault origin came (negative: never)
  double stalled_at = -1;      // s since the first commanded cycle when the remote side stalled
};

// Splits a command line at spaces (no quoting): "qemu-aarch64 build/aarch64/bin/incontact controller".
std::vector<std::string> command_words(const std::string& line);

// Runs settings.ticks skill periods in CMD; false with a message if the robot could not be
// started or did not complete (rows hold what was recorded).
bool run_fri_loop(host::AnySkill& skill, const LoopSettings& settings, const FriSettings& fri,
                  std::vector<TraceRow>& rows, FriOutcome& outcome, std::string& error);

}  // namespace incontact::experiment
