// Helpers shared by the simulated KRC's tests: the answer of a remote that mirrors what it
// reads, its delivery to the KRC as bytes, and a fixture cycling a KrcCell with that remote.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <memory>

#include "incontact/krc/krc_cell.hpp"
#include "incontact/krc/krc_interface.hpp"
#include "incontact/port/codec.hpp"
#include "incontact/port/wire_map.hpp"

namespace incontact::krc::test {

// The applied Cartesian setpoint (cmdCartPos and its FRI offset) and joint setpoint
// (cmdJntPos + its offset) of `m`, the KRL's default gains, `flags` and the ready value.
inline fri::CmdDatagram mirror_answer(const fri::MsrDatagram& m, std::uint16_t seq, std::uint32_t flags, std::int32_t ready) {
  fri::CmdDatagram c;
  c.head.send_seq = seq;
  c.head.refl_seq = m.head.send_seq;
  c.krl.integer[0] = ready;
  c.cmd.cmd_flags = flags;
  c.cmd.cart_pos = port::applied_setpoint(m.data);
  for (std::size_t i = 0; i < fri::kJoints; ++i) c.cmd.jnt_pos[i] = m.data.cmd_jnt_pos[i] + m.data.cmd_jnt_pos_fri_offset[i];
  c.cmd.cart_stiffness = {2000, 2000, 2000, 200, 200, 200};
  c.cmd.cart_damping = {0.7f, 0.7f, 0.7f, 0.7f, 0.7f, 0.7f};
  return c;
}

inline AnswerKind deliver(KrcInterface& krc, const fri::CmdDatagram& c, double now) {
  std::array<std::uint8_t, fri::kCmdSize> bytes{};
  fri::encode(c, bytes.data(), bytes.size());
  return krc.receive(bytes.data(), bytes.size(), now);
}

// The cell in the button scene with the mirroring remote (`flags`, `ready`), cycle by cycle;
// `edit` changes the answer before it is sent.
class CellTest : public ::testing::Test {
 protected:
  CellTest() { config.sim.scene = sim::SceneConfig::button_scene(); }
  template <typename Edit>
  CycleOutcome cycle(Edit edit) {
    cell->measure(msr, now);
    fri::CmdDatagram c = mirror_answer(msr, ++seq, flags, ready);
    edit(c.cmd);
    deliver(cell->krc(), c, now + 1e-4);
    EXPECT_TRUE(cell->finish()) << cell->error();
    now += config.period;
    return cell->last_outcome();
  }
  CycleOutcome cycle() {
    return cycle([](fri::CommandData&) {});
  }
  // A new cell, 12 mirrored cycles (quality PERFECT), friStart.
  bool open_and_start() {
    cell = std::make_unique<KrcCell>(config);
    for (int i = 0; i < 12; ++i) cycle();
    return cell->krc().fri_start();
  }

  CellConfig config;
  std::unique_ptr<KrcCell> cell;
  fri::MsrDatagram msr{};
  std::uint32_t flags = fri::flags::cart_impedance;
  std::int32_t ready = 1;
  std::uint16_t seq = 0;
  double now = 0;
};

}  // namespace incontact::krc::test
