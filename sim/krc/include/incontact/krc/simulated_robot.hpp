// The simulated KRC in real time: the ODE arm (incontact::sim) under the KRC's controller of
// the strategy (joint position, Cartesian impedance: eq. 14, joint impedance; KrcCell), the KRL
// program (KrlProgram: friOpen, wait for quality and the remote's ready flag, friStart, run,
// friStop, the stop request, friClose: port/krl/), and the FRI link with fault injection. One
// measurement per period, filled from the arm.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "incontact/impedance_command.hpp"
#include "incontact/krc/fault_injector.hpp"
#include "incontact/krc/krc_cell.hpp"
#include "incontact/krc/krc_interface.hpp"
#include "incontact/krc/krl_program.hpp"
#include "incontact/port/transport.hpp"
#include "incontact/port/udp_transport.hpp"
#include "incontact/sim/simulation.hpp"

namespace incontact::krc {

// The instant from which every fault acts and the outage and drives-off times count: friOpen,
// the first cycle in CMD, the first contact in CMD (|f| of the F/T wrench >=
// kFaultContactForce), the press (button travel >= kFaultPressTravel or lever angle >=
// kFaultPressAngle).
enum class FaultOrigin { open, cmd, contact, press };
inline constexpr double kFaultContactForce = 3.0;     // N
inline constexpr double kFaultPressTravel = 1e-3;     // m
inline constexpr double kFaultPressAngle = 0.0872665;  // rad (5 deg)
const char* to_string(FaultOrigin origin);
bool parse_fault_origin(const std::string& name, FaultOrigin& out);

// The cell (the arm, the period friOpen(T): 0.001..0.1 s, KRL's hold impedance, the command
// ranges) and the KRL program's and the link's settings.
struct RobotConfig : CellConfig, KrlConfig {
  port::Endpoint remote{port::kLoopback, port::fri::kDefaultRemotePort};
  double answer_window = 0.8;   // fraction of the period an answer may take to count
  FaultConfig faults;
  // From drives_off_at s after friOpen (negative: never), every drive is off for
  // drives_off_duration s: robot.power reports it, the brakes hold the arm where it was,
  // nothing is applied (docs/fri-port.md, "Drive power").
  double drives_off_at = -1;
  double drives_off_duration = 0;
  FaultOrigin fault_origin = FaultOrigin::open;  // of every fault, faults.outage_start and drives_off_at
  double status_period = 1.0;   // s between status lines (0: none)
};

// One cycle as the KRC saw it, for a trace (`incontact robot --trace`): the measurement sent
// (wire values: TCP frame, wire order), the answer applied if any, and the arm's own values in
// the base frame.
struct CycleRecord {
  double t = 0;                 // s since friOpen (this period's deadline)
  fri::MsrDatagram msr{};       // as sent
  bool applied = false;         // `answer` was applied this cycle
  fri::CommandData answer{};    // the remote's command (valid when applied)
  sim::Vec6 tool_wrench = sim::Vec6::Zero();  // the F/T wrench, tool on environment, base frame
  sim::Command command{};       // the simulator's eq. 14 inputs after the cycle (base frame)
};

// How well the real-time loop held its period (absolute deadlines t0 + kT on CLOCK_MONOTONIC).
struct LoopTiming {
  std::uint32_t cycles = 0;    // periods run: a measurement sent
  std::uint32_t skipped = 0;   // periods never run: the loop woke a whole period or more late
  std::uint32_t overruns = 0;  // cycles whose work ended after the next deadline
  double wake_p50 = 0, wake_p99 = 0, wake_p999 = 0, wake_max = 0;  // s, wake-up past the deadline
  double work_p99 = 0, work_max = 0;                // s, fill + physics of one cycle
  // s, a measurement sent -> its answer received, over the answers that came in time
  double answer_p50 = 0, answer_p99 = 0, answer_p999 = 0, answer_max = 0;
  int physics_steps = 0;                            // per period (period / dt)
};

struct RobotReport {
  bool completed = false;        // KRL ran to friStop/friClose without a simulation error
  std::string sim_error;
  int fri_starts = 0;
  int clicks = 0;
  double max_travel = 0;         // m, deepest button travel
  double max_lever_angle = 0;    // rad, the handle's largest turn
  bool reached_stop = false;     // the lever has been at its stop
  double max_setpoint_step = 0;  // m per cycle, between applied commands (KrcEvents::max_command_step)
  double max_start_offset = 0;   // m, the largest FRI offset (its translation) at a friStart
  double max_tcp_speed = 0;      // m/s
  double peak_force = 0;         // N, the largest |f| of the F/T wrench (what demonstrations record)
  double fault_origin_at = -1;   // s since friOpen when the fault origin came (negative: never)
  double cmd_time = 0;           // s spent in CMD
  KrcEvents events{};
  FaultCounters faults{};
  std::uint32_t misses = 0;
  LoopTiming timing{};
  std::string last_message;
};

// Runs the whole KRL program on `link` (bound by the caller). `log` gets status lines,
// `trace` (when set) every cycle.
RobotReport run_simulated_robot(const RobotConfig& config, port::UdpTransport& link,
                                const std::function<void(const std::string&)>& log,
                                const std::function<void(const CycleRecord&)>& trace = nullptr);

}  // namespace incontact::krc
