// `incontact campaign`: per seed, teach a demonstration set, train and run every condition and
// variant (`incontact teach` and `incontact experiment` as independent processes, J at a time);
// then campaign.csv, CAMPAIGN.md and plots (docs/experiments.md, "Campaigns").
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "incontact/app/command_file.hpp"
#include "incontact/experiment/campaign.hpp"
#include "incontact/host/process.hpp"
#include "scene_options.hpp"

extern const incontact::app::Command incontact_cmd_campaign;

namespace {

const Command& self() { return incontact_cmd_campaign; }

namespace ex = incontact::experiment;
namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += " " + quoted(w);
  return s;
}

// The options passed through to teach and to experiment.
const char* const kTeachOptions[] = {"count",        "noise",     "variability", "push-force",
                                     "retries",      "tempo-spread", "ft-offset", "ft-drift",
                                     "ft-drift-time", "force-spread"};
const char* const kExperimentOptions[] = {"variants",         "conditioning-radius",       "covariance-prior",
                                          "covariance-prior-relative", "floors", "duration-spread", "tare", "period-ms",
                                          "remote", "faults", "conditions"};

bool parse_seeds(const std::string& text, long& first, long& last) {
  const std::size_t dots = text.find("..");
  char* end = nullptr;
  first = std::strtol(text.c_str(), &end, 10);
  if (dots == std::string::npos) {
    last = first;
    return *end == '\0' && first >= 0;
  }
  if (end != text.c_str() + dots) return false;
  last = std::strtol(text.c_str() + dots + 2, &end, 10);
  return *end == '\0' && first >= 0 && last >= first && last - first < 100000;
}

// The shell line of one run: teach, then experiment, each with its log.
std::string job_line(const std::string& exe, const std::string& scene, long seed, const std::string& out,
                     const Args& args) {
  const std::string run = ex::campaign_run_dir(out, seed);
  std::vector<std::string> teach = {"teach", "--scene", scene, "--seed", std::to_string(seed), "--out", run + "/demos"};
  if (!args.has("count")) teach.insert(teach.end(), {"--count", scene == "button" ? "4" : "10"});
  for (const char* o : kTeachOptions) {
    if (args.has(o)) teach.insert(teach.end(), {std::string("--") + o, args.get(o)});
  }
  std::vector<std::string> experiment = {"experiment", scene, "--demos", run + "/demos", "--out", run + "/exp",
                                         "--no-plots", "--quiet", "--sensor-seed", std::to_string(1000 + seed)};
  for (const char* o : kExperimentOptions) {
    if (args.has(o)) experiment.insert(experiment.end(), {std::string("--") + o, args.get(o)});
  }
  if (args.has("fri")) experiment.push_back("--fri");
  const std::vector<std::string> scene_words = incontact::sim_cli::scene_option_words(args);
  experiment.insert(experiment.end(), scene_words.begin(), scene_words.end());
  return "mkdir -p " + quoted(run) + " && " + quoted(exe) + joined(teach) + " > " + quoted(run + "/teach.log") +
         " 2>&1 && " + quoted(exe) + joined(experiment) + " > " + quoted(run + "/experiment.log") + " 2>&1";
}

// A finished run's outcome in the variant `default`, for the progress line.
std::string run_outcome(const std::string& run) {
  std::ifstream f(run + "/exp/table.csv");
  std::string line, text;
  std::getline(f, line);
  while (std::getline(f, line)) {
    const std::size_t a = line.find(','), b = line.find(',', a + 1);
    if (a == std::string::npos || b == std::string::npos || line.substr(a + 1, b - a - 1) != "default") continue;
    std::size_t at = b;
    for (int i = 0; i < 3; ++i) at = line.find(',', at + 1);
    text += " " + line.substr(0, a) + (line.compare(at + 1, 1, "1") == 0 ? ":yes" : ":no");
  }
  return text.empty() ? " (no default variant)" : " default" + text;
}

int collect(const std::string& scene, const std::string& out, const std::string& command, const std::string& plots) {
  ex::CampaignData data;
  std::string error;
  if (!ex::collect_campaign(out, data, error) || !ex::write_campaign_csv(out + "/campaign.csv", data.rows, error) ||
      (!data.faults.empty() && !ex::write_faults_campaign_csv(out + "/faults.csv", data.faults, error)) ||
      !ex::write_campaign_report(out + "/CAMPAIGN.md", scene, command, data, error)) {
    std::fprintf(stderr, "incontact campaign: %s\n", error.c_str());
    return 1;
  }
  if (!plots.empty() && fs::exists(plots)) {
    const std::string cmd = "/usr/bin/python3 " + quoted(plots) + " " + quoted(out + "/campaign.csv") + " " + quoted(out);
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "incontact campaign: plotting failed (%s)\n", cmd.c_str());
  }
  bool met = true;
  std::printf("[campaign] %s: %s/CAMPAIGN.md\n", scene.c_str(), out.c_str());
  for (const ex::TargetCheck& t : ex::campaign_targets(scene, data)) {
    std::printf("  %-4s %s: %s\n", t.met ? "met" : "NOT", t.what.c_str(), t.measured.c_str());
    met = met && t.met;
  }
  return met ? 0 : 3;
}

int run(int argc, char** argv) {
  std::string scene;
  if (argc >= 2 && std::string(argv[1]).rfind("--", 0) != 0) {
    scene = argv[1];
    --argc;
    ++argv;
  }
  std::vector<incontact::app::OptionSpec> specs = {{"seeds", true},     {"jobs", true},    {"out", true},
                                                   {"emit-jobs", true}, {"collect", true}, {"plots", true},
                                                   {"no-plots", false}, {"fri", false}};
  for (const char* o : kTeachOptions) specs.push_back({o, true});
  for (const char* o : kExperimentOptions) specs.push_back({o, true});
  incontact::sim_cli::add_scene_option_specs(specs);
  Args args;
  if (!args.parse(self(), argc, argv, specs)) return incontact::app::kExitUsage;
  if (args.help()) return 0;
  if (scene != "button" && scene != "handle") return usage_error(self(), "name the scene: button or handle");
  incontact::sim::SceneChanges changes;  // checked here, applied by the experiment
  if (!incontact::sim_cli::parse_scene_options(self(), args, changes)) return incontact::app::kExitUsage;
  const std::string plots = args.has("no-plots") ? std::string() : args.get("plots", "toolchain/report/campaign_plots.py");
  std::string command = "incontact campaign " + scene;
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  if (args.has("collect")) return collect(scene, args.get("collect"), command, plots);

  long first = 0, last = 0, jobs = 2;
  if (!args.require(self(), "seeds")) return incontact::app::kExitUsage;
  if (!parse_seeds(args.get("seeds"), first, last)) return usage_error(self(), "--seeds must be A..B (0 <= A <= B) or S");
  if (!args.get_int(self(), "jobs", 2, jobs)) return incontact::app::kExitUsage;
  if (jobs < 1 || jobs > 256) return usage_error(self(), "--jobs must be 1..256");
  const std::string out = args.get("out", "out/campaign-" + scene);
  const std::string exe = incontact::host::self_executable();
  if (exe.empty()) {
    std::fprintf(stderr, "incontact campaign: cannot find this executable (/proc/self/exe)\n");
    return 1;
  }
  std::vector<std::string> lines;
  for (long s = first; s <= last; ++s) lines.push_back(job_line(exe, scene, s, out, args));
  if (args.has("emit-jobs")) {
    std::ofstream f(args.get("emit-jobs"));
    for (const std::string& l : lines) f << l << "\n";
    if (!f) {
      std::fprintf(stderr, "incontact campaign: cannot write %s\n", args.get("emit-jobs").c_str());
      return 1;
    }
    std::printf("[campaign] %zu runs in %s; afterwards: incontact campaign %s --collect %s\n", lines.size(),
                args.get("emit-jobs").c_str(), scene.c_str(), out.c_str());
    return 0;
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "incontact campaign: cannot create %s: %s\n", out.c_str(), ec.message().c_str());
    return 1;
  }
  struct Running {
    incontact::host::Process process;
    long seed;
    std::chrono::steady_clock::time_point start;
  };
  std::vector<Running> running;
  std::size_t next = 0, done = 0;
  int failed = 0;
  while (done < lines.size()) {
    while (next < lines.size() && static_cast<long>(running.size()) < jobs) {
      const long seed = first + static_cast<long>(next);
      Running r{incontact::host::spawn({"/bin/sh", "-c", lines[next]}, out + "/s" + std::to_string(seed) + ".log"),
                seed, std::chrono::steady_clock::now()};
      if (r.process.pid < 0) {
        std::fprintf(stderr, "incontact campaign: cannot start the run of seed %ld\n", seed);
        return 1;
      }
      running.push_back(r);
      ++next;
    }
    bool any = false;
    for (std::size_t i = 0; i < running.size(); ++i) {
      int code = 0;
      if (!incontact::host::try_wait(running[i].process, code)) continue;
      ++done;
      any = true;
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - running[i].start).count();
      const std::string run_dir = ex::campaign_run_dir(out, running[i].seed);
      if (code != 0) ++failed;
      std::printf("[campaign %zu/%zu] seed %ld %s in %.0f s:%s\n", done, lines.size(), running[i].seed,
                  code == 0 ? "done" : "FAILED (see its logs)", seconds,
                  code == 0 ? run_outcome(run_dir).c_str() : (" " + run_dir).c_str());
      std::fflush(stdout);
      running.erase(running.begin() + static_cast<long>(i));
      --i;
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (failed) std::fprintf(stderr, "incontact campaign: %d of %zu runs failed\n", failed, lines.size());
  return collect(scene, out, command, plots);
}

}  // namespace

extern const incontact::app::Command incontact_cmd_campaign = {
    "campaign", "many demonstration sets: teach, train and run every condition and variant per seed",
    "usage: incontact campaign button|handle --seeds A..B [options]\n"
    "  --seeds A..B      one demonstration set per seed (teach --seed S), each run independently\n"
    "  --jobs J          runs at a time, each its own processes (default 2)\n"
    "  --out DIR         DIR/s<seed>/{demos,exp,*.log}, campaign.csv, CAMPAIGN.md, PNG plots\n"
    "                    (default out/campaign-button|handle)\n"
    "  --emit-jobs FILE  write one shell line per run instead of running them (GNU parallel,\n"
    "                    a Slurm array); then --collect DIR\n"
    "  --collect DIR     aggregate the finished runs under DIR: campaign.csv, CAMPAIGN.md, plots\n"
    "  --plots PATH      plotting script (default toolchain/report/campaign_plots.py); --no-plots\n"
    "  teach options:      --count D (default 4 button, 10 handle), --noise, --variability, --push-force,\n"
    "                      --retries, --tempo-spread, --ft-offset, --ft-drift, --ft-drift-time,\n"
    "                      --force-spread\n"
    "  experiment options: --variants, --conditioning-radius, --covariance-prior,\n"
    "                      --covariance-prior-relative, --floors, --duration-spread, --tare, --fri, --period-ms,\n"
    "                      --remote, --conditions, --faults LIST (the fault campaign: one FRI run per\n"
    "                      profile and seed; CAMPAIGN.md then checks every run done or held safely)\n"
    "The scene options change the reproduction's scene, not the demonstrations'. Exit code 3\n"
    "when a target of CAMPAIGN.md is not met.\n",
    run, incontact::sim_cli::scene_options_help};
