// SkillController: the per-cycle step end to end, lost track, bad measurements.
#include "incontact/skill_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "random_model.hpp"

namespace incontact {
namespace {

using D4 = SkillSpec<double, 4, 30>;
using F4 = SkillSpec<float, 4, 30>;

template <class Spec>
Pose<typename Spec::Scalar> pose_of(const Vec<typename Spec::Scalar, kPoseDim>& z) {
  Pose<typename Spec::Scalar> p;
  p.position = z.template head<3>();
  p.orientation = z.template tail<4>().normalized();
  return p;
}

template <class Spec>
bool step_finite(const SkillStep<Spec>& s) {
  return all_finite(s.command) && all_finite(s.belief);
}

template <class Spec>
void tracks_then_loses_track() {
  using Scalar = typename Spec::Scalar;
  Random rng(21);
  const Model<Spec> m = test::random_model<Spec>(rng, 30);
  SkillController<Spec> c;
  ASSERT_TRUE(c.load(m).ok());
  const auto poses = test::random_poses<Spec>(rng, m, 60);
  ASSERT_TRUE(c.reset(pose_of<Spec>(poses[0])));
  SkillStep<Spec> cmd;
  for (const auto& z : poses) {
    cmd = c.step(pose_of<Spec>(z));
    ASSERT_EQ(cmd.status & step_status::lost_track, 0);
    ASSERT_TRUE(step_finite(cmd));
    EXPECT_NEAR(double(cmd.belief.sum()), 1.0, 1e-5);
    EXPECT_NEAR(double(cmd.command.pose.orientation.norm()), 1.0, 1e-5);
  }
  // eq. 12: the commanded position is one period of the regressed velocity from the measured one.
  const Pose<Scalar> last = pose_of<Spec>(poses.back());
  EXPECT_LT((cmd.command.pose.position - last.position).norm(), Scalar(0.01));

  // A pose 1 m from every state: lost track, everything finite, held still, no wrench.
  Pose<Scalar> far = last;
  far.position += Vec<Scalar, 3>(Scalar(1), Scalar(0), Scalar(0));
  const SkillStep<Spec> lost = c.step(far);
  EXPECT_NE(lost.status & step_status::lost_track, 0);
  EXPECT_TRUE(step_finite(lost));
  EXPECT_EQ(lost.command.pose.position, far.position);
  EXPECT_EQ(lost.command.pose.orientation, cmd.command.pose.orientation);
  EXPECT_EQ(lost.command.wrench, (Vec<Scalar, 6>::Zero()));
  EXPECT_EQ(lost.belief, cmd.belief);
  // The hold is stiff (k_max on every axis), whatever the belief made it before.
  EXPECT_EQ(lost.command.stiffness, m.stiffness_max);
  // Back near the states it tracks again.
  const SkillStep<Spec> again = c.step(last);
  EXPECT_EQ(again.status & step_status::lost_track, 0);
}

TEST(SkillController, TracksThenLosesTrackWithFiniteOutputsDouble) { tracks_then_loses_track<D4>(); }
TEST(SkillController, TracksThenLosesTrackWithFiniteOutputsFloat) { tracks_then_loses_track<F4>(); }

TEST(SkillController, RefusesBadMeasurementsAndHolds) {
  Random rng(5);
  const Model<D4> m = test::random_model<D4>(rng, 30);
  SkillController<D4> c;
  ASSERT_TRUE(c.load(m).ok());
  const auto poses = test::random_poses<D4>(rng, m, 10);
  EXPECT_EQ(c.step(pose_of<D4>(poses[0])).status, step_status::not_ready);  // before reset
  ASSERT_TRUE(c.reset(pose_of<D4>(poses[0])));
  SkillStep<D4> good;
  for (const auto& z : poses) good = c.step(pose_of<D4>(z));
  Pose<double> nan_pose = pose_of<D4>(poses.back());
  nan_pose.position(1) = std::numeric_limits<double>::quiet_NaN();
  SkillStep<D4> held = c.step(nan_pose);
  EXPECT_EQ(held.status, step_status::bad_measurement);
  EXPECT_EQ(held.command.pose.position, good.command.pose.position);
  EXPECT_EQ(held.command.stiffness, m.stiffness_max);
  EXPECT_EQ(held.command.wrench, (Vec<double, 6>::Zero()));
  EXPECT_TRUE(step_finite(held));
  Pose<double> not_unit = pose_of<D4>(poses.back());
  not_unit.orientation *= 1.1;
  held = c.step(not_unit);
  EXPECT_EQ(held.status, step_status::bad_measurement);
  EXPECT_TRUE(step_finite(held));
  EXPECT_FALSE(c.reset(nan_pose));
}

TEST(SkillController, RefusesAnInvalidModelWithItsReason) {
  Random rng(5);
  Model<D4> m = test::random_model<D4>(rng, 30);
  m.transition(2, 2) = 0.1;
  SkillController<D4> c;
  const ModelCheck check = c.load(m);
  EXPECT_EQ(check.error, ModelError::transition_self_loop);
  EXPECT_EQ(check.index, 2);
  EXPECT_FALSE(c.reset(Pose<double>{}));
  m = test::random_model<D4>(rng, 30);
  m.t_max = 31;
  EXPECT_EQ(c.load(m).error, ModelError::t_max_out_of_range);
}

TEST(SkillController, FlipsMeasuredQuaternionsOntoTheModelHemisphere) {
  Random rng(6);
  const Model<D4> m = test::random_model<D4>(rng, 30);
  SkillController<D4> a, b;
  ASSERT_TRUE(a.load(m).ok());
  ASSERT_TRUE(b.load(m).ok());
  const auto poses = test::random_poses<D4>(rng, m, 30);
  ASSERT_TRUE(a.reset(pose_of<D4>(poses[0])));
  Pose<double> flipped0 = pose_of<D4>(poses[0]);
  flipped0.orientation = -flipped0.orientation;
  ASSERT_TRUE(b.reset(flipped0));
  for (const auto& z : poses) {
    Pose<double> p = pose_of<D4>(z), q = p;
    q.orientation = -q.orientation;  // the same rotation
    const auto ca = a.step(p), cb = b.step(q);
    EXPECT_EQ(ca.command.pose.position, cb.command.pose.position);
    EXPECT_EQ(ca.command.pose.orientation, cb.command.pose.orientation);
    EXPECT_EQ(ca.belief, cb.belief);
  }
}

}  // namespace
}  // namespace incontact

namespace incontact {
namespace {

// A final state (no outgoing transition) keeps the belief once the task is over, however long
// the robot stays there, in float as in double.
// eq. 12 from the last commanded x*: each step adds the same tau xdot* that the measured form
// adds to x_t (the regression sees only the measured pose), starting at the reset pose.
TEST(SkillController, IntegratesThePositionFromTheLastCommandWhenAsked) {
  Random rng(33);
  const Model<D4> m = test::random_model<D4>(rng, 30);
  SkillOptions commanded_options;
  commanded_options.position_integration = PositionIntegration::commanded;
  SkillController<D4> measured, commanded;
  ASSERT_TRUE(measured.load(m).ok());
  ASSERT_TRUE(commanded.load(m, commanded_options).ok());
  const auto poses = test::random_poses<D4>(rng, m, 40);
  ASSERT_TRUE(measured.reset(pose_of<D4>(poses[0])));
  ASSERT_TRUE(commanded.reset(pose_of<D4>(poses[0])));
  Vec<double, 3> previous = pose_of<D4>(poses[0]).position;
  double largest_gap = 0;
  for (const auto& z : poses) {
    const Pose<double> x = pose_of<D4>(z);
    const SkillStep<D4> a = measured.step(x);
    const SkillStep<D4> b = commanded.step(x);
    ASSERT_EQ(a.status, b.status);
    ASSERT_EQ(a.belief, b.belief);
    ASSERT_EQ(a.command.wrench, b.command.wrench);
    const Vec<double, 3> step = a.command.pose.position - x.position;
    EXPECT_LT((b.command.pose.position - (previous + step)).norm(), 1e-12);
    largest_gap = std::max(largest_gap, (b.command.pose.position - a.command.pose.position).norm());
    previous = b.command.pose.position;
  }
  EXPECT_GT(largest_gap, 1e-6);  // the two forms really differ on this sequence

  // Lost track holds at the measured pose, and integration restarts from there.
  Pose<double> far = pose_of<D4>(poses.back());
  far.position += Vec<double, 3>(1, 0, 0);
  EXPECT_EQ(commanded.step(far).command.pose.position, far.position);
}

template <class Spec>
void rests_in_the_final_state() {
  using Scalar = typename Spec::Scalar;
  // A model whose first state is not so far from the last one's mean that the path through
  // the chain falls below float's range (then the filter rightly reports lost track).
  Random rng(32);
  Model<Spec> m = test::random_model<Spec>(rng, 30);
  m.initial.setZero();
  m.initial(0) = Scalar(1);
  m.transition.setZero();
  for (int j = 0; j + 1 < Spec::N; ++j) m.transition(j, j + 1) = Scalar(1);  // left to right, last is final
  SkillController<Spec> c;
  ASSERT_TRUE(c.load(m).ok());
  Pose<Scalar> p;
  Vec<Scalar, kPoseDim> last_mean;
  for (int k = 0; k < kPoseDim; ++k) last_mean(k) = m.mean(pose_index<Spec::ForceDim>(k), Spec::N - 1);
  p = pose_of<Spec>(last_mean);
  ASSERT_TRUE(c.reset(p));
  SkillStep<Spec> cmd;
  for (int t = 0; t < 2000; ++t) {  // far longer than any duration (t_max = 30)
    cmd = c.step(p);
    ASSERT_EQ(cmd.status & step_status::lost_track, 0) << "step " << t;
  }
  EXPECT_GT(double(cmd.belief(Spec::N - 1)), 0.99);
  EXPECT_TRUE(step_finite(cmd));
}

TEST(SkillController, RestsInTheFinalStateDouble) { rests_in_the_final_state<D4>(); }
TEST(SkillController, RestsInTheFinalStateFloat) { rests_in_the_final_state<F4>(); }

}  // namespace
}  // namespace incontact
