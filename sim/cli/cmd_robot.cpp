// `incontact robot --scene button [--period-ms 10] [--port ...]`: the simulated robot (the
// KRC side of FRI over the ODE arm) as its own real-time process: runs the KRL program of
// port/krl/ against a remote (`incontact controller`), prints status lines and a summary.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <arpa/inet.h>

#include "incontact/app/command_file.hpp"
#include "incontact/host/line_log.hpp"
#include "incontact/krc/simulated_robot.hpp"
#include "incontact/sim/demonstrator.hpp"
#include "incontact/sim/scene.hpp"
#include "scene_options.hpp"

extern const incontact::app::Command incontact_cmd_robot;

namespace {

const Command& self() { return incontact_cmd_robot; }

namespace krc = incontact::krc;
namespace port = incontact::port;

const char* trace_header() {
  return "t,seq,state,power,x,y,z,r00,r01,r02,r10,r11,r12,r20,r21,r22,"
         "est_fx,est_fy,est_fz,est_tz,est_ty,est_tx,fx,fy,fz,tx,ty,tz,applied,"
         "add_fx,add_fy,add_fz,add_tz,add_ty,add_tx,k_x,k_y,k_z,k_rz,k_ry,k_rx,"
         "cmd_fx,cmd_fy,cmd_fz,cmd_tx,cmd_ty,cmd_tz,cmd_kx,cmd_ky,cmd_kz,cmd_krx,cmd_kry,cmd_krz,"
         "cmd_x,cmd_y,cmd_z,cmd_qw,cmd_qx,cmd_qy,cmd_qz";
}

// One row per cycle: the measurement as sent (TCP frame, wire order), the arm's F/T wrench
// (base), the answer applied (wire) and the simulator's eq. 14 inputs (base).
std::string trace_row(const krc::CycleRecord& c) {
  std::string row;
  char v[48];
  const auto add = [&row, &v](int n) {
    if (!row.empty()) row += ',';
    row.append(v, static_cast<std::size_t>(n > 0 ? n : 0));
  };
  const auto fixed = [&](double x, int digits) { add(std::snprintf(v, sizeof v, "%.*f", digits, x)); };
  const auto exact = [&](double x) { add(std::snprintf(v, sizeof v, "%.9g", x)); };
  const port::fri::RobotData& d = c.msr.data;
  fixed(c.t, 4);
  fixed(c.msr.head.send_seq, 0);
  fixed(static_cast<double>(c.msr.intf.state), 0);
  fixed(c.msr.robot.power, 0);
  for (int i : {3, 7, 11}) exact(static_cast<double>(d.msr_cart_pos[static_cast<std::size_t>(i)]));
  for (int i : {0, 1, 2, 4, 5, 6, 8, 9, 10}) exact(static_cast<double>(d.msr_cart_pos[static_cast<std::size_t>(i)]));
  for (float f : d.est_ext_tcp_ft) exact(static_cast<double>(f));
  for (int i = 0; i < 6; ++i) exact(c.tool_wrench(i));
  fixed(c.applied ? 1 : 0, 0);
  for (float f : c.answer.add_tcp_ft) exact(c.applied ? static_cast<double>(f) : 0.0);
  for (float f : c.answer.cart_stiffness) exact(c.applied ? static_cast<double>(f) : 0.0);
  for (int i = 0; i < 6; ++i) exact(c.command.wrench(i));
  for (int i = 0; i < 6; ++i) exact(c.command.stiffness(i));
  for (int i = 0; i < 3; ++i) exact(c.command.pose.position(i));
  for (int i = 0; i < 4; ++i) exact(c.command.pose.orientation(i));
  return row;
}

bool get_probability(const Args& args, const char* name, double& out) {
  if (!args.get_double(self(), name, 0.0, out)) return false;
  if (out < 0 || out > 1) {
    usage_error(self(), std::string("--") + name + " must be a probability in [0, 1]");
    return false;
  }
  return true;
}

int run(int argc, char** argv) {
  Args args;
  std::vector<incontact::app::OptionSpec> specs = {
      {"scene", true}, {"period-ms", true}, {"port", true}, {"remote", true}, {"local-port", true},
      {"run-time", true}, {"ready-timeout", true}, {"max-starts", true}, {"z-offset", true},
      {"drop", true}, {"delay", true}, {"delay-ms", true}, {"duplicate", true}, {"reorder", true},
      {"drop-answers", true}, {"outage-at", true}, {"outage-ms", true}, {"seed", true},
      {"status-period", true}, {"rt-priority", true}, {"tool-yaw", true}, {"drives-off-at", true},
      {"drives-off-ms", true}, {"trace", true}, {"sensor-seed", true}, {"strategy", true}, {"fault-origin", true}};
  incontact::sim_cli::add_scene_option_specs(specs);
  if (!args.parse(self(), argc, argv, specs)) return incontact::app::kExitUsage;
  if (args.help()) return 0;
  krc::RobotConfig config;
  incontact::sim::SceneKind kind;
  const std::string scene = args.get("scene", "button");
  if (!incontact::sim::parse_scene_kind(scene, kind)) return usage_error(self(), "unknown --scene '" + scene + "'");
  double z_offset = 0, tool_yaw_deg = 0;
  if (!args.get_double(self(), "z-offset", 0.0, z_offset) || !args.get_double(self(), "tool-yaw", 0.0, tool_yaw_deg)) {
    return incontact::app::kExitUsage;
  }
  if (kind == incontact::sim::SceneKind::button) {
    config.sim.scene = incontact::sim::SceneConfig::button_scene(z_offset);
  } else {
    config.sim.scene = incontact::sim::SceneConfig::handle_scene();
  }
  incontact::sim::SceneChanges scene_changes;
  if (!incontact::sim_cli::parse_scene_options(self(), args, scene_changes)) return incontact::app::kExitUsage;
  std::string scene_error;
  if (!scene_changes.apply(config.sim.scene, scene_error)) return usage_error(self(), scene_error);
  if (args.has("sensor-seed")) {  // the demonstrations' wrist sensor (noise, drift) instead of an ideal one
    long sensor_seed = 0;
    if (!args.get_int(self(), "sensor-seed", 0, sensor_seed)) return incontact::app::kExitUsage;
    if (sensor_seed < 0) return usage_error(self(), "--sensor-seed must be >= 0");
    config.sim.sensor = incontact::sim::TeachOptions::default_sensor();
    config.sim.seed = static_cast<std::uint64_t>(sensor_seed);
  }
  if (!(std::fabs(tool_yaw_deg) <= 180)) return usage_error(self(), "--tool-yaw must be -180..180 degrees");
  config.sim.scene.tool_yaw = tool_yaw_deg * 3.14159265358979323846 / 180.0;
  long period_ms = 10, port_number = port::fri::kDefaultRemotePort, local_port = 0, max_starts = 3, seed = 1,
       rt_priority = 0;
  double outage_ms = 0, delay_ms = 5, drives_off_ms = 0;
  if (!args.get_int(self(), "period-ms", 10, period_ms) ||
      !args.get_int(self(), "port", port::fri::kDefaultRemotePort, port_number) ||
      !args.get_int(self(), "local-port", 0, local_port) || !args.get_int(self(), "max-starts", 3, max_starts) ||
      !args.get_int(self(), "seed", 1, seed) || !args.get_int(self(), "rt-priority", 0, rt_priority) || !args.get_double(self(), "run-time", 10.0, config.run_time) ||
      !args.get_double(self(), "ready-timeout", 10.0, config.ready_timeout) ||
      !args.get_double(self(), "outage-at", -1.0, config.faults.outage_start) ||
      !args.get_double(self(), "outage-ms", 0.0, outage_ms) || !args.get_double(self(), "delay-ms", 5.0, delay_ms) ||
      !args.get_double(self(), "status-period", 1.0, config.status_period) ||
      !args.get_double(self(), "drives-off-at", -1.0, config.drives_off_at) ||
      !args.get_double(self(), "drives-off-ms", 0.0, drives_off_ms)) {
    return incontact::app::kExitUsage;
  }
  if (period_ms < 1 || period_ms > 100) return usage_error(self(), "--period-ms must be 1..100 (friOpen)");
  if (port_number < 1 || port_number > 65535 || local_port < 0 || local_port > 65535) {
    return usage_error(self(), "ports must be 1..65535");
  }
  if (max_starts < 1) return usage_error(self(), "--max-starts must be at least 1");
  if (rt_priority < 0 || rt_priority > 99) return usage_error(self(), "--rt-priority must be 0..99");
  if (config.run_time <= 0 || config.ready_timeout <= 0 || outage_ms < 0 || delay_ms < 0 || drives_off_ms < 0) {
    return usage_error(self(), "times must be positive");
  }
  if (!get_probability(args, "drop", config.faults.drop) || !get_probability(args, "delay", config.faults.delay) ||
      !get_probability(args, "duplicate", config.faults.duplicate) ||
      !get_probability(args, "reorder", config.faults.reorder) ||
      !get_probability(args, "drop-answers", config.faults.drop_answers)) {
    return incontact::app::kExitUsage;
  }
  long strategy = 20;
  if (!args.get_int(self(), "strategy", 20, strategy)) return incontact::app::kExitUsage;
  if (!krc::parse_strategy(strategy, config.strategy)) {
    return usage_error(self(), "--strategy must be 10 (joint position), 20 (Cartesian impedance) or 30 (joint impedance)");
  }
  const std::string origin = args.get("fault-origin", "open");
  if (!krc::parse_fault_origin(origin, config.fault_origin)) {
    return usage_error(self(), "--fault-origin must be open, cmd, contact or press, not '" + origin + "'");
  }
  config.period = static_cast<double>(period_ms) * 1e-3;
  config.max_starts = static_cast<int>(max_starts);
  config.faults.outage_duration = outage_ms * 1e-3;
  config.drives_off_duration = drives_off_ms * 1e-3;
  config.faults.delay_s = delay_ms * 1e-3;
  config.faults.seed = static_cast<std::uint64_t>(seed);
  const std::string remote = args.get("remote", "127.0.0.1");
  in_addr addr{};
  if (inet_pton(AF_INET, remote.c_str(), &addr) != 1) return usage_error(self(), "--remote '" + remote + "' is not an IPv4 address");
  config.remote = {ntohl(addr.s_addr), static_cast<std::uint16_t>(port_number)};

  port::UdpTransport link;
  port::UdpConfig udp;
  udp.port = static_cast<std::uint16_t>(local_port);
  if (!link.open(udp)) {
    std::fprintf(stderr, "incontact robot: cannot open the UDP socket\n");
    return 1;
  }
  std::printf("robot: scene %s, $stiffness.strategy %s, friOpen(%ld ms), remote %s:%ld\n", scene.c_str(),
              krc::to_string(config.strategy), period_ms, remote.c_str(), port_number);
  if (rt_priority > 0) {
    if (port::request_realtime(static_cast<int>(rt_priority))) {
      std::printf("robot: real-time: SCHED_FIFO priority %ld, memory locked\n", rt_priority);
    } else {
      std::printf("robot: real-time refused (%s): normal scheduler\n", std::strerror(errno));
    }
  }
  std::FILE* trace_file = nullptr;
  const std::string trace_path = args.get("trace");
  if (!trace_path.empty() && (trace_file = std::fopen(trace_path.c_str(), "w")) == nullptr) {
    std::fprintf(stderr, "incontact robot: cannot write %s\n", trace_path.c_str());
    return 1;
  }
  std::fflush(stdout);
  incontact::host::LineLog log(stdout);  // the loop never blocks on a write
  std::unique_ptr<incontact::host::LineLog> trace;
  std::function<void(const krc::CycleRecord&)> trace_cycle;
  if (trace_file != nullptr) {
    trace = std::make_unique<incontact::host::LineLog>(trace_file);
    trace->write(trace_header());
    trace_cycle = [&trace](const krc::CycleRecord& c) { trace->write(trace_row(c)); };
  }
  const krc::RobotReport r = krc::run_simulated_robot(
      config, link, [&log](const std::string& line) { log.write("robot: " + line); }, trace_cycle);
  log.stop();
  if (trace) {
    trace->stop();
    std::fclose(trace_file);
  }
  std::printf("robot summary: completed=%d fri_starts=%d fallbacks=%u refused=%u clicks=%d max_travel_mm=%.3f "
              "max_lever_deg=%.3f reached_stop=%d max_setpoint_step_mm=%.6f max_start_offset_mm=%.3f max_tcp_speed=%.4f "
              "peak_force_n=%.3f fault_origin_s=%.3f cmd_time=%.2f sent=%u answered=%u applied=%u late=%u "
              "misses=%u dropped=%u delayed=%u duplicated=%u reordered=%u outage=%u sim_failed=%d sim_error=\"%s\"\n",
              r.completed ? 1 : 0, r.fri_starts, r.events.fallbacks, r.events.fri_start_refused, r.clicks,
              r.max_travel * 1e3, r.max_lever_angle * 180.0 / 3.14159265358979323846, r.reached_stop ? 1 : 0,
              r.max_setpoint_step * 1e3, r.max_start_offset * 1e3, r.max_tcp_speed, r.peak_force, r.fault_origin_at,
              r.cmd_time, r.events.sent,
              r.events.answered, r.events.applied, r.events.late, r.misses, r.faults.dropped, r.faults.delayed, r.faults.duplicated,
              r.faults.reordered, r.faults.outage, r.sim_error.empty() ? 0 : 1, r.sim_error.c_str());
  // The KRC's command checks and speed monitoring, per reason (docs/fri-port.md).
  std::printf("robot checks: invalid_values=%u translation_jumps=%u rotation_jumps=%u joint_jumps=%u deviations=%u "
              "speed_stops=%u rejected=%u\n",
              r.events.invalid_values, r.events.translation_jumps, r.events.rotation_jumps, r.events.joint_jumps,
              r.events.deviations, r.events.speed_stops, r.events.rejected);
  const krc::LoopTiming& t = r.timing;
  std::printf("robot timing: period_ms=%ld physics_steps=%d cycles=%u skipped=%u overruns=%u wake_p50_us=%.0f "
              "wake_p99_us=%.0f wake_p999_us=%.0f wake_max_us=%.0f work_p99_us=%.0f work_max_us=%.0f "
              "answer_p50_us=%.0f answer_p99_us=%.0f answer_p999_us=%.0f answer_max_us=%.0f\n",
              period_ms, t.physics_steps, t.cycles, t.skipped, t.overruns, t.wake_p50 * 1e6, t.wake_p99 * 1e6,
              t.wake_p999 * 1e6, t.wake_max * 1e6, t.work_p99 * 1e6, t.work_max * 1e6, t.answer_p50 * 1e6,
              t.answer_p99 * 1e6, t.answer_p999 * 1e6, t.answer_max * 1e6);
  return r.completed ? 0 : 1;
}

}  // namespace

extern const Command incontact_cmd_robot = {
    "robot", "the simulated robot: KRC side of FRI over the ODE arm, in real time",
    "usage: incontact robot [--scene button|handle] [--period-ms T] [--port P] [--remote ADDR] [options]\n"
    "  --scene S          button (default) or handle\n"
    "  --z-offset M       move the button along z by M metres (default 0)\n"
    "  --sensor-seed N    the wrist F/T sensor of the demonstrations (noise, drift), seeded N\n"
    "                     (default: an ideal sensor)\n"
    "  --period-ms T      friOpen period, 1..100 ms (default 10)\n"
    "  --port P           the remote's UDP port (default 49938)\n"
    "  --remote ADDR      the remote's IPv4 address (default 127.0.0.1)\n"
    "  --local-port P     this side's UDP port (default 0: any)\n"
    "  --run-time S       seconds in CMD before friStop (default 10)\n"
    "  --ready-timeout S  seconds to wait for quality PERFECT and the remote's ready flag (default 10)\n"
    "  --max-starts N     friStart attempts incl. restarts after a fallback (default 3)\n"
    "  --strategy N       $stiffness.strategy: 10 joint position, 20 Cartesian impedance (default),\n"
    "                     30 joint impedance; friStart accepts the flag sets it permits\n"
    "  fault injection (seeded, per datagram):\n"
    "  --drop P --delay P --duplicate P --reorder P   on measurements (probabilities)\n"
    "  --delay-ms D       delay of a delayed measurement (default 5)\n"
    "  --drop-answers P   on commands from the remote\n"
    "  --outage-at S --outage-ms D   nothing passes either way for D ms from S s after the origin\n"
    "  --seed N           fault injection seed (default 1)\n"
    "  --drives-off-at S --drives-off-ms D   every drive off for D ms from S s after the origin (brakes)\n"
    "  --fault-origin E   every fault acts from E on, and those times count from it: open (friOpen,\n"
    "                     default), cmd (the first cycle in CMD), contact (|f| >= 3 N in CMD), press\n"
    "                     (button 1 mm or lever 5 deg in CMD)\n"
    "  --tool-yaw DEG     start with the TCP turned DEG about the tool's axis (default 0)\n"
    "  --trace FILE       CSV, one row per cycle: the measurement sent, the answer applied, the arm\n"
    "  --status-period S  status line every S seconds (default 1; 0: none)\n"
    "  --rt-priority P    run under SCHED_FIFO at priority P, memory locked (default 0: normal scheduler)\n",
    run, incontact::sim_cli::scene_options_help};
