// The KRL program (port/krl/incontact_fri.src) as the simulated KRC runs it, stepped once per
// cycle before the measurement goes out: wait for quality PERFECT and the remote's ready flag,
// friStart (a refusal counts as a start), command until the time budget is used or the KRC
// falls back (then, after retry_wait s, wait again: at most max_starts starts), and at the
// end, however it comes:
// friStop, $FRI_TO_INT[1] = -1 (the remote is asked to stop) for stop_wait s, then the caller's
// friClose.
#pragma once

#include <functional>
#include <string>

#include "incontact/krc/krc_cell.hpp"

namespace incontact::krc {

struct KrlConfig {
  double ready_timeout = 10.0;  // s to wait for quality PERFECT and the remote's ready flag
  double run_time = 10.0;       // s in CMD before friStop (the task's time budget)
  int max_starts = 3;           // friStart attempts (the first and restarts after fallbacks)
  double stop_wait = 0.2;       // s between $FRI_TO_INT[1] = -1 and friClose (KRL: WAIT SEC)
  double retry_wait = 1.0;      // s after a refused friStart or a fallback before the next wait
};

class KrlProgram {
 public:
  explicit KrlProgram(const KrlConfig& config) : config_(config) {}

  // One cycle at `t` s since friOpen; `log` gets the KRL's calls and their answers.
  void step(KrcCell& cell, double t, const std::function<void(const std::string&)>& log);
  bool done() const { return phase_ == Phase::done; }

  int fri_starts() const { return fri_starts_; }   // accepted
  bool completed() const { return completed_; }    // ran its time budget in CMD
  double cmd_time() const { return cmd_time_; }    // s in CMD
  double max_start_offset() const { return max_start_offset_; }  // m, the FRI offset at a friStart

 private:
  enum class Phase { wait_ready, commanding, stopping, done };
  void finish(KrcCell& cell, double t, const std::function<void(const std::string&)>& log);

  KrlConfig config_;
  Phase phase_ = Phase::wait_ready;
  double wait_since_ = 0, cmd_since_ = 0, stop_since_ = 0, retry_at_ = 0;
  int starts_ = 0, fri_starts_ = 0;
  bool completed_ = false;
  double cmd_time_ = 0, max_start_offset_ = 0;
};

}  // namespace incontact::krc
