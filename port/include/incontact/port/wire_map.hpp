// The one place where the project's base-frame quantities meet FRI's wire conventions.
//
// Project (everywhere else): robot BASE frame, positions m, quaternions w first, wrench
// [fx fy fz tx ty tz] = what the tool exerts on the environment, stiffness/damping
// [x y z rx ry rz] (docs/method.md, eq. 14).
// Wire (docs/fri-wire.md): frames are 3x4 row-major, translation at 3, 7, 11;
// wrench Fx Fy Fz Tz Ty Tx and stiffness/damping X Y Z RZ RY RX, all in the TCP frame, whose
// orientation R (base <- TCP) is the measured frame's rotation (msrCartPos).
// Sign of the two wire wrenches (the project's documented choice, docs/fri-port.md):
//   addTcpFT    = what the robot adds at the TCP, i.e. pushes on the environment with;
//   estExtTcpFT = the external wrench acting ON the TCP (environment on the robot).
// A diagonal base-frame stiffness K is sent as the diagonal of R^T K R (exact when the tool
// axes are aligned with the base axes up to sign and permutation); the KRC side rebuilds the
// full base-frame matrix R diag(k_tcp) R^T.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "incontact/impedance_command.hpp"
#include "incontact/port/fri_types.hpp"
#include "incontact/types.hpp"

namespace incontact::port {

template <typename Scalar>
using Vec3 = Vec<Scalar, 3>;
template <typename Scalar>
using Vec6 = Vec<Scalar, 6>;
template <typename Scalar>
using Mat3 = Mat<Scalar, 3, 3>;

template <typename Scalar>
Mat3<Scalar> rotation_of(const fri::FrameArray& frame) {
  Mat3<Scalar> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = static_cast<Scalar>(frame[static_cast<std::size_t>(4 * i + j)]);
  return r;
}

template <typename Scalar>
Vec3<Scalar> translation_of(const fri::FrameArray& frame) {
  return Vec3<Scalar>(static_cast<Scalar>(frame[3]), static_cast<Scalar>(frame[7]), static_cast<Scalar>(frame[11]));
}

// Frame -> pose, quaternion w first with w >= 0 (the skill applies its own hemisphere).
template <typename Scalar>
Pose<Scalar> pose_from_frame(const fri::FrameArray& frame) {
  Pose<Scalar> pose;
  pose.position = translation_of<Scalar>(frame);
  Eigen::Quaternion<Scalar> q(rotation_of<Scalar>(frame));
  q.normalize();
  if (q.w() < Scalar(0)) q.coeffs() = -q.coeffs();
  pose.orientation = Vec<Scalar, 4>(q.w(), q.x(), q.y(), q.z());
  return pose;
}

template <typename Scalar>
Mat3<Scalar> rotation_of(const Pose<Scalar>& pose) {
  const Vec<Scalar, 4>& o = pose.orientation;
  Eigen::Quaternion<Scalar> q(o(0), o(1), o(2), o(3));
  q.normalize();
  return q.toRotationMatrix();
}

template <typename Scalar>
fri::FrameArray frame_of(const Mat3<Scalar>& r, const Vec3<Scalar>& t) {
  fri::FrameArray frame{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) frame[static_cast<std::size_t>(4 * i + j)] = static_cast<float>(r(i, j));
    frame[static_cast<std::size_t>(4 * i + 3)] = static_cast<float>(t(i));
  }
  return frame;
}

template <typename Scalar>
fri::FrameArray frame_from_pose(const Pose<Scalar>& pose) {
  return frame_of<Scalar>(rotation_of(pose), pose.position);
}

// Frames as rigid transforms, in double and rounded to float once. compose_frames(a, b) = a b:
// b expressed in a's frame (KRL's geometric operator a:b). It is a itself when b is the
// identity frame.
inline fri::FrameArray compose_frames(const fri::FrameArray& a, const fri::FrameArray& b) {
  const Mat3<double> ra = rotation_of<double>(a);
  return frame_of<double>(ra * rotation_of<double>(b), ra * translation_of<double>(b) + translation_of<double>(a));
}

// a^-1 b: b seen from a, so that compose_frames(a, relative_frame(a, b)) is b.
inline fri::FrameArray relative_frame(const fri::FrameArray& a, const fri::FrameArray& b) {
  const Mat3<double> ra_t = rotation_of<double>(a).transpose();
  return frame_of<double>(ra_t * rotation_of<double>(b),
                          ra_t * (translation_of<double>(b) - translation_of<double>(a)));
}

// The KRC's setpoint as it applies it: the KRL setpoint cmdCartPos ("before FRI") composed
// with what FRI added, cmdCartPosFriOffset (docs/fri-port.md, "The FRI offset").
inline fri::FrameArray applied_setpoint(const fri::RobotData& d) {
  return compose_frames(d.cmd_cart_pos, d.cmd_cart_pos_fri_offset);
}

inline constexpr fri::FrameArray kIdentityFrame = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};

// [a b c | rx ry rz] (project order) <-> wire order [a b c | rz ry rx]: the only reorder.
template <typename Scalar>
fri::CartArray to_wire_order(const Vec6<Scalar>& v) {
  return {static_cast<float>(v(0)), static_cast<float>(v(1)), static_cast<float>(v(2)),
          static_cast<float>(v(5)), static_cast<float>(v(4)), static_cast<float>(v(3))};
}

template <typename Scalar>
Vec6<Scalar> from_wire_order(const fri::CartArray& w) {
  Vec6<Scalar> v;
  v << static_cast<Scalar>(w[0]), static_cast<Scalar>(w[1]), static_cast<Scalar>(w[2]),
      static_cast<Scalar>(w[5]), static_cast<Scalar>(w[4]), static_cast<Scalar>(w[3]);
  return v;
}

// Rotates both halves of a 6-vector by m.
template <typename Scalar>
Vec6<Scalar> rotate_halves(const Mat3<Scalar>& m, const Vec6<Scalar>& v) {
  Vec6<Scalar> out;
  out.template head<3>() = m * v.template head<3>();
  out.template tail<3>() = m * v.template tail<3>();
  return out;
}

// Remote side: commanded base-frame wrench (tool on environment) -> addTcpFT.
template <typename Scalar>
fri::CartArray add_tcp_ft_from_wrench(const Vec6<Scalar>& wrench_base, const Mat3<Scalar>& r_base_tcp) {
  return to_wire_order<Scalar>(rotate_halves<Scalar>(r_base_tcp.transpose(), wrench_base));
}

// KRC side: addTcpFT -> base-frame wrench the robot applies (tool on environment).
template <typename Scalar>
Vec6<Scalar> wrench_from_add_tcp_ft(const fri::CartArray& wire, const Mat3<Scalar>& r_base_tcp) {
  return rotate_halves<Scalar>(r_base_tcp, from_wire_order<Scalar>(wire));
}

// Remote side: estExtTcpFT (environment on the TCP, TCP frame) -> tool on environment, base.
template <typename Scalar>
Vec6<Scalar> wrench_from_est_ext_tcp_ft(const fri::CartArray& wire, const Mat3<Scalar>& r_base_tcp) {
  return -rotate_halves<Scalar>(r_base_tcp, from_wire_order<Scalar>(wire));
}

// KRC side: base-frame wrench of the tool on the environment -> estExtTcpFT.
template <typename Scalar>
fri::CartArray est_ext_tcp_ft_from_wrench(const Vec6<Scalar>& wrench_base, const Mat3<Scalar>& r_base_tcp) {
  return to_wire_order<Scalar>(Vec6<Scalar>(-rotate_halves<Scalar>(r_base_tcp.transpose(), wrench_base)));
}

// Remote side: base-frame diagonal gains (stiffness or damping ratio) -> TCP-frame diagonal,
// k_tcp_j = sum_i R_ij^2 k_i (the diagonal of R^T diag(k) R), per translational/rotational half.
template <typename Scalar>
fri::CartArray tcp_gains_from_base(const Vec6<Scalar>& gains_base, const Mat3<Scalar>& r_base_tcp) {
  const Mat3<Scalar> weights = r_base_tcp.cwiseProduct(r_base_tcp).transpose();
  return to_wire_order<Scalar>(rotate_halves<Scalar>(weights, gains_base));
}

// KRC side: TCP-frame diagonal gains -> base-frame matrices R diag(k) R^T (translation, rotation).
template <typename Scalar>
void base_gain_matrices(const fri::CartArray& wire, const Mat3<Scalar>& r_base_tcp, Mat3<Scalar>& translational,
                        Mat3<Scalar>& rotational) {
  const Vec6<Scalar> k = from_wire_order<Scalar>(wire);
  translational = r_base_tcp * k.template head<3>().asDiagonal() * r_base_tcp.transpose();
  rotational = r_base_tcp * k.template tail<3>().asDiagonal() * r_base_tcp.transpose();
}

// A command as it crossed the wire (a reply's cmd), back in the project's conventions: the
// inverse of the session's encoding, for the KRC side and for traces. The KRC's gains are
// diagonal in the TCP frame; as per-base-axis gains they are the diagonal of R diag(k) R^T
// (exact when the TCP frame is the base's, the button's tool-down pose). r_base_tcp: the
// measured TCP orientation.
template <typename Scalar>
ImpedanceCommand<Scalar> command_from_wire(const fri::CommandData& c, const Mat3<Scalar>& r_base_tcp) {
  ImpedanceCommand<Scalar> out;
  out.pose = pose_from_frame<Scalar>(c.cart_pos);
  out.wrench = wrench_from_add_tcp_ft<Scalar>(c.add_tcp_ft, r_base_tcp);
  Mat3<Scalar> kt, kr, dt, dr;
  base_gain_matrices<Scalar>(c.cart_stiffness, r_base_tcp, kt, kr);
  base_gain_matrices<Scalar>(c.cart_damping, r_base_tcp, dt, dr);
  out.stiffness << kt.diagonal(), kr.diagonal();
  out.damping << dt.diagonal(), dr.diagonal();
  return out;
}

}  // namespace incontact::port
