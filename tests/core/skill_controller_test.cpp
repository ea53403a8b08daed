// SkillController: the per-cycle step end to end, lost track, bad measurements.
#include "incontact/skill_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <vector>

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
  const Pose<Scalar> last = pose_of<Spec>(poses.back());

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

// eq. 9 from the raw model, independently of prepare() and regress(): xdot* = sum_i h_i
// (mu_xdot,i + S_xdot,x S_xx^-1 (x - mu_x,i)), in long double with Eigen's LU.
template <class Spec>
Vec<long double, 3> regressed_velocity(const Model<Spec>& m, const Vec<typename Spec::Scalar, Spec::N>& h,
                                       const Vec<typename Spec::Scalar, 3>& x) {
  using L = typename Spec::Layout;
  Vec<long double, 3> v = Vec<long double, 3>::Zero();
  for (int i = 0; i < Spec::N; ++i) {
    const Mat<long double, Spec::ObsDim, Spec::ObsDim> s = m.covariance[static_cast<std::size_t>(i)].template cast<long double>();
    const Vec<long double, Spec::ObsDim> mu = m.mean.col(i).template cast<long double>();
    const Mat<long double, 3, 3> s_vx = s.template block<3, 3>(L::velocity, L::position);
    const Mat<long double, 3, 3> s_xx = s.template block<3, 3>(L::position, L::position);
    const Vec<long double, 3> dx = x.template cast<long double>() - mu.template segment<3>(L::position);
    v += static_cast<long double>(h(i)) * (mu.template segment<3>(L::velocity) + s_vx * s_xx.fullPivLu().solve(dx));
  }
  return v;
}

// eq. 12: x*_{t+1} = x_t + tau xdot*_t from the measured pose (the default), or x*_t + tau
// xdot*_t from the last commanded position (PositionIntegration::commanded), to the scalar's
// precision: `ulps` units in the last place of the position's magnitude, plus the float gains'
// relative error `gain_error` on the velocity step tau xdot*.
template <class Spec>
void commanded_position_is_eq12(PositionIntegration integration, double ulps, double gain_error) {
  using Scalar = typename Spec::Scalar;
  Random rng(21);
  const Model<Spec> m = test::random_model<Spec>(rng, 30);
  SkillOptions options = paper_options();  // eq. 12 as printed: unbounded GMR, no contact options
  options.position_integration = integration;
  SkillController<Spec> c;
  ASSERT_TRUE(c.load(m, options).ok());
  const auto poses = test::random_poses<Spec>(rng, m, 60);
  ASSERT_TRUE(c.reset(pose_of<Spec>(poses[0])));
  Vec<long double, 3> previous = pose_of<Spec>(poses[0]).position.template cast<long double>();  // x* after reset
  const long double tau = static_cast<long double>(m.period);
  long double worst = 0, largest_step = 0;
  for (const auto& z : poses) {
    const Pose<Scalar> pose = pose_of<Spec>(z);
    const SkillStep<Spec> cmd = c.step(pose);
    ASSERT_EQ(cmd.status & (step_status::lost_track | step_status::bad_measurement | step_status::not_ready), 0);
    const Vec<long double, 3> step = tau * regressed_velocity(m, cmd.belief, pose.position);
    const Vec<long double, 3> origin =
        integration == PositionIntegration::measured ? pose.position.template cast<long double>() : previous;
    const long double error = (cmd.command.pose.position.template cast<long double>() - (origin + step)).cwiseAbs().maxCoeff();
    const long double allowed = static_cast<long double>(ulps) * std::numeric_limits<Scalar>::epsilon() *
                                    origin.cwiseAbs().maxCoeff() +
                                static_cast<long double>(gain_error) * step.cwiseAbs().maxCoeff();
    EXPECT_LE(error, allowed) << "error " << double(error) << " m, allowed " << double(allowed);
    worst = std::max(worst, error);
    largest_step = std::max(largest_step, step.cwiseAbs().maxCoeff());
    previous = cmd.command.pose.position.template cast<long double>();
  }
  std::printf("eq. 12 (%s, %s): worst |x* - expected| %.3g m, largest tau xdot* %.3g m\n",
              integration == PositionIntegration::measured ? "measured" : "commanded",
              sizeof(Scalar) == 4 ? "float" : "double", double(worst), double(largest_step));
  // The velocity term is what is checked: it is far larger than the error allowed.
  EXPECT_GT(largest_step, 1e3L * worst + 1e-6L);
}

TEST(SkillController, CommandedPositionIsEq12FromTheMeasuredPose) {
  commanded_position_is_eq12<D4>(PositionIntegration::measured, 4, 1e-12);
  commanded_position_is_eq12<F4>(PositionIntegration::measured, 4, 1e-4);
}

TEST(SkillController, CommandedPositionIsEq12FromTheLastCommand) {
  commanded_position_is_eq12<D4>(PositionIntegration::commanded, 4, 1e-12);
  commanded_position_is_eq12<F4>(PositionIntegration::commanded, 4, 1e-4);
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

// Each option that reads the wrench, alone, makes a non-finite wrench a bad measurement.
TEST(SkillController, EveryWrenchReadingOptionRefusesANonFiniteWrench) {
  Random rng(6);
  const Model<D4> m = test::random_model<D4>(rng, 30);
  const auto poses = test::random_poses<D4>(rng, m, 4);
  const auto only = [](void (*set)(SkillOptions&)) {
    SkillOptions o = paper_options();  // nothing reads the wrench
    set(o);
    return o;
  };
  const SkillOptions each[] = {
      only([](SkillOptions& o) { o.touch_evidence = 0.02; }), only([](SkillOptions& o) { o.measured_contact = true; }),
      only([](SkillOptions& o) { o.contact_clock = true; }), only([](SkillOptions& o) { o.hold_contact_axes = true; }),
      only([](SkillOptions& o) { o.follow_released_axes = true; }),
      only([](SkillOptions& o) { o.mask_pushed_axes = true; }), only([](SkillOptions& o) { o.contact_damping_mass = 4; })};
  EXPECT_FALSE(reads_wrench(paper_options()));
  Vec<double, 6> wrench = Vec<double, 6>::Zero();
  wrench(2) = std::numeric_limits<double>::quiet_NaN();
  for (const SkillOptions& o : each) {
    EXPECT_TRUE(reads_wrench(o));
    SkillController<D4> c;
    ASSERT_TRUE(c.load(m, o).ok());
    ASSERT_TRUE(c.reset(pose_of<D4>(poses[0])));
    EXPECT_EQ(c.step(pose_of<D4>(poses[1]), wrench).status, step_status::bad_measurement);
  }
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
  SkillOptions commanded_options = paper_options();  // eq. 12's two forms, nothing else changed
  commanded_options.position_integration = PositionIntegration::commanded;
  SkillController<D4> measured, commanded;
  ASSERT_TRUE(measured.load(m, paper_options()).ok());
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

// Released axes (SkillOptions::follow_released_axes): where the setpoint lies behind the push
// ((x* - x) f < 0) or the regressed velocity backs off from it (xdot* f < 0), x* starts from
// x* - (1 - k / k_max) g (x* - x); otherwise from x*, exactly as with the option off. The
// velocity step tau xdot* is the one the option-off controller adds (the regression sees only
// the measured pose; holding a contact axis only scales a step into the push), so each step is
// checked against it.
TEST(SkillController, ReleasedAxesStartFromTheMeasuredPositionBehindOrLeavingThePush) {
  Random rng(35);
  Model<D4> m = test::random_model<D4>(rng, 30);
  m.contact_probability.setConstant(0.9);  // every state in contact: the stiffness is released
  SkillOptions off;
  off.follow_released_axes = false;
  SkillController<D4> follow, keep;
  ASSERT_TRUE(follow.load(m).ok());
  ASSERT_TRUE(keep.load(m, off).ok());
  const auto poses = test::random_poses<D4>(rng, m, 60);
  ASSERT_TRUE(follow.reset(pose_of<D4>(poses[0])));
  ASSERT_TRUE(keep.reset(pose_of<D4>(poses[0])));
  Vec<double, 3> follow_last = pose_of<D4>(poses[0]).position, keep_last = follow_last;
  int behind = 0, leaving = 0, kept = 0;
  for (const auto& z : poses) {
    const Pose<double> x = pose_of<D4>(z);
    Vec<double, 6> wrench = Vec<double, 6>::Zero();
    for (int a = 0; a < 3; ++a) wrench(a) = rng.uniform(-20.0, 20.0);  // pushes either way
    const SkillStep<D4> f = follow.step(x, wrench);
    const SkillStep<D4> k = keep.step(x, wrench);
    ASSERT_EQ(f.status & step_status::lost_track, 0);
    ASSERT_EQ(f.belief, k.belief);
    ASSERT_EQ(f.command.stiffness, k.command.stiffness);
    const Vec<double, 3> step = k.command.pose.position - keep_last;  // tau xdot*
    for (int a = 0; a < 3; ++a) {
      const double offset = follow_last(a) - x.position(a);
      double origin = follow_last(a);
      const bool is_behind = offset * wrench(a) < 0;
      const bool is_leaving = step(a) * wrench(a) < 0;
      if (is_behind || is_leaving) {
        const double released = 1.0 - f.command.stiffness(a) / m.stiffness_max(a);
        const double g = touch_function(follow.model().touch_scale(a), std::fabs(wrench(a)));
        origin -= released * g * offset;
        if (released * g > 0.5) ++(is_behind ? behind : leaving);
      } else {
        ++kept;
      }
      EXPECT_NEAR(f.command.pose.position(a), origin + step(a), 1e-12) << "axis " << a;
    }
    follow_last = f.command.pose.position;
    keep_last = k.command.pose.position;
  }
  EXPECT_GT(behind, 20);  // every branch is exercised
  EXPECT_GT(leaving, 10);
  EXPECT_GT(kept, 20);
  EXPECT_GT((follow_last - keep_last).norm(), 1e-3);
}

// eq. 10-11 from the raw model at the pose [x; q], independently of prepare() and regress(), in
// long double with Eigen's LU: the quaternion rate qdot* and the force f*.
struct RateAndForce {
  Vec<long double, 4> rate;
  Vec<long double, 3> force;
};
RateAndForce regressed_rate_and_force(const Model<D4>& m, const Vec<double, 4>& h, const Vec<double, 3>& x,
                                      const Vec<double, 4>& q) {
  using L = D4::Layout;
  RateAndForce out{Vec<long double, 4>::Zero(), Vec<long double, 3>::Zero()};
  for (int i = 0; i < D4::N; ++i) {
    const Mat<long double, D4::ObsDim, D4::ObsDim> s = m.covariance[static_cast<std::size_t>(i)].cast<long double>();
    const Vec<long double, D4::ObsDim> mu = m.mean.col(i).cast<long double>();
    const Vec<long double, 3> dx = x.cast<long double>() - mu.segment<3>(L::position);
    const Vec<long double, 4> dq = q.cast<long double>() - mu.segment<4>(L::orientation);
    const Mat<long double, 4, 4> s_qq = s.block<4, 4>(L::orientation, L::orientation);
    const Mat<long double, 3, 3> s_xx = s.block<3, 3>(L::position, L::position);
    out.rate += static_cast<long double>(h(i)) *
                (mu.segment<4>(L::orientation_rate) + s.block<4, 4>(L::orientation_rate, L::orientation) * s_qq.fullPivLu().solve(dq));
    out.force += static_cast<long double>(h(i)) * (mu.segment<3>(L::force) +
                                                   s.block<3, 4>(L::force, L::orientation) * s_qq.fullPivLu().solve(dq) +
                                                   s.block<3, 3>(L::force, L::position) * s_xx.fullPivLu().solve(dx));
  }
  return out;
}

// regression_orientation: eq. 10-11 are evaluated at [x; q*_t] (commanded, the default) or at the
// measured [x; q_t], and eq. 13 turns qdot* into omega at that same orientation. Each step's q*
// and f* are checked against the raw formulas at the orientation the option names (the paper's
// form otherwise: unbounded GMR, no contact options).
TEST(SkillController, RegressesTheOrientationRateAndForceWhereTheOptionSays) {
  Random rng(37);
  const Model<D4> m = test::random_model<D4>(rng, 30);
  const auto poses = test::random_poses<D4>(rng, m, 60);
  double gap = 0;  // between the two forms' q*
  Vec<double, 4> other_last = Vec<double, 4>::Zero();
  for (const RegressionOrientation where : {RegressionOrientation::commanded, RegressionOrientation::measured}) {
    SkillOptions options = paper_options();
    options.regression_orientation = where;
    SkillController<D4> c;
    ASSERT_TRUE(c.load(m, options).ok());
    ASSERT_TRUE(c.reset(pose_of<D4>(poses[0])));
    Vec<double, 4> q_cmd = on_hemisphere<double>(pose_of<D4>(poses[0]).orientation, c.model().hemisphere);
    for (const auto& z : poses) {
      const Pose<double> p = pose_of<D4>(z);
      const SkillStep<D4> out = c.step(p);
      ASSERT_EQ(out.status & (step_status::lost_track | step_status::bad_measurement), 0);
      const Vec<double, 4> q_measured = on_hemisphere<double>(p.orientation, c.model().hemisphere);
      const Vec<double, 4> at = where == RegressionOrientation::commanded ? q_cmd : q_measured;
      const RateAndForce r = regressed_rate_and_force(m, out.belief, p.position, at);
      const Vec<double, 4> expected = integrate_orientation<double>(
          q_cmd, angular_velocity<double>(r.rate.cast<double>(), at), m.period, c.model().hemisphere);
      EXPECT_LT((out.command.pose.orientation - expected).norm(), 1e-12);
      EXPECT_LT((out.command.wrench.head<3>().cast<long double>() - r.force).norm(), 1e-9L);
      q_cmd = out.command.pose.orientation;
    }
    if (where == RegressionOrientation::measured) gap = (q_cmd - other_last).norm();
    other_last = q_cmd;
  }
  EXPECT_GT(gap, 1e-4);  // the two forms really differ on this sequence
}

// E[q | x] from the raw model (unbounded): sum_i h_i (mu_q + S_qx S_xx^-1 (x - mu_x)), normalised.
Vec<double, 4> conditional_orientation_of(const Model<D4>& m, const Vec<double, 4>& h, const Vec<double, 3>& x) {
  using L = D4::Layout;
  Vec<long double, 4> sum = Vec<long double, 4>::Zero();
  for (int i = 0; i < D4::N; ++i) {
    const Mat<long double, D4::ObsDim, D4::ObsDim> s = m.covariance[static_cast<std::size_t>(i)].cast<long double>();
    const Vec<long double, D4::ObsDim> mu = m.mean.col(i).cast<long double>();
    const Vec<long double, 3> dx = x.cast<long double>() - mu.segment<3>(L::position);
    sum += static_cast<long double>(h(i)) *
           (mu.segment<4>(L::orientation) +
            s.block<4, 3>(L::orientation, L::position) * s.block<3, 3>(L::position, L::position).fullPivLu().solve(dx));
  }
  return sum.normalized().cast<double>();
}

// settle_rate kappa, settle_speed W: omega = omega* + max(0, 1 - |omega*| / W) 2 kappa vec(qbar (x)
// conj(q*_t)), qbar = E[q | x] on q*_t's hemisphere, then eq. 13. Each step is checked against
// the raw formulas (the paper's form otherwise), with W such that the pull is partial on some steps
// and off on others of this sequence.
TEST(SkillController, SettlingDrawsQStarTowardsTheConditionalOrientationWhereTheRotationIsSlow) {
  Random rng(41);
  const Model<D4> m = test::random_model<D4>(rng, 30);
  const auto poses = test::random_poses<D4>(rng, m, 60);
  SkillOptions options = paper_options();
  options.regression_orientation = RegressionOrientation::commanded;
  options.settle_rate = 5;
  options.settle_speed = 4;
  SkillController<D4> c;
  ASSERT_TRUE(c.load(m, options).ok());
  ASSERT_TRUE(c.reset(pose_of<D4>(poses[0])));
  Vec<double, 4> q_cmd = on_hemisphere<double>(pose_of<D4>(poses[0]).orientation, c.model().hemisphere);
  int partial = 0, off = 0;
  double pulled = 0;  // the largest change of q* the pull made
  for (const auto& z : poses) {
    const Pose<double> p = pose_of<D4>(z);
    const SkillStep<D4> out = c.step(p);
    ASSERT_EQ(out.status & (step_status::lost_track | step_status::bad_measurement), 0);
    const Vec<double, 3> omega =
        angular_velocity<double>(regressed_rate_and_force(m, out.belief, p.position, q_cmd).rate.cast<double>(), q_cmd);
    const double gate = std::max(0.0, 1 - omega.norm() / (options.settle_speed * kRadiansPerDegree));
    off += gate == 0.0;
    partial += gate > 0 && gate < 1;
    Vec<double, 4> target = conditional_orientation_of(m, out.belief, p.position);
    if (target.dot(q_cmd) < 0) target = -target;
    const Vec<double, 3> pull = 2 * options.settle_rate * quat_multiply<double>(target, quat_conjugate<double>(q_cmd)).tail<3>();
    const Vec<double, 4> expected =
        integrate_orientation<double>(q_cmd, Vec<double, 3>(omega + gate * pull), m.period, c.model().hemisphere);
    EXPECT_LT((out.command.pose.orientation - expected).norm(), 1e-12);
    pulled = std::max(pulled, (expected - integrate_orientation<double>(q_cmd, omega, m.period, c.model().hemisphere)).norm());
    q_cmd = out.command.pose.orientation;
  }
  EXPECT_GT(partial, 5);
  EXPECT_GT(off, 5);
  EXPECT_GT(pulled, 1e-4);  // the pull is not negligible on this sequence

  // A speed that is not positive means no pull: eq. 13 alone, as with the rate 0.
  SkillOptions no_speed = options, no_rate = options;
  no_speed.settle_speed = -1;
  no_rate.settle_rate = 0;
  SkillController<D4> a, b;
  ASSERT_TRUE(a.load(m, no_speed).ok());
  ASSERT_TRUE(b.load(m, no_rate).ok());
  ASSERT_TRUE(a.reset(pose_of<D4>(poses[0])));
  ASSERT_TRUE(b.reset(pose_of<D4>(poses[0])));
  for (const auto& z : poses) {
    EXPECT_EQ(a.step(pose_of<D4>(z)).command.pose.orientation, b.step(pose_of<D4>(z)).command.pose.orientation);
  }
}

// evidence_weight w: each step's log Q (eq. 7) enters the forward variable times w, so the
// belief is the filter's run on w log Q; at w = 0 it follows the durations alone (the same
// belief whatever poses come, as long as the track holds).
TEST(SkillController, TemperedEvidenceIsEachStepsLogLikelihoodTimesTheWeight) {
  Random rng(39);
  const Model<D4> m = test::random_model<D4>(rng, 30);
  const auto poses = test::random_poses<D4>(rng, m, 60);
  auto options_with = [](double w) {
    SkillOptions o;
    o.touch_evidence = 0;
    o.contact_clock = false;
    o.evidence_weight = w;
    return o;
  };
  auto beliefs = [&](const SkillOptions& o, const std::vector<Vec<double, kPoseDim>>& seq) {
    SkillController<D4> c;
    EXPECT_TRUE(c.load(m, o).ok());
    EXPECT_TRUE(c.reset(pose_of<D4>(seq[0])));
    std::vector<Vec<double, 4>> out;
    for (const auto& z : seq) {
      const SkillStep<D4> s = c.step(pose_of<D4>(z));
      EXPECT_EQ(s.status & (step_status::lost_track | step_status::bad_measurement), 0);
      out.push_back(s.belief);
    }
    return out;
  };
  const double w = SkillOptions{}.evidence_weight;
  const SkillOptions tempered = options_with(w);
  SkillController<D4> c;
  ASSERT_TRUE(c.load(m, tempered).ok());
  ForwardFilter<D4> reference;
  reference.reset();
  const auto got = beliefs(tempered, poses);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    Vec<double, kPoseDim> z;
    const Pose<double> p = pose_of<D4>(poses[k]);
    z << p.position, on_hemisphere<double>(p.orientation, c.model().hemisphere);
    const Vec<double, 4> log_q = pose_likelihood(c.model(), z).log_q * w;
    ASSERT_TRUE(reference.update(c.model(), log_q, tempered.initial_segment));
    Vec<double, 4> h;
    reference.belief(tempered.belief, h);
    EXPECT_LT((got[k] - h).norm(), 1e-12) << "step " << k;
  }
  const auto untempered = beliefs(options_with(1), poses);
  double gap = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) gap = std::max(gap, (got[k] - untempered[k]).norm());
  EXPECT_GT(gap, 1e-2);  // the weight changes the belief on this sequence

  // w = 0: the poses do not move the belief.
  std::vector<Vec<double, kPoseDim>> shuffled(poses.rbegin(), poses.rend());
  const auto a = beliefs(options_with(0), poses), b = beliefs(options_with(0), shuffled);
  for (std::size_t k = 0; k < poses.size(); ++k) EXPECT_LT((a[k] - b[k]).norm(), 1e-12) << "step " << k;
}

// release_clock: a state's segment advances at the rate prod_a (1 - tau_a,i (1 - tau_a,to(i)) g_a),
// to(i) the state it mostly leaves to, times the contact clock's prod_a (1 - onset_a,i (1 - g_a));
// the beliefs equal a forward filter fed that clock, computed here from the prepared model.
TEST(SkillController, ReleaseClockHoldsAStateEndingAContactWhileTouchIsMeasured) {
  Random rng(41);
  const Model<D4> m = test::random_model<D4>(rng, 30);
  const auto poses = test::random_poses<D4>(rng, m, 80);
  SkillOptions o;
  o.touch_evidence = 0;
  o.evidence_weight = 1;
  o.contact_clock = true;
  o.release_clock = true;
  SkillController<D4> c;
  ASSERT_TRUE(c.load(m, o).ok());
  const PreparedModel<D4>& p = c.model();
  ASSERT_TRUE(c.reset(pose_of<D4>(poses[0])));
  SkillOptions without = o;
  without.release_clock = false;
  SkillController<D4> plain;
  ASSERT_TRUE(plain.load(m, without).ok());
  ASSERT_TRUE(plain.reset(pose_of<D4>(poses[0])));
  ForwardFilter<D4> reference;
  reference.reset();
  double gap = 0, released = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    Vec<double, 6> wrench = Vec<double, 6>::Zero();
    for (int a = 0; a < 3; ++a) wrench(a) = (k / 20) % 2 ? 8.0 * p.touch_scale(a) * rng.uniform(0.5, 1.5) : 0.0;
    const SkillStep<D4> got = c.step(pose_of<D4>(poses[k]), wrench);
    const SkillStep<D4> base = plain.step(pose_of<D4>(poses[k]), wrench);
    ASSERT_EQ(got.status & (step_status::lost_track | step_status::bad_measurement), 0);
    Vec<double, 4> clock = Vec<double, 4>::Ones();
    for (int i = 0; i < 4; ++i) {
      int to = -1;
      for (int j = 0; j < 4; ++j) {
        if (j != i && p.transition(i, j) > (to < 0 ? 0.0 : p.transition(i, to))) to = j;
      }
      for (int a = 0; a < 3; ++a) {
        const double g = touch_function(p.touch_scale(a), std::fabs(wrench(a)));
        clock(i) *= 1 - p.touch_onset(a, i) * (1 - g);
        if (to >= 0) clock(i) *= 1 - p.touch_expectation(a, i) * (1 - p.touch_expectation(a, to)) * g;
        if (to >= 0) released = std::max(released, p.touch_expectation(a, i) * (1 - p.touch_expectation(a, to)) * g);
      }
    }
    Vec<double, kPoseDim> z;
    const Pose<double> pose = pose_of<D4>(poses[k]);
    z << pose.position, on_hemisphere<double>(pose.orientation, p.hemisphere);
    ASSERT_TRUE(reference.update(p, pose_likelihood(p, z).log_q, o.initial_segment, &clock,
                                 static_cast<double>(o.touch_wait_fraction)));
    Vec<double, 4> h;
    reference.belief(o.belief, h);
    EXPECT_LT((got.belief - h).norm(), 1e-12) << "step " << k;
    gap = std::max(gap, (got.belief - base.belief).norm());
  }
  EXPECT_GT(released, 0.5);  // some state ends a contact under measured touch here
  EXPECT_GT(gap, 1e-3);      // and the clock changes the belief
}

// damp_relative_to_regression: where the stiffness is released, the injected damping resists
// v - g xdot* (on) or all of v (off); nothing else of the step depends on it, so the two
// controllers' wrenches differ by exactly lost * g * xdot*, lost = 2 zeta sqrt(m)(sqrt(k_max) -
// sqrt(k)) and xdot* eq. 9 (unbounded, unmasked, at the measured pose for this check).
TEST(SkillController, InjectedDampingResistsTheDepartureFromTheRegressedVelocity) {
  Random rng(38);
  Model<D4> m = test::random_model<D4>(rng, 30);
  m.contact_probability.setConstant(0.9);  // every state in contact: the stiffness is released
  SkillOptions relative;
  relative.conditioning_radius = 0;
  relative.mask_pushed_axes = false;
  relative.regression_orientation = RegressionOrientation::measured;
  SkillOptions at_rest = relative;
  at_rest.damp_relative_to_regression = false;
  SkillController<D4> a, b;
  ASSERT_TRUE(a.load(m, relative).ok());
  ASSERT_TRUE(b.load(m, at_rest).ok());
  const auto poses = test::random_poses<D4>(rng, m, 60);
  ASSERT_TRUE(a.reset(pose_of<D4>(poses[0])));
  ASSERT_TRUE(b.reset(pose_of<D4>(poses[0])));
  int checked = 0, differing = 0;
  bool first = true;
  for (const auto& z : poses) {
    const Pose<double> x = pose_of<D4>(z);
    Vec<double, 6> wrench = Vec<double, 6>::Zero();
    for (int k = 0; k < 3; ++k) wrench(k) = rng.uniform(-20.0, 20.0);
    const SkillStep<D4> ra = a.step(x, wrench);
    const SkillStep<D4> rb = b.step(x, wrench);
    ASSERT_EQ(ra.status & step_status::lost_track, 0);
    ASSERT_EQ(ra.belief, rb.belief);
    ASSERT_EQ(ra.command.pose.position, rb.command.pose.position);
    ASSERT_EQ(ra.command.stiffness, rb.command.stiffness);
    const Vec<long double, 3> v_star = regressed_velocity(m, ra.belief, x.position);
    for (int k = 0; k < 3; ++k) {
      const double lost = first ? 0.0  // no velocity before the second step: no injection
                                : 2 * m.damping(k) * std::sqrt(relative.contact_damping_mass) *
                                      (std::sqrt(m.stiffness_max(k)) - std::sqrt(ra.command.stiffness(k)));
      const double g = touch_function(a.model().touch_scale(k), std::fabs(wrench(k)));
      const long double expected = static_cast<long double>(lost * g) * v_star(k);
      EXPECT_NEAR(double(ra.command.wrench(k) - rb.command.wrench(k)), double(expected), 1e-9) << "axis " << k;
      ++checked;
      if (std::fabs(double(expected)) > 1e-3) ++differing;
    }
    EXPECT_EQ(ra.command.wrench.tail<3>(), rb.command.wrench.tail<3>());
    first = false;
  }
  EXPECT_EQ(checked, 180);
  EXPECT_GT(differing, 60);  // the reference really acts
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
