// The simulated KRC's FRI side: quality rule, friStart refusals, fallbacks, fault injection,
// and the measurement filled from the simulated arm.
#include <gtest/gtest.h>

#include <limits>

#include "fake_skill.hpp"
#include "fri_test_util.hpp"
#include "incontact/krc/fault_injector.hpp"
#include "incontact/krc/krc_interface.hpp"
#include "incontact/krc/link_statistics.hpp"
#include "incontact/krc/simulated_robot.hpp"
#include "incontact/port/session.hpp"

namespace incontact::krc {
namespace {

using fri::Quality;
using fri::State;

TEST(LinkStatistics, QualityRule) {
  LinkStatistics s;
  EXPECT_EQ(s.quality(), Quality::unacceptable);
  for (int i = 0; i < 9; ++i) s.record(true, 1e-4);
  EXPECT_EQ(s.quality(), Quality::bad);  // fewer than 10 packets: not judged yet
  s.record(true, 1e-4);
  EXPECT_EQ(s.quality(), Quality::perfect);
  s.record(false, 0);
  EXPECT_EQ(s.quality(), Quality::ok);  // one miss (a = 10/11 >= 0.90)
  s.record(false, 0);
  EXPECT_EQ(s.quality(), Quality::bad);
  s.record(false, 0);
  s.record(false, 0);
  EXPECT_EQ(s.quality(), Quality::bad);
  s.record(false, 0);  // 5 in a row: persistent
  EXPECT_EQ(s.consecutive_misses(), kPersistentMisses);
  EXPECT_EQ(s.quality(), Quality::unacceptable);
  EXPECT_EQ(s.total_misses(), 5u);
}

TEST(LinkStatistics, StatisticsOverTheLastHundredPackets) {
  LinkStatistics s;
  for (int i = 0; i < 100; ++i) s.record(false, 0);
  for (int i = 0; i < 100; ++i) s.record(true, i % 2 == 0 ? 1e-4 : 3e-4);
  const fri::Statistics st = s.statistics();
  EXPECT_FLOAT_EQ(st.answer_rate, 1.0f);  // the misses have aged out of the window
  EXPECT_FLOAT_EQ(st.miss_rate, 0.0f);
  EXPECT_NEAR(st.latency, 2e-4, 1e-9);
  EXPECT_NEAR(st.jitter, 1e-4, 1e-8);
  EXPECT_EQ(st.miss_counter, 100u);
  EXPECT_EQ(s.quality(), Quality::perfect);
}

// A KRC and the real remote session, cycle by cycle without sockets. The arm follows the
// applied setpoint exactly (msrCartPos = it); the KRC reports cmdCartPos = the KRL setpoint
// and the FRI offset, as a real one does.
class KrcLoop : public ::testing::Test {
 protected:
  void cycle(bool deliver = true) {
    fri::MsrDatagram msr = port::test::measurement(State::mon, 0);
    msr.data.msr_cart_pos = krc.applied_setpoint();
    krc.stamp(msr, now);
    last_msr = msr;
    const auto bytes = port::test::bytes_of(msr);
    std::array<std::uint8_t, fri::kCmdSize> tx{};
    const std::size_t n = session.step(bytes.data(), bytes.size(), now, tx.data(), tx.size());
    if (deliver && n > 0) {
      if (corrupt_flags) port::test::poke_u32(tx.data(), 140, 0x3501u ^ 0x0001u ^ 0x0100u);
      krc.receive(tx.data(), n, now + 1e-4);
    }
    applied = krc.end_cycle();
    if (krc.take_fallback()) krc.hold_at(krc.applied_setpoint());  // the robot stops where it is
    now += 0.01;
  }
  double z() const { return port::translation_of<double>(krc.applied_setpoint())(2); }
  port::test::FakeSkill skill;
  port::Session<port::test::FakeSkill> session{skill};
  KrcInterface krc;
  const fri::FrameArray start = port::test::frame_at(0.5f, 0, 0.4f);
  fri::MsrDatagram last_msr{};
  double now = 0;
  bool applied = false;
  bool corrupt_flags = false;
};

TEST_F(KrcLoop, FriStartNeedsQualityThenCommandsAndFollowsTheSkill) {
  krc.fri_open(0.01, start);
  cycle();
  EXPECT_FALSE(krc.fri_start());
  EXPECT_NE(krc.message().find("quality"), std::string::npos) << krc.message();
  for (int i = 0; i < 12; ++i) cycle();
  EXPECT_EQ(krc.quality(), Quality::perfect);
  EXPECT_EQ(krc.remote_status(), 1);
  ASSERT_TRUE(krc.fri_start()) << krc.message();
  EXPECT_EQ(krc.state(), State::cmd);
  for (int i = 0; i < 10; ++i) {
    cycle();
    EXPECT_TRUE(applied);
  }
  EXPECT_NEAR(z(), 0.39, 1e-5);  // the fake skill descends 1 mm per cycle
  EXPECT_EQ(skill.seeds, 1);
  // cmdCartPos stays the KRL setpoint; the offset is what FRI added.
  cycle();
  EXPECT_EQ(last_msr.data.cmd_cart_pos, start);
  EXPECT_NEAR(last_msr.data.cmd_cart_pos_fri_offset[11], -0.010f, 1e-6);
  EXPECT_NEAR(krc.events().max_command_step, 0.001, 1e-6);
}

// The remote's mirror is stale (the setpoint moved after its last answer): friStart refuses.
TEST_F(KrcLoop, FriStartRefusesAPoseThatWouldJump) {
  krc.fri_open(0.01, start);
  for (int i = 0; i < 12; ++i) cycle();
  krc.hold_at(port::test::frame_at(0.5f, 0, 0.45f));
  EXPECT_FALSE(krc.fri_start());
  EXPECT_NE(krc.message().find("deviates"), std::string::npos) << krc.message();
  EXPECT_EQ(krc.events().fri_start_refused, 1u);
}

TEST_F(KrcLoop, FriStartRefusesWhenTheLastCycleWasMissed) {
  krc.fri_open(0.01, start);
  for (int i = 0; i < 60; ++i) cycle();
  cycle(false);
  EXPECT_FALSE(krc.fri_start());
  EXPECT_NE(krc.message().find("no valid command"), std::string::npos) << krc.message();
}

TEST_F(KrcLoop, SingleMissesAreBridgedPersistentOnesFallBack) {
  krc.fri_open(0.01, start);
  for (int i = 0; i < 12; ++i) cycle();
  ASSERT_TRUE(krc.fri_start());
  cycle(false);
  EXPECT_FALSE(applied);
  EXPECT_EQ(krc.state(), State::cmd);
  cycle();
  EXPECT_TRUE(applied);
  for (int i = 0; i < 4; ++i) cycle(false);
  EXPECT_EQ(krc.state(), State::cmd);  // 4 in a row: BAD, still bridged
  cycle(false);
  EXPECT_EQ(krc.state(), State::mon);
  EXPECT_EQ(krc.events().fallbacks, 1u);
  EXPECT_NE(krc.message().find("persistent"), std::string::npos) << krc.message();
}

TEST_F(KrcLoop, ChangedCmdFlagsInCommandModeFallBack) {
  krc.fri_open(0.01, start);
  for (int i = 0; i < 12; ++i) cycle();
  ASSERT_TRUE(krc.fri_start());
  cycle();
  corrupt_flags = true;
  cycle();
  EXPECT_FALSE(applied);
  EXPECT_EQ(krc.state(), State::mon);
  EXPECT_EQ(krc.message(), "FRI fell back to MON: cmdFlags changed during cmd mode");
}

// A fallback leaves the FRI offset in place (the KRL setpoint has not moved): the remote
// mirrors the composition, friStart accepts it and the commands continue from there within
// the remote's step limit (0.25 m/s x 10 ms); the fake skill's first step is 1 mm.
TEST_F(KrcLoop, ReentryIntoCommandModeWithAnFriOffsetDoesNotJump) {
  krc.fri_open(0.01, start);
  for (int i = 0; i < 12; ++i) cycle();
  ASSERT_TRUE(krc.fri_start());
  for (int i = 0; i < 30; ++i) cycle();
  EXPECT_NEAR(z(), 0.37, 1e-5);
  for (int i = 0; i < 5; ++i) cycle(false);  // persistent loss: back to MON
  ASSERT_EQ(krc.state(), State::mon);
  for (int i = 0; i < 12; ++i) cycle();
  // A mirror of cmdCartPos alone would be 30 mm off: friStart would refuse it (5 mm).
  EXPECT_EQ(last_msr.data.cmd_cart_pos, start);
  EXPECT_NEAR(last_msr.data.cmd_cart_pos_fri_offset[11], -0.030f, 1e-6);
  ASSERT_TRUE(krc.fri_start()) << krc.message();
  for (int i = 0; i < 10; ++i) {
    cycle();
    EXPECT_TRUE(applied);
  }
  EXPECT_EQ(skill.seeds, 2);
  EXPECT_EQ(krc.events().fallbacks, 1u);
  EXPECT_EQ(krc.events().fri_start_refused, 0u);
  EXPECT_NEAR(z(), 0.36, 1e-5);
  EXPECT_LE(krc.events().max_command_step, 0.001 + 1e-6);
}

// Drives off in CMD: the KRC applies nothing, the brakes hold the arm, the remote mirrors;
// with the power back the skill is re-seeded there and continues without a jump.
TEST_F(KrcLoop, DrivesOffInCommandModeMirrorThenResumeWithoutAJump) {
  krc.fri_open(0.01, start);
  for (int i = 0; i < 12; ++i) cycle();
  ASSERT_TRUE(krc.fri_start());
  for (int i = 0; i < 10; ++i) cycle();
  const int commands = skill.commands;
  krc.set_drives_powered(false);
  krc.hold_at(krc.applied_setpoint());
  for (int i = 0; i < 20; ++i) {
    cycle();
    EXPECT_FALSE(applied);
    EXPECT_EQ(last_msr.robot.power, 0);
  }
  EXPECT_EQ(skill.commands, commands);  // mirrored, the skill not asked
  EXPECT_EQ(session.counters().drives_off, 20u);
  EXPECT_EQ(krc.state(), State::cmd);
  krc.set_drives_powered(true);
  for (int i = 0; i < 10; ++i) {
    cycle();
    EXPECT_TRUE(applied);
  }
  EXPECT_EQ(skill.seeds, 2);
  EXPECT_EQ(krc.events().fallbacks, 0u);
  EXPECT_NEAR(z(), 0.38, 1e-5);
  EXPECT_LE(krc.events().max_command_step, 0.001 + 1e-6);
}

TEST(KrcValues, OutOfRangeValuesAreNamed) {
  KrcInterface krc;
  fri::CommandData c;
  c.cmd_flags = fri::flags::cart_impedance;  // only the commanded fields are checked
  c.cart_pos = port::test::frame_at(0.5f, 0, 0.4f);
  c.cart_stiffness = {1000, 1000, 1000, 100, 100, 100};
  c.cart_damping = {0.7f, 0.7f, 0.7f, 0.7f, 0.7f, 0.7f};
  EXPECT_EQ(krc.check_values(c), "");
  c.cart_stiffness[4] = 400;
  EXPECT_EQ(krc.check_values(c), "cartStiffness out of range");
  c.cart_stiffness[4] = 100;
  c.add_tcp_ft[2] = 500;
  EXPECT_EQ(krc.check_values(c), "addTcpFT out of range");
  c.add_tcp_ft[2] = 0;
  c.cart_pos[0] = 0.5f;
  EXPECT_EQ(krc.check_values(c), "cartPos is not a rigid transform");
}

TEST(FaultInjector, SeededDropRateAndReproducibility) {
  FaultConfig config;
  config.drop = 0.05;
  config.seed = 7;
  FaultInjector a(config), b(config);
  const std::uint8_t byte = 1;
  int passed_a = 0, passed_b = 0;
  for (int i = 0; i < 20000; ++i) {
    a.send(&byte, 1, i * 0.01);
    b.send(&byte, 1, i * 0.01);
    passed_a += static_cast<int>(a.due(i * 0.01).size());
    passed_b += static_cast<int>(b.due(i * 0.01).size());
  }
  EXPECT_EQ(passed_a, passed_b);
  EXPECT_EQ(a.counters().dropped, b.counters().dropped);
  EXPECT_NEAR(a.counters().dropped / 20000.0, 0.05, 0.006);  // 4 sigma of a binomial
}

TEST(FaultInjector, ReorderDuplicateDelayAndOutage) {
  FaultConfig config;
  config.reorder = 1.0;
  FaultInjector r(config);
  const std::uint8_t one = 1, two = 2;
  r.send(&one, 1, 0);
  EXPECT_TRUE(r.due(0).empty());  // held back
  r.send(&two, 1, 0.01);
  const auto out = r.due(0.01);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0][0], 2);
  EXPECT_EQ(out[1][0], 1);

  FaultConfig dup;
  dup.duplicate = 1.0;
  dup.delay = 1.0;
  dup.delay_s = 0.004;
  FaultInjector d(dup);
  d.send(&one, 1, 0);
  EXPECT_TRUE(d.due(0.003).empty());
  EXPECT_DOUBLE_EQ(d.next_release(), 0.004);
  EXPECT_EQ(d.due(0.004).size(), 2u);

  FaultConfig outage;
  outage.outage_start = 1.0;
  outage.outage_duration = 0.2;
  FaultInjector o(outage);
  o.send(&one, 1, 1.1);
  EXPECT_TRUE(o.due(1.1).empty());
  EXPECT_FALSE(o.pass_answer(1.19));
  EXPECT_TRUE(o.pass_answer(1.2));
  o.send(&one, 1, 1.2);
  EXPECT_EQ(o.due(1.2).size(), 1u);
}

// Faults placed by an event (robot --fault-origin): none before the origin, then outage_start
// counts from it.
TEST(FaultInjector, AnOutageCountsFromItsOrigin) {
  FaultConfig outage;
  outage.outage_start = 0.1;
  outage.outage_duration = 0.05;
  FaultInjector o(outage);
  o.set_origin(std::numeric_limits<double>::infinity());  // the event has not come
  EXPECT_FALSE(o.in_outage(0.12));
  EXPECT_TRUE(o.pass_answer(0.12));
  o.set_origin(3.0);
  EXPECT_FALSE(o.in_outage(3.099));
  EXPECT_TRUE(o.in_outage(3.1));
  EXPECT_TRUE(o.in_outage(3.149));
  EXPECT_FALSE(o.in_outage(3.15));
  const std::uint8_t one = 1;
  o.send(&one, 1, 3.12);
  EXPECT_TRUE(o.due(3.12).empty());
  EXPECT_EQ(o.counters().outage, 1u);
  // Per-datagram faults too act from the origin on.
  FaultConfig lossy;
  lossy.drop = 1.0;
  lossy.drop_answers = 1.0;
  FaultInjector l(lossy);
  l.set_origin(2.0);
  l.send(&one, 1, 1.99);
  EXPECT_EQ(l.due(1.99).size(), 1u);
  EXPECT_TRUE(l.pass_answer(1.99));
  l.send(&one, 1, 2.0);
  EXPECT_TRUE(l.due(2.0).empty());
  EXPECT_FALSE(l.pass_answer(2.0));
  EXPECT_EQ(l.counters().dropped, 1u);
  EXPECT_EQ(l.counters().answers_dropped, 1u);
}

// The arm's half of a measurement, with the TCP turned 0.5 rad about its axis: the wrench and
// the Jacobian are in the task frame (the TCP), the Jacobian's rows in wire order; the
// setpoint half is the KRC's (KRL setpoint and FRI offset).
TEST(SimulatedMeasurement, FilledFromTheArmInTheTaskFrame) {
  sim::SimulationConfig config;
  config.scene = sim::SceneConfig::button_scene();
  config.scene.tool_yaw = 0.5;
  sim::Simulation s(config);
  const Pose<double> tcp = s.tcp_pose();
  const Eigen::Matrix3d r = port::rotation_of(tcp);
  EXPECT_LT((r - Eigen::Matrix3d(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()))).cwiseAbs().maxCoeff(), 1e-4);
  fri::MsrDatagram m;
  fill_measurement(s, m);
  EXPECT_NEAR(m.data.msr_cart_pos[3], tcp.position(0), 1e-6);
  EXPECT_NEAR(m.data.msr_cart_pos[1], r(0, 1), 1e-6);
  for (int i = 0; i < 7; ++i) EXPECT_FLOAT_EQ(m.data.msr_jnt_pos[static_cast<std::size_t>(i)], static_cast<float>(s.q()(i)));
  const sim::Mat67 j = s.jacobian();  // base frame, rows [linear; angular]
  const Eigen::Matrix<double, 3, 7> linear = r.transpose() * j.topRows<3>(), angular = r.transpose() * j.bottomRows<3>();
  for (int c = 0; c < 7; ++c) {
    const auto at = [c](int row) { return static_cast<std::size_t>(7 * row + c); };
    EXPECT_NEAR(m.data.jacobian[at(0)], linear(0, c), 1e-6);   // X
    EXPECT_NEAR(m.data.jacobian[at(1)], linear(1, c), 1e-6);   // Y
    EXPECT_NEAR(m.data.jacobian[at(3)], angular(2, c), 1e-6);  // RZ
    EXPECT_NEAR(m.data.jacobian[at(5)], angular(0, c), 1e-6);  // RX
  }
  EXPECT_GT(std::abs(linear(1, 0) - j(1, 0)), 0.01);  // the rotation matters here
  const sim::Mat7 mm = s.mass_matrix();
  EXPECT_FLOAT_EQ(m.data.mass_matrix[1], static_cast<float>(mm(0, 1)));
  EXPECT_GT(mm(0, 0), 0.0);
  EXPECT_EQ(m.robot.control, fri::Control::cart_impedance);

  KrcInterface krc;
  const fri::FrameArray krl = port::frame_from_pose(tcp);
  krc.fri_open(0.01, krl);
  Pose<double> moved = tcp;
  moved.position(2) -= 0.01;
  krc.hold_at(port::frame_from_pose(moved));
  krc.stamp(m, 0.0);
  EXPECT_EQ(m.data.cmd_cart_pos, krl);
  EXPECT_EQ(m.robot.power, fri::kAllDrivesPowered);
  // The offset is in the KRL setpoint's frame: -10 mm along base z is -10 mm along its z.
  EXPECT_NEAR(m.data.cmd_cart_pos_fri_offset[11], -0.01f, 1e-6);
  EXPECT_NEAR(m.data.cmd_cart_pos_fri_offset[0], 1.0f, 1e-6);
  const fri::FrameArray applied = port::applied_setpoint(m.data);
  EXPECT_NEAR(applied[11], moved.position(2), 1e-6);
  // It encodes and decodes as a valid measurement.
  const auto bytes = port::test::bytes_of(m);
  fri::MsrDatagram back;
  const fri::DecodeResult decoded = fri::decode(bytes.data(), bytes.size(), back);
  EXPECT_TRUE(decoded.ok());
  EXPECT_EQ(decoded.non_finite_count, 0);
}

}  // namespace
}  // namespace incontact::krc
