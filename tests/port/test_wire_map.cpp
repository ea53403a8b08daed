// The base <-> wire mapping: frames, wrench order Fx Fy Fz Tz Ty Tx, TCP-frame gains.
#include <gtest/gtest.h>

#include <cmath>

#include "incontact/port/wire_map.hpp"

namespace incontact::port {
namespace {

using V6 = Vec6<double>;

Mat3<double> rot_z(double a) {
  Mat3<double> r;
  r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}

// Tool pointing down: TCP z = -base z, TCP x = base x.
Mat3<double> tool_down() {
  Mat3<double> r;
  r << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  return r;
}

TEST(WireMap, WrenchTorquesAreReversedOnTheWire) {
  const V6 w = (V6() << 1, 2, 3, 4, 5, 6).finished();
  const fri::CartArray wire = add_tcp_ft_from_wrench<double>(w, Mat3<double>::Identity());
  const fri::CartArray expected = {1, 2, 3, 6, 5, 4};
  EXPECT_EQ(wire, expected);
  EXPECT_EQ(wrench_from_add_tcp_ft<double>(wire, Mat3<double>::Identity()), w);
}

TEST(WireMap, AddTcpFtIsExpressedInTheToolFrame) {
  // Pressing down (base -z) with 5 N, tool pointing down: +5 N along the tool's z.
  const V6 w = (V6() << 0, 0, -5, 0, 0, 0).finished();
  const fri::CartArray wire = add_tcp_ft_from_wrench<double>(w, tool_down());
  EXPECT_FLOAT_EQ(wire[2], 5.0f);
  EXPECT_FLOAT_EQ(wire[0], 0.0f);
  const V6 back = wrench_from_add_tcp_ft<double>(wire, tool_down());
  EXPECT_NEAR((back - w).norm(), 0.0, 1e-12);
}

TEST(WireMap, EstimatedExternalWrenchIsNegatedIntoToolOnEnvironment) {
  // The button pushes the tool up (+z base) with 3 N: the tool exerts -3 N z on the button.
  const Mat3<double> r = rot_z(0.3) * tool_down();
  const V6 tool_on_env = (V6() << 0.5, -1, -3, 0.1, 0.2, -0.3).finished();
  const fri::CartArray wire = est_ext_tcp_ft_from_wrench<double>(tool_on_env, r);
  const Vec3<double> env_on_tcp_in_tcp(wire[0], wire[1], wire[2]);
  EXPECT_NEAR((r * env_on_tcp_in_tcp - (-tool_on_env.head<3>())).norm(), 0.0, 1e-6);
  EXPECT_NEAR((wrench_from_est_ext_tcp_ft<double>(wire, r) - tool_on_env).norm(), 0.0, 1e-6);
}

TEST(WireMap, PoseFrameRoundTrip) {
  Pose<double> p;
  p.position << 0.4, -0.2, 0.65;
  Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()));
  p.orientation << q.w(), q.x(), q.y(), q.z();
  const fri::FrameArray f = frame_from_pose(p);
  EXPECT_FLOAT_EQ(f[3], 0.4f);
  EXPECT_FLOAT_EQ(f[7], -0.2f);
  EXPECT_FLOAT_EQ(f[11], 0.65f);
  const Mat3<double> r = q.toRotationMatrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(f[static_cast<std::size_t>(4 * i + j)], r(i, j), 1e-7);
  const Pose<double> back = pose_from_frame<double>(f);
  EXPECT_NEAR((back.position - p.position).norm(), 0.0, 1e-7);
  EXPECT_NEAR((back.orientation - p.orientation).norm(), 0.0, 1e-6);
}

TEST(WireMap, PoseFromFrameKeepsWNonNegative) {
  const fri::FrameArray half_turn = {-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0};  // pi about z
  const Pose<double> p = pose_from_frame<double>(half_turn);
  EXPECT_GE(p.orientation(0), 0.0);
  EXPECT_NEAR(std::abs(p.orientation(3)), 1.0, 1e-7);
}

TEST(WireMap, GainsAreMappedToTheToolFrameAndReordered) {
  const V6 k = (V6() << 100, 200, 300, 10, 20, 30).finished();
  const fri::CartArray same = tcp_gains_from_base<double>(k, Mat3<double>::Identity());
  const fri::CartArray expected = {100, 200, 300, 30, 20, 10};
  EXPECT_EQ(same, expected);
  // Rotated by 90 degrees about z: tool x = base y, tool y = -base x.
  const fri::CartArray turned = tcp_gains_from_base<double>(k, rot_z(M_PI / 2));
  EXPECT_NEAR(turned[0], 200, 1e-9);
  EXPECT_NEAR(turned[1], 100, 1e-9);
  EXPECT_NEAR(turned[2], 300, 1e-9);
  EXPECT_NEAR(turned[3], 30, 1e-9);  // RZ
  EXPECT_NEAR(turned[4], 10, 1e-9);  // RY = base rx
  EXPECT_NEAR(turned[5], 20, 1e-9);  // RX = base ry
}

TEST(WireMap, KrcRebuildsTheBaseFrameStiffness) {
  const V6 k = (V6() << 100, 200, 300, 10, 20, 30).finished();
  Mat3<double> kt, kr;
  base_gain_matrices<double>(tcp_gains_from_base<double>(k, tool_down()), tool_down(), kt, kr);
  EXPECT_NEAR((kt - k.head<3>().asDiagonal().toDenseMatrix()).norm(), 0.0, 1e-9);
  EXPECT_NEAR((kr - k.tail<3>().asDiagonal().toDenseMatrix()).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace incontact::port
