// Leave-one-out evaluation of training and skill options on a demonstration set
// (`incontact evaluate`, docs/training.md, "Evaluation"): per fold the train driver learns from
// the other demonstrations, the skill replays the held-out one's poses and wrench, and its
// output is measured against what the held-out demonstration recorded and against baselines
// that know the training demonstrations' forces.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "incontact/host/train.hpp"
#include "incontact/skill_controller.hpp"

namespace incontact::host {

inline constexpr double kDefaultContactForce = 5;  // N, measured contact: |f| above it

struct EvaluateRequest {
  std::vector<DemoText> demos;  // at least 2; fold k holds out demos[k], trains on the others in order
  TrainRequest train;           // the training options (its demos and texts are set per fold)
  SkillOptions skill;           // the replay's options
  double contact_force = kDefaultContactForce;  // N: measured contact where |f| > contact_force
  // One line per fold as it starts and ends (no newline); train.log, when set, gets training's own.
  std::function<void(const std::string&)> log;
};

// One fold's figures. Times are seconds from the held-out demonstration's first sample; a
// contact time is NaN where the belief or the measurement never enters contact.
struct FoldMetrics {
  int states = 0;
  int steps = 0;
  std::vector<int> contact_states;  // 1-based: the states the skill treats as pushing (tau > 1/2)
  int order_regression = 0;  // largest drop of the most likely state below the highest reached
  int lost_track = 0;        // steps with step_status::lost_track
  double measured_entry = 0, measured_exit = 0;  // first sample with |f| > contact_force, first after the last
  double believed_entry = 0, believed_exit = 0;  // the same with the contact states' belief > 1/2
  double entry_error = 0, exit_error = 0;        // believed - measured (s; > 0: late)
  double position_rmse = 0;     // m, |x* - x|
  double orientation_rmse = 0;  // deg, 2 acos|<q*, q>|
  double force_rmse = 0;        // N, |f* - f| over the three forces
  double elapsed_rmse = 0;      // N, baseline: the training demonstrations' mean f at the same step
  double normalised_rmse = 0;   // N, baseline: their mean f at the same fraction of the demonstration
  double state_mean_rmse = 0;   // N, baseline: sum_i h_i mu_f,i (eq. 11 without its conditioning terms)
  double peak_command = 0;      // N, max |f*|
  double peak_training = 0;     // N, max |f| over the training demonstrations
  // In free space, said by the measurement (|f| <= contact_force) and the belief (the contact
  // states' belief <= 1/2): max |f*| over those steps (0 if none), and max |f| over the training
  // demonstrations' samples with |f| <= contact_force.
  double peak_free_command = 0;
  double peak_free_training = 0;
};

// One fold's series, one entry per step of the held-out demonstration (forces: 3 a step).
struct FoldTrace {
  std::vector<double> time;           // s, from the first sample
  std::vector<double> measured;       // f
  std::vector<double> command;        // f*
  std::vector<double> elapsed;        // the baselines, as in FoldMetrics
  std::vector<double> normalised;
  std::vector<double> state_mean;
  std::vector<double> belief;         // N a step
  std::vector<double> contact_belief; // sum of h over the contact states
};

struct Fold {
  std::string held_out;  // the demonstration's name
  FoldMetrics metrics;
  FoldTrace trace;
  std::string model;  // the fold's model file text
};

struct EvaluateResult {
  std::string error;  // empty on success; else "fold K (NAME): ..." or the input's message
  bool ok() const { return error.empty(); }
  std::vector<Fold> folds;
};

// Reads demonstration files (collect_demo_files's list) into memory.
bool read_demo_texts(const std::vector<std::string>& files, std::vector<DemoText>& demos, std::string& error);

EvaluateResult evaluate(const EvaluateRequest& request);

// A fold's figures by name, in the CSV's order (states, steps, order_regression, lost_track,
// the contact times, the RMSEs, the peaks): one list for the CSV, the table and Python.
std::vector<std::pair<const char*, double>> figures(const FoldMetrics& metrics);
// Each figure's mean over the folds where it is defined (not NaN); NaN where it is nowhere.
std::vector<double> mean_figures(const EvaluateResult& result);

// The figures, one table line a fold and the mean; then how many folds meet each target of
// docs/training.md, "Evaluation".
std::string evaluation_table(const EvaluateResult& result);
// evaluation.csv: a header, one row a fold (fold, demo, then FoldMetrics' figures), a mean row.
std::string evaluation_csv(const EvaluateResult& result);
// A fold's series: t, fx..fz (measured), command_fx..fz (f*), elapsed_, normalised_, states_fx..fz
// (the baselines), h_1..h_N, contact_belief.
std::string fold_trace_csv(const Fold& fold);

}  // namespace incontact::host
