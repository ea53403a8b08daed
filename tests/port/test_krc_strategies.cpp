// The simulated KRC's strategies ($stiffness.strategy 10 joint position, 20 Cartesian
// impedance, 30 joint impedance) on the ODE arm: friStart accepts every flag set the strategy
// permits and refuses the others with the reason; the fields not commanded keep the KRL's
// values; the joint laws track the remote's jntPos.
#include <gtest/gtest.h>

#include "incontact/krc/krc_cell.hpp"
#include "krc_test_util.hpp"
#include "incontact/port/codec.hpp"
#include "incontact/port/wire_map.hpp"

namespace incontact::krc {
namespace {

TEST(KrcStrategies, FlagSetsEachStrategyPermits) {
  struct Case {
    Strategy s;
    std::uint32_t flags;
    bool accepted;
  };
  const Case cases[] = {
      {Strategy::cart_impedance, 0x3500, true},  {Strategy::cart_impedance, 0x0500, true},
      {Strategy::cart_impedance, 0x0100, true},  {Strategy::cart_impedance, 0x3501, true},
      {Strategy::cart_impedance, 0x1100, true},  {Strategy::cart_impedance, 0x0001, false},
      {Strategy::cart_impedance, 0x0400, false}, {Strategy::cart_impedance, 0x3504, false},
      {Strategy::joint_position, 0x0001, true},  {Strategy::joint_position, 0x0005, false},
      {Strategy::joint_position, 0x0101, false}, {Strategy::joint_position, 0x0000, false},
      {Strategy::joint_impedance, 0x0001, true}, {Strategy::joint_impedance, 0x0005, true},
      {Strategy::joint_impedance, 0x0031, true}, {Strategy::joint_impedance, 0x0035, true},
      {Strategy::joint_impedance, 0x0004, false}, {Strategy::joint_impedance, 0x0101, false},
      {Strategy::joint_impedance, 0x3500, false},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(testing::Message() << to_string(c.s) << " flags " << std::hex << c.flags);
    EXPECT_EQ(check_flags(c.s, c.flags).empty(), c.accepted) << check_flags(c.s, c.flags);
  }
  EXPECT_EQ(check_flags(Strategy::joint_impedance, 0x3500),
            "cmdFlags 0x3500 not permitted by $stiffness.strategy 30 (joint impedance): it needs 0x0001 and permits 0x0035");
}

// The cell with a remote mirroring what it reads (the applied Cartesian setpoint, cmdJntPos +
// its offset), ready 10, with `flags`.
class KrcStrategy : public test::CellTest {
 protected:
  KrcStrategy() {
    flags = fri::flags::joint_position;
    ready = 10;
  }
  bool start() { return open_and_start(); }
};

// 0x0500 (pose and wrench, as KUKA's Cartesian sample sends): the KRL's 2000 N/m, 200 Nm/rad
// and 0.7 stay; the wrench is applied.
TEST_F(KrcStrategy, CartesianPoseAndWrenchKeepTheKrlsStiffness) {
  config.strategy = Strategy::cart_impedance;
  flags = fri::flags::cart_position | fri::flags::tcp_wrench;
  ASSERT_TRUE(start()) << cell->krc().message();
  EXPECT_EQ(cycle([](fri::CommandData& c) { c.add_tcp_ft[2] = 5; }), CycleOutcome::applied);
  const sim::Command& applied = cell->simulation().command();
  EXPECT_EQ(applied.stiffness, config.hold_stiffness);
  EXPECT_EQ(applied.damping, config.hold_damping);
  EXPECT_NEAR(applied.wrench.head<3>().norm(), 5.0, 1e-5);
  EXPECT_EQ(msr.robot.control, fri::Control::cart_impedance);
}

// Joint position (10): the arm follows jntPos; joint 4 ramped by 0.1 rad in 50 cycles ends
// within 1 mrad, the others stay within 1 mrad.
TEST_F(KrcStrategy, JointPositionTracksJntPos) {
  config.strategy = Strategy::joint_position;
  ASSERT_TRUE(start()) << cell->krc().message();
  EXPECT_EQ(msr.robot.control, fri::Control::position);
  const sim::Vec7 q0 = cell->simulation().q();
  for (int k = 1; k <= 50; ++k) {
    EXPECT_EQ(cycle([&](fri::CommandData& c) {
                for (int i = 0; i < 7; ++i) c.jnt_pos[static_cast<std::size_t>(i)] = static_cast<float>(q0[i] + (i == 3 ? 0.002 * k : 0));
              }),
              CycleOutcome::applied);
  }
  for (int k = 0; k < 50; ++k) cycle([&](fri::CommandData& c) { c.jnt_pos[3] = static_cast<float>(q0[3] + 0.1); });
  const sim::Vec7 dq = cell->simulation().q() - q0;
  EXPECT_NEAR(dq[3], 0.1, 1e-3);
  for (int i = 0; i < 7; ++i)
    if (i != 3) {
      EXPECT_NEAR(dq[i], 0.0, 1e-3) << "joint " << i + 1;
    }
  EXPECT_EQ(cell->krc().events().fallbacks, 0u);
}

// Joint impedance (30): 0x0001 keeps the KRL's joint stiffness and damping; 0x0035 commands
// them: at 500 Nm/rad joint 2 follows a 0.05 rad step within 2 mrad (gravity compensated).
TEST_F(KrcStrategy, JointImpedanceKeepsOrTakesTheGains) {
  config.strategy = Strategy::joint_impedance;
  ASSERT_TRUE(start()) << cell->krc().message();
  EXPECT_EQ(cycle(), CycleOutcome::applied);
  EXPECT_EQ(cell->simulation().control_mode(), sim::ControlMode::joint_impedance);
  EXPECT_EQ(cell->simulation().joint_command().stiffness, config.hold_joint_stiffness);
  EXPECT_EQ(msr.robot.control, fri::Control::joint_impedance);

  flags = fri::flags::joint_position | fri::flags::joint_torque | fri::flags::joint_stiffness | fri::flags::joint_damping;
  ASSERT_TRUE(start()) << cell->krc().message();
  const sim::Vec7 q0 = cell->simulation().q();
  const auto gains = [&](fri::CommandData& c, double dq2) {
    for (int i = 0; i < 7; ++i) c.jnt_pos[static_cast<std::size_t>(i)] = static_cast<float>(q0[i] + (i == 1 ? dq2 : 0));
    c.jnt_stiffness.fill(500);
    c.jnt_damping.fill(0.7f);
  };
  for (int k = 1; k <= 25; ++k) EXPECT_EQ(cycle([&](fri::CommandData& c) { gains(c, 0.002 * k); }), CycleOutcome::applied);
  for (int k = 0; k < 100; ++k) cycle([&](fri::CommandData& c) { gains(c, 0.05); });
  EXPECT_EQ(cell->simulation().joint_command().stiffness, sim::Vec7::Constant(500));
  EXPECT_NEAR(cell->simulation().q()[1] - q0[1], 0.05, 2e-3);
  EXPECT_EQ(cell->krc().events().fallbacks, 0u);
}

TEST_F(KrcStrategy, AFlagSetTheStrategyDoesNotPermitIsRefusedWithTheReason) {
  config.strategy = Strategy::joint_impedance;
  flags = fri::flags::cart_impedance;
  EXPECT_FALSE(start());
  EXPECT_NE(cell->krc().message().find("not permitted by $stiffness.strategy 30"), std::string::npos) << cell->krc().message();
  config.strategy = Strategy::joint_position;
  flags = fri::flags::joint_position | fri::flags::joint_stiffness;
  EXPECT_FALSE(start());
  EXPECT_NE(cell->krc().message().find("strategy 10"), std::string::npos) << cell->krc().message();
}

}  // namespace
}  // namespace incontact::krc
