// The lockstep closed loop (sim/experiment) on the committed button model
// (fixtures/golden/experiments/button/button.model, trained from fixtures/demos/button).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "incontact/experiment/closed_loop.hpp"

namespace ex = incontact::experiment;
namespace sim = incontact::sim;

namespace {
const std::string kModel = std::string(SOURCE_DIR) + "/fixtures/golden/experiments/button/button.model";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<ex::TraceRow> run(ex::Feed feed, int ticks, double z_offset = 0.0) {
  std::string error;
  auto skill = incontact::host::load_skill(kModel, incontact::SkillOptions{}, error);
  EXPECT_TRUE(skill) << error;
  if (!skill) return {};
  sim::SimulationConfig config;
  config.scene = sim::SceneConfig::button_scene(z_offset);
  ex::LoopSettings settings;
  settings.feed = feed;
  settings.ticks = ticks;
  std::vector<ex::TraceRow> rows;
  EXPECT_TRUE(ex::run_closed_loop(*skill, config, settings, rows, error)) << error;
  return rows;
}
}  // namespace

TEST(ExperimentLoop, OneRowPerCommandPeriodAtTheModelRate) {
  const auto rows = run(ex::Feed::full, 120);
  ASSERT_EQ(rows.size(), 120u);
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_NEAR(rows[k].t, 0.01 * static_cast<double>(k), 1e-12);
  EXPECT_EQ(rows.front().belief.size(), 10u);
  // The first measurement is the scene's start: the 5 mm tip centre 5 cm above the cap top
  // (z = 0.20 m), as in the demonstrations' first sample.
  EXPECT_NEAR(rows.front().measured.position.z(), 0.255, 1e-4);
}

TEST(ExperimentLoop, SameInputsGiveBitwiseSameTraces) {
  const auto a = run(ex::Feed::full, 300);
  const auto b = run(ex::Feed::full, 300);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_TRUE((a[k].measured.position.array() == b[k].measured.position.array()).all()) << k;
    ASSERT_TRUE((a[k].measured_wrench.array() == b[k].measured_wrench.array()).all()) << k;
    ASSERT_TRUE((a[k].command.stiffness.array() == b[k].command.stiffness.array()).all()) << k;
  }
}

TEST(ExperimentLoop, FeedSelectsWhatReachesTheRobot) {
  const auto pose = run(ex::Feed::pose_only, 400);
  const auto force = run(ex::Feed::pose_force, 400);
  const auto full = run(ex::Feed::full, 400);
  const sim::Vec6 k_const = ex::LoopSettings{}.constant_stiffness;
  double max_ff_pose = 0, max_ff_force = 0, min_kz_full = 1e9;
  for (const auto& r : pose) {
    max_ff_pose = std::max(max_ff_pose, r.command.wrench.norm());
    EXPECT_TRUE((r.command.stiffness.array() == k_const.array()).all());
  }
  for (const auto& r : force) {
    max_ff_force = std::max(max_ff_force, std::abs(r.command.wrench[2]));
    EXPECT_TRUE((r.command.stiffness.array() == k_const.array()).all());
  }
  for (const auto& r : full) min_kz_full = std::min(min_kz_full, r.command.stiffness[2]);
  EXPECT_EQ(max_ff_pose, 0.0);
  EXPECT_GT(max_ff_force, 0.0);      // the skill's f* (eq. 11) is passed through
  EXPECT_LT(min_kz_full, 2000.0);    // the skill's k_c (eq. 20) is passed through
}

TEST(ExperimentLoop, RefusesAPeriodThatIsNotWholePhysicsSteps) {
  std::string text = read_text(kModel);
  const auto at = text.find("\nperiod ");
  ASSERT_NE(at, std::string::npos);
  const auto end = text.find('\n', at + 1);
  text.replace(at, end - at, "\nperiod 0.0105");
  std::string error;
  auto skill = incontact::host::load_skill_text("odd.model", text, incontact::SkillOptions{}, error);
  ASSERT_TRUE(skill) << error;
  sim::SimulationConfig config;
  config.scene = sim::SceneConfig::button_scene();
  ex::LoopSettings settings;
  settings.ticks = 10;
  std::vector<ex::TraceRow> rows;
  EXPECT_FALSE(ex::run_closed_loop(*skill, config, settings, rows, error));
  EXPECT_EQ(error, "the model period is not a whole number of physics steps");
}

TEST(ExperimentLoop, WritesTraceCsvWithBeliefColumns) {
  const auto rows = run(ex::Feed::full, 5);
  const std::string path = ::testing::TempDir() + "/trace.csv";
  std::string error;
  ASSERT_TRUE(ex::write_trace_csv(path, rows, error)) << error;
  const std::string text = read_text(path);
  EXPECT_EQ(text.substr(0, 14), "t,x,y,z,qw,qx,");
  EXPECT_NE(text.find(",h1,"), std::string::npos);
  EXPECT_NE(text.find(",h10\n"), std::string::npos);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 6);
}
