// The fast residual-duration filter against eq. 8 evaluated literally (tests/core/literal_eq8.hpp).
#include "incontact/forward_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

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

// The inputs the literal eq. 8 is fed, checked on their own against the formulas, from the
// raw model (not the prepared one) in long double with Eigen's LU:
// eq. 7: log Q_i = log N([x; q]; [mu_x; mu_q], S_pose) with S_pose the position and
// orientation rows and columns of Sigma_i, = -(7 log 2 pi + log det S_pose + d^T S_pose^-1 d) / 2.
template <class Spec>
void pose_marginal_matches_the_gaussian_density(std::uint64_t seed, double tolerance) {
  using L = typename Spec::Layout;
  using Ld = long double;
  Random rng(seed);
  const Model<Spec> m = test::random_model<Spec>(rng, 20);
  PreparedModel<Spec> p;
  ASSERT_TRUE(prepare(m, p).ok());
  const int rows[kPoseDim] = {L::position, L::position + 1, L::position + 2, L::orientation, L::orientation + 1,
                              L::orientation + 2, L::orientation + 3};
  int checked = 0;
  double worst = 0;
  for (const auto& pose : test::random_poses<Spec>(rng, m, 40)) {
    const auto lik = pose_likelihood(p, pose);
    Ld min_m2 = std::numeric_limits<Ld>::infinity();
    for (int i = 0; i < Spec::N; ++i) {
      Eigen::Matrix<Ld, kPoseDim, kPoseDim> s;
      Eigen::Matrix<Ld, kPoseDim, 1> d;
      for (int r = 0; r < kPoseDim; ++r) {
        d(r) = Ld(pose(r)) - Ld(m.mean(rows[r], i));
        for (int c = 0; c < kPoseDim; ++c) s(r, c) = Ld(m.covariance[static_cast<std::size_t>(i)](rows[r], rows[c]));
      }
      const Eigen::FullPivLU<Eigen::Matrix<Ld, kPoseDim, kPoseDim>> lu(s);
      const Ld m2 = d.dot(lu.solve(d));
      const Ld log_q = -(Ld(kPoseDim) * std::log(2 * Ld(M_PI)) + std::log(lu.determinant()) + m2) / 2;
      EXPECT_NEAR(double(lik.mahalanobis_squared(i)), double(m2), tolerance * std::max(1.0, double(m2)))
          << "state " << i;
      EXPECT_NEAR(double(lik.log_q(i)), double(log_q), tolerance * std::max(1.0, std::fabs(double(log_q))))
          << "state " << i;
      min_m2 = std::min(min_m2, m2);
      worst = std::max(worst, std::fabs(double(lik.log_q(i)) - double(log_q)) / std::max(1.0, std::fabs(double(log_q))));
      ++checked;
    }
    EXPECT_NEAR(double(lik.min_mahalanobis_squared), double(min_m2), tolerance * std::max(1.0, double(min_m2)));
  }
  EXPECT_EQ(checked, 40 * Spec::N);
  std::printf("eq. 7 (%s, seed %llu): worst relative error of log Q %.3g\n", sizeof(typename Spec::Scalar) == 4 ? "float" : "double",
              static_cast<unsigned long long>(seed), worst);
}

TEST(PoseMarginal, MatchesTheGaussianDensityOfEq7InDouble) {
  for (std::uint64_t seed = 31; seed <= 34; ++seed) pose_marginal_matches_the_gaussian_density<D5>(seed, 1e-12);
  pose_marginal_matches_the_gaussian_density<D3>(35, 1e-12);
}

TEST(PoseMarginal, MatchesTheGaussianDensityOfEq7InFloat) {
  pose_marginal_matches_the_gaussian_density<F5>(36, 2e-5);
}

// eq. 2 discretised (method.md): pD_i(d) = N(d; muD_i, sigmaD_i) over d = 1..t_max, sigmaD a
// variance, normalised to sum to 1 over that support, zero beyond; straight from the formula.
// Entries below `floor` are compared absolutely (float underflows far above double's range).
template <class Spec>
void duration_table_matches_the_normalised_gaussian(const Model<Spec>& m, double tolerance, double floor) {
  PreparedModel<Spec> p;
  ASSERT_TRUE(prepare(m, p).ok());
  for (int i = 0; i < Spec::N; ++i) {
    const long double mu = m.duration_mean(i), var = m.duration_variance(i);
    std::vector<long double> density(static_cast<std::size_t>(m.t_max));
    long double total = 0;
    for (int d = 1; d <= m.t_max; ++d) {
      density[static_cast<std::size_t>(d - 1)] =
          std::exp(-(d - mu) * (d - mu) / (2 * var)) / std::sqrt(2 * static_cast<long double>(M_PI) * var);
      total += density[static_cast<std::size_t>(d - 1)];
    }
    double sum = 0;
    for (int d = 1; d <= Spec::TMax; ++d) {
      const double got = double(p.duration_pmf(d - 1, i));
      sum += got;
      if (d > m.t_max) {
        EXPECT_EQ(got, 0.0) << "state " << i << " d " << d;
        continue;
      }
      const double want = double(density[static_cast<std::size_t>(d - 1)] / total);
      EXPECT_NEAR(got, want, tolerance * std::max(want, floor)) << "state " << i << " d " << d;
    }
    EXPECT_NEAR(sum, 1.0, 10 * tolerance);
  }
}

TEST(DurationTable, IsTheNormalisedGaussianOfEq2) {
  Random rng(41);
  Model<D5> m = test::random_model<D5>(rng, 25);
  duration_table_matches_the_normalised_gaussian(m, 1e-12, 1e-300);
  // Sharp and wide durations, a mean beyond t_max, and one whose mass far exceeds the table's.
  m.duration_mean << 1, 3.5, 24.0, 40.0, 12.0;
  m.duration_variance << 0.25, 1.0, 4.0, 9.0, 1e4;
  duration_table_matches_the_normalised_gaussian(m, 1e-12, 1e-300);
  Random rng_f(42);
  duration_table_matches_the_normalised_gaussian(test::random_model<F5>(rng_f, 25), 1e-5, 1e-30);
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

// A release of share h from state i to state d: the segments of i that go on (occupancy minus
// segment end) keep 1 - h of their mass, d's segments ending now gain the rest, the other states
// and the total are unchanged; the next steps carry the moved mass on from d.
TEST(ForwardFilter, ReleaseMovesAShareOfTheSegmentsGoingOnToTheEndOfAnotherState) {
  const auto c = make_case<D5>(7, 15, 40);
  ForwardFilter<D5> with, without;
  with.reset();
  without.reset();
  const double h = 0.3;
  double moved = 0, next_gap = 0;
  for (std::size_t t = 0; t < c.log_q_native.size(); ++t) {
    ASSERT_TRUE(without.update(c.prepared, c.log_q_native[t], InitialSegment::standard));
    Vec<double, 5> occ_without;
    ASSERT_TRUE(without.belief(BeliefKind::occupancy, occ_without));
    const Vec<double, 5> going_on = occ_without - without.alpha();  // the total is 1
    int from = 0;
    going_on.maxCoeff(&from);  // the state with the most mass going on now
    const int to = (from + 2) % 5;
    Vec<double, 5> release = Vec<double, 5>::Zero();
    release(from) = h;
    std::int8_t release_to[5] = {0, 1, 2, 3, 4};
    release_to[from] = static_cast<std::int8_t>(to);
    const bool now = t == 20;
    const auto released = [&](int i, int& dest) {
      dest = release_to[i];
      return release(i);
    };
    ASSERT_TRUE(with.update(c.prepared, c.log_q_native[t], InitialSegment::standard, nullptr, 1.0,
                            now ? &released : nullptr));
    Vec<double, 5> occ_with;
    ASSERT_TRUE(with.belief(BeliefKind::occupancy, occ_with));
    if (t < 20) {
      ASSERT_EQ(occ_with, occ_without);
    } else if (now) {
      moved = h * going_on(from);
      EXPECT_NEAR(occ_with(from), occ_without(from) - moved, 1e-12);
      EXPECT_NEAR(with.alpha()(to), without.alpha()(to) + moved, 1e-12);
      EXPECT_NEAR(occ_with(to), occ_without(to) + moved, 1e-12);
      EXPECT_NEAR(with.alpha()(from), without.alpha()(from), 1e-12);
      for (int i = 0; i < 5; ++i) {
        if (i == from || i == to) continue;
        EXPECT_NEAR(occ_with(i), occ_without(i), 1e-14) << i;
      }
    } else {
      next_gap = std::max(next_gap, (occ_with - occ_without).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_GT(moved, 1e-2);     // the case has mass going on at step 20
  EXPECT_GT(next_gap, 0.0);  // and the moved mass goes on from its new state (the poses weigh it)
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
// rate 1 update() is the plain filter, bit for bit; at rate 1/2 a segment of d steps stays
// 2 d - 1 steps on average (its first step whole, each later one advancing with probability
// 1/2), so the expected stay, the sum over t of the occupancy, is 2 E[d] - 1 against E[d].
TEST(ForwardFilter, TheBeliefWaitsWhileTheStateIsHeld) {
  auto c = make_case<D5>(5, 15, 20);
  c.prepared.initial.setZero();
  c.prepared.initial(0) = 1.0;
  c.prepared.transition.setZero();  // a chain 0 -> 1 -> ... -> 4, the last final (restarts)
  for (int i = 0; i < 4; ++i) c.prepared.transition(i, i + 1) = 1.0;
  c.prepared.transition(4, 4) = 1.0;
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
  // Held: after the first step (whose segments of length 1 end at once) nothing leaves state 0.
  const double held = occupancy_of_0_after(0.0, 2, true);
  EXPECT_GT(held, 0.5);
  EXPECT_NEAR(occupancy_of_0_after(0.0, beyond, true), held, 1e-12);
  for (int t : {3, 9, 14}) EXPECT_EQ(occupancy_of_0_after(1.0, t, true), occupancy_of_0_after(1.0, t, false));
  double mean_duration = 0;  // E[d] of state 0's duration pmf, d = 1..t_max
  for (int k = 0; k < c.prepared.t_max; ++k) mean_duration += (k + 1) * c.prepared.duration_pmf(k, 0);
  auto expected_stay = [&](double rate) {
    double stay = 0;  // sum over t of P(state 0 at t); a stay outlasting 20 t_max at rate 1/2 is < 1e-30
    for (int t = 1; t <= 20 * c.prepared.t_max; ++t) stay += occupancy_of_0_after(rate, t, true);
    return stay;
  };
  EXPECT_NEAR(expected_stay(1.0), mean_duration, 1e-9);
  EXPECT_NEAR(expected_stay(0.5), 2 * mean_duration - 1, 1e-9);
}

// touch_wait_fraction: with fraction f < 1 only a segment with less than f E left (E the state's
// expected duration) waits. Held long enough, the state keeps the same mass as when every
// segment waits, but once the hold ends it ends within f E steps, where the fully held one
// still has its whole duration to run; at f = 0 nothing waits (the plain filter).
TEST(ForwardFilter, OnlyTheLastFractionOfAStateWaits) {
  auto c = make_case<D5>(5, 15, 20);
  c.prepared.initial.setZero();
  c.prepared.initial(0) = 1.0;
  c.prepared.transition.setZero();
  for (int i = 0; i < 4; ++i) c.prepared.transition(i, i + 1) = 1.0;
  c.prepared.transition(4, 4) = 1.0;
  const Vec<double, 5> lq = Vec<double, 5>::Zero();
  const double expected = c.prepared.duration_expected(0);
  ASSERT_GT(expected, 4.0);
  struct Run {
    double held;          // occupancy of state 0 at the end of the hold
    int steps_to_leave;   // steps after the hold until its occupancy is below 1/2
  };
  auto run = [&](double fraction, int hold_steps) {
    ForwardFilter<D5> f;
    f.reset();
    Vec<double, 5> clock = Vec<double, 5>::Ones();
    clock(0) = 0.0;
    Vec<double, 5> h = Vec<double, 5>::Zero();
    for (int t = 0; t < hold_steps; ++t) EXPECT_TRUE(f.update(c.prepared, lq, InitialSegment::standard, &clock, fraction));
    EXPECT_TRUE(f.belief(BeliefKind::occupancy, h));
    Run r{h(0), 0};
    clock(0) = 1.0;
    while (h(0) >= 0.5 && r.steps_to_leave < 4 * c.prepared.t_max) {
      EXPECT_TRUE(f.update(c.prepared, lq, InitialSegment::standard, &clock, fraction));
      EXPECT_TRUE(f.belief(BeliefKind::occupancy, h));
      ++r.steps_to_leave;
    }
    return r;
  };
  const int beyond = 2 * c.prepared.t_max;
  const Run full = run(1.0, beyond), part = run(0.5, beyond), none = run(0.0, beyond);
  EXPECT_GT(full.held, 0.5);
  EXPECT_NEAR(part.held, full.held, 1e-12);
  EXPECT_LT(none.held, 1e-12);
  EXPECT_LE(part.steps_to_leave, static_cast<int>(std::ceil(0.5 * expected)));
  EXPECT_GE(full.steps_to_leave, static_cast<int>(std::floor(0.5 * expected)) + 2);
  // Fraction 0 is the plain filter; fraction 1 the whole-segment wait of the test above.
  ForwardFilter<D5> a, b;
  a.reset();
  b.reset();
  Vec<double, 5> clock = Vec<double, 5>::Ones();
  clock(0) = 0.0;
  for (int t = 0; t < 12; ++t) {
    ASSERT_TRUE(a.update(c.prepared, lq, InitialSegment::standard, &clock, 0.0));
    ASSERT_TRUE(b.update(c.prepared, lq, InitialSegment::standard));
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(a.alpha()(i), b.alpha()(i), 1e-12) << t;
  }
}

// The filter passed only where its entries can be non-zero (limit_to_support) and the full one
// agree bit for bit after step t; `belief` gets the full one's occupancy.
template <class Spec>
void expect_same_bits(const ForwardFilter<Spec>& limited, const ForwardFilter<Spec>& full, std::size_t t,
                      Vec<typename Spec::Scalar, Spec::N>& belief) {
  Vec<typename Spec::Scalar, Spec::N> a;
  ASSERT_TRUE(limited.belief(BeliefKind::occupancy, a));
  ASSERT_TRUE(full.belief(BeliefKind::occupancy, belief));
  for (int i = 0; i < Spec::N; ++i) {
    ASSERT_EQ(limited.alpha()(i), full.alpha()(i)) << "step " << t << " state " << i;
    ASSERT_EQ(a(i), belief(i)) << "step " << t << " state " << i;
  }
}

// limit_to_support: the columns' pass stops at each state's last duration with pD > 0 (float
// underflows the Gaussian's tails to 0), and the beliefs stay bit for bit those of the full
// pass, with and without waiting states.
TEST(ForwardFilter, StoppingAtEachStatesSupportChangesNoBit) {
  using Long = SkillSpec<float, 5, 80>;
  const auto c = make_case<Long>(11, 80, 300);
  int shortest = c.prepared.t_max;
  for (int i = 0; i < Long::N; ++i) {
    int last = 0;
    for (int d = 0; d < c.prepared.t_max; ++d)
      if (c.prepared.duration_pmf(d, i) > 0.0f) last = d;
    shortest = std::min(shortest, last + 1);
  }
  ASSERT_LT(shortest, c.prepared.t_max);  // some column is cut short, or the test shows nothing
  for (const float wait : {1.0f, 0.25f}) {
    ForwardFilter<Long> limited, full;
    limited.limit_to_support(c.prepared);
    limited.reset();
    full.reset();
    Vec<float, Long::N> clock = Vec<float, Long::N>::Ones();
    for (std::size_t t = 0; t < c.log_q_native.size(); ++t) {
      clock(1) = (t / 30) % 2 ? 0.3f : 1.0f;  // state 1 waits in some stretches
      ASSERT_TRUE(limited.update(c.prepared, c.log_q_native[t], InitialSegment::standard, &clock, wait));
      ASSERT_TRUE(full.update(c.prepared, c.log_q_native[t], InitialSegment::standard, &clock, wait));
      Vec<float, Long::N> b;
      ASSERT_NO_FATAL_FAILURE(expect_same_bits(limited, full, t, b));
    }
  }
}

// The pass of a state no segment enters (b = 0: a left-to-right chain not yet reached, or
// left once its predecessors' mass underflowed) stops where the column was already 0: the
// beliefs stay bit for bit those of the full pass.
TEST(ForwardFilter, AStateNoSegmentEntersIsPassedOnlyWhereItIsNotZero) {
  using Long = SkillSpec<float, 5, 40>;
  auto c = make_case<Long>(12, 40, 300);
  c.prepared.initial = Vec<float, Long::N>::Unit(0);
  c.prepared.transition.setZero();  // 0 -> 1 -> ... -> 4, the last final
  for (int i = 0; i + 1 < Long::N; ++i) c.prepared.transition(i, i + 1) = 1.0f;
  c.prepared.transition(Long::N - 1, Long::N - 1) = 1.0f;
  ForwardFilter<Long> limited, full;
  limited.limit_to_support(c.prepared);
  limited.reset();
  full.reset();
  int unreached = 0, left = 0;  // state-steps with no mass yet / with their mass gone
  std::array<bool, Long::N> reached{};
  for (std::size_t t = 0; t < c.log_q_native.size(); ++t) {
    ASSERT_TRUE(limited.update(c.prepared, c.log_q_native[t], InitialSegment::standard));
    ASSERT_TRUE(full.update(c.prepared, c.log_q_native[t], InitialSegment::standard));
    Vec<float, Long::N> b;
    ASSERT_NO_FATAL_FAILURE(expect_same_bits(limited, full, t, b));
    for (int i = 0; i < Long::N; ++i) {
      if (b(i) > 0.0f) reached[i] = true;
      (reached[i] ? left : unreached) += b(i) == 0.0f ? 1 : 0;
    }
  }
  EXPECT_GT(unreached, 20);  // the case exercises the cut both before a state is reached and after it is left
  EXPECT_GT(left, 20);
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
