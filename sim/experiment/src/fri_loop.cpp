#include "incontact/experiment/fri_loop.hpp"

#include <cstdio>
#include <map>
#include <memory>

#include "incontact/host/any_skill_client.hpp"
#include "incontact/host/process.hpp"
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

}  // namespace

bool run_fri_loop(host::AnySkill& skill, const LoopSettings& settings, const FriSettings& fri, std::vector<TraceRow>& rows,
                  FriOutcome& outcome, std::string& error) {
  rows.clear();
  outcome = FriOutcome{};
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
  const double run_time = settings.ticks * skill.period();
  char number[3][32];
  std::snprintf(number[0], sizeof number[0], "%.17g", fri.z_offset);
  std::snprintf(number[1], sizeof number[1], "%.6f", run_time);
  std::snprintf(number[2], sizeof number[2], "%.3f", fri.ready_timeout);
  std::vector<std::string> robot_args = {
      fri.cli, "robot", "--scene", fri.scene, "--z-offset", number[0], "--period-ms", std::to_string(fri.period_ms),
      "--port", std::to_string(transport.local_port()), "--run-time", number[1], "--ready-timeout", number[2],
      "--max-starts", "1", "--status-period", "0"};
  if (fri.sensor_seed >= 0) {
    robot_args.push_back("--sensor-seed");
    robot_args.push_back(std::to_string(fri.sensor_seed));
  }
  robot_args.insert(robot_args.end(), fri.scene_options.begin(), fri.scene_options.end());
  const host::Process robot = host::spawn(robot_args, fri.robot_log);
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
  }
  const std::string log = host::read_all(fri.robot_log);
  const std::map<std::string, double> s = host::summary(log, "robot summary:");
  auto get = [&s](const char* key) { const auto it = s.find(key); return it == s.end() ? 0.0 : it->second; };
  outcome.completed = exit_code == 0 && get("completed") == 1;
  outcome.fri_starts = static_cast<int>(get("fri_starts"));
  outcome.fallbacks = static_cast<int>(get("fallbacks"));
  outcome.clicks = static_cast<int>(get("clicks"));
  outcome.max_travel = get("max_travel_mm") * 1e-3;
  outcome.reached_stop = get("reached_stop") == 1;
  outcome.max_lever_angle = get("max_lever_deg") * 3.14159265358979323846 / 180.0;
  outcome.link_losses = session->counters().link_losses;
  outcome.cycles_commanded = session->counters().cycles_commanded;
  outcome.skill_steps = rate.skill_steps();
  if (!outcome.completed) {
    error = "the robot process did not complete (exit " + std::to_string(exit_code) + "): see " + fri.robot_log;
    return false;
  }
  return true;
}

}  // namespace incontact::experiment
