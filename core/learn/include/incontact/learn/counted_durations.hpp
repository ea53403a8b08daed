// The counted (pbdlib-like) duration mode: HMM EM with self-transitions from the k-bins
// durations, then A, pi and the Gaussian durations counted from the Viterbi-decoded state
// sequences (docs/training.md). Works in a TrainWorkspace (train_workspace.hpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "incontact/learn/hsmm_em.hpp"
#include "incontact/learn/train_types.hpp"
#include "incontact/learn/train_workspace.hpp"

namespace incontact::learn {

template <class W>
bool hmm_forward_backward(W& w, const typename W::Obs* z, int length, int n, double& log_likelihood) {
  constexpr int MaxStates = W::MaxStates;
  double log_sum = 0;
  bool reachable[MaxStates];
  for (int t = 0; t < length; ++t) {
    double* a = &w.alpha_end[static_cast<std::size_t>(t) * MaxStates];
    for (int j = 0; j < n; ++j) {
      double s = 0;
      if (t == 0) {
        s = w.hmm_initial(j);
      } else {
        const double* prev = &w.alpha_end[static_cast<std::size_t>(t - 1) * MaxStates];
        for (int i = 0; i < n; ++i) s += prev[i] * w.hmm_transition(i, j);
      }
      a[j] = s;
      reachable[j] = s > 0;
    }
    w.scale_emissions(t, n, reachable);
    const double* b = &w.emission[static_cast<std::size_t>(t) * MaxStates];
    double total = 0;
    for (int j = 0; j < n; ++j) {
      a[j] *= b[j];
      total += a[j];
    }
    if (!(total > 0) || !std::isfinite(total)) {
      w.failed_step = t;
      return false;
    }
    for (int j = 0; j < n; ++j) a[j] /= total;
    w.scale[t] = total;
    log_sum += std::log(total) + w.emission_shift[t];
  }
  log_likelihood = log_sum;
  double beta[MaxStates];
  double next[MaxStates];
  for (int j = 0; j < n; ++j) beta[j] = 1;
  for (int t = length - 1; t >= 0; --t) {
    const double* a = &w.alpha_end[static_cast<std::size_t>(t) * MaxStates];
    for (int j = 0; j < n; ++j) {
      const double g = a[j] * beta[j];
      if (g > 0) w.add_sample(j, z[t], g);
      if (t == 0) w.initial_count(j) += g;
    }
    if (t == 0) break;
    const double* b = &w.emission[static_cast<std::size_t>(t) * MaxStates];
    const double* prev = &w.alpha_end[static_cast<std::size_t>(t - 1) * MaxStates];
    const double inv_c = 1 / w.scale[t];
    for (int j = 0; j < n; ++j) next[j] = std::fmin(b[j] * beta[j] * inv_c, W::kBetaMax);
    for (int i = 0; i < n; ++i) {
      double s = 0;
      for (int j = 0; j < n; ++j) {
        const double term = w.hmm_transition(i, j) * next[j];
        w.transition_count(i, j) += prev[i] * term;
        s += term;
      }
      beta[i] = s;
    }
  }
  return true;
}

template <class W>
void viterbi(W& w, int length, int n) {
  constexpr int MaxStates = W::MaxStates;
  double score[MaxStates];
  double next[MaxStates];
  for (int j = 0; j < n; ++j) {
    score[j] = std::log(w.hmm_initial(j)) + (w.emission[j] - w.emission_shift[0]);
  }
  for (int t = 1; t < length; ++t) {
    const double* log_b = &w.emission[static_cast<std::size_t>(t) * MaxStates];  // unscaled (emissions())
    std::uint8_t* back = &w.back[static_cast<std::size_t>(t) * MaxStates];
    for (int j = 0; j < n; ++j) {
      double best = -kInfinity;
      int arg = j;
      for (int i = 0; i < n; ++i) {
        const double v = score[i] + std::log(w.hmm_transition(i, j));
        if (v > best) best = v, arg = i;
      }
      next[j] = best + (log_b[j] - w.emission_shift[t]);
      back[j] = static_cast<std::uint8_t>(arg);
    }
    for (int j = 0; j < n; ++j) score[j] = next[j];
  }
  int state = 0;
  for (int j = 1; j < n; ++j) {
    if (score[j] > score[state]) state = j;
  }
  for (int t = length - 1; t >= 0; --t) {
    w.path[t] = static_cast<std::uint8_t>(state);
    if (t > 0) state = w.back[static_cast<std::size_t>(t) * MaxStates + state];
  }
}

template <class W>
TrainSummary run_counted(W& w, const typename W::Sequences& seqs, const TrainOptions& o, typename W::Params& p) {
  constexpr int MaxStates = W::MaxStates;
  TrainSummary s;
  const int n = p.states;
  // HMM transitions with self-loops from the k-bins durations: stay with 1 - 1/muD.
  w.hmm_transition.setZero();
  for (int j = 0; j < n; ++j) {
    const double leave = 1 / (p.duration_mean(j) > 1 ? p.duration_mean(j) : 1.0);
    if (o.left_to_right || n == 1) {
      w.hmm_transition(j, j) = j + 1 < n ? 1 - leave : 1.0;
      if (j + 1 < n) w.hmm_transition(j, j + 1) = leave;
    } else {
      w.hmm_transition(j, j) = 1 - leave;
      for (int i = 0; i < n; ++i) {
        if (i != j) w.hmm_transition(j, i) = leave / (n - 1);
      }
    }
  }
  w.hmm_initial = p.initial;
  double previous = 0;
  for (int iteration = 0; iteration <= o.max_iterations; ++iteration) {
    if (!w.prepare(p)) {
      s.error = TrainError::covariance_not_positive_definite;
      return s;
    }
    w.reset_accumulators(n);
    for (int j = 0; j < n; ++j) w.reference[j] = p.mean[j];
    double ll = 0;
    for (int d = 0; d < seqs.count; ++d) {
      w.emissions(seqs.data[d], seqs.length[d], n);
      double ll_d = 0;
      if (!hmm_forward_backward(w, seqs.data[d], seqs.length[d], n, ll_d)) {
        s.error = TrainError::zero_likelihood;
        s.demo = d;
        s.step = w.failed_step;
        return s;
      }
      ll += ll_d;
    }
    const double objective = ll + w.log_prior;
    const double change = iteration == 0 ? 0.0 : (objective - previous) / std::fabs(previous);
    report_iteration(o, iteration, ll, objective, change);
    if (iteration > 0 && std::fabs(change) >= o.tolerance && change < 0) {  // keep_previous (hsmm_em.hpp)
      p = w.previous_params;
      w.hmm_transition = w.previous_hmm_transition;
      w.hmm_initial = w.previous_hmm_initial;
      s.objective_fell = previous - objective;
      break;
    }
    s.iterations = iteration;
    if (iteration > 0 && std::fabs(change) < o.tolerance) {
      s.converged = true;
      break;
    }
    if (iteration == o.max_iterations) break;
    previous = objective;
    w.previous_params = p;
    w.previous_hmm_transition = w.hmm_transition;
    w.previous_hmm_initial = w.hmm_initial;
    w.gaussian_mstep(p);
    w.transitions_from_counts(w.hmm_transition, n);
    for (int j = 0; j < n; ++j) w.hmm_initial(j) = w.initial_count(j) / seqs.count;
  }
  // Decode and count: durations (moments of the run lengths), transitions, initial states.
  double run_sum[MaxStates] = {};
  double run_sq[MaxStates] = {};
  double runs[MaxStates] = {};
  Mat<double, MaxStates, MaxStates> changes = Mat<double, MaxStates, MaxStates>::Zero();
  Vec<double, MaxStates> first = Vec<double, MaxStates>::Zero();
  if (!w.prepare(p)) {
    s.error = TrainError::covariance_not_positive_definite;
    return s;
  }
  for (int d = 0; d < seqs.count; ++d) {
    const int len = seqs.length[d];
    w.emissions(seqs.data[d], len, n);
    viterbi(w, len, n);
    first(w.path[0]) += 1;
    int run = 1;
    for (int t = 1; t <= len; ++t) {
      if (t < len && w.path[t] == w.path[t - 1]) {
        ++run;
        continue;
      }
      const int j = w.path[t - 1];
      const double l = run < p.t_max ? run : p.t_max;  // durations live on 1..t_max
      run_sum[j] += l;
      run_sq[j] += l * l;
      runs[j] += 1;
      if (t < len) changes(j, w.path[t]) += 1;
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
  s.log_likelihood = hsmm_log_likelihood(w, seqs, p, error, demo);
  s.objective = s.log_likelihood + w.log_prior;
  s.error = error;
  s.demo = demo;
  return s;
}

}  // namespace incontact::learn
