// `incontact controller --model M [--port P]`: the FRI remote side a Linux board runs
// (run_controller, incontact/app/controller.hpp; docs/fri-port.md).
#include <cstdio>
#include <string>
#include <vector>

#include <arpa/inet.h>

#include "incontact/app/command_file.hpp"
#include "incontact/app/controller.hpp"

extern const incontact::app::Command incontact_cmd_controller;

namespace {

const Command& self() { return incontact_cmd_controller; }

using incontact::host::number_text;
namespace fri = incontact::port::fri;

// The controller's own options, one row each; the defaults those of ControllerOptions{}.
const std::vector<incontact::host::OptionInfo>& options() {
  static const std::vector<incontact::host::OptionInfo> table = [] {
    const incontact::app::ControllerOptions d{};
    return std::vector<incontact::host::OptionInfo>{
        {"model", true, false, "model file (docs/model-format.md)", "M", ""},
        {"port", true, false, "UDP port to bind (the FRI remote port; 0: any)", "P in 0..65535",
         std::to_string(d.udp.port)},
        {"bind", true, false, "IPv4 address to bind", "ADDR", "0.0.0.0"},
        {"duration", true, false, "stop after S seconds (0: until SIGINT/SIGTERM)", "S >= 0", number_text(d.duration)},
        {"idle-exit", true, false, "stop when no datagram came for S seconds after the first (0: never)", "S >= 0",
         number_text(d.idle_exit)},
        {"status-period", true, false, "one status line every S seconds (0: none)", "S >= 0",
         number_text(d.status_period)},
        {"wrench-margin", true, false, "feed-forward force bound beyond the demonstrated envelope (torque: N/10 Nm)",
         "N >= 0", number_text(d.wrench_margin)},
        {"trace", true, false, "CSV, one row per commanded cycle: measured, skill and sent (limited) command",
         "FILE", ""},
        {"rt-priority", true, false, "run under SCHED_FIFO at this priority, memory locked (0: normal scheduler)",
         "P in 0..99", std::to_string(d.rt_priority)},
        {"krc", true, false,
         "answer only this KRC (without PORT: its first port; default: the first sender of a valid measurement); "
         "datagrams from anyone else are dropped and counted (foreign=), never answered (docs/fri-port.md)",
         "ADDR[:PORT]", ""},
        {"feed", true, false,
         "force: the skill's feed-forward wrench is sent (addTcpFT); none: it never is (the paper's condition 1 = "
         "--feed none --stiffness-law constant)",
         "none|force", d.feed_forward ? "force" : "none"},
    };
  }();
  return table;
}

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
  std::vector<incontact::app::OptionSpec> specs;
  incontact::app::add_option_specs(specs, options());
  incontact::app::add_skill_option_specs(specs);
  if (!args.parse(self(), argc, argv, specs)) return incontact::app::kExitUsage;
  if (args.help()) return 0;
  if (!args.require(self(), "model")) return incontact::app::kExitUsage;
  incontact::app::ControllerOptions rq;
  rq.model_path = args.get("model");
  long port_number = 0;
  if (!args.get_int(self(), options(), "port", port_number)) return incontact::app::kExitUsage;
  if (port_number < 0 || port_number > 65535) return usage_error(self(), "--port must be 0..65535");
  rq.udp.port = static_cast<std::uint16_t>(port_number);
  const std::string bind = args.get(options(), "bind");
  in_addr addr{};
  if (inet_pton(AF_INET, bind.c_str(), &addr) != 1) return usage_error(self(), "--bind '" + bind + "' is not an IPv4 address");
  rq.udp.bind_address = ntohl(addr.s_addr);
  if (args.has("krc") && !parse_krc(args.get("krc"), rq.krc)) {
    return usage_error(self(), "--krc '" + args.get("krc") + "' is not ADDR or ADDR:PORT (IPv4, port 1..65535)");
  }
  if (!args.get_double(self(), options(), "duration", rq.duration) ||
      !args.get_double(self(), options(), "idle-exit", rq.idle_exit) ||
      !args.get_double(self(), options(), "status-period", rq.status_period) ||
      !args.get_double(self(), options(), "wrench-margin", rq.wrench_margin)) {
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
  if (!args.get_int(self(), options(), "rt-priority", rt_priority)) return incontact::app::kExitUsage;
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

std::string help() {
  return incontact::app::help_text(
      {{"options:", &options()}, {incontact::app::kSkillOptionsTitle, &incontact::host::skill_options()}});
}

}  // namespace

extern const Command incontact_cmd_controller = {
    "controller", "the FRI remote side: answer a KRC (or `incontact robot`) with the skill",
    "usage: incontact controller --model M [options] [skill options]\n", run, help};
