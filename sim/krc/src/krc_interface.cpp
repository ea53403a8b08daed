#include "incontact/krc/krc_interface.hpp"

#include <cmath>
#include <cstdio>

#include "incontact/port/wire_map.hpp"
#include "incontact/sim/text.hpp"
#include "incontact/quaternion.hpp"

namespace incontact::krc {

namespace {

bool rigid(const fri::FrameArray& f) {
  const port::Mat3<double> r = port::rotation_of<double>(f);
  if (!r.allFinite() || !port::translation_of<double>(f).allFinite()) return false;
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
  to_remote_ = fri::KrlData{};
  last_received_seq_ = 0;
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
  } else {
    why = check_flags(strategy_, answer_.cmd.cmd_flags);
    if (why.empty()) why = check_values(answer_.cmd);
    const bool cart = (answer_.cmd.cmd_flags & fri::flags::cart_position) != 0;
    if (why.empty() && cart) {
      const port::Vec3<double> d =
          port::translation_of<double>(answer_.cmd.cart_pos) - port::translation_of<double>(current_setpoint);
      if (d.norm() > static_cast<double>(ranges_.start_position_tolerance) ||
          rotation_between(answer_.cmd.cart_pos, current_setpoint) > static_cast<double>(ranges_.start_rotation_tolerance)) {
        why = "commanded cartPos deviates from the current setpoint (would jump)";
      }
    }
    if (why.empty() && (answer_.cmd.cmd_flags & fri::flags::joint_position) != 0) {
      for (std::size_t i = 0; i < fri::kJoints && why.empty(); ++i) {
        if (std::fabs(answer_.cmd.jnt_pos[i] - measured_joints_[i]) > ranges_.joint_start_tolerance)
          why = "commanded jntPos deviates from the measured joints (would jump)";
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
  if (strategy_ == Strategy::cart_impedance) applied_joints_ = measured_joints_;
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
  msr.head.refl_seq = last_received_seq_;  // friComm.h: mirrored from the last received packet
  msr.krl = to_remote_;
  msr.intf.state = state_;
  msr.intf.quality = quality();
  msr.intf.desired_msr_sample_time = static_cast<float>(period_);
  msr.intf.desired_cmd_sample_time = static_cast<float>(period_);
  msr.intf.stat = stats_.statistics();
  msr.robot.power = power_;
  msr.data.cmd_cart_pos = krl_setpoint_;
  msr.data.cmd_cart_pos_fri_offset = port::relative_frame(krl_setpoint_, applied_);
  if (strategy_ != Strategy::cart_impedance) {
    msr.data.cmd_jnt_pos = krl_joints_;
    for (std::size_t i = 0; i < fri::kJoints; ++i) msr.data.cmd_jnt_pos_fri_offset[i] = applied_joints_[i] - krl_joints_[i];
  }
  measured_pose_ = msr.data.msr_cart_pos;
  measured_joints_ = msr.data.msr_jnt_pos;
  outstanding_ = true;
  answered_ = false;
  invalid_answer_.clear();
  sent_at_ = now;
  ++events_.sent;
}

AnswerKind KrcInterface::receive(const std::uint8_t* data, std::size_t size, double now) {
  fri::CmdDatagram c;
  const fri::DecodeResult decoded = fri::decode(data, size, c);
  if (!decoded.ok()) {
    ++events_.rejected;
    // An answer to the outstanding measurement whose values are not finite: in CMD a
    // command the KRC cannot apply (end_cycle falls back with the reason), not a lost one.
    if (decoded.status == fri::DecodeStatus::non_finite && outstanding_ && !answered_ &&
        static_cast<std::uint16_t>(data[2] | (data[3] << 8)) == seq_) {
      invalid_answer_ = "a command value is not finite (byte " + std::to_string(decoded.first_non_finite_at) + ")";
    }
    return AnswerKind::rejected;
  }
  last_received_seq_ = c.head.send_seq;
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
  if (!invalid_answer_.empty() && !answered_ && drives_powered()) {
    fall_back(invalid_answer_, &KrcEvents::invalid_values);
    return false;
  }
  if (!answered_) return false;  // a single miss is bridged: the last command is held
  if (answer_.cmd.cmd_flags != start_flags_) {
    fall_back("cmdFlags changed during cmd mode");
    return false;
  }
  if (!drives_powered()) return false;  // the brakes hold the arm
  std::string why = check_values(answer_.cmd);
  if (!why.empty()) {
    fall_back(why, &KrcEvents::invalid_values);
    return false;
  }
  std::uint32_t KrcEvents::*counter = nullptr;
  why = check_motion(answer_.cmd, cycles_since_applied_, &counter);
  if (!why.empty()) {
    fall_back(why, counter);
    return false;
  }
  const double step = (port::translation_of<double>(answer_.cmd.cart_pos) - port::translation_of<double>(applied_)).norm();
  const double per_cycle = step / static_cast<double>(cycles_since_applied_);
  if (per_cycle > events_.max_command_step) events_.max_command_step = per_cycle;
  applied_ = answer_.cmd.cart_pos;
  if ((answer_.cmd.cmd_flags & fri::flags::joint_position) != 0) applied_joints_ = answer_.cmd.jnt_pos;
  cycles_since_applied_ = 0;
  ++events_.applied;
  return true;
}

void KrcInterface::hold_at(const fri::FrameArray& pose) {
  applied_ = pose;
  cycles_since_applied_ = 0;
}

void KrcInterface::hold_joints_at(const fri::JointArray& q, bool krl) {
  applied_joints_ = q;
  if (krl) krl_joints_ = q;
  cycles_since_applied_ = 0;
}

bool parse_strategy(long number, Strategy& out) {
  if (number != 10 && number != 20 && number != 30) return false;
  out = static_cast<Strategy>(number);
  return true;
}

const char* to_string(Strategy s) {
  switch (s) {
    case Strategy::joint_position: return "10 (joint position)";
    case Strategy::cart_impedance: return "20 (Cartesian impedance)";
    case Strategy::joint_impedance: return "30 (joint impedance)";
  }
  return "?";
}

std::string check_flags(Strategy s, std::uint32_t flags) {
  namespace f = fri::flags;
  std::uint32_t required = f::joint_position, permitted = f::joint_position;
  if (s == Strategy::cart_impedance) {
    required = f::cart_position;
    permitted = f::cart_impedance | f::joint_position;
  } else if (s == Strategy::joint_impedance) {
    permitted = f::joint_position | f::joint_torque | f::joint_stiffness | f::joint_damping;
  }
  if ((flags & required) == required && (flags & ~permitted) == 0) return "";
  return "cmdFlags " + hex(flags) + " not permitted by $stiffness.strategy " + to_string(s) + ": it needs " + hex(required) +
         " and permits " + hex(permitted);
}

std::string KrcInterface::check_values(const fri::CommandData& c) const {
  const auto has = [&c](std::uint32_t f) { return (c.cmd_flags & f) != 0; };
  if (has(fri::flags::cart_position) && !rigid(c.cart_pos)) return "cartPos is not a rigid transform";
  for (int i = 0; i < 6; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const float kmax = i < 3 ? ranges_.translational_stiffness_max : ranges_.rotational_stiffness_max;
    if (has(fri::flags::cart_stiffness) && !(c.cart_stiffness[k] >= 0.0f && c.cart_stiffness[k] <= kmax))
      return "cartStiffness out of range";
    if (has(fri::flags::cart_damping) && !(c.cart_damping[k] >= 0.0f && c.cart_damping[k] <= ranges_.damping_max))
      return "cartDamping out of range";
    const float fmax = i < 3 ? ranges_.force_max : ranges_.torque_max;
    if (has(fri::flags::tcp_wrench) && !(std::fabs(c.add_tcp_ft[k]) <= fmax)) return "addTcpFT out of range";
  }
  for (std::size_t i = 0; i < fri::kJoints; ++i) {
    const double limit = port::lwr4::kJointLimitDeg[i] * kRadiansPerDegree;
    if (has(fri::flags::joint_position) && !(std::fabs(static_cast<double>(c.jnt_pos[i])) <= limit))
      return "jntPos beyond the joint limits";
    if (has(fri::flags::joint_stiffness) &&
        !(c.jnt_stiffness[i] >= 0.0f && static_cast<double>(c.jnt_stiffness[i]) <= port::lwr4::kJointStiffnessMax))
      return "jntStiffness out of range";
    if (has(fri::flags::joint_damping) && !(c.jnt_damping[i] >= 0.0f && c.jnt_damping[i] <= ranges_.damping_max))
      return "jntDamping out of range";
    if (has(fri::flags::joint_torque) && !(std::fabs(static_cast<double>(c.add_jnt_trq[i])) <= port::lwr4::kJointTorqueMax[i]))
      return "addJntTrq out of range";
  }
  return "";
}

std::string KrcInterface::check_motion(const fri::CommandData& c, long cycles, std::uint32_t KrcEvents::** counter) const {
  const double time = period_ * static_cast<double>(cycles < 1 ? 1 : cycles);
  const bool cart = (c.cmd_flags & fri::flags::cart_position) != 0;
  const double step = !cart ? 0 : (port::translation_of<double>(c.cart_pos) - port::translation_of<double>(applied_)).norm();
  if (step > static_cast<double>(ranges_.setpoint_speed_max) * time + static_cast<double>(ranges_.setpoint_step_slack)) {
    *counter = &KrcEvents::translation_jumps;
    return sim::text("commanded cartPos jumps: translation %.4g m in %.3g s", step, time);
  }
  const double turn = cart ? rotation_between(c.cart_pos, applied_) : 0;
  if (turn > static_cast<double>(ranges_.setpoint_rotation_speed_max) * time + static_cast<double>(ranges_.rotation_step_slack)) {
    *counter = &KrcEvents::rotation_jumps;
    return sim::text("commanded cartPos jumps: rotation %.4g rad in %.3g s", turn, time);
  }
  if ((c.cmd_flags & fri::flags::joint_position) != 0) {
    for (std::size_t i = 0; i < fri::kJoints; ++i) {
      const double d = std::fabs(static_cast<double>(c.jnt_pos[i]) - static_cast<double>(applied_joints_[i]));
      if (d > static_cast<double>(ranges_.joint_speed_max) * time + static_cast<double>(ranges_.joint_step_slack)) {
        *counter = &KrcEvents::joint_jumps;
        return sim::text("commanded jntPos jumps: joint %d by %.4g rad", static_cast<int>(i + 1), d);
      }
      const double off = std::fabs(static_cast<double>(c.jnt_pos[i]) - static_cast<double>(measured_joints_[i]));
      if (off > static_cast<double>(ranges_.joint_deviation_max)) {
        *counter = &KrcEvents::deviations;
        return sim::text("commanded jntPos too far from the measured joints: joint %d by %.4g rad", static_cast<int>(i + 1), off);
      }
    }
  }
  if (!cart) return "";
  const double off = (port::translation_of<double>(c.cart_pos) - port::translation_of<double>(measured_pose_)).norm();
  const double off_turn = rotation_between(c.cart_pos, measured_pose_);
  if (off > static_cast<double>(ranges_.cart_deviation_max) || off_turn > static_cast<double>(ranges_.rotation_deviation_max)) {
    *counter = &KrcEvents::deviations;
    return sim::text("commanded cartPos too far from the measured pose: %.4g m, %.4g rad", off, off_turn);
  }
  return "";
}

void KrcInterface::fall_back(const std::string& why, std::uint32_t KrcEvents::*counter) {
  state_ = fri::State::mon;
  ++events_.fallbacks;
  if (counter != nullptr) ++(events_.*counter);
  fallback_flag_ = true;
  message_ = "FRI fell back to MON: " + why;
}

void KrcInterface::speed_stop(const std::string& why) {
  ++events_.speed_stops;
  if (state_ == fri::State::cmd) {
    fall_back(why);
  } else {
    message_ = why;
  }
}

bool KrcInterface::take_fallback() {
  const bool f = fallback_flag_;
  fallback_flag_ = false;
  return f;
}

}  // namespace incontact::krc
