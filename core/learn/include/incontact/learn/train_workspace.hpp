// The one workspace HSMM training works in (all fixed capacity, no heap), and the steps every
// training stage shares: the covariance prior, the M-step's accumulators and Gaussian M-step,
// the per-model constants and the scaled emissions. The stages: kbins_init.hpp,
// hsmm_em.hpp, counted_durations.hpp; hsmm_train.hpp runs them.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "incontact/learn/duration_fit.hpp"
#include "incontact/learn/train_types.hpp"
#include "incontact/linalg.hpp"
#include "incontact/types.hpp"

namespace incontact::learn {

template <int ForceDim, int MaxStates_, int MaxDuration_, int MaxSamples_, int MaxDemos_>
struct TrainWorkspace {
  static constexpr int MaxStates = MaxStates_;
  static constexpr int MaxDuration = MaxDuration_;
  static constexpr int MaxSamples = MaxSamples_;
  static constexpr int MaxDemos = MaxDemos_;
  using Layout = ObservationLayout<ForceDim>;
  static constexpr int ObsDim = Layout::dim;
  using Obs = Vec<double, ObsDim>;
  using Params = HsmmParameters<ObsDim, MaxStates>;
  using Sequences = SequenceList<ObsDim, MaxDemos>;
  static_assert(MaxStates >= 1 && MaxStates <= 255, "states are decoded into bytes");
  static_assert(sizeof(Obs) == sizeof(double) * ObsDim, "observations are contiguous doubles");
  static constexpr double kLog2Pi = 1.8378770664093454836;
  // The backward variables' ceiling: P(future | state) / P(future | past) beyond it (a path the
  // forward pass gave less than 1e-280) is held there instead of overflowing to inf and NaN.
  static constexpr double kBetaMax = 1e280;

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
    prior_weight = o.covariance_prior_weight;
    for (int k = 0; k < ObsDim; ++k) {
      prior_scale(k) = o.covariance_prior_relative * var(k) + o.covariance_prior_absolute;
    }
    floor_active = o.floor.any();
    for (int k = 0; k < ObsDim; ++k) {
      double f = k < Layout::force + 3 ? o.floor.force : o.floor.torque;
      if (k < Layout::velocity) f = o.floor.position;
      else if (k < Layout::orientation) f = o.floor.velocity;
      else if (k < Layout::orientation_rate) f = o.floor.orientation;
      else if (k < Layout::force) f = o.floor.orientation_rate;
      floor_sd(k) = f > 0 ? f : 1e-300;
    }
  }

  // Sigma := the maximiser of the Gaussian likelihood subject to Sigma >= diag(floor^2): in the
  // space whitened by the floor, eigenvalues below 1 are raised to 1 (an exact constrained M-step).
  void apply_floor(Mat<double, ObsDim, ObsDim>& s) const {
    Mat<double, ObsDim, ObsDim> w, v;
    for (int c = 0; c < ObsDim; ++c)
      for (int r = 0; r < ObsDim; ++r) w(r, c) = s(r, c) / (floor_sd(r) * floor_sd(c));
    symmetric_eigen(w, v);  // w: the eigenvalues on its diagonal, v: the eigenvectors
    bool raised = false;
    for (int k = 0; k < ObsDim; ++k) {
      if (w(k, k) < 1) w(k, k) = 1, raised = true;
    }
    if (!raised) return;
    // s = D v diag(lambda) v^T D, in plain loops (Eigen's product of this size takes a
    // blocked path with a heap workspace).
    for (int c = 0; c < ObsDim; ++c) {
      for (int r = c; r < ObsDim; ++r) {
        double sum = 0;
        for (int k = 0; k < ObsDim; ++k) sum += v(r, k) * w(k, k) * v(c, k);
        s(r, c) = sum * floor_sd(r) * floor_sd(c);
        s(c, r) = s(r, c);
      }
    }
  }

  // Cyclic Jacobi rotations (no heap, bounded sweeps): a symmetric `a` becomes diagonal (its
  // eigenvalues), v collects the rotations (a's eigenvectors as columns).
  static void symmetric_eigen(Mat<double, ObsDim, ObsDim>& a, Mat<double, ObsDim, ObsDim>& v) {
    v.setIdentity();
    for (int sweep = 0; sweep < 60; ++sweep) {
      double off = 0, total = 0;
      for (int c = 0; c < ObsDim; ++c)
        for (int r = 0; r < ObsDim; ++r) (r == c ? total : off) += a(r, c) * a(r, c);
      if (!(off > 1e-30 * (total + off))) return;
      for (int p = 0; p < ObsDim - 1; ++p) {
        for (int q = p + 1; q < ObsDim; ++q) {
          if (a(p, q) == 0) continue;
          const double theta = (a(q, q) - a(p, p)) / (2 * a(p, q));
          const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
          const double c = 1 / std::sqrt(t * t + 1), sn = t * c;
          for (int k = 0; k < ObsDim; ++k) {  // a := J^T a J, columns then rows
            const double akp = a(k, p), akq = a(k, q);
            a(k, p) = c * akp - sn * akq;
            a(k, q) = sn * akp + c * akq;
          }
          for (int k = 0; k < ObsDim; ++k) {
            const double apk = a(p, k), aqk = a(q, k);
            a(p, k) = c * apk - sn * aqk;
            a(q, k) = sn * apk + c * aqk;
          }
          for (int k = 0; k < ObsDim; ++k) {
            const double vkp = v(k, p), vkq = v(k, q);
            v(k, p) = c * vkp - sn * vkq;
            v(k, q) = sn * vkp + c * vkq;
          }
        }
      }
    }
  }

  // ---- Accumulators of the M-step ----

  void reset_accumulators(int n) {
    for (int j = 0; j < n; ++j) {
      weight[j] = 0;
      first[j].setZero();
      second[j].setZero();
    }
    for (int k = 0; k < n * MaxDuration; ++k) duration_weight[k] = 0;
    transition_count.setZero();
    initial_count.setZero();
  }

  // Shifted sums (about reference, the previous mean) to avoid cancellation.
  void add_sample(int j, const Obs& z, double w) {
    const Obs y = z - reference[j];
    weight[j] += w;
    first[j] += w * y;
    for (int c = 0; c < ObsDim; ++c) {
      const double wy = w * y(c);
      for (int r = c; r < ObsDim; ++r) second[j](r, c) += wy * y(r);
    }
  }

  // Means and MAP covariances (S + nu Psi) / (n + nu); a state without weight keeps its
  // parameters (the objective does not depend on them).
  void gaussian_mstep(Params& p) {
    for (int j = 0; j < p.states; ++j) {
      const double n = weight[j];
      if (!(n > 1e-10)) continue;
      const Obs ybar = first[j] / n;
      Mat<double, ObsDim, ObsDim> s;
      for (int c = 0; c < ObsDim; ++c) {
        for (int r = c; r < ObsDim; ++r) {
          double v = second[j](r, c) - n * ybar(r) * ybar(c);
          if (r == c) v += prior_weight * prior_scale(r);
          v /= n + prior_weight;
          s(r, c) = v;
          s(c, r) = v;
        }
      }
      p.mean[j] = reference[j] + ybar;
      if (floor_active) apply_floor(s);
      p.covariance[j] = s;
    }
  }

  // Each row of transition_count normalised into `a`; a row without counts keeps its values.
  void transitions_from_counts(Mat<double, MaxStates, MaxStates>& a, int n) const {
    for (int i = 0; i < n; ++i) {
      double row = 0;
      for (int j = 0; j < n; ++j) row += transition_count(i, j);
      if (row > 1e-300) {
        for (int j = 0; j < n; ++j) a(i, j) = transition_count(i, j) / row;
      }
    }
  }

  // ---- Per-model constants and emissions ----

  bool prepare(const Params& p) {
    log_prior = 0;
    for (int j = 0; j < p.states; ++j) {
      state_mean[j] = p.mean[j];
      if (!cholesky_lower<double, ObsDim>(p.covariance[j], chol[j])) return false;
      const double log_det = log_determinant_from_cholesky<double, ObsDim>(chol[j]);
      log_norm[j] = -0.5 * (log_det + ObsDim * kLog2Pi);
      // tr(Psi Sigma^-1) from the diagonal of Sigma^-1 = ||L^-1 e_k||^2.
      double trace = 0;
      for (int k = 0; k < ObsDim; ++k) {
        Obs e = Obs::Zero();
        e(k) = 1;
        solve_lower_in_place<double, ObsDim>(chol[j], e);
        trace += prior_scale(k) * e.squaredNorm();
      }
      log_prior += -0.5 * prior_weight * (log_det + trace);
      duration_table(p.duration_mean(j), p.duration_variance(j), p.t_max, &duration[j * MaxDuration]);
      int last = p.t_max;
      while (last > 1 && duration[j * MaxDuration + last - 1] == 0) --last;
      support[j] = last;
    }
    return true;
  }

  // log b_j(z_t) into `emission`, m_t = max_j log b_j(z_t) into `emission_shift`. The forward
  // pass turns each row into b_hat(t, j) = exp(log b_j - m_t) (scale_emissions).
  void emissions(const Obs* z, int length, int n) {
    for (int t = 0; t < length; ++t) {
      double* row = &emission[static_cast<std::size_t>(t) * MaxStates];
      double max_log = -kInfinity;
      for (int j = 0; j < n; ++j) {
        Obs y = z[t] - state_mean[j];
        solve_lower_in_place<double, ObsDim>(chol[j], y);
        row[j] = log_norm[j] - 0.5 * y.squaredNorm();
        max_log = row[j] > max_log ? row[j] : max_log;
      }
      emission_shift[t] = max_log;
    }
  }

  // Row t of `emission` from log b to b_hat = exp(log b - m_t). m_t is the best state's log b,
  // unless the states that can hold mass at t (reachable[j]) all lie more than
  // kRescaleGap nats below it: then m_t is the best reachable state's, and the unreachable
  // states get b_hat = 0 (exact: no path reaches them, so they carry no mass either way).
  // Without the rescale, a sample thousands of nats from every reachable state underflows the
  // whole step to zero.
  static constexpr double kRescaleGap = 100;
  void scale_emissions(int t, int n, const bool* reachable) {
    double* row = &emission[static_cast<std::size_t>(t) * MaxStates];
    double best_reachable = -kInfinity;
    for (int j = 0; j < n; ++j) {
      if (reachable[j] && row[j] > best_reachable) best_reachable = row[j];
    }
    const bool rescale = best_reachable > -kInfinity && emission_shift[t] - best_reachable > kRescaleGap;
    if (rescale) emission_shift[t] = best_reachable;
    const double m = emission_shift[t];
    for (int j = 0; j < n; ++j) row[j] = rescale && !reachable[j] ? 0.0 : std::exp(row[j] - m);
  }

  // ---- The storage ----

  Obs prior_scale = Obs::Zero();
  Obs floor_sd = Obs::Ones();
  bool floor_active = false;
  double prior_weight = 1;
  double log_prior = 0;
  // Per-model constants: Cholesky factors, normalisers, means, duration tables and supports.
  std::array<Mat<double, ObsDim, ObsDim>, MaxStates> chol{};
  std::array<double, MaxStates> log_norm{};
  std::array<Obs, MaxStates> state_mean{};
  std::array<double, MaxStates * MaxDuration> duration{};
  std::array<int, MaxStates> support{};
  // Emissions of one demonstration, scaled per step.
  std::array<double, static_cast<std::size_t>(MaxStates) * MaxSamples> emission{};
  std::array<double, MaxSamples> emission_shift{};
  // Forward-backward of one demonstration: per-step scales, ends (the HMM's alphas), starts,
  // the posteriors of starts and ends, the residual-duration rows.
  std::array<double, MaxSamples> scale{};
  std::array<double, static_cast<std::size_t>(MaxStates) * MaxSamples> alpha_end{};
  std::array<double, static_cast<std::size_t>(MaxStates) * MaxSamples> start{};
  std::array<double, static_cast<std::size_t>(MaxStates) * MaxSamples> start_post{};
  std::array<double, static_cast<std::size_t>(MaxStates) * MaxSamples> end_post{};
  std::array<double, MaxStates * MaxDuration> alpha{};
  std::array<double, MaxStates * MaxDuration> beta{};
  std::array<bool, MaxStates> live{};
  std::array<bool, MaxStates> beta_live{};
  double final_mass = 1;
  int failed_step = -1;  // where the forward pass found no mass (hsmm_forward's false)
  Params previous_params{};  // the parameters before the last M-step (keep_previous)
  // The M-step's accumulators: shifted Gaussian sums about `reference`, expected durations,
  // transitions and initial states.
  std::array<Obs, MaxStates> reference{};
  std::array<double, MaxStates> weight{};
  std::array<Obs, MaxStates> first{};
  std::array<Mat<double, ObsDim, ObsDim>, MaxStates> second{};
  std::array<double, MaxStates * MaxDuration> duration_weight{};
  Mat<double, MaxStates, MaxStates> transition_count = Mat<double, MaxStates, MaxStates>::Zero();
  Vec<double, MaxStates> initial_count = Vec<double, MaxStates>::Zero();
  // Counted mode: the HMM with self-transitions and the Viterbi path.
  Mat<double, MaxStates, MaxStates> hmm_transition = Mat<double, MaxStates, MaxStates>::Zero();
  Vec<double, MaxStates> hmm_initial = Vec<double, MaxStates>::Zero();
  Mat<double, MaxStates, MaxStates> previous_hmm_transition = Mat<double, MaxStates, MaxStates>::Zero();
  Vec<double, MaxStates> previous_hmm_initial = Vec<double, MaxStates>::Zero();
  std::array<std::uint8_t, static_cast<std::size_t>(MaxStates) * MaxSamples> back{};
  std::array<std::uint8_t, MaxSamples> path{};
  // The contact fit's view of the force columns.
  std::array<const double*, MaxDemos> series_start{};
};

// One line of progress to the caller's callback, if any.
inline void report_iteration(const TrainOptions& o, int iteration, double ll, double objective, double change) {
  if (o.progress) o.progress(o.progress_context, IterationReport{iteration, ll, objective, change});
}

}  // namespace incontact::learn
