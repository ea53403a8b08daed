// Training an HSMM (eq. 1-5) from D demonstrations of different lengths, no alignment
// (method.md, Training; docs/training.md):
// - k-bins initialisation (equal time bins per demonstration), left-to-right by default;
// - DurationMode::em: explicit-duration EM (Yu 2010) for pi, A, the Gaussians over z and the
//   Gaussian durations, forward-backward over the residual-duration variables with
//   per-step normalisation, the first segment starting at t = 1 (method.md, pinned) and the
//   last one ending at T;
// - DurationMode::counted: what pbdlib does (HMM EM with self-transitions, then A, pi and the
//   durations counted from the Viterbi-decoded state sequences);
// - the contact mixture per force axis (eq. 17) and eta per state (eq. 19);
// - BIC for model selection.
// Caller-provided storage (the Trainer object holds the workspace), no heap, bounded loops.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "incontact/contact.hpp"
#include "incontact/linalg.hpp"
#include "incontact/learn/contact_em.hpp"
#include "incontact/learn/duration_fit.hpp"
#include "incontact/model.hpp"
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
  DurationLimits duration_limits{};
  double duration_initial_spread = 0.25;  // k-bins: initial duration stddev >= this * bin length
  ContactFitOptions contact{};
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
  int iterations = 0;   // EM iterations run (M-steps)
  bool converged = false;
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

template <int ForceDim, int MaxStates, int MaxDuration, int MaxSamples, int MaxDemos>
class Trainer {
 public:
  using Layout = ObservationLayout<ForceDim>;
  static constexpr int ObsDim = Layout::dim;
  using Obs = Vec<double, ObsDim>;
  using Params = HsmmParameters<ObsDim, MaxStates>;
  using Sequences = SequenceList<ObsDim, MaxDemos>;
  static_assert(MaxStates >= 1 && MaxStates <= 255, "states are decoded into bytes");
  static_assert(sizeof(Obs) == sizeof(double) * ObsDim, "observations are contiguous doubles");

  // Trains a skill from the sequences. The contact model is fitted whatever the mode.
  TrainSummary train(const Sequences& seqs, const TrainOptions& options, TrainedSkill<ForceDim, MaxStates>& out) {
    TrainSummary s = check(seqs, options);
    if (!s.ok()) return s;
    Params& p = out.hsmm;
    prior_from_data(seqs, options);
    kbins(seqs, options, p);
    if (options.durations == DurationMode::em) {
      s = run_hsmm_em(seqs, options, p);
    } else {
      s = run_counted(seqs, options, p);
    }
    if (!s.ok()) return s;
    fit_contact(seqs, options, out);
    s.samples = 0;
    for (int d = 0; d < seqs.count; ++d) s.samples += seqs.length[d];
    s.free_parameters = hsmm_free_parameters(p.states, ObsDim);
    s.bic = -2 * s.log_likelihood + s.free_parameters * std::log(static_cast<double>(s.samples));
    return s;
  }

  // log p(O_1..O_D | p) under the HSMM (forward pass only). error/demo report a failure.
  double log_likelihood(const Sequences& seqs, const Params& p, TrainError& error, int& demo) {
    error = TrainError::none;
    demo = -1;
    if (!prepare(p)) {
      error = TrainError::covariance_not_positive_definite;
      return -kInfinity;
    }
    double total = 0;
    for (int d = 0; d < seqs.count; ++d) {
      emissions(seqs.data[d], seqs.length[d], p.states);
      double ll = 0;
      if (!hsmm_forward(seqs.length[d], p, ll)) {
        error = TrainError::zero_likelihood;
        demo = d;
        return -kInfinity;
      }
      total += ll;
    }
    return total;
  }

  // Segment state sequence (k-bins) used for initialisation; exposed for tests.
  static int kbins_state(int t, int length, int states) {
    return static_cast<int>((static_cast<long>(t) * states) / length);
  }

 private:
  static constexpr double kLog2Pi = 1.8378770664093454836;

  TrainSummary check(const Sequences& seqs, const TrainOptions& o) const {
    TrainSummary s;
    if (seqs.count < 1) {
      s.error = TrainError::no_demonstrations;
      return s;
    }
    if (o.states < 1 || o.states > MaxStates) {
      s.error = TrainError::states_out_of_range;
      return s;
    }
    int longest = 0;
    for (int d = 0; d < seqs.count; ++d) {
      if (seqs.length[d] > MaxSamples) {
        s.error = TrainError::sequence_over_capacity;
        s.demo = d;
        return s;
      }
      const int min_samples = o.states * (o.min_samples_per_state > 1 ? o.min_samples_per_state : 1);
      if (seqs.length[d] < min_samples || seqs.length[d] < 2) {
        s.error = TrainError::too_few_samples;
        s.demo = d;
        return s;
      }
      longest = seqs.length[d] > longest ? seqs.length[d] : longest;
    }
    if (t_max_for(longest, o) > MaxDuration) s.error = TrainError::t_max_over_capacity;
    return s;
  }

  static int t_max_for(int longest, const TrainOptions& o) {
    const int bins = (longest + o.states - 1) / o.states;  // ceil(T_max / N)
    return static_cast<int>(std::ceil(o.gamma * bins));    // eq. 3
  }

  // Psi of the covariance prior from each dimension's variance over all samples.
  void prior_from_data(const Sequences& seqs, const TrainOptions& o) {
    Obs sum = Obs::Zero();
    double n = 0;
    for (int d = 0; d < seqs.count; ++d) {
      for (int t = 0; t < seqs.length[d]; ++t) sum += seqs.data[d][t];
      n += seqs.length[d];
    }
    const Obs mean = sum / n;
    Obs var = Obs::Zero();
    for (int d = 0; d < seqs.count; ++d) {
      for (int t = 0; t < seqs.length[d]; ++t) var += (seqs.data[d][t] - mean).cwiseAbs2();
    }
    var /= n;
    prior_weight_ = o.covariance_prior_weight;
    for (int k = 0; k < ObsDim; ++k) {
      prior_scale_(k) = o.covariance_prior_relative * var(k) + o.covariance_prior_absolute;
    }
  }

  // Equal time bins per demonstration (k-bins).
  void kbins(const Sequences& seqs, const TrainOptions& o, Params& p) {
    const int n = o.states;
    int longest = 0;
    for (int d = 0; d < seqs.count; ++d) longest = seqs.length[d] > longest ? seqs.length[d] : longest;
    p = Params{};
    p.states = n;
    p.t_max = t_max_for(longest, o);
    reset_accumulators(n);
    for (int j = 0; j < n; ++j) reference_[j] = seqs.data[0][0];
    double length_sum[MaxStates] = {};
    double length_sq[MaxStates] = {};
    for (int d = 0; d < seqs.count; ++d) {
      const int len = seqs.length[d];
      for (int t = 0; t < len; ++t) add_sample(kbins_state(t, len, n), seqs.data[d][t], 1.0);
      for (int j = 0; j < n; ++j) {
        const int begin = static_cast<int>((static_cast<long>(j) * len + n - 1) / n);
        const int end = static_cast<int>((static_cast<long>(j + 1) * len + n - 1) / n);
        const double l = end - begin;
        length_sum[j] += l;
        length_sq[j] += l * l;
      }
    }
    gaussian_mstep(p);
    const double demos = seqs.count;
    for (int j = 0; j < n; ++j) {
      const double mean = length_sum[j] / demos;
      double var = length_sq[j] / demos - mean * mean;
      const double spread = o.duration_initial_spread * mean;
      var = var > spread * spread ? var : spread * spread;
      var = var > o.duration_limits.variance_min ? var : o.duration_limits.variance_min;
      p.duration_mean(j) = mean > o.duration_limits.mean_min ? mean : o.duration_limits.mean_min;
      p.duration_variance(j) = var < o.duration_limits.variance_max ? var : o.duration_limits.variance_max;
    }
    p.initial.setZero();
    p.transition.setZero();
    if (o.left_to_right || n == 1) {
      p.initial(0) = 1;
      for (int j = 0; j + 1 < n; ++j) p.transition(j, j + 1) = 1;  // the last row stays 0: final state
    } else {
      for (int j = 0; j < n; ++j) {
        p.initial(j) = 1.0 / n;
        for (int i = 0; i < n; ++i) p.transition(j, i) = i == j ? 0.0 : 1.0 / (n - 1);
      }
    }
  }

  // ---- Accumulators of the M-step -------------------------------------------------------

  void reset_accumulators(int n) {
    for (int j = 0; j < n; ++j) {
      weight_[j] = 0;
      first_[j].setZero();
      second_[j].setZero();
    }
    for (int k = 0; k < n * MaxDuration; ++k) duration_weight_[k] = 0;
    transition_count_.setZero();
    initial_count_.setZero();
  }

  // Shifted sums (about reference_, the previous mean) to avoid cancellation.
  void add_sample(int j, const Obs& z, double w) {
    const Obs y = z - reference_[j];
    weight_[j] += w;
    first_[j] += w * y;
    for (int c = 0; c < ObsDim; ++c) {
      const double wy = w * y(c);
      for (int r = c; r < ObsDim; ++r) second_[j](r, c) += wy * y(r);
    }
  }

  // Means and MAP covariances (S + nu Psi) / (n + nu); a state without weight keeps its
  // parameters (the objective does not depend on them).
  void gaussian_mstep(Params& p) {
    for (int j = 0; j < p.states; ++j) {
      const double n = weight_[j];
      if (!(n > 1e-10)) continue;
      const Obs ybar = first_[j] / n;
      Mat<double, ObsDim, ObsDim> s;
      for (int c = 0; c < ObsDim; ++c) {
        for (int r = c; r < ObsDim; ++r) {
          double v = second_[j](r, c) - n * ybar(r) * ybar(c);
          if (r == c) v += prior_weight_ * prior_scale_(r);
          v /= n + prior_weight_;
          s(r, c) = v;
          s(c, r) = v;
        }
      }
      p.mean[j] = reference_[j] + ybar;
      p.covariance[j] = s;
    }
  }

  // ---- Per-model constants ----------------------------------------------------------------

  bool prepare(const Params& p) {
    log_prior_ = 0;
    for (int j = 0; j < p.states; ++j) {
      mean_[j] = p.mean[j];
      if (!cholesky_lower<double, ObsDim>(p.covariance[j], chol_[j])) return false;
      const double log_det = log_determinant_from_cholesky<double, ObsDim>(chol_[j]);
      log_norm_[j] = -0.5 * (log_det + ObsDim * kLog2Pi);
      // tr(Psi Sigma^-1) from the diagonal of Sigma^-1 = ||L^-1 e_k||^2.
      double trace = 0;
      for (int k = 0; k < ObsDim; ++k) {
        Obs e = Obs::Zero();
        e(k) = 1;
        solve_lower_in_place<double, ObsDim>(chol_[j], e);
        trace += prior_scale_(k) * e.squaredNorm();
      }
      log_prior_ += -0.5 * prior_weight_ * (log_det + trace);
      duration_table(p.duration_mean(j), p.duration_variance(j), p.t_max, &duration_[j * MaxDuration]);
      int last = p.t_max;
      while (last > 1 && duration_[j * MaxDuration + last - 1] == 0) --last;
      support_[j] = last;
    }
    return true;
  }

  // b_hat(t, j) = exp(log b_j(z_t) - m_t), m_t = max_j log b_j(z_t).
  void emissions(const Obs* z, int length, int n) {
    for (int t = 0; t < length; ++t) {
      double* row = &emission_[static_cast<std::size_t>(t) * MaxStates];
      double max_log = -kInfinity;
      for (int j = 0; j < n; ++j) {
        Obs y = z[t] - mean_[j];
        solve_lower_in_place<double, ObsDim>(chol_[j], y);
        row[j] = log_norm_[j] - 0.5 * y.squaredNorm();
        max_log = row[j] > max_log ? row[j] : max_log;
      }
      for (int j = 0; j < n; ++j) row[j] = std::exp(row[j] - max_log);
      emission_shift_[t] = max_log;
    }
  }

  // ---- HSMM forward-backward (residual durations, normalised per step) --------------------

  // alpha(j, d): state j at t with d steps left including t (d = 1: its segment ends at t).
  // Stores the per-step scale c_t, alpha(j, 1) and the segment-start mass S_t(j).
  // Rows known to be all zero (a state unreachable so far, or whose emission underflowed to
  // exactly 0) are skipped: adding exact zeros changes no sum, so this is bit-identical to the
  // full loops and much faster on left-to-right models.
  bool hsmm_forward(int length, const Params& p, double& log_likelihood) {
    const int n = p.states;
    for (int j = 0; j < n; ++j) live_[j] = false;
    double log_sum = 0;
    for (int t = 0; t < length; ++t) {
      const double* b = &emission_[static_cast<std::size_t>(t) * MaxStates];
      double* start = &start_[static_cast<std::size_t>(t) * MaxStates];
      const double* end_prev = t > 0 ? &alpha_end_[static_cast<std::size_t>(t - 1) * MaxStates] : nullptr;
      for (int j = 0; j < n; ++j) {
        double s = 0;
        if (t == 0) {
          s = p.initial(j);
        } else {
          for (int i = 0; i < n; ++i) s += end_prev[i] * p.transition(i, j);
        }
        start[j] = s;
      }
      double total = 0;
      for (int j = 0; j < n; ++j) {
        double* a = &alpha_[j * MaxDuration];
        const double* pd = &duration_[j * MaxDuration];
        const int last = support_[j];
        const double bj = b[j];
        const double sj = start[j];
        if (bj == 0 || (!live_[j] && sj == 0)) {
          live_[j] = false;
          continue;
        }
        if (!live_[j]) {
          for (int d = 0; d < last; ++d) {
            a[d] = sj * pd[d] * bj;
            total += a[d];
          }
          live_[j] = true;
          continue;
        }
        for (int d = 0; d + 1 < last; ++d) {
          a[d] = (sj * pd[d] + a[d + 1]) * bj;
          total += a[d];
        }
        a[last - 1] = sj * pd[last - 1] * bj;
        total += a[last - 1];
      }
      if (!(total > 0) || !std::isfinite(total)) return false;
      const double inv = 1 / total;
      double* end = &alpha_end_[static_cast<std::size_t>(t) * MaxStates];
      for (int j = 0; j < n; ++j) {
        if (!live_[j]) {
          end[j] = 0;
          continue;
        }
        double* a = &alpha_[j * MaxDuration];
        for (int d = 0; d < support_[j]; ++d) a[d] *= inv;
        end[j] = a[0];
      }
      scale_[t] = total;
      log_sum += std::log(total) + emission_shift_[t];
    }
    double z = 0;
    for (int j = 0; j < n; ++j) z += alpha_end_[static_cast<std::size_t>(length - 1) * MaxStates + j];
    if (!(z > 0)) return false;
    final_mass_ = z;
    log_likelihood = log_sum + std::log(z);
    return true;
  }

  // Backward pass; accumulates the expected counts of the M-step (durations, transitions,
  // initial states) and the Gaussians' statistics from the occupancies.
  void hsmm_backward(const Obs* z, int length, const Params& p) {
    const int n = p.states;
    const double inv_z = 1 / final_mass_;
    for (int j = 0; j < n; ++j) {
      double* bt = &beta_[j * MaxDuration];
      for (int d = 0; d < support_[j]; ++d) bt[d] = 0;
      bt[0] = 1;
      beta_live_[j] = true;
      end_post_[static_cast<std::size_t>(length - 1) * MaxStates + j] =
          alpha_end_[static_cast<std::size_t>(length - 1) * MaxStates + j] * inv_z;
    }
    double segment[MaxStates];  // P(z_t.. | a segment of j starts at t), scaled
    for (int t = length - 1; t >= 0; --t) {
      const double* b = &emission_[static_cast<std::size_t>(t) * MaxStates];
      const double* start = &start_[static_cast<std::size_t>(t) * MaxStates];
      const double inv_c = 1 / scale_[t];
      double* start_post = &start_post_[static_cast<std::size_t>(t) * MaxStates];
      for (int j = 0; j < n; ++j) {
        const double bj = b[j] * inv_c;
        const double* pd = &duration_[j * MaxDuration];
        const double* bt = &beta_[j * MaxDuration];
        double* counts = &duration_weight_[j * MaxDuration];
        const double w = start[j] * bj * inv_z;
        double sum = 0;
        if (!beta_live_[j] || bj == 0) {
          // the row is zero: sum = 0, no counts
        } else if (w == 0) {
          for (int d = 0; d < support_[j]; ++d) sum += pd[d] * bt[d];
        } else {
          for (int d = 0; d < support_[j]; ++d) {
            const double term = pd[d] * bt[d];
            sum += term;
            counts[d] += w * term;
          }
        }
        segment[j] = bj * sum;
        start_post[j] = start[j] * segment[j] * inv_z;
      }
      if (t == 0) {
        for (int j = 0; j < n; ++j) initial_count_(j) += start_post[j];
        break;
      }
      const double* end_prev = &alpha_end_[static_cast<std::size_t>(t - 1) * MaxStates];
      for (int i = 0; i < n; ++i) {
        const double e = end_prev[i] * inv_z;
        for (int j = 0; j < n; ++j) transition_count_(i, j) += e * p.transition(i, j) * segment[j];
      }
      double* end_post = &end_post_[static_cast<std::size_t>(t - 1) * MaxStates];
      for (int j = 0; j < n; ++j) {
        const double bj = b[j] * inv_c;
        double* bt = &beta_[j * MaxDuration];
        double s = 0;
        for (int i = 0; i < n; ++i) s += p.transition(j, i) * segment[i];
        if (beta_live_[j] && bj != 0) {
          for (int d = support_[j] - 1; d >= 1; --d) bt[d] = bt[d - 1] * bj;
        } else if (s != 0) {
          for (int d = support_[j] - 1; d >= 1; --d) bt[d] = 0;
        }
        beta_live_[j] = (beta_live_[j] && bj != 0) || s != 0;
        bt[0] = s;
        end_post[j] = end_prev[j] * s * inv_z;
      }
    }
    // Occupancy: segments started so far minus segments ended before t.
    double running[MaxStates] = {};
    for (int t = 0; t < length; ++t) {
      const double* start_post = &start_post_[static_cast<std::size_t>(t) * MaxStates];
      const double* end_post = &end_post_[static_cast<std::size_t>(t) * MaxStates];
      for (int j = 0; j < n; ++j) {
        running[j] += start_post[j];
        const double g = running[j] > 0 ? running[j] : 0.0;
        if (g > 0) add_sample(j, z[t], g);
        running[j] -= end_post[j];
      }
    }
  }

  TrainSummary run_hsmm_em(const Sequences& seqs, const TrainOptions& o, Params& p) {
    TrainSummary s;
    double previous = 0;
    for (int iteration = 0; iteration <= o.max_iterations; ++iteration) {
      if (!prepare(p)) {
        s.error = TrainError::covariance_not_positive_definite;
        return s;
      }
      reset_accumulators(p.states);
      for (int j = 0; j < p.states; ++j) reference_[j] = p.mean[j];
      double ll = 0;
      for (int d = 0; d < seqs.count; ++d) {
        emissions(seqs.data[d], seqs.length[d], p.states);
        double ll_d = 0;
        if (!hsmm_forward(seqs.length[d], p, ll_d)) {
          s.error = TrainError::zero_likelihood;
          s.demo = d;
          return s;
        }
        ll += ll_d;
        hsmm_backward(seqs.data[d], seqs.length[d], p);
      }
      const double objective = ll + log_prior_;
      const double change = iteration == 0 ? 0.0 : (objective - previous) / std::fabs(previous);
      report(o, iteration, ll, objective, change);
      s.log_likelihood = ll;
      s.objective = objective;
      s.iterations = iteration;
      if (iteration > 0 && std::fabs(change) < o.tolerance) {
        s.converged = true;
        return s;
      }
      if (iteration == o.max_iterations) return s;
      previous = objective;
      hsmm_mstep(o, p, seqs.count);
    }
    return s;
  }

  void hsmm_mstep(const TrainOptions& o, Params& p, int demos) {
    const int n = p.states;
    gaussian_mstep(p);
    for (int i = 0; i < n; ++i) {
      double row = 0;
      for (int j = 0; j < n; ++j) row += transition_count_(i, j);
      if (row > 1e-300) {
        for (int j = 0; j < n; ++j) p.transition(i, j) = transition_count_(i, j) / row;
      }
      p.transition(i, i) = 0;
    }
    for (int j = 0; j < n; ++j) p.initial(j) = initial_count_(j) / demos;
    const double total = p.initial.head(n).sum();
    for (int j = 0; j < n; ++j) p.initial(j) /= total;
    for (int j = 0; j < n; ++j) {
      double mean = p.duration_mean(j), var = p.duration_variance(j);
      fit_duration(&duration_weight_[j * MaxDuration], p.t_max, o.duration_limits, mean, var);
      p.duration_mean(j) = mean;
      p.duration_variance(j) = var;
    }
  }

  // ---- pbdlib mode: HMM EM, then durations counted from the Viterbi path -----------------

  TrainSummary run_counted(const Sequences& seqs, const TrainOptions& o, Params& p) {
    TrainSummary s;
    const int n = p.states;
    // HMM transitions with self-loops from the k-bins durations: stay with 1 - 1/muD.
    hmm_transition_.setZero();
    for (int j = 0; j < n; ++j) {
      const double leave = 1 / (p.duration_mean(j) > 1 ? p.duration_mean(j) : 1.0);
      if (o.left_to_right || n == 1) {
        hmm_transition_(j, j) = j + 1 < n ? 1 - leave : 1.0;
        if (j + 1 < n) hmm_transition_(j, j + 1) = leave;
      } else {
        hmm_transition_(j, j) = 1 - leave;
        for (int i = 0; i < n; ++i) {
          if (i != j) hmm_transition_(j, i) = leave / (n - 1);
        }
      }
    }
    hmm_initial_ = p.initial;
    double previous = 0;
    for (int iteration = 0; iteration <= o.max_iterations; ++iteration) {
      if (!prepare(p)) {
        s.error = TrainError::covariance_not_positive_definite;
        return s;
      }
      reset_accumulators(n);
      for (int j = 0; j < n; ++j) reference_[j] = p.mean[j];
      double ll = 0;
      for (int d = 0; d < seqs.count; ++d) {
        emissions(seqs.data[d], seqs.length[d], n);
        double ll_d = 0;
        if (!hmm_forward_backward(seqs.data[d], seqs.length[d], n, ll_d)) {
          s.error = TrainError::zero_likelihood;
          s.demo = d;
          return s;
        }
        ll += ll_d;
      }
      const double objective = ll + log_prior_;
      const double change = iteration == 0 ? 0.0 : (objective - previous) / std::fabs(previous);
      report(o, iteration, ll, objective, change);
      s.iterations = iteration;
      if (iteration > 0 && std::fabs(change) < o.tolerance) {
        s.converged = true;
        break;
      }
      if (iteration == o.max_iterations) break;
      previous = objective;
      gaussian_mstep(p);
      for (int i = 0; i < n; ++i) {
        double row = 0;
        for (int j = 0; j < n; ++j) row += transition_count_(i, j);
        if (row > 1e-300) {
          for (int j = 0; j < n; ++j) hmm_transition_(i, j) = transition_count_(i, j) / row;
        }
      }
      for (int j = 0; j < n; ++j) hmm_initial_(j) = initial_count_(j) / seqs.count;
    }
    // Decode and count: durations (moments of the run lengths), transitions, initial states.
    double run_sum[MaxStates] = {};
    double run_sq[MaxStates] = {};
    double runs[MaxStates] = {};
    Mat<double, MaxStates, MaxStates> changes = Mat<double, MaxStates, MaxStates>::Zero();
    Vec<double, MaxStates> first = Vec<double, MaxStates>::Zero();
    if (!prepare(p)) {
      s.error = TrainError::covariance_not_positive_definite;
      return s;
    }
    for (int d = 0; d < seqs.count; ++d) {
      const int len = seqs.length[d];
      emissions(seqs.data[d], len, n);
      viterbi(len, n);
      first(path_[0]) += 1;
      int run = 1;
      for (int t = 1; t <= len; ++t) {
        if (t < len && path_[t] == path_[t - 1]) {
          ++run;
          continue;
        }
        const int j = path_[t - 1];
        const double l = run < p.t_max ? run : p.t_max;  // durations live on 1..t_max
        run_sum[j] += l;
        run_sq[j] += l * l;
        runs[j] += 1;
        if (t < len) changes(j, path_[t]) += 1;
        run = 1;
      }
    }
    for (int j = 0; j < n; ++j) {
      if (runs[j] > 0) {
        const double mean = run_sum[j] / runs[j];
        double var = run_sq[j] / runs[j] - mean * mean;
        var = var > o.duration_limits.variance_min ? var : o.duration_limits.variance_min;
        p.duration_mean(j) = mean > o.duration_limits.mean_min ? mean : o.duration_limits.mean_min;
        p.duration_variance(j) = var < o.duration_limits.variance_max ? var : o.duration_limits.variance_max;
      }
      double row = 0;
      for (int i = 0; i < n; ++i) row += changes(j, i);
      for (int i = 0; i < n; ++i) p.transition(j, i) = row > 0 ? changes(j, i) / row : 0.0;
      p.initial(j) = first(j) / seqs.count;
    }
    TrainError error = TrainError::none;
    int demo = -1;
    s.log_likelihood = log_likelihood(seqs, p, error, demo);
    s.objective = s.log_likelihood + log_prior_;
    s.error = error;
    s.demo = demo;
    return s;
  }

  bool hmm_forward_backward(const Obs* z, int length, int n, double& log_likelihood) {
    double log_sum = 0;
    for (int t = 0; t < length; ++t) {
      const double* b = &emission_[static_cast<std::size_t>(t) * MaxStates];
      double* a = &alpha_end_[static_cast<std::size_t>(t) * MaxStates];
      double total = 0;
      for (int j = 0; j < n; ++j) {
        double s = 0;
        if (t == 0) {
          s = hmm_initial_(j);
        } else {
          const double* prev = &alpha_end_[static_cast<std::size_t>(t - 1) * MaxStates];
          for (int i = 0; i < n; ++i) s += prev[i] * hmm_transition_(i, j);
        }
        a[j] = s * b[j];
        total += a[j];
      }
      if (!(total > 0) || !std::isfinite(total)) return false;
      for (int j = 0; j < n; ++j) a[j] /= total;
      scale_[t] = total;
      log_sum += std::log(total) + emission_shift_[t];
    }
    log_likelihood = log_sum;
    double beta[MaxStates];
    double next[MaxStates];
    for (int j = 0; j < n; ++j) beta[j] = 1;
    for (int t = length - 1; t >= 0; --t) {
      const double* a = &alpha_end_[static_cast<std::size_t>(t) * MaxStates];
      for (int j = 0; j < n; ++j) {
        const double g = a[j] * beta[j];
        if (g > 0) add_sample(j, z[t], g);
        if (t == 0) initial_count_(j) += g;
      }
      if (t == 0) break;
      const double* b = &emission_[static_cast<std::size_t>(t) * MaxStates];
      const double* prev = &alpha_end_[static_cast<std::size_t>(t - 1) * MaxStates];
      const double inv_c = 1 / scale_[t];
      for (int j = 0; j < n; ++j) next[j] = b[j] * beta[j] * inv_c;
      for (int i = 0; i < n; ++i) {
        double s = 0;
        for (int j = 0; j < n; ++j) {
          const double term = hmm_transition_(i, j) * next[j];
          transition_count_(i, j) += prev[i] * term;
          s += term;
        }
        beta[i] = s;
      }
    }
    return true;
  }

  void viterbi(int length, int n) {
    double score[MaxStates];
    double next[MaxStates];
    for (int j = 0; j < n; ++j) {
      score[j] = std::log(hmm_initial_(j)) + std::log(emission_[j]);
    }
    for (int t = 1; t < length; ++t) {
      const double* b = &emission_[static_cast<std::size_t>(t) * MaxStates];
      std::uint8_t* back = &back_[static_cast<std::size_t>(t) * MaxStates];
      for (int j = 0; j < n; ++j) {
        double best = -kInfinity;
        int arg = j;
        for (int i = 0; i < n; ++i) {
          const double v = score[i] + std::log(hmm_transition_(i, j));
          if (v > best) best = v, arg = i;
        }
        next[j] = best + std::log(b[j]);
        back[j] = static_cast<std::uint8_t>(arg);
      }
      for (int j = 0; j < n; ++j) score[j] = next[j];
    }
    int state = 0;
    for (int j = 1; j < n; ++j) {
      if (score[j] > score[state]) state = j;
    }
    for (int t = length - 1; t >= 0; --t) {
      path_[t] = static_cast<std::uint8_t>(state);
      if (t > 0) state = back_[static_cast<std::size_t>(t) * MaxStates + state];
    }
  }

  // ---- Contact model (eq. 17) -------------------------------------------------------------

  void fit_contact(const Sequences& seqs, const TrainOptions& o, TrainedSkill<ForceDim, MaxStates>& out) {
    for (int d = 0; d < seqs.count; ++d) series_start_[d] = seqs.data[d][0].data();
    for (int k = 0; k < ForceDim; ++k) {
      const ScalarSeries series{series_start_.data(), seqs.length.data(), seqs.count, ObsDim, Layout::force + k};
      out.contact_fit[k] = fit_contact_mixture(series, o.contact);
      out.contact[k] = out.contact_fit[k].mixture;
    }
  }

  static void report(const TrainOptions& o, int iteration, double ll, double objective, double change) {
    if (o.progress) o.progress(o.progress_context, IterationReport{iteration, ll, objective, change});
  }

  // Workspace (all fixed capacity).
  Obs prior_scale_ = Obs::Zero();
  double prior_weight_ = 1;
  double log_prior_ = 0;
  double final_mass_ = 1;
  std::array<Mat<double, ObsDim, ObsDim>, MaxStates> chol_{};
  std::array<double, MaxStates> log_norm_{};
  std::array<Obs, MaxStates> mean_{};
  std::array<Obs, MaxStates> reference_{};
  std::array<int, MaxStates> support_{};
  std::array<bool, MaxStates> live_{};
  std::array<bool, MaxStates> beta_live_{};
  std::array<double, MaxStates * MaxDuration> duration_{};
  std::array<double, MaxStates * MaxDuration> alpha_{};
  std::array<double, MaxStates * MaxDuration> beta_{};
  std::array<double, MaxStates * MaxDuration> duration_weight_{};
  std::array<double, static_cast<std::size_t>(MaxStates) * MaxSamples> emission_{};
  std::array<double, MaxSamples> emission_shift_{};
  std::array<double, MaxSamples> scale_{};
  std::array<double, static_cast<std::size_t>(MaxStates) * MaxSamples> alpha_end_{};
  std::array<double, static_cast<std::size_t>(MaxStates) * MaxSamples> start_{};
  std::array<double, static_cast<std::size_t>(MaxStates) * MaxSamples> start_post_{};
  std::array<double, static_cast<std::size_t>(MaxStates) * MaxSamples> end_post_{};
  std::array<std::uint8_t, static_cast<std::size_t>(MaxStates) * MaxSamples> back_{};
  std::array<std::uint8_t, MaxSamples> path_{};
  std::array<double, MaxStates> weight_{};
  std::array<Obs, MaxStates> first_{};
  std::array<Mat<double, ObsDim, ObsDim>, MaxStates> second_{};
  Mat<double, MaxStates, MaxStates> transition_count_ = Mat<double, MaxStates, MaxStates>::Zero();
  Vec<double, MaxStates> initial_count_ = Vec<double, MaxStates>::Zero();
  Mat<double, MaxStates, MaxStates> hmm_transition_ = Mat<double, MaxStates, MaxStates>::Zero();
  Vec<double, MaxStates> hmm_initial_ = Vec<double, MaxStates>::Zero();
  std::array<const double*, MaxDemos> series_start_{};
};

// Controller ranges written into the model (eq. 14, 20). Paper defaults.
struct ControllerRanges {
  Vec<double, 6> stiffness_min = Vec<double, 6>::Zero();
  Vec<double, 6> stiffness_max = (Vec<double, 6>() << 2000, 2000, 2000, 200, 200, 200).finished();
  Vec<double, 6> damping = Vec<double, 6>::Constant(0.7);
};

// Copies a trained skill into the model type the core runs; eta from eq. 19. Returns false
// when Spec::N differs from the trained number of states or t_max exceeds Spec::TMax.
template <class Spec, int MaxStates>
bool export_model(const TrainedSkill<Spec::ForceDim, MaxStates>& skill, double period, const ControllerRanges& ranges,
                  Model<Spec>& m) {
  using Scalar = typename Spec::Scalar;
  constexpr int N = Spec::N;
  constexpr int F = Spec::ForceDim;
  const auto& h = skill.hsmm;
  if (h.states != N || h.t_max > Spec::TMax || h.t_max < 1) return false;
  m.period = static_cast<Scalar>(period);
  m.t_max = h.t_max;
  for (int i = 0; i < N; ++i) {
    m.initial(i) = static_cast<Scalar>(h.initial(i));
    for (int j = 0; j < N; ++j) m.transition(i, j) = static_cast<Scalar>(h.transition(i, j));
    m.mean.col(i) = h.mean[i].template cast<Scalar>();
    m.covariance[i] = h.covariance[i].template cast<Scalar>();
    m.duration_mean(i) = static_cast<Scalar>(h.duration_mean(i));
    m.duration_variance(i) = static_cast<Scalar>(h.duration_variance(i));
  }
  for (int k = 0; k < F; ++k) {
    m.contact[k].phi = static_cast<Scalar>(skill.contact[k].phi);
    m.contact[k].rate = static_cast<Scalar>(skill.contact[k].rate);
    m.contact[k].mean = static_cast<Scalar>(skill.contact[k].mean);
    m.contact[k].stddev = static_cast<Scalar>(skill.contact[k].stddev);
    for (int i = 0; i < N; ++i) {
      const double mu_f = std::fabs(h.mean[i](ObservationLayout<F>::force + k));
      m.contact_probability(k, i) = static_cast<Scalar>(skill.contact[k].contact_probability(mu_f));  // eq. 19
    }
  }
  m.stiffness_min = ranges.stiffness_min.template cast<Scalar>();
  m.stiffness_max = ranges.stiffness_max.template cast<Scalar>();
  m.damping = ranges.damping.template cast<Scalar>();
  return true;
}

}  // namespace incontact::learn
