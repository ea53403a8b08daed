#include "incontact/sim/playback.hpp"

#include <cmath>
#include <cstdio>

#include "incontact/sim/recording.hpp"

namespace incontact::sim {

bool play_commands(const SimulationConfig& config, const std::vector<TimedCommand>& commands,
                   std::vector<RecordRow>& rows, std::string& error) {
  rows.clear();
  Simulation sim(config);
  if (!sim.ok()) {
    error = sim.error();
    return false;
  }
  long hold = 10;
  for (std::size_t k = 0; k < commands.size(); ++k) {
    if (k + 1 < commands.size()) {
      const double period = commands[k + 1].t - commands[k].t;
      if (!(period > 0)) {
        error = "command " + std::to_string(k + 2) + ": time stamps must increase";
        return false;
      }
      hold = std::max(1L, std::lround(period / sim.dt()));
    }
    RecordRow r;
    r.t = sim.time();
    r.pose = sim.tcp_pose();
    r.wrench = sim.tool_wrench();
    r.scene = sim.scene_state();
    rows.push_back(r);
    if (!sim.set_command(commands[k].command)) {
      error = "command " + std::to_string(k + 1) + " (t = " + std::to_string(commands[k].t) + "): " + sim.error();
      return false;
    }
    for (long i = 0; i < hold; ++i) {
      if (!sim.step()) {
        error = sim.error();
        return false;
      }
    }
  }
  return true;
}

bool write_recording_csv(const std::string& path, const std::vector<RecordRow>& rows, std::string& error) {
  std::string text =
      "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz,button_travel,clicked,click_count,lever_angle,at_stop\n";
  for (const RecordRow& r : rows) {
    append_number(text, r.t);
    for (int i = 0; i < 3; ++i) text += ',', append_number(text, r.pose.position[i]);
    for (int i = 0; i < 4; ++i) text += ',', append_number(text, r.pose.orientation[i]);
    for (int i = 0; i < 6; ++i) text += ',', append_number(text, r.wrench[i]);
    text += ',', append_number(text, r.scene.button_travel);
    text += r.scene.clicked ? ",1," : ",0,";
    text += std::to_string(r.scene.click_count) + ",";
    append_number(text, r.scene.lever_angle);
    text += r.scene.at_stop ? ",1\n" : ",0\n";
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    error = path + ": cannot open for writing";
    return false;
  }
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) error = path + ": write failed";
  return ok;
}

}  // namespace incontact::sim
