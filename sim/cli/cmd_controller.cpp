// `incontact controller --model M [--port P]`: the FRI remote side a Linux board runs. Loads
// the model, answers every KRC measurement at once (port::Session), runs the skill in CMD,
// prints one status line per second and a summary at exit (docs/fri-port.md).
#include <csignal>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <arpa/inet.h>

#include "args.hpp"
#include "incontact/model_file.hpp"
#include "incontact/port/remote_loop.hpp"
#include "incontact/port/session.hpp"
#include "incontact/port/skill_client.hpp"
#include "incontact/port/udp_transport.hpp"
#include "incontact/skill_controller.hpp"

namespace {

using incontact::cli::Args;
using incontact::cli::Command;
using incontact::cli::usage_error;
namespace port = incontact::port;
namespace fri = incontact::port::fri;

extern const Command& self();

constexpr int kCapacity = 512;  // duration capacity (the model's t_max must fit)
constexpr int kMaxStates = 12;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

struct Request {
  std::string model_path, text;
  port::UdpConfig udp;
  double duration = 0;   // s, 0 = until stopped
  double idle_exit = 0;  // s without any datagram (after the first) -> exit; 0 = never
  double status_period = 1.0;
  double wrench_margin = 2.0;
};

const char* quality_name(fri::Quality q) {
  switch (q) {
    case fri::Quality::unacceptable: return "UNACCEPTABLE";
    case fri::Quality::bad: return "BAD";
    case fri::Quality::ok: return "OK";
    case fri::Quality::perfect: return "PERFECT";
  }
  return "?";
}

const char* krc_state_name(fri::State s) {
  switch (s) {
    case fri::State::off: return "OFF";
    case fri::State::mon: return "MON";
    case fri::State::cmd: return "CMD";
  }
  return "?";
}

template <class Session, class Client>
void print_status(double t, const Session& s, const Client& client) {
  const port::SessionCounters& c = s.counters();
  std::printf("t=%.1f state=%s krc=%s quality=%s cycles=%u commanded=%u misses=%u rejected=%u seeds=%u "
              "losses=%u belief=%d status=%u\n",
              t, port::to_string(s.state()), krc_state_name(s.krc_state()), quality_name(s.quality()), c.accepted,
              c.cycles_commanded, s.last_measurement().intf.stat.miss_counter,
              c.rejected_size + c.rejected_packet_size + c.rejected_id + c.rejected_non_finite + c.rejected_frame,
              c.seeds, c.link_losses, client.belief_argmax(), static_cast<unsigned>(client.last_status()));
  std::fflush(stdout);
}

template <class Spec>
int run_spec(const Request& rq) {
  using Scalar = typename Spec::Scalar;
  auto model = std::make_unique<incontact::Model<Spec>>();
  incontact::ModelFileError err;
  if (!incontact::load_model(rq.text.data(), rq.text.size(), *model, err)) {
    std::fprintf(stderr, "incontact controller: %s: %s\n", rq.model_path.c_str(), err.message);
    return 1;
  }
  auto skill = std::make_unique<incontact::SkillController<Spec>>();
  const incontact::ModelCheck check = skill->load(*model);
  if (!check.ok()) {
    std::fprintf(stderr, "incontact controller: %s: %s\n", rq.model_path.c_str(), incontact::to_string(check.error));
    return 1;
  }
  port::SessionConfig<Scalar> config;
  config.default_period = static_cast<double>(model->period);
  port::demonstrated_wrench_envelope(*model, config.limits.wrench_min, config.limits.wrench_max);
  config.limits.wrench_margin.template head<3>().setConstant(static_cast<Scalar>(rq.wrench_margin));
  config.limits.wrench_margin.template tail<3>().setConstant(static_cast<Scalar>(rq.wrench_margin / 10));

  using Client = port::SkillClient<Spec>;
  auto client = std::make_unique<Client>(*skill);
  auto session = std::make_unique<port::Session<Client>>(*client, config);
  port::UdpTransport transport;
  port::UdpConfig udp = rq.udp;
  udp.receive_timeout_us = 10000;
  if (!transport.open(udp)) {
    std::fprintf(stderr, "incontact controller: cannot bind UDP port %u: %s\n", udp.port, std::strerror(errno));
    return 1;
  }
  std::printf("controller: model %s (%d states, force_dim %d), listening on UDP port %u\n", rq.model_path.c_str(),
              Spec::N, Spec::ForceDim, transport.local_port());
  std::fflush(stdout);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  auto buffers = std::make_unique<port::CycleBuffers>();
  const double start = port::monotonic_seconds();
  double next_status = start + rq.status_period;
  double last_datagram = 0;
  bool seen = false;
  while (!g_stop) {
    const port::ReceiveStatus r = port::remote_cycle(transport, *session, *buffers, &port::monotonic_seconds);
    const double now = port::monotonic_seconds();
    if (r == port::ReceiveStatus::datagram) {
      last_datagram = now;
      seen = true;
    }
    if (rq.status_period > 0 && now >= next_status) {
      print_status(now - start, *session, *client);
      next_status += rq.status_period;
    }
    if (rq.duration > 0 && now - start >= rq.duration) break;
    if (rq.idle_exit > 0 && seen && now - last_datagram >= rq.idle_exit) break;
  }
  const port::SessionCounters& c = session->counters();
  const port::LimitCounters& l = session->limit_counters();
  std::printf("controller summary: accepted=%u replies=%u commanded=%u seeds=%u link_losses=%u duplicates=%u stale=%u "
              "rejected_size=%u rejected_packet_size=%u rejected_id=%u rejected_non_finite=%u rejected_frame=%u "
              "limit_non_finite=%u limit_stiffness=%u limit_damping=%u limit_rate=%u limit_wrench=%u limit_step=%u\n",
              c.accepted, c.replies, c.cycles_commanded, c.seeds, c.link_losses, c.duplicates, c.stale,
              c.rejected_size, c.rejected_packet_size, c.rejected_id, c.rejected_non_finite, c.rejected_frame,
              l.non_finite_held, l.stiffness_clamped, l.damping_clamped, l.stiffness_rate_limited, l.wrench_bounded,
              l.pose_step_limited);
  return 0;
}

template <int F, int N = 1>
int dispatch_states(int states, const Request& rq) {
  if (states == N) return run_spec<incontact::SkillSpec<double, N, kCapacity, F>>(rq);
  if constexpr (N < kMaxStates) {
    return dispatch_states<F, N + 1>(states, rq);
  } else {
    std::fprintf(stderr, "incontact controller: the model has %d states; this build supports 1..%d\n", states,
                 kMaxStates);
    return 1;
  }
}

bool header_value(const std::string& text, const char* key, long& out) {
  std::istringstream in(text);
  std::string line;
  const std::string prefix = std::string(key) + " ";
  while (std::getline(in, line)) {
    if (line.compare(0, prefix.size(), prefix) == 0) {
      char* end = nullptr;
      out = std::strtol(line.c_str() + prefix.size(), &end, 10);
      return end != line.c_str() + prefix.size();
    }
  }
  return false;
}

int run(int argc, char** argv) {
  Args args;
  if (!args.parse(self(), argc, argv,
                  {{"model", true}, {"port", true}, {"bind", true}, {"duration", true}, {"idle-exit", true},
                   {"status-period", true}, {"wrench-margin", true}})) {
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
  std::ifstream in(rq.model_path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "incontact controller: cannot read %s\n", rq.model_path.c_str());
    return 1;
  }
  std::ostringstream text;
  text << in.rdbuf();
  rq.text = text.str();
  long states = 0, force_dim = 0;
  if (!header_value(rq.text, "states", states) || !header_value(rq.text, "force_dim", force_dim)) {
    std::fprintf(stderr, "incontact controller: %s: no 'states' / 'force_dim' line\n", rq.model_path.c_str());
    return 1;
  }
  if (force_dim == 3) return dispatch_states<3>(static_cast<int>(states), rq);
  if (force_dim == 6) return dispatch_states<6>(static_cast<int>(states), rq);
  std::fprintf(stderr, "incontact controller: %s: force_dim must be 3 or 6\n", rq.model_path.c_str());
  return 1;
}

}  // namespace

extern const Command incontact_cmd_controller = {
    "controller", "the FRI remote side: answer a KRC (or `incontact robot`) with the skill",
    "usage: incontact controller --model M [--port P] [--bind ADDR] [--duration S] [--idle-exit S]\n"
    "                            [--status-period S] [--wrench-margin N]\n"
    "  --model M          model file (docs/model-format.md)\n"
    "  --port P           UDP port to bind (default 49938, the FRI remote port; 0 = any)\n"
    "  --bind ADDR        IPv4 address to bind (default 0.0.0.0)\n"
    "  --duration S       stop after S seconds (default 0: until SIGINT/SIGTERM)\n"
    "  --idle-exit S      stop when no datagram came for S seconds after the first (default 0: never)\n"
    "  --status-period S  one status line every S seconds (default 1; 0: none)\n"
    "  --wrench-margin N  feed-forward force bound beyond the demonstrated envelope, N (torque N/10 Nm)\n",
    run};

namespace {
const Command& self() { return incontact_cmd_controller; }
}  // namespace
