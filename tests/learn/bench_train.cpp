// bench_train: D = 10 demonstrations of T = 800 samples, N = 15 states, 17-dimensional z
// (issue 4): seconds to convergence and per EM iteration, explicit-duration EM and the
// pbdlib-like counted mode, measured side by side. Prints figures, asserts nothing.
#include <benchmark/benchmark.h>

#include <memory>

#include "incontact/learn/hsmm_train.hpp"
#include "synthetic.hpp"

namespace incontact::learn {
namespace {

constexpr int kDim = ObservationLayout<3>::dim;
constexpr int kStates = 15;
constexpr int kDemos = 10;
constexpr int kSamples = 800;
using TrainerT = Trainer<3, kStates, 128, kSamples, kDemos>;
using Skill = TrainedSkill<3, kStates>;

// 15 states of ~53 steps: sequences of ~800 samples, cut or padded to exactly 800.
std::unique_ptr<test::SyntheticSet<kDim, kDemos, kSamples>> data() {
  const auto truth = test::make_left_to_right<kDim, kStates>(kStates, 1, 3.0, 53.3, 6.0);
  auto set = test::draw_set<kDim, kStates, kDemos, kSamples>(truth, kDemos, 2);
  for (int d = 0; d < kDemos; ++d) {
    auto* z = const_cast<Vec<double, kDim>*>(set->list.data[d]);
    for (int t = set->list.length[d]; t < kSamples; ++t) z[t] = z[t - 1];
    set->list.length[d] = kSamples;
  }
  return set;
}

void train(benchmark::State& state, DurationMode mode) {
  auto set = data();
  auto trainer = std::make_unique<TrainerT>();
  auto skill = std::make_unique<Skill>();
  TrainOptions o;
  o.states = kStates;
  o.durations = mode;
  TrainSummary s;
  for (auto _ : state) {
    s = trainer->train(set->list, o, *skill);
    double sink = s.log_likelihood;
    benchmark::DoNotOptimize(sink);
  }
  const double iterations = s.iterations > 0 ? s.iterations : 1;
  state.counters["em_iterations"] = iterations;
  state.counters["s_per_iteration"] =
      benchmark::Counter(iterations, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["converged"] = s.converged ? 1 : 0;
  state.counters["log_likelihood"] = s.log_likelihood;
  if (!s.ok()) state.SkipWithError(to_string(s.error));
}

void BM_TrainExplicitDurationEm(benchmark::State& state) { train(state, DurationMode::em); }
void BM_TrainCountedDurations(benchmark::State& state) { train(state, DurationMode::counted); }
BENCHMARK(BM_TrainExplicitDurationEm)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(1);
BENCHMARK(BM_TrainCountedDurations)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(1);

}  // namespace
}  // namespace incontact::learn

BENCHMARK_MAIN();
