#include "incontact/krc/krl_program.hpp"

#include <algorithm>

#include "incontact/port/wire_map.hpp"

namespace incontact::krc {

void KrlProgram::step(KrcCell& cell, double t, const std::function<void(const std::string&)>& log) {
  KrcInterface& krc = cell.krc();
  if (phase_ == Phase::wait_ready) {
    if (t < retry_at_) {
      wait_since_ = t;  // the ready timeout counts from the end of the retry wait
    } else if (krc.quality() == fri::Quality::perfect && krc.remote_ready()) {
      ++starts_;
      const bool started = krc.fri_start();
      log("KRL: friStart(): " + krc.message());
      if (started) {
        ++fri_starts_;
        const double offset =
            port::translation_of<double>(port::relative_frame(krc.krl_setpoint(), krc.applied_setpoint())).norm();
        max_start_offset_ = std::max(max_start_offset_, offset);
        cmd_since_ = t;
        phase_ = Phase::commanding;
      } else if (starts_ >= config_.max_starts) {
        finish(cell, t, log);
      } else {
        retry_at_ = t + config_.retry_wait;
      }
      wait_since_ = t;
    } else if (t - wait_since_ > config_.ready_timeout) {
      log("KRL: timeout waiting for quality PERFECT and the remote's ready flag");
      finish(cell, t, log);
    }
  } else if (phase_ == Phase::commanding) {
    if (krc.state() != fri::State::cmd) {  // fell back to MON
      cmd_time_ += t - cmd_since_;
      wait_since_ = t;
      if (starts_ < config_.max_starts) {
        retry_at_ = t + config_.retry_wait;
        phase_ = Phase::wait_ready;
      } else {
        finish(cell, t, log);
      }
    } else if (t - cmd_since_ >= config_.run_time) {
      cmd_time_ += t - cmd_since_;
      completed_ = true;
      finish(cell, t, log);
    }
  } else if (phase_ == Phase::stopping && t - stop_since_ >= config_.stop_wait) {
    phase_ = Phase::done;
  }
}

void KrlProgram::finish(KrcCell& cell, double t, const std::function<void(const std::string&)>& log) {
  KrcInterface& krc = cell.krc();
  krc.fri_stop();
  log("KRL: friStop(): " + krc.message());
  krc.set_to_remote_int(0, KrcInterface::kStopRequest);
  log("KRL: $FRI_TO_INT[1] = -1 (the remote is asked to stop)");
  stop_since_ = t;
  phase_ = Phase::stopping;
}

}  // namespace incontact::krc
