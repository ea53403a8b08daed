// `incontact evaluate --demos DIR_OR_FILES --states N|auto --out DIR`: leave-one-out over a
// demonstration set with train's and replay's options (host::evaluate, evaluate.hpp); the
// table on stdout, DIR/evaluation.csv, DIR/folds/, DIR/models/ and DIR/evaluation.png.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "incontact/app/args.hpp"
#include "incontact/host/evaluate.hpp"
#include "incontact/host/options.hpp"

namespace {

using incontact::app::Args;
using incontact::app::Command;
using incontact::app::usage_error;
namespace host = incontact::host;
namespace fs = std::filesystem;

extern const Command& self();

bool write_outputs(const host::EvaluateResult& r, const std::string& out, std::string& error) {
  std::error_code ec;
  fs::create_directories(out + "/folds", ec);
  fs::create_directories(out + "/models", ec);
  if (ec) {
    error = "cannot create " + out + ": " + ec.message();
    return false;
  }
  if (!host::write_text_file(out + "/evaluation.csv", host::evaluation_csv(r), error)) return false;
  for (std::size_t k = 0; k < r.folds.size(); ++k) {
    const std::string stem = "fold_" + std::to_string(k + 1);
    if (!host::write_text_file(out + "/folds/" + stem + ".csv", host::fold_trace_csv(r.folds[k]), error) ||
        !host::write_text_file(out + "/models/" + stem + ".model", r.folds[k].model, error)) {
      return false;
    }
  }
  return true;
}

int run(int argc, char** argv) {
  Args args;
  std::vector<incontact::app::OptionSpec> specs = {{"demos", true, true}, {"out", true},      {"contact-force", true},
                                                   {"plots", true},       {"no-plots", false}};
  for (const host::OptionInfo& o : host::train_options()) specs.push_back({o.name, o.takes_value, o.repeatable});
  incontact::app::add_skill_option_specs(specs);
  if (!args.parse(self(), argc, argv, specs)) return incontact::app::kExitUsage;
  if (args.help()) return 0;
  if (!args.require(self(), "demos") || !args.require(self(), "states") || !args.require(self(), "out")) {
    return incontact::app::kExitUsage;
  }
  host::EvaluateRequest rq;
  std::string error;
  for (const host::OptionInfo& o : host::train_options()) {
    if (args.has(o.name) &&
        !host::set_train_option(rq.train, o.name, o.takes_value ? args.values(o.name) : std::vector<std::string>{},
                                std::string("--") + o.name, error)) {
      return usage_error(self(), error);
    }
  }
  if (!host::check_train_request(rq.train, "--", error)) return usage_error(self(), error);
  if (!incontact::app::read_skill_options(self(), args, rq.skill)) return incontact::app::kExitUsage;
  if (args.has("contact-force") &&
      (!host::parse_number(args.get("contact-force"), "--contact-force", rq.contact_force, error) ||
       !(rq.contact_force > 0))) {
    return usage_error(self(), error.empty() ? "--contact-force must be > 0 N" : error);
  }
  std::vector<std::string> files;
  if (!host::collect_demo_files(args.values("demos"), files, error) || !host::read_demo_texts(files, rq.demos, error)) {
    std::fprintf(stderr, "incontact evaluate: %s\n", error.c_str());
    return 1;
  }
  const auto print = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  rq.log = print;
  rq.train.log = [print](const std::string& line) { print("  " + line); };
  const host::EvaluateResult r = host::evaluate(rq);
  if (!r.ok()) {
    std::fprintf(stderr, "incontact evaluate: %s\n", r.error.c_str());
    return 1;
  }
  const std::string out = args.get("out");
  if (!write_outputs(r, out, error)) {
    std::fprintf(stderr, "incontact evaluate: %s\n", error.c_str());
    return 1;
  }
  std::printf("\n%s", host::evaluation_table(r).c_str());
  std::printf("wrote %s/evaluation.csv, %s/folds/, %s/models/\n", out.c_str(), out.c_str(), out.c_str());
  if (args.has("no-plots")) return 0;
  const std::string script = args.get("plots", "toolchain/report/evaluate_plots.py");
  if (!fs::exists(script)) {
    std::fprintf(stderr, "incontact evaluate: %s not found: no plot (--plots PATH, or --no-plots)\n", script.c_str());
    return 1;
  }
  const std::string command = "/usr/bin/python3 '" + script + "' --out '" + out + "'";
  std::fflush(stdout);
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "incontact evaluate: plotting failed (the tables are written)\n");
    return 1;
  }
  return 0;
}

// The usage: this command's options, then train's and the skill's from their tables.
std::string usage() {
  std::string u =
      "usage: incontact evaluate --demos DIR_OR_FILES... --states N|auto --out DIR [options]\n"
      "  Fold k trains on every demonstration but the k-th (as `incontact train`), replays the k-th's\n"
      "  poses and wrench through the skill (as `incontact replay`) and measures it (docs/training.md,\n"
      "  \"Evaluation\"). Prints a table; writes DIR/evaluation.csv (a row a fold, then the mean),\n"
      "  DIR/folds/fold_K.csv (f, f*, the baselines, the belief), DIR/models/fold_K.model and\n"
      "  DIR/evaluation.png.\n"
      "  --demos PATH...          CSV files and/or directories of *.csv (docs/demo-format.md), at least 2\n"
      "  --out DIR                the output folder\n"
      "  --contact-force N        measured contact: |f| above N newtons (default 5)\n"
      "  --plots PATH             plotting script (default toolchain/report/evaluate_plots.py)\n"
      "  --no-plots               no PNG\n"
      "  columns: order = largest drop of the most likely state below the highest reached (0: in order,\n"
      "  left-to-right models); lost = lost-track steps; entry, exit = believed - measured contact (s;\n"
      "  believed: the belief of the states with touch expectation > 1/2 above 1/2); x*, q*, f* RMSE\n"
      "  against the held-out demonstration; baselines' f RMSE: elapsed = the training demonstrations'\n"
      "  mean f at the same time from the start, normal. = at the same fraction of the demonstration,\n"
      "  states = sum_i h_i mu_f,i; peak = max |f*| / the training demonstrations' max |f|; free = max |f*|\n"
      "  where |f| <= the contact force and the contact states' belief <= 1/2 / the training\n"
      "  demonstrations' max |f| where |f| <= the contact force; f* is the feed-forward without the\n"
      "  injected damping\n";
  const auto list = [&u](const char* title, const std::vector<host::OptionInfo>& table) {
    u += title;
    for (const host::OptionInfo& o : table) {
      std::string name = std::string("--") + o.name + (o.takes_value ? " V" : "");
      name.resize(std::max<std::size_t>(name.size() + 1, 30), ' ');
      u += "  " + name + o.help + "\n";
    }
  };
  list("  training options (as incontact train):\n", host::train_options());
  list("  skill options (as incontact replay):\n", host::skill_options());
  return u;
}

const std::string kUsage = usage();

}  // namespace

extern const incontact::app::Command incontact_cmd_evaluate = {
    "evaluate", "leave-one-out over demonstrations: f*, x*, q*, belief and contact timing against baselines",
    kUsage.c_str(), run};

namespace {
const Command& self() { return incontact_cmd_evaluate; }
}  // namespace
