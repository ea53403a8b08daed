// Test data for the learning tests: sequences drawn from a known HSMM with the project's
// seeded generator (incontact/random.hpp).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>

#include "incontact/learn/hsmm_train.hpp"
#include "incontact/random.hpp"

namespace incontact::learn::test {

// A known left-to-right (or branching) HSMM with diagonal covariances over the 17- or 20-dim z.
template <int ObsDim, int MaxStates>
struct TrueHsmm {
  int states = 0;
  std::array<Vec<double, ObsDim>, MaxStates> mean{};
  std::array<Vec<double, ObsDim>, MaxStates> stddev{};
  std::array<double, MaxStates> duration_mean{};
  std::array<double, MaxStates> duration_stddev{};
  Mat<double, MaxStates, MaxStates> transition = Mat<double, MaxStates, MaxStates>::Zero();
  int first = 0;
};

// States with well separated means (spacing `separation` in units of the noise).
template <int ObsDim, int MaxStates>
TrueHsmm<ObsDim, MaxStates> make_left_to_right(int states, std::uint64_t seed, double separation = 6.0,
                                               double duration = 40.0, double duration_stddev = 4.0) {
  Random rng(seed);
  TrueHsmm<ObsDim, MaxStates> h;
  h.states = states;
  for (int i = 0; i < states; ++i) {
    for (int k = 0; k < ObsDim; ++k) {
      h.stddev[i](k) = 0.05 + 0.05 * rng.uniform();
      h.mean[i](k) = separation * 0.1 * (i + rng.uniform()) * (k % 2 ? 1.0 : -1.0) + 0.2 * rng.normal();
    }
    h.duration_mean[i] = duration * (0.75 + 0.5 * rng.uniform());
    h.duration_stddev[i] = duration_stddev;
    if (i + 1 < states) h.transition(i, i + 1) = 1.0;
  }
  return h;
}

// Draws one sequence into z (capacity `capacity`), returns its length. The sequence visits
// the states from `first` following the transitions until a state without successors ends.
template <int ObsDim, int MaxStates>
int draw_sequence(const TrueHsmm<ObsDim, MaxStates>& h, Random& rng, Vec<double, ObsDim>* z, int capacity) {
  int t = 0;
  int state = h.first;
  for (int segment = 0; segment < 10 * MaxStates; ++segment) {
    int d = static_cast<int>(std::lround(h.duration_mean[state] + h.duration_stddev[state] * rng.normal()));
    if (d < 1) d = 1;
    for (int k = 0; k < d && t < capacity; ++k, ++t) {
      for (int c = 0; c < ObsDim; ++c) z[t](c) = h.mean[state](c) + h.stddev[state](c) * rng.normal();
    }
    double row = 0;
    for (int j = 0; j < h.states; ++j) row += h.transition(state, j);
    if (row == 0) break;
    double u = rng.uniform() * row;
    int next = h.states - 1;
    for (int j = 0; j < h.states; ++j) {
      if (h.transition(state, j) == 0) continue;
      if (u < h.transition(state, j)) {
        next = j;
        break;
      }
      u -= h.transition(state, j);
      next = j;
    }
    state = next;
  }
  return t;
}

// Storage for D sequences of up to MaxSamples samples.
template <int ObsDim, int MaxDemos, int MaxSamples>
struct SyntheticSet {
  std::array<Vec<double, ObsDim>, static_cast<std::size_t>(MaxDemos) * MaxSamples> z;
  SequenceList<ObsDim, MaxDemos> list;
};

template <int ObsDim, int MaxStates, int MaxDemos, int MaxSamples>
std::unique_ptr<SyntheticSet<ObsDim, MaxDemos, MaxSamples>> draw_set(const TrueHsmm<ObsDim, MaxStates>& h, int demos,
                                                                     std::uint64_t seed) {
  auto set = std::make_unique<SyntheticSet<ObsDim, MaxDemos, MaxSamples>>();
  Random rng(seed);
  set->list.count = demos;
  for (int d = 0; d < demos; ++d) {
    Vec<double, ObsDim>* z = &set->z[static_cast<std::size_t>(d) * MaxSamples];
    set->list.length[d] = draw_sequence(h, rng, z, MaxSamples);
    set->list.data[d] = z;
  }
  return set;
}

// Records every progress report (no heap: fixed capacity).
struct ProgressLog {
  static constexpr int kCapacity = 512;
  std::array<IterationReport, kCapacity> entries{};
  int count = 0;
  static void record(void* context, const IterationReport& r) {
    auto* log = static_cast<ProgressLog*>(context);
    if (log->count < kCapacity) log->entries[log->count++] = r;
  }
};

}  // namespace incontact::learn::test
