// One end-to-end run over loopback UDP, two real processes: `incontact controller` (the remote
// side, any free port) and `incontact robot` (the simulated KRC and arm, button scene), both
// asking for SCHED_FIFO, the platform watched meanwhile (realtime_platform.hpp); optionally a
// third party (this test process) sending forged measurements to the controller, and a stall of
// the controller (SIGSTOP, then SIGCONT). The summary lines of both processes are read back.
#pragma once

#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "fri_test_util.hpp"
#include "incontact/host/process.hpp"
#include "incontact/port/codec.hpp"
#include "incontact/port/udp_transport.hpp"
#include "realtime_platform.hpp"

namespace incontact::test {

struct RunResult {
  std::map<std::string, double> robot, controller;
  std::map<std::string, double> timing;  // the robot's real-time loop (robot timing: line)
  std::string robot_log, controller_log;
  int robot_exit = -1, controller_exit = -1;
  bool realtime = false;    // both processes got SCHED_FIFO
  double period_ms = 10;
  int forged_sent = 0;      // measurements the third party sent
  bool held = false;        // the platform held the period (PlatformRecord::held)
  std::string platform;     // what the platform did, when it did not hold
};

inline double value(const std::map<std::string, double>& m, const char* key) {
  const auto it = m.find(key);
  return it == m.end() ? -1 : it->second;
}

// Shorter stalls than 2 periods cost at most a bridged miss or a skipped period; the watchdog
// trips at 3 missed periods and the KRC falls back at 5 misses in a row, by design. The claims
// of a run whose platform did not hold are not checked: the test is skipped (ctest reports
// it), with what the platform did; both exit codes are asserted first, so a crash is never a skip.
#define SKIP_UNLESS_THE_PLATFORM_HELD(r)                                                                        \
  ASSERT_EQ((r).robot_exit, 0) << (r).robot_log;                                                                \
  ASSERT_EQ((r).controller_exit, 0) << (r).controller_log;                                                      \
  if (!(r).held)                                                                                                \
  GTEST_SKIP() << (r).platform << "; fri_starts=" << value((r).robot, "fri_starts")                             \
               << " fallbacks=" << value((r).robot, "fallbacks") << " link_losses="                             \
               << value((r).controller, "link_losses") << " seeds=" << value((r).controller, "seeds")

struct RunOptions {
  std::vector<std::string> robot;       // extra `incontact robot` arguments (faults, ...)
  std::vector<std::string> controller;  // extra `incontact controller` arguments
  std::string integrate = "measured";
  std::string model = INCONTACT_FIXTURE_MODEL;
  // > 0: a third process (this one) sends forged CMD measurements to the controller every
  // forge_period_ms from its own port, from forge_after s after the robot starts (the KRC
  // then speaks to the controller already) until the robot ends.
  int forge_period_ms = 0;
  double forge_after = 1.5;
  // > 0: the controller is stopped (SIGSTOP) stall_at seconds after the robot starts, for stall_ms.
  double stall_at = 0;
  int stall_ms = 0;
};

// The controller binds any free port (several test runs may share the machine) and says which.
inline long controller_port(const std::string& log_path) {
  const std::string marker = "listening on UDP port ";
  for (int i = 0; i < 200; ++i) {
    const std::string log = host::read_all(log_path);
    const std::size_t at = log.find(marker);
    if (at != std::string::npos && log.find('\n', at) != std::string::npos) {
      return std::atol(log.c_str() + at + marker.size());
    }
    usleep(25000);
  }
  return -1;
}

// A plausible CMD measurement from someone who is not the KRC: the button scene's start pose
// (the KRL's home, TCP at (0.55, 0, 0.255) m, axes the base's) 5 cm higher, every drive on.
inline void forge(int period_ms, double after, long port, const std::atomic<bool>& running, int& sent) {
  port::UdpTransport socket;
  if (!socket.open(port::test::any_loopback_port(0))) return;
  const port::Endpoint to{port::kLoopback, static_cast<std::uint16_t>(port)};
  std::uint8_t buffer[port::fri::kMsrSize];
  std::uint16_t seq = 30000;
  const auto start = std::chrono::steady_clock::now() + std::chrono::duration<double>(after);
  while (running && std::chrono::steady_clock::now() < start) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  while (running) {
    const port::fri::MsrDatagram m = port::test::measurement(port::fri::State::cmd, seq++, 0.55f, 0.0f, 0.305f,
                                                             port::fri::Quality::perfect,
                                                             static_cast<float>(period_ms) * 1e-3f);
    const std::size_t n = port::fri::encode(m, buffer, sizeof buffer);
    if (n > 0 && socket.send(buffer, n, to)) ++sent;
    std::this_thread::sleep_for(std::chrono::milliseconds(period_ms));
  }
}

inline RunResult run(const std::string& name, int period_ms, const RunOptions& o) {
  const double run_time = 6.0;
  const std::string cli = INCONTACT_CLI;
  const std::string dir = ::testing::TempDir() + "incontact_" + std::to_string(getpid()) + "_";
  RunResult r;
  r.period_ms = period_ms;
  std::vector<std::string> controller_args = {cli, "controller", "--model", o.model, "--port", "0", "--bind",
                                              "127.0.0.1", "--idle-exit", "1.0", "--duration", "60", "--integrate",
                                              o.integrate, "--rt-priority", "20"};
  controller_args.insert(controller_args.end(), o.controller.begin(), o.controller.end());
  PlatformRecord platform;
  const host::Process controller = host::spawn(controller_args, dir + name + "_controller.log");
  const long port = controller_port(controller.out_path);
  EXPECT_GT(port, 0) << host::read_all(controller.out_path);
  std::vector<std::string> robot_args = {cli, "robot", "--scene", "button", "--period-ms", std::to_string(period_ms),
                                         "--port", std::to_string(port), "--run-time", std::to_string(run_time),
                                         "--rt-priority", "30"};
  robot_args.insert(robot_args.end(), o.robot.begin(), o.robot.end());
  const host::Process robot = host::spawn(robot_args, dir + name + "_robot.log");
  std::atomic<bool> forging{o.forge_period_ms > 0};
  std::thread forger;
  if (forging) forger = std::thread([&] { forge(o.forge_period_ms, o.forge_after, port, forging, r.forged_sent); });
  if (o.stall_ms > 0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(o.stall_at));
    kill(controller.pid, SIGSTOP);
    std::this_thread::sleep_for(std::chrono::milliseconds(o.stall_ms));
    kill(controller.pid, SIGCONT);
  }
  r.robot_exit = host::wait_for(robot);
  forging = false;
  if (forger.joinable()) forger.join();
  r.controller_exit = host::wait_for(controller);
  platform.finish();
  r.robot_log = host::read_all(robot.out_path);
  r.controller_log = host::read_all(controller.out_path);
  r.robot = host::summary(r.robot_log, "robot summary:");
  r.timing = host::summary(r.robot_log, "robot timing:");
  r.controller = host::summary(r.controller_log, "controller summary:");
  r.realtime = r.robot_log.find("robot: real-time: SCHED_FIFO") != std::string::npos &&
               r.controller_log.find("controller: real-time: SCHED_FIFO") != std::string::npos;
  r.held = platform.held(r.realtime, period_ms);
  r.platform = platform.describe(r.realtime, period_ms);
  const std::size_t at = r.robot_log.find("robot timing:");
  std::printf("[ %s ] %s", name.c_str(), at == std::string::npos ? "no timing line\n" : r.robot_log.substr(at).c_str());
  std::printf("[ %s ] SCHED_FIFO %s, %.0f ms of CPU stolen, a top-priority thread woke up to %.2f ms late\n",
              name.c_str(), r.realtime && platform.monitor_realtime() ? "granted" : "refused", platform.stolen(),
              platform.max_stall());
  return r;
}

}  // namespace incontact::test
