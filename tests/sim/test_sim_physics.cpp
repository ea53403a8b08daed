// Physics checks of the simulator: kinematics/ODE consistency, the held press force of the
// impedance law (eq. 14), the F/T sensor against the contact forces, gravity sag, the button's
// click threshold and the handle's stop.
#include <gtest/gtest.h>

#include <cmath>
#include <ode/ode.h>

#include "incontact/sim/simulation.hpp"

namespace incontact::sim {
namespace {

Vec6 stiffness(double kt, double kz, double kr) {
  Vec6 k;
  k << kt, kt, kz, kr, kr, kr;
  return k;
}

const Vec6 kDamping = Vec6::Constant(0.7);

// Drives the TCP straight down onto the cap and holds the command: pose z_cmd, force fz.
void press(Simulation& sim, double z_cmd, double fz, double kz, int steps) {
  Pose<double> p = sim.tcp_pose();
  p.orientation = Eigen::Vector4d(1, 0, 0, 0);
  const double z0 = p.position.z();
  for (int i = 0; i < steps && sim.ok(); ++i) {
    if (i % 10 == 0) {
      double u = std::min(1.0, i / 2000.0);
      p.position.z() = z0 + u * (z_cmd - z0);
      Vec6 w = Vec6::Zero();
      w[2] = u * fz;
      sim.set_command(p, w, stiffness(2000, kz, 200), kDamping);
    }
    sim.step();
  }
}

TEST(SimArm, HingeAnglesAndToolPoseMatchTheModel) {
  SimulationConfig cfg;
  Simulation sim(cfg);
  ASSERT_TRUE(sim.ok()) << sim.error();
  const Vec7 q0 = start_posture(cfg.scene);
  for (int i = 0; i < kJoints; ++i) EXPECT_NEAR(sim.q()[i], q0[i], 1e-9);
  // The start TCP is the scene's start point with the tool pointing down (identity).
  const Pose<double> p = sim.tcp_pose();
  EXPECT_NEAR((p.position - cfg.scene.start_tcp()).norm(), 0.0, 1e-6);
  EXPECT_NEAR(p.orientation[0], 1.0, 1e-9);
  // Tool axis points down: the flange z axis is -z of base.
  EXPECT_NEAR(sim.kinematics().flange_R(2, 2), -1.0, 1e-9);
}

TEST(SimArm, CompositeMassMatrixEqualsInverseDynamicsColumns) {
  ArmModel model(ArmParams::lwr4(), ToolParams{});
  Vec7 q;
  q << 0.3, -0.7, 0.4, 1.2, -0.5, -0.9, 0.8;
  Kinematics k;
  model.kinematics(q, k);
  const Mat7 a = model.mass_matrix(k), b = model.mass_matrix_rnea(k);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(a.ldlt().vectorD().minCoeff(), 0.0);
}

TEST(SimPhysics, HeldPressForceEqualsFeedForwardMinusStiffnessTimesOffset) {
  SimulationConfig cfg;
  Simulation sim(cfg);
  ASSERT_TRUE(sim.ok());
  const double top = cfg.scene.button.top().z() + cfg.scene.pen.tip_radius;
  const double kz = 300.0, fz = -18.0, z_cmd = top - cfg.scene.button.stop_travel - 0.006;
  press(sim, z_cmd, fz, kz, 6000);
  ASSERT_TRUE(sim.ok()) << sim.error();
  EXPECT_NEAR(sim.scene_state().button_travel, cfg.scene.button.stop_travel, 2e-4);  // at the stop
  const double dz = sim.tcp_pose().position.z() - z_cmd;
  const double expected = fz - kz * dz;  // tool on environment, base frame
  EXPECT_LT(expected, -15.0);  // a real press, not a touch
  EXPECT_NEAR(sim.tool_wrench()[2], expected, 0.1);
  EXPECT_NEAR(-sim.contact_force_on_tool().z(), expected, 0.1);
}

// The round cap (a cylinder, collided with the pen's capsule through libccd): resting on it
// with 5 N and a damped hold, the contact force is along the cap's normal (+z on the tool) and
// equals the cap spring's, the tip sinks by force / contact stiffness, and the tool stays still.
TEST(SimScene, TheRoundCapsContactIsNormalAsDeepAsItsStiffnessAndStill) {
  SimulationConfig cfg;
  Simulation sim(cfg);
  ASSERT_TRUE(sim.ok());
  const ButtonParams& b = cfg.scene.button;
  const double top = b.top().z() + cfg.scene.pen.tip_radius;
  press(sim, top - 0.002, -5.0, 300.0, 6000);  // 5 N feed-forward, a damped hold along z
  ASSERT_TRUE(sim.ok()) << sim.error();
  double z_sum = 0, z_sq = 0, f_sum = 0, f_sq = 0;
  const int n = 500;
  for (int i = 0; i < n; ++i) {
    sim.step();
    const double z = sim.tcp_pose().position.z(), f = sim.contact_force_on_tool().z();
    z_sum += z, z_sq += z * z, f_sum += f, f_sq += f * f;
  }
  const double z_mean = z_sum / n, f_mean = f_sum / n;
  const Vec3 f = sim.contact_force_on_tool();
  EXPECT_GT(f_mean, 4.0);
  EXPECT_LT(std::hypot(f.x(), f.y()), 0.02 * f.z());  // along the normal
  const double travel = sim.scene_state().button_travel;
  EXPECT_NEAR(f_mean, b.spring_force(travel), 0.05);  // the cap's spring carries the push
  const double depth = (b.top().z() - travel) - (z_mean - cfg.scene.pen.tip_radius);
  EXPECT_NEAR(depth, f_mean / cfg.scene.contact_kp, 0.3 * f_mean / cfg.scene.contact_kp);
  EXPECT_LT(std::sqrt(std::max(0.0, z_sq / n - z_mean * z_mean)), 2e-6);  // no jitter at rest
  EXPECT_LT(std::sqrt(std::max(0.0, f_sq / n - f_mean * f_mean)), 0.05);
}

TEST(SimPhysics, SensorReadingEqualsTheSummedContactForces) {
  SimulationConfig cfg;
  Simulation sim(cfg);
  const double top = cfg.scene.button.top().z() + cfg.scene.pen.tip_radius;
  press(sim, top - 0.002, -8.0, 1500.0, 5000);
  ASSERT_TRUE(sim.ok()) << sim.error();
  ASSERT_GE(sim.contact_count(), 1);
  const Vec3 sensed_on_tool = -sim.tool_wrench().head<3>();
  const Vec3 contacts = sim.contact_force_on_tool();
  EXPECT_GT(contacts.norm(), 5.0);
  EXPECT_LT((sensed_on_tool - contacts).norm(), 1e-4);
  // Raw sensor frame: tool pointing down, so the flange z axis is -z of base; the raw load
  // includes the tool weight (a pull along +z of the sensor frame at rest is -weight in base).
  const double weight = cfg.scene.pen.mass * 9.81;
  EXPECT_NEAR(sim.ft_raw()[2] - sim.ft_compensated()[2], weight, 1e-6);
}

TEST(SimPhysics, ArmSagsWithoutGravityCompensationAndHoldsWithIt) {
  for (bool compensate : {true, false}) {
    SimulationConfig cfg;
    cfg.controller.compensate_gravity = compensate;
    Simulation sim(cfg);
    const double z0 = sim.tcp_pose().position.z();
    for (int i = 0; i < 500 && sim.ok(); ++i) sim.step();
    ASSERT_TRUE(sim.ok()) << sim.error();
    const double drop = z0 - sim.tcp_pose().position.z();
    if (compensate) {
      EXPECT_LT(std::abs(drop), 1e-6);
    } else {
      EXPECT_GT(drop, 0.03);  // free sag of ~5 cm in 0.5 s, against the null-space spring only
    }
  }
}

TEST(SimPhysics, ImpedanceHoldResistsAnExternalPushLikeASpring) {
  SimulationConfig cfg;
  Simulation sim(cfg);
  const Pose<double> p = sim.tcp_pose();
  sim.set_command(p, Vec6::Zero(), stiffness(1000, 1000, 100), kDamping);
  Vec6 push = Vec6::Zero();
  push[0] = 10.0;  // 10 N along +x at the TCP
  sim.set_hand_wrench(push);
  for (int i = 0; i < 3000 && sim.ok(); ++i) sim.step();
  ASSERT_TRUE(sim.ok()) << sim.error();
  EXPECT_NEAR(sim.tcp_pose().position.x() - p.position.x(), 0.01, 1e-5);
  EXPECT_LT(sim.qd().norm(), 1e-5);
}

TEST(SimScene, ButtonClicksAtItsThresholdForce) {
  SimulationConfig cfg;
  Simulation sim(cfg);
  const ButtonParams& b = cfg.scene.button;
  EXPECT_DOUBLE_EQ(b.spring_force(0), b.preload);
  EXPECT_DOUBLE_EQ(b.spring_force(b.click_travel), b.click_force());  // the peak
  EXPECT_DOUBLE_EQ(b.spring_force(b.snap_end_travel), b.snap_force);  // after the snap
  EXPECT_NEAR(b.click_force(), 15.0, 1e-12);
  // Ramp the feed-forward force slowly with zero z stiffness; the force at the click.
  Pose<double> p = sim.tcp_pose();
  p.position.z() = b.top().z() + cfg.scene.pen.tip_radius;
  double force_at_click = 0;
  for (int i = 0; i < 12000 && sim.ok(); ++i) {
    if (i % 10 == 0) {
      Vec6 w = Vec6::Zero();
      w[2] = -std::max(0.0, (i - 2000) * 0.0025);  // 2.5 N/s after the approach
      sim.set_command(p, w, stiffness(2000, i < 2000 ? 2000 : 0, 200), kDamping);
    }
    const double fz = sim.tool_wrench()[2];
    sim.step();
    if (sim.scene_state().click_count > 0) {
      force_at_click = -fz;
      break;
    }
  }
  ASSERT_TRUE(sim.ok()) << sim.error();
  ASSERT_EQ(sim.scene_state().click_count, 1);
  EXPECT_NEAR(force_at_click, b.click_force(), 0.3);
}

TEST(SimScene, LeverTurnsToItsStopAndReturns) {
  SimulationConfig cfg;
  cfg.scene = SceneConfig::handle_scene();
  Simulation sim(cfg);
  ASSERT_TRUE(sim.ok()) << sim.error();
  Pose<double> p = sim.tcp_pose();
  const HandleParams& h = cfg.scene.handle;
  // Push down at the grip with 30 N (low stiffness) beyond what the stop needs.
  for (int i = 0; i < 4000 && sim.ok(); ++i) {
    if (i % 10 == 0) {
      Vec6 w = Vec6::Zero();
      w[2] = i < 3000 ? -30.0 : 0.0;
      Pose<double> c = p;
      c.position.z() = i < 3000 ? p.position.z() - 0.02 : p.position.z();
      sim.set_command(c, w, stiffness(2000, i < 3000 ? 0 : 2000, 20), kDamping);
    }
    sim.step();
    if (i == 2999) {
      EXPECT_TRUE(sim.scene_state().at_stop);
      EXPECT_NEAR(sim.scene_state().lever_angle, h.stop_angle, h.at_stop_tolerance);
    }
  }
  ASSERT_TRUE(sim.ok()) << sim.error();
  EXPECT_TRUE(sim.scene_state().reached_stop);
  EXPECT_LT(sim.scene_state().lever_angle, 0.01);
}

}  // namespace
}  // namespace incontact::sim

namespace incontact::sim {
namespace {

// The hand's pose for the handle scene: the pad `height` above the lever's top, `dx` beside
// the grip along the lever's width (the hook's slide direction), the hand turned with the lever
// by `angle` about the hinge.
Pose<double> hand_at_lever(const SceneConfig& scene, double dx, double height, double angle) {
  const HandleParams& h = scene.handle;
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(angle, -Vec3::UnitX()));
  const Vec3 local(dx, h.grip, 0.5 * h.thickness + scene.hand.tip_radius + height);
  Pose<double> p;
  p.position = h.hinge() + turn * local;
  p.orientation = Eigen::Vector4d(turn.w(), turn.x(), turn.y(), turn.z());
  return p;
}

struct HandWaypoint {
  double dx, height, angle;
};

// Moves the hand (impedance control) through the waypoints, 1 s per leg and 0.5 s to settle at
// each; returns the largest lever angle seen.
double move_hand(Simulation& sim, const std::vector<HandWaypoint>& path) {
  double peak = 0;
  for (std::size_t leg = 1; leg < path.size(); ++leg) {
    for (int i = 0; i < 1500 && sim.ok(); ++i) {
      if (i % 10 == 0) {
        const double u = std::min(1.0, i / 1000.0);
        const HandWaypoint& a = path[leg - 1];
        const HandWaypoint& b = path[leg];
        sim.set_command(hand_at_lever(sim.config().scene, a.dx + u * (b.dx - a.dx),
                                      a.height + u * (b.height - a.height), a.angle + u * (b.angle - a.angle)),
                        Vec6::Zero(), stiffness(2000, 2000, 200), kDamping);
      }
      sim.step();
      peak = std::max(peak, sim.scene_state().lever_angle);
    }
  }
  return peak;
}

// The hook is physical: with the lever's return spring off (it stays wherever it is left), the
// lever follows the hand down AND back up only while the jaw is around it; a hand that slides
// out first, or never slides in, leaves it where it is.
TEST(SimScene, TheHookDrivesTheLeverOnlyWhenEngaged) {
  SimulationConfig cfg;
  cfg.scene = SceneConfig::handle_scene();
  cfg.scene.handle.preload = 0;
  cfg.scene.handle.stiffness = 0;
  const double open = 0.5 * (cfg.scene.hook.jaw - cfg.scene.handle.thickness);  // centred jaw
  const double beside = -0.03, turned = 20.0 * 3.14159265358979323846 / 180;
  const std::vector<HandWaypoint> hook_and_turn = {
      {0, 0.05, 0}, {beside, 0.05, 0}, {beside, open, 0}, {0, open, 0}, {0, open, turned}};
  {  // Hooked: down with the pad, back up with the finger (nothing else lifts the lever).
    Simulation sim(cfg);
    ASSERT_TRUE(sim.ok()) << sim.error();
    move_hand(sim, hook_and_turn);
    ASSERT_TRUE(sim.ok()) << sim.error();
    // Within the jaw's play (2 mm either side at the grip, as an angle), hand tracking on top.
    const double play = open / cfg.scene.handle.grip;
    EXPECT_NEAR(sim.scene_state().lever_angle, turned, 1.25 * play);
    move_hand(sim, {{0, open, turned}, {0, open, 0}});
    ASSERT_TRUE(sim.ok()) << sim.error();
    EXPECT_LT(sim.scene_state().lever_angle, 1.25 * play);
  }
  {  // Turned, then released (slid out) before the hand goes back up: the lever stays.
    Simulation sim(cfg);
    move_hand(sim, hook_and_turn);
    const double left_at = sim.scene_state().lever_angle;
    EXPECT_GT(left_at, 0.8 * turned);
    move_hand(sim, {{0, open, turned}, {beside, open, turned}, {beside, open, 0}});
    ASSERT_TRUE(sim.ok()) << sim.error();
    EXPECT_NEAR(sim.scene_state().lever_angle, left_at, 1e-3);
    EXPECT_EQ(sim.contact_count(), 0);
  }
  {  // Never slid in: the same turn beside the lever does not move it at all.
    Simulation sim(cfg);
    const double peak = move_hand(sim, {{0, 0.05, 0}, {beside, 0.05, 0}, {beside, open, 0}, {beside, open, turned},
                                        {beside, open, 0}});
    ASSERT_TRUE(sim.ok()) << sim.error();
    EXPECT_EQ(peak, 0.0);
  }
}

}  // namespace
}  // namespace incontact::sim
