// The board's minimal UDP/IPv4 over Ethernet (port/ethernet_udp.hpp): a reply frame parses back
// to its payload and sender, the checksums are those of RFC 1071 (a known IPv4 header), a
// flipped payload bit is refused, ARP answers only for the board's own address.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "incontact/port/ethernet_udp.hpp"

namespace eth = incontact::port::ethernet;

namespace {

// An Interface or a Peer: a MAC (its last byte), an IPv4 address and a UDP port.
template <class Node>
Node node(std::uint8_t mac_last, std::uint32_t address, std::uint16_t port) {
  Node n;
  const std::uint8_t mac[6] = {0x52, 0x54, 0x00, 0x12, 0x34, mac_last};
  std::memcpy(n.mac.bytes, mac, 6);
  n.address = address;
  n.port = port;
  return n;
}
constexpr std::uint32_t kBoard = 0x0A00020F, kKrc = 0x0A000202;  // 10.0.2.15, 10.0.2.2
eth::Interface board() { return node<eth::Interface>(0x56, kBoard, 49938); }
eth::Peer krc() { return node<eth::Peer>(0x02, kKrc, 6008); }

// The KRC's datagram to the board: built as the board builds its replies, roles swapped.
std::size_t datagram_to_board(std::uint8_t* frame, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) frame[eth::kUdpOffset + i] = static_cast<std::uint8_t>(i * 7 + 3);
  return eth::udp(node<eth::Interface>(0x02, kKrc, 6008), node<eth::Peer>(0x56, kBoard, 49938), size, 42, frame);
}

}  // namespace

TEST(EthernetUdp, TheIpv4HeaderChecksumIsRfc1071s) {
  // A commonly worked example of the IPv4 header checksum (RFC 1071's sum):
  // 4500 0073 0000 4000 4011 [b861] c0a8 0001 c0a8 00c7.
  const std::uint8_t header[20] = {0x45, 0x00, 0x00, 0x73, 0x00, 0x00, 0x40, 0x00, 0x40, 0x11,
                                   0x00, 0x00, 0xc0, 0xa8, 0x00, 0x01, 0xc0, 0xa8, 0x00, 0xc7};
  EXPECT_EQ(static_cast<std::uint16_t>(~eth::ones_sum(header, sizeof header)), 0xb861);
}

TEST(EthernetUdp, ADatagramToTheBoardParsesToItsPayloadAndSender) {
  std::uint8_t frame[eth::kMaxFrame];
  const std::size_t n = datagram_to_board(frame, 916);
  ASSERT_EQ(n, eth::kUdpOffset + 916);
  EXPECT_EQ(eth::be16(frame + 12), eth::kIpv4);
  EXPECT_EQ(eth::be16(frame + eth::kHeader + 2), 20 + 8 + 916);  // IPv4 total length
  const eth::Frame f = eth::parse(board(), frame, n);
  ASSERT_EQ(f.kind, eth::Kind::datagram);
  EXPECT_EQ(f.size, 916u);
  EXPECT_EQ(f.payload, frame + eth::kUdpOffset);
  EXPECT_EQ(f.payload[915], static_cast<std::uint8_t>(915 * 7 + 3));
  EXPECT_EQ(f.from.address, krc().address);
  EXPECT_EQ(f.from.port, krc().port);
  EXPECT_EQ(std::memcmp(f.from.mac.bytes, krc().mac.bytes, 6), 0);
}

TEST(EthernetUdp, AFlippedBitIsABadChecksumAndAnotherPortOrAddressIsNotOurs) {
  std::uint8_t frame[eth::kMaxFrame];
  const std::size_t n = datagram_to_board(frame, 376);
  frame[eth::kUdpOffset + 100] ^= 0x10;
  EXPECT_EQ(eth::parse(board(), frame, n).kind, eth::Kind::bad_checksum);
  frame[eth::kUdpOffset + 100] ^= 0x10;
  frame[eth::kHeader + 8] ^= 0x01;  // TTL: the IPv4 header checksum no longer holds
  EXPECT_EQ(eth::parse(board(), frame, n).kind, eth::Kind::bad_checksum);
  frame[eth::kHeader + 8] ^= 0x01;
  ASSERT_EQ(eth::parse(board(), frame, n).kind, eth::Kind::datagram);
  eth::Interface other = board();
  other.port = 49939;
  EXPECT_EQ(eth::parse(other, frame, n).kind, eth::Kind::other);
  other = board();
  other.address = 0x0A000210;
  EXPECT_EQ(eth::parse(other, frame, n).kind, eth::Kind::other);
  EXPECT_EQ(eth::parse(board(), frame, n - 1).kind, eth::Kind::other);  // cut short
}

TEST(EthernetUdp, ArpIsAnsweredForTheBoardsAddressOnly) {
  std::uint8_t request[eth::kMinFrame], reply[eth::kMinFrame];
  eth::Interface asking;
  asking.mac = krc().mac;
  asking.address = krc().address;
  eth::Peer everyone;
  std::memset(everyone.mac.bytes, 0xFF, 6);
  everyone.address = board().address;  // who has 10.0.2.15?
  ASSERT_EQ(eth::arp(asking, everyone, 1, request), eth::kMinFrame);
  // arp() writes a request's target address as its own (an announcement): ask for the board's.
  eth::put32(request + eth::kHeader + 24, board().address);
  const eth::Frame f = eth::parse(board(), request, sizeof request);
  ASSERT_EQ(f.kind, eth::Kind::arp_request);
  EXPECT_EQ(f.from.address, krc().address);
  eth::arp(board(), f.from, 2, reply);
  EXPECT_EQ(eth::be16(reply + eth::kHeader + 6), 2);                      // a reply
  EXPECT_EQ(std::memcmp(reply + eth::kHeader + 8, board().mac.bytes, 6), 0);  // the board's MAC
  EXPECT_EQ(eth::be32(reply + eth::kHeader + 14), board().address);
  EXPECT_EQ(eth::be32(reply + eth::kHeader + 24), krc().address);
  eth::put32(request + eth::kHeader + 24, 0x0A000299);  // someone else's address
  EXPECT_EQ(eth::parse(board(), request, sizeof request).kind, eth::Kind::other);
}
