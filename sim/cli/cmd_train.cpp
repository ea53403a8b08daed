// `incontact train --demos DIR_OR_FILES --states N|auto --out M.model`: reads demonstration
// CSV files (docs/demo-format.md), trains the HSMM, the contact model and eta
// (docs/training.md) and writes a model file (docs/model-format.md).
//
// Compile-time capacities of this command (the library takes any):
//   states 1..20 (one Model instantiation per N), force 3 (paper) or 6 (--wrench),
//   up to 32 demonstrations of up to 6000 samples (60 s at 100 Hz) each,
//   durations t_max <= 12000 steps (eq. 3 with gamma <= 2 always fits).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "args.hpp"
#include "train_model_file.hpp"
#include "incontact/learn/demo_csv.hpp"
#include "incontact/learn/hsmm_train.hpp"
#include "incontact/model_file.hpp"
#include "incontact/prepared_model.hpp"

namespace {

using incontact::cli::Args;
using incontact::cli::Command;
using incontact::cli::usage_error;
namespace learn = incontact::learn;

extern const Command& self();

using incontact::cli::kTrainMaxStates;
constexpr int kMaxStates = kTrainMaxStates;
constexpr int kMaxDemos = 32;
constexpr int kMaxSamples = 6000;
constexpr int kMaxDuration = incontact::cli::kTrainMaxDuration;

bool read_file(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return true;
}

// Files named on the command line, and every *.csv of a named directory (sorted by name so
// the training order, hence the model, does not depend on the file system).
bool collect_files(const std::vector<std::string>& args, std::vector<std::string>& files) {
  namespace fs = std::filesystem;
  for (const auto& a : args) {
    std::error_code ec;
    if (fs::is_directory(a, ec)) {
      std::vector<std::string> found;
      for (const auto& e : fs::directory_iterator(a, ec)) {
        if (e.is_regular_file() && e.path().extension() == ".csv") found.push_back(e.path().string());
      }
      std::sort(found.begin(), found.end());
      if (found.empty()) {
        std::fprintf(stderr, "incontact train: %s: no .csv files\n", a.c_str());
        return false;
      }
      files.insert(files.end(), found.begin(), found.end());
    } else {
      files.push_back(a);
    }
  }
  return true;
}

// --kmin/--kmax/--damping: one value (all six axes), two (linear, angular) or six.
bool six_values(const Args& args, const char* name, incontact::Vec<double, 6>& out) {
  if (!args.has(name)) return true;
  const auto v = args.values(name);
  std::vector<double> x;
  for (const auto& s : v) {
    char* end = nullptr;
    const double d = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(d)) {
      usage_error(self(), std::string("option '--") + name + "': '" + s + "' is not a number");
      return false;
    }
    x.push_back(d);
  }
  if (x.size() == 1) {
    out.setConstant(x[0]);
  } else if (x.size() == 2) {
    out << x[0], x[0], x[0], x[1], x[1], x[1];
  } else if (x.size() == 6) {
    for (int k = 0; k < 6; ++k) out(k) = x[k];
  } else {
    usage_error(self(), std::string("option '--") + name + "' takes 1, 2 (linear angular) or 6 values");
    return false;
  }
  return true;
}

void print_progress(void* context, const learn::IterationReport& r) {
  const bool* quiet = static_cast<const bool*>(context);
  if (*quiet) return;
  std::printf("  iteration %3d  log-likelihood %.9g  objective %.9g  change %+.3e\n", r.iteration, r.log_likelihood,
              r.objective, r.change);
  std::fflush(stdout);
}

struct Settings {
  std::vector<std::string> files;
  int states = 0;  // 0: auto
  int states_min = 2;
  int states_max = 10;
  learn::TrainOptions options;
  learn::ControllerRanges ranges;
  std::string out;
  bool quiet = false;
};

template <int F>
int train(Settings& s) {
  using Set = learn::DemoSet<F, kMaxDemos, kMaxSamples>;
  using TrainerT = learn::Trainer<F, kMaxStates, kMaxDuration, kMaxSamples, kMaxDemos>;
  using Skill = learn::TrainedSkill<F, kMaxStates>;
  auto set = std::make_unique<Set>();
  std::string text;
  for (const auto& f : s.files) {
    if (!read_file(f, text)) {
      std::fprintf(stderr, "incontact train: %s: cannot read\n", f.c_str());
      return 1;
    }
    learn::DemoDiagnostic diag;
    if (learn::add_demo_csv(*set, f.c_str(), text.data(), text.size(), learn::DemoReadOptions{}, diag) !=
        learn::DemoError::none) {
      std::fprintf(stderr, "incontact train: %s\n", diag.message);
      return 1;
    }
  }
  double period = 0;
  for (int d = 0; d < set->count; ++d) period += set->period[d];
  period /= set->count;
  std::printf("%d demonstrations, %d to %d samples, period %.6g s\n", set->count,
              *std::min_element(set->length.begin(), set->length.begin() + set->count), set->max_length(), period);

  learn::SequenceList<Set::ObsDim, kMaxDemos> seqs;
  learn::sequences_of(*set, seqs);
  auto trainer = std::make_unique<TrainerT>();
  auto skill = std::make_unique<Skill>();
  auto best = std::make_unique<Skill>();
  s.options.progress = &print_progress;
  s.options.progress_context = &s.quiet;
  const int lo = s.states ? s.states : s.states_min;
  const int hi = s.states ? s.states : s.states_max;
  struct Row {
    int n;
    learn::TrainSummary summary;
  };
  std::vector<Row> rows;
  int chosen = 0;
  double best_bic = learn::kInfinity;
  for (int n = lo; n <= hi; ++n) {
    learn::DemoDiagnostic diag;
    if (learn::check_demo_lengths(*set, n, s.options.min_samples_per_state, diag) != learn::DemoError::none) {
      std::fprintf(stderr, "incontact train: %s\n", diag.message);
      return 1;
    }
    s.options.states = n;
    std::printf("training %d states (%s durations)\n", n,
                s.options.durations == learn::DurationMode::em ? "explicit-duration EM" : "counted");
    const learn::TrainSummary r = trainer->train(seqs, s.options, *skill);
    if (!r.ok()) {
      std::fprintf(stderr, "incontact train: %d states: %s%s%s\n", n, learn::to_string(r.error),
                   r.demo >= 0 ? " in " : "", r.demo >= 0 ? set->name[r.demo].data() : "");
      return 1;
    }
    std::printf("  %s after %d iterations: log-likelihood %.9g, BIC %.9g\n", r.converged ? "converged" : "stopped",
                r.iterations, r.log_likelihood, r.bic);
    rows.push_back({n, r});
    if (r.bic < best_bic) {
      best_bic = r.bic;
      chosen = n;
      *best = *skill;
    }
  }
  if (!s.states) {
    std::printf("\nmodel selection (BIC = -2 log L + k log n, n = %ld samples)\n", rows.front().summary.samples);
    std::printf("  states  log-likelihood      parameters  BIC\n");
    for (const Row& r : rows) {
      std::printf("  %6d  %-18.9g  %10d  %.9g%s\n", r.n, r.summary.log_likelihood, r.summary.free_parameters,
                  r.summary.bic, r.n == chosen ? "  <- chosen" : "");
    }
  }
  for (int k = 0; k < F; ++k) {
    const auto& c = best->contact[k];
    std::printf("contact axis %d: phi %.4g, lambda %.4g 1/N, mu %.4g N, sigma %.4g N%s\n", k, c.phi, c.rate, c.mean,
                c.stddev, best->contact_fit[k].no_contact ? " (never in contact)" : "");
  }
  if (!incontact::cli::write_trained_model(chosen, *best, period, s.ranges, s.out)) {
    return 1;
  }
  std::printf("wrote %s (%d states)\n", s.out.c_str(), chosen);
  return 0;
}

int run(int argc, char** argv) {
  Args args;
  if (!args.parse(self(), argc, argv,
                  {{"demos", true, true},
                   {"states", true},
                   {"out", true},
                   {"durations", true},
                   {"wrench", false},
                   {"kmin", true, true},
                   {"kmax", true, true},
                   {"damping", true, true},
                   {"states-min", true},
                   {"states-max", true},
                   {"max-iterations", true},
                   {"tolerance", true},
                   {"gamma", true},
                   {"fully-connected", false},
                   {"covariance-prior", true},
                   {"covariance-prior-relative", true},
                   {"quiet", false}})) {
    return incontact::cli::kExitUsage;
  }
  if (args.help()) return 0;
  if (!args.require(self(), "demos") || !args.require(self(), "states") || !args.require(self(), "out")) {
    return incontact::cli::kExitUsage;
  }
  Settings s;
  if (!collect_files(args.values("demos"), s.files)) return 1;
  if (static_cast<int>(s.files.size()) > kMaxDemos) {
    return usage_error(self(), "more than " + std::to_string(kMaxDemos) + " demonstrations");
  }
  s.out = args.get("out");
  s.quiet = args.has("quiet");
  long v = 0;
  const std::string states = args.get("states");
  if (states != "auto") {
    char* end = nullptr;
    v = std::strtol(states.c_str(), &end, 10);
    if (states.empty() || *end != '\0' || v < 1 || v > kMaxStates) {
      return usage_error(self(), "--states takes 1.." + std::to_string(kMaxStates) + " or auto");
    }
    s.states = static_cast<int>(v);
  }
  if (!args.get_int(self(), "states-min", 2, v)) return incontact::cli::kExitUsage;
  s.states_min = static_cast<int>(v);
  if (!args.get_int(self(), "states-max", 10, v)) return incontact::cli::kExitUsage;
  s.states_max = static_cast<int>(v);
  if (s.states_min < 1 || s.states_max > kMaxStates || s.states_min > s.states_max) {
    return usage_error(self(), "need 1 <= --states-min <= --states-max <= " + std::to_string(kMaxStates));
  }
  const std::string durations = args.get("durations", "em");
  if (durations == "em") {
    s.options.durations = learn::DurationMode::em;
  } else if (durations == "counted") {
    s.options.durations = learn::DurationMode::counted;
  } else {
    return usage_error(self(), "--durations takes em or counted");
  }
  if (!args.get_int(self(), "max-iterations", s.options.max_iterations, v)) return incontact::cli::kExitUsage;
  if (v < 1) return usage_error(self(), "--max-iterations must be at least 1");
  s.options.max_iterations = static_cast<int>(v);
  if (!args.get_double(self(), "tolerance", s.options.tolerance, s.options.tolerance)) {
    return incontact::cli::kExitUsage;
  }
  if (!args.get_double(self(), "gamma", s.options.gamma, s.options.gamma)) return incontact::cli::kExitUsage;
  if (!(s.options.gamma > 0 && s.options.gamma <= 2)) return usage_error(self(), "--gamma must be in (0, 2]");
  if (!args.get_double(self(), "covariance-prior", s.options.covariance_prior_weight,
                       s.options.covariance_prior_weight) ||
      !args.get_double(self(), "covariance-prior-relative", s.options.covariance_prior_relative,
                       s.options.covariance_prior_relative)) {
    return incontact::cli::kExitUsage;
  }
  if (!(s.options.covariance_prior_weight > 0) || !(s.options.covariance_prior_relative >= 0)) {
    return usage_error(self(), "the covariance prior weight must be > 0 and its relative scale >= 0");
  }
  s.options.left_to_right = !args.has("fully-connected");
  if (!six_values(args, "kmin", s.ranges.stiffness_min) || !six_values(args, "kmax", s.ranges.stiffness_max) ||
      !six_values(args, "damping", s.ranges.damping)) {
    return incontact::cli::kExitUsage;
  }
  for (int a = 0; a < 6; ++a) {
    if (!(s.ranges.stiffness_min(a) >= 0 && s.ranges.stiffness_min(a) <= s.ranges.stiffness_max(a))) {
      return usage_error(self(), "need 0 <= --kmin <= --kmax on every axis");
    }
    if (!(s.ranges.damping(a) >= 0)) return usage_error(self(), "--damping must be >= 0");
  }
  return args.has("wrench") ? train<6>(s) : train<3>(s);
}

}  // namespace

extern const incontact::cli::Command incontact_cmd_train = {
    "train", "learn a skill model from demonstration CSV files (HSMM EM, contact model, BIC)",
    "usage: incontact train --demos DIR_OR_FILES... --states N|auto --out M.model [options]\n"
    "  --demos PATH...          CSV files and/or directories of *.csv (docs/demo-format.md)\n"
    "  --states N|auto          number of HSMM states, 1..20, or auto: the lowest BIC over\n"
    "                           --states-min..--states-max (default 2..10)\n"
    "  --out FILE               model file to write (docs/model-format.md)\n"
    "  --durations em|counted   explicit-duration EM (default) or pbdlib's HMM EM + counted durations\n"
    "  --wrench                 6-axis wrench demonstrations (columns tx,ty,tz)\n"
    "  --kmin K...              stiffness lower bound: 1 value, 2 (N/m Nm/rad) or 6 (default 0)\n"
    "  --kmax K...              stiffness upper bound (default 2000 200)\n"
    "  --damping D...           normalised damping ratios (default 0.7)\n"
    "  --max-iterations I       EM iteration cap (default 200)\n"
    "  --tolerance R            stop when the relative objective change is below R (default 1e-6)\n"
    "  --gamma G                t_max = G * ceil(T_max / N), eq. 3 (default 2)\n"
    "  --fully-connected        start from uniform pi and A instead of left-to-right\n"
    "  --covariance-prior NU    weight of the covariance prior, in samples (default 1)\n"
    "  --covariance-prior-relative R  its scale, a fraction of each dimension's variance (default 1e-3)\n"
    "  --quiet                  no per-iteration progress\n",
    run};

namespace {
const Command& self() { return incontact_cmd_train; }
}  // namespace
