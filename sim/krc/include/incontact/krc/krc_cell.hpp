// One simulated KRC cycle without the network: the ODE arm under the KRC's controller and the
// KRC's FRI state machine. measure() fills and stamps the next measurement; the caller hands
// the answer (if any) to krc().receive(); finish() decides the cycle's outcome (apply the
// command, hold after a fallback) and advances the physics one period. run_simulated_robot
// drives it in real time over UDP, the KRC fuzz target (tests/fuzz/fuzz_krc.cpp) with
// arbitrary datagrams.
#pragma once

#include <string>

#include "incontact/impedance_command.hpp"
#include "incontact/quaternion.hpp"
#include "incontact/port/lwr4.hpp"
#include "incontact/krc/krc_interface.hpp"
#include "incontact/sim/simulation.hpp"

namespace incontact::krc {

// A command in the project's conventions (port::command_from_wire for a received one) as the
// simulator's eq. 14 inputs: the same fields, base frame.
sim::Command to_sim_command(const ImpedanceCommand<double>& c);

// The measurement's arm data (the KRC stamps the rest, KrcInterface::stamp): joint and
// Cartesian positions, torques, the estimated external TCP wrench and the Jacobian (rows X Y Z
// RZ RY RX) in the task frame ($stiffness.taskframe = the TCP, port/krl/), mass matrix,
// gravity, robot state.
void fill_measurement(const sim::Simulation& s, fri::MsrDatagram& msr, Strategy strategy = Strategy::cart_impedance);

struct CellConfig {
  sim::SimulationConfig sim;
  double period = 0.01;  // s, friOpen(T): a whole number of physics steps
  // $stiffness.strategy, the KRL's controller: the hold in MON and after a fallback, and the
  // law the remote's commands drive in CMD (10 joint position, 20 eq. 14, 30 joint impedance).
  Strategy strategy = Strategy::cart_impedance;
  // KRL's own values ($stiffness), which the hold uses and every field the remote does not
  // command keeps: Cartesian (strategy 20) and joint (30) stiffness and damping.
  sim::Vec6 hold_stiffness = (sim::Vec6() << 2000, 2000, 2000, 200, 200, 200).finished();
  sim::Vec6 hold_damping = sim::Vec6::Constant(0.7);
  sim::Vec7 hold_joint_stiffness = sim::Vec7::Constant(1000);  // Nm/rad
  sim::Vec7 hold_joint_damping = sim::Vec7::Constant(0.7);
  CommandRanges ranges;
  // The KRC's speed monitoring, checked every physics step: a joint faster than this (the LWR
  // 4+'s maxima, port/lwr4.hpp) stops the arm: CMD falls back to MON, KRL's impedance holds it.
  sim::Vec7 joint_speed_limit = sim::Vec7::Map(port::lwr4::kJointSpeedMaxDeg) * kRadiansPerDegree;
};

// What finish() did with the cycle.
enum class CycleOutcome : std::uint8_t { none, applied, fell_back };

class KrcCell {
 public:
  // The arm at its start pose held by KRL's impedance, then friOpen(period): MON. error() is
  // set when the period is not a whole number of physics steps.
  explicit KrcCell(const CellConfig& config);

  // The next measurement, filled from the arm and stamped by the KRC (sent at `now`).
  void measure(fri::MsrDatagram& msr, double now);
  // The cycle's deadline passed: the KRC's checks, the command applied or the arm held where
  // it is, then `periods` periods of physics. False once the simulation is in error.
  bool finish(int periods = 1);
  // finish() in two halves: the outcome (false if the command could not be set) ...
  bool conclude();
  // ... and the physics, alone for periods the loop skipped (the arm lives through them),
  // under the speed monitoring.
  bool advance(int periods);
  // Drive power: off engages the brakes where the arm is (sim::Simulation::set_brakes); on
  // releases them under KRL's impedance there. True when it changed.
  bool set_drives_powered(bool on);
  // The robot stops where it is: the strategy's hold (KRL's values) at the current pose and
  // joints, no feed-forward.
  void hold_here();

  // The command the remote's datagram drives under the strategy, every field it does not
  // command at the KRL's value: Cartesian (base frame, eq. 14) for strategy 20, joint for 10
  // and 30. False if the simulator refused it (then error()).
  bool apply(const fri::CommandData& c);

  CycleOutcome last_outcome() const { return outcome_; }
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  int steps_per_period() const { return steps_per_period_; }
  KrcInterface& krc() { return krc_; }
  const KrcInterface& krc() const { return krc_; }
  sim::Simulation& simulation() { return simulation_; }
  const sim::Simulation& simulation() const { return simulation_; }

 private:
  CellConfig config_;
  sim::Simulation simulation_;
  KrcInterface krc_;
  int steps_per_period_ = 0;
  CycleOutcome outcome_ = CycleOutcome::none;
  bool speed_stopped_ = false;  // a joint is above its limit: stopped, not yet released
  std::string error_;
};

}  // namespace incontact::krc
