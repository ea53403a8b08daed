// One skill client for the firmware and the host (port/skill_client.hpp): over a compile-time
// SkillController and over host::AnySkill it commands the same, and holds the same (the
// session's MON values) while the skill is not seeded or not ready.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "incontact/host/any_skill.hpp"
#include "incontact/host/any_skill_client.hpp"
#include "incontact/model_file.hpp"
#include "incontact/port/skill_client.hpp"

namespace {

using incontact::ImpedanceCommand;
using incontact::Pose;
using Spec = incontact::SkillSpec<double, 10, incontact::host::duration_capacity(10), 3>;  // button.model
using FirmwareClient = incontact::port::SkillClient<incontact::SkillController<Spec>>;
using HostClient = incontact::host::AnySkillClient;

// Not the defaults, so that a hold with the model's gains or the defaults would show.
incontact::port::SessionConfig<double> session_config() {
  incontact::port::SessionConfig<double> c;
  c.safe_stiffness << 1500, 1400, 1300, 120, 110, 90;
  c.safe_damping << 0.6, 0.65, 0.7, 0.75, 0.8, 0.85;
  return c;
}

Pose<double> start_pose() {  // the button scene's start TCP, the model's first orientation
  Pose<double> p;
  p.position << 0.55, 0.0, 0.255;
  p.orientation << 1.0, 0.0, 0.0, 0.0;
  return p;
}

incontact::port::Measurement<double> measured(const Pose<double>& pose) {
  incontact::port::Measurement<double> m;
  m.pose = pose;
  m.commanded = pose;
  return m;
}

void expect_mon_hold(const ImpedanceCommand<double>& c, const Pose<double>& mirrored,
                     const incontact::port::SessionConfig<double>& config) {
  EXPECT_EQ(c.pose.position, mirrored.position);
  EXPECT_EQ(c.pose.orientation, mirrored.orientation);
  EXPECT_EQ(c.wrench, incontact::port::Vec6<double>::Zero());
  EXPECT_EQ(c.stiffness, config.safe_stiffness);
  EXPECT_EQ(c.damping, config.safe_damping);
}

struct BothClients : ::testing::Test {
  void SetUp() override {
    std::string error;
    any = incontact::host::load_skill(INCONTACT_FIXTURE_MODEL, {}, error);
    ASSERT_TRUE(any) << error;
    std::ifstream in(INCONTACT_FIXTURE_MODEL, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    auto model = std::make_unique<incontact::Model<Spec>>();
    incontact::ModelFileError err;
    ASSERT_TRUE(incontact::load_model(s.data(), s.size(), *model, err)) << err.message;
    controller = std::make_unique<incontact::SkillController<Spec>>();
    ASSERT_TRUE(controller->load(*model).ok());
    firmware = std::make_unique<FirmwareClient>(*controller, config);
    host = std::make_unique<HostClient>(*any, config);
  }
  incontact::port::SessionConfig<double> config = session_config();
  std::unique_ptr<incontact::host::AnySkill> any;
  std::unique_ptr<incontact::SkillController<Spec>> controller;
  std::unique_ptr<FirmwareClient> firmware;
  std::unique_ptr<HostClient> host;
};

TEST(SkillClient, AnUnloadedSkillIsHeldAtTheMirroredSetpointWithTheSessionsSafeValues) {
  incontact::SkillController<Spec> controller;  // no model: reset() fails, step() is not ready
  const incontact::port::SessionConfig<double> config = session_config();
  FirmwareClient client(controller, config);
  Pose<double> mirrored = start_pose();
  mirrored.position(2) = 0.31;
  client.seed(mirrored);
  for (int k = 0; k < 3; ++k) expect_mon_hold(client.command(measured(start_pose())), mirrored, config);
  EXPECT_NE(client.last_status() & incontact::step_status::not_ready, 0);
}

TEST_F(BothClients, HoldTheSameWhenTheSeedIsRefused) {
  Pose<double> bad = start_pose();
  bad.orientation << 2.0, 0.0, 0.0, 0.0;  // not a unit quaternion: reset() refuses it
  firmware->seed(bad);
  host->seed(bad);
  const ImpedanceCommand<double> f = firmware->command(measured(start_pose()));
  const ImpedanceCommand<double> h = host->command(measured(start_pose()));
  expect_mon_hold(f, bad, config);
  expect_mon_hold(h, bad, config);
  EXPECT_EQ(firmware->last_status(), host->last_status());
}

TEST_F(BothClients, CommandTheSameOnceSeeded) {
  Pose<double> pose = start_pose();
  firmware->seed(pose);
  host->seed(pose);
  int commanded = 0;
  for (int k = 0; k < 100; ++k) {
    const ImpedanceCommand<double> f = firmware->command(measured(pose));
    const ImpedanceCommand<double> h = host->command(measured(pose));
    ASSERT_EQ(f.pose.position, h.pose.position) << "step " << k;
    ASSERT_EQ(f.pose.orientation, h.pose.orientation) << "step " << k;
    ASSERT_EQ(f.wrench, h.wrench) << "step " << k;
    ASSERT_EQ(f.stiffness, h.stiffness) << "step " << k;
    ASSERT_EQ(f.damping, h.damping) << "step " << k;
    ASSERT_EQ(firmware->last_status(), host->last_status()) << "step " << k;
    ASSERT_EQ(firmware->belief_argmax(), host->belief_argmax()) << "step " << k;
    commanded += f.stiffness != config.safe_stiffness;
    pose.position = f.pose.position;  // the arm follows the setpoint
  }
  EXPECT_EQ(commanded, 100);  // the skill's own gains, not a hold's
  EXPECT_EQ(firmware->last_step().belief.size(), 10);
  EXPECT_EQ(host->last_step().belief.size(), 10u);
}

}  // namespace
