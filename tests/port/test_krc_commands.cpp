// The simulated KRC checks every command as a KRC does, on the real ODE arm: a step per cycle
// in translation, rotation or joints beyond the KRC's speeds, a pose too far from the measured
// one, and values that are not finite fall back to MON with the reason and its count; the arm
// never blows up.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "incontact/krc/krc_cell.hpp"
#include "krc_test_util.hpp"
#include "incontact/port/codec.hpp"
#include "incontact/port/wire_map.hpp"

namespace incontact::krc {
namespace {

// The cell with a remote that mirrors the applied setpoint (flags 0x3500, ready 1).
class KrcCommands : public test::CellTest {
 protected:
  void start() {
    ASSERT_TRUE(open_and_start()) << cell->krc().message();
    for (int i = 0; i < 5; ++i) ASSERT_EQ(cycle(), CycleOutcome::applied);
  }
  // After the fallback the KRL's impedance holds the arm: 200 cycles (2 s) without a blow-up,
  // the TCP within 1 mm of where it stopped.
  void expect_held() {
    const Eigen::Vector3d at = cell->simulation().tcp_pose().position;
    for (int i = 0; i < 200; ++i) cycle();
    EXPECT_TRUE(cell->ok()) << cell->error();
    EXPECT_LT((cell->simulation().tcp_pose().position - at).norm(), 1e-3);
  }
  // The applied setpoint turned by `angle` about the TCP's z axis.
  static void turn(fri::CommandData& c, double angle) {
    const port::Mat3<double> r = port::rotation_of<double>(c.cart_pos) * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    c.cart_pos = port::frame_of<double>(r, port::translation_of<double>(c.cart_pos));
  }

};

TEST_F(KrcCommands, RotationJumpsFallBackInsteadOfBlowingUp) {
  for (const double degrees : {5.0, 20.0, 30.0, 45.0, 90.0, 180.0}) {
    SCOPED_TRACE(degrees);
    start();
    EXPECT_EQ(cycle([&](fri::CommandData& c) { turn(c, degrees * M_PI / 180); }), CycleOutcome::fell_back);
    EXPECT_EQ(cell->krc().state(), fri::State::mon);
    EXPECT_EQ(cell->krc().events().rotation_jumps, 1u);
    EXPECT_EQ(cell->krc().events().fallbacks, 1u);
    EXPECT_NE(cell->krc().message().find("rotation"), std::string::npos) << cell->krc().message();
    expect_held();
  }
}

// 2 rad/s x 10 ms + 0.01 rad = 0.03 rad per cycle: a turn of 0.025 rad per cycle is applied,
// 0.035 is not; after a bridged miss twice as much is allowed.
TEST_F(KrcCommands, RotationStepLimitIsPerCycleSinceTheLastAppliedCommand) {
  start();
  for (int i = 0; i < 5; ++i) EXPECT_EQ(cycle([&](fri::CommandData& c) { turn(c, 0.025); }), CycleOutcome::applied);
  EXPECT_EQ(cycle([&](fri::CommandData& c) { turn(c, 0.035); }), CycleOutcome::fell_back);
  EXPECT_EQ(cell->krc().events().rotation_jumps, 1u);

  start();
  cell->measure(msr, now);  // not answered: bridged
  ASSERT_TRUE(cell->finish());
  EXPECT_EQ(cycle([&](fri::CommandData& c) { turn(c, 0.045); }), CycleOutcome::applied);
  EXPECT_EQ(cell->krc().events().fallbacks, 0u);
}

TEST_F(KrcCommands, TranslationJumpsAndHugeValuesFallBack) {
  start();
  EXPECT_EQ(cycle([](fri::CommandData& c) { c.cart_pos[11] -= 0.05f; }), CycleOutcome::fell_back);
  EXPECT_EQ(cell->krc().events().translation_jumps, 1u);
  EXPECT_NE(cell->krc().message().find("translation"), std::string::npos) << cell->krc().message();
  expect_held();
  start();
  EXPECT_EQ(cycle([](fri::CommandData& c) { c.cart_pos[3] = 1e30f; }), CycleOutcome::fell_back);
  EXPECT_EQ(cell->krc().events().translation_jumps, 1u);
  expect_held();
}

TEST_F(KrcCommands, NonFiniteValuesFallBack) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const std::function<void(fri::CommandData&)> edits[] = {
      [&](fri::CommandData& c) { c.cart_pos[7] = nan; },   // the translation
      [&](fri::CommandData& c) { c.cart_pos[11] = inf; },
      [&](fri::CommandData& c) { c.cart_pos[0] = nan; },   // the rotation
      [&](fri::CommandData& c) { c.cart_stiffness[2] = nan; },
      [&](fri::CommandData& c) { c.cart_damping[4] = inf; },
      [&](fri::CommandData& c) { c.add_tcp_ft[0] = -inf; },
  };
  for (const auto& edit : edits) {
    start();
    EXPECT_EQ(cycle(edit), CycleOutcome::fell_back);
    EXPECT_EQ(cell->krc().events().invalid_values, 1u) << cell->krc().message();
    expect_held();
  }
}

// With flag 0x0001 the joints are checked too: 2 rad/s x 10 ms + 0.005 rad per cycle.
TEST_F(KrcCommands, JointJumpsFallBack) {
  flags = fri::flags::cart_impedance | fri::flags::joint_position;
  start();
  EXPECT_EQ(cycle([](fri::CommandData& c) { c.jnt_pos[2] += 0.02f; }), CycleOutcome::applied);
  EXPECT_EQ(cycle([](fri::CommandData& c) { c.jnt_pos[2] += 0.5f; }), CycleOutcome::fell_back);
  EXPECT_EQ(cell->krc().events().joint_jumps, 1u);
  EXPECT_NE(cell->krc().message().find("joint 3"), std::string::npos) << cell->krc().message();
  expect_held();
  start();
  EXPECT_EQ(cycle([](fri::CommandData& c) { c.jnt_pos[6] = std::numeric_limits<float>::quiet_NaN(); }), CycleOutcome::fell_back);
  EXPECT_EQ(cell->krc().events().invalid_values, 1u);
}

// Steps each within the speed limit, but the setpoint walks away from an arm that does not
// follow (zero stiffness): at 0.1 m from the measured pose the KRC falls back.
TEST_F(KrcCommands, ASetpointWalkingAwayFromTheArmFallsBack) {
  start();
  int applied = 0;
  for (int i = 0; i < 30 && cycle([](fri::CommandData& c) {
                              c.cart_pos[3] += 0.009f;
                              c.cart_stiffness = {0, 0, 0, 200, 200, 200};
                            }) == CycleOutcome::applied;
       ++i) {
    ++applied;
  }
  EXPECT_EQ(cell->krc().events().deviations, 1u) << cell->krc().message();
  EXPECT_GE(applied, 10);
  EXPECT_LE(applied, 12);
  expect_held();
}

// The KRC's speed monitoring (every physics step): a joint above its limit stops the arm, CMD
// falls back to MON once per excursion. Here the limit is 0.05 rad/s and a valid walk of 5 mm
// per cycle exceeds it.
TEST_F(KrcCommands, SpeedMonitoringStopsTheArm) {
  config.joint_speed_limit = sim::Vec7::Constant(0.05);
  start();
  int applied = 0;
  while (applied < 50 && cycle([](fri::CommandData& c) { c.cart_pos[7] += 0.005f; }) == CycleOutcome::applied) ++applied;
  EXPECT_LT(applied, 50);
  EXPECT_EQ(cell->krc().state(), fri::State::mon);
  EXPECT_EQ(cell->krc().events().speed_stops, 1u);
  EXPECT_EQ(cell->krc().events().fallbacks, 1u);
  EXPECT_NE(cell->krc().message().find("speed monitoring: joint"), std::string::npos) << cell->krc().message();
  EXPECT_TRUE(cell->ok()) << cell->error();
}

// Drives off in CMD while the arm moves (0.3 m/s): the brakes stop every joint and hold it
// there for 2 s; before they were the simulator's, KRL's impedance let the TCP coast on
// (0.28 mm at rest in a run of `incontact robot`).
TEST_F(KrcCommands, BrakesHoldTheJointsWhileTheDrivesAreOff) {
  start();
  for (int i = 0; i < 30; ++i) ASSERT_EQ(cycle([](fri::CommandData& c) { c.cart_pos[3] += 0.003f; }), CycleOutcome::applied);
  ASSERT_TRUE(cell->set_drives_powered(false));
  cycle();
  const sim::Vec7 q = cell->simulation().q();
  const Eigen::Vector3d at = cell->simulation().tcp_pose().position;
  for (int i = 0; i < 200; ++i) EXPECT_EQ(cycle(), CycleOutcome::none);
  EXPECT_LT((cell->simulation().q() - q).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((cell->simulation().tcp_pose().position - at).norm(), 1e-6);
  EXPECT_EQ(cell->krc().state(), fri::State::cmd);
  ASSERT_TRUE(cell->set_drives_powered(true));
  for (int i = 0; i < 10; ++i) EXPECT_EQ(cycle(), CycleOutcome::applied);
  EXPECT_LT((cell->simulation().tcp_pose().position - at).norm(), 1e-3);
}

// The KRC checks addTcpFT per axis of the TCP frame: 30 Nm about each TCP axis of a tilted
// tool is up to 52 Nm along a base axis, which the simulator must take (found by fuzz_krc).
TEST_F(KrcCommands, AWrenchAtTheTaskFrameLimitsIsAppliedWhateverTheToolsTilt) {
  config.sim.scene.tool_yaw = 0.5;
  start();
  EXPECT_EQ(cycle([](fri::CommandData& c) { c.add_tcp_ft = {8.5f, 0, 0, 29.9f, -29.9f, 29.9f}; }), CycleOutcome::applied);
  EXPECT_TRUE(cell->ok()) << cell->error();
}

// The maximum stiffness on every axis of a tilted tool: turned into the base frame, float
// rounding put a gain a hair above 5000 N/m and the simulator refused it (found by fuzz_krc).
TEST_F(KrcCommands, MaximumGainsAreAppliedWhateverTheToolsTilt) {
  for (const double yaw : {0.3, 0.5, 1.1, 2.0}) {
    config.sim.scene.tool_yaw = yaw;
    start();
    EXPECT_EQ(cycle([](fri::CommandData& c) {
                c.cart_stiffness = {5000, 5000, 5000, 300, 300, 300};
                c.cart_damping = {1, 1, 1, 1, 1, 1};
              }),
              CycleOutcome::applied);
    EXPECT_TRUE(cell->ok()) << cell->error();
  }
}

}  // namespace
}  // namespace incontact::krc
