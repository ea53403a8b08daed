// `incontact simulate`: plays a command file (what `incontact replay` writes) open-loop in the
// simulator and records the arm, the F/T sensor and the scene (docs/simulator.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "incontact/app/command_file.hpp"
#include "incontact/host/csv.hpp"
#include "incontact/sim/playback.hpp"

extern const incontact::app::Command incontact_cmd_simulate;

namespace {

const Command& self() { return incontact_cmd_simulate; }

namespace sim = incontact::sim;

const char* const kColumns[] = {"t",  "x",  "y",  "z",  "qw", "qx",  "qy",  "qz",  "fx",
                                "fy", "fz", "tx", "ty", "tz", "kx",  "ky",  "kz",  "krx",
                                "kry", "krz", "dx", "dy", "dz", "drx", "dry", "drz"};
constexpr int kNumColumns = sizeof kColumns / sizeof kColumns[0];

bool read_commands(const std::string& path, std::vector<sim::TimedCommand>& out, std::string& error) {
  incontact::host::CsvTable table;
  if (!incontact::host::read_numeric_csv(path, table, error)) return false;
  int col[kNumColumns];
  for (int i = 0; i < kNumColumns; ++i) {
    col[i] = table.column(kColumns[i]);
    if (col[i] < 0) {
      error = path + ":1: missing column '" + kColumns[i] + "'";
      return false;
    }
  }
  if (table.rows.empty()) {
    error = path + ": no commands";
    return false;
  }
  out.clear();
  for (const auto& row : table.rows) {
    auto v = [&](int i) { return row[static_cast<std::size_t>(col[i])]; };
    sim::TimedCommand c;
    c.t = v(0);
    c.command.pose.position = sim::Vec3(v(1), v(2), v(3));
    c.command.pose.orientation = Eigen::Vector4d(v(4), v(5), v(6), v(7));
    for (int i = 0; i < 6; ++i) {
      c.command.wrench[i] = v(8 + i);
      c.command.stiffness[i] = v(14 + i);
      c.command.damping[i] = v(20 + i);
    }
    out.push_back(c);
  }
  return true;
}

int run(int argc, char** argv) {
  Args args;
  if (!args.parse(self(), argc, argv, {{"scene", true}, {"commands", true}, {"out", true}, {"z-offset", true}}))
    return incontact::app::kExitUsage;
  if (args.help()) return 0;
  if (!args.require(self(), "scene") || !args.require(self(), "commands") || !args.require(self(), "out"))
    return incontact::app::kExitUsage;
  sim::SceneKind kind;
  if (!sim::parse_scene_kind(args.get("scene"), kind)) return usage_error(self(), "--scene must be button or handle");
  double z_offset = 0;
  if (!args.get_double(self(), "z-offset", 0.0, z_offset)) return incontact::app::kExitUsage;
  if (std::abs(z_offset) > 0.03) return usage_error(self(), "--z-offset must be within +-0.03 m");
  if (kind == sim::SceneKind::handle && z_offset != 0) return usage_error(self(), "--z-offset is for the button scene");

  std::vector<sim::TimedCommand> commands;
  std::string error;
  if (!read_commands(args.get("commands"), commands, error)) {
    std::fprintf(stderr, "incontact simulate: %s\n", error.c_str());
    return 1;
  }
  sim::SimulationConfig config;
  config.scene = kind == sim::SceneKind::button ? sim::SceneConfig::button_scene(z_offset)
                                                : sim::SceneConfig::handle_scene();
  std::vector<sim::RecordRow> rows;
  const bool ok = sim::play_commands(config, commands, rows, error);
  const std::string out = args.get("out");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  std::string write_error;
  if (ec || !sim::write_recording_csv(out + "/simulation.csv", rows, write_error)) {
    std::fprintf(stderr, "incontact simulate: cannot write %s/simulation.csv %s\n", out.c_str(), write_error.c_str());
    return 1;
  }
  if (!ok) {
    std::fprintf(stderr, "incontact simulate: %s (%zu rows recorded)\n", error.c_str(), rows.size());
    return 1;
  }
  const sim::SceneState& s = rows.back().scene;
  if (kind == sim::SceneKind::button) {
    int clicks = 0;
    for (const auto& r : rows) clicks = std::max(clicks, r.scene.click_count);
    std::printf("%zu commands played; button clicks: %d\n", rows.size(), clicks);
  } else {
    bool reached = false;
    for (const auto& r : rows) reached = reached || r.scene.at_stop;
    std::printf("%zu commands played; lever %s its stop (final angle %.2f deg)\n", rows.size(),
                reached ? "reached" : "never reached", s.lever_angle * 180.0 / 3.14159265358979323846);
  }
  return 0;
}

}  // namespace

extern const incontact::app::Command incontact_cmd_simulate = {
    "simulate", "play a command file open-loop in the simulator and record the result",
    "usage: incontact simulate --scene button|handle --commands FILE --out DIR [options]\n"
    "  --scene S       button or handle\n"
    "  --commands FILE CSV with columns (by name) t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz,\n"
    "                  kx,ky,kz,krx,kry,krz,dx,dy,dz,drx,dry,drz (others ignored)\n"
    "  --out DIR       writes DIR/simulation.csv: pose, F/T wrench and scene state per command\n"
    "  --z-offset M    move the button along z by M metres (default 0)\n",
    run};
