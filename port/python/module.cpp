// The Python module `incontact` (docs/python.md): the host runtime (port/host) over numpy.
// Models, skills, replay, training and export are the C++ the `incontact` executable runs;
// this file only converts between Python and those calls, and turns their errors into
// exceptions.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "incontact/host/any_skill.hpp"
#include "incontact/host/model_export.hpp"
#include "incontact/host/model_io.hpp"
#include "incontact/host/options.hpp"
#include "incontact/host/train.hpp"

namespace py = pybind11;
namespace host = incontact::host;
using namespace pybind11::literals;  // "key"_a = value

namespace incontact::python {

namespace {

// A model file's text and what it holds: the text is the model (save() writes it unchanged);
// the parameters are read from it by the runtime's loader, once.
struct PyModel {
  std::string name;  // the file it came from, or "<trained>": the start of every message
  std::string text;
  host::ModelParameters parameters;
  std::optional<host::TrainResult> training;  // set by train()
};

std::shared_ptr<PyModel> model_from_text(const std::string& name, const std::string& text) {
  std::string error;
  const auto skill = host::load_skill_text(name, text, SkillOptions{}, error);
  if (!skill) throw py::value_error(error);
  auto m = std::make_shared<PyModel>();
  m->name = name;
  m->text = text;
  skill->parameters(m->parameters);
  return m;
}

// A read-only view of `data` (column-major blocks, as ModelParameters holds them) that keeps
// its model alive.
py::array view(const std::vector<double>& data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
               const py::object& owner) {
  for (auto& s : strides) s *= static_cast<py::ssize_t>(sizeof(double));
  py::array a(py::dtype::of<double>(), std::move(shape), std::move(strides), data.data(), owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}

// A Python option value as the command line's text values: a string, a number (repr, which
// reads back exactly), a sequence of numbers; True is a flag, False leaves the option unset.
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

// The table's name of a keyword argument: stiffness_law -> stiffness-law; empty if unknown.
std::string option_name(const std::string& keyword, const std::vector<host::OptionInfo>& table) {
  std::string name = keyword;
  for (char& c : name) c = c == '_' ? '-' : c;
  for (const auto& o : table) {
    if (name == o.name) return name;
  }
  return "";
}

// The keyword of a table's option: stiffness-law -> stiffness_law.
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

// The table as Python sees it: keyword -> help text.
py::dict options_help(const std::vector<host::OptionInfo>& table) {
  py::dict d;
  for (const auto& o : table) d[py::str(keyword_of(o.name))] = host::option_summary(o);
  return d;
}

SkillOptions skill_options_of(const py::kwargs& kwargs) {
  SkillOptions options;
  std::string error;
  for (const auto& item : kwargs) {
    const std::string keyword = py::str(item.first);
    const std::string name = option_name(keyword, host::skill_options());
    if (name.empty()) {
      throw py::type_error("unknown skill option '" + keyword + "' (" + known_options(host::skill_options()) + ")");
    }
    const auto values = option_values(item.second, keyword);
    if (!values) continue;
    if (values->size() != 1) throw py::value_error(keyword + " takes one value");
    if (!host::set_skill_option(options, name, values->front(), keyword, error)) throw py::value_error(error);
  }
  return options;
}

struct PySkill {
  std::shared_ptr<PyModel> model;
  SkillOptions options;
  std::unique_ptr<host::AnySkill> skill;
  bool reset_done = false;
};

PySkill make_skill(std::shared_ptr<PyModel> model, const py::kwargs& kwargs) {
  PySkill s;
  s.options = skill_options_of(kwargs);
  std::string error;
  s.skill = host::load_skill_text(model->name, model->text, s.options, error);
  if (!s.skill) throw py::value_error(error);
  s.model = std::move(model);
  return s;
}

template <class V>
py::array_t<double> copy_of(const V& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  for (py::ssize_t k = 0; k < a.shape(0); ++k) a.mutable_at(k) = v[static_cast<std::size_t>(k)];
  return a;
}

template <int Rows>
py::array_t<double> copy_of(const Vec<double, Rows>& v) {
  py::array_t<double> a(Rows);
  for (int k = 0; k < Rows; ++k) a.mutable_at(k) = v(k);
  return a;
}

// replay(): every pose through one skill, the outputs as arrays (T rows), the GIL released.
py::dict replay(const std::shared_ptr<PyModel>& model, const py::object& poses_in, const py::kwargs& kwargs) {
  PySkill s = make_skill(model, kwargs);
  std::vector<Vec<double, 6>> wrenches;
  const std::vector<Pose<double>> poses = poses_of(poses_in, s.options.quaternion_norm_tolerance, &wrenches);
  const auto rows = static_cast<py::ssize_t>(poses.size());
  const py::ssize_t n = s.skill->states();
  py::array_t<double> belief({rows, n}), position({rows, py::ssize_t{3}}), orientation({rows, py::ssize_t{4}}),
      wrench({rows, py::ssize_t{6}}), stiffness({rows, py::ssize_t{6}}), damping({rows, py::ssize_t{6}});
  py::array_t<std::uint8_t> status(rows);
  double* const out[] = {belief.mutable_data(), position.mutable_data(), orientation.mutable_data(),
                         wrench.mutable_data(), stiffness.mutable_data(), damping.mutable_data()};
  std::uint8_t* const out_status = status.mutable_data();
  {
    py::gil_scoped_release release;
    host::AnySkillStep step;
    s.skill->reset(poses[0]);  // poses_of checked it: reset succeeds
    for (py::ssize_t r = 0; r < rows; ++r) {
      s.skill->step(poses[static_cast<std::size_t>(r)], wrenches[static_cast<std::size_t>(r)], step);
      const auto& c = step.command;
      std::copy(step.belief.begin(), step.belief.end(), out[0] + r * n);
      std::copy(c.pose.position.data(), c.pose.position.data() + 3, out[1] + r * 3);
      std::copy(c.pose.orientation.data(), c.pose.orientation.data() + 4, out[2] + r * 4);
      std::copy(c.wrench.data(), c.wrench.data() + 6, out[3] + r * 6);
      std::copy(c.stiffness.data(), c.stiffness.data() + 6, out[4] + r * 6);
      std::copy(c.damping.data(), c.damping.data() + 6, out[5] + r * 6);
      out_status[r] = step.status;
    }
  }
  return py::dict("belief"_a = belief, "position"_a = position, "orientation"_a = orientation, "wrench"_a = wrench,
                  "stiffness"_a = stiffness, "damping"_a = damping, "status"_a = status);
}

// train(): the demonstrations as CSV text for the one reader, options through the one table,
// the GIL released while host::train_model runs (the progress callback takes it back).
std::shared_ptr<PyModel> train(const py::sequence& demos, const py::object& states, const py::object& progress,
                               const py::kwargs& kwargs) {
  host::TrainRequest rq;
  std::string error;
  const auto set = [&rq, &error](const std::string& name, const std::vector<std::string>& values,
                                 const std::string& shown) {
    if (!host::set_train_option(rq, name, values, shown, error)) throw py::value_error(error);
  };
  if (py::isinstance<py::str>(states)) {
    set("states", {states.cast<std::string>()}, "states");
  } else if (py::isinstance<py::int_>(states) && !py::isinstance<py::bool_>(states)) {
    set("states", {std::string(py::str(states))}, "states");
  } else {
    throw py::type_error("states: expected an int 1.." + std::to_string(host::kTrainMaxStates) + " or \"auto\"");
  }
  bool wrench_option = false;
  for (const auto& item : kwargs) {
    const std::string keyword = py::str(item.first);
    const std::string name = option_name(keyword, host::train_options());
    if (name.empty() || name == "states") {
      throw py::type_error("unknown training option '" + keyword + "' (" + known_options(host::train_options()) +
                           ", states, progress)");
    }
    const auto values = option_values(item.second, keyword);
    if (!values) continue;
    set(name, *values, keyword);
    wrench_option = wrench_option || name == "wrench";
  }
  if (py::isinstance<py::str>(demos) || py::isinstance<py::dict>(demos) || py::isinstance<py::array>(demos)) {
    throw py::type_error("demos: expected a list of arrays or dicts, one per demonstration");
  }
  bool wrench = false;
  int index = 0;
  for (const auto& d : demos) {
    rq.texts.push_back({"demonstration " + std::to_string(index), demo_csv_text(d, index, wrench)});
    ++index;
  }
  rq.wrench = wrench_option || wrench;
  if (!host::check_train_request(rq, "", error)) throw py::value_error(error);
  std::optional<py::error_already_set> callback_error;
  if (!progress.is_none()) {
    if (!PyCallable_Check(progress.ptr())) throw py::type_error("progress: expected a callable taking a str");
    rq.log = [&progress, &callback_error](const std::string& line) {
      py::gil_scoped_acquire acquire;
      if (callback_error) return;
      try {
        progress(line);
      } catch (py::error_already_set& e) {
        callback_error.emplace(std::move(e));
      }
    };
  }
  host::TrainResult result;
  {
    py::gil_scoped_release release;
    result = host::train_model(std::move(rq));
  }
  if (callback_error) throw std::move(*callback_error);
  if (!result.ok()) throw py::value_error(rows_of_message(result.error));
  auto model = model_from_text("<trained>", result.model);
  model->training = std::move(result);
  model->training->model.clear();  // the text is the model's
  return model;
}

py::dict export_header(const std::shared_ptr<PyModel>& model, const std::string& path, const py::object& name,
                       const std::string& scalar, int capacity) {
  host::ExportRequest rq;
  rq.model_path = model->name;
  rq.model_text = model->text;
  rq.out_path = path;
  rq.name = name.is_none() ? host::export_name_from_path(path) : name.cast<std::string>();
  if (!host::valid_export_name(rq.name)) throw py::value_error("name '" + rq.name + "' is not a C++ identifier");
  if (scalar != "float" && scalar != "double") throw py::value_error("scalar must be \"float\" or \"double\"");
  if (capacity < 0) throw py::value_error("capacity must be positive (0: the model's t_max)");
  rq.single = scalar == "float";
  rq.capacity = capacity;
  host::ExportResult r;
  {
    py::gil_scoped_release release;
    r = host::export_model(rq);
  }
  if (r.status != host::ExportResult::Status::ok) throw py::value_error(r.message);
  return py::dict("scalar"_a = r.scalar, "states"_a = r.states, "t_max"_a = r.t_max, "capacity"_a = r.capacity,
                  "force_dim"_a = r.force_dim);
}

py::object training_report(const PyModel& m) {
  if (!m.training) return py::none();
  const host::TrainResult& r = *m.training;
  py::list candidates, contact;
  for (const auto& c : r.candidates) {
    const learn::TrainSummary& t = c.summary;
    candidates.append(py::dict("states"_a = c.states, "iterations"_a = t.iterations, "converged"_a = t.converged,
                               "log_likelihood"_a = t.log_likelihood, "free_parameters"_a = t.free_parameters,
                               "samples"_a = t.samples, "bic"_a = t.bic));
  }
  for (const auto& c : r.contact) {
    contact.append(py::dict("phi"_a = c.phi, "rate"_a = c.rate, "mean"_a = c.mean, "stddev"_a = c.stddev,
                            "never_in_contact"_a = c.never_in_contact));
  }
  return py::dict("demos"_a = r.demos, "min_samples"_a = r.min_samples, "max_samples"_a = r.max_samples,
                  "period"_a = r.period, "chosen"_a = r.chosen, "candidates"_a = candidates, "contact"_a = contact);
}

}  // namespace

}  // namespace incontact::python

#include "docstrings.inc"

PYBIND11_MODULE(incontact, m) {
  using namespace incontact::python;
  m.doc() = doc::module;

  py::class_<PyModel, std::shared_ptr<PyModel>>(m, "Model", doc::Model)
      .def_static("from_text", &model_from_text, py::arg("name"), py::arg("text"), doc::Model_from_text)
      .def("save",
           [](const PyModel& self, const std::string& path) {
             std::string error;
             if (!host::write_text_file(path, self.text, error)) throw py::value_error(error);
           },
           py::arg("path"), doc::Model_save)
      .def_readonly("name", &PyModel::name, doc::Model_name)
      .def_readonly("text", &PyModel::text, doc::Model_text)
      .def_property_readonly("states", [](const PyModel& s) { return s.parameters.states; }, doc::Model_states)
      .def_property_readonly("force_dim", [](const PyModel& s) { return s.parameters.force_dim; }, doc::Model_force_dim)
      .def_property_readonly("obs_dim", [](const PyModel& s) { return s.parameters.obs_dim; }, doc::Model_obs_dim)
      .def_property_readonly("t_max", [](const PyModel& s) { return s.parameters.t_max; }, doc::Model_t_max)
      .def_property_readonly("period", [](const PyModel& s) { return s.parameters.period; }, doc::Model_period)
#define INCONTACT_VIEW(field, shape, strides, text)                                                    \
  .def_property_readonly(                                                                             \
      #field,                                                                                         \
      [](py::object self) {                                                                           \
        const auto& p = self.cast<const PyModel&>().parameters;                                       \
        const py::ssize_t N = p.states, D = p.obs_dim, F = p.force_dim;                               \
        static_cast<void>(N), static_cast<void>(D), static_cast<void>(F);                             \
        return view(p.field, shape, strides, self);                                                   \
      },                                                                                              \
      text)
      INCONTACT_VIEW(initial, {N}, {1}, doc::Model_initial)
      INCONTACT_VIEW(transition, (std::vector<py::ssize_t>{N, N}), (std::vector<py::ssize_t>{1, N}), doc::Model_transition)
      INCONTACT_VIEW(duration_mean, {N}, {1}, doc::Model_duration_mean)
      INCONTACT_VIEW(duration_variance, {N}, {1}, doc::Model_duration_variance)
      INCONTACT_VIEW(mean, (std::vector<py::ssize_t>{N, D}), (std::vector<py::ssize_t>{D, 1}), doc::Model_mean)
      INCONTACT_VIEW(covariance, (std::vector<py::ssize_t>{N, D, D}), (std::vector<py::ssize_t>{D * D, 1, D}),
                     doc::Model_covariance)
      INCONTACT_VIEW(contact, (std::vector<py::ssize_t>{F, 4}), (std::vector<py::ssize_t>{4, 1}), doc::Model_contact)
      INCONTACT_VIEW(contact_probability, (std::vector<py::ssize_t>{F, N}), (std::vector<py::ssize_t>{1, F}),
                     doc::Model_contact_probability)
      INCONTACT_VIEW(stiffness_min, {6}, {1}, doc::Model_stiffness_min)
      INCONTACT_VIEW(stiffness_max, {6}, {1}, doc::Model_stiffness_max)
      INCONTACT_VIEW(damping, {6}, {1}, doc::Model_damping)
#undef INCONTACT_VIEW
      .def_property_readonly("training", [](const PyModel& s) { return training_report(s); }, doc::Model_training)
      .def("__repr__", [](const PyModel& s) {
        return "<incontact.Model " + s.name + ": " + std::to_string(s.parameters.states) + " states, force_dim " +
               std::to_string(s.parameters.force_dim) + ", t_max " + std::to_string(s.parameters.t_max) + ">";
      });

  py::class_<host::AnySkillStep>(m, "Step", doc::Step)
      .def_property_readonly("belief", [](const host::AnySkillStep& s) { return copy_of(s.belief); }, doc::Step_belief)
      .def_property_readonly("position", [](const host::AnySkillStep& s) { return copy_of(s.command.pose.position); },
                             doc::Step_position)
      .def_property_readonly("orientation",
                             [](const host::AnySkillStep& s) { return copy_of(s.command.pose.orientation); },
                             doc::Step_orientation)
      .def_property_readonly("wrench", [](const host::AnySkillStep& s) { return copy_of(s.command.wrench); },
                             doc::Step_wrench)
      .def_property_readonly("stiffness", [](const host::AnySkillStep& s) { return copy_of(s.command.stiffness); },
                             doc::Step_stiffness)
      .def_property_readonly("damping", [](const host::AnySkillStep& s) { return copy_of(s.command.damping); },
                             doc::Step_damping)
      .def_readonly("status", &host::AnySkillStep::status, doc::Step_status);

  py::class_<PySkill>(m, "Skill", doc::Skill)
      .def(py::init([](std::shared_ptr<PyModel> model, const py::kwargs& kwargs) {
             return make_skill(std::move(model), kwargs);
           }),
           py::arg("model"), doc::Skill_init)
      .def("reset",
           [](PySkill& s, const py::object& pose) {
             const incontact::Pose<double> p = pose_of(pose, s.options.quaternion_norm_tolerance);
             s.reset_done = s.skill->reset(p);
             if (!s.reset_done) throw py::value_error("pose: the skill refused it as a start");
           },
           py::arg("pose"), doc::Skill_reset)
      .def("step",
           [](PySkill& s, const py::object& pose, const py::object& wrench) {
             const incontact::Pose<double> p = pose_of(pose, s.options.quaternion_norm_tolerance);
             const incontact::Vec<double, 6> w = wrench_of(wrench);
             if (!s.reset_done) throw py::value_error("step() before reset(): call reset(pose) with the first pose");
             host::AnySkillStep out;
             s.skill->step(p, w, out);
             return out;
           },
           py::arg("pose"), py::arg("wrench") = py::none(), doc::Skill_step)
      .def_property_readonly("model", [](const PySkill& s) { return s.model; }, doc::Skill_model)
      .def_property_readonly("states", [](const PySkill& s) { return s.skill->states(); }, doc::Model_states);

  m.def("load_model",
        [](const std::string& path) {
          std::string text, error;
          if (!host::read_text_file(path, text, error)) throw py::value_error(error);
          return model_from_text(path, text);
        },
        py::arg("path"), doc::load_model);
  m.def("replay", &replay, py::arg("model"), py::arg("poses"), doc::replay);
  m.def("train", &train, py::arg("demos"), py::arg("states") = 10, py::arg("progress") = py::none(), doc::train);
  m.def("export_header", &export_header, py::arg("model"), py::arg("path"), py::arg("name") = py::none(),
        py::arg("scalar") = "float", py::arg("capacity") = 0, doc::export_header);
  m.def("skill_options", [] { return options_help(host::skill_options()); }, doc::skill_options);
  m.def("train_options", [] { return options_help(host::train_options()); }, doc::train_options);
  m.attr("MAX_STATES") = host::kMaxStates;
  m.attr("STATUS_LOST_TRACK") = incontact::step_status::lost_track;
  m.attr("STATUS_BELIEF_HELD") = incontact::step_status::belief_held;
  m.attr("STATUS_BAD_MEASUREMENT") = incontact::step_status::bad_measurement;
  m.attr("STATUS_NOT_READY") = incontact::step_status::not_ready;
}
