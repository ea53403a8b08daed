// The closed loop through the FRI path (sim/experiment/fri_loop.hpp): `incontact robot` as its
// own process, this test the remote side over loopback UDP. Condition 3 with x* from x*
// (the variant that presses) gives the lockstep loop's outcome, one trace row per skill step.
// Both processes ask for SCHED_FIFO; the claims of a run the platform did not hold in real
// time are skipped (realtime_platform.hpp), after the robot's exit is checked.
#include <gtest/gtest.h>

#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>

#include "incontact/experiment/closed_loop.hpp"
#include "incontact/experiment/fri_faults.hpp"
#include "incontact/experiment/fri_loop.hpp"
#include "incontact/experiment/metrics.hpp"
#include "incontact/experiment/paper_experiment.hpp"
#include "incontact/host/process.hpp"
#include "incontact/port/udp_transport.hpp"
#include "incontact/sim/demonstrator.hpp"
#include "realtime_platform.hpp"

namespace ex = incontact::experiment;
namespace sim = incontact::sim;

namespace {
const std::string kModel = std::string(SOURCE_DIR) + "/fixtures/golden/experiments/button/button.model";

std::unique_ptr<incontact::host::AnySkill> commanded_skill() {
  incontact::SkillOptions options;
  options.position_integration = incontact::PositionIntegration::commanded;
  std::string error;
  auto skill = incontact::host::load_skill(kModel, options, error);
  EXPECT_TRUE(skill) << error;
  return skill;
}

// This process (the remote side) and the robot under SCHED_FIFO, below the platform's watcher.
ex::FriSettings realtime_fri(const std::string& log_name) {
  ex::FriSettings fri;
  fri.cli = INCONTACT_CLI;
  fri.robot_log = ::testing::TempDir() + log_name;
  fri.scene_options = {"--rt-priority", "30"};
  return fri;
}
// The FRI loop's thread under SCHED_FIFO 20, memory locked, while it lives (not the lockstep
// runs around it), and what the platform did meanwhile.
struct RealtimeRun {
  const bool granted = incontact::port::request_realtime(20);
  incontact::test::PlatformRecord platform;
  ~RealtimeRun() {
    sched_param normal{};
    sched_setscheduler(0, SCHED_OTHER, &normal);
    munlockall();
  }
  bool realtime(const ex::FriSettings& fri) const {
    return granted && incontact::host::read_all(fri.robot_log).find("robot: real-time: SCHED_FIFO") != std::string::npos;
  }
};
#define SKIP_UNLESS_THE_PLATFORM_HELD(rt, fri)                       \
  (rt).platform.finish();                                            \
  if (!(rt).platform.held((rt).realtime(fri), (fri).period_ms))      \
  GTEST_SKIP() << (rt).platform.describe((rt).realtime(fri), (fri).period_ms)

ex::LoopSettings condition_3(const incontact::host::AnySkill& skill) {
  ex::LoopSettings settings;
  settings.feed = ex::Feed::full;
  settings.ticks = 500;
  skill.wrench_envelope(settings.limits.wrench_min, settings.limits.wrench_max);
  return settings;
}
// Condition 3 with the commanded skill through the FRI path as `fri` says; false (the error
// reported) when the robot did not complete.
::testing::AssertionResult condition_3_through(const ex::FriSettings& fri, ex::FriOutcome& outcome) {
  auto skill = commanded_skill();
  if (!skill) return ::testing::AssertionFailure() << "no skill";
  std::vector<ex::TraceRow> rows;
  std::string error;
  if (!ex::run_fri_loop(*skill, condition_3(*skill), fri, rows, outcome, error)) {
    return ::testing::AssertionFailure() << error;
  }
  return ::testing::AssertionSuccess();
}
}  // namespace

TEST(ExperimentFri, ConditionThreeThroughTheFriPathPressesAsInLockstep) {
  auto skill = commanded_skill();
  ASSERT_TRUE(skill);
  const ex::LoopSettings settings = condition_3(*skill);
  std::string error;

  sim::SimulationConfig config;
  config.scene = sim::SceneConfig::button_scene(0.0);
  std::vector<ex::TraceRow> lockstep;
  ASSERT_TRUE(ex::run_closed_loop(*skill, config, settings, lockstep, error)) << error;
  int lockstep_clicks = 0;
  for (const ex::TraceRow& r : lockstep) lockstep_clicks = std::max(lockstep_clicks, r.scene.click_count);

  const ex::FriSettings fri = realtime_fri("experiment_fri_robot.log");
  std::vector<ex::TraceRow> rows;
  ex::FriOutcome outcome;
  auto rt = std::make_unique<RealtimeRun>();
  ASSERT_TRUE(ex::run_fri_loop(*skill, settings, fri, rows, outcome, error)) << error;
  SKIP_UNLESS_THE_PLATFORM_HELD(*rt, fri);
  rt.reset();
  EXPECT_TRUE(outcome.completed);
  EXPECT_EQ(outcome.fri_starts, 1);
  EXPECT_EQ(outcome.fallbacks, 0);
  EXPECT_EQ(lockstep_clicks, 1);
  EXPECT_EQ(outcome.clicks, lockstep_clicks);
  EXPECT_GT(outcome.max_travel, 0.0025);
  // one row per skill step in CMD (the run lasts the ticks; a cycle or two at the edges)
  EXPECT_NEAR(static_cast<double>(rows.size()), settings.ticks, 3);
  EXPECT_EQ(outcome.skill_steps, outcome.cycles_commanded);  // 10 ms: every measurement
  // The two paths follow the same demonstrations about as closely (float on the wire, and a
  // real-time run's timing): within 5 mm and 1 N of RMSE.
  std::vector<ex::DemoTrace> demos;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SOURCE_DIR) + "/fixtures/demos/button")) {
    if (e.path().extension() != ".csv") continue;
    demos.emplace_back();
    ASSERT_TRUE(ex::read_demo(e.path().string(), demos.back(), error)) << error;
  }
  ASSERT_FALSE(demos.empty());
  const ex::Errors a = ex::reproduction_errors(lockstep, demos);
  const ex::Errors b = ex::reproduction_errors(rows, demos);
  EXPECT_NEAR(a.position, b.position, 0.005);
  EXPECT_NEAR(a.force, b.force, 1.0);
}

// The scene options and the wrist sensor reach the robot process: a button whose click needs
// 60 N does not click through either path, with the same seeded sensor in both.
TEST(ExperimentFri, TheRobotRunsTheLockstepScene) {
  auto skill = commanded_skill();
  ASSERT_TRUE(skill);
  const ex::LoopSettings settings = condition_3(*skill);
  std::string error;
  sim::SceneChanges stiff;
  stiff.click_force = 60;
  sim::SimulationConfig config;
  config.scene = sim::SceneConfig::button_scene(0.0);
  ASSERT_TRUE(stiff.apply(config.scene, error)) << error;
  config.sensor = sim::TeachOptions::default_sensor();
  config.seed = 1002;
  std::vector<ex::TraceRow> lockstep;
  ASSERT_TRUE(ex::run_closed_loop(*skill, config, settings, lockstep, error)) << error;
  int lockstep_clicks = 0;
  double lockstep_travel = 0;
  for (const ex::TraceRow& r : lockstep) {
    lockstep_clicks = std::max(lockstep_clicks, r.scene.click_count);
    lockstep_travel = std::max(lockstep_travel, r.scene.button_travel);
  }
  EXPECT_EQ(lockstep_clicks, 0);

  ex::FriSettings fri = realtime_fri("experiment_fri_stiff_robot.log");
  fri.sensor_seed = 1002;
  fri.scene_options.insert(fri.scene_options.end(), {"--click-force", "60"});
  std::vector<ex::TraceRow> rows;
  ex::FriOutcome outcome;
  auto rt = std::make_unique<RealtimeRun>();
  ASSERT_TRUE(ex::run_fri_loop(*skill, settings, fri, rows, outcome, error)) << error;
  SKIP_UNLESS_THE_PLATFORM_HELD(*rt, fri);
  rt.reset();
  // What a real-time run's failure needs to be told apart from the skill's.
  const std::string run = "FRI run: " + std::to_string(outcome.fri_starts) + " starts, " +
                          std::to_string(outcome.link_losses) + " link losses, " +
                          std::to_string(outcome.skill_steps) + " skill steps, " +
                          std::to_string(outcome.cycles_commanded) + " cycles in CMD, " +
                          std::to_string(rows.size()) + " rows; robot log " + fri.robot_log;
  EXPECT_EQ(outcome.fallbacks, 0) << run;
  EXPECT_EQ(outcome.clicks, 0) << run;
  EXPECT_GT(outcome.max_travel, 0.0025) << run;  // pressed, not clicked: the default scene clicks here
  EXPECT_NEAR(outcome.max_travel, lockstep_travel, 0.002) << run;
}

// A 500 ms outage placed at the first contact (robot --fault-origin contact): the KRC falls
// back once, the KRL restarts after its retry wait, and the skill presses after all; the peak
// contact force stays within the fault campaign's bound.
TEST(ExperimentFri, AnOutageAtTheFirstContactFallsBackRestartsAndPresses) {
  ex::FriSettings fri = realtime_fri("experiment_fri_outage_robot.log");
  fri.robot_options = {"--fault-origin", "contact", "--outage-at", "0", "--outage-ms", "500"};
  fri.max_starts = 3;
  ex::FriOutcome outcome;
  auto rt = std::make_unique<RealtimeRun>();
  ASSERT_TRUE(condition_3_through(fri, outcome));
  SKIP_UNLESS_THE_PLATFORM_HELD(*rt, fri);
  rt.reset();
  EXPECT_GT(outcome.fault_origin_at, 0.0);
  EXPECT_EQ(outcome.fallbacks, 1);
  EXPECT_EQ(outcome.fri_starts, 2);
  EXPECT_FALSE(outcome.sim_failed);
  EXPECT_EQ(outcome.clicks, 1);
  std::string error;
  std::vector<ex::DemoTrace> demos;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SOURCE_DIR) + "/fixtures/demos/button")) {
    if (e.path().extension() != ".csv") continue;
    demos.emplace_back();
    ASSERT_TRUE(ex::read_demo(e.path().string(), demos.back(), error)) << error;
  }
  EXPECT_EQ(ex::fault_verdict(outcome.clicks > 0, outcome.sim_failed, outcome.peak_force, ex::demonstrated_peak(demos)),
            ex::FaultVerdict::done)
      << "peak " << outcome.peak_force << " N";
}

// This process stalls 100 ms at its first measured contact: the KRC misses ten answers and
// falls back, the KRL restarts, the skill presses.
TEST(ExperimentFri, AStallOfTheRemoteSideFallsBackAndTheRestartPresses) {
  ex::FriSettings fri = realtime_fri("experiment_fri_stall_robot.log");
  fri.stall_ms = 100;
  fri.max_starts = 3;
  ex::FriOutcome outcome;
  auto rt = std::make_unique<RealtimeRun>();
  ASSERT_TRUE(condition_3_through(fri, outcome));
  SKIP_UNLESS_THE_PLATFORM_HELD(*rt, fri);
  rt.reset();
  EXPECT_GT(outcome.stalled_at, 0.0);
  EXPECT_GE(outcome.link_losses, 1u);
  EXPECT_EQ(outcome.fallbacks, 1);
  EXPECT_EQ(outcome.fri_starts, 2);
  EXPECT_EQ(outcome.clicks, 1);
}
