// The session's watchdog and link losses: missed periods, the trip, and what follows it.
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
  EXPECT_TRUE(session.needs_seed());
  // The KRC is still in CMD (it bridged), its setpoint where the last command left it.
  feed(measurement(State::cmd, 4, 0.5f, 0, 0.398f), 0.065);
  EXPECT_EQ(skill.seeds, 2);  // re-seeded before commanding again
  EXPECT_NEAR(skill.seeded.position(2), 0.398, 1e-7);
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
  EXPECT_EQ(skill.seeds, 2);  // re-seeded from the mirrored setpoint, then commanding
  EXPECT_EQ(session.state(), LinkState::commanding);
}

TEST_F(SessionTest, AGapSeenOnlyWhenTheNextDatagramArrivesAlsoReseeds) {
  feed(measurement(State::cmd, 1), 0.00);
  feed(measurement(State::cmd, 2), 0.01);
  EXPECT_EQ(skill.seeds, 1);
  feed(measurement(State::cmd, 3), 0.25);  // 240 ms without anything, no timeout call
  EXPECT_EQ(session.counters().link_losses, 1u);
  EXPECT_EQ(skill.seeds, 2);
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
