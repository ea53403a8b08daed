// The remote side's answer latency over loopback UDP at 1 kHz: a KRC thread sends a msr every
// millisecond and times until the cmd comes back; the remote thread receives, runs the session
// and answers. Prints p50/p99/max over 10,000 cycles (the figure), and Google
// Benchmark timings of the pure parts. Figures only: nothing here asserts on time.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <thread>
#include <vector>

#include "../port/fake_skill.hpp"
#include "../port/fri_test_util.hpp"
#include "incontact/port/session.hpp"
#include "incontact/port/udp_transport.hpp"

namespace {

using namespace incontact::port;

void loopback_latency(int cycles) {
  UdpConfig config;
  config.port = 0;
  config.bind_address = kLoopback;
  config.receive_timeout_us = 200000;
  UdpTransport remote, krc;
  if (!remote.open(config) || !krc.open(config)) {
    std::printf("loopback latency: cannot open sockets\n");
    return;
  }
  std::atomic<bool> stop{false};
  std::vector<double> answer;  // remote side: msr received -> cmd sent
  answer.reserve(static_cast<std::size_t>(cycles));
  std::thread server([&] {
    test::FakeSkill skill;
    Session<test::FakeSkill> session(skill);
    std::array<std::uint8_t, 2048> rx{};
    std::array<std::uint8_t, fri::kCmdSize> tx{};
    while (!stop.load()) {
      const Received r = remote.receive(rx.data(), rx.size());
      if (r.status != ReceiveStatus::datagram) continue;
      const double t0 = monotonic_seconds();
      const std::size_t n = session.step(rx.data(), r.size, t0, tx.data(), tx.size());
      if (n > 0) remote.send(tx.data(), n, r.from);
      answer.push_back(monotonic_seconds() - t0);
    }
  });
  std::vector<double> round_trip;
  round_trip.reserve(static_cast<std::size_t>(cycles));
  std::array<std::uint8_t, 2048> rx{};
  int lost = 0;
  const double period = 0.001;
  double next = monotonic_seconds();
  for (int i = 0; i < cycles; ++i) {
    sleep_until(next);  // absolute 1 kHz deadlines, as the simulated robot keeps them
    next += period;
    auto msr = test::bytes_of(test::measurement(i < 10 ? fri::State::mon : fri::State::cmd,
                                                static_cast<std::uint16_t>(i), 0.5f, 0, 0.4f,
                                                fri::Quality::perfect, 0.001f));
    const double t0 = monotonic_seconds();
    krc.send(msr.data(), msr.size(), {kLoopback, remote.local_port()});
    const Received r = krc.receive(rx.data(), rx.size());
    if (r.status != ReceiveStatus::datagram) {
      ++lost;
      continue;
    }
    round_trip.push_back(monotonic_seconds() - t0);
  }
  stop.store(true);
  server.join();
  auto report = [](const char* what, std::vector<double>& v) {
    if (v.empty()) return;
    std::sort(v.begin(), v.end());
    const auto at = [&](double p) { return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))]; };
    std::printf("%-40s n=%zu p50=%.1f us p99=%.1f us max=%.1f us\n", what, v.size(), at(0.50) * 1e6,
                at(0.99) * 1e6, v.back() * 1e6);
  };
  std::printf("FRI loopback at 1 kHz, %d cycles (%d unanswered)\n", cycles, lost);
  report("remote answer (msr received -> cmd sent)", answer);
  report("KRC round trip (msr sent -> cmd received)", round_trip);
}

void BM_session_step(benchmark::State& state) {
  test::FakeSkill skill;
  Session<test::FakeSkill> session(skill);
  std::array<std::uint8_t, fri::kCmdSize> tx{};
  std::uint16_t seq = 0;
  double now = 0;
  auto msr = test::bytes_of(test::measurement(fri::State::cmd, seq));
  for (auto _ : state) {
    test::poke_u16(msr.data(), 0, ++seq);
    now += 0.001;
    benchmark::DoNotOptimize(session.step(msr.data(), msr.size(), now, tx.data(), tx.size()));
  }
}
BENCHMARK(BM_session_step);

void BM_decode_msr(benchmark::State& state) {
  const auto msr = test::bytes_of(test::measurement(fri::State::cmd, 1));
  fri::MsrDatagram out;
  for (auto _ : state) benchmark::DoNotOptimize(fri::decode(msr.data(), msr.size(), out));
}
BENCHMARK(BM_decode_msr);

}  // namespace

int main(int argc, char** argv) {
  loopback_latency(10000);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
