#include "incontact/krc/krc_interface.hpp"

#include <cmath>
#include <cstdio>

#include "incontact/port/wire_map.hpp"

namespace incontact::krc {

namespace {

bool rigid(const fri::FrameArray& f) {
  const port::Mat3<double> r = port::rotation_of<double>(f);
  if (!r.allFinite()) return false;
  return (r * r.transpose() - port::Mat3<double>::Identity()).cwiseAbs().maxCoeff() < 1e-3 && r.determinant() > 0;
}

double rotation_between(const fri::FrameArray& a, const fri::FrameArray& b) {
  const port::Mat3<double> r = port::rotation_of<double>(a).transpose() * port::rotation_of<double>(b);
  const double c = (r.trace() - 1) / 2;
  return std::acos(c > 1 ? 1 : (c < -1 ? -1 : c));
}

std::string hex(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", v);
  return buf;
}

}  // namespace

void KrcInterface::fri_open(double period_s, const fri::FrameArray& krl_setpoint) {
  period_ = period_s;
  krl_setpoint_ = krl_setpoint;
  applied_ = krl_setpoint;
  stats_.reset();
  state_ = fri::State::mon;
  outstanding_ = false;
  has_answer_ = false;
  message_ = "friOpen: MON";
}

bool KrcInterface::fri_start() {
  const fri::FrameArray& current_setpoint = applied_;
  std::string why;
  if (state_ != fri::State::mon) {
    why = "FRI not in monitor mode";
  } else if (quality() < fri::Quality::ok) {
    why = std::string("interface quality ") + fri::to_string(quality()) + ", OK or better required";
  } else if (!has_answer_ || !answered_) {
    why = "no valid command from the remote in the last cycle";
  } else if ((answer_.cmd.cmd_flags & fri::flags::cart_impedance) != fri::flags::cart_impedance ||
             (answer_.cmd.cmd_flags & ~(fri::flags::cart_impedance | fri::flags::joint_position)) != 0) {
    why = "cmdFlags " + hex(answer_.cmd.cmd_flags) + " do not match $stiffness.strategy 20 (Cartesian impedance, 0x3500)";
  } else {
    why = check_values(answer_.cmd);
    if (why.empty()) {
      const port::Vec3<double> d =
          port::translation_of<double>(answer_.cmd.cart_pos) - port::translation_of<double>(current_setpoint);
      if (d.norm() > static_cast<double>(ranges_.start_position_tolerance) ||
          rotation_between(answer_.cmd.cart_pos, current_setpoint) > static_cast<double>(ranges_.start_rotation_tolerance)) {
        why = "commanded cartPos deviates from the current setpoint (would jump)";
      }
    }
  }
  if (!why.empty()) {
    ++events_.fri_start_refused;
    message_ = "friStart refused: " + why;
    return false;
  }
  state_ = fri::State::cmd;
  start_flags_ = answer_.cmd.cmd_flags;
  cycles_since_applied_ = 0;
  message_ = "friStart: CMD";
  return true;
}

void KrcInterface::fri_stop() {
  if (state_ == fri::State::cmd) state_ = fri::State::mon;
  message_ = "friStop: MON";
}

void KrcInterface::fri_close() {
  state_ = fri::State::off;
  message_ = "friClose: OFF";
}

void KrcInterface::stamp(fri::MsrDatagram& msr, double now) {
  seq_ = static_cast<std::uint16_t>(seq_ + 1u);
  msr.head.send_seq = seq_;
  msr.head.refl_seq = has_answer_ ? answer_.head.send_seq : 0;
  msr.intf.state = state_;
  msr.intf.quality = quality();
  msr.intf.desired_msr_sample_time = static_cast<float>(period_);
  msr.intf.desired_cmd_sample_time = static_cast<float>(period_);
  msr.intf.stat = stats_.statistics();
  msr.robot.power = power_;
  msr.data.cmd_cart_pos = krl_setpoint_;
  msr.data.cmd_cart_pos_fri_offset = port::relative_frame(krl_setpoint_, applied_);
  outstanding_ = true;
  answered_ = false;
  sent_at_ = now;
  ++events_.sent;
}

AnswerKind KrcInterface::receive(const std::uint8_t* data, std::size_t size, double now) {
  fri::CmdDatagram c;
  if (!fri::decode(data, size, c).ok()) {
    ++events_.rejected;
    return AnswerKind::rejected;
  }
  if (!outstanding_ || answered_ || c.head.refl_seq != seq_) {
    ++events_.late;
    return AnswerKind::late;
  }
  answer_ = c;
  has_answer_ = true;
  answered_ = true;
  latency_ = now - sent_at_;
  ++events_.answered;
  return AnswerKind::on_time;
}

bool KrcInterface::end_cycle() {
  if (!outstanding_) return false;
  outstanding_ = false;
  stats_.record(answered_, latency_);
  if (state_ != fri::State::cmd) return false;
  if (drives_powered()) ++cycles_since_applied_;  // a cycle the command could have moved in
  if (quality() == fri::Quality::unacceptable) {
    fall_back(stats_.consecutive_misses() >= kPersistentMisses ? "persistent packet loss" : "interface quality UNACCEPTABLE");
    return false;
  }
  if (!answered_) return false;  // a single miss is bridged: the last command is held
  if (answer_.cmd.cmd_flags != start_flags_) {
    fall_back("cmdFlags changed during cmd mode");
    return false;
  }
  if (!drives_powered()) return false;  // the brakes hold the arm
  const std::string why = check_values(answer_.cmd);
  if (!why.empty()) {
    fall_back(why);
    return false;
  }
  const double step = (port::translation_of<double>(answer_.cmd.cart_pos) - port::translation_of<double>(applied_)).norm();
  if (step > static_cast<double>(ranges_.setpoint_speed_max) * period_ + 0.001) {
    fall_back("commanded cartPos jumps");
    return false;
  }
  const double per_cycle = step / static_cast<double>(cycles_since_applied_);
  if (per_cycle > events_.max_command_step) events_.max_command_step = per_cycle;
  applied_ = answer_.cmd.cart_pos;
  cycles_since_applied_ = 0;
  ++events_.applied;
  return true;
}

void KrcInterface::hold_at(const fri::FrameArray& pose) {
  applied_ = pose;
  cycles_since_applied_ = 0;
}

std::string KrcInterface::check_values(const fri::CommandData& c) const {
  if (!rigid(c.cart_pos)) return "cartPos is not a rigid transform";
  for (int i = 0; i < 6; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const float kmax = i < 3 ? ranges_.translational_stiffness_max : ranges_.rotational_stiffness_max;
    if (!(c.cart_stiffness[k] >= 0.0f && c.cart_stiffness[k] <= kmax)) return "cartStiffness out of range";
    if (!(c.cart_damping[k] >= 0.0f && c.cart_damping[k] <= ranges_.damping_max)) return "cartDamping out of range";
    const float fmax = i < 3 ? ranges_.force_max : ranges_.torque_max;
    if (!(std::fabs(c.add_tcp_ft[k]) <= fmax)) return "addTcpFT out of range";
  }
  return "";
}

void KrcInterface::fall_back(const std::string& why) {
  state_ = fri::State::mon;
  ++events_.fallbacks;
  fallback_flag_ = true;
  message_ = "FRI fell back to MON: " + why;
}

bool KrcInterface::take_fallback() {
  const bool f = fallback_flag_;
  fallback_flag_ = false;
  return f;
}

}  // namespace incontact::krc
