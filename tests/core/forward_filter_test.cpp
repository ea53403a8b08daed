// The fast residual-duration filter against eq. 8 evaluated literally (tests/core/literal_eq8.hpp).
#include "incontact/forward_filter.hpp"

#include <gtest/gtest.h>

#include "incontact/pose_likelihood.hpp"
#include "literal_eq8.hpp"
#include "random_model.hpp"

namespace incontact {
namespace {

template <class Spec>
struct Case {
  PreparedModel<Spec> prepared;
  std::vector<std::vector<double>> log_q;
  std::vector<Vec<typename Spec::Scalar, Spec::N>> log_q_native;
};

template <class Spec>
Case<Spec> make_case(std::uint64_t seed, int t_max, int steps) {
  Random rng(seed);
  const Model<Spec> m = test::random_model<Spec>(rng, t_max);
  Case<Spec> c;
  EXPECT_TRUE(prepare(m, c.prepared).ok());
  for (const auto& pose : test::random_poses<Spec>(rng, m, steps)) {
    const auto lik = pose_likelihood(c.prepared, pose);
    c.log_q_native.push_back(lik.log_q);
    std::vector<double> row(Spec::N);
    for (int i = 0; i < Spec::N; ++i) row[i] = double(lik.log_q(i));
    c.log_q.push_back(row);
  }
  return c;
}

template <class Spec>
test::LiteralBelief reference(const Case<Spec>& c, InitialSegment initial) {
  const auto& p = c.prepared;
  std::vector<double> pi(Spec::N);
  std::vector<std::vector<double>> a(Spec::N, std::vector<double>(Spec::N));
  std::vector<std::vector<double>> pmf(p.t_max, std::vector<double>(Spec::N));
  for (int i = 0; i < Spec::N; ++i) {
    pi[i] = double(p.initial(i));
    for (int j = 0; j < Spec::N; ++j) a[j][i] = double(p.transition(j, i));
    for (int d = 0; d < p.t_max; ++d) pmf[d][i] = double(p.duration_pmf(d, i));
  }
  return test::literal_eq8(c.log_q, pi, a, pmf, p.t_max, initial);
}

// Largest relative error over all steps and states, entries below `floor` compared absolutely.
template <class Spec>
double worst_relative_error(const Case<Spec>& c, const test::LiteralBelief& ref, BeliefKind kind,
                            InitialSegment initial, double floor) {
  ForwardFilter<Spec> f;
  f.reset();
  double worst = 0;
  for (std::size_t t = 0; t < c.log_q_native.size(); ++t) {
    EXPECT_TRUE(f.update(c.prepared, c.log_q_native[t], initial));
    Vec<typename Spec::Scalar, Spec::N> h = Vec<typename Spec::Scalar, Spec::N>::Zero();
    EXPECT_TRUE(f.belief(kind, h));
    const auto& want = kind == BeliefKind::segment_end ? ref.segment_end[t] : ref.occupancy[t];
    for (int i = 0; i < Spec::N; ++i) {
      const double err = std::fabs(double(h(i)) - want[i]) / std::max(want[i], floor);
      worst = std::max(worst, err);
    }
  }
  return worst;
}

using D5 = SkillSpec<double, 5, 25>;
using D3 = SkillSpec<double, 3, 40, 6>;
using F5 = SkillSpec<float, 5, 25>;

TEST(ForwardFilter, MatchesLiteralEq8InDoubleForBothBeliefs) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto c = make_case<D5>(seed, 12 + static_cast<int>(seed), 70);
    for (InitialSegment initial : {InitialSegment::standard, InitialSegment::printed}) {
      const auto ref = reference(c, initial);
      EXPECT_LE(worst_relative_error(c, ref, BeliefKind::segment_end, initial, 1e-250), 1e-12) << "seed " << seed;
      EXPECT_LE(worst_relative_error(c, ref, BeliefKind::occupancy, initial, 1e-250), 1e-12) << "seed " << seed;
    }
  }
}

TEST(ForwardFilter, MatchesLiteralEq8WithWrenchAndLongDurations) {
  const auto c = make_case<D3>(42, 40, 90);
  const auto ref = reference(c, InitialSegment::standard);
  EXPECT_LE(worst_relative_error(c, ref, BeliefKind::segment_end, InitialSegment::standard, 1e-250), 1e-12);
  EXPECT_LE(worst_relative_error(c, ref, BeliefKind::occupancy, InitialSegment::standard, 1e-250), 1e-12);
}

TEST(ForwardFilter, MatchesLiteralEq8InFloat) {
  for (std::uint64_t seed = 11; seed <= 14; ++seed) {
    const auto c = make_case<F5>(seed, 20, 70);
    const auto ref = reference(c, InitialSegment::standard);
    // Entries below 1e-30 are compared absolutely: float has no relative accuracy left there.
    EXPECT_LE(worst_relative_error(c, ref, BeliefKind::segment_end, InitialSegment::standard, 1e-30), 1e-4);
    EXPECT_LE(worst_relative_error(c, ref, BeliefKind::occupancy, InitialSegment::standard, 1e-30), 1e-4);
  }
}

TEST(ForwardFilter, ComparisonDetectsTheWrongInitialSegment) {
  // The comparison is sharp: the printed first segment (eq. 6) is a different filter, and
  // checking one against the other's reference fails by far more than the tolerance.
  const auto c = make_case<D5>(2, 15, 70);
  const auto printed = reference(c, InitialSegment::printed);
  EXPECT_GT(worst_relative_error(c, printed, BeliefKind::segment_end, InitialSegment::standard, 1e-250), 1e-3);
}

TEST(ForwardFilter, SegmentEndAndOccupancyAreDifferentQuantities) {
  // A case with transitions the filter is unsure about (most random cases are so well
  // separated that the two beliefs agree to 1e-4).
  const auto c = make_case<D5>(5, 15, 70);
  ForwardFilter<D5> f;
  f.reset();
  double largest = 0;
  for (const auto& lq : c.log_q_native) {
    ASSERT_TRUE(f.update(c.prepared, lq, InitialSegment::standard));
    Vec<double, 5> ends = Vec<double, 5>::Zero(), active = Vec<double, 5>::Zero();
    ASSERT_TRUE(f.belief(BeliefKind::segment_end, ends));
    ASSERT_TRUE(f.belief(BeliefKind::occupancy, active));
    EXPECT_NEAR(ends.sum(), 1.0, 1e-12);
    EXPECT_NEAR(active.sum(), 1.0, 1e-12);
    largest = std::max(largest, (ends - active).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest, 0.02);
}

TEST(ForwardFilter, ScalesByTheReachableStatesOnly) {
  // Only state 0 can start, and another state explains the pose far better: the belief must
  // still be state 0 (scaling by the best unreachable state would underflow it to 0/0).
  auto c = make_case<D5>(5, 15, 20);
  c.prepared.initial.setZero();
  c.prepared.initial(0) = 1.0;
  ForwardFilter<D5> f;
  f.reset();
  Vec<double, 5> lq = Vec<double, 5>::Zero();
  lq(0) = -1e6;
  ASSERT_TRUE(f.update(c.prepared, lq, InitialSegment::standard));
  Vec<double, 5> h = Vec<double, 5>::Zero();
  ASSERT_TRUE(f.belief(BeliefKind::occupancy, h));
  EXPECT_DOUBLE_EQ(h(0), 1.0);
}

TEST(ForwardFilter, RefusesAStepWhenNoMassIsLeftAndKeepsItsState) {
  auto c = make_case<D5>(5, 15, 20);
  c.prepared.initial.setZero();
  c.prepared.initial(0) = 1.0;
  c.prepared.transition.setZero();  // nothing follows state 0 (not even a final-state restart)
  ForwardFilter<D5> f;
  f.reset();
  const Vec<double, 5> lq = Vec<double, 5>::Zero();
  int accepted = 0;
  while (accepted < 100 && f.update(c.prepared, lq, InitialSegment::standard)) ++accepted;
  EXPECT_GE(accepted, 1);
  EXPECT_LE(accepted, c.prepared.t_max);  // no segment outlasts t_max
  EXPECT_EQ(f.steps(), accepted);         // the refused step changed nothing
  EXPECT_FALSE(f.update(c.prepared, lq, InitialSegment::standard));
}

// The contact clock (an extension, docs/method.md): a state held at rate 0 keeps its whole
// occupancy for longer than t_max, as the arm resting on the cap keeps the press state; at
// rate 1 update() is the plain filter, bit for bit; at rate 1/2 the state lasts about twice
// as long.
TEST(ForwardFilter, TheBeliefWaitsWhileTheStateIsHeld) {
  auto c = make_case<D5>(5, 15, 20);
  c.prepared.initial.setZero();
  c.prepared.initial(0) = 1.0;
  const Vec<double, 5> lq = Vec<double, 5>::Zero();
  auto occupancy_of_0_after = [&](double rate, int steps, bool pass_clock) {
    ForwardFilter<D5> f;
    f.reset();
    Vec<double, 5> clock = Vec<double, 5>::Ones();
    clock(0) = rate;
    for (int t = 0; t < steps; ++t) EXPECT_TRUE(f.update(c.prepared, lq, InitialSegment::standard, pass_clock ? &clock : nullptr));
    Vec<double, 5> h = Vec<double, 5>::Zero();
    EXPECT_TRUE(f.belief(BeliefKind::occupancy, h));
    return h(0);
  };
  const int beyond = 2 * c.prepared.t_max;
  EXPECT_LT(occupancy_of_0_after(1.0, beyond, true), 1e-12);  // every segment of 0 has ended
  EXPECT_DOUBLE_EQ(occupancy_of_0_after(0.0, beyond, true), 1.0);  // held: it waits
  for (int t : {3, 9, 14}) EXPECT_EQ(occupancy_of_0_after(1.0, t, true), occupancy_of_0_after(1.0, t, false));
  const double half = occupancy_of_0_after(0.5, c.prepared.t_max, true);
  EXPECT_GT(half, occupancy_of_0_after(1.0, c.prepared.t_max, true));
  EXPECT_GT(half, 0.01);
  EXPECT_LT(half, 1.0);
}

}  // namespace
}  // namespace incontact

#include "literal_eq8_stream.hpp"

namespace incontact {
namespace {

TEST(ForwardFilter, StreamingLiteralEq8UsedByTheBenchmarkAgrees) {
  const auto c = make_case<D5>(7, 20, 80);
  const auto ref = reference(c, InitialSegment::standard);
  test::LiteralEq8<D5> literal(c.prepared);
  for (std::size_t t = 0; t < c.log_q_native.size(); ++t) {
    const auto& h = literal.step(c.log_q_native[t]);
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(h[i], ref.segment_end[t][i], 1e-12 * std::max(ref.segment_end[t][i], 1e-250));
  }
}

}  // namespace
}  // namespace incontact
