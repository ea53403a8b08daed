// The real-time path (decode, session step, limits, encode) never touches the heap.
#include <gtest/gtest.h>

#include "fake_skill.hpp"
#include "fri_test_util.hpp"
#include "heap_counter.hpp"
#include "incontact/port/session.hpp"

namespace incontact::port {
namespace {

TEST(PortNoHeap, SessionStepsWithoutAllocating) {
  test::FakeSkill skill;
  Session<test::FakeSkill> session(skill);
  std::array<std::array<std::uint8_t, fri::kMsrSize>, 4> inputs = {
      test::bytes_of(test::measurement(fri::State::mon, 1)), test::bytes_of(test::measurement(fri::State::cmd, 2)),
      test::bytes_of(test::measurement(fri::State::cmd, 3)), test::bytes_of(test::measurement(fri::State::mon, 4))};
  test::poke_u16(inputs[3].data(), 6, 0);  // and one bad datagram
  std::array<std::uint8_t, fri::kCmdSize> tx{};
  std::size_t replies = 0;
  incontact::test::HeapScope scope;
  for (int round = 0; round < 100; ++round)
    for (std::size_t i = 0; i < inputs.size(); ++i)
      replies += session.step(inputs[i].data(), inputs[i].size(), 0.01 * (4 * round + static_cast<int>(i)), tx.data(),
                              tx.size()) > 0;
  session.step(nullptr, 0, 100.0, tx.data(), tx.size());
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_GT(replies, 100u);
  EXPECT_EQ(session.counters().rejected_id, 100u);
}

}  // namespace
}  // namespace incontact::port
