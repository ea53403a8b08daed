// `incontact train --demos DIR_OR_FILES --states N|auto --out M.model`: reads demonstration
// CSV files (docs/demo-format.md), trains the HSMM, the contact model and eta
// (docs/training.md) and writes a model file (docs/model-format.md). The work is
// host::train_model (incontact/host/train.hpp); this is its command line.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "incontact/app/args.hpp"
#include "incontact/host/train.hpp"

namespace {

using incontact::app::Args;
using incontact::app::Command;
using incontact::app::usage_error;
namespace host = incontact::host;
namespace learn = incontact::learn;

extern const Command& self();

constexpr int kMaxStates = host::kTrainMaxStates;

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

// The BIC table (--states auto), the chosen model's contact model, then the file.
int finish(const host::TrainRequest& rq, const host::TrainResult& r, const std::string& out) {
  if (!rq.states) {
    std::printf("\nmodel selection (BIC = -2 log L + k log n, n = %ld samples)\n", r.candidates.front().summary.samples);
    std::printf("  states  log-likelihood      parameters  BIC\n");
    for (const host::TrainCandidate& c : r.candidates) {
      std::printf("  %6d  %-18.9g  %10d  %.9g%s\n", c.states, c.summary.log_likelihood, c.summary.free_parameters,
                  c.summary.bic, c.states == r.chosen ? "  <- chosen" : "");
    }
  }
  for (std::size_t k = 0; k < r.contact.size(); ++k) {
    const host::ContactAxis& c = r.contact[k];
    std::printf("contact axis %zu: phi %.4g, lambda %.4g 1/N, mu %.4g N, sigma %.4g N%s\n", k, c.phi, c.rate, c.mean,
                c.stddev, c.never_in_contact ? " (never in contact)" : "");
  }
  std::string error;
  if (!host::write_text_file(out, r.model, error)) {
    std::fprintf(stderr, "incontact train: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s (%d states)\n", out.c_str(), r.chosen);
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
                   {"floors", true},
                   {"duration-spread", true},
                   {"quiet", false}})) {
    return incontact::app::kExitUsage;
  }
  if (args.help()) return 0;
  if (!args.require(self(), "demos") || !args.require(self(), "states") || !args.require(self(), "out")) {
    return incontact::app::kExitUsage;
  }
  host::TrainRequest s;
  std::string error;
  if (!host::collect_demo_files(args.values("demos"), s.demos, error)) {
    std::fprintf(stderr, "incontact train: %s\n", error.c_str());
    return 1;
  }
  if (static_cast<int>(s.demos.size()) > host::kTrainMaxDemos) {
    return usage_error(self(), "more than " + std::to_string(host::kTrainMaxDemos) + " demonstrations");
  }
  const std::string out = args.get("out");
  s.iterations = !args.has("quiet");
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
  if (!args.get_int(self(), "states-min", 2, v)) return incontact::app::kExitUsage;
  s.states_min = static_cast<int>(v);
  if (!args.get_int(self(), "states-max", 10, v)) return incontact::app::kExitUsage;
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
  if (!args.get_int(self(), "max-iterations", s.options.max_iterations, v)) return incontact::app::kExitUsage;
  if (v < 1) return usage_error(self(), "--max-iterations must be at least 1");
  s.options.max_iterations = static_cast<int>(v);
  if (!args.get_double(self(), "tolerance", s.options.tolerance, s.options.tolerance)) {
    return incontact::app::kExitUsage;
  }
  if (!args.get_double(self(), "gamma", s.options.gamma, s.options.gamma)) return incontact::app::kExitUsage;
  if (!(s.options.gamma > 0 && s.options.gamma <= 2)) return usage_error(self(), "--gamma must be in (0, 2]");
  if (!args.get_double(self(), "covariance-prior", s.options.covariance_prior_weight,
                       s.options.covariance_prior_weight) ||
      !args.get_double(self(), "covariance-prior-relative", s.options.covariance_prior_relative,
                       s.options.covariance_prior_relative)) {
    return incontact::app::kExitUsage;
  }
  if (!(s.options.covariance_prior_weight > 0) || !(s.options.covariance_prior_relative >= 0)) {
    return usage_error(self(), "the covariance prior weight must be > 0 and its relative scale >= 0");
  }
  if (args.has("floors")) {
    auto& f = s.options.floor;
    if (args.get("floors") == "none") {
      f = incontact::learn::CovarianceFloor::none();
    } else if (std::sscanf(args.get("floors").c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &f.position, &f.velocity,
                           &f.orientation, &f.orientation_rate, &f.force, &f.torque) < 5 ||
               !(f.position >= 0 && f.velocity >= 0 && f.orientation >= 0 && f.orientation_rate >= 0 &&
                 f.force >= 0 && f.torque >= 0)) {
      return usage_error(self(), "--floors must be none or P,V,Q,R,F[,T] (>= 0; m, m/s, 1, 1/s, N, Nm), got '" +
                                     args.get("floors") + "'");
    }
  }
  if (!args.get_double(self(), "duration-spread", s.options.duration_limits.relative_sd_max,
                       s.options.duration_limits.relative_sd_max)) {
    return incontact::app::kExitUsage;
  }
  if (!(s.options.duration_limits.relative_sd_max > 0)) return usage_error(self(), "--duration-spread must be > 0");
  s.options.left_to_right = !args.has("fully-connected");
  if (!six_values(args, "kmin", s.ranges.stiffness_min) || !six_values(args, "kmax", s.ranges.stiffness_max) ||
      !six_values(args, "damping", s.ranges.damping)) {
    return incontact::app::kExitUsage;
  }
  for (int a = 0; a < 6; ++a) {
    if (!(s.ranges.stiffness_min(a) >= 0 && s.ranges.stiffness_min(a) <= s.ranges.stiffness_max(a))) {
      return usage_error(self(), "need 0 <= --kmin <= --kmax on every axis");
    }
    if (!(s.ranges.damping(a) >= 0)) return usage_error(self(), "--damping must be >= 0");
  }
  s.wrench = args.has("wrench");
  s.log = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  const host::TrainResult r = host::train_model(s);
  if (!r.ok()) {
    std::fprintf(stderr, "incontact train: %s\n", r.error.c_str());
    return 1;
  }
  return finish(s, r, out);
}

}  // namespace

extern const incontact::app::Command incontact_cmd_train = {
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
    "  --floors P,V,Q,R,F[,T]   covariance floors (standard deviations): position m, velocity m/s,\n"
    "                           quaternion, its rate 1/s, force N, torque Nm (default\n"
    "                           0.003,0.01,0.005,0.02,0.5,0.02; none: off; docs/training.md, \"Floors\")\n"
    "  --duration-spread C      duration standard deviation <= C x its mean (default 0.2; 1e300: off)\n"
    "  --quiet                  no per-iteration progress\n",
    run};

namespace {
const Command& self() { return incontact_cmd_train; }
}  // namespace
