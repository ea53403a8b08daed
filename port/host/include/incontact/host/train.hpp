// The train driver: demonstration CSV files in, a model file's text out (docs/training.md).
// `incontact train` is a thin wrapper around train_model(); so is any other front end.
//
// Compile-time capacities of this driver (the learning library takes any):
//   states 1..20 (one Model instantiation per N), force 3 (paper) or 6 (request.wrench),
//   up to 32 demonstrations of up to 6000 samples (60 s at 100 Hz) each,
//   durations t_max <= 12000 steps (eq. 3 with gamma <= 2 always fits).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "incontact/host/options.hpp"
#include "incontact/learn/hsmm_train.hpp"

namespace incontact::host {

inline constexpr int kTrainMaxStates = 20;
inline constexpr int kTrainMaxDemos = 32;
inline constexpr int kTrainMaxSamples = 6000;
inline constexpr int kTrainMaxDuration = 12000;  // t_max capacity: eq. 3 with gamma <= 2, 6000 samples

// A demonstration already in memory: its CSV text (docs/demo-format.md) and the name its
// messages start with.
struct DemoText {
  std::string name, text;
};

struct TrainRequest {
  std::vector<std::string> demos;  // CSV files (docs/demo-format.md), in training order
  std::vector<DemoText> texts;     // in memory, trained after the files
  int states = 0;                  // 1..kTrainMaxStates; 0: the lowest BIC over states_min..states_max
  int states_min = 2;
  int states_max = 10;
  bool wrench = false;  // 6-axis wrench demonstrations (columns tx, ty, tz)
  double resample_period = 0;  // > 0: every demonstration resampled onto it (s), DemoReadOptions
  double tare_seconds = 0;     // > 0: every demonstration's wrench tared over its first S s, DemoReadOptions
  bool strict = false;         // a data-quality warning is an error
  learn::TrainOptions options;  // its states and progress fields are set by train_model
  learn::ControllerRanges ranges;
  // Progress, one line at a time (no newline): the demonstrations read, each state count as it
  // starts and ends, and with `iterations` every EM iteration. Empty: silent.
  std::function<void(const std::string&)> log;
  bool iterations = true;
};

// One state count tried, and how its training ended.
struct TrainCandidate {
  int states = 0;
  learn::TrainSummary summary;
};

// The chosen model's contact model on one force axis (eq. 15-19).
struct ContactAxis {
  double phi = 0, rate = 0, mean = 0, stddev = 0;
  bool never_in_contact = false;
};

struct TrainResult {
  std::string error;  // empty on success, else e.g. "FILE:LINE:COLUMN: column x: not a number 'abc'"
  bool ok() const { return error.empty(); }
  int demos = 0;
  int min_samples = 0, max_samples = 0;
  double period = 0;  // s, the demonstrations' mean sample period
  std::vector<std::string> warnings;       // data-quality findings ("FILE: column fz: t = ...: ...")
  std::vector<TrainCandidate> candidates;  // in the order tried
  int chosen = 0;                          // states of the model written
  std::vector<ContactAxis> contact;        // one per force axis
  std::string model;                       // the model file's text (docs/model-format.md)
};

// The model shapes this build writes and reads back ("states 10 15; force dimension 3").
const char* train_shapes();
// The state counts the request trains (its --states, or the writable ones of
// --states-min..--states-max), in order; false with a message when the build cannot write the
// request's shape (a state count or a 6-axis wrench this build's skills do not read).
bool trainable_state_counts(const TrainRequest& rq, std::vector<int>& counts, std::string& error);

// Checks the request (state counts, options' ranges, demonstration count), reads the
// demonstrations and trains; every failure is a message in TrainResult::error.
TrainResult train_model(TrainRequest request);

// The options of `incontact train` (and the Python module's train()) other than --demos and
// --out: states, states-min, states-max, durations, wrench, kmin, kmax, damping,
// max-iterations, tolerance, gamma, fully-connected, covariance-prior,
// covariance-prior-relative, quiet. A flag takes no value.
const std::vector<OptionInfo>& train_options();
// The ranges of the request's options (states, states-min <= states-max, iterations, gamma,
// the covariance prior, 0 <= kmin <= kmax, damping), options named with `prefix` ("--" on the
// command line). train_model checks them too.
bool check_train_request(const TrainRequest& request, const std::string& prefix, std::string& error);
// Sets one option from its text values; false with a message naming it as `shown`. Ranges
// that involve two options (kmin <= kmax) are train_model's to check.
bool set_train_option(TrainRequest& request, const std::string& name, const std::vector<std::string>& values,
                      const std::string& shown, std::string& error);

// Files named in `paths`, and every *.csv of a named directory, sorted by name so that the
// training order, hence the model, does not depend on the file system. False with a message
// for a directory without .csv files.
bool collect_demo_files(const std::vector<std::string>& paths, std::vector<std::string>& files, std::string& error);

// Writes `text` to `path` (binary); false with "cannot write PATH".
bool write_text_file(const std::string& path, const std::string& text, std::string& error);

}  // namespace incontact::host
