// The remote-side session: MON mirroring, entry into CMD, flag constancy, re-seeding,
// watchdog, counters and their wrap, and what bad or odd datagrams do.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include <Eigen/Geometry>

#include "fake_skill.hpp"
#include "fri_test_util.hpp"
#include "incontact/port/session.hpp"

namespace incontact::port {
namespace {

using fri::State;
using test::FakeSkill;
using test::measurement;

class SessionTest : public ::testing::Test {
 protected:
  // Feeds one measurement; returns whether a reply came, decoded into `reply`.
  bool feed(const fri::MsrDatagram& m, double now) {
    const auto bytes = test::bytes_of(m);
    return feed_bytes(bytes.data(), bytes.size(), now);
  }
  bool feed_bytes(const std::uint8_t* data, std::size_t size, double now) {
    std::array<std::uint8_t, 512> tx{};
    const std::size_t n = session.step(data, size, now, tx.data(), tx.size());
    if (n == 0) return false;
    EXPECT_EQ(n, fri::kCmdSize);
    EXPECT_TRUE(fri::decode(tx.data(), n, reply).ok());
    return true;
  }
  FakeSkill skill;
  Session<FakeSkill> session{skill};
  fri::CmdDatagram reply;
};

TEST_F(SessionTest, MonitorModeMirrorsTheCommandedPoseWithTheFullFlagSet) {
  fri::MsrDatagram m = measurement(State::mon, 10);
  m.data.cmd_cart_pos = {0, -1, 0, 0.4f, 1, 0, 0, 0.1f, 0, 0, 1, 0.55f};  // 90 deg about z
  m.data.msr_cart_pos = m.data.cmd_cart_pos;
  m.data.msr_cart_pos[3] = 0.401f;  // measured a little off the setpoint
  ASSERT_TRUE(feed(m, 0.0));
  EXPECT_EQ(reply.cmd.cmd_flags, 0x3500u);
  EXPECT_EQ(reply.cmd.cart_pos, m.data.cmd_cart_pos);  // cmdCartPos itself: FRI added nothing yet
  EXPECT_EQ(reply.cmd.add_tcp_ft, (fri::CartArray{0, 0, 0, 0, 0, 0}));
  // Safe stiffness 1000 N/m, 100 Nm/rad: the same in any tool orientation.
  EXPECT_EQ(reply.cmd.cart_stiffness, (fri::CartArray{1000, 1000, 1000, 100, 100, 100}));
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
  EXPECT_NEAR(reply.cmd.cart_stiffness[0], 1000 + 200, 1e-3);  // rate-limited from the safe value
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
  given.stiffness << 1000, 1000, 1000, 100, 100, 100;  // the safe values: no rate limit acts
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

TEST_F(SessionTest, AnOffsetThatIsNotARigidFrameIsRejected) {
  fri::MsrDatagram m = with_offset(State::mon, 1);
  m.data.cmd_cart_pos_fri_offset = {};  // all zero: not a rotation
  EXPECT_FALSE(feed(m, 0.0));
  EXPECT_EQ(session.counters().rejected_frame, 1u);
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
