// bench_step: ns per control step over N and t_max, float and double; at N = 15, t_max = 108
// the ratio against literal eq. 8 and against the step's arithmetic floor, measured in the
// same run; sizeof the controller (its whole memory).
#include <benchmark/benchmark.h>

#include <cstdio>

#include "incontact/pose_likelihood.hpp"
#include "incontact/skill_controller.hpp"
#include "literal_eq8_stream.hpp"
#include "random_model.hpp"

namespace incontact {
namespace {

template <class Spec>
struct Fixture {
  Model<Spec> model;
  std::vector<Pose<typename Spec::Scalar>> poses;
  Fixture() {
    Random rng(Spec::N * 1000 + Spec::TMax);
    model = test::random_model<Spec>(rng, Spec::TMax);
    for (const auto& z : test::random_poses<Spec>(rng, model, 4096)) {
      Pose<typename Spec::Scalar> p;
      p.position = z.template head<3>();
      p.orientation = z.template tail<4>().normalized();
      poses.push_back(p);
    }
  }
};

template <class Spec>
void BM_Step(benchmark::State& state) {
  static Fixture<Spec> f;
  static SkillController<Spec> c;
  c.load(f.model);
  c.reset(f.poses[0]);
  std::size_t k = 0;
  for (auto _ : state) {
    SkillStep<Spec> out = c.step(f.poses[k++ & 4095]);
    benchmark::DoNotOptimize(out);
  }
  state.counters["sizeof_controller_B"] = static_cast<double>(sizeof(SkillController<Spec>));
}

// The floor: the arithmetic no implementation of the default step can avoid, as plain loops
// over the same data: N pose Mahalanobis distances (7 x 7 triangular) and exps, A^T alpha, one
// multiply-add per entry of the N x t_max duration table, the N distances of the regression's
// input [x; q*] (the defaults regress at q* with offsets bounded by those distances) and the
// GMR gains (eq. 9-11).
template <class Spec>
void BM_Floor(benchmark::State& state) {
  using Scalar = typename Spec::Scalar;
  constexpr int N = Spec::N;
  constexpr int F = Spec::ForceDim;
  static Fixture<Spec> f;
  static PreparedModel<Spec> p;
  prepare(f.model, p);
  static Mat<Scalar, Spec::TMax, N> table = Mat<Scalar, Spec::TMax, N>::Zero();
  static Vec<Scalar, N> alpha = Vec<Scalar, N>::Constant(Scalar(1) / N);
  Vec<Scalar, kPoseDim> z, input;
  z << f.poses[0].position, f.poses[0].orientation;
  input << f.poses[0].position, f.poses[1].orientation;
  for (auto _ : state) {
    Scalar out[N], bound[N];
    for (int i = 0; i < N; ++i) {  // likelihoods
      Scalar acc = Scalar(0);
      for (int r = 0; r < kPoseDim; ++r) {
        Scalar y = z(r) - p.pose_mean(r, i);
        for (int c = 0; c < r; ++c) y -= p.pose_cholesky[i](r, c) * z(c);
        acc += y * y;
      }
      out[i] = std::exp(-acc);
    }
    for (int i = 0; i < N; ++i) {  // the input's distances
      Scalar acc = Scalar(0);
      for (int r = 0; r < kPoseDim; ++r) {
        Scalar y = input(r) - p.pose_mean(r, i);
        for (int c = 0; c < r; ++c) y -= p.pose_cholesky[i](r, c) * input(c);
        acc += y * y;
      }
      bound[i] = acc;
    }
    benchmark::DoNotOptimize(bound);
    for (int i = 0; i < N; ++i) {  // transitions and the table
      Scalar b = Scalar(0);
      for (int j = 0; j < N; ++j) b += p.transition(j, i) * alpha(j);
      for (int r = 0; r + 1 < Spec::TMax; ++r) table(r, i) = out[i] * (b * p.duration_pmf(r, i) + table(r + 1, i));
    }
    Scalar g = Scalar(0);  // GMR gains
    for (int i = 0; i < N; ++i) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) g += p.gain_velocity_position[i](r, c) * z(c) + p.gain_force_position[i](r % F, c) * z(c);
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) g += p.gain_rate_orientation[i](r, c) * z(3 + c);
      for (int r = 0; r < F; ++r)
        for (int c = 0; c < 4; ++c) g += p.gain_force_orientation[i](r, c) * z(3 + c);
    }
    benchmark::DoNotOptimize(g);
    benchmark::DoNotOptimize(table.data());
    benchmark::ClobberMemory();
  }
}

template <class Spec>
void BM_LiteralEq8(benchmark::State& state) {
  static Fixture<Spec> f;
  static PreparedModel<Spec> p;
  prepare(f.model, p);
  std::vector<Vec<typename Spec::Scalar, Spec::N>> log_q;
  for (const auto& pose : f.poses) {
    Vec<typename Spec::Scalar, kPoseDim> z;
    z << pose.position, pose.orientation;
    log_q.push_back(pose_likelihood(p, z).log_q);
  }
  test::LiteralEq8<Spec> literal(p);
  // Warm up past t_max so that every step sums over full-length segments.
  std::size_t k = 0;
  for (; k < static_cast<std::size_t>(Spec::TMax) + 1; ++k) literal.step(log_q[k]);
  for (auto _ : state) {
    benchmark::DoNotOptimize(literal.step(log_q[k++ % log_q.size()]).data());
  }
}

#define INCONTACT_STEP(S, N, T) BENCHMARK_TEMPLATE(BM_Step, SkillSpec<S, N, T>)->Name("step/" #S "/N=" #N "/t_max=" #T);
#define INCONTACT_GRID(S)                                                                          \
  INCONTACT_STEP(S, 5, 50) INCONTACT_STEP(S, 5, 108) INCONTACT_STEP(S, 5, 500)                     \
  INCONTACT_STEP(S, 10, 50) INCONTACT_STEP(S, 10, 108) INCONTACT_STEP(S, 10, 500)                  \
  INCONTACT_STEP(S, 15, 50) INCONTACT_STEP(S, 15, 108) INCONTACT_STEP(S, 15, 500)                  \
  INCONTACT_STEP(S, 30, 50) INCONTACT_STEP(S, 30, 108) INCONTACT_STEP(S, 30, 500)
INCONTACT_GRID(float)
INCONTACT_GRID(double)
BENCHMARK_TEMPLATE(BM_Floor, SkillSpec<double, 15, 108>)->Name("floor/double/N=15/t_max=108");
BENCHMARK_TEMPLATE(BM_Floor, SkillSpec<float, 15, 108>)->Name("floor/float/N=15/t_max=108");
BENCHMARK_TEMPLATE(BM_LiteralEq8, SkillSpec<double, 15, 108>)->Name("literal_eq8/double/N=15/t_max=108")->MinTime(0.5);

// Ratios from this run's own figures, printed after the table.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      const std::string name = r.benchmark_name();
      if (name.rfind("step/double/N=15/t_max=108", 0) == 0) step_double_ = r.GetAdjustedCPUTime();
      if (name.rfind("step/float/N=15/t_max=108", 0) == 0) step_float_ = r.GetAdjustedCPUTime();
      if (name.rfind("floor/double", 0) == 0) floor_double_ = r.GetAdjustedCPUTime();
      if (name.rfind("floor/float", 0) == 0) floor_float_ = r.GetAdjustedCPUTime();
      if (name.rfind("literal_eq8", 0) == 0) literal_ = r.GetAdjustedCPUTime();
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nN = 15, t_max = 108, ratios of CPU times measured side by side in this run:\n");
    if (step_double_ > 0 && literal_ > 0) std::printf("  literal eq. 8 / step (double): %.0fx (target >= 100x)\n", literal_ / step_double_);
    if (step_double_ > 0 && floor_double_ > 0) std::printf("  step / arithmetic floor (double): %.2fx (target <= 2x)\n", step_double_ / floor_double_);
    if (step_float_ > 0 && floor_float_ > 0) std::printf("  step / arithmetic floor (float): %.2fx (target <= 2x)\n", step_float_ / floor_float_);
    std::printf("  sizeof(SkillController): float %zu B, double %zu B\n", sizeof(SkillController<SkillSpec<float, 15, 108>>),
                sizeof(SkillController<SkillSpec<double, 15, 108>>));
  }

 private:
  double step_double_ = 0, step_float_ = 0, floor_double_ = 0, floor_float_ = 0, literal_ = 0;
};

}  // namespace
}  // namespace incontact

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  incontact::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
