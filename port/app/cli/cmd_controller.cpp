// `incontact controller --model M [--port P]`: the FRI remote side a Linux board runs
// (run_controller, incontact/app/controller.hpp; docs/fri-port.md).
#include <cstdio>
#include <string>
#include <vector>

#include <arpa/inet.h>

#include "incontact/app/args.hpp"
#include "incontact/app/controller.hpp"

namespace {

using incontact::app::Args;
using incontact::app::Command;
using incontact::app::usage_error;
namespace fri = incontact::port::fri;

extern const Command& self();

// ADDR or ADDR:PORT (IPv4; without a port, the first port that address sends a valid measurement from).
bool parse_krc(const std::string& text, incontact::port::Endpoint& krc) {
  const std::size_t colon = text.find(':');
  in_addr addr{};
  if (inet_pton(AF_INET, text.substr(0, colon).c_str(), &addr) != 1 || addr.s_addr == 0) return false;
  krc.address = ntohl(addr.s_addr);
  krc.port = 0;
  if (colon == std::string::npos) return true;
  const std::string digits = text.substr(colon + 1);
  if (digits.empty() || digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
  const long port = std::stol(digits);
  if (port < 1 || port > 65535) return false;
  krc.port = static_cast<std::uint16_t>(port);
  return true;
}

int run(int argc, char** argv) {
  Args args;
  std::vector<incontact::app::OptionSpec> specs = {{"model", true},         {"port", true},          {"bind", true},
                                                   {"duration", true},      {"idle-exit", true},     {"status-period", true},
                                                   {"wrench-margin", true}, {"trace", true},         {"rt-priority", true},
                                                   {"krc", true},           {"feed", true}};
  incontact::app::add_skill_option_specs(specs);
  if (!args.parse(self(), argc, argv, specs)) return incontact::app::kExitUsage;
  if (args.help()) return 0;
  if (!args.require(self(), "model")) return incontact::app::kExitUsage;
  incontact::app::ControllerOptions rq;
  rq.model_path = args.get("model");
  long port_number = 0;
  if (!args.get_int(self(), "port", fri::kDefaultRemotePort, port_number)) return incontact::app::kExitUsage;
  if (port_number < 0 || port_number > 65535) return usage_error(self(), "--port must be 0..65535");
  rq.udp.port = static_cast<std::uint16_t>(port_number);
  const std::string bind = args.get("bind", "0.0.0.0");
  in_addr addr{};
  if (inet_pton(AF_INET, bind.c_str(), &addr) != 1) return usage_error(self(), "--bind '" + bind + "' is not an IPv4 address");
  rq.udp.bind_address = ntohl(addr.s_addr);
  if (args.has("krc") && !parse_krc(args.get("krc"), rq.krc)) {
    return usage_error(self(), "--krc '" + args.get("krc") + "' is not ADDR or ADDR:PORT (IPv4, port 1..65535)");
  }
  if (!args.get_double(self(), "duration", 0, rq.duration) || !args.get_double(self(), "idle-exit", 0, rq.idle_exit) ||
      !args.get_double(self(), "status-period", 1.0, rq.status_period) ||
      !args.get_double(self(), "wrench-margin", 2.0, rq.wrench_margin)) {
    return incontact::app::kExitUsage;
  }
  if (rq.duration < 0 || rq.idle_exit < 0 || rq.status_period < 0 || rq.wrench_margin < 0) {
    return usage_error(self(), "durations and the margin must not be negative");
  }
  const std::string feed = args.get("feed", "force");
  if (feed != "none" && feed != "force") return usage_error(self(), "--feed must be none or force, not '" + feed + "'");
  rq.feed_forward = feed == "force";
  rq.trace_path = args.get("trace");
  long rt_priority = 0;
  if (!args.get_int(self(), "rt-priority", 0, rt_priority)) return incontact::app::kExitUsage;
  if (rt_priority < 0 || rt_priority > 99) return usage_error(self(), "--rt-priority must be 0..99");
  rq.rt_priority = static_cast<int>(rt_priority);
  std::string error;
  if (!incontact::app::read_skill_options(self(), args, rq.skill)) return incontact::app::kExitUsage;
  if (!incontact::app::run_controller(rq, error)) {
    std::fprintf(stderr, "incontact controller: %s\n", error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

extern const Command incontact_cmd_controller = {
    "controller", "the FRI remote side: answer a KRC (or `incontact robot`) with the skill",
    "usage: incontact controller --model M [--port P] [--bind ADDR] [--krc ADDR[:PORT]] [--duration S]\n"
    "                            [--idle-exit S] [--status-period S] [--wrench-margin N]\n"
    "                            [--integrate measured|commanded] [--feed none|force]\n"
    "                            [--trace FILE] [--rt-priority P] [--conditioning-radius R]\n"
    "  --model M          model file (docs/model-format.md)\n"
    "  --port P           UDP port to bind (default 49938, the FRI remote port; 0 = any)\n"
    "  --bind ADDR        IPv4 address to bind (default 0.0.0.0)\n"
    "  --krc ADDR[:PORT]  answer only this KRC (without PORT: its first port); default: the first\n"
    "                     sender of a valid measurement. Datagrams from anyone else are dropped and\n"
    "                     counted (foreign=), never answered (FRI has no authentication: docs/fri-port.md)\n"
    "  --duration S       stop after S seconds (default 0: until SIGINT/SIGTERM)\n"
    "  --idle-exit S      stop when no datagram came for S seconds after the first (default 0: never)\n"
    "  --status-period S  one status line every S seconds (default 1; 0: none)\n"
    "  --wrench-margin N  feed-forward force bound beyond the demonstrated envelope, N (torque N/10 Nm)\n"
    "  --integrate W      eq. 12 integrates x* from the measured pose (default) or the last commanded x*\n"
    "  --feed F           force (default): the skill's feed-forward wrench is sent (addTcpFT); none: it\n"
    "                     never is. The paper's conditions: 1 = --feed none --stiffness-law constant,\n"
    "                     2 = --feed force --stiffness-law constant, 3 = the defaults\n"
    "  --trace FILE       CSV, one row per commanded cycle: measured, skill and sent (limited) command\n"
    "  --rt-priority P    run under SCHED_FIFO at priority P, memory locked (default 0: normal scheduler)\n"
    "  --conditioning-radius R  bound GMR's conditioning offsets to R standard deviations (default 0:\n"
    "                     eq. 9-11 as printed; docs/method.md)\n"
    "  --belief, --conditioning, --initial-segment, --stiffness-law: as `incontact replay`\n",
    run};

namespace {
const Command& self() { return incontact_cmd_controller; }
}  // namespace
