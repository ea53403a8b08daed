// The session's watchdog and link losses: missed periods, the trip, and what follows it (a
// resume when the KRC stayed in CMD, a re-seed when it did not).
#include <gtest/gtest.h>

#include "session_test.hpp"

namespace incontact::port {
namespace {

using fri::State;
using test::measurement;
using test::SessionTest;

// Watchdog (session.hpp, missed_periods): last valid measurement at t0, period T; the k-th
// next one is expected in [t0 + kT, t0 + (k+1)T) and missed once that period is over.
TEST_F(SessionTest, WatchdogCountsMissedPeriodsAndTripsAtTheThird) {
  feed(measurement(State::mon, 1), 0.00);
  feed(measurement(State::cmd, 2), 0.01);
  feed(measurement(State::cmd, 3), 0.02);  // t0 = 0.02, T = 10 ms
  EXPECT_EQ(session.missed_periods(0.0299), 0);
  EXPECT_EQ(session.missed_periods(0.0399), 0);  // the 1st is late but its period is not over
  EXPECT_EQ(session.missed_periods(0.0401), 1);
  EXPECT_EQ(session.missed_periods(0.0501), 2);
  EXPECT_EQ(session.step(nullptr, 0, 0.0599, nullptr, 0), 0u);  // 2 missed: still commanding
  EXPECT_EQ(session.state(), LinkState::commanding);
  EXPECT_EQ(session.counters().link_losses, 0u);
  EXPECT_EQ(session.missed_periods(0.0601), 3);
  EXPECT_EQ(session.step(nullptr, 0, 0.0601, nullptr, 0), 0u);  // the 3rd missed: link lost
  EXPECT_EQ(session.state(), LinkState::lost);
  EXPECT_EQ(session.counters().link_losses, 1u);
  EXPECT_FALSE(session.needs_seed());
  EXPECT_TRUE(session.resuming());
  // The KRC is still in CMD (it bridged), its setpoint where the last command left it: the
  // skill goes on (its 3rd command since the seed at 0.4), not re-seeded.
  feed(measurement(State::cmd, 4, 0.5f, 0, 0.398f), 0.065);
  EXPECT_EQ(skill.seeds, 1);
  EXPECT_EQ(session.counters().resumes, 1u);
  EXPECT_EQ(skill.commands_since_seed, 3);
  EXPECT_NEAR(reply.cmd.cart_pos[11], 0.397f, 1e-6);
  EXPECT_EQ(session.state(), LinkState::commanding);
  EXPECT_EQ(session.missed_periods(0.065), 0);
}

TEST_F(SessionTest, TwoMissedMeasurementsKeepTheLink) {
  feed(measurement(State::cmd, 1), 0.00);
  feed(measurement(State::cmd, 2), 0.01);  // t0 = 0.01; seq 3 and 4 are lost
  ASSERT_TRUE(feed(measurement(State::cmd, 5), 0.0495));  // the 3rd expected, 5 ms late
  EXPECT_EQ(session.counters().link_losses, 0u);
  EXPECT_EQ(skill.seeds, 1);
  EXPECT_EQ(skill.commands, 3);
  EXPECT_EQ(session.state(), LinkState::commanding);
}

TEST_F(SessionTest, ThreeMissedMeasurementsSeenOnlyWhenTheNextArrivesLoseTheLink) {
  feed(measurement(State::cmd, 1), 0.00);
  feed(measurement(State::cmd, 2), 0.01);  // t0 = 0.01; seq 3, 4 and 5 are lost
  ASSERT_TRUE(feed(measurement(State::cmd, 6), 0.0505));  // no timeout call in between
  EXPECT_EQ(session.counters().link_losses, 1u);
  EXPECT_EQ(skill.seeds, 1);  // the KRC said CMD throughout: resumed
  EXPECT_EQ(session.counters().resumes, 1u);
  EXPECT_EQ(session.state(), LinkState::commanding);
}

TEST_F(SessionTest, AGapSeenOnlyWhenTheNextDatagramArrivesIsAlsoALoss) {
  feed(measurement(State::cmd, 1), 0.00);
  feed(measurement(State::cmd, 2), 0.01);
  EXPECT_EQ(skill.seeds, 1);
  feed(measurement(State::cmd, 3), 0.25);  // 240 ms without anything, no timeout call
  EXPECT_EQ(session.counters().link_losses, 1u);
  EXPECT_EQ(session.counters().resumes, 1u);
  EXPECT_EQ(skill.seeds, 1);
}

// After a loss, whatever says the KRC left CMD first (MON, a drive off) re-seeds as any entry
// into CMD does; the resume is forgotten.
TEST_F(SessionTest, ALinkLossThenMonitorOrDrivesOffReseeds) {
  feed(measurement(State::cmd, 1), 0.00);
  feed(measurement(State::cmd, 2), 0.01);
  feed(measurement(State::mon, 3, 0.45f, 0, 0.35f), 0.06);  // lost, then MON
  EXPECT_FALSE(session.resuming());
  feed(measurement(State::cmd, 4, 0.45f, 0, 0.35f), 0.07);
  EXPECT_EQ(skill.seeds, 2);
  EXPECT_NEAR(skill.seeded.position(0), 0.45, 1e-7);
  fri::MsrDatagram off = measurement(State::cmd, 5, 0.45f, 0, 0.35f);
  off.robot.power = 0x3F;
  feed(off, 0.12);  // lost, then a drive off
  feed(measurement(State::cmd, 6, 0.45f, 0, 0.35f), 0.13);
  EXPECT_EQ(skill.seeds, 3);
  EXPECT_EQ(session.counters().resumes, 0u);
}

// A resumed command moves at most the limits' step from the setpoint the KRC held, and keeps
// the gains last sent (the limiter is not restarted from the MON values).
TEST_F(SessionTest, AResumedCommandCannotJumpFromTheHeldSetpoint) {
  feed(measurement(State::mon, 1), 0.00);
  feed(measurement(State::cmd, 2), 0.01);
  ImpedanceCommand<double> far;
  far.pose.position << 0.9, 0.3, 0.1;
  far.stiffness << 1000, 1000, 1000, 100, 100, 100;
  far.damping.setConstant(0.7);
  skill.next = far;
  ASSERT_TRUE(feed(measurement(State::cmd, 3, 0.5f, 0, 0.38f), 0.10));  // lost, resumed
  EXPECT_EQ(session.counters().resumes, 1u);
  const Vec3<double> sent(reply.cmd.cart_pos[3], reply.cmd.cart_pos[7], reply.cmd.cart_pos[11]);
  EXPECT_NEAR((sent - Vec3<double>(0.5, 0, 0.38)).norm(), 0.25 * 0.01, 1e-6);
  // 2000 (MON) -> 1800 (the first command, rate-limited) -> 1600: from the gains last sent;
  // a limiter restarted from MON would send 1800.
  EXPECT_NEAR(reply.cmd.cart_stiffness[0], 1600, 1e-3);
}

TEST_F(SessionTest, WatchdogFollowsTheKrcPeriod) {
  feed(measurement(State::cmd, 1, 0.5f, 0, 0.4f, fri::Quality::perfect, 0.001f), 0.0);
  session.step(nullptr, 0, 0.00395, nullptr, 0);  // 2 missed at 1 ms
  EXPECT_EQ(session.state(), LinkState::commanding);
  session.step(nullptr, 0, 0.00405, nullptr, 0);  // 3 missed
  EXPECT_EQ(session.state(), LinkState::lost);
}

}  // namespace
}  // namespace incontact::port
