#include "incontact/experiment/fri_loop.hpp"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>

#include "incontact/host/any_skill_client.hpp"
#include "incontact/host/csv.hpp"
#include "incontact/host/process.hpp"
#include "incontact/krc/simulated_robot.hpp"
#include "incontact/port/remote_loop.hpp"
#include "incontact/port/skill_rate.hpp"
#include "incontact/port/udp_transport.hpp"
#include "incontact/port/wire_map.hpp"

namespace incontact::experiment {

namespace {

// AnySkillClient with the condition's feed applied to every command, holds included (they
// carry no wrench, and constant stiffness is what a hold has anyway).
class FedClient {
 public:
  using Scalar = double;
  FedClient(host::AnySkillClient& client, const LoopSettings& settings) : client_(client), settings_(settings) {}
  void seed(const Pose<double>& mirrored) { client_.seed(mirrored); }
  ImpedanceCommand<double> command(const port::Measurement<double>& m) {
    ImpedanceCommand<double> c = client_.command(m);
    apply_feed(settings_, c);
    return c;
  }

 private:
  host::AnySkillClient& client_;
  const LoopSettings& settings_;
};

// The trace row of one skill step: the measurement as received and the reply as sent.
template <class Session>
TraceRow row_of(const Session& session, const host::AnySkillStep& step, double t) {
  TraceRow row;
  const port::fri::MsrDatagram& m = session.last_measurement();
  const port::Mat3<double> r = port::rotation_of<double>(m.data.msr_cart_pos);
  row.t = t;
  row.measured = port::pose_from_frame<double>(m.data.msr_cart_pos);
  row.measured_wrench = port::wrench_from_est_ext_tcp_ft<double>(m.data.est_ext_tcp_ft, r);
  row.command = port::command_from_wire<double>(session.last_reply().cmd, r);
  row.belief = step.belief;
  row.status = step.status;
  return row;
}


// The robot's arguments: the scene, the period, the remote's port, the run and its sensor.
std::vector<std::string> robot_arguments(const FriSettings& fri, std::uint16_t port, double run_time) {
  char number[3][32];
  std::snprintf(number[0], sizeof number[0], "%.17g", fri.z_offset);
  std::snprintf(number[1], sizeof number[1], "%.6f", run_time);
  std::snprintf(number[2], sizeof number[2], "%.3f", fri.ready_timeout);
  std::vector<std::string> args = {
      fri.cli, "robot", "--scene", fri.scene, "--z-offset", number[0], "--period-ms", std::to_string(fri.period_ms),
      "--port", std::to_string(port), "--run-time", number[1], "--ready-timeout", number[2],
      "--max-starts", std::to_string(fri.max_starts), "--status-period", "0", "--seed", std::to_string(fri.fault_seed)};
  if (fri.sensor_seed >= 0) {
    args.push_back("--sensor-seed");
    args.push_back(std::to_string(fri.sensor_seed));
  }
  args.insert(args.end(), fri.scene_options.begin(), fri.scene_options.end());
  args.insert(args.end(), fri.robot_options.begin(), fri.robot_options.end());
  return args;
}

// What the robot's summary and timing lines say; false (error set) if it did not complete.
bool read_robot_outcome(const FriSettings& fri, int exit_code, FriOutcome& outcome, std::string& error) {
  const std::string log = host::read_all(fri.robot_log);
  const std::map<std::string, double> s = host::summary(log, "robot summary:");
  const std::map<std::string, double> t = host::summary(log, "robot timing:");
  auto get = [](const std::map<std::string, double>& m, const char* key) {
    const auto it = m.find(key);
    return it == m.end() ? 0.0 : it->second;
  };
  outcome.completed = exit_code == 0 && get(s, "completed") == 1;
  outcome.fri_starts = static_cast<int>(get(s, "fri_starts"));
  outcome.fallbacks = static_cast<int>(get(s, "fallbacks"));
  outcome.clicks = static_cast<int>(get(s, "clicks"));
  outcome.max_travel = get(s, "max_travel_mm") * 1e-3;
  outcome.reached_stop = get(s, "reached_stop") == 1;
  outcome.max_lever_angle = get(s, "max_lever_deg") * 3.14159265358979323846 / 180.0;
  outcome.sent = static_cast<unsigned>(get(s, "sent"));
  outcome.answered = static_cast<unsigned>(get(s, "answered"));
  outcome.misses = static_cast<unsigned>(get(s, "misses"));
  outcome.sim_failed = get(s, "sim_failed") == 1 || s.empty();
  outcome.peak_force = get(s, "peak_force_n");
  outcome.max_tcp_speed = get(s, "max_tcp_speed");
  outcome.fault_origin_at = s.count("fault_origin_s") ? get(s, "fault_origin_s") : -1;
  outcome.answer_p50 = get(t, "answer_p50_us") * 1e-6;
  outcome.answer_p99 = get(t, "answer_p99_us") * 1e-6;
  outcome.answer_p999 = get(t, "answer_p999_us") * 1e-6;
  outcome.answer_max = get(t, "answer_max_us") * 1e-6;
  if (!outcome.completed) {
    error = "the robot process did not complete (exit " + std::to_string(exit_code) + "): see " + fri.robot_log;
    return false;
  }
  return true;
}

// An executable named without a slash, looked up in PATH as a shell would.
std::string executable_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return name;
}

// The port a controller bound (its line "listening on UDP port N"), -1 if it said none in time.
long listening_port(const host::Process& remote, double timeout) {
  const std::string marker = "listening on UDP port ";
  int exit_code = 0;
  for (double waited = 0; waited < timeout; waited += 0.025) {
    const std::string log = host::read_all(remote.out_path);
    const std::size_t at = log.find(marker);
    if (at != std::string::npos && log.find('\n', at) != std::string::npos) {
      return std::atol(log.c_str() + at + marker.size());
    }
    if (host::try_wait(remote, exit_code)) return -1;
    usleep(25000);
  }
  return -1;
}

// The rows of the robot's trace (`incontact robot --trace`) in CMD with an answer applied: the
// measurement as sent, converted as row_of does, and the command the simulator ran.
bool rows_of_robot_trace(const std::string& path, std::vector<TraceRow>& rows, std::string& error) {
  host::CsvTable table;
  if (!host::read_numeric_csv(path, table, error)) return false;
  const char* const names[] = {"t", "state", "applied", "x", "y", "z", "r00", "r01", "r02", "r10", "r11", "r12",
                               "r20", "r21", "r22", "est_fx", "est_fy", "est_fz", "est_tz", "est_ty", "est_tx",
                               "cmd_fx", "cmd_kx", "cmd_x", "cmd_qw"};
  std::map<std::string, int> at;
  for (const char* name : names) {
    at[name] = table.column(name);
    if (at[name] < 0) {
      error = path + ": no column " + name;
      return false;
    }
  }
  const int position[3] = {3, 7, 11};
  for (const std::vector<double>& v : table.rows) {
    if (v[static_cast<std::size_t>(at["state"])] != static_cast<double>(port::fri::State::cmd) ||
        v[static_cast<std::size_t>(at["applied"])] != 1) {
      continue;
    }
    port::fri::FrameArray frame{};
    for (int i = 0; i < 3; ++i) {
      frame[static_cast<std::size_t>(position[i])] = static_cast<float>(v[static_cast<std::size_t>(at["x"] + i)]);
      for (int j = 0; j < 3; ++j) {
        frame[static_cast<std::size_t>(4 * i + j)] = static_cast<float>(v[static_cast<std::size_t>(at["r00"] + 3 * i + j)]);
      }
    }
    port::fri::CartArray est{};
    for (int i = 0; i < 6; ++i) est[static_cast<std::size_t>(i)] = static_cast<float>(v[static_cast<std::size_t>(at["est_fx"] + i)]);
    TraceRow row;
    row.t = v[static_cast<std::size_t>(at["t"])];
    row.measured = port::pose_from_frame<double>(frame);
    row.measured_wrench = port::wrench_from_est_ext_tcp_ft<double>(est, port::rotation_of<double>(frame));
    for (int i = 0; i < 6; ++i) {
      row.command.wrench(i) = v[static_cast<std::size_t>(at["cmd_fx"] + i)];
      row.command.stiffness(i) = v[static_cast<std::size_t>(at["cmd_kx"] + i)];
    }
    for (int i = 0; i < 3; ++i) row.command.pose.position(i) = v[static_cast<std::size_t>(at["cmd_x"] + i)];
    for (int i = 0; i < 4; ++i) row.command.pose.orientation(i) = v[static_cast<std::size_t>(at["cmd_qw"] + i)];
    rows.push_back(row);
  }
  if (!rows.empty()) {
    const double t0 = rows.front().t;
    for (TraceRow& r : rows) r.t -= t0;
  }
  return true;
}

// The remote side as its own process (FriSettings::remote): the controller, then the robot
// aimed at the port it bound; the rows from the robot's trace.
bool run_remote_fri_loop(const LoopSettings& settings, double period, const FriSettings& fri,
                         std::vector<TraceRow>& rows, FriOutcome& outcome, std::string& error) {
  const double run_time = settings.ticks * period;
  char limit[32];
  std::snprintf(limit, sizeof limit, "%.3f", run_time + fri.ready_timeout + 60);
  std::vector<std::string> args = fri.remote;
  args[0] = executable_path(args[0]);
  // As deployed: the remote under SCHED_FIFO 20, the robot at 30 (the end-to-end tests' pair;
  // each falls back to the normal scheduler where the system refuses).
  args.insert(args.end(), {"--model", fri.model, "--port", "0", "--bind", "127.0.0.1", "--idle-exit", "1.0",
                           "--duration", limit, "--status-period", "0", "--rt-priority", "20"});
  const host::Process remote = host::spawn(args, fri.remote_log);
  if (remote.pid < 0) {
    error = "cannot start the remote " + fri.remote[0];
    return false;
  }
  const long port = listening_port(remote, 30);
  if (port <= 0 || port > 65535) {
    kill(remote.pid, SIGTERM);
    host::wait_for(remote);
    error = "the remote did not say its UDP port: see " + fri.remote_log;
    return false;
  }
  const std::string trace = fri.robot_log + ".csv";
  std::vector<std::string> robot_args = robot_arguments(fri, static_cast<std::uint16_t>(port), run_time);
  robot_args.insert(robot_args.end(), {"--trace", trace, "--rt-priority", "30"});
  const host::Process robot = host::spawn(robot_args, fri.robot_log);
  if (robot.pid < 0) {
    kill(remote.pid, SIGTERM);
    host::wait_for(remote);
    error = "cannot start " + fri.cli + " robot";
    return false;
  }
  const int robot_exit = host::wait_for(robot);
  const int remote_exit = host::wait_for(remote);
  // `incontact controller`'s summary, or a board firmware's (tests/target/firmware/fri_board.cpp)
  const std::string remote_log = host::read_all(fri.remote_log);
  std::map<std::string, double> c = host::summary(remote_log, "controller summary:");
  if (c.empty()) c = host::summary(remote_log, "fri_board summary:");
  auto get = [&c](const char* key) { const auto it = c.find(key); return it == c.end() ? 0.0 : it->second; };
  outcome.link_losses = static_cast<unsigned>(get("link_losses"));
  outcome.cycles_commanded = static_cast<unsigned>(get("commanded"));
  outcome.skill_steps = static_cast<unsigned>(get("skill_steps"));
  if (!read_robot_outcome(fri, robot_exit, outcome, error)) return false;
  if (remote_exit != 0) {
    outcome.completed = false;
    error = "the remote exited with " + std::to_string(remote_exit) + ": see " + fri.remote_log;
    return false;
  }
  return rows_of_robot_trace(trace, rows, error);
}

}  // namespace

std::vector<std::string> command_words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  std::string w;
  while (in >> w) words.push_back(w);
  return words;
}

bool run_fri_loop(host::AnySkill& skill, const LoopSettings& settings, const FriSettings& fri, std::vector<TraceRow>& rows,
                  FriOutcome& outcome, std::string& error) {
  rows.clear();
  outcome = FriOutcome{};
  if (!fri.remote.empty()) return run_remote_fri_loop(settings, skill.period(), fri, rows, outcome, error);
  port::SessionConfig<double> config;
  config.default_period = skill.period();
  config.limits = settings.limits;
  auto client = std::make_unique<host::AnySkillClient>(skill, config);
  FedClient fed(*client, settings);
  port::SkillRate<FedClient> rate(fed, skill.period());
  auto session = std::make_unique<port::Session<port::SkillRate<FedClient>>>(rate, config);
  port::UdpTransport transport;
  port::UdpConfig udp;
  udp.port = 0;  // any free port; the robot is told which
  udp.bind_address = port::kLoopback;
  udp.receive_timeout_us = static_cast<std::uint32_t>(fri.period_ms * 1000 / 4);
  if (!transport.open(udp)) {
    error = "cannot open a UDP socket on loopback";
    return false;
  }
  const host::Process robot =
      host::spawn(robot_arguments(fri, transport.local_port(), settings.ticks * skill.period()), fri.robot_log);
  if (robot.pid < 0) {
    error = "cannot start " + fri.cli + " robot";
    return false;
  }
  auto buffers = std::make_unique<port::CycleBuffers>();
  port::KrcPeer krc;  // the robot process, once it has spoken
  rows.reserve(static_cast<std::size_t>(settings.ticks) + 16);
  double start = -1;
  int exit_code = -1;
  std::uint32_t commanded = 0;
  while (!host::try_wait(robot, exit_code)) {
    const port::ReceiveStatus r = port::remote_cycle(transport, *session, krc, *buffers, &port::monotonic_seconds);
    if (r != port::ReceiveStatus::datagram || session->counters().cycles_commanded == commanded) continue;
    commanded = session->counters().cycles_commanded;
    if (!rate.stepped()) continue;
    const double now = port::monotonic_seconds();
    if (start < 0) start = now;
    rows.push_back(row_of(*session, client->last_step(), now - start));
    if (fri.stall_ms > 0 && outcome.stalled_at < 0 && rows.back().measured_wrench.head<3>().norm() >= krc::kFaultContactForce) {
      outcome.stalled_at = now - start;
      usleep(static_cast<useconds_t>(fri.stall_ms * 1e3));  // the measurements wait in the socket meanwhile
    }
  }
  outcome.link_losses = session->counters().link_losses;
  outcome.cycles_commanded = session->counters().cycles_commanded;
  outcome.skill_steps = rate.skill_steps();
  return read_robot_outcome(fri, exit_code, outcome, error);
}

}  // namespace incontact::experiment
