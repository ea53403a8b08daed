// Keyword options of the Python module (docs/python.md, "Options"): the command line's options
// with '_' for '-', read by the host runtime's tables; errors are TypeError and ValueError.
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "incontact/host/options.hpp"
#include "incontact/host/train.hpp"

namespace incontact::python {

namespace py = pybind11;

// A Python option value as the command line's text values: a string, a number (repr, which
// reads back exactly), a sequence of numbers; True is a flag, False leaves the option unset.
std::optional<std::vector<std::string>> option_values(const py::handle& value, const std::string& shown);
// The table's name of a keyword argument: stiffness_law -> stiffness-law; empty if unknown.
std::string option_name(const std::string& keyword, const std::vector<host::OptionInfo>& table);
// The keyword of a table's option: stiffness-law -> stiffness_law.
std::string keyword_of(const char* name);
std::string known_options(const std::vector<host::OptionInfo>& table);
// The table as Python sees it: keyword -> help text.
py::dict options_help(const std::vector<host::OptionInfo>& table);
// One skill option from its keyword; false if the keyword is not a skill option.
bool set_skill_keyword(SkillOptions& options, const std::string& keyword, const py::handle& value);
SkillOptions skill_options_of(const py::kwargs& kwargs);
// One training option from its text values; ValueError with the driver's message.
void set_train_keyword(host::TrainRequest& rq, const std::string& name, const std::vector<std::string>& values,
                       const std::string& shown);
// The states argument: an int 1..20 or "auto".
void set_states(host::TrainRequest& rq, const py::object& states);

}  // namespace incontact::python
