// The scene reproduces the paper's qualitative result (Table I, conditions 1 and 3): replaying
// a button demonstration's poses with constant stiffness 2000 N/m does not click the button
// (the demonstrated pose barely moves while pressing), while poses + the demonstrated force as
// feed-forward + low z stiffness in contact does. Same for the handle's stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "incontact/sim/demonstrator.hpp"
#include "incontact/sim/playback.hpp"

namespace incontact::sim {
namespace {

enum class Mode { pose_only, pose_force_low_stiffness };

std::vector<TimedCommand> commands_from(const Demonstration& demo, Mode mode) {
  std::vector<TimedCommand> out;
  for (const DemoSample& s : demo.samples) {
    TimedCommand c;
    c.t = s.t;
    c.command.pose = s.pose;
    c.command.stiffness << 2000, 2000, 2000, 200, 200, 200;
    c.command.damping = Vec6::Constant(0.7);
    if (mode == Mode::pose_force_low_stiffness) {
      c.command.wrench.head<3>() = s.wrench.head<3>();
      for (int i = 0; i < 3; ++i) {
        if (std::abs(s.wrench[i]) > 2.0) c.command.stiffness[i] = 0;  // in contact on this axis
      }
    }
    out.push_back(c);
  }
  return out;
}

int clicks(const std::vector<RecordRow>& rows) {
  int n = 0;
  for (const RecordRow& r : rows) n = std::max(n, r.scene.click_count);
  return n;
}

bool reached_stop(const std::vector<RecordRow>& rows) {
  for (const RecordRow& r : rows)
    if (r.scene.at_stop) return true;
  return false;
}

TEST(SimReproduction, ButtonNeedsFeedForwardForceNotJustPose) {
  SimulationConfig cfg;
  cfg.scene = SceneConfig::button_scene();
  for (int d = 0; d < 2; ++d) {
    const Demonstration demo = demonstrate(cfg.scene, 1, d);
    ASSERT_TRUE(demo.success) << demo.summary;
    std::vector<RecordRow> pose_only, with_force;
    std::string error;
    ASSERT_TRUE(play_commands(cfg, commands_from(demo, Mode::pose_only), pose_only, error)) << error;
    ASSERT_TRUE(play_commands(cfg, commands_from(demo, Mode::pose_force_low_stiffness), with_force, error)) << error;
    EXPECT_EQ(clicks(pose_only), 0) << "demo " << d;
    EXPECT_EQ(clicks(with_force), 1) << "demo " << d;
    double peak_pose_only = 0;
    for (const RecordRow& r : pose_only) peak_pose_only = std::max(peak_pose_only, -r.wrench[2]);
    // The paper's condition 2 observation: held back on the cap, the pose alone presses far
    // less than the person did (the demonstrated press is 22.5 N +-20 %, the click 15 N).
    double peak_demo = 0;
    for (const DemoSample& s : demo.samples) peak_demo = std::max(peak_demo, -s.wrench[2]);
    EXPECT_LT(peak_pose_only, peak_demo - 5.0) << "demo " << d;
    EXPECT_LT(peak_pose_only, cfg.scene.button.click_force());
  }
}

double max_angle(const std::vector<RecordRow>& rows) {
  double a = 0;
  for (const RecordRow& r : rows) a = std::max(a, r.scene.lever_angle);
  return a;
}

TEST(SimReproduction, HandleNeedsFeedForwardForceNotJustPose) {
  SimulationConfig cfg;
  cfg.scene = SceneConfig::handle_scene();
  const Demonstration demo = demonstrate(cfg.scene, 1, 0);
  ASSERT_TRUE(demo.success) << demo.summary;
  std::vector<RecordRow> pose_only, with_force;
  std::string error;
  ASSERT_TRUE(play_commands(cfg, commands_from(demo, Mode::pose_only), pose_only, error)) << error;
  ASSERT_TRUE(play_commands(cfg, commands_from(demo, Mode::pose_force_low_stiffness), with_force, error)) << error;
  std::printf("handle: pose only turns the lever to %.3f rad, with the force to %.3f rad (stop at %.3f)\n",
              max_angle(pose_only), max_angle(with_force), cfg.scene.handle.stop_angle);
  EXPECT_FALSE(reached_stop(pose_only)) << "pose only turned the lever to " << max_angle(pose_only) << " rad";
  EXPECT_TRUE(reached_stop(with_force));
}

}  // namespace
}  // namespace incontact::sim
