// The paper's experiments (Tables I-II): the conditions of each scene, the skill variants run
// under them (the defaults, the paper's form, the steps between and the ablation), the scoring
// of one closed-loop run, and its table.csv and REPORT.md (incontact experiment;
// docs/experiments.md).
#pragma once

#include <string>
#include <vector>

#include "incontact/experiment/closed_loop.hpp"
#include "incontact/experiment/fri_faults.hpp"
#include "incontact/experiment/fri_loop.hpp"
#include "incontact/experiment/metrics.hpp"
#include "incontact/sim/scene.hpp"
#include "incontact/skill_controller.hpp"

namespace incontact::experiment {

struct Condition {
  const char* name;
  const char* what;
  Feed feed;
  double z_offset;
  // The paper's result (Tables I and II; method.md, last section).
  double paper_position, paper_orientation, paper_force;
  const char* paper_outcome;
};

// The button's conditions 1, 2, 3, 4a, 4b or the handle's one.
struct Conditions {
  const Condition* data;
  int count;
};
Conditions experiment_conditions(bool button);

// A skill configuration the experiment runs: the defaults, the paper's form and the steps
// between them, and (by name, --variants) the defaults with one lever undone: the ablation.
struct Variant {
  const char* name;
  const char* what;
  SkillOptions (*options)();
  bool in_table;  // run unless --variants names others
};

// The variants a comma-separated list names (empty: those of the table), in the table's order.
bool select_variants(const std::string& list, std::vector<const Variant*>& out, std::string& error);

// One run of a fault profile through the FRI path (--faults; fri_faults.hpp).
struct FaultRun {
  const FaultProfile* profile = nullptr;
  bool success = false;       // the task (a click; the lever at its stop)
  FaultVerdict verdict = FaultVerdict::unsafe;
  FriOutcome outcome;
  std::string error;          // why the robot did not run its budget, if it did not
};

struct Result {
  const Condition* condition = nullptr;
  const Variant* variant = nullptr;
  Errors errors;
  bool success = false;
  bool completed = false;
  std::string error;
  double peak_push = 0;     // N, max of -fz (button) or |f| (handle)
  double extreme = 0;       // button: max travel (mm); handle: max lever angle (deg)
  int lost_track_ticks = 0;
  // Button: what the press was made of, over the periods in which the tool pushed on the cap.
  double contact_time = 0;        // s with a push above 1 N
  double feedforward_push = 0;    // N, the largest downward feed-forward force sent then
  double contact_stiffness = -1;  // N/m, the lowest z stiffness sent then (-1: no contact)
  std::string trace;
  // The same run through the FRI path (--fri): robot process, remote side over UDP.
  bool fri_run = false;
  bool fri_completed = false, fri_success = false;
  Errors fri_errors;
  FriOutcome fri;
  std::string fri_error;
  std::vector<FaultRun> fault_runs;  // --faults
};

// Scores a run of the scene from its trace: success (button: a click; handle: the stop reached
// and the lever let back), peak push, travel or angle, lost-track ticks and, for the button,
// what the press was made of. period: the skill's, s.
void score_run(const std::vector<TraceRow>& rows, bool button, double period, Result& r);

void write_table_csv(const std::string& path, const std::vector<Result>& results);

// fri.csv: one row per run through the FRI path: the outcome beside the lockstep's, the robot's
// counts and the KRC's answer-time percentiles (us); `remote` names the remote side.
void write_fri_csv(const std::string& path, const std::vector<Result>& results, const std::string& remote);

// The largest |f| over the demonstrations (N).
double demonstrated_peak(const std::vector<DemoTrace>& demos);

// faults.csv: one row per fault run: the profile, the verdict against demo_peak, the robot's
// counts and peaks.
void write_faults_csv(const std::string& path, const std::vector<Result>& results, double demo_peak);

// The runs of conditions named in a comma-separated list (empty: all), in the table's order.
bool select_conditions(const Conditions& all, const std::string& list, std::vector<const Condition*>& out,
                       std::string& error);

// REPORT.md: one table per variant run, the paper's expectations, the FRI path's runs, figures.
// scene: the one run (its changes applied; the button at no offset), for the success line.
// fri_remote: the remote side's command line (--remote), empty for this process.
void write_report(const std::string& path, const sim::SceneConfig& scene, int states, int demos, int ticks,
                  double period, const std::vector<Result>& results, bool plots, int fri_period_ms,
                  const std::string& training, const std::string& fri_remote);

}  // namespace incontact::experiment
