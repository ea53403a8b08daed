// The contact options that depart from the paper by default (docs/method.md, "Measured contact,
// and the other defaults that depart from the paper"): each step's output against its formula
// computed here from the prepared model and the inputs, not by the code under test.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "incontact/skill_controller.hpp"
#include "random_model.hpp"

namespace incontact {
namespace {

using D4 = SkillSpec<double, 4, 30>;
using L = D4::Layout;
constexpr int F = D4::ForceDim;

Pose<double> pose_of(const Vec<double, kPoseDim>& z) {
  Pose<double> p;
  p.position = z.head<3>();
  p.orientation = z.tail<4>().normalized();
  return p;
}

// The pose the step sees: [x; q], q normalised onto the model's hemisphere.
Vec<double, kPoseDim> seen(const PreparedModel<D4>& p, const Vec<double, kPoseDim>& z) {
  const Pose<double> pose = pose_of(z);
  Vec<double, kPoseDim> out;
  out << pose.position, on_hemisphere<double>(pose.orientation, p.hemisphere);
  return out;
}

// A random model whose states 1 and 2 press along z (mean force -20 N, some 20 spreads: tau = 1,
// eta near 1) from a free state 0: z is a pushed axis and state 1 a touch onset; no state
// pushes along x (mean force 0).
Model<D4> pressing_model(Random& rng) {
  Model<D4> m = test::random_model<D4>(rng, 30);
  for (int i = 1; i <= 2; ++i) m.mean(L::force + 2, i) = -20.0;
  for (int a = 0; a < F; ++a) m.mean(L::force + a, 0) = 0.0;
  for (int i = 0; i < D4::N; ++i) m.mean(L::force + 0, i) = 0.0;
  for (int i = 0; i < D4::N; ++i) {
    for (int a = 0; a < F; ++a) m.contact_probability(a, i) = m.contact[a].contact_probability(m.mean(L::force + a, i));
  }
  return m;
}

// Measured wrench per step: free, partial touch (3..6 spreads: 0 < g < 1), full touch (> 6
// spreads), each sign, in blocks of 10 steps; partial_only: partial touch throughout.
Vec<double, 6> wrench_at(const PreparedModel<D4>& p, Random& rng, std::size_t k, bool partial_only) {
  Vec<double, 6> w = Vec<double, 6>::Zero();
  const int block = partial_only ? 1 : static_cast<int>(k / 10) % 3;
  for (int a = 0; a < 3; ++a) {
    const double sign = rng.uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0;
    const double spreads = block == 0 ? rng.uniform(0.0, 2.0) : block == 1 ? rng.uniform(3.2, 5.8) : rng.uniform(6.5, 12.0);
    w(a) = sign * spreads * p.touch_scale(a);
  }
  return w;
}

double g_of(const PreparedModel<D4>& p, const Vec<double, 6>& wrench, int a) {
  return touch_function(p.touch_scale(a), std::fabs(wrench(a)));
}

// Options that make x* = x + tau xdot* and f* = eq. 11 at the measured pose, so that one
// option at a time can be checked against its formula.
SkillOptions plain_options() {
  SkillOptions o;
  o.position_integration = PositionIntegration::measured;
  o.regression_orientation = RegressionOrientation::measured;
  o.conditioning_radius = 0;
  o.hold_contact_axes = false;
  o.mask_pushed_axes = false;
  o.follow_released_axes = false;
  o.contact_damping_mass = 0;
  return o;
}

// Eq. 9 and 11 (separate conditioning) from the prepared gains, the position offset of state i
// along axis a scaled by mask(a, i) (1: unmasked).
void regression(const PreparedModel<D4>& p, const Vec<double, D4::N>& h, const Vec<double, kPoseDim>& z,
                const Mat<double, F, D4::N>& mask, Vec<double, 3>& velocity, Vec<double, F>& force) {
  velocity.setZero();
  force.setZero();
  for (int i = 0; i < D4::N; ++i) {
    double dx[3], dq[4];
    for (int r = 0; r < 3; ++r) dx[r] = (z(r) - p.pose_mean(r, i)) * mask(r, i);
    for (int r = 0; r < 4; ++r) dq[r] = z(3 + r) - p.pose_mean(3 + r, i);
    for (int r = 0; r < 3; ++r) {
      double v = p.velocity_mean(r, i);
      for (int c = 0; c < 3; ++c) v += p.gain_velocity_position[i](r, c) * dx[c];
      velocity(r) += h(i) * v;
    }
    for (int r = 0; r < F; ++r) {
      double f = p.force_mean(r, i);
      for (int c = 0; c < 4; ++c) f += p.gain_force_orientation[i](r, c) * dq[c];
      for (int c = 0; c < 3; ++c) f += p.gain_force_position[i](r, c) * dx[c];
      force(r) += h(i) * f;
    }
  }
}

const Mat<double, F, D4::N> kUnmasked = Mat<double, F, D4::N>::Ones();

// Two controllers on one pressing model, with and without the option under test, stepped on
// the same poses and wrenches.
struct Twin {
  Random rng;
  Model<D4> model;
  SkillController<D4> on, off;
  std::vector<Vec<double, kPoseDim>> poses;
  bool ready = false;
  Twin(std::uint64_t seed, const SkillOptions& with, const SkillOptions& without, int steps,
       void (*adjust)(Model<D4>&) = nullptr)
      : rng(seed), model(pressing_model(rng)) {
    if (adjust != nullptr) adjust(model);
    ready = on.load(model, with).ok() && off.load(model, without).ok();
    poses = test::random_poses<D4>(rng, model, steps);
    ready = ready && on.reset(pose_of(poses[0])) && off.reset(pose_of(poses[0]));
  }
  const PreparedModel<D4>& p() const { return on.model(); }
  // Steps both through the poses with wrench_at's wrenches and calls
  // check(k, wrench, z, got, base), z the pose the step sees.
  template <class Check>
  void run(bool partial_only, Check check) {
    ASSERT_TRUE(ready);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const Vec<double, 6> wrench = wrench_at(p(), rng, k, partial_only);
      const SkillStep<D4> got = on.step(pose_of(poses[k]), wrench);
      const SkillStep<D4> base = off.step(pose_of(poses[k]), wrench);
      ASSERT_EQ(got.status & (step_status::lost_track | step_status::bad_measurement), 0) << "step " << k;
      check(k, wrench, seen(p(), poses[k]), got, base);
    }
  }
};

// Rounding: x* is O(1) m and the regression a few dozen products of O(1) terms, each rounded
// to 2^-53 relative; a different summation order than the step's differs by about 1e-14 m in
// x* and 1e-13 N in f* (forces O(10) N). The bounds leave three decades of margin and are far
// below the gaps the options make (asserted beside them).
constexpr double kPositionTolerance = 1e-11;  // m
constexpr double kForceTolerance = 1e-10;     // N

// hold_contact_axes: along a pushed axis the velocity component into the measured force
// (v_a f_a > 0) is scaled by 1 - g_a; x* = origin + tau xdot*, the origin the last x* (the
// default integration; reset() seeds it with the measured position).
TEST(ContactOptions, HoldScalesTheVelocityIntoAMeasuredPushByOneMinusTouch) {
  SkillOptions off = plain_options();
  off.position_integration = PositionIntegration::commanded;
  SkillOptions on = off;
  on.hold_contact_axes = true;
  Twin t(61, on, off, 90);
  const PreparedModel<D4>& p = t.p();
  ASSERT_TRUE(p.pushed_axis(2));
  ASSERT_FALSE(p.pushed_axis(0));  // x slides freely: checked unscaled
  Vec<double, 3> origin = t.poses[0].head<3>();
  double gap = 0, worst = 0;
  int held = 0, partial = 0;
  t.run(false, [&](std::size_t, const Vec<double, 6>& wrench, const Vec<double, kPoseDim>& z,
                   const SkillStep<D4>& got, const SkillStep<D4>& base) {
    Vec<double, 3> v;
    Vec<double, F> f;
    regression(p, got.belief, z, kUnmasked, v, f);
    for (int a = 0; a < 3; ++a) {
      const double g = g_of(p, wrench, a);
      if (p.pushed_axis(a) && v(a) * wrench(a) > 0) {
        v(a) *= 1 - g;
        if (g > 0) ++held;
        if (g > 0 && g < 1) ++partial;
      }
    }
    const Vec<double, 3> expected = origin + p.period * v;
    worst = std::max(worst, (got.command.pose.position - expected).cwiseAbs().maxCoeff());
    origin = got.command.pose.position;
    gap = std::max(gap, (got.command.pose.position - base.command.pose.position).norm());
  });
  EXPECT_LT(worst, kPositionTolerance);
  EXPECT_GT(held, 10);
  EXPECT_GT(partial, 3);
  EXPECT_GT(gap, 1e-5);  // m: the hold moves x*
}

// mask_pushed_axes: GMR's position offset of state i along axis a is scaled by 1 - tau_ai g_a.
TEST(ContactOptions, MaskedRegressionScalesEachStatesPushedOffsetByOneMinusTauG) {
  SkillOptions on = plain_options();
  on.mask_pushed_axes = true;
  Twin t(62, on, plain_options(), 90);
  const PreparedModel<D4>& p = t.p();
  double worst_x = 0, worst_f = 0, gap_f = 0;
  t.run(false, [&](std::size_t, const Vec<double, 6>& wrench, const Vec<double, kPoseDim>& z,
                   const SkillStep<D4>& got, const SkillStep<D4>& base) {
    Mat<double, F, D4::N> mask;
    for (int i = 0; i < D4::N; ++i) {
      for (int a = 0; a < F; ++a) mask(a, i) = 1 - p.touch_expectation(a, i) * g_of(p, wrench, a);
    }
    Vec<double, 3> v;
    Vec<double, F> f;
    regression(p, got.belief, z, mask, v, f);
    worst_x = std::max(worst_x, (got.command.pose.position - (z.head<3>() + p.period * v)).cwiseAbs().maxCoeff());
    worst_f = std::max(worst_f, (got.command.wrench.head<F>() - f).cwiseAbs().maxCoeff());
    gap_f = std::max(gap_f, (got.command.wrench - base.command.wrench).norm());
  });
  EXPECT_LT(worst_x, kPositionTolerance);
  EXPECT_LT(worst_f, kForceTolerance);
  EXPECT_GT(gap_f, 0.1);  // N: the mask changes f*
}

// measured_contact: eq. 20 with sum_i h_i eta_i g (k_max - that times (k_max - k_min), within
// [k_min, k_max]) and f* sent as f* g per axis.
TEST(ContactOptions, MeasuredContactGatesTheStiffnessDropAndTheFeedForwardByTouch) {
  SkillOptions on = plain_options();
  on.measured_contact = true;
  Twin t(63, on, plain_options(), 90);
  const PreparedModel<D4>& p = t.p();
  double worst_k = 0, worst_f = 0, gap_k = 0, gap_f = 0;
  t.run(false, [&](std::size_t k, const Vec<double, 6>& wrench, const Vec<double, kPoseDim>& z,
                   const SkillStep<D4>& got, const SkillStep<D4>& base) {
    Vec<double, 3> v;
    Vec<double, F> f;
    regression(p, got.belief, z, kUnmasked, v, f);
    Vec<double, 6> stiffness = p.stiffness_max;
    for (int a = 0; a < F; ++a) {
      const double g = g_of(p, wrench, a);
      double contact = 0;
      for (int i = 0; i < D4::N; ++i) contact += got.belief(i) * p.contact_probability(a, i) * g;
      const double k_a = p.stiffness_max(a) - contact * (p.stiffness_max(a) - p.stiffness_min(a));
      stiffness(a) = std::min(p.stiffness_max(a), std::max(p.stiffness_min(a), k_a));
      f(a) *= g;
    }
    // k is O(1e3) N/m, a sum of four products: rounding about 1e-12 N/m.
    worst_k = std::max(worst_k, (got.command.stiffness - stiffness).cwiseAbs().maxCoeff());
    worst_f = std::max(worst_f, (got.command.wrench.head<F>() - f).cwiseAbs().maxCoeff());
    EXPECT_EQ(got.command.wrench.tail<6 - F>(), (Vec<double, 6 - F>::Zero())) << "step " << k;
    gap_k = std::max(gap_k, (got.command.stiffness - base.command.stiffness).norm());
    gap_f = std::max(gap_f, (got.command.wrench - base.command.wrench).norm());
  });
  EXPECT_LT(worst_k, 1e-9);  // N/m
  EXPECT_LT(worst_f, kForceTolerance);
  EXPECT_GT(gap_k, 100.0);  // N/m: the gate holds the stiffness up
  EXPECT_GT(gap_f, 1.0);    // N: and the feed-forward back
}

// Steps a Twin whose beliefs agree and returns the largest |f* - gate(a, eq. 11's f_a, wrench, h)|
// over its steps and axes; gap: the largest |f*| difference between the two controllers.
template <class Gate>
double worst_gated_force(Twin& t, const PreparedModel<D4>& p, double& gap, Gate gate) {
  double worst = 0;
  t.run(false, [&](std::size_t, const Vec<double, 6>& wrench, const Vec<double, kPoseDim>& z, const SkillStep<D4>& got,
                   const SkillStep<D4>& base) {
    ASSERT_EQ(got.belief, base.belief);
    Vec<double, 3> v;
    Vec<double, F> f;
    regression(p, got.belief, z, kUnmasked, v, f);
    for (int a = 0; a < F; ++a) f(a) = gate(a, f(a), wrench, got.belief);
    worst = std::max(worst, (got.force - f).cwiseAbs().maxCoeff());
    gap = std::max(gap, (got.force - base.force).cwiseAbs().maxCoeff());
  });
  return worst;
}

// full_touch_force N: the measured touch is g_a = touch_function(max(s_a, N / 6), |f_a|), s_a the
// model's scale; with measured contact f*_a is eq. 11 times that g. N = 12 s: the floor doubles it.
TEST(ContactOptions, FullTouchForceRaisesTheMeasuredTouchsScale) {
  SkillOptions o = plain_options(), without = plain_options();
  o.measured_contact = without.measured_contact = true;
  const double scale = Twin(67, without, without, 1).p().touch_scale.maxCoeff();
  o.full_touch_force = 12 * scale;
  Twin t(67, o, without, 90);
  const PreparedModel<D4>& plain = t.off.model();
  double gap = 0;
  const double worst = worst_gated_force(t, plain, gap, [&](int a, double f, const Vec<double, 6>& wrench, const Vec<double, D4::N>&) {
    return f * touch_function(std::max(plain.touch_scale(a), o.full_touch_force / 6), std::fabs(wrench(a)));
  });
  EXPECT_LT(worst, kForceTolerance);
  EXPECT_GT(gap, 1.0);  // N: the floor holds the feed-forward back where the model's scale would not
}

// The state i mostly leaves to (largest a_ij, j != i), -1 for none.
int leaves_to(const PreparedModel<D4>& p, int i) {
  int to = -1;
  for (int j = 0; j < D4::N; ++j) {
    if (j != i && p.transition(i, j) > (to < 0 ? 0.0 : p.transition(i, to))) to = j;
  }
  return to;
}

// Steps a Twin whose first controller runs a clock option and checks its belief against a
// forward filter fed rate(i, wrench) per state; returns the slowest rate seen.
template <class Rate>
double expect_belief_of_clock(std::uint64_t seed, const SkillOptions& o, const SkillOptions& without, Rate rate) {
  Twin t(seed, o, without, 90);
  const PreparedModel<D4>& p = t.p();
  ForwardFilter<D4> reference;
  reference.reset();
  double worst = 0, gap = 0, slowest = 1;
  t.run(false, [&](std::size_t, const Vec<double, 6>& wrench, const Vec<double, kPoseDim>& z,
                   const SkillStep<D4>& got, const SkillStep<D4>& base) {
    Vec<double, D4::N> clock;
    for (int i = 0; i < D4::N; ++i) {
      clock(i) = rate(p, i, wrench);
      slowest = std::min(slowest, clock(i));
    }
    const Vec<double, D4::N> log_q = pose_likelihood(p, z).log_q * o.evidence_weight;
    ASSERT_TRUE(reference.update(p, log_q, o.initial_segment, &clock, o.touch_wait_fraction));
    Vec<double, D4::N> h;
    reference.belief(o.belief, h);
    worst = std::max(worst, (got.belief - h).cwiseAbs().maxCoeff());
    gap = std::max(gap, (got.belief - base.belief).cwiseAbs().maxCoeff());
  });
  // The same filter on the same log Q: only the clock's rounding (1e-16) can differ.
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(gap, 1e-3);  // the clock changes the belief
  return slowest;
}

// contact_clock: state i's segment advances at prod_a (1 - onset_ai (1 - g_a)), waiting in its
// last touch_wait_fraction of E_i: the belief equals a forward filter fed that clock.
TEST(ContactOptions, ContactClockIsTheProductOverAxesOfOneMinusOnsetTimesNoTouch) {
  SkillOptions o;
  o.touch_evidence = 0;
  o.contact_clock = true;
  ASSERT_FALSE(o.release_clock);
  SkillOptions without = o;
  without.contact_clock = false;
  const double slowest = expect_belief_of_clock(64, o, without, [](const PreparedModel<D4>& p, int i, const Vec<double, 6>& w) {
    double c = 1;
    for (int a = 0; a < F; ++a) c *= 1 - p.touch_onset(a, i) * (1 - g_of(p, w, a));
    return c;
  });
  EXPECT_LT(slowest, 0.1);  // a touch onset waits here
}

// approach_clock: state i, leaving mostly to state j, advances at prod_a (1 - (1 - tau_ai)
// tau_aj (1 - g_a)): the free state before a push waits until touch is measured.
TEST(ContactOptions, ApproachClockHoldsTheStateBeforeAPushUntilTouch) {
  SkillOptions o;
  o.touch_evidence = 0;
  o.approach_clock = true;
  ASSERT_FALSE(o.contact_clock || o.release_clock);
  SkillOptions without = o;
  without.approach_clock = false;
  const double slowest = expect_belief_of_clock(64, o, without, [](const PreparedModel<D4>& p, int i, const Vec<double, 6>& w) {
    double c = 1;
    const int to = leaves_to(p, i);
    for (int a = 0; to >= 0 && a < F; ++a) {
      c *= 1 - (1 - p.touch_expectation(a, i)) * p.touch_expectation(a, to) * (1 - g_of(p, w, a));
    }
    return c;
  });
  EXPECT_LT(slowest, 0.1);  // an approach waits here
}

// release_rate R: once touch (g >= 1/2) was measured along a state's push, pointing the way its
// mean force does, a share min(1, R T prod_a (1 - g_a)) of its segments going on ends now as
// segments of the last touching state of its run (following leaves_to): the belief equals a
// forward filter fed that release, computed here; before any touch it is the belief without.
TEST(ContactOptions, ReleaseEndsAPushingStatesSegmentsIntoTheLastStateOfItsContactOnceTouchIsGone) {
  SkillOptions o;
  o.touch_evidence = 0;
  o.release_rate = 10;
  SkillOptions without = o;
  without.release_rate = 0;
  Twin t(66, o, without, 90);
  const PreparedModel<D4>& p = t.p();
  const auto touches = [&](int i) { return p.touch_push_mask[i] != 0; };  // pushes_along some axis
  ForwardFilter<D4> reference;
  reference.reset();
  bool touched[F][2] = {};
  double worst = 0, gap = 0, largest = 0;
  int jumps = 0;
  t.run(false, [&](std::size_t k, const Vec<double, 6>& wrench, const Vec<double, kPoseDim>& z,
                   const SkillStep<D4>& got, const SkillStep<D4>& base) {
    for (int a = 0; a < F; ++a) {  // F = 3 here: every axis a state can push along
      if (g_of(p, wrench, a) >= 0.5) touched[a][wrench(a) > 0] = true;
    }
    Vec<double, D4::N> release = Vec<double, D4::N>::Zero();
    std::int8_t release_to[D4::N];
    for (int i = 0; i < D4::N; ++i) {
      release_to[i] = static_cast<std::int8_t>(i);
      double untouched = 1;
      bool pushes = false;
      for (int a = 0; a < F; ++a) {
        if (((p.touch_push_mask[i] >> a) & 1u) && touched[a][p.force_mean(a, i) > 0]) {
          untouched *= 1 - g_of(p, wrench, a);
          pushes = true;
        }
      }
      if (!pushes) continue;
      release(i) = std::min(1.0, o.release_rate * p.period * untouched);
      largest = std::max(largest, release(i));
      int last = i;
      for (int n = 0; n + 1 < D4::N; ++n) {
        const int to = leaves_to(p, last);
        if (to < 0 || to == i || !touches(to)) break;
        last = to;
      }
      release_to[i] = static_cast<std::int8_t>(last);
      jumps += last != i && release(i) > 0;
    }
    const Vec<double, D4::N> log_q = pose_likelihood(p, z).log_q * o.evidence_weight;
    const auto released = [&](int i, int& to) {
      to = release_to[i];
      return release(i);
    };
    ASSERT_TRUE(reference.update(p, log_q, o.initial_segment, nullptr, 1.0, &released));
    Vec<double, D4::N> h;
    reference.belief(o.belief, h);
    worst = std::max(worst, (got.belief - h).cwiseAbs().maxCoeff());
    gap = std::max(gap, (got.belief - base.belief).cwiseAbs().maxCoeff());
    if (k < 10) {
      ASSERT_EQ(got.belief, base.belief) << "step " << k;  // the first block: no touch yet
    }
  });
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(gap, 1e-3);       // the release changes the belief
  EXPECT_NEAR(largest, 0.1, 1e-12);  // R T where no touch is measured
  EXPECT_GT(jumps, 0);        // state 1 ends as state 2, the end of the press
}

// gate_to_free_means: with measured contact, f*_a = eq. 11 g_a + (1 - g_a) sum_i h_i mu_f,ai
// over the free states (no touch expectation above 1/2); without it f*_a g_a.
TEST(ContactOptions, GateToFreeMeansSendsTheFreeStatesMeanForceWhereTheGateHoldsFStarBack) {
  SkillOptions o = plain_options(), without = plain_options();
  o.measured_contact = without.measured_contact = true;
  o.gate_to_free_means = true;
  // State 0 measures 2 N along y (below 3 spreads of every state's force: still free).
  Twin t(68, o, without, 90, [](Model<D4>& m) {
    for (int i = 0; i < D4::N; ++i) m.covariance[i](L::force + 1, L::force + 1) = std::max(m.covariance[i](L::force + 1, L::force + 1), 1.0);
    m.mean(L::force + 1, 0) = 2.0;
    for (int a = 0; a < F; ++a) m.contact_probability(a, 0) = m.contact[a].contact_probability(m.mean(L::force + a, 0));
  });
  ASSERT_LT(t.p().touch_expectation.col(0).maxCoeff(), 0.5);
  const PreparedModel<D4>& p = t.p();
  double gap = 0;
  const double worst = worst_gated_force(t, p, gap, [&](int a, double f, const Vec<double, 6>& wrench, const Vec<double, D4::N>& h) {
    double free_mean = 0;
    for (int i = 0; i < D4::N; ++i) {
      if (p.touch_push_mask[i] == 0) free_mean += h(i) * p.force_mean(a, i);
    }
    const double g = g_of(p, wrench, a);
    return f * g + (1 - g) * free_mean;
  });
  EXPECT_LT(worst, kForceTolerance);
  EXPECT_GT(gap, 0.1);  // N: the free states' means reach f* where the gate closes
}

// signed_contact_gate: f*_a = f*_a g_a where the measured force points the way f*_a pushes
// (f*_a f_a > 0), else 0; the step's force is the command's wrench without the damping.
TEST(ContactOptions, SignedGateSendsTheFeedForwardOnlyAgainstAMeasuredForceAlongIt) {
  SkillOptions o = plain_options(), without = plain_options();
  o.measured_contact = without.measured_contact = true;
  o.signed_contact_gate = true;
  Twin t(65, o, without, 90);
  int opposed = 0, along = 0;
  t.run(false, [&](std::size_t k, const Vec<double, 6>& wrench, const Vec<double, kPoseDim>&,
                   const SkillStep<D4>& got, const SkillStep<D4>& base) {
    ASSERT_EQ(got.belief, base.belief);
    ASSERT_EQ(base.force, base.command.wrench.head<F>()) << "step " << k;  // no damping injected
    for (int a = 0; a < F; ++a) {
      const bool agrees = base.force(a) * wrench(a) > 0;
      EXPECT_EQ(got.force(a), agrees ? base.force(a) : 0.0) << "step " << k << " axis " << a;
      opposed += !agrees && base.force(a) != 0;
      along += agrees;
    }
    EXPECT_EQ(got.force, got.command.wrench.head<F>());
  });
  EXPECT_GT(opposed, 20);
  EXPECT_GT(along, 20);
}

// SkillStep::force is f* before the injected damping: the same with and without it, and the
// command's wrench the force plus the damping where the stiffness is released.
TEST(ContactOptions, TheStepsForceIsTheFeedForwardBeforeTheInjectedDamping) {
  SkillOptions o = plain_options(), without = plain_options();
  o.measured_contact = without.measured_contact = true;
  o.contact_damping_mass = 4;
  Twin t(66, o, without, 90);
  double injected = 0;
  t.run(false, [&](std::size_t k, const Vec<double, 6>&, const Vec<double, kPoseDim>&, const SkillStep<D4>& got,
                   const SkillStep<D4>& base) {
    ASSERT_EQ(got.force, base.force) << "step " << k;
    ASSERT_EQ(base.force, base.command.wrench.head<F>()) << "step " << k;
    injected = std::max(injected, (got.command.wrench.head<F>() - got.force).cwiseAbs().maxCoeff());
  });
  EXPECT_GT(injected, 0.1);  // N: the damping was injected
}

// touch_evidence at 0 < g < 1: log Q_i = log N(z; mu_i, S_i) with the whitened residuals of the
// pushed axes (ordered last) weighted by 1 - tau g, plus sum_a log(eps + (1 - 2 eps)(g tau +
// (1 - g)(1 - tau))); from the raw model's covariance in long double (Eigen's LLT).
Vec<double, D4::N> touch_log_q(const Model<D4>& m, const PreparedModel<D4>& p, const Vec<double, kPoseDim>& z,
                               const Vec<double, F>& g, double eps) {
  using LD = long double;
  Vec<double, D4::N> out;
  for (int i = 0; i < D4::N; ++i) {
    int order[kPoseDim], n = 0;
    bool pushed[kPoseDim];
    for (int k = 0; k < kPoseDim; ++k) pushed[k] = k < 3 && p.touch_expectation(k, i) > 0.5;
    for (int k = 0; k < kPoseDim; ++k) {
      if (!pushed[k]) order[n++] = k;
    }
    for (int k = 0; k < kPoseDim; ++k) {
      if (pushed[k]) order[n++] = k;
    }
    Mat<LD, kPoseDim, kPoseDim> s;
    Vec<LD, kPoseDim> r;
    for (int a = 0; a < kPoseDim; ++a) {
      const int ia = pose_index<F>(order[a]);
      r(a) = LD(z(order[a])) - LD(m.mean(ia, i));
      for (int b = 0; b < kPoseDim; ++b) s(a, b) = LD(m.covariance[i](ia, pose_index<F>(order[b])));
    }
    const Eigen::LLT<Mat<LD, kPoseDim, kPoseDim>> llt(s);
    const Vec<LD, kPoseDim> y = llt.matrixL().solve(r);
    LD m2 = 0, log_det = 0;
    for (int a = 0; a < kPoseDim; ++a) {
      const int k = order[a];
      const LD w = pushed[k] ? 1 - LD(p.touch_expectation(k, i)) * LD(g(k)) : LD(1);
      m2 += w * y(a) * y(a);
      log_det += 2 * std::log(llt.matrixL()(a, a));
    }
    LD touch = 0;
    for (int a = 0; a < F; ++a) {
      const LD tau = p.touch_expectation(a, i);
      touch += std::log(LD(eps) + (1 - 2 * LD(eps)) * (LD(g(a)) * tau + (1 - LD(g(a))) * (1 - tau)));
    }
    const LD log_2pi = std::log(2 * LD(3.14159265358979323846264338327950288L));
    out(i) = static_cast<double>(-LD(0.5) * (kPoseDim * log_2pi + log_det) - LD(0.5) * m2 + touch);
  }
  return out;
}

TEST(ContactOptions, TouchEvidenceAtPartialTouchMatchesTheWeightedMarginalAndTheTouchTerm) {
  SkillOptions o;
  o.contact_clock = false;
  o.touch_evidence = 0.02;
  SkillOptions without = o;
  without.touch_evidence = 0;
  Twin t(65, o, without, 60);
  const PreparedModel<D4>& p = t.p();
  ASSERT_NE(p.touch_push_mask[1], 0);
  ForwardFilter<D4> reference;
  reference.reset();
  double worst_log_q = 0, worst_h = 0, gap = 0, gap_log_q = 0;
  t.run(true, [&](std::size_t, const Vec<double, 6>& wrench, const Vec<double, kPoseDim>& z,
                  const SkillStep<D4>& got, const SkillStep<D4>& base) {
    Vec<double, F> g;
    for (int a = 0; a < F; ++a) {
    g(a) = g_of(p, wrench, a);
    ASSERT_GT(g(a), 0.0);
    ASSERT_LT(g(a), 1.0);
    }
    const Vec<double, D4::N> expected = touch_log_q(t.model, p, z, g, o.touch_evidence);
    const Vec<double, D4::N> log_q = touch_log_likelihood(p, z, g, o.touch_evidence);
    // |log Q| reaches 1e3 (m2 of a far state); Cholesky rounding is about cond * 2^-53 relative.
    for (int i = 0; i < D4::N; ++i) {
    worst_log_q = std::max(worst_log_q, std::fabs(log_q(i) - expected(i)) / std::max(1.0, std::fabs(expected(i))));
    }
    gap_log_q = std::max(gap_log_q, (expected - pose_likelihood(p, z).log_q).cwiseAbs().maxCoeff());
    ASSERT_TRUE(reference.update(p, (expected * o.evidence_weight).eval(), o.initial_segment));
    Vec<double, D4::N> h;
    reference.belief(o.belief, h);
    worst_h = std::max(worst_h, (got.belief - h).cwiseAbs().maxCoeff());
    gap = std::max(gap, (got.belief - base.belief).cwiseAbs().maxCoeff());
  });
  EXPECT_LT(worst_log_q, 1e-12);
  EXPECT_LT(worst_h, 1e-9);  // the belief through eq. 6-8 from log Q differing by 1e-12 relative
  EXPECT_GT(gap_log_q, 0.5);  // the touch evidence changes log Q
  EXPECT_GT(gap, 1e-3);       // and the belief
}

}  // namespace
}  // namespace incontact
