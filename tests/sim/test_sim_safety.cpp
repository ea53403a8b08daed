// Safety and determinism: bad commands and blow-ups end the run with a clear error (never an
// ODE abort: those cases run in a forked child), an initial interpenetration is reported, and
// the same scene, seed and commands give bitwise-identical results within one process.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "incontact/sim/demonstrator.hpp"
#include "incontact/sim/playback.hpp"
#include "incontact/sim/simulation.hpp"

namespace incontact::sim {
namespace {

Command hold_here(const Simulation& sim) {
  Command c;
  c.pose = sim.tcp_pose();
  c.stiffness << 2000, 2000, 2000, 200, 200, 200;
  c.damping = Vec6::Constant(0.7);
  return c;
}

// Runs in a child process: the command is rejected with `message`, step() refuses, no abort.
[[noreturn]] void reject_in_child(const Command& bad, const char* message) {
  SimulationConfig cfg;
  Simulation sim(cfg);
  for (int i = 0; i < 20; ++i) sim.step();
  const bool accepted = sim.set_command(bad);
  const bool stepped = sim.step();
  const bool named = sim.error().find(message) != std::string::npos;
  std::fprintf(stderr, "%s\n", sim.error().c_str());
  std::exit(!accepted && !stepped && !sim.ok() && named ? 0 : 1);
}

void expect_rejected(const Command& bad, const char* message) {
  EXPECT_EXIT(reject_in_child(bad, message), ::testing::ExitedWithCode(0), message);
}

// 20 ms steps with a very stiff command far away: the explicit controller goes unstable.
[[noreturn]] void blow_up_in_child() {
  SimulationConfig cfg;
  cfg.physics.dt = 0.02;
  cfg.limits.max_translational_stiffness = 1e6;
  Simulation sim(cfg);
  Command c = hold_here(sim);
  c.pose.position.x() += 0.3;
  c.stiffness << 1e6, 1e6, 1e6, 300, 300, 300;
  sim.set_command(c);
  int steps = 0;
  while (steps < 5000 && sim.step()) ++steps;
  std::fprintf(stderr, "%s\n", sim.error().c_str());
  std::exit(!sim.ok() && sim.error().find("blow-up") != std::string::npos ? 0 : 1);
}

TEST(SimSafety, NanCommandEndsTheRunWithAClearError) {
  SimulationConfig cfg;
  Simulation sim(cfg);
  Command c = hold_here(sim);
  c.pose.position.x() = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(c, "not finite");
  c = hold_here(sim);
  c.wrench[1] = std::numeric_limits<double>::infinity();
  expect_rejected(c, "not finite");
}

TEST(SimSafety, OutOfRangeCommandsAreRejected) {
  SimulationConfig cfg;
  Simulation sim(cfg);
  Command c = hold_here(sim);
  c.stiffness[2] = 6000;
  expect_rejected(c, "stiffness");
  c = hold_here(sim);
  c.damping[4] = 1.5;
  expect_rejected(c, "damping");
  c = hold_here(sim);
  c.pose.orientation *= 2.0;
  expect_rejected(c, "quaternion");
  c = hold_here(sim);
  c.wrench[2] = -500;
  expect_rejected(c, "wrench");
}

TEST(SimSafety, ABlowUpIsReportedNotAborted) {
  EXPECT_EXIT(blow_up_in_child(), ::testing::ExitedWithCode(0), "blow-up");
}

TEST(SimSafety, InitialInterpenetrationIsReported) {
  SimulationConfig cfg;
  cfg.scene = SceneConfig::button_scene(0.06);  // the cap moved up 1 cm into the start tip
  Simulation sim(cfg);
  EXPECT_FALSE(sim.ok());
  EXPECT_NE(sim.error().find("initial interpenetration"), std::string::npos) << sim.error();
  EXPECT_FALSE(sim.step());
  // Moved +-2 cm (the paper's displaced conditions) is fine.
  for (double dz : {-0.02, 0.02}) {
    cfg.scene = SceneConfig::button_scene(dz);
    Simulation ok(cfg);
    EXPECT_TRUE(ok.ok()) << ok.error();
  }
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(SimDeterminism, SameSeedGivesBitwiseIdenticalDemonstrations) {
  for (SceneConfig scene : {SceneConfig::button_scene(), SceneConfig::handle_scene()}) {
    const Demonstration a = demonstrate(scene, 11, 2), b = demonstrate(scene, 11, 2);
    ASSERT_TRUE(a.success) << a.summary << a.error;
    ASSERT_EQ(a.samples.size(), b.samples.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      for (int i = 0; i < 3; ++i) ASSERT_TRUE(same_bits(a.samples[k].pose.position[i], b.samples[k].pose.position[i]));
      for (int i = 0; i < 4; ++i)
        ASSERT_TRUE(same_bits(a.samples[k].pose.orientation[i], b.samples[k].pose.orientation[i]));
      for (int i = 0; i < 6; ++i) ASSERT_TRUE(same_bits(a.samples[k].wrench[i], b.samples[k].wrench[i]));
    }
    // A different demonstration index differs (the variations are real).
    const Demonstration c = demonstrate(scene, 11, 3);
    EXPECT_NE(a.samples.size(), c.samples.size());
  }
}

TEST(SimDeterminism, PlaybackIsBitwiseRepeatable) {
  std::vector<TimedCommand> cmds;
  SimulationConfig cfg;
  Simulation probe(cfg);
  for (int k = 0; k < 300; ++k) {
    TimedCommand c;
    c.t = k * 0.01;
    c.command = hold_here(probe);
    c.command.pose.position.z() -= 0.06 * std::min(1.0, k / 150.0);
    c.command.stiffness[2] = 300;
    c.command.wrench[2] = -10;
    cmds.push_back(c);
  }
  std::vector<RecordRow> a, b;
  std::string error;
  ASSERT_TRUE(play_commands(cfg, cmds, a, error)) << error;
  ASSERT_TRUE(play_commands(cfg, cmds, b, error)) << error;
  ASSERT_EQ(a.size(), cmds.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (int i = 0; i < 6; ++i) ASSERT_TRUE(same_bits(a[k].wrench[i], b[k].wrench[i]));
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(same_bits(a[k].pose.position[i], b[k].pose.position[i]));
  }
  EXPECT_LT(a.back().wrench[2], -5.0);  // it is pressing
}

}  // namespace
}  // namespace incontact::sim

namespace incontact::sim {
namespace {

TEST(SimPlayback, CommandsAtOneKilohertzAreHeldOneStepEach) {
  SimulationConfig cfg;
  Simulation probe(cfg);
  std::vector<TimedCommand> cmds;
  for (int k = 0; k < 500; ++k) {
    TimedCommand c;
    c.t = k * 0.001;
    c.command = hold_here(probe);
    c.command.pose.position.x() += 0.02 * k / 500.0;  // a 2 cm slide in 0.5 s
    cmds.push_back(c);
  }
  std::vector<RecordRow> rows;
  std::string error;
  ASSERT_TRUE(play_commands(cfg, cmds, rows, error)) << error;
  ASSERT_EQ(rows.size(), 500u);
  EXPECT_NEAR(rows[1].t, 0.001, 1e-15);
  EXPECT_NEAR(rows.back().t, 0.499, 1e-12);
  // The TCP follows the moving set point with a small lag (stiffness 2000 N/m, zeta 0.7).
  const double followed = rows.back().pose.position.x() - rows.front().pose.position.x();
  EXPECT_GT(followed, 0.015);
  EXPECT_LT(followed, 0.02);
}

}  // namespace
}  // namespace incontact::sim
