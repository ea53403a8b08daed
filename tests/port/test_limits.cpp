// The limits table: clamping, stiffness rate, wrench envelope, pose steps, non-finite hold.
#include <gtest/gtest.h>

#include <limits>

#include "incontact/port/limits.hpp"
#include "incontact/port/skill_client.hpp"

namespace incontact::port {
namespace {

using Cmd = ImpedanceCommand<double>;
using V6 = Vec6<double>;

Cmd safe() {
  Cmd c;
  c.pose.position << 0.5, 0, 0.4;
  c.stiffness = (V6() << 1000, 1000, 1000, 100, 100, 100).finished();
  c.damping.setConstant(0.7);
  return c;
}

LimitsConfig<double> config() {
  LimitsConfig<double> l;
  l.wrench_min = (V6() << -1, -1, -10, 0, 0, 0).finished();
  l.wrench_max = (V6() << 1, 1, 0, 0, 0, 0).finished();
  return l;
}

TEST(Limits, ClampsStiffnessAndDampingToTheControllerRange) {
  Limits<double> limits(config());
  limits.reset(safe());
  Cmd c = safe();
  c.stiffness(3) = -5;
  c.damping(1) = 3.0;
  c.damping(2) = 0.0;
  limits.apply(c, 1.0);
  EXPECT_DOUBLE_EQ(c.stiffness(3), 0.01);
  EXPECT_DOUBLE_EQ(c.damping(1), 1.0);
  EXPECT_DOUBLE_EQ(c.damping(2), 0.1);
  EXPECT_EQ(limits.counters().stiffness_clamped, 1u);
  EXPECT_EQ(limits.counters().damping_clamped, 1u);
  EXPECT_EQ(limits.counters().stiffness_rate_limited, 0u);
}

TEST(Limits, RateLimitsStiffnessChanges) {
  Limits<double> limits(config());
  limits.reset(safe());
  Cmd c = safe();
  c.stiffness(2) = 5000;  // +4000 N/m in one 10 ms cycle; allowed 200
  c.stiffness(5) = 0.01;  // -99.99 Nm/rad; allowed 20
  limits.apply(c, 0.01);
  EXPECT_DOUBLE_EQ(c.stiffness(2), 1200);
  EXPECT_DOUBLE_EQ(c.stiffness(5), 80);
  EXPECT_EQ(limits.counters().stiffness_rate_limited, 1u);
  Cmd next = c;
  next.stiffness(2) = 5000;
  limits.apply(next, 0.01);
  EXPECT_DOUBLE_EQ(next.stiffness(2), 1400);
  EXPECT_EQ(limits.counters().stiffness_rate_limited, 2u);
}

TEST(Limits, BoundsTheWrenchToTheEnvelopePlusMargin) {
  Limits<double> limits(config());
  limits.reset(safe());
  Cmd c = safe();
  c.wrench << 0.5, -4, -30, 1, 0, 0;
  limits.apply(c, 0.01);
  EXPECT_DOUBLE_EQ(c.wrench(0), 0.5);
  EXPECT_DOUBLE_EQ(c.wrench(1), -3);   // -1 - 2
  EXPECT_DOUBLE_EQ(c.wrench(2), -12);  // -10 - 2
  EXPECT_DOUBLE_EQ(c.wrench(3), 0.2);
  EXPECT_EQ(limits.counters().wrench_bounded, 1u);
}

TEST(Limits, NonFiniteCommandHoldsTheLastValidOne) {
  Limits<double> limits(config());
  limits.reset(safe());
  Cmd good = safe();
  good.pose.position(2) = 0.399;
  limits.apply(good, 0.01);
  for (int field = 0; field < 5; ++field) {
    Cmd bad = good;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (field == 0) bad.pose.position(1) = nan;
    if (field == 1) bad.pose.orientation(2) = std::numeric_limits<double>::infinity();
    if (field == 2) bad.wrench(4) = nan;
    if (field == 3) bad.stiffness(0) = nan;
    if (field == 4) bad.damping(5) = nan;
    limits.apply(bad, 0.01);
    EXPECT_EQ(bad.pose.position, good.pose.position);
    EXPECT_EQ(bad.stiffness, good.stiffness);
    EXPECT_EQ(limits.counters().non_finite_held, static_cast<std::uint32_t>(field + 1));
  }
}

TEST(Limits, TargetNeverJumps) {
  Limits<double> limits(config());
  limits.reset(safe());
  Cmd c = safe();
  c.pose.position(0) += 0.5;  // 50 m/s at 10 ms
  Eigen::Quaterniond q(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()));
  c.pose.orientation << q.w(), q.x(), q.y(), q.z();
  limits.apply(c, 0.01);
  EXPECT_NEAR(c.pose.position(0) - 0.5, 0.25 * 0.01, 1e-12);
  Eigen::Quaterniond out(c.pose.orientation(0), c.pose.orientation(1), c.pose.orientation(2), c.pose.orientation(3));
  EXPECT_NEAR(out.angularDistance(Eigen::Quaterniond::Identity()), 0.01, 1e-9);
  EXPECT_EQ(limits.counters().pose_step_limited, 1u);
}

TEST(Limits, ASetpointRunningAheadOfTheArmIsPulledBackToTheTrackingBound) {
  Limits<double> limits(config());
  Pose<double> measured = safe().pose;  // the arm, blocked
  Cmd last = safe();
  last.pose.position(2) -= 0.0195;  // the last output: 19.5 mm below the arm
  limits.reset(last);
  Cmd ahead = last;
  ahead.pose.position(2) -= 0.002;  // the skill walks on, 21.5 mm below
  Eigen::Quaterniond turned(Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitY()));
  ahead.pose.orientation << turned.w(), turned.x(), turned.y(), turned.z();
  limits.apply(ahead, 0.01, &measured);
  EXPECT_NEAR(ahead.pose.position(2), measured.position(2) - 0.02, 1e-12);  // tracking_distance_max
  Eigen::Quaterniond out(ahead.pose.orientation(0), ahead.pose.orientation(1), ahead.pose.orientation(2),
                         ahead.pose.orientation(3));
  // 0.2 rad from the measured orientation; the step limit (0.01 rad per 10 ms from the last,
  // identity) then applies as well
  EXPECT_NEAR(out.angularDistance(Eigen::Quaterniond::Identity()), 0.01, 1e-9);
  EXPECT_EQ(limits.counters().tracking_bounded, 1u);
  EXPECT_EQ(limits.counters().pose_step_limited, 1u);
  // Without the measured pose there is no bound: only the step limit.
  limits.reset(last);
  Cmd blind = last;
  blind.pose.position(2) -= 0.002;
  limits.apply(blind, 0.01);
  EXPECT_NEAR(blind.pose.position(2), last.pose.position(2) - 0.002, 1e-12);
  EXPECT_EQ(limits.counters().tracking_bounded, 1u);
}

TEST(Limits, AHoldAtTheArmMovesThereNoFasterThanTheStepLimit) {
  // The KRC refuses a jumping setpoint (docs/fri-wire.md), so a hold at the measured pose walks
  // there from the last target; the tracking bound keeps that walk short (8 cycles at most).
  Limits<double> limits(config());
  Cmd last = safe();
  last.pose.position(2) -= 0.019;
  limits.reset(last);
  const Pose<double> measured = safe().pose;
  int cycles = 0;
  Cmd hold;
  do {
    hold = safe();
    limits.apply(hold, 0.01, &measured);
    ++cycles;
  } while (hold.pose.position != measured.position && cycles < 100);
  EXPECT_EQ(cycles, 8);  // 19 mm at 2.5 mm per 10 ms
  EXPECT_EQ(limits.counters().pose_step_limited, 7u);
}

TEST(Limits, TheWrenchEnvelopeIsTheRangeOfTheStatesMeanForce) {
  PreparedModel<SkillSpec<double, 3, 10, 3>> model{};
  model.force_mean << 0.5, -1, 2,  //
      -3, 0, 1,                    //
      -12, -0.2, 0.1;
  V6 low, high;
  demonstrated_wrench_envelope(model, low, high);
  EXPECT_EQ(low, (V6() << -1, -3, -12, 0, 0, 0).finished());
  EXPECT_EQ(high, (V6() << 2, 1, 0.1, 0, 0, 0).finished());
}

}  // namespace
}  // namespace incontact::port
