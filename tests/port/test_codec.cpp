// FRI codec: every field at the offset of docs/fri-wire.md, hand-built golden
// datagrams, and rejection of malformed ones without side effects.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "fri_test_util.hpp"
#include "incontact/port/codec.hpp"

namespace incontact::port {
namespace {

using namespace fri;
using test::peek_f32;
using test::peek_u16;
using test::peek_u32;
using test::poke_f32;
using test::poke_u16;

// Offsets written as in the note: block offset + offset inside the block.
constexpr std::size_t H = 0, K = 8, I = 140, R = 180, D = 216, C = 140;

struct FloatField {
  const char* name;
  std::size_t offset;
  int count;
  std::function<float*(MsrDatagram&)> msr;
  std::function<float*(CmdDatagram&)> cmd;
};

std::vector<FloatField> msr_float_fields() {
  return {
      {"krl.realData", K + 0, 16, [](MsrDatagram& m) { return m.krl.real.data(); }, nullptr},
      {"intf.timestamp", I + 0, 1, [](MsrDatagram& m) { return &m.intf.timestamp; }, nullptr},
      {"intf.desiredMsrSampleTime", I + 8, 1, [](MsrDatagram& m) { return &m.intf.desired_msr_sample_time; }, nullptr},
      {"intf.desiredCmdSampleTime", I + 12, 1, [](MsrDatagram& m) { return &m.intf.desired_cmd_sample_time; }, nullptr},
      {"intf.safetyLimits", I + 16, 1, [](MsrDatagram& m) { return &m.intf.safety_limits; }, nullptr},
      {"stat.answerRate", I + 20, 1, [](MsrDatagram& m) { return &m.intf.stat.answer_rate; }, nullptr},
      {"stat.latency", I + 24, 1, [](MsrDatagram& m) { return &m.intf.stat.latency; }, nullptr},
      {"stat.jitter", I + 28, 1, [](MsrDatagram& m) { return &m.intf.stat.jitter; }, nullptr},
      {"stat.missRate", I + 32, 1, [](MsrDatagram& m) { return &m.intf.stat.miss_rate; }, nullptr},
      {"robot.temperature", R + 8, 7, [](MsrDatagram& m) { return m.robot.temperature.data(); }, nullptr},
      {"msrJntPos", D + 0, 7, [](MsrDatagram& m) { return m.data.msr_jnt_pos.data(); }, nullptr},
      {"msrCartPos", D + 28, 12, [](MsrDatagram& m) { return m.data.msr_cart_pos.data(); }, nullptr},
      {"cmdJntPos", D + 76, 7, [](MsrDatagram& m) { return m.data.cmd_jnt_pos.data(); }, nullptr},
      {"cmdJntPosFriOffset", D + 104, 7, [](MsrDatagram& m) { return m.data.cmd_jnt_pos_fri_offset.data(); }, nullptr},
      {"cmdCartPos", D + 132, 12, [](MsrDatagram& m) { return m.data.cmd_cart_pos.data(); }, nullptr},
      {"cmdCartPosFriOffset", D + 180, 12, [](MsrDatagram& m) { return m.data.cmd_cart_pos_fri_offset.data(); }, nullptr},
      {"msrJntTrq", D + 228, 7, [](MsrDatagram& m) { return m.data.msr_jnt_trq.data(); }, nullptr},
      {"estExtJntTrq", D + 256, 7, [](MsrDatagram& m) { return m.data.est_ext_jnt_trq.data(); }, nullptr},
      {"estExtTcpFT", D + 284, 6, [](MsrDatagram& m) { return m.data.est_ext_tcp_ft.data(); }, nullptr},
      {"jacobian", D + 308, 42, [](MsrDatagram& m) { return m.data.jacobian.data(); }, nullptr},
      {"massMatrix", D + 476, 49, [](MsrDatagram& m) { return m.data.mass_matrix.data(); }, nullptr},
      {"gravity", D + 672, 7, [](MsrDatagram& m) { return m.data.gravity.data(); }, nullptr},
  };
}

std::vector<FloatField> cmd_float_fields() {
  return {
      {"krl.realData", K + 0, 16, nullptr, [](CmdDatagram& c) { return c.krl.real.data(); }},
      {"jntPos", C + 4, 7, nullptr, [](CmdDatagram& c) { return c.cmd.jnt_pos.data(); }},
      {"cartPos", C + 32, 12, nullptr, [](CmdDatagram& c) { return c.cmd.cart_pos.data(); }},
      {"addJntTrq", C + 80, 7, nullptr, [](CmdDatagram& c) { return c.cmd.add_jnt_trq.data(); }},
      {"addTcpFT", C + 108, 6, nullptr, [](CmdDatagram& c) { return c.cmd.add_tcp_ft.data(); }},
      {"jntStiffness", C + 132, 7, nullptr, [](CmdDatagram& c) { return c.cmd.jnt_stiffness.data(); }},
      {"jntDamping", C + 160, 7, nullptr, [](CmdDatagram& c) { return c.cmd.jnt_damping.data(); }},
      {"cartStiffness", C + 188, 6, nullptr, [](CmdDatagram& c) { return c.cmd.cart_stiffness.data(); }},
      {"cartDamping", C + 212, 6, nullptr, [](CmdDatagram& c) { return c.cmd.cart_damping.data(); }},
  };
}

// A value unique to (field, element), so a field written at a wrong offset is caught.
float marker(std::size_t field, int element) { return static_cast<float>(1000 * (field + 1) + element) + 0.25f; }

TEST(FriCodec, EveryMsrFloatFieldAtItsDocumentedOffset) {
  const auto fields = msr_float_fields();
  MsrDatagram m;
  for (std::size_t f = 0; f < fields.size(); ++f)
    for (int e = 0; e < fields[f].count; ++e) fields[f].msr(m)[e] = marker(f, e);
  std::array<std::uint8_t, kMsrSize> b{};
  ASSERT_EQ(encode(m, b.data(), b.size()), kMsrSize);
  std::size_t covered = 0;
  for (std::size_t f = 0; f < fields.size(); ++f) {
    for (int e = 0; e < fields[f].count; ++e)
      EXPECT_EQ(peek_f32(b.data(), fields[f].offset + 4 * e), marker(f, e)) << fields[f].name << "[" << e << "]";
    covered += 4 * static_cast<std::size_t>(fields[f].count);
  }
  // Floats plus the integer fields tested below make up all 916 bytes.
  EXPECT_EQ(covered + 8 + 64 + 4 + 4 + 4 + 8, kMsrSize);
  MsrDatagram back;
  ASSERT_TRUE(decode(b.data(), b.size(), back).ok());
  for (std::size_t f = 0; f < fields.size(); ++f)
    for (int e = 0; e < fields[f].count; ++e) EXPECT_EQ(fields[f].msr(back)[e], marker(f, e)) << fields[f].name;
}

TEST(FriCodec, EveryMsrIntegerFieldAtItsDocumentedOffset) {
  MsrDatagram m;
  m.head.send_seq = 0xA1B2;
  m.head.refl_seq = 0xC3D4;
  for (int i = 0; i < 16; ++i) m.krl.integer[static_cast<std::size_t>(i)] = -100000 * (i + 1);
  m.krl.boolean = 0xBEEF;
  m.krl.fill = 0x1234;
  m.intf.state = State::cmd;
  m.intf.quality = Quality::ok;
  m.intf.stat.miss_counter = 0xDEADBEEF;
  m.robot.power = 0x7F;
  m.robot.control = Control::cart_impedance;
  m.robot.error = 0x0E0E;
  m.robot.warning = 0x0A0A;
  std::array<std::uint8_t, kMsrSize> b{};
  ASSERT_EQ(encode(m, b.data(), b.size()), kMsrSize);
  EXPECT_EQ(peek_u16(b.data(), H + 0), 0xA1B2);
  EXPECT_EQ(peek_u16(b.data(), H + 2), 0xC3D4);
  EXPECT_EQ(peek_u16(b.data(), H + 4), 916);
  EXPECT_EQ(peek_u16(b.data(), H + 6), 0x2006);
  for (int i = 0; i < 16; ++i)
    EXPECT_EQ(static_cast<std::int32_t>(peek_u32(b.data(), K + 64 + 4 * static_cast<std::size_t>(i))), -100000 * (i + 1));
  EXPECT_EQ(peek_u16(b.data(), K + 128), 0xBEEF);
  EXPECT_EQ(peek_u16(b.data(), K + 130), 0x1234);
  EXPECT_EQ(peek_u16(b.data(), I + 4), 2);
  EXPECT_EQ(peek_u16(b.data(), I + 6), 2);
  EXPECT_EQ(peek_u32(b.data(), I + 36), 0xDEADBEEFu);
  EXPECT_EQ(peek_u16(b.data(), R + 0), 0x7F);
  EXPECT_EQ(peek_u16(b.data(), R + 2), 2);
  EXPECT_EQ(peek_u16(b.data(), R + 4), 0x0E0E);
  EXPECT_EQ(peek_u16(b.data(), R + 6), 0x0A0A);
  MsrDatagram back;
  ASSERT_TRUE(decode(b.data(), b.size(), back).ok());
  EXPECT_EQ(back.head.send_seq, 0xA1B2);
  EXPECT_EQ(back.krl.integer[15], -1600000);
  EXPECT_EQ(back.intf.state, State::cmd);
  EXPECT_EQ(back.intf.stat.miss_counter, 0xDEADBEEFu);
  EXPECT_EQ(back.robot.control, Control::cart_impedance);
  EXPECT_EQ(back.robot.warning, 0x0A0A);
}

TEST(FriCodec, EveryCmdFieldAtItsDocumentedOffset) {
  const auto fields = cmd_float_fields();
  CmdDatagram c;
  for (std::size_t f = 0; f < fields.size(); ++f)
    for (int e = 0; e < fields[f].count; ++e) fields[f].cmd(c)[e] = marker(f, e);
  c.head.send_seq = 7;
  c.head.refl_seq = 65535;
  c.krl.integer[0] = 1;
  c.krl.boolean = 0x8001;
  c.cmd.cmd_flags = 0x3500;
  std::array<std::uint8_t, kCmdSize> b{};
  ASSERT_EQ(encode(c, b.data(), b.size()), kCmdSize);
  std::size_t covered = 0;
  for (std::size_t f = 0; f < fields.size(); ++f) {
    for (int e = 0; e < fields[f].count; ++e)
      EXPECT_EQ(peek_f32(b.data(), fields[f].offset + 4 * e), marker(f, e)) << fields[f].name << "[" << e << "]";
    covered += 4 * static_cast<std::size_t>(fields[f].count);
  }
  EXPECT_EQ(covered + 8 + 64 + 4 + 4, kCmdSize);
  EXPECT_EQ(peek_u16(b.data(), 0), 7);
  EXPECT_EQ(peek_u16(b.data(), 2), 65535);
  EXPECT_EQ(peek_u16(b.data(), 4), 376);
  EXPECT_EQ(peek_u16(b.data(), 6), 0x1005);
  EXPECT_EQ(peek_u32(b.data(), K + 64), 1u);
  EXPECT_EQ(peek_u16(b.data(), K + 128), 0x8001);
  EXPECT_EQ(peek_u32(b.data(), C + 0), 0x3500u);
}

// A command datagram written byte by byte from the note, decoded.
TEST(FriCodec, DecodesAHandBuiltCommandDatagram) {
  std::array<std::uint8_t, kCmdSize> b{};
  const std::uint8_t header[8] = {0x02, 0x01, 0xFF, 0xFF, 0x78, 0x01, 0x05, 0x10};  // 0x0102, 0xFFFF, 376, 0x1005
  std::memcpy(b.data(), header, 8);
  const std::uint8_t flags[4] = {0x00, 0x35, 0x00, 0x00};
  std::memcpy(b.data() + 140, flags, 4);
  const std::uint8_t one[4] = {0x00, 0x00, 0x80, 0x3F};      // 1.0f
  const std::uint8_t half[4] = {0x00, 0x00, 0x00, 0x3F};     // 0.5f
  const std::uint8_t m_quarter[4] = {0x00, 0x00, 0x80, 0xBE};  // -0.25f
  const std::uint8_t k1000[4] = {0x00, 0x00, 0x7A, 0x44};    // 1000.0f
  const std::uint8_t k100[4] = {0x00, 0x00, 0xC8, 0x42};     // 100.0f
  const std::uint8_t d07[4] = {0x33, 0x33, 0x33, 0x3F};      // 0.7f
  const std::uint8_t f5[4] = {0x00, 0x00, 0xA0, 0x40};       // 5.0f
  std::memcpy(b.data() + 172 + 0, one, 4);    // cartPos[0]
  std::memcpy(b.data() + 172 + 12, half, 4);  // cartPos[3] = x
  std::memcpy(b.data() + 172 + 20, one, 4);   // cartPos[5]
  std::memcpy(b.data() + 172 + 28, m_quarter, 4);  // cartPos[7] = y
  std::memcpy(b.data() + 172 + 40, one, 4);   // cartPos[10]
  std::memcpy(b.data() + 172 + 44, one, 4);   // cartPos[11] = z
  std::memcpy(b.data() + 248 + 8, f5, 4);     // addTcpFT[2] = Fz
  for (int i = 0; i < 3; ++i) std::memcpy(b.data() + 328 + 4 * i, k1000, 4);
  for (int i = 3; i < 6; ++i) std::memcpy(b.data() + 328 + 4 * i, k100, 4);
  for (int i = 0; i < 6; ++i) std::memcpy(b.data() + 352 + 4 * i, d07, 4);

  CmdDatagram c;
  const DecodeResult r = decode(b.data(), b.size(), c);
  ASSERT_TRUE(r.ok()) << to_string(r.status);
  EXPECT_EQ(c.head.send_seq, 0x0102);
  EXPECT_EQ(c.head.refl_seq, 0xFFFF);
  EXPECT_EQ(c.cmd.cmd_flags, flags::cart_impedance);
  const FrameArray expected_frame = {1, 0, 0, 0.5f, 0, 1, 0, -0.25f, 0, 0, 1, 1};
  EXPECT_EQ(c.cmd.cart_pos, expected_frame);
  EXPECT_EQ(c.cmd.add_tcp_ft[2], 5.0f);
  EXPECT_EQ(c.cmd.cart_stiffness[0], 1000.0f);
  EXPECT_EQ(c.cmd.cart_stiffness[5], 100.0f);
  EXPECT_EQ(c.cmd.cart_damping[4], 0.7f);
  // And encoding it back gives the very same bytes.
  std::array<std::uint8_t, kCmdSize> again{};
  ASSERT_EQ(encode(c, again.data(), again.size()), kCmdSize);
  EXPECT_EQ(again, b);
}

// A measurement datagram written byte by byte: header, state/quality, one frame.
TEST(FriCodec, DecodesAHandBuiltMeasurementDatagram) {
  std::array<std::uint8_t, kMsrSize> b{};
  const std::uint8_t header[8] = {0xFF, 0xFF, 0x10, 0x00, 0x94, 0x03, 0x06, 0x20};  // 65535, 16, 916, 0x2006
  std::memcpy(b.data(), header, 8);
  const std::uint8_t state_quality[4] = {0x01, 0x00, 0x03, 0x00};  // MON, PERFECT
  std::memcpy(b.data() + 144, state_quality, 4);
  const std::uint8_t t10ms[4] = {0x0A, 0xD7, 0x23, 0x3C};  // 0.01f
  std::memcpy(b.data() + 148, t10ms, 4);
  const std::uint8_t power[2] = {0x7F, 0x00};
  std::memcpy(b.data() + 180, power, 2);
  const std::uint8_t m2[4] = {0x00, 0x00, 0x00, 0xC0};  // -2.0f
  std::memcpy(b.data() + 216 + 284 + 12, m2, 4);        // estExtTcpFT[3] = Tz
  MsrDatagram m;
  ASSERT_TRUE(decode(b.data(), b.size(), m).ok());
  EXPECT_EQ(m.head.send_seq, 65535);
  EXPECT_EQ(m.head.refl_seq, 16);
  EXPECT_EQ(m.intf.state, State::mon);
  EXPECT_EQ(m.intf.quality, Quality::perfect);
  EXPECT_EQ(m.intf.desired_msr_sample_time, 0.01f);
  EXPECT_EQ(m.robot.power, 0x7F);
  EXPECT_EQ(m.data.est_ext_tcp_ft[3], -2.0f);
}

class Rejection : public ::testing::Test {
 protected:
  void SetUp() override {
    good = test::measurement(State::cmd, 42);
    bytes = test::bytes_of(good);
    sentinel = test::measurement(State::mon, 9, 0.1f, 0.2f, 0.3f);
    out = sentinel;
  }
  void expect_unchanged() {
    std::array<std::uint8_t, kMsrSize> a = test::bytes_of(out), s = test::bytes_of(sentinel);
    EXPECT_EQ(a, s) << "a rejected datagram changed the output";
  }
  MsrDatagram good, sentinel, out;
  std::array<std::uint8_t, kMsrSize> bytes{};
};

TEST_F(Rejection, WrongSize) {
  for (std::size_t size : {std::size_t{0}, std::size_t{8}, kCmdSize, kMsrSize - 1}) {
    EXPECT_EQ(decode(bytes.data(), size, out).status, DecodeStatus::wrong_size) << size;
    expect_unchanged();
  }
  std::array<std::uint8_t, kMsrSize + 4> longer{};
  std::memcpy(longer.data(), bytes.data(), kMsrSize);
  EXPECT_EQ(decode(longer.data(), longer.size(), out).status, DecodeStatus::wrong_size);
  EXPECT_EQ(decode(nullptr, kMsrSize, out).status, DecodeStatus::wrong_size);
  expect_unchanged();
}

TEST_F(Rejection, WrongPacketSize) {
  poke_u16(bytes.data(), 4, 915);
  EXPECT_EQ(decode(bytes.data(), bytes.size(), out).status, DecodeStatus::wrong_packet_size);
  expect_unchanged();
}

TEST_F(Rejection, WrongId) {
  poke_u16(bytes.data(), 6, kCmdId);
  EXPECT_EQ(decode(bytes.data(), bytes.size(), out).status, DecodeStatus::wrong_id);
  expect_unchanged();
}

TEST_F(Rejection, CommandDecoderRefusesAMeasurement) {
  CmdDatagram c;
  c.cmd.cmd_flags = 77;
  EXPECT_EQ(decode(bytes.data(), bytes.size(), c).status, DecodeStatus::wrong_size);
  std::array<std::uint8_t, kCmdSize> b{};
  ASSERT_EQ(encode(c, b.data(), b.size()), kCmdSize);
  poke_u16(b.data(), 6, kMsrId);
  EXPECT_EQ(decode(b.data(), b.size(), c).status, DecodeStatus::wrong_id);
  EXPECT_EQ(c.cmd.cmd_flags, 77u);
}

// A measurement's non-finite floats are counted, not refused: the session judges the fields
// it reads (session.hpp). The values come through as they are.
TEST_F(Rejection, NonFiniteFloatsOfAMeasurementAreCountedWithTheirFirstOffset) {
  poke_f32(bytes.data(), 216 + 28 + 4 * 3, std::numeric_limits<float>::quiet_NaN());  // msrCartPos[3]
  poke_f32(bytes.data(), 216 + 672, std::numeric_limits<float>::infinity());        // gravity[0]
  const DecodeResult r = decode(bytes.data(), bytes.size(), out);
  EXPECT_EQ(r.status, DecodeStatus::ok);
  EXPECT_EQ(r.non_finite_count, 2);
  EXPECT_EQ(r.first_non_finite_at, 216 + 28 + 12);
  EXPECT_TRUE(std::isnan(out.data.msr_cart_pos[3]));
  EXPECT_TRUE(std::isinf(out.data.gravity[0]));
  EXPECT_EQ(decode(test::bytes_of(good).data(), kMsrSize, out).non_finite_count, 0);
}

// A command's are refused: the KRC may apply any of its values.
TEST(FriCodec, NonFiniteFloatsOfACommandAreRefused) {
  CmdDatagram c;
  c.cmd.cmd_flags = 0x3500;
  std::array<std::uint8_t, kCmdSize> b{};
  ASSERT_EQ(encode(c, b.data(), b.size()), kCmdSize);
  poke_f32(b.data(), 140 + 212 + 4, std::numeric_limits<float>::quiet_NaN());  // cartDamping[1]
  CmdDatagram out;
  out.cmd.cmd_flags = 9;
  const DecodeResult r = decode(b.data(), b.size(), out);
  EXPECT_EQ(r.status, DecodeStatus::non_finite);
  EXPECT_EQ(r.non_finite_count, 1);
  EXPECT_EQ(r.first_non_finite_at, 140 + 212 + 4);
  EXPECT_EQ(out.cmd.cmd_flags, 9u);  // untouched
}

TEST(FriCodec, EncoderRefusesASmallBufferAndStampsSizeAndId) {
  MsrDatagram m;
  m.head.packet_size = 1;
  m.head.datagram_id = 2;
  std::array<std::uint8_t, kMsrSize> b{};
  EXPECT_EQ(encode(m, b.data(), kMsrSize - 1), 0u);
  EXPECT_EQ(peek_u16(b.data(), 4), 0);  // nothing written
  ASSERT_EQ(encode(m, b.data(), b.size()), kMsrSize);
  EXPECT_EQ(peek_u16(b.data(), 4), kMsrSize);
  EXPECT_EQ(peek_u16(b.data(), 6), kMsrId);
}

}  // namespace
}  // namespace incontact::port
