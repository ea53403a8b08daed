// The options of a skill and of training by their command-line names (without "--"): one
// table for `incontact replay`, `controller`, `train` and the Python module. Each setter reads
// text values (a front end turns its own types into text) and names the option as the caller
// spells it (`shown`: "--belief" on the command line, "belief" in Python) in its message.
#pragma once

#include <string>
#include <vector>

#include "incontact/skill_controller.hpp"

namespace incontact::host {

struct OptionInfo {
  const char* name;
  bool takes_value;
  bool repeatable;  // several values: --kmin 100 10
  const char* help;
};

// belief, conditioning, initial-segment, stiffness-law, integrate, conditioning-radius.
const std::vector<OptionInfo>& skill_options();
// False with "SHOWN takes ends or occupancy" and the like for an unknown name or a bad value.
bool set_skill_option(SkillOptions& options, const std::string& name, const std::string& value,
                      const std::string& shown, std::string& error);

// A number as the command line reads it: the whole text, finite. False with "SHOWN: 'V' is not
// a number".
bool parse_number(const std::string& text, const std::string& shown, double& out, std::string& error);
bool parse_integer(const std::string& text, const std::string& shown, long& out, std::string& error);

}  // namespace incontact::host
