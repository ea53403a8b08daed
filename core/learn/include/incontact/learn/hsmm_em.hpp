// Explicit-duration EM for an HSMM (Yu 2010; Racca et al., IROS 2016, eq. 1-5): forward-
// backward over the residual-duration variables, normalised per step, the first segment
// starting at t = 1 and the last one ending at T (docs/training.md); the M-step of pi, A, the
// Gaussians over z and the Gaussian durations. Works in a TrainWorkspace (train_workspace.hpp).
#pragma once

#include <cmath>
#include <cstddef>

#include "incontact/learn/duration_fit.hpp"
#include "incontact/learn/train_types.hpp"
#include "incontact/learn/train_workspace.hpp"

namespace incontact::learn {

// alpha(j, d): state j at t with d steps left including t (d = 1: its segment ends at t).
// Stores the per-step scale c_t, alpha(j, 1) and the segment-start mass S_t(j).
// Rows known to be all zero (a state unreachable so far, or whose emission underflowed to
// exactly 0) are skipped: adding exact zeros changes no sum, so this is bit-identical to the
// full loops and much faster on left-to-right models.
template <class W>
bool hsmm_forward(W& w, int length, const typename W::Params& p, double& log_likelihood) {
  constexpr int MaxStates = W::MaxStates, MaxDuration = W::MaxDuration;
  const int n = p.states;
  for (int j = 0; j < n; ++j) w.live[j] = false;
  double log_sum = 0;
  for (int t = 0; t < length; ++t) {
    double* start = &w.start[static_cast<std::size_t>(t) * MaxStates];
    const double* end_prev = t > 0 ? &w.alpha_end[static_cast<std::size_t>(t - 1) * MaxStates] : nullptr;
    for (int j = 0; j < n; ++j) {
      double s = 0;
      if (t == 0) {
        s = p.initial(j);
      } else {
        for (int i = 0; i < n; ++i) s += end_prev[i] * p.transition(i, j);
      }
      start[j] = s;
    }
    // The residual-duration rows before the emission: a segment starting now, or one running on.
    bool reachable[MaxStates];
    for (int j = 0; j < n; ++j) {
      double* a = &w.alpha[j * MaxDuration];
      const double* pd = &w.duration[j * MaxDuration];
      const int last = w.support[j];
      const double sj = start[j];
      bool mass = false;
      if (!w.live[j] && sj == 0) {
        // nothing
      } else if (!w.live[j]) {
        for (int d = 0; d < last; ++d) mass |= (a[d] = sj * pd[d]) > 0;
      } else {
        for (int d = 0; d + 1 < last; ++d) mass |= (a[d] = sj * pd[d] + a[d + 1]) > 0;
        mass |= (a[last - 1] = sj * pd[last - 1]) > 0;
      }
      reachable[j] = mass;
    }
    w.scale_emissions(t, n, reachable);
    const double* b = &w.emission[static_cast<std::size_t>(t) * MaxStates];
    double total = 0;
    for (int j = 0; j < n; ++j) {
      double* a = &w.alpha[j * MaxDuration];
      const double bj = b[j];
      if (bj == 0 || (!w.live[j] && start[j] == 0)) {
        w.live[j] = false;
        continue;
      }
      for (int d = 0; d < w.support[j]; ++d) {
        a[d] *= bj;
        total += a[d];
      }
      w.live[j] = true;
    }
    if (!(total > 0) || !std::isfinite(total)) {
      w.failed_step = t;
      return false;
    }
    const double inv = 1 / total;
    double* end = &w.alpha_end[static_cast<std::size_t>(t) * MaxStates];
    for (int j = 0; j < n; ++j) {
      if (!w.live[j]) {
        end[j] = 0;
        continue;
      }
      double* a = &w.alpha[j * MaxDuration];
      for (int d = 0; d < w.support[j]; ++d) a[d] *= inv;
      end[j] = a[0];
    }
    w.scale[t] = total;
    log_sum += std::log(total) + w.emission_shift[t];
  }
  double z = 0;
  for (int j = 0; j < n; ++j) z += w.alpha_end[static_cast<std::size_t>(length - 1) * MaxStates + j];
  if (!(z > 0)) {
    w.failed_step = length;  // no segment ends at the last sample
    return false;
  }
  w.final_mass = z;
  log_likelihood = log_sum + std::log(z);
  return true;
}

// Backward pass; accumulates the expected counts of the M-step (durations, transitions,
// initial states) and the Gaussians' statistics from the occupancies.
template <class W>
void hsmm_backward(W& w, const typename W::Obs* z, int length, const typename W::Params& p) {
  constexpr int MaxStates = W::MaxStates, MaxDuration = W::MaxDuration;
  const int n = p.states;
  const double inv_z = 1 / w.final_mass;
  for (int j = 0; j < n; ++j) {
    double* bt = &w.beta[j * MaxDuration];
    for (int d = 0; d < w.support[j]; ++d) bt[d] = 0;
    bt[0] = 1;
    w.beta_live[j] = true;
    w.end_post[static_cast<std::size_t>(length - 1) * MaxStates + j] =
        w.alpha_end[static_cast<std::size_t>(length - 1) * MaxStates + j] * inv_z;
  }
  double segment[MaxStates];  // P(z_t.. | a segment of j starts at t), scaled
  for (int t = length - 1; t >= 0; --t) {
    const double* b = &w.emission[static_cast<std::size_t>(t) * MaxStates];
    const double* start = &w.start[static_cast<std::size_t>(t) * MaxStates];
    const double inv_c = 1 / w.scale[t];
    double* start_post = &w.start_post[static_cast<std::size_t>(t) * MaxStates];
    for (int j = 0; j < n; ++j) {
      const double bj = b[j] * inv_c;
      const double* pd = &w.duration[j * MaxDuration];
      const double* bt = &w.beta[j * MaxDuration];
      double* counts = &w.duration_weight[j * MaxDuration];
      const double starts = start[j] * bj * inv_z;
      double sum = 0;
      if (!w.beta_live[j] || bj == 0) {
        // the row is zero: sum = 0, no counts
      } else if (starts == 0) {
        for (int d = 0; d < w.support[j]; ++d) sum += pd[d] * bt[d];
      } else {
        for (int d = 0; d < w.support[j]; ++d) {
          const double term = pd[d] * bt[d];
          sum += term;
          counts[d] += starts * term;
        }
      }
      segment[j] = std::fmin(bj * sum, W::kBetaMax);
      start_post[j] = start[j] * segment[j] * inv_z;
    }
    if (t == 0) {
      for (int j = 0; j < n; ++j) w.initial_count(j) += start_post[j];
      break;
    }
    const double* end_prev = &w.alpha_end[static_cast<std::size_t>(t - 1) * MaxStates];
    for (int i = 0; i < n; ++i) {
      const double e = end_prev[i] * inv_z;
      for (int j = 0; j < n; ++j) w.transition_count(i, j) += e * p.transition(i, j) * segment[j];
    }
    double* end_post = &w.end_post[static_cast<std::size_t>(t - 1) * MaxStates];
    for (int j = 0; j < n; ++j) {
      const double bj = b[j] * inv_c;
      double* bt = &w.beta[j * MaxDuration];
      double s = 0;
      for (int i = 0; i < n; ++i) s += p.transition(j, i) * segment[i];
      s = std::fmin(s, W::kBetaMax);
      if (w.beta_live[j] && bj != 0) {
        for (int d = w.support[j] - 1; d >= 1; --d) bt[d] = std::fmin(bt[d - 1] * bj, W::kBetaMax);
      } else if (s != 0) {
        for (int d = w.support[j] - 1; d >= 1; --d) bt[d] = 0;
      }
      w.beta_live[j] = (w.beta_live[j] && bj != 0) || s != 0;
      bt[0] = s;
      end_post[j] = end_prev[j] * s * inv_z;
    }
  }
  // Occupancy: segments started so far minus segments ended before t.
  double running[MaxStates] = {};
  for (int t = 0; t < length; ++t) {
    const double* start_post = &w.start_post[static_cast<std::size_t>(t) * MaxStates];
    const double* end_post = &w.end_post[static_cast<std::size_t>(t) * MaxStates];
    for (int j = 0; j < n; ++j) {
      running[j] += start_post[j];
      const double g = running[j] > 0 ? running[j] : 0.0;
      if (g > 0) w.add_sample(j, z[t], g);
      running[j] -= end_post[j];
    }
  }
}

template <class W>
void hsmm_mstep(W& w, const TrainOptions& o, typename W::Params& p, int demos) {
  constexpr int MaxDuration = W::MaxDuration;
  const int n = p.states;
  w.gaussian_mstep(p);
  w.transitions_from_counts(p.transition, n);
  for (int i = 0; i < n; ++i) p.transition(i, i) = 0;
  for (int j = 0; j < n; ++j) p.initial(j) = w.initial_count(j) / demos;
  const double total = p.initial.head(n).sum();
  for (int j = 0; j < n; ++j) p.initial(j) /= total;
  DurationLimits limits = o.duration_limits;
  if (limits.mean_max > p.t_max) limits.mean_max = p.t_max;
  for (int j = 0; j < n; ++j) {
    double mean = p.duration_mean(j), var = p.duration_variance(j);
    fit_duration(&w.duration_weight[j * MaxDuration], p.t_max, limits, mean, var);
    const double cap = limits.relative_sd_max * mean;  // the spread cap, also where the fit kept its start
    if (var > cap * cap) var = cap * cap > limits.variance_min ? cap * cap : limits.variance_min;
    p.duration_mean(j) = mean;
    p.duration_variance(j) = var;
  }
}

// EM cannot lower the objective, nor make a demonstration impossible; rounding at the limits of
// double precision can (backward variables at kBetaMax; duration tables whose Gaussian tails
// underflow to exactly 0 where a long demonstration needs them): the step is not taken,
// training ends at the parameters before it (objective_fell: the fall, infinite when a
// demonstration became impossible).
template <class W>
TrainSummary keep_previous(W& w, TrainSummary s, typename W::Params& p, double lower) {
  p = w.previous_params;
  s.objective_fell = s.objective - lower;
  return s;
}

template <class W>
TrainSummary run_hsmm_em(W& w, const typename W::Sequences& seqs, const TrainOptions& o, typename W::Params& p) {
  TrainSummary s;
  double previous = 0;
  for (int iteration = 0; iteration <= o.max_iterations; ++iteration) {
    if (!w.prepare(p)) {
      s.error = TrainError::covariance_not_positive_definite;
      return s;
    }
    w.reset_accumulators(p.states);
    for (int j = 0; j < p.states; ++j) w.reference[j] = p.mean[j];
    double ll = 0;
    for (int d = 0; d < seqs.count; ++d) {
      w.emissions(seqs.data[d], seqs.length[d], p.states);
      double ll_d = 0;
      if (!hsmm_forward(w, seqs.length[d], p, ll_d)) {
        if (iteration > 0) return keep_previous(w, s, p, -kInfinity);  // the step made a demonstration impossible
        s.error = TrainError::zero_likelihood;
        s.demo = d;
        s.step = w.failed_step;
        return s;
      }
      ll += ll_d;
      hsmm_backward(w, seqs.data[d], seqs.length[d], p);
    }
    const double objective = ll + w.log_prior;
    const double change = iteration == 0 ? 0.0 : (objective - previous) / std::fabs(previous);
    report_iteration(o, iteration, ll, objective, change);
    if (iteration > 0 && std::fabs(change) < o.tolerance) {
      s.log_likelihood = ll;
      s.objective = objective;
      s.iterations = iteration;
      s.converged = true;
      return s;
    }
    if (iteration > 0 && change < 0) return keep_previous(w, s, p, objective);
    s.log_likelihood = ll;
    s.objective = objective;
    s.iterations = iteration;
    if (iteration == o.max_iterations) return s;
    previous = objective;
    w.previous_params = p;
    hsmm_mstep(w, o, p, seqs.count);
  }
  return s;
}

// log p(O_1..O_D | p) under the HSMM (forward pass only). error/demo report a failure.
template <class W>
double hsmm_log_likelihood(W& w, const typename W::Sequences& seqs, const typename W::Params& p, TrainError& error,
                           int& demo) {
  error = TrainError::none;
  demo = -1;
  if (!w.prepare(p)) {
    error = TrainError::covariance_not_positive_definite;
    return -kInfinity;
  }
  double total = 0;
  for (int d = 0; d < seqs.count; ++d) {
    w.emissions(seqs.data[d], seqs.length[d], p.states);
    double ll = 0;
    if (!hsmm_forward(w, seqs.length[d], p, ll)) {
      error = TrainError::zero_likelihood;
      demo = d;
      return -kInfinity;
    }
    total += ll;
  }
  return total;
}

}  // namespace incontact::learn
