#include "incontact/krc/simulated_robot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "incontact/port/wire_map.hpp"

namespace incontact::krc {

using port::Mat3;

namespace {

// The p-quantile of the samples (reorders them); 0 when there are none.
double quantile(std::vector<double>& v, double p) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

const char* to_string(FaultOrigin origin) {
  switch (origin) {
    case FaultOrigin::open: return "open";
    case FaultOrigin::cmd: return "cmd";
    case FaultOrigin::contact: return "contact";
    case FaultOrigin::press: return "press";
  }
  return "?";
}

bool parse_fault_origin(const std::string& name, FaultOrigin& out) {
  for (FaultOrigin o : {FaultOrigin::open, FaultOrigin::cmd, FaultOrigin::contact, FaultOrigin::press}) {
    if (name == to_string(o)) {
      out = o;
      return true;
    }
  }
  return false;
}

RobotReport run_simulated_robot(const RobotConfig& config, port::UdpTransport& link,
                                const std::function<void(const std::string&)>& log,
                                const std::function<void(const CycleRecord&)>& trace) {
  RobotReport report;
  KrcCell cell(config);
  KrcInterface& krc = cell.krc();
  const sim::Simulation& simulation = cell.simulation();
  FaultInjector faults(config.faults);
  const double never = std::numeric_limits<double>::infinity();
  double origin = config.fault_origin == FaultOrigin::open ? 0.0 : never;  // of the outage and drives off
  faults.set_origin(origin);
  if (origin == 0) report.fault_origin_at = 0;
  // The physics advances exactly one period per cycle (the arm's time is the wall clock's).
  if (!cell.ok()) {
    report.sim_error = cell.error();
    return report;
  }
  report.timing.physics_steps = cell.steps_per_period();
  log("KRL: friOpen(" + std::to_string(static_cast<int>(std::lround(config.period * 1000))) + " ms): " + krc.message());

  KrlProgram krl(config);
  const double t0 = port::monotonic_seconds();
  const auto since_open = [t0] { return port::monotonic_seconds() - t0; };
  double next_status = config.status_period;
  std::array<std::uint8_t, 2048> rx{};
  CycleRecord record;
  const double answer_window = config.answer_window * config.period;
  std::vector<double> wake_late, work, answer;
  const auto expected = static_cast<std::size_t>((config.run_time + config.ready_timeout) / config.period) + 16;
  wake_late.reserve(expected);
  work.reserve(expected);
  answer.reserve(expected);

  for (long k = 0; !krl.done();) {
    const double t_cycle = static_cast<double>(k) * config.period;  // this period's deadline, since friOpen
    ++report.timing.cycles;
    // 0. Drive power: switching off engages the brakes where the arm is.
    const double drives_off_from = origin + config.drives_off_at;
    const bool drives_on = !(config.drives_off_at >= 0 && t_cycle >= drives_off_from &&
                             t_cycle < drives_off_from + config.drives_off_duration);
    if (cell.set_drives_powered(drives_on)) {
      log(std::string("KRC: drives ") + (drives_on ? "on" : "off (brakes hold the arm)"));
    }
    // 1. KRL program step.
    krl.step(cell, t_cycle, log);
    if (krl.done()) break;

    // 2. Measurement out (through the fault injector).
    const double work_start = port::monotonic_seconds();
    fri::MsrDatagram msr;
    cell.measure(msr, since_open());
    std::array<std::uint8_t, fri::kMsrSize> bytes{};
    fri::encode(msr, bytes.data(), bytes.size());
    const double sent_at = since_open();
    faults.send(bytes.data(), bytes.size(), t_cycle);
    double work_time = port::monotonic_seconds() - work_start;

    // 3. Wait for the answer until the window closes (from the actual send: a cycle that
    // started late still gives the remote its window), releasing delayed datagrams on time.
    const double deadline = std::max(t_cycle, sent_at) + answer_window;
    for (bool answered = false; !answered;) {
      const double now = since_open();
      for (const auto& d : faults.due(now)) link.send(d.data(), d.size(), config.remote);
      if (now >= deadline) break;
      double until = deadline;
      const double next = faults.next_release();
      if (next >= 0 && next < until) until = next;
      link.set_receive_timeout(static_cast<std::uint32_t>(std::max(1.0, (until - now) * 1e6)));
      const port::Received r = link.receive(rx.data(), rx.size());
      if (r.status != port::ReceiveStatus::datagram) continue;
      if (!faults.pass_answer(since_open())) continue;
      answered = krc.receive(rx.data(), r.size, since_open()) == AnswerKind::on_time;
    }

    // 4. The cycle's outcome (apply the command, eq. 14 in the simulator, or hold), then
    // 5. physics for the period.
    const double outcome_start = port::monotonic_seconds();
    bool stepped = cell.conclude();
    if (krc.answered()) answer.push_back(krc.latency());
    if (cell.last_outcome() == CycleOutcome::fell_back) log("KRC: " + krc.message());
    if (trace) {
      record.t = t_cycle;
      record.msr = msr;
      record.applied = cell.last_outcome() == CycleOutcome::applied;
      record.answer = krc.last_answer().cmd;
      record.tool_wrench = simulation.tool_wrench();
      record.command = simulation.command();
      trace(record);
    }
    stepped = stepped && cell.advance(1);
    if (!stepped) {
      report.sim_error = cell.error();
      break;
    }
    report.max_tcp_speed = std::max(report.max_tcp_speed, simulation.tcp_twist().head<3>().norm());
    report.max_travel = std::max(report.max_travel, simulation.scene_state().button_travel);
    report.clicks = simulation.scene_state().click_count;
    report.max_lever_angle = std::max(report.max_lever_angle, simulation.scene_state().lever_angle);
    report.reached_stop = simulation.scene_state().reached_stop;
    const double force = simulation.tool_wrench().head<3>().norm();
    report.peak_force = std::max(report.peak_force, force);
    if (origin == never && krc.state() == fri::State::cmd) {
      const sim::SceneState& scene = simulation.scene_state();
      const bool came = config.fault_origin == FaultOrigin::cmd ||
                        (config.fault_origin == FaultOrigin::contact && force >= kFaultContactForce) ||
                        (config.fault_origin == FaultOrigin::press &&
                         (scene.button_travel >= kFaultPressTravel || scene.lever_angle >= kFaultPressAngle));
      if (came) {
        origin = t_cycle + config.period;  // from the next cycle on
        faults.set_origin(origin);
        report.fault_origin_at = origin;
        log(std::string("faults: origin ") + to_string(config.fault_origin) + " at t=" + std::to_string(origin));
      }
    }
    work_time += port::monotonic_seconds() - outcome_start;
    work.push_back(work_time);

    if (config.status_period > 0 && t_cycle >= next_status) {
      const fri::Statistics st = krc.statistics().statistics();
      char line[320];
      std::snprintf(line, sizeof line,
                    "t=%.1f state=%s quality=%s answer_rate=%.2f latency_us=%.0f misses=%u travel_mm=%.2f clicks=%d "
                    "skipped=%u overruns=%u",
                    t_cycle, fri::to_string(krc.state()), fri::to_string(krc.quality()), static_cast<double>(st.answer_rate),
                    static_cast<double>(st.latency) * 1e6, st.miss_counter, simulation.scene_state().button_travel * 1e3,
                    report.clicks, report.timing.skipped, report.timing.overruns);
      log(line);
      next_status += config.status_period;
    }

    // 6. Sleep to the next period's absolute deadline (clock_nanosleep TIMER_ABSTIME),
    // releasing delayed datagrams on time; late answers are taken (and counted) on the way.
    ++k;
    if (since_open() > static_cast<double>(k) * config.period) ++report.timing.overruns;
    for (;;) {
      const double now = since_open();
      for (const auto& d : faults.due(now)) link.send(d.data(), d.size(), config.remote);
      for (port::Received r = link.poll(rx.data(), rx.size()); r.status == port::ReceiveStatus::datagram;
           r = link.poll(rx.data(), rx.size())) {
        if (faults.pass_answer(since_open())) krc.receive(rx.data(), r.size, since_open());
      }
      const double wake = static_cast<double>(k) * config.period;
      if (now >= wake) break;
      const double next = faults.next_release();
      port::sleep_until(t0 + (next >= 0 && next < wake ? next : wake));
    }
    // Woke a whole period or more late: those periods are skipped (no measurement, like a
    // lost one to the remote), never run back to back; the arm still lives through them.
    const double late = since_open() - static_cast<double>(k) * config.period;
    wake_late.push_back(late);
    if (late >= config.period) {
      const long skip = static_cast<long>(late / config.period);
      report.timing.skipped += static_cast<std::uint32_t>(skip);
      k += skip;
      cell.advance(static_cast<int>(skip));
    }
  }
  if (!krl.done()) {  // a simulation error ended the loop: friStop before friClose all the same
    krc.fri_stop();
    log("KRL: friStop(): " + krc.message());
  }
  report.fri_starts = krl.fri_starts();
  report.completed = krl.completed();
  report.cmd_time = krl.cmd_time();
  report.max_start_offset = krl.max_start_offset();
  krc.fri_close();
  log("KRL: friClose(): " + krc.message());
  report.events = krc.events();
  report.max_setpoint_step = krc.events().max_command_step;
  report.faults = faults.counters();
  report.misses = krc.statistics().total_misses();
  report.last_message = krc.message();
  report.timing.wake_max = wake_late.empty() ? 0 : *std::max_element(wake_late.begin(), wake_late.end());
  report.timing.work_max = work.empty() ? 0 : *std::max_element(work.begin(), work.end());
  report.timing.answer_max = answer.empty() ? 0 : *std::max_element(answer.begin(), answer.end());
  report.timing.answer_p999 = quantile(answer, 0.999);
  report.timing.answer_p99 = quantile(answer, 0.99);
  report.timing.answer_p50 = quantile(answer, 0.50);
  report.timing.wake_p999 = quantile(wake_late, 0.999);
  report.timing.wake_p99 = quantile(wake_late, 0.99);
  report.timing.wake_p50 = quantile(wake_late, 0.50);
  report.timing.work_p99 = quantile(work, 0.99);
  if (!report.sim_error.empty()) report.completed = false;
  return report;
}

}  // namespace incontact::krc
