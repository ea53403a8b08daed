// host::evaluate (`incontact evaluate`) on the four simulated button demonstrations, 3 states
// fully connected (so that the belief does step back): each fold's model is train_model's on
// the other three, and every figure is computed again here, from the CSV files and an
// independent replay of the fold's model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "incontact/host/any_skill.hpp"
#include "incontact/host/evaluate.hpp"

namespace {

namespace host = incontact::host;

// A demonstration as plain rows: t, x, y, z, qw, qx, qy, qz, fx, fy, fz.
std::vector<std::vector<double>> rows_of(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // the header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) row.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

double force_norm(const std::vector<double>& row) { return std::hypot(row[8], row[9], row[10]); }

struct Evaluated {
  host::EvaluateRequest request;
  host::EvaluateResult result;
  std::vector<std::vector<std::vector<double>>> demos;
};

const Evaluated& evaluated() {
  static const std::unique_ptr<Evaluated> e = [] {
    auto out = std::make_unique<Evaluated>();
    std::vector<std::string> files;
    std::string error;
    EXPECT_TRUE(host::collect_demo_files({std::string(SOURCE_DIR) + "/fixtures/demos/button"}, files, error)) << error;
    EXPECT_TRUE(host::read_demo_texts(files, out->request.demos, error)) << error;
    out->request.train.states = 3;
    out->request.train.options.left_to_right = false;
    out->result = host::evaluate(out->request);
    for (const host::DemoText& d : out->request.demos) out->demos.push_back(rows_of(d.text));
    return out;
  }();
  return *e;
}

TEST(HostEvaluate, EachFoldsModelIsTrainedOnTheOtherDemonstrations) {
  const Evaluated& e = evaluated();
  ASSERT_TRUE(e.result.ok()) << e.result.error;
  ASSERT_EQ(e.result.folds.size(), 4u);
  host::TrainRequest rq = e.request.train;
  rq.texts = {e.request.demos[0], e.request.demos[1], e.request.demos[3]};
  const host::TrainResult r = host::train_model(rq);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_TRUE(r.model == e.result.folds[2].model);
  EXPECT_EQ(e.result.folds[2].held_out, e.request.demos[2].name);
}

TEST(HostEvaluate, TheBaselinesAndContactTimesAreThoseOfTheDemonstrations) {
  const Evaluated& e = evaluated();
  ASSERT_TRUE(e.result.ok()) << e.result.error;
  for (std::size_t held = 0; held < 4; ++held) {
    const auto& demo = e.demos[held];
    const std::size_t steps = demo.size();
    double elapsed = 0, normalised = 0, peak = 0;
    for (std::size_t k = 0; k < steps; ++k) {
      for (int a = 0; a < 3; ++a) {
        double by_step = 0, by_fraction = 0;
        for (std::size_t d = 0; d < 4; ++d) {
          if (d == held) continue;
          const auto& other = e.demos[d];
          by_step += other[std::min(k, other.size() - 1)][8 + a] / 3;
          // the same fraction of the demonstration: sample k of steps, interpolated in `other`
          const double at =
              static_cast<double>(k) * static_cast<double>(other.size() - 1) / static_cast<double>(steps - 1);
          const double below = std::floor(at);
          const std::size_t low = static_cast<std::size_t>(below), high = std::min(low + 1, other.size() - 1);
          by_fraction += (other[low][8 + a] + (at - below) * (other[high][8 + a] - other[low][8 + a])) / 3;
        }
        elapsed += std::pow(by_step - demo[k][8 + a], 2);
        normalised += std::pow(by_fraction - demo[k][8 + a], 2);
      }
    }
    double free_peak = 0;  // the training demonstrations' max |f| where |f| <= 5 N
    for (std::size_t d = 0; d < 4; ++d) {
      for (const auto& row : e.demos[d]) {
        if (d == held) continue;
        peak = std::max(peak, force_norm(row));
        if (force_norm(row) <= 5) free_peak = std::max(free_peak, force_norm(row));
      }
    }
    const host::FoldMetrics& m = e.result.folds[held].metrics;
    const double n = static_cast<double>(steps);
    EXPECT_EQ(m.steps, static_cast<int>(steps));
    EXPECT_NEAR(m.elapsed_rmse, std::sqrt(elapsed / n), 1e-9) << held;
    EXPECT_NEAR(m.normalised_rmse, std::sqrt(normalised / n), 1e-9) << held;
    EXPECT_DOUBLE_EQ(m.peak_training, peak);
    EXPECT_DOUBLE_EQ(m.peak_free_training, free_peak);
    EXPECT_GT(free_peak, 0);
    // measured contact: |f| > 5 N from the first such sample to the one after the last
    std::size_t first = steps, last = 0;
    for (std::size_t k = 0; k < steps; ++k) {
      if (force_norm(demo[k]) > 5) first = std::min(first, k), last = k;
    }
    ASSERT_LT(first, steps);
    EXPECT_DOUBLE_EQ(m.measured_entry, demo[first][0] - demo[0][0]);
    EXPECT_DOUBLE_EQ(m.measured_exit, demo[last + 1][0] - demo[0][0]);
  }
  // Golden, independent of the learner (numpy's interp and norm on the fixtures): the first fold.
  const host::FoldMetrics& first = e.result.folds[0].metrics;
  EXPECT_NEAR(first.elapsed_rmse, 7.963811, 1e-6);
  EXPECT_NEAR(first.normalised_rmse, 2.221722, 1e-6);
  EXPECT_NEAR(first.peak_training, 32.230018, 1e-6);
  EXPECT_NEAR(first.measured_entry, 4.36, 1e-9);
  EXPECT_NEAR(first.measured_exit, 7.20, 1e-9);
}

TEST(HostEvaluate, TheSkillsFiguresAreAReplayOfTheFoldsModel) {
  const Evaluated& e = evaluated();
  ASSERT_TRUE(e.result.ok()) << e.result.error;
  int regressions = 0;
  for (std::size_t held = 0; held < 4; ++held) {
    const host::Fold& fold = e.result.folds[held];
    std::string error;
    const auto skill = host::load_skill_text("fold", fold.model, e.request.skill, error);
    ASSERT_TRUE(skill) << error;
    host::ModelParameters p;
    skill->parameters(p);
    std::vector<int> contact;
    for (int i = 0; i < p.states; ++i) {
      const double* tau = &p.touch_expectation[3 * i];
      if (std::max({tau[0], tau[1], tau[2]}) > 0.5) {
        contact.push_back(i + 1);
      }
    }
    EXPECT_EQ(fold.metrics.contact_states, contact);
    EXPECT_FALSE(contact.empty());
    const auto& demo = e.demos[held];
    double force = 0, states = 0, position = 0;
    int lost = 0, highest = 0, regression = 0;
    double believed_entry = NAN, injected = 0, free_command = 0;
    int free_steps = 0;
    host::AnySkillStep step;
    for (std::size_t k = 0; k < demo.size(); ++k) {
      const auto& r = demo[k];
      incontact::Pose<double> pose;
      pose.position << r[1], r[2], r[3];
      pose.orientation << r[4], r[5], r[6], r[7];
      if (k == 0) {
        ASSERT_TRUE(skill->reset(pose));
      }
      incontact::Vec<double, 6> wrench;
      wrench << r[8], r[9], r[10], 0, 0, 0;
      skill->step(pose, wrench, step);
      lost += (step.status & incontact::step_status::lost_track) != 0;
      const auto& h = step.belief;
      const int likely = static_cast<int>(std::max_element(h.begin(), h.end()) - h.begin());
      highest = std::max(highest, likely);
      regression = std::max(regression, highest - likely);
      double in_contact = 0;
      for (int s : contact) in_contact += step.belief[s - 1];
      if (std::isnan(believed_entry) && in_contact > 0.5) believed_entry = r[0] - demo[0][0];
      if (std::sqrt(r[8] * r[8] + r[9] * r[9] + r[10] * r[10]) <= 5 && in_contact <= 0.5) {
        free_command = std::max(free_command, step.force.head<3>().norm());
        ++free_steps;
      }
      injected = std::max(injected, (step.command.wrench.head<3>() - step.force.head<3>()).norm());
      for (int a = 0; a < 3; ++a) {
        double mean = 0;
        for (int i = 0; i < p.states; ++i) mean += step.belief[i] * p.mean[i * p.obs_dim + 14 + a];
        force += std::pow(step.force(a) - r[8 + a], 2);
        states += std::pow(mean - r[8 + a], 2);
        position += std::pow(step.command.pose.position(a) - r[1 + a], 2);
      }
    }
    const double n = static_cast<double>(demo.size());
    const host::FoldMetrics& m = fold.metrics;
    EXPECT_NEAR(m.force_rmse, std::sqrt(force / n), 1e-9) << held;
    EXPECT_NEAR(m.state_mean_rmse, std::sqrt(states / n), 1e-9) << held;
    EXPECT_NEAR(m.position_rmse, std::sqrt(position / n), 1e-12) << held;
    EXPECT_EQ(m.lost_track, lost);
    EXPECT_EQ(m.order_regression, regression);
    regressions += regression;
    EXPECT_DOUBLE_EQ(m.believed_entry, believed_entry);
    EXPECT_DOUBLE_EQ(m.entry_error, m.believed_entry - m.measured_entry);
    EXPECT_GT(m.force_rmse, 0);
    EXPECT_GT(m.peak_command, 0);
    EXPECT_GT(injected, 0.01) << held;
    EXPECT_DOUBLE_EQ(m.peak_free_command, free_command) << held;
    EXPECT_GT(free_steps, 0) << held;  // N: f* is the feed-forward, not the wrench with its damping
  }
  EXPECT_GT(regressions, 0);  // the order figure was exercised
}

// With train --tare, the held-out demonstration's wrench is tared as the training's were: the
// measured force the fold replays and scores is the file's minus its mean over the first 0.05 s
// (5 samples), and each fold's model is train_model's on the others with the same tare.
TEST(HostEvaluate, TheTareAppliesToTheReplayedDemonstrationAsToTraining) {
  const Evaluated& e = evaluated();
  host::EvaluateRequest rq = e.request;
  rq.train.tare_seconds = 0.05;
  const host::EvaluateResult r = host::evaluate(rq);
  ASSERT_TRUE(r.ok()) << r.error;
  for (std::size_t held = 0; held < 4; ++held) {
    const auto& demo = e.demos[held];
    double tare[3] = {0, 0, 0};
    for (int k = 0; k < 5; ++k) {
      for (int a = 0; a < 3; ++a) tare[a] += demo[k][8 + a] / 5;
    }
    EXPECT_GT(std::fabs(tare[2]), 1e-3) << held;  // the files' forces do not start at 0
    const std::vector<double>& measured = r.folds[held].trace.measured;
    ASSERT_EQ(measured.size(), 3 * demo.size());
    for (std::size_t k = 0; k < demo.size(); ++k) {
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(measured[3 * k + a], demo[k][8 + a] - tare[a], 1e-12) << held << " " << k;
    }
  }
  host::TrainRequest train = rq.train;
  train.texts = {rq.demos[0], rq.demos[1], rq.demos[3]};
  const host::TrainResult t = host::train_model(train);
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_TRUE(t.model == r.folds[2].model);
  EXPECT_FALSE(t.model == e.result.folds[2].model);
}

TEST(HostEvaluate, TheCsvHasAFoldARowAndTheirMean) {
  const Evaluated& e = evaluated();
  ASSERT_TRUE(e.result.ok()) << e.result.error;
  const std::string csv = host::evaluation_csv(e.result);
  std::istringstream in(csv);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[0].rfind("fold,demo,states,steps,order_regression,lost_track,measured_entry,", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind("1,demo_01.csv,3,960,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[5].rfind("mean,,3,852.75,", 0), 0u) << lines[5];  // (960 + 832 + 841 + 778) / 4
  double force = 0;
  for (const host::Fold& f : e.result.folds) force += f.metrics.force_rmse / 4;
  const auto names = host::figures(host::FoldMetrics{});
  const auto mean = host::mean_figures(e.result);
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (std::string(names[k].first) == "force_rmse") {
      EXPECT_DOUBLE_EQ(mean[k], force);
    }
  }
  const std::string table = host::evaluation_table(e.result);
  EXPECT_NE(table.find("mean"), std::string::npos) << table;
  EXPECT_NE(table.find("folds with f* below the normalised-time baseline"), std::string::npos) << table;
  const std::string trace = host::fold_trace_csv(e.result.folds[0]);
  EXPECT_EQ(trace.rfind("t,fx,fy,fz,command_fx,command_fy,command_fz,elapsed_fx,", 0), 0u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(trace.begin(), trace.end(), '\n')), 961u);
}

TEST(HostEvaluate, BadInputIsAMessage) {
  host::EvaluateRequest rq;
  rq.demos = {evaluated().request.demos[0]};
  rq.train.states = 2;
  EXPECT_EQ(host::evaluate(rq).error, "leave-one-out needs at least 2 demonstrations, got 1");
  rq.demos.push_back({"short.csv", "t,x,y,z,qw,qx,qy,qz,fx,fy\n0,0,0,0,1,0,0,0,0,0\n"});
  EXPECT_EQ(host::evaluate(rq).error, "short.csv:1: missing column 'fz'");
  rq.demos[1] = evaluated().request.demos[1];
  rq.contact_force = 0;
  EXPECT_EQ(host::evaluate(rq).error, "the contact force must be > 0 N");
  // The second demonstration at 50 Hz: the first fold's model (trained on it) refuses the first.
  rq.contact_force = host::kDefaultContactForce;
  std::istringstream in(rq.demos[1].text);
  std::string slow, line;
  for (int k = 0; std::getline(in, line); ++k) {
    if (k == 0 || k % 2 == 1) slow += line + '\n';  // the header, then every other sample
  }
  rq.demos[1] = {"slow.csv", slow};
  EXPECT_EQ(host::evaluate(rq).error, "fold 1 (" + rq.demos[0].name + "): " + rq.demos[0].name +
                                          ": period 0.01 s differs from the model's 0.02 s");
}

}  // namespace
