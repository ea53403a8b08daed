// SkillRate (port/skill_rate.hpp): the skill steps at its model's period behind a faster KRC,
// and the setpoint walks to each new command in equal parts.
#include <gtest/gtest.h>

#include <cmath>

#include "fake_skill.hpp"
#include "incontact/port/skill_rate.hpp"

namespace incontact::port {
namespace {

Measurement<double> at_period(double period) {
  Measurement<double> m;
  m.period = period;
  return m;
}

Pose<double> at(double x, double y, double z) {
  Pose<double> p;
  p.position << x, y, z;
  return p;
}

TEST(SkillRate, TheDecimationIsTheRatioOfThePeriodsRoundedAndAtLeastOne) {
  EXPECT_EQ(skill_decimation(0.01, 0.001), 10);
  EXPECT_EQ(skill_decimation(0.01, 0.002), 5);
  EXPECT_EQ(skill_decimation(0.01, 0.003), 3);  // 3.33
  EXPECT_EQ(skill_decimation(0.01, 0.01), 1);
  EXPECT_EQ(skill_decimation(0.01, 0.05), 1);  // a slower KRC: every measurement steps the skill
  EXPECT_EQ(skill_decimation(0.01, 0.0), 1);
  EXPECT_EQ(skill_decimation(std::nan(""), 0.001), 1);
}

TEST(SkillRate, AtTheModelsPeriodEveryMeasurementStepsTheSkillAndPassesItsCommand) {
  test::FakeSkill skill;
  SkillRate<test::FakeSkill> rate(skill, 0.01);
  rate.seed(at(0.5, 0.1, 0.4));
  for (int k = 1; k <= 5; ++k) {
    const ImpedanceCommand<double> c = rate.command(at_period(0.01));
    EXPECT_TRUE(rate.stepped());
    EXPECT_EQ(skill.commands, k);
    EXPECT_DOUBLE_EQ(c.pose.position(2), 0.4 - 0.001 * k);
  }
  EXPECT_EQ(rate.skill_steps(), 5u);
}

TEST(SkillRate, AtOneMillisecondTheSkillStepsEveryTenthAndTheSetpointWalksInTenths) {
  test::FakeSkill skill;  // descends 1 mm per skill step
  SkillRate<test::FakeSkill> rate(skill, 0.01);
  rate.seed(at(0.5, 0.1, 0.4));
  for (int step = 1; step <= 3; ++step) {
    for (int j = 1; j <= 10; ++j) {
      const ImpedanceCommand<double> c = rate.command(at_period(0.001));
      EXPECT_EQ(rate.stepped(), j == 1);
      EXPECT_EQ(skill.commands, step);
      // from the previous skill command (the seed first) to the new one, j tenths of the way
      const double expected = 0.4 - 0.001 * (step - 1) - 0.0001 * j;
      EXPECT_NEAR(c.pose.position(2), expected, 1e-15) << "step " << step << " period " << j;
      EXPECT_DOUBLE_EQ(c.stiffness(2), 1000);
    }
  }
  EXPECT_EQ(rate.decimation(), 10);
  EXPECT_EQ(skill.commands, 3);
}

TEST(SkillRate, TheLastPeriodOfAStepSendsTheSkillsPoseExactlyAndOrientationIsSlerped) {
  test::FakeSkill skill;
  ImpedanceCommand<double> target;
  target.pose.position << 0.2, 0.0, 0.3;
  const double half = 0.1;  // a 0.2 rad turn about z
  target.pose.orientation << std::cos(half), 0, 0, std::sin(half);
  target.damping.setConstant(0.7);
  skill.next = target;
  SkillRate<test::FakeSkill> rate(skill, 0.01);
  rate.seed(at(0.2, 0.0, 0.31));
  ImpedanceCommand<double> c;
  for (int j = 1; j <= 4; ++j) {
    c = rate.command(at_period(0.0025));
    if (j == 2) {  // half way: 0.1 rad about z, 5 mm down
      EXPECT_NEAR(c.pose.orientation(0), std::cos(0.05), 1e-12);
      EXPECT_NEAR(c.pose.orientation(3), std::sin(0.05), 1e-12);
      EXPECT_NEAR(c.pose.position(2), 0.305, 1e-12);
    }
  }
  EXPECT_EQ(c.pose.position, target.pose.position);
  EXPECT_EQ(c.pose.orientation, target.pose.orientation);
}

TEST(SkillRate, ASeedRestartsTheWalkFromTheMirroredPose) {
  test::FakeSkill skill;
  SkillRate<test::FakeSkill> rate(skill, 0.01);
  rate.seed(at(0.5, 0.1, 0.4));
  for (int j = 0; j < 4; ++j) rate.command(at_period(0.001));  // part way into a step
  rate.seed(at(0.6, 0.1, 0.4));
  const ImpedanceCommand<double> c = rate.command(at_period(0.001));
  EXPECT_TRUE(rate.stepped());
  EXPECT_EQ(skill.seeds, 2);
  EXPECT_NEAR(c.pose.position(0), 0.6, 1e-15);  // from the new seed, not from the old walk
  EXPECT_NEAR(c.pose.position(2), 0.4 - 0.0001, 1e-15);
}

}  // namespace
}  // namespace incontact::port
