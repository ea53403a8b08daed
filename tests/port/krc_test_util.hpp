// Helpers shared by the simulated KRC's tests: the answer of a remote that mirrors what it
// reads, and its delivery to the KRC as bytes.
#pragma once

#include <array>
#include <cstdint>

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

}  // namespace incontact::krc::test
