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
#include "options.hpp"
#include "incontact/host/any_skill.hpp"
#include "incontact/host/evaluate.hpp"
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
      wrench({rows, py::ssize_t{6}}), stiffness({rows, py::ssize_t{6}}), damping({rows, py::ssize_t{6}}),
      force({rows, py::ssize_t{6}});
  py::array_t<std::uint8_t> status(rows);
  double* const out[] = {belief.mutable_data(), position.mutable_data(), orientation.mutable_data(),
                         wrench.mutable_data(), stiffness.mutable_data(), damping.mutable_data(),
                         force.mutable_data()};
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
      std::copy(step.force.data(), step.force.data() + 6, out[6] + r * 6);
      out_status[r] = step.status;
    }
  }
  return py::dict("belief"_a = belief, "position"_a = position, "orientation"_a = orientation, "wrench"_a = wrench,
                  "stiffness"_a = stiffness, "damping"_a = damping, "force"_a = force, "status"_a = status);
}

// train(): the demonstrations as CSV text for the one reader, options through the one table,
// the GIL released while host::train_model runs (the progress callback takes it back).
std::shared_ptr<PyModel> train(const py::sequence& demos, const py::object& states, const py::object& progress,
                               const py::kwargs& kwargs) {
  host::TrainRequest rq;
  std::string error;
  const auto set = [&rq](const std::string& name, const std::vector<std::string>& values, const std::string& shown) {
    set_train_keyword(rq, name, values, shown);
  };
  set_states(rq, states);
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

// The demonstrations evaluate() takes: a path (a CSV file or a directory of them), a list of
// paths, or a list of arrays and dicts as train() takes them.
std::vector<host::DemoText> demo_texts(const py::object& demos, bool& wrench) {
  const py::object os = py::module_::import("os");
  const auto is_path = [&os](const py::handle& p) {
    return py::isinstance<py::str>(p) || py::isinstance(p, os.attr("PathLike"));
  };
  const auto path_of = [&os](const py::handle& p) { return os.attr("fspath")(p).cast<std::string>(); };
  std::vector<std::string> paths;
  std::vector<host::DemoText> texts;
  if (is_path(demos)) {
    paths.push_back(path_of(demos));
  } else if (py::isinstance<py::dict>(demos) || py::isinstance<py::array>(demos)) {
    throw py::type_error("demos: expected a path, a list of paths or a list of arrays or dicts");
  } else {
    for (const auto& d : demos) {
      if (is_path(d)) {
        paths.push_back(path_of(d));
      } else {
        const int index = static_cast<int>(texts.size());
        texts.push_back({"demonstration " + std::to_string(index), demo_csv_text(d, index, wrench)});
      }
    }
  }
  if (!paths.empty() && !texts.empty()) throw py::type_error("demos: paths or arrays, not both");
  std::vector<std::string> files;
  std::string error;
  if (!host::collect_demo_files(paths, files, error) || !host::read_demo_texts(files, texts, error)) {
    throw py::value_error(error);
  }
  return texts;
}

template <class V>
py::array_t<double> rows_of(const V& v, py::ssize_t columns) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size()) / columns, columns});
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// evaluate(): leave-one-out (host::evaluate), train's and the skill's options as keywords.
py::dict evaluate(const py::object& demos, const py::object& states, double contact_force, const py::kwargs& kwargs) {
  host::EvaluateRequest rq;
  rq.contact_force = contact_force;
  rq.train.iterations = false;
  set_states(rq.train, states);
  bool wrench = false;
  for (const auto& item : kwargs) {
    const std::string keyword = py::str(item.first);
    const std::string name = option_name(keyword, host::train_options());
    if (!name.empty() && name != "states") {
      if (const auto values = option_values(item.second, keyword)) set_train_keyword(rq.train, name, *values, keyword);
    } else if (name.empty() && !set_skill_keyword(rq.skill, keyword, item.second)) {
      throw py::type_error("unknown option '" + keyword + "' (training: " + known_options(host::train_options()) +
                           "; skill: " + known_options(host::skill_options()) + ")");
    } else if (!name.empty()) {
      throw py::type_error("states is an argument of its own");
    }
  }
  rq.demos = demo_texts(demos, wrench);
  rq.train.wrench = rq.train.wrench || wrench;
  host::EvaluateResult r;
  {
    py::gil_scoped_release release;
    r = host::evaluate(rq);
  }
  if (!r.ok()) throw py::value_error(rows_of_message(r.error));
  py::list folds;
  for (std::size_t k = 0; k < r.folds.size(); ++k) {
    const host::Fold& f = r.folds[k];
    py::dict d("demo"_a = f.held_out, "contact_states"_a = f.metrics.contact_states,
               "model"_a = model_from_text("<fold " + std::to_string(k + 1) + ">", f.model));
    for (const auto& [name, value] : host::figures(f.metrics)) d[name] = value;
    for (const char* name : {"states", "steps", "order_regression", "lost_track"}) {
      d[name] = py::int_(static_cast<long>(d[name].cast<double>()));  // counts, exact in a double
    }
    const host::FoldTrace& t = f.trace;
    d["time"] = rows_of(t.time, 1).attr("ravel")();
    d["measured"] = rows_of(t.measured, 3);
    d["command"] = rows_of(t.command, 3);
    d["elapsed"] = rows_of(t.elapsed, 3);
    d["normalised"] = rows_of(t.normalised, 3);
    d["state_mean"] = rows_of(t.state_mean, 3);
    d["belief"] = rows_of(t.belief, f.metrics.states);
    d["contact_belief"] = rows_of(t.contact_belief, 1).attr("ravel")();
    folds.append(d);
  }
  py::dict mean;
  const std::vector<double> means = host::mean_figures(r);
  const auto names = host::figures(host::FoldMetrics{});
  for (std::size_t k = 0; k < names.size(); ++k) mean[names[k].first] = means[k];
  return py::dict("folds"_a = folds, "mean"_a = mean, "table"_a = host::evaluation_table(r),
                  "csv"_a = host::evaluation_csv(r));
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
      .def_property_readonly("force", [](const host::AnySkillStep& s) { return copy_of(s.force); }, doc::Step_force)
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
  m.def("evaluate", &evaluate, py::arg("demos"), py::arg("states") = 10,
        py::arg("contact_force") = host::kDefaultContactForce, doc::evaluate);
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
