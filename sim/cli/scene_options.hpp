// The scene options of teach, experiment and campaign (sim::SceneChanges), parsed in one place.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "incontact/app/args.hpp"
#include "incontact/quaternion.hpp"
#include "incontact/sim/scene.hpp"

// The options' lines of a command's usage text.
#define INCONTACT_SCENE_OPTIONS_HELP                                                              \
  "scene options (a scene the demonstrations did not see; default: the scene's own):\n"           \
  "  --button-offset M     the button this much higher (m, added to every condition's offset)\n"   \
  "  --click-force N       the click's force (default 15 N; the click travel follows)\n"          \
  "  --button-stiffness K  the spring (default 1000 N/m; the click force stays unless given)\n"   \
  "  --button-travel M     travel to the hard stop (default: 2 mm past the click's end)\n"        \
  "  --lever-torque NM     the lever's return-spring preload (default 0.6 Nm)\n"                  \
  "  --lever-stop DEG      the lever's stop angle (default 40 deg)\n"

namespace incontact::sim_cli {

inline const char* const kSceneOptions[] = {"button-offset", "click-force", "button-stiffness", "button-travel",
                                            "lever-torque", "lever-stop"};

inline void add_scene_option_specs(std::vector<app::OptionSpec>& specs) {
  for (const char* o : kSceneOptions) specs.push_back({o, true});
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
  for (const char* o : kSceneOptions) {
    if (!args.has(o)) continue;
    words.push_back(std::string("--") + o);
    words.push_back(args.get(o));
  }
  return words;
}

}  // namespace incontact::sim_cli
