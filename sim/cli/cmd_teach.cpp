// `incontact teach`: scripted kinesthetic demonstrations in the simulator (docs/simulator.md),
// written as demo_01.csv, demo_02.csv, ... in the learning format.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "incontact/app/command_file.hpp"
#include "incontact/sim/demonstrator.hpp"
#include "scene_options.hpp"

extern const incontact::app::Command incontact_cmd_teach;

namespace {

const Command& self() { return incontact_cmd_teach; }

namespace sim = incontact::sim;

int run(int argc, char** argv) {
  Args args;
  std::vector<incontact::app::OptionSpec> specs = {{"scene", true},   {"count", true},       {"seed", true},
                                                   {"out", true},     {"wrench", false},     {"z-offset", true},
                                                   {"noise", true},   {"variability", true}, {"push-force", true},
                                                   {"force-spread", true}, {"tempo-spread", true},
                                                   {"ft-offset", true}, {"ft-drift", true}, {"ft-drift-time", true},
                                                   {"retries", true}};
  incontact::sim_cli::add_scene_option_specs(specs);
  if (!args.parse(self(), argc, argv, specs)) return incontact::app::kExitUsage;
  if (args.help()) return 0;
  if (!args.require(self(), "scene") || !args.require(self(), "out")) return incontact::app::kExitUsage;
  sim::SceneKind kind;
  if (!sim::parse_scene_kind(args.get("scene"), kind)) return usage_error(self(), "--scene must be button or handle");
  long count = 0, seed = 0, retries = 0;
  double z_offset = 0, noise = 0;
  if (!args.get_int(self(), "count", 4, count) || !args.get_int(self(), "seed", 1, seed) ||
      !args.get_int(self(), "retries", 0, retries) ||
      !args.get_double(self(), "z-offset", 0.0, z_offset) ||
      !args.get_double(self(), "noise", sim::TeachOptions::default_sensor().force_noise, noise))
    return incontact::app::kExitUsage;
  if (count < 1 || count > 99) return usage_error(self(), "--count must be 1..99");
  if (seed < 0) return usage_error(self(), "--seed must be >= 0");
  if (retries < 0 || retries > 9) return usage_error(self(), "--retries must be 0..9");
  if (std::abs(z_offset) > 0.03) return usage_error(self(), "--z-offset must be within +-0.03 m");
  if (noise < 0 || noise > 5) return usage_error(self(), "--noise must be 0..5 N");
  if (kind == sim::SceneKind::handle && z_offset != 0) return usage_error(self(), "--z-offset is for the button scene");

  sim::SceneConfig scene = kind == sim::SceneKind::button ? sim::SceneConfig::button_scene(z_offset)
                                                          : sim::SceneConfig::handle_scene();
  sim::SceneChanges changes;
  std::string error;
  if (!incontact::sim_cli::parse_scene_options(self(), args, changes)) return incontact::app::kExitUsage;
  if (!changes.apply(scene, error)) return usage_error(self(), error);
  sim::TeachOptions options;
  if (!args.get_double(self(), "variability", 1.0, options.variability) ||
      !args.get_double(self(), "push-force", options.push_force, options.push_force))
    return incontact::app::kExitUsage;
  if (options.variability < 0 || options.variability > 3) return usage_error(self(), "--variability must be 0..3");
  if (options.push_force < 5 || options.push_force > 60) return usage_error(self(), "--push-force must be 5..60 N");
  sim::SensorSettings& sensor = options.sensor;
  const sim::SensorSettings nominal = sim::TeachOptions::default_sensor();
  if (!args.get_double(self(), "force-spread", options.force_spread, options.force_spread) ||
      !args.get_double(self(), "tempo-spread", options.tempo_spread, options.tempo_spread) ||
      !args.get_double(self(), "ft-offset", options.ft_offset, options.ft_offset) ||
      !args.get_double(self(), "ft-drift", nominal.force_drift, sensor.force_drift) ||
      !args.get_double(self(), "ft-drift-time", nominal.drift_time, sensor.drift_time))
    return incontact::app::kExitUsage;
  if (options.force_spread < 0 || options.force_spread > 0.5) return usage_error(self(), "--force-spread must be 0..0.5");
  if (options.tempo_spread < 0 || options.tempo_spread > 0.5)
    return usage_error(self(), "--tempo-spread must be 0..0.5");
  if (options.ft_offset < 0 || options.ft_offset > 20) return usage_error(self(), "--ft-offset must be 0..20 N");
  if (sensor.force_drift < 0 || sensor.force_drift > 10) return usage_error(self(), "--ft-drift must be 0..10 N");
  if (sensor.drift_time < 0.5 || sensor.drift_time > 1000)
    return usage_error(self(), "--ft-drift-time must be 0.5..1000 s");
  sensor.force_noise = noise;
  sensor.torque_noise = noise * (nominal.torque_noise / nominal.force_noise);
  if (args.has("ft-drift")) sensor.torque_drift = sensor.force_drift * (nominal.torque_drift / nominal.force_drift);
  const std::string out = args.get("out");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "incontact teach: cannot create %s: %s\n", out.c_str(), ec.message().c_str());
    return 1;
  }
  int failures = 0, retried = 0;
  for (long i = 0; i < count; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "demo_%02ld.csv", i + 1);
    // Attempt a of demonstration i draws variation i + a * count: one no other attempt draws.
    sim::Demonstration demo;
    long variation = i;
    for (long attempt = 0; attempt <= retries; ++attempt) {
      variation = i + attempt * count;
      demo = sim::demonstrate(scene, static_cast<std::uint64_t>(seed), static_cast<int>(variation), options);
      if (demo.error.empty() && demo.success) break;
      if (attempt < retries) {
        std::printf("%s: variation %ld failed (%s); retrying with variation %ld\n", name, variation,
                    demo.error.empty() ? demo.summary.c_str() : demo.error.c_str(), i + (attempt + 1) * count);
      }
    }
    if (variation != i) ++retried;
    if (!demo.error.empty()) {
      std::fprintf(stderr, "incontact teach: %s: %s\n", name, demo.error.c_str());
      ++failures;
      continue;
    }
    if (!sim::write_demonstration_csv(out + "/" + name, demo.samples, args.has("wrench"), error)) {
      std::fprintf(stderr, "incontact teach: %s\n", error.c_str());
      return 1;
    }
    if (variation != i) {
      std::printf("%s (variation %ld): %s\n", name, variation, demo.summary.c_str());
    } else {
      std::printf("%s: %s\n", name, demo.summary.c_str());
    }
    if (!demo.success) ++failures;
  }
  if (retried) std::printf("%d of %ld demonstrations retried with a new variation\n", retried, count);
  if (failures) std::fprintf(stderr, "incontact teach: %d of %ld demonstrations failed\n", failures, count);
  return failures ? 1 : 0;
}

}  // namespace

extern const incontact::app::Command incontact_cmd_teach = {
    "teach", "record simulated kinesthetic demonstrations (button or handle)",
    "usage: incontact teach --scene button|handle --out DIR [options]\n"
    "  --scene S       button (press until the click) or handle (turn the lever to its stop)\n"
    "  --out DIR       directory for demo_01.csv, demo_02.csv, ... (created)\n"
    "  --count D       number of demonstrations (default 4)\n"
    "  --seed S        seed of the per-demonstration variations and sensor noise (default 1)\n"
    "  --wrench        also record torques tx,ty,tz (the 6-wrench extension)\n"
    "  --z-offset M    move the button along z by M metres (default 0)\n"
    "  --noise N       F/T force noise standard deviation in N (default 0.15)\n"
    "  --variability V scales every variation of the demonstrator's model (default 1: a person's;\n"
    "                  docs/simulator.md, \"The demonstrator's variability\")\n"
    "  --push-force N  the button press the person builds up and holds (default 22.5 N)\n"
    "  --force-spread H  the press force (button) / depth (handle) varies by 1 +- H (default 0.2;\n"
    "                  --push-force 30 --force-spread 0.33: 20-40 N)\n"
    "  --tempo-spread H  each demonstration's whole length stretched by 1 +- H, on top of the\n"
    "                  tempo and phase variations (default 0; 0.3: lengths varying +-30 % and more)\n"
    "  --ft-offset N   each demonstration's F/T force reads a constant offset, +-N per sensor axis\n"
    "                  (default 0: a tared sensor)\n"
    "  --ft-drift N    the F/T force's slow drift, standard deviation per axis (default 0.2 N;\n"
    "                  the torque's scaled alike)\n"
    "  --ft-drift-time S  the drift's time constant (default 5 s)\n"
    "  --retries R     redo a failed demonstration up to R times, each with a new variation\n"
    "                  (default 0; reported: the count retried is printed)\n"
    "Prints per demonstration whether the task succeeded; exit code 1 if any failed.\n",
    run, incontact::sim_cli::scene_options_help};
