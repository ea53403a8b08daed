// `incontact experiment button|handle`: the paper's reproduction experiments in simulation
// (Tables I-II, Fig. 3-8): train from demonstrations, run the skill in closed loop (lockstep,
// sim/experiment) under each condition and variant, write traces, tables, REPORT.md and plots
// (docs/experiments.md). Conditions, variants, scoring and the report are sim/experiment's
// (paper_experiment.hpp); here the options, the loop over the runs and the progress lines.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "incontact/app/command_file.hpp"
#include "incontact/experiment/closed_loop.hpp"
#include "incontact/experiment/fri_loop.hpp"
#include "incontact/experiment/metrics.hpp"
#include "incontact/experiment/paper_experiment.hpp"
#include "incontact/host/any_skill.hpp"
#include "incontact/host/process.hpp"
#include "incontact/sim/demonstrator.hpp"
#include "scene_options.hpp"

extern const incontact::app::Command incontact_cmd_train;
extern const incontact::app::Command incontact_cmd_experiment;

namespace {

const Command& self() { return incontact_cmd_experiment; }

namespace sim = incontact::sim;
namespace ex = incontact::experiment;
namespace fs = std::filesystem;

std::vector<std::string> demo_files(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".csv") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// `incontact train` with the paper's N and `options` (further train options, verbatim).
int train(const std::string& demos, int states, const std::string& model, const std::vector<std::string>& options) {
  std::vector<std::string> words = {"train", "--demos", demos, "--states", std::to_string(states), "--out", model,
                                    "--quiet"};
  words.insert(words.end(), options.begin(), options.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  return incontact_cmd_train.run(static_cast<int>(argv.size()), argv.data());
}

int run(int argc, char** argv) {
  // The experiment name comes first: `incontact experiment button --out DIR`.
  std::string name, error;
  if (argc >= 2 && std::string(argv[1]).rfind("--", 0) != 0) {
    name = argv[1];
    --argc;
    ++argv;
  }
  Args args;
  std::vector<incontact::app::OptionSpec> specs = {
      {"demos", true},     {"out", true},        {"model", true},      {"plots", true},
      {"no-plots", false}, {"quiet", false},     {"fri", false},       {"period-ms", true},
      {"conditioning-radius", true}, {"covariance-prior", true}, {"covariance-prior-relative", true},
      {"floors", true},    {"duration-spread", true}, {"tare", true}, {"variants", true},  {"sensor-seed", true},
      {"remote", true},    {"faults", true},     {"conditions", true}};
  incontact::sim_cli::add_scene_option_specs(specs);
  if (!args.parse(self(), argc, argv, specs)) return incontact::app::kExitUsage;
  if (args.help()) return 0;
  if (name != "button" && name != "handle") return usage_error(self(), "name the experiment: button or handle");
  const bool button = name == "button";
  const int states = button ? 10 : 15;  // the paper's N
  const std::string demos_dir = args.get("demos", std::string("fixtures/demos/") + name);
  const std::string out = args.get("out", std::string("out/experiment-") + name);
  const bool quiet = args.has("quiet");
  // --remote CMD: the FRI path's remote side is CMD's process (a board's binary under QEMU).
  const std::vector<std::string> remote = ex::command_words(args.get("remote"));
  if (args.has("remote") && remote.empty()) return usage_error(self(), "--remote needs a command line");
  std::vector<const ex::FaultProfile*> faults;
  if (args.has("faults") && !ex::select_fault_profiles(args.get("faults"), faults, error)) return usage_error(self(), error);
  const bool fri = args.has("fri") || !remote.empty() || !faults.empty();
  if (!remote.empty() && std::any_of(faults.begin(), faults.end(), [](const ex::FaultProfile* p) { return p->stall_ms > 0; })) {
    return usage_error(self(), "--faults: a stall of the remote side needs this process as the remote (no --remote)");
  }
  double conditioning_radius = 3.0;
  if (!args.get_double(self(), "conditioning-radius", 3.0, conditioning_radius)) return incontact::app::kExitUsage;
  if (!(conditioning_radius > 0)) return usage_error(self(), "--conditioning-radius must be positive");
  sim::SceneChanges scene_options;
  if (!incontact::sim_cli::parse_scene_options(self(), args, scene_options)) return incontact::app::kExitUsage;
  long sensor_seed_arg = 1000;
  if (!args.get_int(self(), "sensor-seed", 1000, sensor_seed_arg)) return incontact::app::kExitUsage;
  if (sensor_seed_arg < 0) return usage_error(self(), "--sensor-seed must be >= 0");
  const std::uint64_t sensor_seed = static_cast<std::uint64_t>(sensor_seed_arg);
  std::vector<const ex::Variant*> variants;
  if (!ex::select_variants(args.get("variants"), variants, error)) return usage_error(self(), error);
  if (!remote.empty() && std::none_of(variants.begin(), variants.end(), [](const ex::Variant* v) {
        return std::string(v->name) == "default";
      })) {
    return usage_error(self(), "--remote runs the variant default (the remote's own defaults): add it to --variants");
  }
  std::vector<const ex::Condition*> conditions;
  if (!ex::select_conditions(ex::experiment_conditions(button), args.get("conditions"), conditions, error)) {
    return usage_error(self(), error);
  }
  long fri_period_ms = 10;
  if (!args.get_int(self(), "period-ms", 10, fri_period_ms)) return incontact::app::kExitUsage;
  if (fri_period_ms < 1 || fri_period_ms > 100) return usage_error(self(), "--period-ms must be 1..100 (friOpen)");
  std::vector<std::string> train_options;
  std::string training = "Model trained with `incontact train`'s defaults.";
  for (const char* option : {"covariance-prior", "covariance-prior-relative", "floors", "duration-spread", "tare"}) {
    if (!args.has(option)) continue;
    if (args.has("model")) return usage_error(self(), std::string("--") + option + " is a training option: not with --model");
    train_options.push_back(std::string("--") + option);
    train_options.push_back(args.get(option));
  }
  const std::string cli = fri ? incontact::host::self_executable() : std::string();
  if (fri && cli.empty()) {
    std::fprintf(stderr, "incontact experiment: --fri: cannot find this executable (/proc/self/exe)\n");
    return 1;
  }
  std::error_code ec;
  fs::create_directories(out + "/traces", ec);
  if (ec) {
    std::fprintf(stderr, "incontact experiment: cannot create %s\n", out.c_str());
    return 1;
  }
  const std::vector<std::string> files = demo_files(demos_dir);
  if (files.empty()) {
    std::fprintf(stderr, "incontact experiment: %s: no .csv demonstrations\n", demos_dir.c_str());
    return 1;
  }
  std::vector<ex::DemoTrace> demos(files.size());
  std::size_t longest = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (!ex::read_demo(files[i], demos[i], error)) {
      std::fprintf(stderr, "incontact experiment: %s\n", error.c_str());
      return 1;
    }
    longest = std::max(longest, demos[i].size());
  }
  std::string model = args.get("model");
  if (!model.empty()) {
    training = "Model: " + model + ".";
  } else if (!train_options.empty()) {
    training = "Model trained with `incontact train`'s defaults but";
    for (const std::string& w : train_options) training += " " + w;
    training += ".";
  }
  if (model.empty()) {
    model = out + "/" + name + ".model";
    std::printf("[experiment] training %d states from %zu demonstrations in %s\n", states, files.size(),
                demos_dir.c_str());
    std::fflush(stdout);
    if (train(demos_dir, states, model, train_options) != 0) return 1;
  }
  // The longest demonstration plus 1 s: time to finish the task and to settle.
  const int ticks = static_cast<int>(longest) + 100;
  const int count = static_cast<int>(conditions.size());
  const double demo_peak = ex::demonstrated_peak(demos);
  std::vector<ex::Result> results;
  double period = 0.01;
  const int total = count * static_cast<int>(variants.size());
  int done = 0;
  for (const ex::Variant* variant : variants) {
    const ex::Variant& v = *variant;
    for (int c = 0; c < count; ++c) {
      const ex::Condition& cond = *conditions[static_cast<std::size_t>(c)];
      incontact::SkillOptions options = v.options();
      // Conditions 1 and 2 hold k constant: the skill is told, so that nothing it derives from
      // its stiffness (released axes, damping injection) assumes a release that is not applied.
      if (cond.feed != ex::Feed::full) options.stiffness_law = incontact::StiffnessLaw::constant;
      if (options.conditioning_radius > 0) options.conditioning_radius = conditioning_radius;
      auto skill = incontact::host::load_skill(model, options, error);
      if (!skill) {
        std::fprintf(stderr, "incontact experiment: %s\n", error.c_str());
        return 1;
      }
      period = skill->period();
      sim::SimulationConfig config;
      config.scene = button ? sim::SceneConfig::button_scene(cond.z_offset) : sim::SceneConfig::handle_scene();
      if (!scene_options.apply(config.scene, error)) return usage_error(self(), error);
      // The same wrist sensor as the demonstrations' (noise and drift), seeded per run.
      config.sensor = sim::TeachOptions::default_sensor();
      config.seed = sensor_seed + static_cast<std::uint64_t>(c);
      ex::LoopSettings settings;
      settings.feed = cond.feed;
      settings.ticks = ticks;
      skill->wrench_envelope(settings.limits.wrench_min, settings.limits.wrench_max);
      std::vector<ex::TraceRow> rows;
      ex::Result r;
      r.condition = &cond;
      r.variant = &v;
      r.completed = ex::run_closed_loop(*skill, config, settings, rows, r.error);
      r.errors = ex::reproduction_errors(rows, demos);
      ex::score_run(rows, button, period, r);
      r.trace = out + "/traces/" + cond.name + "_" + v.name + ".csv";
      if (!ex::write_trace_csv(r.trace, rows, error)) {
        std::fprintf(stderr, "incontact experiment: %s\n", error.c_str());
        return 1;
      }
      // A remote of its own sends the skill's full command with its defaults: the conditions
      // that feed all of it, in the variant default.
      const bool remote_can = cond.feed == ex::Feed::full && std::string(v.name) == "default";
      if (fri && (remote.empty() || remote_can)) {
        ex::FriSettings fs_settings;
        fs_settings.cli = cli;
        fs_settings.scene = name;
        fs_settings.z_offset = cond.z_offset;
        fs_settings.period_ms = static_cast<int>(fri_period_ms);
        fs_settings.robot_log = out + "/traces/" + cond.name + "_" + v.name + "_fri_robot.log";
        fs_settings.sensor_seed = static_cast<long>(config.seed);  // the lockstep run's sensor
        fs_settings.scene_options = incontact::sim_cli::scene_option_words(args);
        if (!remote.empty()) {
          fs_settings.remote = remote;
          fs_settings.remote.insert(fs_settings.remote.end(),
                                    {"--conditioning-radius", std::to_string(options.conditioning_radius)});
          fs_settings.model = model;
          fs_settings.remote_log = out + "/traces/" + cond.name + "_" + v.name + "_fri_remote.log";
        }
        std::vector<ex::TraceRow> fri_rows;
        if (faults.empty()) {
          r.fri_run = true;
          r.fri_completed = ex::run_fri_loop(*skill, settings, fs_settings, fri_rows, r.fri, r.fri_error);
          r.fri_errors = ex::reproduction_errors(fri_rows, demos);
          r.fri_success = button ? r.fri.clicks > 0 : r.fri.reached_stop;
          if (!ex::write_trace_csv(out + "/traces/" + cond.name + "_" + v.name + "_fri.csv", fri_rows, error)) {
            std::fprintf(stderr, "incontact experiment: %s\n", error.c_str());
            return 1;
          }
        }
        // --faults: one run per profile through the KRL's restarts (3 friStarts), seeded by the
        // sensor's seed, instead of the comparison with the lockstep run.
        for (const ex::FaultProfile* profile : faults) {
          ex::FriSettings faulted = fs_settings;
          faulted.robot_options = ex::command_words(profile->robot);
          faulted.fault_seed = static_cast<long>(config.seed);
          faulted.max_starts = 3;
          faulted.stall_ms = profile->stall_ms;
          faulted.robot_log = out + "/traces/" + cond.name + "_" + v.name + "_" + profile->name + "_robot.log";
          if (!faulted.remote.empty()) {
            faulted.remote_log = out + "/traces/" + cond.name + "_" + v.name + "_" + profile->name + "_remote.log";
          }
          ex::FaultRun run;
          run.profile = profile;
          ex::run_fri_loop(*skill, settings, faulted, fri_rows, run.outcome, run.error);
          run.success = button ? run.outcome.clicks > 0 : run.outcome.reached_stop;
          run.verdict = ex::fault_verdict(run.success, run.outcome.sim_failed, run.outcome.peak_force, demo_peak);
          if (!quiet) {
            std::printf("[experiment] condition %-6s variant %-9s  faults %-20s %-6s peak %.1f N (demos %.1f N), "
                        "%d friStart(s), %d fallback(s), %u link loss(es)%s\n",
                        cond.name, v.name, profile->name, ex::to_string(run.verdict), run.outcome.peak_force,
                        demo_peak, run.outcome.fri_starts, run.outcome.fallbacks, run.outcome.link_losses,
                        run.error.empty() ? "" : (" (" + run.error + ")").c_str());
            std::fflush(stdout);
          }
          if (!ex::write_trace_csv(out + "/traces/" + cond.name + "_" + v.name + "_" + profile->name + "_fri.csv",
                                   fri_rows, error)) {
            std::fprintf(stderr, "incontact experiment: %s\n", error.c_str());
            return 1;
          }
          r.fault_runs.push_back(run);
        }
      }
      ++done;
      if (!quiet) {
        std::printf("[experiment %2d/%d] condition %-6s variant %-9s  position %.4f m  orientation %.3f deg  force "
                    "%.3f N  %s%s\n",
                    done, total, cond.name, v.name, r.errors.position, r.errors.orientation, r.errors.force,
                    button ? (r.success ? "pressed" : "not pressed") : (r.success ? "reached the stop" : "no stop"),
                    r.completed ? "" : (" (stopped: " + r.error + ")").c_str());
        std::fflush(stdout);
      }
      if (!quiet && r.fri_run) {  // after the lockstep line
        const char* outcome = button ? (r.fri_success ? "pressed" : "not pressed")
                                     : (r.fri_success ? "reached the stop" : "no stop");
        std::printf("[experiment %2d/%d] condition %-6s variant %-9s  FRI path: position %.4f m  orientation %.3f deg  "
                    "force %.3f N  %s (%s), answers p50 %.0f us p99 %.0f us max %.0f us%s\n",
                    done, total, cond.name, v.name, r.fri_errors.position, r.fri_errors.orientation, r.fri_errors.force,
                    outcome, r.fri_success == r.success ? "as in lockstep" : "NOT as in lockstep",
                    r.fri.answer_p50 * 1e6, r.fri.answer_p99 * 1e6, r.fri.answer_max * 1e6, r.fri_completed ? "" : (" (stopped: " + r.fri_error + ")").c_str());
        std::fflush(stdout);
      }
      results.push_back(r);
    }
  }
  ex::write_table_csv(out + "/table.csv", results);
  if (fri && faults.empty()) ex::write_fri_csv(out + "/fri.csv", results, remote.empty() ? "this process" : args.get("remote"));
  if (!faults.empty()) ex::write_faults_csv(out + "/faults.csv", results, demo_peak);
  bool plots = !args.has("no-plots");
  if (plots) {
    const std::string script = args.get("plots", "toolchain/report/plots.py");
    if (!fs::exists(script)) {
      std::fprintf(stderr, "incontact experiment: %s not found: no plots (use --plots PATH)\n", script.c_str());
      plots = false;
    } else {
      std::printf("[experiment] plotting with %s\n", script.c_str());
      std::fflush(stdout);
      const std::string cmd = "/usr/bin/python3 '" + script + "' --scene " + name + " --demos '" +
                              demos_dir + "' --model '" + model + "' --out '" + out + "' --variant commanded";
      if (std::system(cmd.c_str()) != 0) {
        std::fprintf(stderr, "incontact experiment: plotting failed (the tables are written)\n");
        plots = false;
      }
    }
  }
  sim::SceneConfig reported = button ? sim::SceneConfig::button_scene(0) : sim::SceneConfig::handle_scene();
  if (!scene_options.apply(reported, error)) return usage_error(self(), error);
  ex::write_report(out + "/REPORT.md", reported, states, static_cast<int>(files.size()), ticks, period, results,
                   plots, static_cast<int>(fri_period_ms), training, args.get("remote"));
  std::printf("\n%-7s %-9s %12s %12s %10s  %s\n", "cond", "variant", "position m", "orient deg", "force N",
              button ? "pressed (paper)" : "stop (paper)");
  for (const ex::Result& r : results) {
    std::printf("%-7s %-9s %12.4f %12.3f %10.3f  %s (%s)\n", r.condition->name, r.variant->name, r.errors.position,
                r.errors.orientation, r.errors.force, r.success ? "yes" : "no", r.condition->paper_outcome);
  }
  std::printf("\nreport: %s/REPORT.md\n", out.c_str());
  return 0;
}

}  // namespace

extern const incontact::app::Command incontact_cmd_experiment = {
    "experiment", "the paper's experiments in simulation: train, reproduce, tables, REPORT.md and plots",
    "usage: incontact experiment button|handle [options]\n"
    "  button          D demonstrations, N = 10; conditions 1, 2, 3, 4a (button -2 cm), 4b (+2 cm)\n"
    "  handle          N = 15; pose + force + stiffness modulation\n"
    "  --demos DIR     demonstration CSV files (default fixtures/demos/button|handle)\n"
    "  --out DIR       output: model, traces/, table.csv, REPORT.md, PNG figures\n"
    "                  (default out/experiment-button|handle)\n"
    "  --model FILE    skip training and use this model file\n"
    "  --plots PATH    plotting script (default toolchain/report/plots.py)\n"
    "  --no-plots      tables and REPORT.md only\n"
    "  --quiet         no progress lines\n"
    "  --fri           also run each condition through the FRI path in real time: `incontact robot`\n"
    "                  as its own process, this one the remote side over loopback UDP; REPORT.md\n"
    "                  compares the outcomes\n"
    "  --remote CMD    the FRI path's remote side as a process of its own: CMD (words split at\n"
    "                  spaces) with --model, --port 0, --idle-exit appended, e.g. \"qemu-aarch64\n"
    "                  build/aarch64/bin/incontact controller\" (the board's binary) or\n"
    "                  \"build/golden/bin/incontact controller\"; the conditions that send the full\n"
    "                  command, variant default (implies --fri; fri.csv: outcomes, answer times)\n"
    "  --period-ms T   friOpen period of the FRI path, 1..100 ms (default 10)\n"
    "  --faults LIST   instead: one FRI run per fault profile (comma-separated, or all: none,\n"
    "                  loss-1, loss-10, loss-10-open, delay, late, outage-{approach,contact,press}-\n"
    "                  {50,500}, drives-off-press, stall-100), the KRL restarting after a fallback\n"
    "                  (3 friStarts); faults.csv: verdict done, held or unsafe per run (implies --fri)\n"
    "  --conditions LIST  run only these conditions (comma-separated; default all)\n"
    "  --conditioning-radius R  bounded variants: offsets bounded to R standard deviations (default 3)\n"
    "  --covariance-prior NU, --covariance-prior-relative R  passed to `incontact train` (the\n"
    "                  states' breadth; docs/experiments.md, \"The covariance prior\")\n"
    "  --floors F, --duration-spread C  passed to `incontact train` (docs/training.md, \"Floors\")\n"
    "  --tare S        passed to `incontact train`: each demonstration's wrench tared over its first S s\n"
    "  --variants LIST comma-separated variants (default: default,paper,commanded,occupancy,joint,\n"
    "                  bounded); the ablation's: touch-evidence, no-tempering, tempered-0.03,\n"
    "                  measured-contact, clock, full-wait, no-hold, no-follow, no-mask, no-damping,\n"
    "                  damping-at-rest, measured-q, measured-x, segment-end, unbounded, no-settle\n"
    "  --sensor-seed S seed of the F/T sensor's noise and drift in the runs (default 1000)\n"
    "Variant default is the library's defaults; paper the paper's form (segment-end belief,\n"
    "separate conditioning, x* from the measured x); commanded, occupancy, joint and bounded\n"
    "the steps between. Commands pass the board's limits (port/limits.hpp). See docs/experiments.md.\n",
    run, incontact::sim_cli::scene_options_help};
