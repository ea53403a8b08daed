// `incontact train --demos DIR_OR_FILES --states N|auto --out M.model`: reads demonstration
// CSV files (docs/demo-format.md), trains the HSMM, the contact model and eta
// (docs/training.md) and writes a model file (docs/model-format.md). The work is
// host::train_model (incontact/host/train.hpp); this is its command line.
#include <cstdio>
#include <string>
#include <vector>

#include "incontact/app/command_file.hpp"
#include "incontact/host/train.hpp"

extern const incontact::app::Command incontact_cmd_train;

namespace {

const Command& self() { return incontact_cmd_train; }

namespace host = incontact::host;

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
  incontact::app::add_option_specs(specs, host::train_options());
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
    "  --demos PATH...\n      CSV files and/or directories of *.csv (docs/demo-format.md)\n"
    "  --out FILE\n      model file to write (docs/model-format.md)\n",
    run, [] { return incontact::app::help_text({{"training options (docs/training.md):", &host::train_options()}}); }};
