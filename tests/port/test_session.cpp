// The remote-side session: MON mirroring, entry into CMD, flag constancy, re-seeding,
// counters and their wrap, the FRI offset, the feed, and what bad or odd datagrams do (the
// watchdog and link losses: test_session_link.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include <Eigen/Geometry>

#include "session_test.hpp"

namespace incontact::port {
namespace {

using fri::State;
using test::FakeSkill;
using test::measurement;
using test::SessionTest;


TEST_F(SessionTest, MonitorModeMirrorsTheCommandedPoseWithTheFullFlagSet) {
  fri::MsrDatagram m = measurement(State::mon, 10);
  m.data.cmd_cart_pos = {0, -1, 0, 0.4f, 1, 0, 0, 0.1f, 0, 0, 1, 0.55f};  // 90 deg about z
  m.data.msr_cart_pos = m.data.cmd_cart_pos;
  m.data.msr_cart_pos[3] = 0.401f;  // measured a little off the setpoint
  ASSERT_TRUE(feed(m, 0.0));
  EXPECT_EQ(reply.cmd.cmd_flags, 0x3500u);
  EXPECT_EQ(reply.cmd.cart_pos, m.data.cmd_cart_pos);  // cmdCartPos itself: FRI added nothing yet
  EXPECT_EQ(reply.cmd.add_tcp_ft, (fri::CartArray{0, 0, 0, 0, 0, 0}));
  // The KRL program's 2000 N/m, 200 Nm/rad (incontact_fri.src): the same in any tool orientation.
  EXPECT_EQ(reply.cmd.cart_stiffness, (fri::CartArray{2000, 2000, 2000, 200, 200, 200}));
  EXPECT_EQ(reply.cmd.cart_damping, (fri::CartArray{0.7f, 0.7f, 0.7f, 0.7f, 0.7f, 0.7f}));
  EXPECT_EQ(reply.head.refl_seq, 10);
  EXPECT_EQ(reply.krl.integer[0], static_cast<std::int32_t>(RemoteStatus::ready));
  EXPECT_EQ(session.state(), LinkState::monitoring);
  EXPECT_EQ(skill.seeds, 0);
  EXPECT_EQ(skill.commands, 0);
}

TEST_F(SessionTest, EntryIntoCommandModeSeedsFromTheMirroredPoseThenCommands) {
  ASSERT_TRUE(feed(measurement(State::mon, 1, 0.5f, 0.0f, 0.4f), 0.00));
  ASSERT_TRUE(feed(measurement(State::cmd, 2, 0.5f, 0.0f, 0.4f), 0.01));
  EXPECT_EQ(skill.seeds, 1);
  EXPECT_NEAR(skill.seeded.position(2), 0.4, 1e-7);
  EXPECT_EQ(session.state(), LinkState::commanding);
  EXPECT_EQ(reply.cmd.cmd_flags, 0x3500u);
  EXPECT_NEAR(reply.cmd.cart_pos[11], 0.399f, 1e-6);  // the skill's first step
  EXPECT_EQ(reply.krl.integer[0], static_cast<std::int32_t>(RemoteStatus::commanding));
  for (std::uint16_t s = 3; s < 50; ++s) {
    ASSERT_TRUE(feed(measurement(State::cmd, s), 0.01 * s));
    EXPECT_EQ(reply.cmd.cmd_flags, 0x3500u) << "cmdFlags must never change in CMD";
  }
  EXPECT_EQ(skill.seeds, 1);
  EXPECT_EQ(skill.commands, 48);
  EXPECT_EQ(session.counters().cycles_commanded, 48u);
}

TEST_F(SessionTest, ReentryIntoCommandModeReseedsAndNeverResumesStaleTargets) {
  feed(measurement(State::mon, 1, 0.5f, 0, 0.4f), 0.00);
  for (std::uint16_t s = 2; s < 12; ++s) feed(measurement(State::cmd, s, 0.5f, 0, 0.4f), 0.01 * s);
  EXPECT_NEAR(reply.cmd.cart_pos[11], 0.39f, 1e-6);
  // The KRC drops to MON; its setpoint is now elsewhere (e.g. moved by the KRL program).
  feed(measurement(State::mon, 12, 0.3f, 0.1f, 0.6f), 0.12);
  EXPECT_EQ(reply.cmd.cart_pos[3], 0.3f);
  EXPECT_EQ(reply.cmd.cart_pos[11], 0.6f);
  feed(measurement(State::cmd, 13, 0.3f, 0.1f, 0.6f), 0.13);
  EXPECT_EQ(skill.seeds, 2);
  EXPECT_NEAR(skill.seeded.position(0), 0.3, 1e-7);
  EXPECT_NEAR(reply.cmd.cart_pos[11], 0.599f, 1e-6);
  EXPECT_NEAR(reply.cmd.cart_pos[3], 0.3f, 1e-7);
}

TEST_F(SessionTest, SequenceCountersReflectAndWrap) {
  SessionConfig<double> config;
  config.first_send_seq = 65534;
  Session<FakeSkill> wrapping(skill, config);
  std::array<std::uint8_t, fri::kCmdSize> tx{};
  const std::uint16_t krc_seqs[4] = {65534, 65535, 0, 1};
  const std::uint16_t own_seqs[4] = {65534, 65535, 0, 1};
  for (int i = 0; i < 4; ++i) {
    const auto bytes = test::bytes_of(measurement(State::cmd, krc_seqs[i]));
    ASSERT_EQ(wrapping.step(bytes.data(), bytes.size(), 0.01 * i, tx.data(), tx.size()), fri::kCmdSize) << i;
    EXPECT_EQ(test::peek_u16(tx.data(), 0), own_seqs[i]);
    EXPECT_EQ(test::peek_u16(tx.data(), 2), krc_seqs[i]);
  }
  EXPECT_EQ(wrapping.counters().stale, 0u);
  EXPECT_EQ(wrapping.counters().accepted, 4u);
  EXPECT_EQ(skill.seeds, 1);
}

TEST_F(SessionTest, MalformedDatagramsAreCountedAndChangeNothing) {
  feed(measurement(State::cmd, 1), 0.00);
  feed(measurement(State::cmd, 2), 0.01);
  const fri::CmdDatagram before = session.last_reply();
  const int commands = skill.commands;
  auto bytes = test::bytes_of(measurement(State::mon, 3, 0.1f, 0.1f, 0.1f));
  EXPECT_FALSE(feed_bytes(bytes.data(), 100, 0.02));
  test::poke_u16(bytes.data(), 4, 900);
  EXPECT_FALSE(feed_bytes(bytes.data(), bytes.size(), 0.02));
  test::poke_u16(bytes.data(), 4, 916);
  test::poke_u16(bytes.data(), 6, 0x1005);
  EXPECT_FALSE(feed_bytes(bytes.data(), bytes.size(), 0.02));
  test::poke_u16(bytes.data(), 6, 0x2006);
  test::poke_f32(bytes.data(), 216 + 28, std::numeric_limits<float>::quiet_NaN());
  EXPECT_FALSE(feed_bytes(bytes.data(), bytes.size(), 0.02));
  fri::MsrDatagram skewed = measurement(State::mon, 3);
  skewed.data.msr_cart_pos[0] = 2.0f;  // not a rotation
  EXPECT_FALSE(feed(skewed, 0.02));
  const SessionCounters& c = session.counters();
  EXPECT_EQ(c.rejected_size, 1u);
  EXPECT_EQ(c.rejected_packet_size, 1u);
  EXPECT_EQ(c.rejected_id, 1u);
  EXPECT_EQ(c.rejected_non_finite, 1u);
  EXPECT_EQ(c.rejected_frame, 1u);
  EXPECT_EQ(c.received, 7u);
  EXPECT_EQ(c.replies, 2u);
  EXPECT_EQ(skill.commands, commands);
  EXPECT_EQ(session.state(), LinkState::commanding);
  EXPECT_EQ(session.last_reply().cmd.cart_pos, before.cmd.cart_pos);
  // The next good one continues from the same state, not seeded again.
  ASSERT_TRUE(feed(measurement(State::cmd, 3), 0.02));
  EXPECT_EQ(skill.seeds, 1);
  EXPECT_EQ(reply.head.send_seq, 2);
}

TEST_F(SessionTest, DuplicateIsAnsweredWithTheSameCommandAndStaleIsDropped) {
  feed(measurement(State::cmd, 100), 0.00);
  feed(measurement(State::cmd, 101), 0.01);
  const fri::FrameArray pose = reply.cmd.cart_pos;
  ASSERT_TRUE(feed(measurement(State::cmd, 101), 0.011));
  EXPECT_EQ(reply.cmd.cart_pos, pose);
  EXPECT_EQ(reply.head.refl_seq, 101);
  EXPECT_EQ(reply.head.send_seq, 2);
  EXPECT_EQ(skill.commands, 2);
  EXPECT_FALSE(feed(measurement(State::cmd, 99), 0.012));
  EXPECT_EQ(session.counters().duplicates, 1u);
  EXPECT_EQ(session.counters().stale, 1u);
  EXPECT_EQ(skill.commands, 2);
}

TEST_F(SessionTest, NonFiniteSkillOutputHoldsTheLastValidCommand) {
  feed(measurement(State::cmd, 1), 0.00);
  feed(measurement(State::cmd, 2), 0.01);
  const fri::FrameArray held = reply.cmd.cart_pos;
  ImpedanceCommand<double> bad;
  bad.pose.position << 0.5, std::numeric_limits<double>::quiet_NaN(), 0.4;
  skill.next = bad;
  ASSERT_TRUE(feed(measurement(State::cmd, 3), 0.02));
  EXPECT_EQ(reply.cmd.cart_pos, held);
  EXPECT_EQ(session.limit_counters().non_finite_held, 1u);
  EXPECT_EQ(reply.cmd.cmd_flags, 0x3500u);
}

TEST_F(SessionTest, FirstCommandAfterEntryCannotJumpAwayFromTheSetpoint) {
  ImpedanceCommand<double> far;
  far.pose.position << 0.9, 0.3, 0.1;
  far.stiffness << 5000, 5000, 5000, 300, 300, 300;
  far.damping.setConstant(0.7);
  skill.next = far;
  feed(measurement(State::mon, 1, 0.5f, 0, 0.4f), 0.0);
  feed(measurement(State::cmd, 2, 0.5f, 0, 0.4f), 0.01);
  const Vec3<double> sent(reply.cmd.cart_pos[3], reply.cmd.cart_pos[7], reply.cmd.cart_pos[11]);
  EXPECT_NEAR((sent - Vec3<double>(0.5, 0, 0.4)).norm(), 0.25 * 0.01, 1e-6);
  // rate-limited from the safe value (the KRL's 2000 N/m) by 200 N/m per cycle
  EXPECT_NEAR(reply.cmd.cart_stiffness[0], 2000 + 200, 1e-3);
}

TEST_F(SessionTest, NotReadyOnlyMirrorsEvenInCommandMode) {
  session.set_ready(false);
  fri::MsrDatagram m = measurement(State::cmd, 5, 0.2f, 0.2f, 0.2f);
  ASSERT_TRUE(feed(m, 0.0));
  EXPECT_EQ(reply.cmd.cart_pos, m.data.cmd_cart_pos);
  EXPECT_EQ(reply.krl.integer[0], static_cast<std::int32_t>(RemoteStatus::not_ready));
  EXPECT_EQ(skill.seeds, 0);
  EXPECT_EQ(session.state(), LinkState::monitoring);
}

TEST_F(SessionTest, MeasuredWrenchReachesTheSkillInBaseFrameToolOnEnvironment) {
  fri::MsrDatagram m = measurement(State::cmd, 1);
  m.data.msr_cart_pos = {1, 0, 0, 0.5f, 0, -1, 0, 0, 0, 0, -1, 0.4f};  // tool pointing down
  m.data.cmd_cart_pos = m.data.msr_cart_pos;
  m.data.est_ext_tcp_ft = {0, 0, -4, 0, 0, 0};  // environment pushes the tool back along -z_tcp = +z base
  feed(m, 0.0);
  EXPECT_NEAR(skill.last_measurement.wrench(2), -4.0, 1e-6);  // tool pushes down on the button
}

// command_from_wire (wire_map.hpp) inverts the reply's encoding: a command inside every limit
// comes back from the datagram as the skill gave it, with the tool pointing down.
TEST_F(SessionTest, AReplyDecodesBackToTheCommandTheSkillGave) {
  fri::MsrDatagram m = measurement(State::mon, 1);
  m.data.msr_cart_pos = {1, 0, 0, 0.5f, 0, -1, 0, 0, 0, 0, -1, 0.4f};  // tool pointing down
  m.data.cmd_cart_pos = m.data.msr_cart_pos;
  ImpedanceCommand<double> given;
  given.pose.position << 0.5, 0.0, 0.4;
  given.pose.orientation << 0, 1, 0, 0;  // w x y z: pi about base x, tool down
  given.wrench << 1.5, -0.5, -1.8, 0.1, -0.05, 0.15;
  given.stiffness = SessionConfig<double>{}.safe_stiffness;  // no rate limit acts
  given.damping << 0.7, 0.6, 0.5, 0.4, 0.3, 0.2;
  skill.next = given;
  feed(m, 0.0);
  m.head.send_seq = 2;
  m.intf.state = State::cmd;
  ASSERT_TRUE(feed(m, 0.01));
  ASSERT_EQ(skill.commands, 1);
  const ImpedanceCommand<double> back =
      command_from_wire<double>(reply.cmd, rotation_of<double>(m.data.msr_cart_pos));
  EXPECT_TRUE(back.pose.position.isApprox(given.pose.position, 1e-6)) << back.pose.position.transpose();
  EXPECT_NEAR(std::abs(back.pose.orientation.dot(given.pose.orientation)), 1.0, 1e-6);
  EXPECT_TRUE(back.wrench.isApprox(given.wrench, 1e-6)) << back.wrench.transpose();
  EXPECT_TRUE(back.stiffness.isApprox(given.stiffness, 1e-6)) << back.stiffness.transpose();
  EXPECT_TRUE(back.damping.isApprox(given.damping, 1e-6)) << back.damping.transpose();
}

// The FRI offset (docs/fri-port.md): a real KRC reports the KRL setpoint in cmdCartPos and what
// FRI added in cmdCartPosFriOffset; it applies their composition cmdCartPos * offset. The
// expected frames here are built with Eigen's Isometry3d, not with wire_map.hpp.
Eigen::Isometry3d isometry(const fri::FrameArray& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = f[static_cast<std::size_t>(4 * i + j)];
    t.translation()(i) = f[static_cast<std::size_t>(4 * i + 3)];
  }
  return t;
}

fri::FrameArray krl_setpoint_turned() {  // 90 deg about z, at (0.4, 0.1, 0.55)
  return {0, -1, 0, 0.4f, 1, 0, 0, 0.1f, 0, 0, 1, 0.55f};
}

fri::FrameArray fri_offset() {  // 30 mm along the setpoint's x, -20 mm along its z, 0.1 rad about its y
  const float c = std::cos(0.1f), s = std::sin(0.1f);
  return {c, 0, s, 0.03f, 0, 1, 0, 0, -s, 0, c, -0.02f};
}

fri::MsrDatagram with_offset(State state, std::uint16_t seq) {
  fri::MsrDatagram m = measurement(state, seq);
  m.data.cmd_cart_pos = krl_setpoint_turned();
  m.data.cmd_cart_pos_fri_offset = fri_offset();
  const Eigen::Isometry3d applied = isometry(krl_setpoint_turned()) * isometry(fri_offset());
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m.data.msr_cart_pos[static_cast<std::size_t>(4 * i + j)] = static_cast<float>(applied.linear()(i, j));
    m.data.msr_cart_pos[static_cast<std::size_t>(4 * i + 3)] = static_cast<float>(applied.translation()(i));
  }
  return m;
}

TEST_F(SessionTest, MonitorModeMirrorsTheKrlSetpointComposedWithTheFriOffset) {
  ASSERT_TRUE(feed(with_offset(State::mon, 1), 0.0));
  const Eigen::Isometry3d want = isometry(krl_setpoint_turned()) * isometry(fri_offset());
  const Eigen::Isometry3d got = isometry(reply.cmd.cart_pos);
  EXPECT_LT((got.translation() - want.translation()).norm(), 1e-7);
  EXPECT_LT((got.linear() - want.linear()).cwiseAbs().maxCoeff(), 1e-7);
  // The offset's 30 mm along the turned setpoint's x is +30 mm along base y.
  EXPECT_NEAR(reply.cmd.cart_pos[7], 0.1f + 0.03f, 1e-6);
  EXPECT_NEAR(reply.cmd.cart_pos[11], 0.55f - 0.02f, 1e-6);
  EXPECT_EQ(session.state(), LinkState::monitoring);
}

// Re-entry into CMD with an offset still active: seeded from the applied setpoint, and the
// first command moves at most the limits' step from it (not by the whole offset).
TEST_F(SessionTest, EntryIntoCommandModeSeedsFromTheAppliedSetpointWithItsOffset) {
  ImpedanceCommand<double> far;  // a skill that wants to be far away at once
  far.pose.position << 0.9, 0.3, 0.1;
  far.stiffness << 1000, 1000, 1000, 100, 100, 100;
  skill.next = far;
  feed(with_offset(State::mon, 1), 0.0);
  ASSERT_TRUE(feed(with_offset(State::cmd, 2), 0.01));
  const Eigen::Isometry3d applied = isometry(krl_setpoint_turned()) * isometry(fri_offset());
  EXPECT_LT((skill.seeded.position - applied.translation()).norm(), 1e-7);
  const Eigen::Quaterniond q(applied.linear());
  EXPECT_NEAR(std::abs(skill.seeded.orientation.dot(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()))), 1.0, 1e-7);
  const Eigen::Vector3d sent(reply.cmd.cart_pos[3], reply.cmd.cart_pos[7], reply.cmd.cart_pos[11]);
  EXPECT_NEAR((sent - applied.translation()).norm(), 0.25 * 0.01, 1e-6);  // one step, no jump
}

// An all-zero offset (what a KRC may send while FRI has added nothing) is no offset: answered
// in MON and CMD as the identity would be, counted; any other non-rigid offset is rejected.
TEST_F(SessionTest, AnAllZeroOffsetIsNoOffsetAndOtherNonRigidOffsetsAreRejected) {
  fri::MsrDatagram m = with_offset(State::mon, 1);
  m.data.cmd_cart_pos_fri_offset = {};
  ASSERT_TRUE(feed(m, 0.0));
  EXPECT_EQ(reply.cmd.cart_pos, m.data.cmd_cart_pos);
  fri::MsrDatagram c = with_offset(State::cmd, 2);
  c.data.cmd_cart_pos_fri_offset = {};
  ASSERT_TRUE(feed(c, 0.01));
  EXPECT_EQ(session.state(), LinkState::commanding);
  EXPECT_LT((isometry(session.last_measurement().data.cmd_cart_pos).translation() -
             Eigen::Vector3d(skill.seeded.position)).norm(), 1e-7);
  EXPECT_EQ(session.counters().zero_offsets, 2u);
  EXPECT_EQ(session.counters().rejected_frame, 0u);
  fri::MsrDatagram scaled = with_offset(State::cmd, 3);
  scaled.data.cmd_cart_pos_fri_offset = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0};  // not a rotation
  EXPECT_FALSE(feed(scaled, 0.02));
  EXPECT_EQ(session.counters().rejected_frame, 1u);
  EXPECT_EQ(session.counters().zero_offsets, 2u);
}

// Without feed-forward (condition 1) the reply's addTcpFT is zero, the pose and gains as given.
TEST(SessionFeed, WithoutFeedForwardNoWrenchIsSent) {
  test::FakeSkill skill;
  ImpedanceCommand<double> given;
  given.pose.position << 0.5, 0.0, 0.399;
  given.wrench << 1.5, -0.5, -1.8, 0.1, -0.05, 0.15;
  given.stiffness = SessionConfig<double>{}.safe_stiffness;
  given.damping.setConstant(0.7);
  skill.next = given;
  SessionConfig<double> config;
  config.feed_forward = false;
  Session<test::FakeSkill> session(skill, config);
  std::array<std::uint8_t, fri::kCmdSize> tx{};
  for (std::uint16_t seq : {std::uint16_t{1}, std::uint16_t{2}}) {
    const auto bytes = test::bytes_of(measurement(seq == 1 ? State::mon : State::cmd, seq));
    ASSERT_EQ(session.step(bytes.data(), bytes.size(), 0.01 * seq, tx.data(), tx.size()), fri::kCmdSize);
  }
  fri::CmdDatagram reply;
  ASSERT_TRUE(fri::decode(tx.data(), tx.size(), reply).ok());
  EXPECT_EQ(skill.commands, 1);
  EXPECT_EQ(reply.cmd.add_tcp_ft, (fri::CartArray{0, 0, 0, 0, 0, 0}));
  EXPECT_NEAR(reply.cmd.cart_pos[11], 0.399f, 1e-6);
  EXPECT_EQ(reply.cmd.cart_stiffness, (fri::CartArray{2000, 2000, 2000, 200, 200, 200}));
}

// The mirror's impedance is the KRL program's, read from the program itself.
TEST(KrlProgram, HoldsTheImpedanceTheMirrorCommands) {
  std::ifstream in(INCONTACT_KRL_PROGRAM);
  ASSERT_TRUE(in) << INCONTACT_KRL_PROGRAM;
  std::map<std::string, double> held;
  const std::string fields[] = {"cpstiffness", "rotstiffness", "cpdamping", "rotdamping"};
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string name, equals;
    double v = 0;
    if (!(words >> name >> equals >> v) || equals != "=") continue;
    for (const std::string& f : fields)
      if (name == "$stiffness." + f) held[f] = v;
  }
  ASSERT_EQ(held.size(), 4u);
  const SessionConfig<double> config;
  EXPECT_EQ(config.safe_stiffness, (Vec6<double>() << Vec3<double>::Constant(held["cpstiffness"]),
                                    Vec3<double>::Constant(held["rotstiffness"])).finished());
  EXPECT_EQ(held["cpdamping"], held["rotdamping"]);
  EXPECT_EQ(config.safe_damping, Vec6<double>::Constant(held["cpdamping"]));
}

// Drive power (KUKA's remote mirrors unless in CMD with power on): the skill commands only in
// CMD with all 7 drives powered (robot.power 0x7F); with any drive off it mirrors, and is
// re-seeded when the power is back.
TEST_F(SessionTest, CommandsOnlyInCommandModeWithEveryDrivePowered) {
  feed(measurement(State::mon, 1), 0.00);
  ASSERT_TRUE(feed(measurement(State::cmd, 2), 0.01));
  EXPECT_EQ(session.state(), LinkState::commanding);
  EXPECT_EQ(skill.commands, 1);
  EXPECT_EQ(skill.seeds, 1);
  std::uint16_t seq = 3;
  for (std::uint16_t power : {std::uint16_t{0}, std::uint16_t{0x3F}, std::uint16_t{0x7E}, std::uint16_t{0xFF}}) {
    fri::MsrDatagram off = measurement(State::cmd, seq, 0.5f, 0, 0.38f);
    off.robot.power = power;
    ASSERT_TRUE(feed(off, 0.01 * seq++));
    EXPECT_EQ(session.state(), LinkState::monitoring) << power;
    EXPECT_EQ(reply.cmd.cart_pos, off.data.cmd_cart_pos) << power;  // mirrored
    EXPECT_EQ(reply.krl.integer[0], static_cast<std::int32_t>(RemoteStatus::ready));
    EXPECT_EQ(skill.commands, 1) << power;
  }
  EXPECT_EQ(session.counters().drives_off, 4u);
  ASSERT_TRUE(feed(measurement(State::cmd, seq, 0.5f, 0, 0.38f), 0.01 * seq));
  EXPECT_EQ(session.state(), LinkState::commanding);
  EXPECT_EQ(skill.seeds, 2);  // re-seeded where the braked arm's setpoint is
  EXPECT_NEAR(skill.seeded.position(2), 0.38, 1e-7);
  EXPECT_EQ(skill.commands, 2);
}

// What the skill reads stays strict (poses, FRI offset, wrench, clock, state, quality); NaN
// or infinity in the other fields is counted and the measurement answered. The reply carries
// no NaN (jntPos, not flagged, is zero when the joint setpoint is not finite).
TEST_F(SessionTest, NonFiniteValuesTheSkillDoesNotReadAreCountedNotFatal) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  feed(measurement(State::mon, 1), 0.00);
  fri::MsrDatagram m = measurement(State::cmd, 2);
  m.intf.stat.answer_rate = nan;
  m.intf.stat.latency = inf;
  m.intf.stat.jitter = nan;
  m.intf.stat.miss_rate = -inf;
  m.intf.safety_limits = nan;
  m.intf.desired_cmd_sample_time = nan;
  m.robot.temperature[3] = nan;
  m.data.jacobian.fill(nan);
  m.data.mass_matrix[8] = inf;
  m.data.mass_matrix[48] = nan;
  m.data.gravity.fill(nan);
  m.data.msr_jnt_pos[0] = nan;
  m.data.cmd_jnt_pos[6] = nan;
  m.data.msr_jnt_trq[2] = inf;
  m.data.est_ext_jnt_trq[1] = nan;
  m.krl.real[5] = nan;
  ASSERT_TRUE(feed(m, 0.01));  // answered and commanded
  EXPECT_EQ(session.counters().non_finite_unread, 1u);
  EXPECT_EQ(session.counters().rejected_non_finite, 0u);
  EXPECT_EQ(session.state(), LinkState::commanding);
  EXPECT_EQ(skill.commands, 1);
  EXPECT_NEAR(reply.cmd.cart_pos[11], 0.399f, 1e-6);
  EXPECT_EQ(reply.cmd.jnt_pos, fri::JointArray{});
  // The sample time is read: not usable, the default period stands in.
  fri::MsrDatagram bad_period = measurement(State::cmd, 3);
  bad_period.intf.desired_msr_sample_time = nan;
  ASSERT_TRUE(feed(bad_period, 0.02));
  EXPECT_EQ(session.period(), 0.01);
  EXPECT_EQ(session.counters().non_finite_unread, 2u);

  // Each field the session reads, one NaN at a time: rejected, nothing answered or stepped.
  const std::function<void(fri::MsrDatagram&)> poisons[] = {
      [&](fri::MsrDatagram& d) { d.data.msr_cart_pos[3] = nan; },
      [&](fri::MsrDatagram& d) { d.data.cmd_cart_pos[0] = inf; },
      [&](fri::MsrDatagram& d) { d.data.cmd_cart_pos_fri_offset[7] = nan; },
      [&](fri::MsrDatagram& d) { d.data.est_ext_tcp_ft[4] = nan; },
      [&](fri::MsrDatagram& d) { d.intf.timestamp = inf; },
  };
  std::uint16_t seq = 4;
  for (const auto& poison : poisons) {
    fri::MsrDatagram p = measurement(State::cmd, seq++);
    poison(p);
    EXPECT_FALSE(feed(p, 0.01 * seq));
  }
  EXPECT_EQ(session.counters().rejected_non_finite, 5u);
  EXPECT_EQ(skill.commands, 2);
}

TEST_F(SessionTest, UnknownStateOrQualityIsRejected) {
  fri::MsrDatagram m = measurement(State::cmd, 1);
  m.intf.state = static_cast<State>(3);
  EXPECT_FALSE(feed(m, 0.0));
  m.intf.state = State::cmd;
  m.intf.quality = static_cast<fri::Quality>(4);
  EXPECT_FALSE(feed(m, 0.0));
  EXPECT_EQ(session.counters().rejected_state, 2u);
  EXPECT_EQ(skill.commands, 0);
}

}  // namespace
}  // namespace incontact::port
