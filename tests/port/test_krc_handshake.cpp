// The simulated KRC's KRL program and what it tells the remote, on the ODE arm cycle by cycle
// without sockets: reflSeqCount mirrors the last received packet (friComm.h), the ready flag
// is $FRI_FRM_INT[1] > 0 (1 or KUKA's 10), quality PERFECT is reachable in MON, and every end
// of the program is friStop, $FRI_TO_INT[1] = -1 for the stop wait, then friClose.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "incontact/krc/krc_cell.hpp"
#include "incontact/krc/krl_program.hpp"
#include "krc_test_util.hpp"
#include "incontact/port/codec.hpp"
#include "incontact/port/wire_map.hpp"

namespace incontact::krc {
namespace {

// A remote that mirrors the applied setpoint it reads (cmdCartPos and the FRI offset) with
// `flags`, raising `ready` once it has seen `ready_after` (PERFECT: only from a measurement
// that says PERFECT; any: at once).
struct MirrorRemote {
  std::uint32_t flags = fri::flags::cart_impedance;
  std::int32_t ready = 10;
  bool wait_for_perfect = false;
  bool seen_perfect = false;
  std::uint16_t seq = 0;
  fri::CmdDatagram answer(const fri::MsrDatagram& m) {
    if (m.intf.quality == fri::Quality::perfect && m.intf.state == fri::State::mon) seen_perfect = true;
    return test::mirror_answer(m, ++seq, flags, (!wait_for_perfect || seen_perfect) ? ready : 0);
  }
};

class KrlHandshake : public ::testing::Test {
 protected:
  KrlHandshake() { config.sim.scene = sim::SceneConfig::button_scene(); }
  // Runs the KRL program to its end (at most `cycles`); every measurement is kept.
  void run(int cycles = 1000) {
    cell = std::make_unique<KrcCell>(config);
    KrlProgram krl(krl_config);
    for (int k = 0; k < cycles; ++k) {
      const double t = k * config.period;
      krl.step(*cell, t, [&](const std::string& line) {
        log.push_back(line);
        log_times.push_back(t);
      });
      if (krl.done()) break;
      fri::MsrDatagram msr;
      cell->measure(msr, t);
      sent.push_back(msr);
      test::deliver(cell->krc(), remote.answer(msr), t + 1e-4);
      ASSERT_TRUE(cell->finish()) << cell->error();
    }
    done = krl.done();
    fri_starts = krl.fri_starts();
    completed = krl.completed();
  }
  // Index of the first log line containing `what` (log.size() if none).
  std::size_t line(const std::string& what) const {
    for (std::size_t i = 0; i < log.size(); ++i)
      if (log[i].find(what) != std::string::npos) return i;
    return log.size();
  }

  CellConfig config;
  KrlConfig krl_config;
  MirrorRemote remote;
  std::unique_ptr<KrcCell> cell;
  std::vector<std::string> log;
  std::vector<double> log_times;  // s since friOpen of each log line
  std::vector<fri::MsrDatagram> sent;
  bool done = false, completed = false;
  int fri_starts = 0;
};

// KUKA's samples raise 10, the project's controller 1: both start; the stop request follows
// friStop and lasts the stop wait (0.2 s: 20 measurements at 10 ms) before the program ends.
TEST_F(KrlHandshake, ReadyTenStartsRunsAndAsksTheRemoteToStop) {
  krl_config.run_time = 0.5;
  run();
  ASSERT_TRUE(done);
  EXPECT_TRUE(completed);
  EXPECT_EQ(fri_starts, 1);
  int stop_requests = 0, in_cmd = 0;
  for (const fri::MsrDatagram& m : sent) {
    if (m.krl.integer[0] == KrcInterface::kStopRequest) {
      ++stop_requests;
      EXPECT_EQ(m.intf.state, fri::State::mon);  // friStop came first
    } else {
      EXPECT_EQ(m.krl.integer[0], 0);
    }
    in_cmd += m.intf.state == fri::State::cmd;
  }
  EXPECT_EQ(stop_requests, 20);
  EXPECT_EQ(in_cmd, 50);
  EXPECT_LT(line("friStop()"), line("$FRI_TO_INT[1] = -1"));
  remote.ready = 1;
  log.clear();
  sent.clear();
  run();
  EXPECT_TRUE(completed);
}

TEST_F(KrlHandshake, ReadyZeroOrNegativeNeverStarts) {
  krl_config.ready_timeout = 0.3;
  for (const std::int32_t ready : {0, -1}) {
    remote.ready = ready;
    log.clear();
    run();
    ASSERT_TRUE(done);
    EXPECT_EQ(fri_starts, 0);
    EXPECT_LT(line("timeout"), line("friStop()"));
    EXPECT_LT(line("friStop()"), log.size());
  }
}

// friStart refused three times (flags 0x0004, joint torque, not Cartesian impedance): friStop,
// the stop request, then the end.
TEST_F(KrlHandshake, RefusedStartsEndWithFriStopAndTheStopRequest) {
  remote.flags = fri::flags::joint_torque;
  run();
  ASSERT_TRUE(done);
  EXPECT_EQ(fri_starts, 0);
  EXPECT_EQ(cell->krc().events().fri_start_refused, 3u);
  const std::size_t stop = line("friStop()");
  ASSERT_LT(stop, log.size());
  EXPECT_NE(log[stop - 1].find("friStart refused"), std::string::npos) << log[stop - 1];
  EXPECT_EQ(log[stop + 1], "KRL: $FRI_TO_INT[1] = -1 (the remote is asked to stop)");
  EXPECT_EQ(sent.back().krl.integer[0], KrcInterface::kStopRequest);
  // Each retry comes the KRL's RETRY_WAIT (1 s) after the refusal, not on the next cycle.
  std::vector<double> refused;
  for (std::size_t i = 0; i < log.size(); ++i)
    if (log[i].find("friStart refused") != std::string::npos) refused.push_back(log_times[i]);
  ASSERT_EQ(refused.size(), 3u);
  EXPECT_NEAR(refused[1] - refused[0], krl_config.retry_wait, 1.5 * config.period);
  EXPECT_NEAR(refused[2] - refused[1], krl_config.retry_wait, 1.5 * config.period);
}

// A remote that raises its flag only after a measurement in MON says PERFECT starts.
TEST_F(KrlHandshake, PerfectIsReachableInMonitorMode) {
  remote.wait_for_perfect = true;
  krl_config.run_time = 0.2;
  run();
  EXPECT_EQ(fri_starts, 1);
  EXPECT_TRUE(completed);
  std::size_t first_perfect = sent.size();
  for (std::size_t i = 0; i < sent.size() && first_perfect == sent.size(); ++i)
    if (sent[i].intf.quality == fri::Quality::perfect) first_perfect = i;
  EXPECT_EQ(first_perfect, 10u);  // judged from the 10th answered packet on
  EXPECT_EQ(sent[first_perfect].intf.state, fri::State::mon);
}

// friComm.h: reflSeqCount is mirrored from the last packet received, on time or late.
TEST(KrcReflSeq, MirrorsTheLastReceivedPacket) {
  KrcInterface krc;
  krc.fri_open(0.01, port::kIdentityFrame);
  fri::MsrDatagram m;
  krc.stamp(m, 0);
  EXPECT_EQ(m.head.refl_seq, 0);
  fri::CmdDatagram c = test::mirror_answer(m, 41, fri::flags::cart_impedance, 1);
  EXPECT_EQ(test::deliver(krc, c, 1e-4), AnswerKind::on_time);
  c.head.send_seq = 42;  // a second answer to the same measurement: late, but received
  EXPECT_EQ(test::deliver(krc, c, 2e-4), AnswerKind::late);
  krc.end_cycle();
  krc.stamp(m, 0.01);
  EXPECT_EQ(m.head.refl_seq, 42);
  EXPECT_EQ(krc.last_answer().head.send_seq, 41);
}

}  // namespace
}  // namespace incontact::krc
