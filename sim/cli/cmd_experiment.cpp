// `incontact experiment button|handle`: the paper's reproduction experiments in simulation
// (Tables I-II, Fig. 3-8): train from demonstrations, run the skill in closed loop (lockstep,
// sim/experiment) under each condition and variant, write traces, tables, REPORT.md and plots
// (docs/experiments.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "incontact/app/args.hpp"
#include "incontact/experiment/closed_loop.hpp"
#include "incontact/experiment/fri_loop.hpp"
#include "incontact/experiment/metrics.hpp"
#include "incontact/host/any_skill.hpp"
#include "incontact/host/process.hpp"
#include "incontact/sim/demonstrator.hpp"
#include "scene_options.hpp"

extern const incontact::app::Command incontact_cmd_train;

namespace {

using incontact::app::Args;
using incontact::app::Command;
using incontact::app::usage_error;
namespace sim = incontact::sim;
namespace ex = incontact::experiment;
namespace fs = std::filesystem;

extern const Command& self();

struct Condition {
  const char* name;
  const char* what;
  ex::Feed feed;
  double z_offset;
  // The paper's result (Tables I and II; method.md, last section).
  double paper_position, paper_orientation, paper_force;
  const char* paper_outcome;
};

const Condition kButton[] = {
    {"1", "pose only, constant k", ex::Feed::pose_only, 0.0, 0.015, 0.543, 10.769, "not pressed"},
    {"2", "pose + force, constant k", ex::Feed::pose_force, 0.0, 0.015, 0.555, 8.301, "not pressed"},
    {"3", "pose + force + stiffness (eq. 20)", ex::Feed::full, 0.0, 0.015, 0.613, 4.737, "pressed"},
    {"4a", "as 3, button 2 cm lower", ex::Feed::full, -0.02, 0.021, 0.534, 5.316, "pressed"},
    {"4b", "as 3, button 2 cm higher", ex::Feed::full, 0.02, 0.016, 0.547, 4.483, "pressed"},
};
const Condition kHandle[] = {
    {"handle", "pose + force + stiffness (eq. 20)", ex::Feed::full, 0.0, 0.023, 2.874, 6.547, "reached the stop"},
};

using incontact::PositionIntegration;
using incontact::SkillOptions;

// A skill configuration the experiment runs: the defaults, the paper's form and the steps
// between them, and (by name, --variants) the defaults with one lever undone: the ablation.
struct Variant {
  const char* name;
  const char* what;
  SkillOptions (*options)();
  bool in_table;  // run unless --variants names others
};

SkillOptions paper_with(PositionIntegration integration, incontact::BeliefKind belief,
                        incontact::Conditioning conditioning, double radius) {
  SkillOptions o = incontact::paper_options();
  o.position_integration = integration;
  o.belief = belief;
  o.conditioning = conditioning;
  o.conditioning_radius = radius;
  return o;
}

const Variant kVariants[] = {
    {"default", "the library's defaults: contact evidence from the F/T sensor, x* from x*, occupancy belief, "
                "bounded GMR, physical covariance floors (docs/method.md)",
     [] { return SkillOptions{}; }, true},
    {"paper", "segment-end belief (eq. 8), separate conditioning (eq. 11), x* from the measured x (eq. 12 as pinned)",
     [] { return incontact::paper_options(); }, true},
    {"commanded", "as paper, but x* integrated from the last commanded x* (as eq. 13 does for q*)",
     [] { return paper_with(PositionIntegration::commanded, incontact::BeliefKind::segment_end, incontact::Conditioning::separate, 0); },
     true},
    {"occupancy", "occupancy belief, separate conditioning, x* from x*",
     [] { return paper_with(PositionIntegration::commanded, incontact::BeliefKind::occupancy, incontact::Conditioning::separate, 0); },
     true},
    {"joint", "segment-end belief, joint conditioning on [x; q], x* from x*",
     [] { return paper_with(PositionIntegration::commanded, incontact::BeliefKind::segment_end, incontact::Conditioning::joint, 0); },
     true},
    {"bounded", "as commanded, with the conditioning offsets of eq. 9-11 bounded to 3 standard deviations of the "
                "states' support",
     [] { return paper_with(PositionIntegration::commanded, incontact::BeliefKind::segment_end, incontact::Conditioning::separate, 3); },
     true},
    {"no-touch-evidence", "default, but the pose-only belief (touch_evidence 0)",
     [] { SkillOptions o; o.touch_evidence = 0; return o; }, false},
    {"no-tempering", "default, but log Q untempered (evidence_weight 1)",
     [] { SkillOptions o; o.evidence_weight = 1; return o; }, false},
    {"no-measured-contact", "default, but stiffness and f* from the belief alone (measured_contact off)",
     [] { SkillOptions o; o.measured_contact = false; return o; }, false},
    {"no-clock", "default, but the press states' durations count down while held (contact_clock off)",
     [] { SkillOptions o; o.contact_clock = false; return o; }, false},
    {"no-hold", "default, but x* advances into a measured contact (hold_contact_axes off)",
     [] { SkillOptions o; o.hold_contact_axes = false; return o; }, false},
    {"no-mask", "default, but GMR conditions on the pushed axis (mask_pushed_axes off)",
     [] { SkillOptions o; o.mask_pushed_axes = false; return o; }, false},
    {"no-damping", "default, but no damping injection (contact_damping_mass 0)",
     [] { SkillOptions o; o.contact_damping_mass = 0; return o; }, false},
    {"measured-x", "default, but x* from the measured x (eq. 12 as pinned)",
     [] { SkillOptions o; o.position_integration = PositionIntegration::measured; return o; }, false},
    {"segment-end", "default, but the segment-end belief (eq. 8)",
     [] { SkillOptions o; o.belief = incontact::BeliefKind::segment_end; return o; }, false},
    {"unbounded", "default, but GMR offsets unbounded (conditioning_radius 0)",
     [] { SkillOptions o; o.conditioning_radius = 0; return o; }, false},
};
// The variants a comma-separated list names (empty: those of the table), in the table's order.
bool select_variants(const std::string& list, std::vector<const Variant*>& out, std::string& error) {
  out.clear();
  if (list.empty()) {
    for (const Variant& v : kVariants)
      if (v.in_table) out.push_back(&v);
    return true;
  }
  std::string rest = list + ",";
  for (std::size_t at = 0; at < rest.size();) {
    const std::size_t comma = rest.find(',', at);
    const std::string word = rest.substr(at, comma - at);
    at = comma + 1;
    const Variant* found = nullptr;
    for (const Variant& v : kVariants)
      if (word == v.name) found = &v;
    if (found == nullptr) {
      error = "--variants: no variant '" + word + "' (";
      for (const Variant& v : kVariants) error += std::string(v.name) + " ";
      error.back() = ')';
      return false;
    }
    out.push_back(found);
  }
  return true;
}

constexpr double kLetBack = 2.0 * 3.14159265358979323846 / 180;  // rad: the lever is back

struct Result {
  const Condition* condition;
  const Variant* variant;
  ex::Errors errors;
  bool success = false;
  bool completed = false;
  std::string error;
  double peak_push = 0;     // N, max of -fz (button) or |f| (handle)
  double extreme = 0;       // button: max travel (mm); handle: max lever angle (deg)
  int lost_track_ticks = 0;
  // Button: what the press was made of, over the periods in which the tool pushed on the cap.
  double contact_time = 0;        // s with a push above kTouch
  double feedforward_push = 0;    // N, the largest downward feed-forward force sent then
  double contact_stiffness = -1;  // N/m, the lowest z stiffness sent then (-1: no contact)
  std::string trace;
  // The same run through the FRI path (--fri): robot process, remote side over UDP.
  bool fri_run = false;
  bool fri_completed = false, fri_success = false;
  ex::Errors fri_errors;
  ex::FriOutcome fri;
  std::string fri_error;
};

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

const char* yes_no(bool b) { return b ? "yes" : "no"; }

constexpr double kTouch = 1.0;  // N: the tool pushes on the button's cap

// One line on what a button run's press was made of: whether the tool reached the cap, and
// how the feed-forward force and the stiffness compare with the button's preload and click.
std::string press_cause(const Result& r) {
  const sim::ButtonParams b = sim::SceneConfig::button_scene(r.condition->z_offset).button;
  const double click_force = b.preload + b.stiffness * b.click_travel;
  char line[512];
  if (r.contact_time <= 0) {
    std::snprintf(line, sizeof line, "the tool never pushed on the cap (peak push %.1f N)", r.peak_push);
  } else {
    std::snprintf(line, sizeof line,
                  "%.2f s on the cap; the feed-forward pushed at most %.1f N (the cap moves past %.0f N, clicks at "
                  "%.0f N) at stiffness down to %.0f N/m; peak push %.1f N, travel %.2f mm",
                  r.contact_time, r.feedforward_push, b.preload, click_force, r.contact_stiffness, r.peak_push,
                  r.extreme);
  }
  return line;
}

void write_table_csv(const std::string& path, const std::vector<Result>& results) {
  std::ofstream f(path);
  f << "condition,variant,position_m,orientation_deg,force_n,success,completed,peak_push_n,extreme,lost_track_ticks,"
       "paper_position_m,paper_orientation_deg,paper_force_n\n";
  char line[512];
  for (const Result& r : results) {
    std::snprintf(line, sizeof line, "%s,%s,%.17g,%.17g,%.17g,%d,%d,%.17g,%.17g,%d,%g,%g,%g\n", r.condition->name,
                  r.variant->name, r.errors.position, r.errors.orientation, r.errors.force, r.success ? 1 : 0,
                  r.completed ? 1 : 0, r.peak_push, r.extreme, r.lost_track_ticks, r.condition->paper_position,
                  r.condition->paper_orientation, r.condition->paper_force);
    f << line;
  }
}

void write_report(const std::string& path, bool button, int states, int demos, int ticks, double period,
                  const std::vector<Result>& results, bool plots, int fri_period_ms, const std::string& training) {
  std::ofstream f(path);
  char line[1024];
  f << "# " << (button ? "Button" : "Handle") << " experiment (simulation)\n\n";
  f << "Generated by `incontact experiment " << (button ? "button" : "handle") << "`: " << demos
    << " demonstrations, " << states << " states, closed loop in lockstep (skill at "
    << static_cast<int>(std::lround(1.0 / period)) << " Hz, physics at 1 kHz) for " << ticks
    << " command periods. " << training << " Method, definitions and discussion: docs/experiments.md.\n\n";
  f << "RMSE: per demonstration over the common length (min of the two lengths, samples paired by "
       "time index from the start, no alignment), measured pose (forward kinematics) and F/T force "
       "against the demonstration; Euclidean norm over x y z (m), rotation angle 2 acos|<q, q_d>| (deg), "
       "norm over fx fy fz (N); then averaged over the demonstrations.\n\n";
  f << "Success: " << (button ? "the button clicked (travel past 2.5 mm) at least once." :
                                "the lever reached its 40 deg stop at least once.") << "\n\n";
  for (const Variant& v : kVariants) {
    bool ran = false;
    for (const Result& r : results) ran = ran || r.variant == &v;
    if (!ran) continue;
    f << "## Variant `" << v.name << "`: " << v.what << "\n\n";
    f << "| condition | what is sent | position (m) | orientation (deg) | force (N) | " << (button ? "pressed" : "stop")
      << " | peak push (N) | " << (button ? "max travel (mm)" : "max angle (deg)")
      << " | paper: position / orientation / force | paper outcome |\n";
    f << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Result& r : results) {
      if (r.variant != &v) continue;
      std::snprintf(line, sizeof line, "| %s | %s | %.4f | %.3f | %.3f | %s%s | %.1f | %.2f | %.3f / %.3f / %.3f | %s |\n",
                    r.condition->name, r.condition->what, r.errors.position, r.errors.orientation, r.errors.force,
                    yes_no(r.success), r.completed ? "" : " (stopped: see below)", r.peak_push, r.extreme,
                    r.condition->paper_position, r.condition->paper_orientation, r.condition->paper_force,
                    r.condition->paper_outcome);
      f << line;
    }
    f << "\n";
  }
  bool any_error = false;
  for (const Result& r : results) {
    if (r.completed) continue;
    if (!any_error) f << "## Runs that stopped early\n\n";
    any_error = true;
    f << "- " << r.condition->name << " / " << r.variant->name << ": " << r.error << "\n";
  }
  if (any_error) f << "\n";
  if (button) {
    auto find = [&](const char* c, const char* v) -> const Result* {
      for (const Result& r : results)
        if (std::string(r.condition->name) == c && std::string(r.variant->name) == v) return &r;
      return nullptr;
    };
    for (const char* variant : {"default", "paper", "commanded", "bounded"}) {
      const Result* r1 = find("1", variant);
      const Result* r2 = find("2", variant);
      const Result* r3 = find("3", variant);
      const Result* r4a = find("4a", variant);
      const Result* r4b = find("4b", variant);
      if (!r1 || !r2 || !r3 || !r4a || !r4b) continue;
      f << "## The paper's expectations (variant `" << variant << "`)\n\n";
      f << "- conditions 1 and 2 do not press the button: " << (!r1->success && !r2->success ? "holds" : "DOES NOT HOLD")
        << " (1: " << yes_no(r1->success) << ", 2: " << yes_no(r2->success) << ")\n";
      f << "- conditions 3, 4a and 4b press it: "
        << (r3->success && r4a->success && r4b->success ? "holds" : "DOES NOT HOLD") << " (3: " << yes_no(r3->success)
        << ", 4a: " << yes_no(r4a->success) << ", 4b: " << yes_no(r4b->success) << ")\n";
      const bool order = r3->errors.force < r2->errors.force && r2->errors.force < r1->errors.force;
      std::snprintf(line, sizeof line, "- force RMSE 3 < 2 < 1: %s (%.3f, %.3f, %.3f N)\n",
                    order ? "holds" : "DOES NOT HOLD", r3->errors.force, r2->errors.force, r1->errors.force);
      f << line << "\n";
    }
    f << "## Why the outcomes differ from the paper\n\n"
         "In the paper the skill presses by its feed-forward force: on the cap the stiffness falls (eq. 20) "
         "and the belief moves on through the press states by their durations, whose f* pushes the cap "
         "down. Every run whose outcome differs from the paper's, and what its press was made of:\n\n";
    for (const Result& r : results) {
      const bool paper_pressed = std::string(r.condition->paper_outcome) == "pressed";
      if (r.success == paper_pressed) continue;
      f << "- " << r.condition->name << " / " << r.variant->name << ": " << (r.success ? "pressed" : "not pressed")
        << ", " << press_cause(r) << "\n";
    }
    f << "\nThe variant default is the library's: its belief sees measured touch and waits for it, and its "
         "stiffness and feed-forward wait for measured contact (docs/method.md, \"Measured contact\"). The "
         "paper-form variants (paper, commanded, occupancy, joint, bounded) see the pose only: the belief "
         "enters or skips the press states on time, not on touch, so their presses, when there are any, come "
         "from the setpoint or the stiffness, not from the press states' feed-forward (docs/experiments.md, "
         "\"Ablation\"). One demonstration set is one sample: `incontact campaign` counts over many.\n\n";
  } else {
    f << "## The paper's expectation\n\n";
    for (const Result& r : results) {
      f << "- the lever reaches its stop (variant `" << r.variant->name << "`): " << (r.success ? "holds" : "DOES NOT HOLD")
        << "\n";
    }
    f << "\n";
  }
  bool any_fri = false;
  for (const Result& r : results) any_fri = any_fri || r.fri_run;
  if (any_fri) {
    f << "## The FRI path (real time, two processes over loopback UDP)\n\n";
    f << "Each run again with `incontact robot` as its own process and this one as the remote side "
         "(port::Session, port::SkillRate, the same limits), friOpen(" << fri_period_ms << " ms). RMSE from the "
         "measurement datagrams (float on the wire), one row per skill step.\n\n";
    f << "| condition | variant | lockstep: " << (button ? "pressed" : "stop") << " | FRI: " << (button ? "pressed" : "stop")
      << " | same outcome | FRI position (m) | FRI orientation (deg) | FRI force (N) | FRI " << (button ? "max travel (mm)" : "max angle (deg)")
      << " | link losses |\n";
    f << "|---|---|---|---|---|---|---|---|---|---|\n";
    int same = 0, runs = 0;
    for (const Result& r : results) {
      if (!r.fri_run) continue;
      ++runs;
      same += r.fri_success == r.success ? 1 : 0;
      std::snprintf(line, sizeof line, "| %s | %s | %s | %s%s | %s | %.4f | %.3f | %.3f | %.2f | %u |\n", r.condition->name,
                    r.variant->name, yes_no(r.success), yes_no(r.fri_success), r.fri_completed ? "" : " (stopped: see below)",
                    yes_no(r.fri_success == r.success), r.fri_errors.position, r.fri_errors.orientation, r.fri_errors.force,
                    button ? r.fri.max_travel * 1e3 : r.fri.max_lever_angle * 180.0 / 3.14159265358979323846,
                    r.fri.link_losses);
      f << line;
    }
    f << "\nSame task outcome in " << same << " of " << runs << " runs.\n\n";
    for (const Result& r : results) {
      if (r.fri_run && !r.fri_completed) f << "- FRI " << r.condition->name << " / " << r.variant->name << ": " << r.fri_error << "\n";
    }
  }
  if (plots) {
    f << "## Figures\n\n";
    if (button) {
      f << "Figures of the variant `commanded` (the paper variant never reaches the button).\n\n";
      f << "- Fig. 3 style, |force| mixture and P(C|F) per axis: ![](fig3_contact_model.png)\n";
      f << "- Fig. 4-5 style, pose and force of condition 3 against the demonstrations and the commanded profile: "
           "![](fig45_reproduction.png)\n";
      f << "- Fig. 6 style, stiffness against the belief (condition 3): ![](fig6_stiffness.png)\n";
      f << "- Fig. 7 style, tool-z force under conditions 1-3: ![](fig7_conditions.png)\n";
      f << "- Fig. 8 style, tool-z force under 4a/4b: ![](fig8_displaced.png)\n";
    } else {
      f << "- Fig. 3 style, |force| mixture and P(C|F) per axis: ![](fig3_contact_model.png)\n";
      f << "- Fig. 4-5 style, pose and force against the demonstrations and the commanded profile: "
           "![](fig45_reproduction.png)\n";
      f << "- Fig. 6 style, stiffness against the belief: ![](fig6_stiffness.png)\n";
    }
  }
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
      {"floors", true},    {"duration-spread", true}, {"variants", true},  {"sensor-seed", true}};
  incontact::sim_cli::add_scene_option_specs(specs);
  if (!args.parse(self(), argc, argv, specs)) return incontact::app::kExitUsage;
  if (args.help()) return 0;
  if (name != "button" && name != "handle") return usage_error(self(), "name the experiment: button or handle");
  const bool button = name == "button";
  const int states = button ? 10 : 15;  // the paper's N
  const std::string demos_dir = args.get("demos", std::string("fixtures/demos/") + name);
  const std::string out = args.get("out", std::string("out/experiment-") + name);
  const bool quiet = args.has("quiet");
  const bool fri = args.has("fri");
  double conditioning_radius = 3.0;
  if (!args.get_double(self(), "conditioning-radius", 3.0, conditioning_radius)) return incontact::app::kExitUsage;
  if (!(conditioning_radius > 0)) return usage_error(self(), "--conditioning-radius must be positive");
  sim::SceneChanges scene_options;
  if (!incontact::sim_cli::parse_scene_options(self(), args, scene_options)) return incontact::app::kExitUsage;
  long sensor_seed_arg = 1000;
  if (!args.get_int(self(), "sensor-seed", 1000, sensor_seed_arg)) return incontact::app::kExitUsage;
  if (sensor_seed_arg < 0) return usage_error(self(), "--sensor-seed must be >= 0");
  const std::uint64_t sensor_seed = static_cast<std::uint64_t>(sensor_seed_arg);
  std::vector<const Variant*> variants;
  if (!select_variants(args.get("variants"), variants, error)) return usage_error(self(), error);
  long fri_period_ms = 10;
  if (!args.get_int(self(), "period-ms", 10, fri_period_ms)) return incontact::app::kExitUsage;
  if (fri_period_ms < 1 || fri_period_ms > 100) return usage_error(self(), "--period-ms must be 1..100 (friOpen)");
  std::vector<std::string> train_options;
  std::string training = "Model trained with `incontact train`'s defaults.";
  for (const char* option : {"covariance-prior", "covariance-prior-relative", "floors", "duration-spread"}) {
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
  const Condition* conditions = button ? kButton : kHandle;
  const int count = button ? 5 : 1;
  std::vector<Result> results;
  double period = 0.01;
  const int total = count * static_cast<int>(variants.size());
  int done = 0;
  for (const Variant* variant : variants) {
    const Variant& v = *variant;
    for (int c = 0; c < count; ++c) {
      const Condition& cond = conditions[c];
      incontact::SkillOptions options = v.options();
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
      Result r;
      r.condition = &cond;
      r.variant = &v;
      r.completed = ex::run_closed_loop(*skill, config, settings, rows, r.error);
      r.errors = ex::reproduction_errors(rows, demos);
      for (const ex::TraceRow& row : rows) {
        if (button) {
          r.success = r.success || row.scene.click_count > 0;
          r.peak_push = std::max(r.peak_push, -row.measured_wrench[2]);
          r.extreme = std::max(r.extreme, row.scene.button_travel * 1e3);
          if (-row.measured_wrench[2] > kTouch) {
            r.contact_time += period;
            r.feedforward_push = std::max(r.feedforward_push, -row.command.wrench[2]);
            const double k = row.command.stiffness[2];
            r.contact_stiffness = r.contact_stiffness < 0 ? k : std::min(r.contact_stiffness, k);
          }
        } else {
          r.success = r.success || row.scene.reached_stop;
          r.peak_push = std::max(r.peak_push, row.measured_wrench.head<3>().norm());
          r.extreme = std::max(r.extreme, row.scene.lever_angle * 180.0 / 3.14159265358979323846);
        }
        if (row.status & incontact::step_status::lost_track) ++r.lost_track_ticks;
      }
      // The handle succeeds as its demonstrations do: the stop reached and the lever let back (2 deg).
      if (!button && !rows.empty()) r.success = r.success && rows.back().scene.lever_angle < kLetBack;
      r.trace = out + "/traces/" + cond.name + "_" + v.name + ".csv";
      if (!ex::write_trace_csv(r.trace, rows, error)) {
        std::fprintf(stderr, "incontact experiment: %s\n", error.c_str());
        return 1;
      }
      if (fri) {
        ex::FriSettings fs_settings;
        fs_settings.cli = cli;
        fs_settings.scene = name;
        fs_settings.z_offset = cond.z_offset;
        fs_settings.period_ms = static_cast<int>(fri_period_ms);
        fs_settings.robot_log = out + "/traces/" + cond.name + "_" + v.name + "_fri_robot.log";
        std::vector<ex::TraceRow> fri_rows;
        r.fri_run = true;
        r.fri_completed = ex::run_fri_loop(*skill, settings, fs_settings, fri_rows, r.fri, r.fri_error);
        r.fri_errors = ex::reproduction_errors(fri_rows, demos);
        r.fri_success = button ? r.fri.clicks > 0 : r.fri.reached_stop;
        if (!ex::write_trace_csv(out + "/traces/" + cond.name + "_" + v.name + "_fri.csv", fri_rows, error)) {
          std::fprintf(stderr, "incontact experiment: %s\n", error.c_str());
          return 1;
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
      if (!quiet && fri) {  // after the lockstep line
        const char* outcome = button ? (r.fri_success ? "pressed" : "not pressed")
                                     : (r.fri_success ? "reached the stop" : "no stop");
        std::printf("[experiment %2d/%d] condition %-6s variant %-9s  FRI path: position %.4f m  orientation %.3f deg  "
                    "force %.3f N  %s (%s)%s\n",
                    done, total, cond.name, v.name, r.fri_errors.position, r.fri_errors.orientation, r.fri_errors.force,
                    outcome, r.fri_success == r.success ? "as in lockstep" : "NOT as in lockstep",
                    r.fri_completed ? "" : (" (stopped: " + r.fri_error + ")").c_str());
        std::fflush(stdout);
      }
      results.push_back(r);
    }
  }
  write_table_csv(out + "/table.csv", results);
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
  write_report(out + "/REPORT.md", button, states, static_cast<int>(files.size()), ticks, period, results, plots,
               static_cast<int>(fri_period_ms), training);
  std::printf("\n%-7s %-9s %12s %12s %10s  %s\n", "cond", "variant", "position m", "orient deg", "force N",
              button ? "pressed (paper)" : "stop (paper)");
  for (const Result& r : results) {
    std::printf("%-7s %-9s %12.4f %12.3f %10.3f  %s (%s)\n", r.condition->name, r.variant->name, r.errors.position,
                r.errors.orientation, r.errors.force, yes_no(r.success), r.condition->paper_outcome);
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
    "  --period-ms T   friOpen period of the FRI path, 1..100 ms (default 10)\n"
    "  --conditioning-radius R  bounded variants: offsets bounded to R standard deviations (default 3)\n"
    "  --covariance-prior NU, --covariance-prior-relative R  passed to `incontact train` (the\n"
    "                  states' breadth; docs/experiments.md, \"The covariance prior\")\n"
    "  --floors F, --duration-spread C  passed to `incontact train` (docs/training.md, \"Floors\")\n"
    "  --variants LIST comma-separated variants (default: default,paper,commanded,occupancy,joint,\n"
    "                  bounded); the ablation's: no-touch-evidence, no-tempering, no-measured-contact,\n"
    "                  no-clock, no-hold, no-mask, no-damping, measured-x, segment-end, unbounded\n"
    "  --sensor-seed S seed of the F/T sensor's noise and drift in the runs (default 1000)\n"
    INCONTACT_SCENE_OPTIONS_HELP
    "Variant default is the library's defaults; paper the paper's form (segment-end belief,\n"
    "separate conditioning, x* from the measured x); commanded, occupancy, joint and bounded\n"
    "the steps between. Commands pass the board's limits (port/limits.hpp). See docs/experiments.md.\n",
    run};

namespace {
const Command& self() { return incontact_cmd_experiment; }
}  // namespace
