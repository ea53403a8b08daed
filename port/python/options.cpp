// The options of the Python module's functions: keywords read through the host runtime's
// option tables (incontact/host/options.hpp, train.hpp), as the command line reads them.
#include "options.hpp"

#include <pybind11/numpy.h>

namespace incontact::python {

std::optional<std::vector<std::string>> option_values(const py::handle& value, const std::string& shown) {
  if (py::isinstance<py::bool_>(value)) {
    if (!value.cast<bool>()) return std::nullopt;
    return std::vector<std::string>{};
  }
  if (py::isinstance<py::str>(value)) return std::vector<std::string>{value.cast<std::string>()};
  const auto number = [&shown](const py::handle& v) {
    if (!py::isinstance<py::float_>(v) && !py::isinstance<py::int_>(v) &&
        !py::hasattr(v, "__float__")) {
      throw py::type_error(shown + ": expected a number or a string, not " +
                           std::string(py::str(v.get_type().attr("__name__"))));
    }
    return std::string(py::repr(py::isinstance<py::int_>(v) ? py::object(py::reinterpret_borrow<py::object>(v))
                                                            : py::object(py::float_(py::reinterpret_borrow<py::object>(v)))));
  };
  std::vector<std::string> out;
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) || py::isinstance<py::array>(value)) {
    for (const auto& v : py::iter(value)) out.push_back(number(v));
  } else {
    out.push_back(number(value));
  }
  return out;
}

std::string option_name(const std::string& keyword, const std::vector<host::OptionInfo>& table) {
  std::string name = keyword;
  for (char& c : name) c = c == '_' ? '-' : c;
  for (const auto& o : table) {
    if (name == o.name) return name;
  }
  return "";
}

std::string keyword_of(const char* name) {
  std::string k = name;
  for (char& c : k) c = c == '-' ? '_' : c;
  return k;
}

std::string known_options(const std::vector<host::OptionInfo>& table) {
  std::string s;
  for (const auto& o : table) s += (s.empty() ? "" : ", ") + keyword_of(o.name);
  return s;
}

py::dict options_help(const std::vector<host::OptionInfo>& table) {
  py::dict d;
  for (const auto& o : table) d[py::str(keyword_of(o.name))] = host::option_summary(o);
  return d;
}

bool set_skill_keyword(SkillOptions& options, const std::string& keyword, const py::handle& value) {
  const std::string name = option_name(keyword, host::skill_options());
  if (name.empty()) return false;
  const auto values = option_values(value, keyword);
  if (!values) return true;
  if (values->size() != 1) throw py::value_error(keyword + " takes one value");
  std::string error;
  if (!host::set_skill_option(options, name, values->front(), keyword, error)) throw py::value_error(error);
  return true;
}

SkillOptions skill_options_of(const py::kwargs& kwargs) {
  SkillOptions options;
  for (const auto& item : kwargs) {
    const std::string keyword = py::str(item.first);
    if (!set_skill_keyword(options, keyword, item.second)) {
      throw py::type_error("unknown skill option '" + keyword + "' (" + known_options(host::skill_options()) + ")");
    }
  }
  return options;
}

void set_train_keyword(host::TrainRequest& rq, const std::string& name, const std::vector<std::string>& values,
                       const std::string& shown) {
  std::string error;
  if (!host::set_train_option(rq, name, values, shown, error)) throw py::value_error(error);
}

void set_states(host::TrainRequest& rq, const py::object& states) {
  if (py::isinstance<py::str>(states)) {
    set_train_keyword(rq, "states", {states.cast<std::string>()}, "states");
  } else if (py::isinstance<py::int_>(states) && !py::isinstance<py::bool_>(states)) {
    set_train_keyword(rq, "states", {std::string(py::str(states))}, "states");
  } else {
    throw py::type_error("states: expected an int 1.." + std::to_string(host::kTrainMaxStates) + " or \"auto\"");
  }
}

}  // namespace incontact::python
