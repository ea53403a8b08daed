// Initialisation of HSMM training: equal time bins per demonstration (k-bins), the Gaussians
// and durations of each bin, left-to-right (or uniform) pi and A (docs/training.md).
#pragma once

#include "incontact/learn/train_types.hpp"
#include "incontact/learn/train_workspace.hpp"

namespace incontact::learn {

// The k-bins state of sample t of a demonstration of `length` samples.
inline int kbins_state(int t, int length, int states) {
  return static_cast<int>((static_cast<long>(t) * states) / length);
}

// The initial model p: equal time bins per demonstration (k-bins).
template <class W>
void kbins_init(W& w, const typename W::Sequences& seqs, const TrainOptions& o, typename W::Params& p) {
  using Params = typename W::Params;
  constexpr int MaxStates = W::MaxStates;
  const int n = o.states;
  int longest = 0;
  for (int d = 0; d < seqs.count; ++d) longest = seqs.length[d] > longest ? seqs.length[d] : longest;
  p = Params{};
  p.states = n;
  p.t_max = t_max_for(longest, o);
  w.reset_accumulators(n);
  for (int j = 0; j < n; ++j) w.reference[j] = seqs.data[0][0];
  double length_sum[MaxStates] = {};
  double length_sq[MaxStates] = {};
  for (int d = 0; d < seqs.count; ++d) {
    const int len = seqs.length[d];
    for (int t = 0; t < len; ++t) w.add_sample(kbins_state(t, len, n), seqs.data[d][t], 1.0);
    for (int j = 0; j < n; ++j) {
      const int begin = static_cast<int>((static_cast<long>(j) * len + n - 1) / n);
      const int end = static_cast<int>((static_cast<long>(j + 1) * len + n - 1) / n);
      const double l = end - begin;
      length_sum[j] += l;
      length_sq[j] += l * l;
    }
  }
  w.gaussian_mstep(p);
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


}  // namespace incontact::learn
