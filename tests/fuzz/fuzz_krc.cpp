// libFuzzer target for the simulated KRC in each strategy (10, 20, 30): command datagrams from
// the fuzz input (the right size; raw bytes, a correct header over any body, or a mirror of
// the applied setpoint with fuzzed fields: NaN, infinities, huge values, steps, turns, flags,
// a walk of valid commands) answer the KRC's measurements, one per period, while the KRC cell steps the real ODE arm
// in the button scene; the KRL program's calls (friStart when the remote is ready, friStop)
// and drive power come from the input too. Invariants (abort on violation): the simulation
// never leaves its valid state (no blow-up, no rejected command) and the arm's joint state
// stays finite; a command is only applied in CMD with every drive powered. The physics is
// built without instrumentation (sim/CMakeLists.txt), the KRC with it.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

#include "fuzz_input.hpp"
#include "incontact/krc/krc_cell.hpp"
#include "incontact/port/codec.hpp"
#include "incontact/port/wire_map.hpp"

namespace {

using namespace incontact;
using incontact::fuzz::Input;
using incontact::fuzz::require;
namespace fri = port::fri;

// Datagrams handed to the KRC over the whole run (each input a sequence of up to 256),
// printed when the fuzzer exits (toolchain/test.d/30-fuzz.sh, toolchain/fuzz-long.sh).
struct DatagramCount {
  unsigned long long n = 0;
  ~DatagramCount() { std::fprintf(stderr, "fuzz_krc: datagrams through the KRC: %llu\n", n); }
};
DatagramCount g_datagrams;

// A byte as a value in [-1, 1].
double signed_unit(std::uint8_t b) { return (static_cast<double>(b) - 127.5) / 127.5; }

// The remote's mirror of the applied setpoint (the strategy's flags: 0x3500, 0x0001, 0x0035;
// ready), then fuzzed.
void plausible_command(Input& in, const krc::KrcCell& cell, const fri::MsrDatagram& msr, fri::CmdDatagram& c) {
  const krc::Strategy strategy = cell.krc().strategy();
  c.cmd.cmd_flags = strategy == krc::Strategy::cart_impedance    ? fri::flags::cart_impedance
                    : strategy == krc::Strategy::joint_impedance ? 0x0035u
                                                                 : fri::flags::joint_position;
  c.cmd.cart_pos = cell.krc().applied_setpoint();
  for (std::size_t i = 0; i < fri::kJoints; ++i) c.cmd.jnt_pos[i] = msr.data.cmd_jnt_pos[i] + msr.data.cmd_jnt_pos_fri_offset[i];
  c.cmd.cart_stiffness = {2000, 2000, 2000, 200, 200, 200};
  c.cmd.cart_damping = {0.7f, 0.7f, 0.7f, 0.7f, 0.7f, 0.7f};
  c.cmd.jnt_stiffness.fill(1000);
  c.cmd.jnt_damping.fill(0.7f);
  const std::uint8_t mode = in.byte();
  if ((mode & 1) && strategy != krc::Strategy::cart_impedance) {  // a joint walk the KRC may accept
    for (std::size_t i = 0; i < fri::kJoints; ++i) {
      c.cmd.jnt_pos[i] += static_cast<float>(0.025 * cell.krc().period() / 0.01 * signed_unit(in.byte()));
      c.cmd.jnt_stiffness[i] = static_cast<float>(5100.0 * in.byte() / 255.0);
      c.cmd.jnt_damping[i] = static_cast<float>(1.02 * in.byte() / 255.0);
      c.cmd.add_jnt_trq[i] = static_cast<float>(40.0 * signed_unit(in.byte()));
    }
  }
  if (mode & 1) {  // a step and a turn the KRC may accept: a walk through the workspace
    const double step = 0.011 * cell.krc().period() / 0.01, turn = 0.03 * cell.krc().period() / 0.01;
    Eigen::Vector3d dp, axis;
    for (int i = 0; i < 3; ++i) dp(i) = step * signed_unit(in.byte()) / std::sqrt(3.0);
    for (int i = 0; i < 3; ++i) axis(i) = signed_unit(in.byte());
    const double angle = turn * signed_unit(in.byte());
    const port::Mat3<double> r0 = port::rotation_of<double>(c.cmd.cart_pos);
    const port::Mat3<double> r =
        axis.norm() > 1e-6 ? port::Mat3<double>(r0 * Eigen::AngleAxisd(angle, axis.normalized())) : r0;
    c.cmd.cart_pos = port::frame_of<double>(r, port::translation_of<double>(c.cmd.cart_pos) + dp);
  }
  if (mode & 2) {  // stiffness, damping and wrench anywhere in their ranges (and a little beyond)
    for (std::size_t i = 0; i < 6; ++i) {
      c.cmd.cart_stiffness[i] = static_cast<float>((i < 3 ? 5100.0 : 306.0) * in.byte() / 255.0);
      c.cmd.cart_damping[i] = static_cast<float>(1.02 * in.byte() / 255.0);
      c.cmd.add_tcp_ft[i] = static_cast<float>((i < 3 ? 153.0 : 30.6) * signed_unit(in.byte()));
    }
  }
  if (mode & 4) c.cmd.cart_pos[mode % 12] = in.f32();  // any float: NaN, infinite, huge
  if (mode & 8) c.cmd.cart_stiffness[mode % 6] = in.f32();
  if (mode & 16) c.cmd.add_tcp_ft[mode % 6] = in.f32();
  if (mode & 32) c.cmd.jnt_pos[mode % 7] = in.f32();
  if (mode & 64) c.cmd.cmd_flags = (in.byte() & 1) ? fri::flags::cart_impedance | fri::flags::joint_position : in.u32();
  if (mode & 128) c.krl.integer[0] = static_cast<std::int32_t>(in.u32());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  krc::CellConfig config;
  config.sim.scene = sim::SceneConfig::button_scene();
  const double periods[4] = {0.001, 0.002, 0.005, 0.01};
  const std::uint8_t setup = in.byte();
  config.period = periods[setup % 4];
  const krc::Strategy strategies[4] = {krc::Strategy::cart_impedance, krc::Strategy::cart_impedance,
                                       krc::Strategy::joint_position, krc::Strategy::joint_impedance};
  config.strategy = strategies[(setup >> 2) % 4];
  krc::KrcCell cell(config);
  require(cell.ok());
  double now = 0;
  std::uint16_t seq = in.u16();
  std::uint8_t tx[fri::kCmdSize];
  for (int step = 0; step < 256 && !in.empty(); ++step) {
    const std::uint8_t op = in.byte();
    // The KRL program: friStart once the remote is ready (as the simulated robot waits), or
    // when the input says so; friStop; the drives.
    if (cell.krc().state() == fri::State::mon &&
        ((op & 0x30) == 0x30 || (cell.krc().quality() == fri::Quality::perfect && cell.krc().remote_status() == 1))) {
      cell.krc().fri_start();
    }
    if (op == 0xFF) cell.krc().fri_stop();
    if ((op & 0xC0) == 0xC0) cell.set_drives_powered(!cell.krc().drives_powered());

    fri::MsrDatagram msr;
    cell.measure(msr, now);
    fri::CmdDatagram c;
    c.head.send_seq = ++seq;
    c.head.refl_seq = (op & 8) ? in.u16() : msr.head.send_seq;
    c.krl.integer[0] = 1;
    switch (op % 4) {
      case 0:  // no answer in time
        break;
      case 1:  // any bytes, the right size
        std::memset(tx, 0, sizeof tx);
        in.take(tx, sizeof tx);
        cell.krc().receive(tx, sizeof tx, now);
        break;
      case 2:  // a correct header over any body
        std::memset(tx, 0, sizeof tx);
        in.take(tx, sizeof tx);
        tx[0] = static_cast<std::uint8_t>(c.head.send_seq & 0xFF);
        tx[1] = static_cast<std::uint8_t>(c.head.send_seq >> 8);
        tx[2] = static_cast<std::uint8_t>(c.head.refl_seq & 0xFF);
        tx[3] = static_cast<std::uint8_t>(c.head.refl_seq >> 8);
        tx[4] = static_cast<std::uint8_t>(fri::kCmdSize & 0xFF);
        tx[5] = static_cast<std::uint8_t>(fri::kCmdSize >> 8);
        tx[6] = static_cast<std::uint8_t>(fri::kCmdId & 0xFF);
        tx[7] = static_cast<std::uint8_t>(fri::kCmdId >> 8);
        cell.krc().receive(tx, sizeof tx, now);
        break;
      default: {
        plausible_command(in, cell, msr, c);
        require(fri::encode(c, tx, sizeof tx) == sizeof tx);
        cell.krc().receive(tx, sizeof tx, now);
        break;
      }
    }
    ++g_datagrams.n;
    const bool powered = cell.krc().drives_powered(), in_cmd = cell.krc().state() == fri::State::cmd;
    const bool stepped = cell.finish();
    if (!stepped) std::fprintf(stderr, "fuzz_krc: %s\n", cell.error().c_str());
    require(stepped);
    if (cell.last_outcome() == krc::CycleOutcome::applied) require(in_cmd && powered);
    require(cell.simulation().q().allFinite() && cell.simulation().qd().allFinite());
    now += config.period;
  }
  return 0;
}
