// The options of a skill and of training by their command-line names (without "--"): one
// table for `incontact replay`, `controller`, `train`, the Python module and the docs' option
// lists. Each row holds the name, the values taken and the one-line meaning; a skill option's
// default is read from SkillOptions{} (skill_option_text), never written twice. Each setter
// reads text values (a front end turns its own types into text) and names the option as the
// caller spells it (`shown`: "--belief" on the command line, "belief" in Python) in its message.
#pragma once

#include <string>
#include <vector>

#include "incontact/skill_controller.hpp"

namespace incontact::host {

struct OptionInfo {
  const char* name;
  bool takes_value;
  bool repeatable;       // several values: --kmin 100 10
  const char* help;      // one line: what it means
  std::string range;     // the values taken: "ends|occupancy", "R in (0, 1]"; empty for a flag
  std::string fallback;  // the default as the option's text ("3", "on"); empty: none, or required
};

// "  --NAME RANGE  (default D)\n      MEANING\n" for each row: the options' part of a --help.
std::string options_usage(const std::vector<OptionInfo>& table);
// The docs' table: | option | values | default | meaning |.
std::string options_markdown(const std::vector<OptionInfo>& table);
// "MEANING (RANGE; default D)": one row as the Python module's option dicts show it.
std::string option_summary(const OptionInfo& row);

// paper, belief, conditioning, initial-segment, stiffness-law, integrate, ... (one row each),
// their defaults those of SkillOptions{}.
const std::vector<OptionInfo>& skill_options();
// False with "SHOWN takes ends or occupancy" and the like for an unknown name or a bad value.
bool set_skill_option(SkillOptions& options, const std::string& name, const std::string& value,
                      const std::string& shown, std::string& error);
// The option's value in `options` as set_skill_option reads it ("occupancy", "3", "on"); empty
// for `paper` (a preset, no value).
std::string skill_option_text(const SkillOptions& options, const std::string& name);

// A number as the command line reads it: the whole text, finite. False with "SHOWN: 'V' is not
// a number".
bool parse_number(const std::string& text, const std::string& shown, double& out, std::string& error);
bool parse_integer(const std::string& text, const std::string& shown, long& out, std::string& error);
// The shortest decimal text that reads back as `x` (0.02, 1e-06, 2000).
std::string number_text(double x);

}  // namespace incontact::host
