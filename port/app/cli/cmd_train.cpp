// `incontact train --demos DIR_OR_FILES --states N|auto --out M.model`: reads demonstration
// CSV files (docs/demo-format.md), trains the HSMM, the contact model and eta
// (docs/training.md) and writes a model file (docs/model-format.md). The work is
// host::train_model (incontact/host/train.hpp); this is its command line.
#include <cstdio>
#include <string>
#include <vector>

#include "incontact/app/args.hpp"
#include "incontact/host/train.hpp"

namespace {

using incontact::app::Args;
using incontact::app::Command;
using incontact::app::usage_error;
namespace host = incontact::host;

extern const Command& self();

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
    const char* unit = k < 3 ? "N" : "Nm";
    std::printf("contact axis %zu: phi %.4g, lambda %.4g 1/%s, mu %.4g %s, sigma %.4g %s%s\n", k, c.phi, c.rate, unit,
                c.mean, unit, c.stddev, unit, c.never_in_contact ? " (never in contact)" : "");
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
  std::vector<incontact::app::OptionSpec> specs = {{"demos", true, true}, {"out", true}};
  for (const host::OptionInfo& o : host::train_options()) specs.push_back({o.name, o.takes_value, o.repeatable});
  if (!args.parse(self(), argc, argv, specs)) return incontact::app::kExitUsage;
  if (args.help()) {
    std::printf("this build writes models of %s (INCONTACT_SKILL_STATES, INCONTACT_SKILL_FORCE_DIMS)\n",
                host::train_shapes());
    return 0;
  }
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
  for (const host::OptionInfo& o : host::train_options()) {
    if (args.has(o.name) &&
        !host::set_train_option(s, o.name, o.takes_value ? args.values(o.name) : std::vector<std::string>{},
                                std::string("--") + o.name, error)) {
      return usage_error(self(), error);
    }
  }
  if (!host::check_train_request(s, "--", error)) return usage_error(self(), error);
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
    "  --resample TAU           resample every file onto the period TAU s (docs/demo-format.md)\n"
    "  --strict                 refuse the demonstrations when a data-quality check warns\n"
    "  --quiet                  no per-iteration progress\n",
    run};

namespace {
const Command& self() { return incontact_cmd_train; }
}  // namespace
