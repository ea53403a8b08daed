// The smallest UDP/IPv4 over Ethernet a board needs to be an FRI remote without an IP stack:
// answer ARP for its own address, take the UDP datagrams sent to its port (IPv4 header and UDP
// checksums verified, no options, no fragments) and answer the sender in one frame. Pure, no
// heap: frames in and out are caller buffers. The firmware of docs/porting.md, "Hardware in the
// loop", runs it over the MPS2 boards' LAN9118 under QEMU.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace incontact::port::ethernet {

inline constexpr std::size_t kHeader = 14;        // Ethernet: destination, source, EtherType
inline constexpr std::size_t kIpHeader = 20;      // IPv4 without options
inline constexpr std::size_t kUdpHeader = 8;
inline constexpr std::size_t kUdpOffset = kHeader + kIpHeader + kUdpHeader;  // payload starts here
inline constexpr std::size_t kMinFrame = 60;      // without the FCS (the NIC adds it)
inline constexpr std::size_t kMaxFrame = 1514;
inline constexpr std::uint16_t kIpv4 = 0x0800, kArp = 0x0806;

struct Mac {
  std::uint8_t bytes[6];
};

// This board on the network: its MAC, IPv4 address (host order) and UDP port.
struct Interface {
  Mac mac{};
  std::uint32_t address = 0;
  std::uint16_t port = 0;
};

// The sender of a datagram: where the answer goes.
struct Peer {
  Mac mac{};
  std::uint32_t address = 0;
  std::uint16_t port = 0;
};

enum class Kind : std::uint8_t { other, arp_request, datagram, bad_checksum };

struct Frame {
  Kind kind = Kind::other;
  const std::uint8_t* payload = nullptr;  // the UDP payload (datagram)
  std::size_t size = 0;
  Peer from{};
};

inline std::uint16_t be16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] << 8 | p[1]); }
inline std::uint32_t be32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
         static_cast<std::uint32_t>(p[2]) << 8 | p[3];
}
inline void put16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 8);
  p[1] = static_cast<std::uint8_t>(v);
}
inline void put32(std::uint8_t* p, std::uint32_t v) {
  put16(p, static_cast<std::uint16_t>(v >> 16));
  put16(p + 2, static_cast<std::uint16_t>(v));
}

// The one's-complement sum of RFC 1071, folded, not yet complemented, from `sum`.
inline std::uint32_t ones_sum(const std::uint8_t* p, std::size_t n, std::uint32_t sum = 0) {
  for (std::size_t i = 0; i + 1 < n; i += 2) sum += be16(p + i);
  if (n % 2 != 0) sum += static_cast<std::uint32_t>(p[n - 1]) << 8;
  while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
  return sum;
}

// The UDP checksum's pseudo-header sum (source, destination, protocol 17, UDP length).
inline std::uint32_t pseudo_header_sum(std::uint32_t source, std::uint32_t destination, std::size_t udp_length) {
  return (source >> 16) + (source & 0xFFFF) + (destination >> 16) + (destination & 0xFFFF) + 17u +
         static_cast<std::uint32_t>(udp_length);
}

// What a received frame is for this interface.
inline Frame parse(const Interface& self, const std::uint8_t* f, std::size_t n) {
  Frame out;
  if (n < kHeader) return out;
  const std::uint16_t type = be16(f + 12);
  if (type == kArp) {
    const std::uint8_t* a = f + kHeader;
    // Ethernet/IPv4, request (1), for our address
    if (n >= kHeader + 28 && be16(a) == 1 && be16(a + 2) == kIpv4 && a[4] == 6 && a[5] == 4 && be16(a + 6) == 1 &&
        be32(a + 24) == self.address) {
      out.kind = Kind::arp_request;
      std::memcpy(out.from.mac.bytes, a + 8, 6);
      out.from.address = be32(a + 14);
    }
    return out;
  }
  if (type != kIpv4 || n < kUdpOffset) return out;
  const std::uint8_t* ip = f + kHeader;
  const std::size_t total = be16(ip + 2);
  // IPv4, no options, not fragmented (MF clear, offset 0), UDP, to us, all of it in the frame
  if (ip[0] != 0x45 || (be16(ip + 6) & 0x3FFF) != 0 || ip[9] != 17 || be32(ip + 16) != self.address ||
      total < kIpHeader + kUdpHeader || kHeader + total > n) {
    return out;
  }
  const std::uint8_t* udp = ip + kIpHeader;
  const std::size_t udp_length = be16(udp + 4);
  if (be16(udp + 2) != self.port || udp_length < kUdpHeader || udp_length > total - kIpHeader) return out;
  const std::uint32_t source = be32(ip + 12);
  const bool ip_ok = ones_sum(ip, kIpHeader) == 0xFFFF;
  const bool udp_ok = be16(udp + 6) == 0 ||  // no checksum sent
                      ones_sum(udp, udp_length, pseudo_header_sum(source, self.address, udp_length)) == 0xFFFF;
  out.kind = ip_ok && udp_ok ? Kind::datagram : Kind::bad_checksum;
  std::memcpy(out.from.mac.bytes, f + 6, 6);
  out.from.address = source;
  out.from.port = be16(udp);
  out.payload = udp + kUdpHeader;
  out.size = udp_length - kUdpHeader;
  return out;
}

// An ARP reply (or, with `to` the broadcast and address 0, a gratuitous announcement) into
// `out` (at least kMinFrame bytes); returns its size.
inline std::size_t arp(const Interface& self, const Peer& to, std::uint16_t operation, std::uint8_t* out) {
  std::memset(out, 0, kMinFrame);
  std::memcpy(out, to.mac.bytes, 6);
  std::memcpy(out + 6, self.mac.bytes, 6);
  put16(out + 12, kArp);
  std::uint8_t* a = out + kHeader;
  put16(a, 1);
  put16(a + 2, kIpv4);
  a[4] = 6;
  a[5] = 4;
  put16(a + 6, operation);  // 1 request, 2 reply
  std::memcpy(a + 8, self.mac.bytes, 6);
  put32(a + 14, self.address);
  std::memcpy(a + 18, to.mac.bytes, 6);
  put32(a + 24, operation == 1 ? self.address : to.address);
  return kMinFrame;
}

// The frame carrying `size` payload bytes already at out + kUdpOffset to `to`; returns the
// frame's size, 0 if it does not fit in one frame.
inline std::size_t udp(const Interface& self, const Peer& to, std::size_t size, std::uint16_t id, std::uint8_t* out) {
  if (size > kMaxFrame - kUdpOffset) return 0;
  std::memcpy(out, to.mac.bytes, 6);
  std::memcpy(out + 6, self.mac.bytes, 6);
  put16(out + 12, kIpv4);
  std::uint8_t* ip = out + kHeader;
  const std::size_t udp_length = kUdpHeader + size;
  ip[0] = 0x45;
  ip[1] = 0;
  put16(ip + 2, static_cast<std::uint16_t>(kIpHeader + udp_length));
  put16(ip + 4, id);
  put16(ip + 6, 0x4000);  // don't fragment
  ip[8] = 64;             // TTL
  ip[9] = 17;
  put16(ip + 10, 0);
  put32(ip + 12, self.address);
  put32(ip + 16, to.address);
  put16(ip + 10, static_cast<std::uint16_t>(~ones_sum(ip, kIpHeader)));
  std::uint8_t* u = ip + kIpHeader;
  put16(u, self.port);
  put16(u + 2, to.port);
  put16(u + 4, static_cast<std::uint16_t>(udp_length));
  put16(u + 6, 0);
  std::uint16_t sum = static_cast<std::uint16_t>(~ones_sum(u, udp_length, pseudo_header_sum(self.address, to.address, udp_length)));
  put16(u + 6, sum == 0 ? 0xFFFF : sum);  // 0 would mean "no checksum"
  std::size_t n = kUdpOffset + size;
  for (; n < kMinFrame; ++n) out[n] = 0;
  return n;
}

}  // namespace incontact::port::ethernet
