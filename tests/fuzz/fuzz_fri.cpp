// libFuzzer target for the FRI remote side: arbitrary bytes to the codec, and sequences of
// datagrams (raw, header-fixed, or plausible measurements with fuzzed fields) interleaved
// with timeouts to the session, driving a skill whose commands are fuzzed too (NaN, huge).
// Invariants (abort on violation): a decoded datagram re-encodes to the same bytes; every
// reply decodes, is finite, has cmdFlags 0x3500 (so they never change in CMD) and reflects
// the counter of a measurement that was accepted; the skill is only asked in CMD with every
// drive powered.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fuzz_input.hpp"
#include "incontact/port/codec.hpp"
#include "incontact/port/session.hpp"
#include "incontact/port/wire_map.hpp"

namespace {

using namespace incontact;
using namespace incontact::port;
using incontact::fuzz::Input;
using incontact::fuzz::require;

// Datagrams handed to the session over the whole run (libFuzzer counts inputs, each a
// sequence of up to 256 datagrams), printed when the fuzzer exits (toolchain/test.d/30-fuzz.sh).
struct DatagramCount {
  unsigned long long n = 0;
  ~DatagramCount() { std::fprintf(stderr, "fuzz_fri: datagrams through the session: %llu\n", n); }
};
DatagramCount g_datagrams;

// A skill whose output comes from the fuzz input: sane around the seed, or arbitrary floats.
struct FuzzSkill {
  using Scalar = float;
  Input* input = nullptr;
  Pose<float> seeded{};
  std::uint32_t asked = 0;
  void seed(const Pose<float>& p) { seeded = p; }
  ImpedanceCommand<float> command(const Measurement<float>&) {
    ++asked;
    ImpedanceCommand<float> c;
    c.pose = seeded;
    c.stiffness << 500, 500, 500, 50, 50, 50;
    c.damping.setConstant(0.7f);
    const std::uint8_t mode = input->byte();
    if (mode & 1) c.pose.position(mode % 3) += input->f32();
    if (mode & 2) c.pose.orientation(mode % 4) = input->f32();
    if (mode & 4) c.stiffness(mode % 6) = input->f32();
    if (mode & 8) c.damping(mode % 6) = input->f32();
    if (mode & 16) c.wrench(mode % 6) = input->f32();
    return c;
  }
};

template <class T>
void check_codec_round_trip(const std::uint8_t* data, std::size_t size) {
  T d;
  if (!fri::decode(data, size, d).ok()) return;
  std::uint8_t again[fri::kMsrSize];
  const std::size_t n = fri::encode(d, again, sizeof again);
  require(n == size && std::memcmp(again, data, n) == 0);
}

void check_reply(const std::uint8_t* tx, std::size_t n, std::uint16_t expected_refl) {
  require(n == fri::kCmdSize);
  fri::CmdDatagram c;
  require(fri::decode(tx, n, c).ok());  // decode also rejects any non-finite float
  require(c.cmd.cmd_flags == fri::flags::cart_impedance);
  require(c.head.refl_seq == expected_refl);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  check_codec_round_trip<fri::MsrDatagram>(data, size);
  check_codec_round_trip<fri::CmdDatagram>(data, size);

  Input in(data, size);
  FuzzSkill skill;
  skill.input = &in;
  SessionConfig<float> config;
  config.first_send_seq = in.u16();
  Session<FuzzSkill> session(skill, config);
  session.set_ready(in.byte() != 0);
  double now = 0;
  std::uint8_t rx[1024];
  std::uint8_t tx[fri::kCmdSize];
  for (int step = 0; step < 256 && !in.empty(); ++step) {
    now += static_cast<double>(in.byte()) * 0.0005;
    const std::uint8_t op = in.byte();
    std::size_t rx_size = 0;
    switch (op % 4) {
      case 0: {  // raw bytes of any length
        rx_size = in.take(rx, in.u16() % sizeof rx);
        break;
      }
      case 1: {  // arbitrary body behind a correct header
        std::memset(rx, 0, fri::kMsrSize);
        in.take(rx, fri::kMsrSize);
        rx[4] = 0x94;
        rx[5] = 0x03;
        rx[6] = 0x06;
        rx[7] = 0x20;
        rx_size = fri::kMsrSize;
        break;
      }
      case 2: {  // receive timeout
        require(session.step(nullptr, 0, now, tx, sizeof tx) == 0);
        continue;
      }
      default: {  // a plausible measurement with fuzzed counter, state, quality, period,
                  // poses, FRI offset, drive power and fields the session does not read
        fri::MsrDatagram m;
        m.head.send_seq = in.u16();
        m.intf.state = static_cast<fri::State>(in.byte() % 4);
        m.intf.quality = static_cast<fri::Quality>(in.byte() % 4);
        m.intf.desired_msr_sample_time = (in.byte() & 1) ? in.f32() : 0.01f;
        m.robot.power = fri::kAllDrivesPowered;
        m.data.msr_cart_pos = {1, 0, 0, 0.5f, 0, 1, 0, 0, 0, 0, 1, 0.4f};
        m.data.cmd_cart_pos = m.data.msr_cart_pos;
        m.data.cmd_cart_pos_fri_offset = kIdentityFrame;
        const std::uint8_t poke = in.byte();
        if (poke & 1) m.data.msr_cart_pos[poke % 12] = in.f32();
        if (poke & 2) m.data.cmd_cart_pos[poke % 12] = in.f32();
        if (poke & 4) m.data.est_ext_tcp_ft[poke % 6] = in.f32();
        if (poke & 8) m.data.cmd_cart_pos_fri_offset[poke % 12] = in.f32();
        if (poke & 16) m.data.jacobian[poke % 42] = in.f32();
        if (poke & 32) m.data.cmd_jnt_pos[poke % 7] = in.f32();
        if (poke & 64) m.intf.stat.latency = in.f32();
        if (poke & 128) m.robot.power = in.u16();
        rx_size = fri::encode(m, rx, sizeof rx);
        break;
      }
    }
    const std::uint32_t accepted_before = session.counters().accepted;
    const std::uint32_t duplicates_before = session.counters().duplicates;
    const std::uint32_t asked_before = skill.asked;
    const std::size_t n = session.step(rx, rx_size, now, tx, sizeof tx);
    ++g_datagrams.n;
    if (skill.asked != asked_before) {
      const fri::MsrDatagram& m = session.last_measurement();
      require(m.intf.state == fri::State::cmd && m.robot.power == fri::kAllDrivesPowered);
    }
    const bool answered_new = session.counters().accepted != accepted_before;
    const bool answered_duplicate = session.counters().duplicates != duplicates_before;
    require((n > 0) == (answered_new || answered_duplicate));
    if (n > 0) check_reply(tx, n, static_cast<std::uint16_t>(rx[0] | (rx[1] << 8)));
  }
  return 0;
}
