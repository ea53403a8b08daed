// The session tests' fixture: a Session over the fake skill, fed whole datagrams.
#pragma once

#include <gtest/gtest.h>

#include <array>

#include "fake_skill.hpp"
#include "fri_test_util.hpp"
#include "incontact/port/session.hpp"

namespace incontact::port::test {

class SessionTest : public ::testing::Test {
 protected:
  // Feeds one measurement; returns whether a reply came, decoded into `reply`.
  bool feed(const fri::MsrDatagram& m, double now) {
    const auto bytes = test::bytes_of(m);
    return feed_bytes(bytes.data(), bytes.size(), now);
  }
  bool feed_bytes(const std::uint8_t* data, std::size_t size, double now) {
    std::array<std::uint8_t, 512> tx{};
    const std::size_t n = session.step(data, size, now, tx.data(), tx.size());
    if (n == 0) return false;
    EXPECT_EQ(n, fri::kCmdSize);
    EXPECT_TRUE(fri::decode(tx.data(), n, reply).ok());
    return true;
  }
  FakeSkill skill;
  Session<FakeSkill> session{skill};
  fri::CmdDatagram reply;
};

}  // namespace incontact::port::test
