#include "incontact/experiment/closed_loop.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "incontact/krc/simulated_robot.hpp"
#include "incontact/number_text.hpp"

namespace incontact::experiment {

void apply_feed(const LoopSettings& settings, ImpedanceCommand<double>& command) {
  if (settings.feed == Feed::pose_only) command.wrench.setZero();
  if (settings.feed != Feed::full) command.stiffness = settings.constant_stiffness;
}

bool run_closed_loop(host::AnySkill& skill, const sim::SimulationConfig& config, const LoopSettings& settings,
                     std::vector<TraceRow>& rows, std::string& error) {
  rows.clear();
  sim::Simulation simulation(config);
  if (!simulation.ok()) {
    error = simulation.error();
    return false;
  }
  const double ratio = skill.period() / simulation.dt();
  const long substeps = std::lround(ratio);
  if (substeps < 1 || std::abs(ratio - static_cast<double>(substeps)) > 1e-9) {
    error = "the model period is not a whole number of physics steps";
    return false;
  }
  if (!skill.reset(simulation.tcp_pose())) {
    error = "the skill refused the start pose";
    return false;
  }
  // The limits start from the held pose with the constant stiffness, as the session seeds them
  // from the KRC's mirrored command on entering CMD.
  port::Limits<double> limits(settings.limits);
  ImpedanceCommand<double> held;
  held.pose = simulation.tcp_pose();
  held.stiffness = settings.constant_stiffness;
  held.damping.setConstant(0.7);
  limits.reset(held);
  host::AnySkillStep step;
  rows.reserve(static_cast<std::size_t>(settings.ticks));
  for (int k = 0; k < settings.ticks; ++k) {
    TraceRow row;
    row.t = simulation.time();
    row.measured = simulation.tcp_pose();
    row.measured_wrench = simulation.tool_wrench();
    row.scene = simulation.scene_state();
    skill.step(row.measured, row.measured_wrench, step);
    row.command = step.command;
    apply_feed(settings, row.command);
    if (settings.apply_limits) limits.apply(row.command, skill.period(), &row.measured);
    row.belief = step.belief;
    row.status = step.status;
    rows.push_back(row);
    if (!simulation.set_command(krc::to_sim_command(row.command))) {
      error = simulation.error();
      return false;
    }
    for (long s = 0; s < substeps; ++s) {
      if (!simulation.step()) {
        error = simulation.error();
        return false;
      }
    }
  }
  return true;
}

namespace {
void put(std::string& line, double v) {
  const NumberText text(v);
  line.append(text.begin(), text.end());
  line.push_back(',');
}
}  // namespace

bool write_trace_csv(const std::string& path, const std::vector<TraceRow>& rows, std::string& error) {
  std::ofstream file(path, std::ios::binary);
  if (!file) {
    error = "cannot write " + path;
    return false;
  }
  std::string header =
      "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz,cx,cy,cz,cqw,cqx,cqy,cqz,cfx,cfy,cfz,ctx,cty,ctz,"
      "kx,ky,kz,krx,kry,krz,dx,dy,dz,drx,dry,drz,status,button_travel,clicked,click_count,lever_angle,at_stop";
  const std::size_t n = rows.empty() ? 0 : rows.front().belief.size();
  for (std::size_t i = 0; i < n; ++i) header += ",h" + std::to_string(i + 1);
  file << header << '\n';
  std::string line;
  for (const TraceRow& r : rows) {
    line.clear();
    put(line, r.t);
    for (int i = 0; i < 3; ++i) put(line, r.measured.position[i]);
    for (int i = 0; i < 4; ++i) put(line, r.measured.orientation[i]);
    for (int i = 0; i < 6; ++i) put(line, r.measured_wrench[i]);
    for (int i = 0; i < 3; ++i) put(line, r.command.pose.position[i]);
    for (int i = 0; i < 4; ++i) put(line, r.command.pose.orientation[i]);
    for (int i = 0; i < 6; ++i) put(line, r.command.wrench[i]);
    for (int i = 0; i < 6; ++i) put(line, r.command.stiffness[i]);
    for (int i = 0; i < 6; ++i) put(line, r.command.damping[i]);
    put(line, r.status);
    put(line, r.scene.button_travel);
    put(line, r.scene.clicked ? 1 : 0);
    put(line, r.scene.click_count);
    put(line, r.scene.lever_angle);
    put(line, r.scene.at_stop ? 1 : 0);
    for (double h : r.belief) put(line, h);
    line.back() = '\n';
    file << line;
  }
  if (!file) {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace incontact::experiment
