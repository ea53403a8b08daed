// Training an HSMM (eq. 1-5) from D demonstrations of different lengths, no alignment
// (docs/training.md, docs/method.md "Training"). The Trainer runs, in one workspace
// (train_workspace.hpp):
// - the k-bins initialisation (kbins_init.hpp), left-to-right by default;
// - DurationMode::em: explicit-duration EM (hsmm_em.hpp), or DurationMode::counted: what
//   pbdlib does (counted_durations.hpp);
// - the contact mixture per force axis (eq. 17, contact_em.hpp) and BIC for model selection.
// to_model.hpp turns the trained skill into the core's Model (eta per state, eq. 19).
// Caller-provided storage (the Trainer object holds the workspace), no heap, bounded loops.
#pragma once

#include <cmath>

#include "incontact/learn/contact_em.hpp"
#include "incontact/learn/counted_durations.hpp"
#include "incontact/learn/hsmm_em.hpp"
#include "incontact/learn/kbins_init.hpp"
#include "incontact/learn/to_model.hpp"
#include "incontact/learn/train_types.hpp"
#include "incontact/learn/train_workspace.hpp"

namespace incontact::learn {

template <int ForceDim, int MaxStates, int MaxDuration, int MaxSamples, int MaxDemos>
class Trainer {
 public:
  using Workspace = TrainWorkspace<ForceDim, MaxStates, MaxDuration, MaxSamples, MaxDemos>;
  using Layout = typename Workspace::Layout;
  static constexpr int ObsDim = Workspace::ObsDim;
  using Params = typename Workspace::Params;
  using Sequences = typename Workspace::Sequences;

  // Trains a skill from the sequences. The contact model is fitted whatever the mode.
  TrainSummary train(const Sequences& seqs, const TrainOptions& options, TrainedSkill<ForceDim, MaxStates>& out) {
    TrainSummary s = check(seqs, options);
    if (!s.ok()) return s;
    Params& p = out.hsmm;
    w_.prior_from_data(seqs, options);
    kbins_init(w_, seqs, options, p);
    if (options.durations == DurationMode::em) {
      s = run_hsmm_em(w_, seqs, options, p);
    } else {
      s = run_counted(w_, seqs, options, p);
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
    return hsmm_log_likelihood(w_, seqs, p, error, demo);
  }

 private:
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

  // The contact model (eq. 17) of each force axis over all demonstrations.
  void fit_contact(const Sequences& seqs, const TrainOptions& o, TrainedSkill<ForceDim, MaxStates>& out) {
    for (int d = 0; d < seqs.count; ++d) w_.series_start[d] = seqs.data[d][0].data();
    for (int k = 0; k < ForceDim; ++k) {
      const ScalarSeries series{w_.series_start.data(), seqs.length.data(), seqs.count, ObsDim, Layout::force + k};
      out.contact_fit[k] = fit_contact_mixture(series, k < 3 ? o.contact : o.contact_torque);
      out.contact[k] = out.contact_fit[k].mixture;
    }
  }

  Workspace w_;
};

}  // namespace incontact::learn
