// End to end over loopback UDP, two real processes: `incontact robot` (the simulated KRC and
// arm, button scene) and `incontact controller` (the remote side with a fixture skill).
// Asserts the FRI story read from both processes' summary lines: handshake, commanding,
// bridging of losses, fallback + re-seed + restart after an outage, no setpoint jump, and,
// with eq. 12 integrated from the commanded x*, that the skill presses the button at 10 ms and
// at 1 ms. Both processes ask for SCHED_FIFO (--rt-priority); docs/fri-port.md.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "incontact/host/process.hpp"

namespace {

using incontact::host::Process;
using incontact::host::read_all;
using incontact::host::spawn;
using incontact::host::summary;
using incontact::host::wait_for;

// CPU time the hypervisor took from this VM (/proc/stat "steal", all CPUs), ms; 0 on bare
// metal. While it is stolen no guest process runs, whatever its priority.
double stolen_ms() {
  std::ifstream in("/proc/stat");
  std::string cpu;
  double v[8] = {};
  in >> cpu;
  for (double& x : v) in >> x;
  return cpu == "cpu" ? v[7] * 1000.0 / static_cast<double>(sysconf(_SC_CLK_TCK)) : 0.0;
}

struct RunResult {
  std::map<std::string, double> robot, controller;
  std::map<std::string, double> timing;  // the robot's real-time loop (robot timing: line)
  std::string robot_log, controller_log;
  int robot_exit = -1, controller_exit = -1;
  bool realtime = false;  // both processes got SCHED_FIFO
  double stolen_ms = 0;   // by the hypervisor during the run
};

RunResult run(const std::string& name, int port, int period_ms, const std::vector<std::string>& faults,
               const std::string& integrate = "measured", const char* model = INCONTACT_FIXTURE_MODEL) {
  const double run_time = 6.0;
  const std::string cli = INCONTACT_CLI;
  const std::string dir = ::testing::TempDir();
  const Process controller = spawn({cli, "controller", "--model", model, "--port",
                                    std::to_string(port), "--bind", "127.0.0.1", "--idle-exit", "1.0",
                                    "--duration", "60", "--integrate", integrate, "--rt-priority", "20"},
                                   dir + name + "_controller.log");
  usleep(300000);  // the controller binds its port
  std::vector<std::string> robot_args = {cli, "robot", "--scene", "button", "--period-ms", std::to_string(period_ms),
                                         "--port", std::to_string(port), "--run-time", std::to_string(run_time),
                                         "--rt-priority", "30"};
  robot_args.insert(robot_args.end(), faults.begin(), faults.end());
  const double stolen_before = stolen_ms();
  const Process robot = spawn(robot_args, dir + name + "_robot.log");
  RunResult r;
  r.robot_exit = wait_for(robot);
  r.controller_exit = wait_for(controller);
  r.robot_log = read_all(robot.out_path);
  r.controller_log = read_all(controller.out_path);
  r.stolen_ms = stolen_ms() - stolen_before;
  r.robot = summary(r.robot_log, "robot summary:");
  r.timing = summary(r.robot_log, "robot timing:");
  r.controller = summary(r.controller_log, "controller summary:");
  r.realtime = r.robot_log.find("robot: real-time: SCHED_FIFO") != std::string::npos &&
               r.controller_log.find("controller: real-time: SCHED_FIFO") != std::string::npos;
  const std::size_t at = r.robot_log.find("robot timing:");
  std::printf("[ %s ] %s", name.c_str(), at == std::string::npos ? "no timing line\n" : r.robot_log.substr(at).c_str());
  std::printf("[ %s ] SCHED_FIFO %s, %.0f ms of CPU stolen by the hypervisor during the run\n", name.c_str(),
              r.realtime ? "granted" : "refused", r.stolen_ms);
  return r;
}

// No fault injected: the controller's watchdog trips only once, after the robot's friClose
// (the remote then hears nothing), and the skill is seeded once. With `guaranteed_only` it is
// asserted only when the machine let the loops run (SCHED_FIFO granted, no CPU time stolen
// from the VM: a steal stalls both processes for milliseconds, 4 of which trip the watchdog
// at 1 ms); otherwise the figures are printed and the reason said.
void expect_link_held(const RunResult& r, const std::string& name, bool guaranteed_only) {
  if (guaranteed_only && (!r.realtime || r.stolen_ms > 0)) {
    std::printf("[ %s ] not asserted (no real-time guarantee in this run): link_losses=%.0f seeds=%.0f\n",
                name.c_str(), r.controller.at("link_losses"), r.controller.at("seeds"));
    return;
  }
  EXPECT_EQ(r.controller.at("link_losses"), 1) << r.controller_log;
  EXPECT_EQ(r.controller.at("seeds"), 1) << r.controller_log;
}

// The setpoint may move at most the remote's 0.25 m/s target speed per cycle (limits.hpp),
// and on a fallback the KRC holds where the arm is; both bounded by a few mm per cycle.
void expect_no_jump(const RunResult& r, int period_ms) {
  EXPECT_LT(r.robot.at("max_setpoint_step_mm"), 0.25 * period_ms + 3.0) << r.robot_log;
  EXPECT_LT(r.robot.at("max_tcp_speed"), 0.5) << r.robot_log;
}

void expect_commanded_to_the_end(const RunResult& r) {
  ASSERT_EQ(r.robot_exit, 0) << r.robot_log;
  ASSERT_EQ(r.controller_exit, 0) << r.controller_log;
  ASSERT_TRUE(r.robot.count("completed")) << r.robot_log;
  ASSERT_TRUE(r.controller.count("commanded")) << r.controller_log;
  EXPECT_EQ(r.robot.at("completed"), 1) << r.robot_log;
  EXPECT_GT(r.robot.at("cmd_time"), 5.0) << r.robot_log;
  EXPECT_GT(r.controller.at("commanded"), 0) << r.controller_log;
  EXPECT_EQ(r.controller.at("rejected_size") + r.controller.at("rejected_id"), 0) << r.controller_log;
}

// The button is pressed, with eq. 12 from the commanded x* (SkillOptions::position_integration)
// and the skill with broader states (fixtures/models/button_broad.model): the stiffness falls to
// its minimum on the cap, the belief moves through the press states by their durations, and
// their feed-forward force clicks the button, as in the paper (docs/fri-port.md, "Status").
// With button.model's narrow states that press is marginal: at 1 ms it stops at 2.46 mm.
TEST(EndToEnd, HandshakeThenCommandModeAt10msPressesTheButton) {
  const RunResult r = run("e2e_10ms", 49961, 10, {}, "commanded", INCONTACT_BROAD_MODEL);
  expect_commanded_to_the_end(r);
  EXPECT_EQ(r.robot.at("fallbacks"), 0) << r.robot_log;
  EXPECT_EQ(r.robot.at("fri_starts"), 1) << r.robot_log;
  EXPECT_EQ(r.robot.at("refused"), 0) << r.robot_log;
  EXPECT_EQ(r.robot.at("clicks"), 1) << r.robot_log;
  EXPECT_GT(r.robot.at("max_travel_mm"), 3.0) << r.robot_log;
  expect_link_held(r, "e2e_10ms", false);
  expect_no_jump(r, 10);
}

// 1 kHz: the robot's loop holds its absolute deadlines; under SCHED_FIFO no stall reaches the
// remote's watchdog (3 missed periods) even with the machine loaded, unless the hypervisor
// takes the VM's CPUs (expect_link_held). The robot's timing line is printed either way. The
// 10 ms model steps on every 10th measurement (port/skill_rate.hpp).
TEST(EndToEnd, HandshakeThenCommandModeAt1msPressesTheButton) {
  const RunResult r = run("e2e_1ms", 49962, 1, {}, "commanded", INCONTACT_BROAD_MODEL);
  expect_commanded_to_the_end(r);
  EXPECT_EQ(r.robot.at("fri_starts"), 1) << r.robot_log;
  EXPECT_EQ(r.robot.at("fallbacks"), 0) << r.robot_log;
  ASSERT_TRUE(r.timing.count("skipped")) << r.robot_log;
  EXPECT_EQ(r.robot.at("clicks"), 1) << r.robot_log;
  EXPECT_GT(r.robot.at("max_travel_mm"), 3.0) << r.robot_log;
  // one skill step per 10 commanded cycles (the first of each ten steps the skill)
  const double commanded = r.controller.at("commanded");
  EXPECT_GE(r.controller.at("skill_steps") * 10, commanded) << r.controller_log;
  EXPECT_LE(r.controller.at("skill_steps"), commanded / 10 + r.controller.at("seeds") + 1) << r.controller_log;
  expect_link_held(r, "e2e_1ms", true);
  expect_no_jump(r, 1);
}

// The press of HandshakeThenCommandModeAt10msPressesTheButton with 5 % of the measurements lost.
TEST(EndToEnd, FivePercentLossIsBridged) {
  const RunResult r =
      run("e2e_loss", 49963, 10, {"--drop", "0.05", "--seed", "3"}, "commanded", INCONTACT_BROAD_MODEL);
  expect_commanded_to_the_end(r);
  EXPECT_GT(r.robot.at("dropped"), 0) << r.robot_log;
  EXPECT_EQ(r.robot.at("fallbacks"), 0) << r.robot_log;  // single losses are bridged by the KRC
  EXPECT_EQ(r.robot.at("fri_starts"), 1) << r.robot_log;
  EXPECT_EQ(r.robot.at("clicks"), 1) << r.robot_log;
  // (the controller's watchdog may still trip when a loss meets a scheduling stall of the
  // simulator process on a loaded machine: a re-seed, not asserted here)
  expect_no_jump(r, 10);
}

TEST(EndToEnd, OutageOf200msFallsBackHoldsAndRecovers) {
  const RunResult r = run("e2e_outage", 49964, 10, {"--outage-at", "2.5", "--outage-ms", "200"});
  ASSERT_EQ(r.robot_exit, 0) << r.robot_log;
  ASSERT_EQ(r.controller_exit, 0) << r.controller_log;
  EXPECT_GE(r.robot.at("fallbacks"), 1) << r.robot_log;             // persistent misses -> MON
  EXPECT_GE(r.controller.at("link_losses"), 1) << r.controller_log;  // watchdog tripped
  EXPECT_GE(r.robot.at("fri_starts"), 2) << r.robot_log;            // the KRL restarted
  EXPECT_GE(r.controller.at("seeds"), 2) << r.controller_log;       // re-seeded, no stale target
  EXPECT_GT(r.robot.at("outage"), 0) << r.robot_log;
  expect_no_jump(r, 10);
}

}  // namespace
