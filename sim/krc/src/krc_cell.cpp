#include "incontact/krc/krc_cell.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "incontact/port/wire_map.hpp"

namespace incontact::krc {

namespace {

using port::Mat3;

fri::FrameArray frame_of(const Pose<double>& p) { return port::frame_from_pose(p); }

template <int N>
void put(std::array<float, N>& out, const sim::Vec7& v) {
  for (int i = 0; i < 7; ++i) out[static_cast<std::size_t>(i)] = static_cast<float>(v(i));
}

}  // namespace

sim::Command to_sim_command(const ImpedanceCommand<double>& c) {
  sim::Command s;
  s.pose = c.pose;
  s.wrench = c.wrench;
  s.stiffness = c.stiffness;
  s.damping = c.damping;
  return s;
}

void fill_measurement(const sim::Simulation& s, fri::MsrDatagram& msr, Strategy strategy) {
  msr.krl = fri::KrlData{};
  msr.intf.timestamp = static_cast<float>(s.time());
  msr.robot.control = strategy == Strategy::joint_position    ? fri::Control::position
                      : strategy == Strategy::joint_impedance ? fri::Control::joint_impedance
                                                              : fri::Control::cart_impedance;
  msr.robot.error = s.ok() ? 0 : 1;
  msr.robot.warning = 0;
  msr.robot.temperature.fill(30.0f);
  const Pose<double> tcp = s.tcp_pose();
  const Mat3<double> r_tcp = port::rotation_of(tcp);
  fri::RobotData& d = msr.data;
  put<7>(d.msr_jnt_pos, s.q());
  d.msr_cart_pos = frame_of(tcp);
  put<7>(d.cmd_jnt_pos, s.q());  // Cartesian impedance: no joint setpoint beyond the measured posture
                                 // (the joint strategies': KrcInterface::stamp)
  d.cmd_jnt_pos_fri_offset.fill(0.0f);
  put<7>(d.msr_jnt_trq, s.measured_torque());
  put<7>(d.est_ext_jnt_trq, s.external_torque());
  d.est_ext_tcp_ft = port::est_ext_tcp_ft_from_wrench<double>(s.tool_wrench(), r_tcp);
  // The geometric Jacobian in the task frame (the TCP): both halves of each column rotated by R^T.
  sim::Mat67 j = s.jacobian();
  j.topRows<3>() = r_tcp.transpose() * j.topRows<3>();
  j.bottomRows<3>() = r_tcp.transpose() * j.bottomRows<3>();
  const int wire_row[6] = {0, 1, 2, 5, 4, 3};  // X Y Z RZ RY RX from [linear; angular]
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 7; ++c) d.jacobian[static_cast<std::size_t>(7 * r + c)] = static_cast<float>(j(wire_row[r], c));
  const sim::Mat7 m = s.mass_matrix();
  for (int r = 0; r < 7; ++r)
    for (int c = 0; c < 7; ++c) d.mass_matrix[static_cast<std::size_t>(7 * r + c)] = static_cast<float>(m(r, c));
  put<7>(d.gravity, s.gravity_torque());
}

namespace {

// The KRC checks the wrench per axis of the task frame (the TCP); turned into the base frame
// a component can be up to sqrt(3) times that: the simulator's per-axis limits (its own
// safety stop) must not refuse what the KRC accepted.
sim::SimulationConfig with_base_frame_wrench_limits(sim::SimulationConfig s, const CommandRanges& r) {
  s.limits.max_force = std::max(s.limits.max_force, std::sqrt(3.0) * static_cast<double>(r.force_max));
  s.limits.max_torque = std::max(s.limits.max_torque, std::sqrt(3.0) * static_cast<double>(r.torque_max));
  return s;
}

}  // namespace

KrcCell::KrcCell(const CellConfig& config)
    : config_(config),
      simulation_(with_base_frame_wrench_limits(config.sim, config.ranges)),
      krc_(config.ranges, config.strategy) {
  const double ratio = config.period / simulation_.dt();
  steps_per_period_ = static_cast<int>(std::lround(ratio));
  if (steps_per_period_ < 1 || std::abs(ratio - steps_per_period_) > 1e-9) {
    error_ = "the period is not a whole number of physics steps";
    return;
  }
  // KRL: the robot holds its start pose under KRL's own impedance, then friOpen(T). The KRL
  // setpoint stays there; FRI's commands are the offset from it (KrcInterface).
  krc_.fri_open(config.period, frame_of(simulation_.tcp_pose()));
  fri::JointArray q{};
  put<7>(q, simulation_.q());
  krc_.hold_joints_at(q, true);
  hold_here();
}

void KrcCell::hold_here() {
  const Pose<double> here = simulation_.tcp_pose();
  krc_.hold_at(frame_of(here));
  fri::JointArray q{};
  put<7>(q, simulation_.q());
  krc_.hold_joints_at(q);
  if (config_.strategy == Strategy::cart_impedance) {
    simulation_.set_command(here, sim::Vec6::Zero(), config_.hold_stiffness, config_.hold_damping);
    return;
  }
  sim::JointCommand j;
  j.q = simulation_.q();
  j.stiffness = config_.hold_joint_stiffness;
  j.damping = config_.hold_joint_damping;
  simulation_.set_joint_command(config_.strategy == Strategy::joint_position ? sim::ControlMode::joint_position
                                                                             : sim::ControlMode::joint_impedance,
                                j);
}

bool KrcCell::apply(const fri::CommandData& c) {
  const auto has = [&c](std::uint32_t f) { return (c.cmd_flags & f) != 0; };
  bool ok = false;
  if (config_.strategy == Strategy::cart_impedance) {
    const Mat3<double> r_tcp = port::rotation_of(simulation_.tcp_pose());
    sim::Command s = to_sim_command(port::command_from_wire<double>(c, r_tcp));
    if (!has(fri::flags::tcp_wrench)) s.wrench.setZero();
    if (!has(fri::flags::cart_stiffness)) s.stiffness = config_.hold_stiffness;
    if (!has(fri::flags::cart_damping)) s.damping = config_.hold_damping;
    // The task-frame gains the KRC accepted, turned into the base frame, are convex
    // combinations of them: clamp the float rounding that can put one a hair above the maximum.
    const sim::CommandLimits& l = simulation_.config().limits;
    for (int i = 0; i < 6; ++i) {
      s.stiffness[i] = std::min(s.stiffness[i], i < 3 ? l.max_translational_stiffness : l.max_rotational_stiffness);
      s.damping[i] = std::min(s.damping[i], l.max_damping);
    }
    ok = simulation_.set_command(s);
  } else {
    sim::JointCommand j;
    for (int i = 0; i < sim::kJoints; ++i) {
      const auto k = static_cast<std::size_t>(i);
      j.q[i] = static_cast<double>(c.jnt_pos[k]);
      j.torque[i] = has(fri::flags::joint_torque) ? static_cast<double>(c.add_jnt_trq[k]) : 0.0;
      j.stiffness[i] = has(fri::flags::joint_stiffness) ? static_cast<double>(c.jnt_stiffness[k]) : config_.hold_joint_stiffness[i];
      j.damping[i] = has(fri::flags::joint_damping) ? static_cast<double>(c.jnt_damping[k]) : config_.hold_joint_damping[i];
    }
    ok = simulation_.set_joint_command(config_.strategy == Strategy::joint_position ? sim::ControlMode::joint_position
                                                                                    : sim::ControlMode::joint_impedance,
                                       j);
  }
  if (!ok) error_ = simulation_.error();
  return ok;
}

bool KrcCell::set_drives_powered(bool on) {
  if (on == krc_.drives_powered()) return false;
  krc_.set_drives_powered(on);
  simulation_.set_brakes(!on);
  hold_here();  // KRL's impedance where the brakes held the arm
  return true;
}

void KrcCell::measure(fri::MsrDatagram& msr, double now) {
  fill_measurement(simulation_, msr, config_.strategy);
  krc_.stamp(msr, now);
}

bool KrcCell::finish(int periods) { return conclude() && advance(periods); }

bool KrcCell::conclude() {
  if (!ok()) return false;
  const bool applies = krc_.end_cycle();
  outcome_ = CycleOutcome::none;
  if (krc_.take_fallback()) {
    hold_here();
    outcome_ = CycleOutcome::fell_back;
  } else if (applies) {
    if (!apply(krc_.last_answer().cmd)) return false;
    outcome_ = CycleOutcome::applied;
  }
  return true;
}

bool KrcCell::advance(int periods) {
  if (!ok()) return false;
  const long steps = static_cast<long>(periods) * steps_per_period_;
  for (long i = 0; i < steps && simulation_.step(); ++i) {
    // Once per excursion: the stop holds until every joint is back within its limit.
    const sim::Vec7& qd = simulation_.qd();
    int fast = -1;
    for (int j = 0; j < sim::kJoints && fast < 0; ++j) {
      if (std::fabs(qd[j]) > config_.joint_speed_limit[j]) fast = j;
    }
    if (fast >= 0 && (!speed_stopped_ || krc_.state() == fri::State::cmd)) {
      char why[120];
      std::snprintf(why, sizeof why, "speed monitoring: joint %d at %.3g rad/s exceeds %.3g rad/s, the arm stopped", fast + 1,
                    qd[fast], config_.joint_speed_limit[fast]);
      krc_.speed_stop(why);
      hold_here();
    }
    speed_stopped_ = fast >= 0;
  }
  if (!simulation_.ok()) error_ = simulation_.error();
  return ok();
}

}  // namespace incontact::krc
