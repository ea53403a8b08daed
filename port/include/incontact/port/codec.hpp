// FRI 1.0 codec: datagrams <-> little-endian byte buffers, field by field (never a struct
// memcpy), layout of docs/fri-wire.md. Pure: no heap, no exceptions, no sockets.
#pragma once

#include <cstddef>
#include <cstdint>

#include "incontact/port/fri_types.hpp"

namespace incontact::port::fri {

// Byte offsets of the blocks inside the datagrams.
namespace layout {
inline constexpr std::size_t head = 0;
inline constexpr std::size_t krl = 8;
inline constexpr std::size_t msr_intf = 140;
inline constexpr std::size_t msr_robot = 180;
inline constexpr std::size_t msr_data = 216;
inline constexpr std::size_t cmd_cmd = 140;
inline constexpr std::size_t head_size = 8;
inline constexpr std::size_t krl_size = 132;
inline constexpr std::size_t intf_size = 40;
inline constexpr std::size_t robot_size = 36;
inline constexpr std::size_t data_size = 700;
inline constexpr std::size_t cmd_size = 236;
static_assert(msr_data + data_size == kMsrSize, "msr layout adds up to 916 bytes");
static_assert(cmd_cmd + cmd_size == kCmdSize, "cmd layout adds up to 376 bytes");
}  // namespace layout

enum class DecodeStatus : std::uint8_t {
  ok,
  wrong_size,         // the datagram's length is not the expected one
  wrong_packet_size,  // header.packetSize disagrees
  wrong_id,           // header.datagramId disagrees
  non_finite,         // a command's float field is NaN or infinite
};

const char* to_string(DecodeStatus status);

struct DecodeResult {
  DecodeStatus status = DecodeStatus::ok;
  std::uint16_t non_finite_count = 0;     // how many float fields were NaN/inf
  std::uint16_t first_non_finite_at = 0;  // byte offset of the first one
  constexpr bool ok() const { return status == DecodeStatus::ok; }
};

// Encoders write exactly kMsrSize / kCmdSize bytes into `out` (capacity at least that, else
// nothing is written and 0 returned). packetSize and datagramId are stamped with the
// protocol's constants whatever the struct holds.
std::size_t encode(const MsrDatagram& msr, std::uint8_t* out, std::size_t capacity);
std::size_t encode(const CmdDatagram& cmd, std::uint8_t* out, std::size_t capacity);

// Decoders accept only a datagram of exactly the right size, packetSize and id; a command
// also needs every float finite (the KRC may apply any of them). A measurement's NaNs and
// infinities are counted (non_finite_count, first_non_finite_at), not refused: the remote
// reads only some of its fields and judges those itself (session.hpp). On any rejection
// `out` is left untouched.
DecodeResult decode(const std::uint8_t* in, std::size_t size, MsrDatagram& out);
DecodeResult decode(const std::uint8_t* in, std::size_t size, CmdDatagram& out);

}  // namespace incontact::port::fri
