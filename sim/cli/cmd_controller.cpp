// `incontact controller --model M [--port P]`: the FRI remote side a Linux board runs. Loads
// the model, answers every KRC measurement at once (port::Session), runs the skill in CMD,
// prints one status line per second and a summary at exit (docs/fri-port.md).
#include <csignal>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include <arpa/inet.h>

#include "any_skill_client.hpp"
#include "args.hpp"
#include "line_log.hpp"
#include "incontact/port/remote_loop.hpp"
#include "incontact/port/session.hpp"
#include "incontact/port/skill_client.hpp"
#include "incontact/port/skill_rate.hpp"
#include "incontact/port/udp_transport.hpp"
#include "incontact/port/wire_map.hpp"

namespace {

using incontact::cli::Args;
using incontact::cli::Command;
using incontact::cli::usage_error;
namespace port = incontact::port;
namespace fri = incontact::port::fri;

extern const Command& self();

// The receive timeout while nothing arrives: the watchdog looks four times per period.
std::uint32_t poll_timeout_us(double period) { return static_cast<std::uint32_t>(period * 1e6 / 4); }

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

struct Request {
  std::string model_path;
  incontact::SkillOptions options;
  port::UdpConfig udp;
  double duration = 0;   // s, 0 = until stopped
  double idle_exit = 0;  // s without any datagram (after the first) -> exit; 0 = never
  double status_period = 1.0;
  double wrench_margin = 2.0;
  std::string trace_path;  // one row per commanded cycle; empty: none
  long rt_priority = 0;    // SCHED_FIFO priority; 0: normal scheduler
};

// One trace row per commanded cycle, base frame: the measurement, the skill's own command and
// what the session sent after the limits (port/limits.hpp).
const char* trace_header() {
  return "t,x,y,z,fx,fy,fz,skill_x,skill_y,skill_z,skill_fz,skill_kz,cmd_x,cmd_y,cmd_z,cmd_fx,cmd_fy,cmd_fz,"
             "cmd_kx,cmd_ky,cmd_kz,belief,status";
}

template <class Session, class Client>
void trace_row(incontact::cli::LineLog& trace, double t, const Session& s, const Client& client) {
  const fri::MsrDatagram& m = s.last_measurement();
  const port::Mat3<double> r = port::rotation_of<double>(m.data.msr_cart_pos);
  const port::Vec3<double> x = port::translation_of<double>(m.data.msr_cart_pos);
  const port::Vec6<double> w = port::wrench_from_est_ext_tcp_ft<double>(m.data.est_ext_tcp_ft, r);
  const port::CartesianCommand<double> sent = port::command_from_wire<double>(s.last_reply().cmd, r);
  const port::Vec3<double>& xc = sent.pose.position;
  const port::Vec6<double>& wc = sent.wrench;
  const port::Vec6<double>& kc = sent.stiffness;
  const incontact::cli::SkillStep& k = client.last_step();
  char row[400];
  std::snprintf(row, sizeof row, "%.4f,%.6f,%.6f,%.6f,%.3f,%.3f,%.3f,%.6f,%.6f,%.6f,%.3f,%.1f,%.6f,%.6f,%.6f,%.3f,%.3f,%.3f,%.1f,%.1f,%.1f,%d,%u\n",
               t, x(0), x(1), x(2), w(0), w(1), w(2), k.position(0), k.position(1), k.position(2), k.wrench(2),
               k.stiffness(2), xc(0), xc(1), xc(2), wc(0), wc(1), wc(2), kc(0), kc(1), kc(2),
               client.belief_argmax(), static_cast<unsigned>(k.status));
  trace.write(row);
}

template <class Session, class Client>
void print_status(incontact::cli::LineLog& log, double t, const Session& s, const Client& client) {
  const port::SessionCounters& c = s.counters();
  char line[320];
  std::snprintf(line, sizeof line, "t=%.1f state=%s krc=%s quality=%s cycles=%u commanded=%u misses=%u rejected=%u seeds=%u "
              "losses=%u belief=%d status=%u",
              t, port::to_string(s.state()), fri::to_string(s.krc_state()), fri::to_string(s.quality()), c.accepted,
              c.cycles_commanded, s.last_measurement().intf.stat.miss_counter,
              c.rejected_size + c.rejected_packet_size + c.rejected_id + c.rejected_non_finite + c.rejected_frame,
              c.seeds, c.link_losses, client.belief_argmax(), static_cast<unsigned>(client.last_status()));
  log.write(line);
}

int run_skill(const Request& rq) {
  std::string error;
  const std::unique_ptr<incontact::cli::AnySkill> skill = incontact::cli::load_skill(rq.model_path, rq.options, error);
  if (!skill) {
    std::fprintf(stderr, "incontact controller: %s\n", error.c_str());
    return 1;
  }
  port::SessionConfig<double> config;
  config.default_period = skill->period();
  skill->wrench_envelope(config.limits.wrench_min, config.limits.wrench_max);
  config.limits.wrench_margin.head<3>().setConstant(rq.wrench_margin);
  config.limits.wrench_margin.tail<3>().setConstant(rq.wrench_margin / 10);

  auto client = std::make_unique<incontact::cli::AnySkillClient>(*skill, config);
  // The skill steps at its model's period whatever the KRC's (port/skill_rate.hpp).
  auto rate = std::make_unique<port::SkillRate<incontact::cli::AnySkillClient>>(*client, skill->period());
  auto session = std::make_unique<port::Session<port::SkillRate<incontact::cli::AnySkillClient>>>(*rate, config);
  port::UdpTransport transport;
  port::UdpConfig udp = rq.udp;
  udp.receive_timeout_us = poll_timeout_us(session->period());
  if (!transport.open(udp)) {
    std::fprintf(stderr, "incontact controller: cannot bind UDP port %u: %s\n", udp.port, std::strerror(errno));
    return 1;
  }
  std::printf("controller: model %s (%d states, force_dim %d, eq. 12 from the %s pose), listening on UDP port %u\n",
              rq.model_path.c_str(), skill->states(), skill->force_dim(),
              rq.options.position_integration == incontact::PositionIntegration::commanded ? "commanded" : "measured",
              transport.local_port());
  if (rq.rt_priority > 0) {
    if (port::request_realtime(static_cast<int>(rq.rt_priority))) {
      std::printf("controller: real-time: SCHED_FIFO priority %ld, memory locked\n", rq.rt_priority);
    } else {
      std::printf("controller: real-time refused (%s): normal scheduler\n", std::strerror(errno));
    }
  }
  std::fflush(stdout);

  std::FILE* trace_file = nullptr;
  if (!rq.trace_path.empty()) {
    trace_file = std::fopen(rq.trace_path.c_str(), "w");
    if (trace_file == nullptr) {
      std::fprintf(stderr, "incontact controller: cannot write %s\n", rq.trace_path.c_str());
      return 1;
    }
  }
  incontact::cli::LineLog log(stdout);  // the loop never blocks on a write
  std::unique_ptr<incontact::cli::LineLog> trace;
  if (trace_file != nullptr) {
    trace = std::make_unique<incontact::cli::LineLog>(trace_file);
    trace->write(trace_header());
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  auto buffers = std::make_unique<port::CycleBuffers>();
  const double start = port::monotonic_seconds();
  double next_status = start + rq.status_period;
  double last_datagram = 0;
  bool seen = false;
  double polled_period = session->period();
  std::uint32_t traced = 0;
  while (!g_stop) {
    const port::ReceiveStatus r = port::remote_cycle(transport, *session, *buffers, &port::monotonic_seconds);
    const double now = port::monotonic_seconds();
    if (session->period() != polled_period) {  // the KRC's period: the watchdog looks at T/4
      polled_period = session->period();
      transport.set_receive_timeout(poll_timeout_us(polled_period));
      log.write("controller: KRC period " + std::to_string(polled_period * 1e3) + " ms, the skill steps every " +
                std::to_string(port::skill_decimation(skill->period(), polled_period)) + " periods");
    }
    if (r == port::ReceiveStatus::datagram) {
      last_datagram = now;
      seen = true;
      if (trace && session->counters().cycles_commanded != traced) {
        traced = session->counters().cycles_commanded;
        trace_row(*trace, now - start, *session, *client);
      }
    }
    if (rq.status_period > 0 && now >= next_status) {
      print_status(log, now - start, *session, *client);
      next_status += rq.status_period;
    }
    if (rq.duration > 0 && now - start >= rq.duration) break;
    if (rq.idle_exit > 0 && seen && now - last_datagram >= rq.idle_exit) break;
  }
  log.stop();
  if (trace) {
    trace->stop();
    std::fclose(trace_file);
  }
  const port::SessionCounters& c = session->counters();
  const port::LimitCounters& l = session->limit_counters();
  std::printf("controller summary: accepted=%u replies=%u commanded=%u skill_steps=%u seeds=%u link_losses=%u duplicates=%u stale=%u "
              "rejected_size=%u rejected_packet_size=%u rejected_id=%u rejected_non_finite=%u rejected_frame=%u "
              "limit_non_finite=%u limit_stiffness=%u limit_damping=%u limit_rate=%u limit_wrench=%u limit_step=%u\n",
              c.accepted, c.replies, c.cycles_commanded, rate->skill_steps(), c.seeds, c.link_losses, c.duplicates, c.stale,
              c.rejected_size, c.rejected_packet_size, c.rejected_id, c.rejected_non_finite, c.rejected_frame,
              l.non_finite_held, l.stiffness_clamped, l.damping_clamped, l.stiffness_rate_limited, l.wrench_bounded,
              l.pose_step_limited);
  return 0;
}

int run(int argc, char** argv) {
  Args args;
  if (!args.parse(self(), argc, argv,
                  {{"model", true}, {"port", true}, {"bind", true}, {"duration", true}, {"idle-exit", true},
                   {"status-period", true}, {"wrench-margin", true}, {"integrate", true}, {"trace", true},
                   {"rt-priority", true}, {"conditioning-radius", true}})) {
    return incontact::cli::kExitUsage;
  }
  if (args.help()) return 0;
  if (!args.require(self(), "model")) return incontact::cli::kExitUsage;
  Request rq;
  rq.model_path = args.get("model");
  long port_number = 0;
  if (!args.get_int(self(), "port", fri::kDefaultRemotePort, port_number)) return incontact::cli::kExitUsage;
  if (port_number < 0 || port_number > 65535) return usage_error(self(), "--port must be 0..65535");
  rq.udp.port = static_cast<std::uint16_t>(port_number);
  const std::string bind = args.get("bind", "0.0.0.0");
  in_addr addr{};
  if (inet_pton(AF_INET, bind.c_str(), &addr) != 1) return usage_error(self(), "--bind '" + bind + "' is not an IPv4 address");
  rq.udp.bind_address = ntohl(addr.s_addr);
  if (!args.get_double(self(), "duration", 0, rq.duration) || !args.get_double(self(), "idle-exit", 0, rq.idle_exit) ||
      !args.get_double(self(), "status-period", 1.0, rq.status_period) ||
      !args.get_double(self(), "wrench-margin", 2.0, rq.wrench_margin)) {
    return incontact::cli::kExitUsage;
  }
  if (rq.duration < 0 || rq.idle_exit < 0 || rq.status_period < 0 || rq.wrench_margin < 0) {
    return usage_error(self(), "durations and the margin must not be negative");
  }
  rq.trace_path = args.get("trace");
  if (!args.get_int(self(), "rt-priority", 0, rq.rt_priority)) return incontact::cli::kExitUsage;
  if (rq.rt_priority < 0 || rq.rt_priority > 99) return usage_error(self(), "--rt-priority must be 0..99");
  const std::string integrate = args.get("integrate", "measured");
  if (integrate == "commanded") {
    rq.options.position_integration = incontact::PositionIntegration::commanded;
  } else if (integrate != "measured") {
    return usage_error(self(), "--integrate takes measured or commanded");
  }
  if (!args.get_double(self(), "conditioning-radius", 0.0, rq.options.conditioning_radius)) {
    return incontact::cli::kExitUsage;
  }
  if (!(rq.options.conditioning_radius >= 0)) return usage_error(self(), "--conditioning-radius must not be negative");
  return run_skill(rq);
}

}  // namespace

extern const Command incontact_cmd_controller = {
    "controller", "the FRI remote side: answer a KRC (or `incontact robot`) with the skill",
    "usage: incontact controller --model M [--port P] [--bind ADDR] [--duration S] [--idle-exit S]\n"
    "                            [--status-period S] [--wrench-margin N] [--integrate measured|commanded]\n"
    "                            [--trace FILE] [--rt-priority P] [--conditioning-radius R]\n"
    "  --model M          model file (docs/model-format.md)\n"
    "  --port P           UDP port to bind (default 49938, the FRI remote port; 0 = any)\n"
    "  --bind ADDR        IPv4 address to bind (default 0.0.0.0)\n"
    "  --duration S       stop after S seconds (default 0: until SIGINT/SIGTERM)\n"
    "  --idle-exit S      stop when no datagram came for S seconds after the first (default 0: never)\n"
    "  --status-period S  one status line every S seconds (default 1; 0: none)\n"
    "  --wrench-margin N  feed-forward force bound beyond the demonstrated envelope, N (torque N/10 Nm)\n"
    "  --integrate W      eq. 12 integrates x* from the measured pose (default) or the last commanded x*\n"
    "  --trace FILE       CSV, one row per commanded cycle: measured, skill and sent (limited) command\n"
    "  --rt-priority P    run under SCHED_FIFO at priority P, memory locked (default 0: normal scheduler)\n"
    "  --conditioning-radius R  bound GMR's conditioning offsets to R standard deviations (default 0:\n"
    "                     eq. 9-11 as printed; docs/method.md)\n",
    run};

namespace {
const Command& self() { return incontact_cmd_controller; }
}  // namespace
