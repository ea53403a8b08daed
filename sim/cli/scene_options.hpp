// The scene options of teach, experiment and campaign (sim::SceneChanges), parsed in one place.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "incontact/app/args.hpp"
#include "incontact/quaternion.hpp"
#include "incontact/sim/scene.hpp"

namespace incontact::sim_cli {

// One row per scene option, the defaults those of the scenes (ButtonParams{}, HandleParams{}).
inline const std::vector<host::OptionInfo>& scene_options() {
  static const std::vector<host::OptionInfo> table = [] {
    const sim::ButtonParams b{};
    const sim::HandleParams h{};
    return std::vector<host::OptionInfo>{
        {"button-offset", true, false, "the button this much higher (added to every condition's offset)",
         "M in [-0.05, 0.05] m", host::number_text(0)},
        {"click-force", true, false, "the click's force (the click travel follows)",
         "F > " + host::number_text(b.preload) + " N (the preload)",
         host::number_text(b.click_force())},
        {"button-stiffness", true, false, "the spring (the click force stays unless given)", "K > 0 N/m",
         host::number_text(b.stiffness)},
        {"button-travel", true, false,
         "travel to the hard stop (with a new click force or spring: 2 mm past the click's end)",
         "M >= the click's end, m", host::number_text(b.stop_travel)},
        {"lever-torque", true, false, "the lever's return-spring preload", "NM > 0 Nm", host::number_text(h.preload)},
        {"lever-stop", true, false, "the lever's stop angle", "DEG in [3, 80] deg",
         host::number_text(std::round(h.stop_angle / kRadiansPerDegree * 1e9) / 1e9)},
    };
  }();
  return table;
}

// The scene options' part of a --help text.
inline std::string scene_options_help() {
  return app::help_text(
      {{"scene options (a scene the demonstrations did not see; default: the scene's own):", &scene_options()}});
}

inline void add_scene_option_specs(std::vector<app::OptionSpec>& specs) {
  app::add_option_specs(specs, scene_options());
}


// Reads the scene options into `changes`; false (the message printed) on a bad value.
inline bool parse_scene_options(const app::Command& cmd, const app::Args& args, sim::SceneChanges& changes) {
  const double nan = std::nan("");
  double stop_deg = nan;
  if (!args.get_double(cmd, "button-offset", 0.0, changes.button_offset) ||
      !args.get_double(cmd, "click-force", nan, changes.click_force) ||
      !args.get_double(cmd, "button-stiffness", nan, changes.button_stiffness) ||
      !args.get_double(cmd, "button-travel", nan, changes.button_travel) ||
      !args.get_double(cmd, "lever-torque", nan, changes.lever_torque) ||
      !args.get_double(cmd, "lever-stop", nan, stop_deg))
    return false;
  if (std::abs(changes.button_offset) > 0.05) {
    app::usage_error(cmd, "--button-offset must be within +-0.05 m");
    return false;
  }
  if (!std::isnan(stop_deg)) changes.lever_stop = stop_deg * kRadiansPerDegree;
  return true;
}

// The scene options given, as arguments to pass on to another command.
inline std::vector<std::string> scene_option_words(const app::Args& args) {
  std::vector<std::string> words;
  for (const host::OptionInfo& o : scene_options()) {
    if (!args.has(o.name)) continue;
    words.push_back(std::string("--") + o.name);
    words.push_back(args.get(o.name));
  }
  return words;
}

}  // namespace incontact::sim_cli
