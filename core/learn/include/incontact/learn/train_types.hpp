// What HSMM training (hsmm_train.hpp) takes and gives: options, errors, the HSMM's parameters
// (eq. 1-5), the demonstrations as sequences, the summary and the trained skill.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "incontact/contact.hpp"
#include "incontact/learn/contact_em.hpp"
#include "incontact/learn/duration_fit.hpp"
#include "incontact/types.hpp"

namespace incontact::learn {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

enum class DurationMode : std::uint8_t { em, counted };

enum class TrainError : std::uint8_t {
  none,
  no_demonstrations,
  states_out_of_range,
  too_few_samples,
  sequence_over_capacity,
  t_max_over_capacity,
  zero_likelihood,
  covariance_not_positive_definite,
};

inline const char* to_string(TrainError e) {
  switch (e) {
    case TrainError::none: return "ok";
    case TrainError::no_demonstrations: return "no demonstrations";
    case TrainError::states_out_of_range: return "number of states outside 1..capacity";
    case TrainError::too_few_samples: return "demonstration shorter than the minimum samples per state";
    case TrainError::sequence_over_capacity: return "demonstration longer than the sample capacity";
    case TrainError::t_max_over_capacity: return "t_max (eq. 3) above the duration capacity";
    case TrainError::zero_likelihood: return "a demonstration has zero likelihood under the model";
    case TrainError::covariance_not_positive_definite: return "covariance not positive definite";
  }
  return "unknown";
}

// One line of progress: iteration (0 = the initial model), its log likelihood, the objective
// that EM maximises (log likelihood + covariance log prior), the relative change of the
// objective from the previous iteration.
struct IterationReport {
  int iteration;
  double log_likelihood;
  double objective;
  double change;
};

struct CovarianceFloor {
  double position = 0.003;         // m (pbdlib's metre-scale HSMM demo: 3 mm)
  double velocity = 0.01;          // m/s
  double orientation = 0.005;      // quaternion component
  double orientation_rate = 0.02;  // 1/s
  double force = 0.5;              // N (3x the wrist sensor's 0.15 N noise)
  double torque = 0.02;            // Nm (6-axis models)
  static CovarianceFloor none() { return {0, 0, 0, 0, 0, 0}; }
  bool any() const {
    return position > 0 || velocity > 0 || orientation > 0 || orientation_rate > 0 || force > 0 || torque > 0;
  }
};

struct TrainOptions {
  int states = 10;
  DurationMode durations = DurationMode::em;
  bool left_to_right = true;
  double gamma = 2.0;          // t_max = gamma * ceil(T_max / N) (eq. 3)
  int max_iterations = 200;    // cap on EM iterations
  double tolerance = 1e-6;     // stop when the relative objective change is below this
  int min_samples_per_state = 3;
  // Covariance regularisation: a conjugate prior p(Sigma) ~ |Sigma|^(-nu/2)
  // exp(-nu/2 tr(Psi Sigma^-1)), Psi = diag(relative * var_k(all data) + absolute), so the
  // M-step is Sigma = (S + nu Psi) / (n + nu), exact for the penalised objective.
  double covariance_prior_weight = 1.0;     // nu, in samples
  double covariance_prior_relative = 1e-3;  // of each dimension's variance over all data
  double covariance_prior_absolute = 1e-10;
  // Covariance floors in physical units (docs/training.md, "Floors"): each M-step covariance is
  // the likelihood's maximiser subject to Sigma >= diag(floor^2). Defaults from the sensor
  // noise and the spread a person's demonstrations keep even where they narrow. 0 = none.
  CovarianceFloor floor{};
  DurationLimits duration_limits{};
  double duration_initial_spread = 0.25;  // k-bins: initial duration stddev >= this * bin length
  ContactFitOptions contact{};  // force axes (N)
  // Torque axes (Nm): the floors scaled by the ~0.1 m lever of a wrist-mounted tool.
  ContactFitOptions contact_torque{0.1, 0.01, 1e-2, 1e4};
  void (*progress)(void* context, const IterationReport& report) = nullptr;
  void* progress_context = nullptr;
};

template <int ObsDim, int MaxStates>
struct HsmmParameters {
  int states = 0;
  int t_max = 1;
  Vec<double, MaxStates> initial = Vec<double, MaxStates>::Zero();
  Mat<double, MaxStates, MaxStates> transition = Mat<double, MaxStates, MaxStates>::Zero();  // A(j, i) = a_ji
  std::array<Vec<double, ObsDim>, MaxStates> mean{};
  std::array<Mat<double, ObsDim, ObsDim>, MaxStates> covariance{};
  Vec<double, MaxStates> duration_mean = Vec<double, MaxStates>::Ones();
  Vec<double, MaxStates> duration_variance = Vec<double, MaxStates>::Ones();
};

template <int ObsDim, int MaxDemos>
struct SequenceList {
  int count = 0;
  std::array<const Vec<double, ObsDim>*, MaxDemos> data{};
  std::array<int, MaxDemos> length{};
};

// Fills a SequenceList from a DemoSet (demo_csv.hpp) or anything with count, length[] and
// sequence(d).
template <class Set, int ObsDim, int MaxDemos>
void sequences_of(const Set& set, SequenceList<ObsDim, MaxDemos>& out) {
  static_assert(Set::kMaxDemos <= MaxDemos && Set::ObsDim == ObsDim, "sequence list too small");
  out.count = set.count;
  for (int d = 0; d < set.count; ++d) {
    out.data[d] = set.sequence(d);
    out.length[d] = set.length[d];
  }
}

struct TrainSummary {
  TrainError error = TrainError::none;
  int demo = -1;  // the demonstration concerned, -1 when none
  int step = -1;  // its sample where the likelihood vanished (zero_likelihood), -1 when none
  int iterations = 0;   // EM iterations run (M-steps)
  bool converged = false;
  double objective_fell = 0;  // > 0: the next step would have lowered the objective by this; not taken
  double log_likelihood = 0;  // of all demonstrations under the final HSMM
  double objective = 0;       // log likelihood + covariance log prior (what EM maximises)
  long samples = 0;
  int free_parameters = 0;
  double bic = 0;             // -2 log L + k log(samples)
  bool ok() const { return error == TrainError::none; }
};

template <int ForceDim, int MaxStates>
struct TrainedSkill {
  static constexpr int ObsDim = ObservationLayout<ForceDim>::dim;
  HsmmParameters<ObsDim, MaxStates> hsmm;
  std::array<ContactMixture<double>, ForceDim> contact{};
  std::array<ContactFitResult, ForceDim> contact_fit{};
};

// Free parameters of an N-state HSMM over dim-dimensional z: pi (N-1), A (N (N-2): zero
// diagonal, rows sum to 1), means, full covariances, Gaussian durations (2 N).
inline int hsmm_free_parameters(int n, int dim) {
  const int transitions = n >= 2 ? n * (n - 2) : 0;
  return (n - 1) + transitions + n * dim + n * dim * (dim + 1) / 2 + 2 * n;
}

// t_max = gamma * ceil(T_max / N) for the longest demonstration T_max (eq. 3).
inline int t_max_for(int longest, const TrainOptions& o) {
  const int bins = (longest + o.states - 1) / o.states;  // ceil(T_max / N)
  return static_cast<int>(std::ceil(o.gamma * bins));    // eq. 3
}

}  // namespace incontact::learn
