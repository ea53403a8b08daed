// POSIX UDP transport over loopback: bind, timeout, a real msr -> session -> cmd round trip.
#include <gtest/gtest.h>

#include <thread>

#include "fake_skill.hpp"
#include "fri_test_util.hpp"
#include "incontact/port/session.hpp"
#include "incontact/port/udp_transport.hpp"

namespace incontact::port {
namespace {

using test::any_loopback_port;

TEST(UdpTransport, DefaultsToTheFriRemotePort) {
  EXPECT_EQ(UdpConfig{}.port, 49938);
}

TEST(UdpTransport, ReceiveTimesOut) {
  UdpTransport t;
  ASSERT_TRUE(t.open(any_loopback_port(20000)));
  EXPECT_NE(t.local_port(), 0);
  std::array<std::uint8_t, 2048> buf{};
  const double start = monotonic_seconds();
  const Received r = t.receive(buf.data(), buf.size());
  const double waited = monotonic_seconds() - start;
  EXPECT_EQ(r.status, ReceiveStatus::timeout);
  EXPECT_GE(waited, 0.015);
  EXPECT_LT(waited, 1.0);
}

TEST(UdpTransport, OversizeDatagramIsReportedNotTruncated) {
  UdpTransport a, b;
  ASSERT_TRUE(a.open(any_loopback_port(500000)));
  ASSERT_TRUE(b.open(any_loopback_port(500000)));
  std::array<std::uint8_t, 1200> big{};
  ASSERT_TRUE(b.send(big.data(), big.size(), {kLoopback, a.local_port()}));
  std::array<std::uint8_t, 1024> buf{};
  EXPECT_EQ(a.receive(buf.data(), buf.size()).status, ReceiveStatus::oversize);
}

TEST(UdpTransport, KrcAndRemoteExchangeOverLoopback) {
  UdpTransport remote, krc;
  ASSERT_TRUE(remote.open(any_loopback_port(500000)));
  ASSERT_TRUE(krc.open(any_loopback_port(500000)));
  const Endpoint remote_at{kLoopback, remote.local_port()};
  std::thread server([&] {
    test::FakeSkill skill;
    Session<test::FakeSkill> session(skill);
    std::array<std::uint8_t, 2048> rx{};
    std::array<std::uint8_t, fri::kCmdSize> tx{};
    for (int i = 0; i < 20; ++i) {
      const Received r = remote.receive(rx.data(), rx.size());
      if (r.status != ReceiveStatus::datagram) continue;
      const std::size_t n = session.step(rx.data(), r.size, monotonic_seconds(), tx.data(), tx.size());
      if (n > 0) remote.send(tx.data(), n, r.from);
    }
  });
  std::array<std::uint8_t, 2048> rx{};
  int answered = 0;
  for (std::uint16_t seq = 1; seq <= 20; ++seq) {
    const auto msr = test::bytes_of(test::measurement(seq < 5 ? fri::State::mon : fri::State::cmd, seq));
    ASSERT_TRUE(krc.send(msr.data(), msr.size(), remote_at));
    const Received r = krc.receive(rx.data(), rx.size());
    ASSERT_EQ(r.status, ReceiveStatus::datagram);
    fri::CmdDatagram cmd;
    ASSERT_TRUE(fri::decode(rx.data(), r.size, cmd).ok());
    EXPECT_EQ(cmd.head.refl_seq, seq);
    EXPECT_EQ(cmd.cmd.cmd_flags, 0x3500u);
    EXPECT_EQ(r.from.port, remote.local_port());
    ++answered;
  }
  server.join();
  EXPECT_EQ(answered, 20);
}

}  // namespace
}  // namespace incontact::port
