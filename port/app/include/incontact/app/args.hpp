// Command-line parsing shared by every subcommand: `--key value` and `--flag` options,
// a usage message and exit code 2 on bad arguments.
#pragma once

#include <string>
#include <vector>

#include "incontact/host/options.hpp"
#include "incontact/skill_controller.hpp"

namespace incontact::app {

struct Command {
  const char* name;
  const char* summary;
  const char* usage;  // the full --help text, options one per line; with `help`, its synopsis
  int (*run)(int argc, char** argv);  // argv[0] is the subcommand name
  // The rest of the --help text, made from option tables (help_text); null: usage says it all.
  std::string (*help)() = nullptr;
};

// One option table's part of a --help text: TITLE, then each row (host::options_usage).
struct HelpSection {
  const char* title;
  const std::vector<host::OptionInfo>* table;
};
std::string help_text(const std::vector<HelpSection>& sections);
inline constexpr const char* kSkillOptionsTitle = "skill options (docs/method.md, \"Skill options\"):";
// The whole --help text of a command: usage, then help() when given.
std::string usage_of(const Command& cmd);

inline constexpr int kExitUsage = 2;

struct OptionSpec {
  const char* name;     // without the leading "--"
  bool takes_value;
  bool repeatable = false;  // a value option may also take several values: --demos a b c
};

// Parsed options. get() returns the value of a value option or the fallback.
class Args {
 public:
  // Parses argv[1..]; on error prints "incontact NAME: MESSAGE" and the usage to stderr and
  // returns false. --help prints the usage to stdout and sets help().
  bool parse(const Command& cmd, int argc, char** argv, const std::vector<OptionSpec>& specs);
  bool help() const { return help_; }
  bool has(const std::string& name) const;
  std::string get(const std::string& name, const std::string& fallback = "") const;
  std::vector<std::string> values(const std::string& name) const;
  // Numeric getters: on a malformed number print a usage error and return false.
  bool get_double(const Command& cmd, const std::string& name, double fallback, double& out) const;
  bool get_int(const Command& cmd, const std::string& name, long fallback, long& out) const;
  // The same, the fallback the row of `table` named `name` (its default, the one --help shows).
  bool get_double(const Command& cmd, const std::vector<host::OptionInfo>& table, const std::string& name,
                  double& out) const;
  bool get_int(const Command& cmd, const std::vector<host::OptionInfo>& table, const std::string& name,
               long& out) const;
  std::string get(const std::vector<host::OptionInfo>& table, const std::string& name) const;
  bool require(const Command& cmd, const std::string& name) const;

 private:
  std::vector<std::pair<std::string, std::vector<std::string>>> options_;
  bool help_ = false;
};

int usage_error(const Command& cmd, const std::string& message);

// The rows of an option table as parser specs, appended to `specs`.
void add_option_specs(std::vector<OptionSpec>& specs, const std::vector<host::OptionInfo>& table);
// The skill options (incontact/host/options.hpp) on a command line: their specs appended to
// `specs`, their values read into `options` (false after a usage error on a bad value).
void add_skill_option_specs(std::vector<OptionSpec>& specs);
bool read_skill_options(const Command& cmd, const Args& args, SkillOptions& options);

}  // namespace incontact::app
