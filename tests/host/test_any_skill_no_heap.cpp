// The controller application steps the shared AnySkill (incontact/host/any_skill.hpp) once per
// measurement: with its AnySkillStep's belief reserved on construction, a step does not touch
// the heap.
#include <gtest/gtest.h>

#include <string>

#include "heap_counter.hpp"
#include "incontact/host/any_skill.hpp"
#include "incontact/host/any_skill_client.hpp"
#include "incontact/port/skill_rate.hpp"

namespace {

TEST(HostNoHeap, AnySkillStepsIntoAReservedStepWithoutAllocating) {
  std::string error;
  const auto skill = incontact::host::load_skill(INCONTACT_FIXTURE_MODEL, {}, error);
  ASSERT_TRUE(skill) << error;
  incontact::Pose<double> pose;
  pose.position << 0.55, 0.0, 0.255;              // the button scene's start TCP
  pose.orientation << 1.0, 0.0, 0.0, 0.0;         // the start orientation (the model's first mean)
  ASSERT_TRUE(skill->reset(pose));
  incontact::host::AnySkillStep step;  // its belief reserved for the largest model
  int ok_steps = 0;
  incontact::test::HeapScope scope;
  for (int k = 0; k < 200; ++k) {
    skill->step(pose, step);
    ok_steps += step.status == incontact::step_status::ok || step.status == incontact::step_status::belief_held;
    pose.position(2) -= 0.0001;
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(step.belief.size(), 10u);
  EXPECT_GT(ok_steps, 0);
}

// The controller's per-measurement path at 1 kHz: SkillRate over the AnySkillClient (a skill
// step every 10th measurement, the walk in between), no heap either.
TEST(HostNoHeap, TheControllersClientAtOneMillisecondDoesNotAllocate) {
  std::string error;
  const auto skill = incontact::host::load_skill(INCONTACT_FIXTURE_MODEL, {}, error);
  ASSERT_TRUE(skill) << error;
  incontact::port::SessionConfig<double> config;
  incontact::host::AnySkillClient client(*skill, config);
  incontact::port::SkillRate<incontact::host::AnySkillClient> rate(client, skill->period());
  incontact::port::Measurement<double> m;
  m.pose.position << 0.55, 0.0, 0.255;
  m.period = 0.001;
  rate.seed(m.pose);
  incontact::test::HeapScope scope;
  for (int k = 0; k < 2000; ++k) {
    const incontact::ImpedanceCommand<double> c = rate.command(m);
    m.pose.position(2) = c.pose.position(2) + 0.00001;  // the arm trails the setpoint
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(rate.skill_steps(), 200u);
  EXPECT_EQ(rate.decimation(), 10);
}

}  // namespace
