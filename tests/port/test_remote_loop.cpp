// The remote belongs to one KRC (remote_loop.hpp, KrcPeer), over real loopback sockets: the
// remote, the KRC and a third party each on its own port.
#include <gtest/gtest.h>

#include <array>

#include "fake_skill.hpp"
#include "fri_test_util.hpp"
#include "incontact/port/remote_loop.hpp"
#include "incontact/port/udp_transport.hpp"

namespace incontact::port {
namespace {

using fri::State;

using test::any_loopback_port;

class RemoteLoop : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(remote.open(any_loopback_port(20000)));
    ASSERT_TRUE(krc.open(any_loopback_port(20000)));
    ASSERT_TRUE(intruder.open(any_loopback_port(20000)));
  }
  // `from` sends one measurement; the remote runs one cycle.
  ReceiveStatus send_and_cycle(UdpTransport& from, const fri::MsrDatagram& m, KrcPeer& peer) {
    std::array<std::uint8_t, fri::kMsrSize> bytes{};
    const std::size_t n = fri::encode(m, bytes.data(), bytes.size());
    EXPECT_TRUE(from.send(bytes.data(), n, Endpoint{kLoopback, remote.local_port()}));
    return remote_cycle(remote, session, peer, buffers, &monotonic_seconds);
  }
  // Whether `to` got an answer (waits up to its timeout).
  bool answered(UdpTransport& to) {
    std::array<std::uint8_t, 2048> rx{};
    return to.receive(rx.data(), rx.size()).status == ReceiveStatus::datagram;
  }
  UdpTransport remote, krc, intruder;
  test::FakeSkill skill;
  Session<test::FakeSkill> session{skill};
  CycleBuffers buffers{};
};

TEST_F(RemoteLoop, ThePeerIsTheFirstValidSenderAndNoOneElseIsAnswered) {
  KrcPeer peer;
  // A malformed datagram pins nobody.
  std::array<std::uint8_t, 100> junk{};
  ASSERT_TRUE(intruder.send(junk.data(), junk.size(), Endpoint{kLoopback, remote.local_port()}));
  EXPECT_EQ(remote_cycle(remote, session, peer, buffers, &monotonic_seconds), ReceiveStatus::datagram);
  EXPECT_FALSE(peer.pinned());
  EXPECT_EQ(send_and_cycle(krc, test::measurement(State::mon, 1), peer), ReceiveStatus::datagram);
  EXPECT_TRUE(answered(krc));
  ASSERT_TRUE(peer.pinned());
  EXPECT_EQ(peer.endpoint(), (Endpoint{kLoopback, krc.local_port()}));
  EXPECT_EQ(send_and_cycle(krc, test::measurement(State::cmd, 2), peer), ReceiveStatus::datagram);
  EXPECT_TRUE(answered(krc));
  const std::uint32_t accepted = session.counters().accepted;
  for (std::uint16_t seq = 500; seq < 505; ++seq) {
    EXPECT_EQ(send_and_cycle(intruder, test::measurement(State::cmd, seq, 0.55f), peer), ReceiveStatus::foreign);
  }
  EXPECT_FALSE(answered(intruder));
  EXPECT_EQ(peer.foreign(), 5u);
  EXPECT_EQ(session.counters().accepted, accepted);
  EXPECT_EQ(skill.commands, 1);
  EXPECT_EQ(send_and_cycle(krc, test::measurement(State::cmd, 3), peer), ReceiveStatus::datagram);
  EXPECT_TRUE(answered(krc));
  EXPECT_EQ(skill.commands, 2);
}

// --krc ADDR without a port: the address is fixed, its first valid port pinned.
TEST_F(RemoteLoop, AGivenAddressWithoutAPortPinsItsFirstPort) {
  KrcPeer wrong_address(Endpoint{0x7F000002u, 0});  // 127.0.0.2
  EXPECT_FALSE(wrong_address.pinned());
  EXPECT_EQ(send_and_cycle(krc, test::measurement(State::mon, 1), wrong_address), ReceiveStatus::foreign);
  EXPECT_FALSE(answered(krc));
  EXPECT_FALSE(wrong_address.pinned());
  KrcPeer address_only(Endpoint{kLoopback, 0});
  EXPECT_EQ(send_and_cycle(krc, test::measurement(State::mon, 2), address_only), ReceiveStatus::datagram);
  EXPECT_TRUE(answered(krc));
  EXPECT_EQ(address_only.endpoint(), (Endpoint{kLoopback, krc.local_port()}));
  EXPECT_EQ(send_and_cycle(intruder, test::measurement(State::mon, 3), address_only), ReceiveStatus::foreign);
  EXPECT_FALSE(answered(intruder));
  KrcPeer given(Endpoint{kLoopback, intruder.local_port()});  // ADDR:PORT: pinned from the start
  EXPECT_TRUE(given.pinned());
  EXPECT_EQ(send_and_cycle(krc, test::measurement(State::mon, 4), given), ReceiveStatus::foreign);
  EXPECT_FALSE(answered(krc));
}

}  // namespace
}  // namespace incontact::port
