// Leave-one-out folds (evaluate.hpp): the train driver, AnySkill over the held-out
// demonstration, and the figures of docs/training.md, "Evaluation".
#include "incontact/host/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "incontact/host/any_skill.hpp"
#include "incontact/host/csv.hpp"
#include "incontact/host/format.hpp"
#include "incontact/host/model_io.hpp"
#include "incontact/learn/demo_csv.hpp"
#include "incontact/prepared_model.hpp"
#include "incontact/quaternion.hpp"
#include "incontact/types.hpp"

namespace incontact::host {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kForce = ObservationLayout<3>::force;  // the forces' rows in a state's mean

// A demonstration as the figures read it: time from the first sample, pose, wrench.
struct Demo {
  std::vector<double> time;
  std::vector<Pose<double>> pose;
  std::vector<Vec<double, 6>> wrench;
  Vec<double, 3> force(std::size_t k) const { return wrench[k].head<3>(); }
  std::size_t size() const { return time.size(); }
};

bool parse_demo(const DemoText& d, Demo& out, std::string& error) {
  CsvTable table;
  if (!parse_numeric_csv(d.name, d.text, table, error)) return false;
  static const char* const kColumns[] = {"t", "x", "y", "z", "qw", "qx", "qy", "qz", "fx", "fy", "fz"};
  int col[11];
  for (int k = 0; k < 11; ++k) {
    col[k] = table.column(kColumns[k]);
    if (col[k] < 0) {
      error = d.name + ":1: missing column '" + kColumns[k] + "'";
      return false;
    }
  }
  const int torque[3] = {table.column("tx"), table.column("ty"), table.column("tz")};
  if (table.rows.empty()) {
    error = d.name + ": no samples";
    return false;
  }
  for (const auto& row : table.rows) {
    out.time.push_back(row[col[0]] - table.rows.front()[col[0]]);
    Pose<double> p;
    p.position << row[col[1]], row[col[2]], row[col[3]];
    p.orientation << row[col[4]], row[col[5]], row[col[6]], row[col[7]];
    out.pose.push_back(p);
    Vec<double, 6> w = Vec<double, 6>::Zero();
    w.head<3>() << row[col[8]], row[col[9]], row[col[10]];
    for (int k = 0; k < 3; ++k) {
      if (torque[k] >= 0) w(3 + k) = row[torque[k]];
    }
    out.wrench.push_back(w);
  }
  return true;
}

// The training's tare (train --tare, learn::DemoReadOptions) on the replayed wrench as well: the
// held-out demonstration is replayed and scored as the model's training saw the others.
void tare_demo(double seconds, Demo& demo) {
  if (!(seconds > 0) || demo.size() < 2) return;
  const double period = demo.time.back() / static_cast<double>(demo.size() - 1);
  const int n = learn::tare_samples(seconds, period, static_cast<int>(demo.size()));
  Vec<double, 6> tare = Vec<double, 6>::Zero();
  for (int k = 0; k < n; ++k) tare += demo.wrench[static_cast<std::size_t>(k)];
  tare /= static_cast<double>(n);
  for (Vec<double, 6>& w : demo.wrench) w -= tare;
}

// The training demonstrations' mean force at step k (each held at its last sample beyond its end).
Vec<double, 3> mean_at_step(const std::vector<const Demo*>& training, std::size_t k) {
  Vec<double, 3> sum = Vec<double, 3>::Zero();
  for (const Demo* d : training) sum += d->force(std::min(k, d->size() - 1));
  return sum / static_cast<double>(training.size());
}

// Their mean force at the fraction s in [0, 1] of each demonstration (linear between samples).
Vec<double, 3> mean_at_fraction(const std::vector<const Demo*>& training, double s) {
  Vec<double, 3> sum = Vec<double, 3>::Zero();
  for (const Demo* d : training) {
    const double u = s * static_cast<double>(d->size() - 1);
    const std::size_t k = std::min(static_cast<std::size_t>(u), d->size() - 1);
    const std::size_t next = std::min(k + 1, d->size() - 1);
    const double w = u - static_cast<double>(k);
    sum += (1 - w) * d->force(k) + w * d->force(next);
  }
  return sum / static_cast<double>(training.size());
}

// Entry: the time of the first sample in contact; exit: of the first sample after the last in
// contact (the end of the demonstration if it ends in contact). NaN for both without contact.
void contact_times(const std::vector<double>& time, const std::vector<bool>& in_contact, double period,
                   double& entry, double& exit) {
  entry = exit = kNaN;
  const auto first = std::find(in_contact.begin(), in_contact.end(), true);
  if (first == in_contact.end()) return;
  const auto last = std::find(in_contact.rbegin(), in_contact.rend(), true);
  const std::size_t f = static_cast<std::size_t>(first - in_contact.begin());
  const std::size_t l = in_contact.size() - 1 - static_cast<std::size_t>(last - in_contact.rbegin());
  entry = time[f];
  exit = l + 1 < time.size() ? time[l + 1] : time[l] + period;
}

double rms(double sum_of_squares, std::size_t n) { return std::sqrt(sum_of_squares / static_cast<double>(n)); }

bool run_fold(const EvaluateRequest& rq, const std::vector<Demo>& demos, std::size_t held, Fold& fold,
              std::string& error) {
  TrainRequest train = rq.train;
  train.demos.clear();
  train.texts.clear();
  std::vector<const Demo*> training;
  for (std::size_t d = 0; d < demos.size(); ++d) {
    if (d == held) continue;
    train.texts.push_back(rq.demos[d]);
    training.push_back(&demos[d]);
  }
  const TrainResult trained = train_model(train);
  if (!trained.ok()) {
    error = "training: " + trained.error;
    return false;
  }
  fold.model = trained.model;
  auto skill = load_skill_text("fold model", trained.model, rq.skill, error);
  if (!skill) return false;
  ModelParameters params;
  skill->parameters(params);
  const int n = params.states, fd = params.force_dim, dim = params.obs_dim;
  FoldMetrics& m = fold.metrics;
  m.states = n;
  std::vector<bool> contact_state(static_cast<std::size_t>(n), false);  // the states that push (pushes_along)
  for (int i = 0; i < n; ++i) {
    const double* column = &params.touch_expectation[static_cast<std::size_t>(i * fd)];
    const Vec<double, 3> tau = Eigen::Map<const Vec<double, 3>>(column);
    for (int k = 0; k < 3; ++k) contact_state[i] = contact_state[i] || pushes_along<double, 3>(tau, k);
    if (contact_state[i]) m.contact_states.push_back(i + 1);
  }

  const Demo& demo = demos[held];
  const std::size_t steps = demo.size();
  // The demonstration reader's rule (docs/demo-format.md): its mean interval within 1 % of the
  // model's period; with two demonstrations no training set holds both to check it.
  const double period = steps > 1 ? demo.time.back() / static_cast<double>(steps - 1) : skill->period();
  if (!(std::fabs(period - skill->period()) <= 0.01 * skill->period())) {
    error = format("%s: period %g s differs from the model's %g s", rq.demos[held].name.c_str(), period,
                   skill->period());
    return false;
  }
  m.steps = static_cast<int>(steps);
  FoldTrace& tr = fold.trace;
  tr.time = demo.time;
  if (!skill->reset(demo.pose[0])) {
    error = rq.demos[held].name + ":2: the first pose is not valid (non-finite or non-unit quaternion)";
    return false;
  }
  AnySkillStep step;
  double position = 0, orientation = 0, force = 0, elapsed = 0, normalised = 0, state_mean = 0;
  int highest = 0;
  std::vector<bool> measured_contact(steps), believed_contact(steps);
  for (std::size_t k = 0; k < steps; ++k) {
    skill->step(demo.pose[k], demo.wrench[k], step);
    if (step.status & step_status::lost_track) ++m.lost_track;
    const Vec<double, 3> f = demo.force(k);
    const Vec<double, 3> command = step.force.head<3>();
    const Vec<double, 3> by_step = mean_at_step(training, k);
    const Vec<double, 3> by_fraction =
        mean_at_fraction(training, steps > 1 ? static_cast<double>(k) / static_cast<double>(steps - 1) : 0.0);
    Vec<double, 3> by_states = Vec<double, 3>::Zero();
    int likely = 0;
    double in_contact = 0;
    for (int i = 0; i < n; ++i) {
      const double h = step.belief[static_cast<std::size_t>(i)];
      for (int a = 0; a < 3; ++a) by_states(a) += h * params.mean[static_cast<std::size_t>(i * dim + kForce + a)];
      if (h > step.belief[static_cast<std::size_t>(likely)]) likely = i;
      if (contact_state[i]) in_contact += h;
    }
    highest = std::max(highest, likely);
    m.order_regression = std::max(m.order_regression, highest - likely);
    measured_contact[k] = f.norm() > rq.contact_force;
    believed_contact[k] = in_contact > 0.5;
    if (!measured_contact[k] && !believed_contact[k]) m.peak_free_command = std::max(m.peak_free_command, command.norm());

    position += (step.command.pose.position - demo.pose[k].position).squaredNorm();
    const double cosine = std::min(1.0, std::fabs(step.command.pose.orientation.normalized().dot(
                                             demo.pose[k].orientation.normalized())));
    const double angle = 2 * std::acos(cosine) / kRadiansPerDegree;
    orientation += angle * angle;
    force += (command - f).squaredNorm();
    elapsed += (by_step - f).squaredNorm();
    normalised += (by_fraction - f).squaredNorm();
    state_mean += (by_states - f).squaredNorm();
    m.peak_command = std::max(m.peak_command, command.norm());

    const auto append = [](std::vector<double>& to, const Vec<double, 3>& v) {
      to.insert(to.end(), v.data(), v.data() + 3);
    };
    append(tr.measured, f);
    append(tr.command, command);
    append(tr.elapsed, by_step);
    append(tr.normalised, by_fraction);
    append(tr.state_mean, by_states);
    tr.belief.insert(tr.belief.end(), step.belief.begin(), step.belief.end());
    tr.contact_belief.push_back(in_contact);
  }
  m.position_rmse = rms(position, steps);
  m.orientation_rmse = rms(orientation, steps);
  m.force_rmse = rms(force, steps);
  m.elapsed_rmse = rms(elapsed, steps);
  m.normalised_rmse = rms(normalised, steps);
  m.state_mean_rmse = rms(state_mean, steps);
  for (const Demo* d : training) {
    for (std::size_t k = 0; k < d->size(); ++k) {
      const double f = d->force(k).norm();
      m.peak_training = std::max(m.peak_training, f);
      if (!(f > rq.contact_force)) m.peak_free_training = std::max(m.peak_free_training, f);
    }
  }
  contact_times(demo.time, measured_contact, skill->period(), m.measured_entry, m.measured_exit);
  contact_times(demo.time, believed_contact, skill->period(), m.believed_entry, m.believed_exit);
  m.entry_error = m.believed_entry - m.measured_entry;
  m.exit_error = m.believed_exit - m.measured_exit;
  return true;
}

}  // namespace

bool read_demo_texts(const std::vector<std::string>& files, std::vector<DemoText>& demos, std::string& error) {
  for (const std::string& f : files) {
    DemoText d{f, ""};
    if (!read_text_file(f, d.text, error)) return false;
    demos.push_back(std::move(d));
  }
  return true;
}

EvaluateResult evaluate(const EvaluateRequest& rq) {
  EvaluateResult r;
  if (rq.demos.size() < 2) {
    r.error = "leave-one-out needs at least 2 demonstrations, got " + std::to_string(rq.demos.size());
    return r;
  }
  if (rq.demos.size() > static_cast<std::size_t>(kTrainMaxDemos) + 1) {
    r.error = "more than " + std::to_string(kTrainMaxDemos + 1) + " demonstrations (" +
              std::to_string(kTrainMaxDemos) + " to train on)";
    return r;
  }
  if (!(rq.contact_force > 0)) {
    r.error = "the contact force must be > 0 N";
    return r;
  }
  if (!check_train_request(rq.train, "", r.error)) return r;
  std::vector<Demo> demos(rq.demos.size());
  for (std::size_t d = 0; d < demos.size(); ++d) {
    if (!parse_demo(rq.demos[d], demos[d], r.error)) return r;
    tare_demo(rq.train.tare_seconds, demos[d]);
  }
  for (std::size_t k = 0; k < demos.size(); ++k) {
    Fold fold;
    fold.held_out = rq.demos[k].name;
    if (rq.log) rq.log(format("fold %zu/%zu: holding out %s", k + 1, demos.size(), fold.held_out.c_str()));
    std::string error;
    if (!run_fold(rq, demos, k, fold, error)) {
      r.error = format("fold %zu (%s): ", k + 1, fold.held_out.c_str()) + error;
      r.folds.clear();
      return r;
    }
    if (rq.log) {
      rq.log(format("fold %zu/%zu: %d states, f* RMSE %.3f N", k + 1, demos.size(), fold.metrics.states,
                    fold.metrics.force_rmse));
    }
    r.folds.push_back(std::move(fold));
  }
  return r;
}

}  // namespace incontact::host
