// The controller application steps the shared AnySkill (sim/cli/any_skill.hpp) once per
// measurement: with its SkillStep's belief reserved once, a step does not touch the heap.
#include <gtest/gtest.h>

#include <string>

#include "any_skill.hpp"
#include "heap_counter.hpp"

namespace {

TEST(PortNoHeap, AnySkillStepsIntoAReservedStepWithoutAllocating) {
  std::string error;
  const auto skill = incontact::cli::load_skill(INCONTACT_FIXTURE_MODEL, {}, error);
  ASSERT_TRUE(skill) << error;
  incontact::Pose<double> pose;
  pose.position << 0.55, 0.0, 0.255;              // the button scene's start TCP
  pose.orientation << 1.0, 0.0, 0.0, 0.0;         // the start orientation (the model's first mean)
  ASSERT_TRUE(skill->reset(pose));
  incontact::cli::SkillStep step;
  step.belief.reserve(incontact::cli::kMaxStates);  // what cmd_controller.cpp does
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

}  // namespace
