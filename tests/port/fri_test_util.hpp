// Helpers shared by the port tests: little-endian peeks and pokes, a plausible measurement.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>

#include "incontact/port/codec.hpp"
#include "incontact/port/fri_types.hpp"
#include "incontact/port/udp_transport.hpp"
#include "incontact/port/wire_map.hpp"

namespace incontact::port::test {

inline std::uint16_t peek_u16(const std::uint8_t* b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}
inline std::uint32_t peek_u32(const std::uint8_t* b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8) |
         (static_cast<std::uint32_t>(b[at + 2]) << 16) | (static_cast<std::uint32_t>(b[at + 3]) << 24);
}
inline float peek_f32(const std::uint8_t* b, std::size_t at) {
  const std::uint32_t bits = peek_u32(b, at);
  float v;
  std::memcpy(&v, &bits, 4);
  return v;
}
inline void poke_u16(std::uint8_t* b, std::size_t at, std::uint16_t v) {
  b[at] = static_cast<std::uint8_t>(v & 0xFF);
  b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
inline void poke_u32(std::uint8_t* b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF);
}
inline void poke_f32(std::uint8_t* b, std::size_t at, float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, 4);
  poke_u32(b, at, bits);
}

// Identity rotation with a translation.
inline fri::FrameArray frame_at(float x, float y, float z) {
  return {1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, z};
}

// A plausible KRC measurement: given state, quality and counter, both frames at (x, y, z), no
// FRI offset, every drive powered.
inline fri::MsrDatagram measurement(fri::State state, std::uint16_t seq, float x = 0.5f, float y = 0.0f,
                                    float z = 0.4f, fri::Quality quality = fri::Quality::perfect,
                                    float period = 0.01f) {
  fri::MsrDatagram m;
  m.head.send_seq = seq;
  m.intf.state = state;
  m.intf.quality = quality;
  m.intf.desired_msr_sample_time = period;
  m.intf.desired_cmd_sample_time = period;
  m.robot.power = 0x7F;
  m.robot.control = fri::Control::cart_impedance;
  m.data.msr_cart_pos = frame_at(x, y, z);
  m.data.cmd_cart_pos = frame_at(x, y, z);
  m.data.cmd_cart_pos_fri_offset = kIdentityFrame;  // nothing added by FRI yet
  return m;
}

inline std::array<std::uint8_t, fri::kMsrSize> bytes_of(const fri::MsrDatagram& m) {
  std::array<std::uint8_t, fri::kMsrSize> b{};
  fri::encode(m, b.data(), b.size());
  return b;
}

// A UDP socket on loopback, any free port.
inline UdpConfig any_loopback_port(std::uint32_t timeout_us) {
  UdpConfig c;
  c.port = 0;
  c.bind_address = kLoopback;
  c.receive_timeout_us = timeout_us;
  return c;
}

}  // namespace incontact::port::test
