// Unit quaternions as Vec4 (w, x, y, z), the convention of docs/method.md, and the commanded pose
// integration of eq. 12-13.
#pragma once

#include <cmath>

#include "incontact/types.hpp"

namespace incontact {

inline constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180;

template <typename Scalar>
using Quat = Vec<Scalar, 4>;

// Hamilton product a (x) b.
template <typename Scalar>
Quat<Scalar> quat_multiply(const Quat<Scalar>& a, const Quat<Scalar>& b) {
  return Quat<Scalar>(a(0) * b(0) - a(1) * b(1) - a(2) * b(2) - a(3) * b(3),
                      a(0) * b(1) + a(1) * b(0) + a(2) * b(3) - a(3) * b(2),
                      a(0) * b(2) - a(1) * b(3) + a(2) * b(0) + a(3) * b(1),
                      a(0) * b(3) + a(1) * b(2) - a(2) * b(1) + a(3) * b(0));
}

template <typename Scalar>
Quat<Scalar> quat_conjugate(const Quat<Scalar>& q) {
  return Quat<Scalar>(q(0), -q(1), -q(2), -q(3));
}

// exp of the pure quaternion (0, v): (cos|v|, sin|v| v/|v|).
template <typename Scalar>
Quat<Scalar> quat_exp_pure(const Vec<Scalar, 3>& v) {
  const Scalar angle = v.norm();
  if (angle < Scalar(1e-12)) {
    // Taylor: sin(a)/a ~ 1 - a^2/6, exact to rounding here.
    return Quat<Scalar>(Scalar(1), v(0), v(1), v(2));
  }
  const Scalar s = std::sin(angle) / angle;
  return Quat<Scalar>(std::cos(angle), s * v(0), s * v(1), s * v(2));
}

// Flips q onto the hemisphere of ref (docs/method.md, Data: dot(q, ref) >= 0).
template <typename Scalar>
Quat<Scalar> on_hemisphere(const Quat<Scalar>& q, const Quat<Scalar>& ref) {
  return q.dot(ref) < Scalar(0) ? Quat<Scalar>(-q) : q;
}

// Angular velocity (base frame) from a quaternion derivative at q: omega = 2 vec(qdot (x) conj(q))
// (docs/method.md, eq. 13 pinned). The scalar part (the radial component of qdot) is dropped.
template <typename Scalar>
Vec<Scalar, 3> angular_velocity(const Quat<Scalar>& qdot, const Quat<Scalar>& q) {
  const Quat<Scalar> w = quat_multiply(qdot, quat_conjugate(q));
  return Scalar(2) * w.template tail<3>();
}

// One step of eq. 13: q*_{t+1} = exp(tau omega / 2) (x) q*_t, renormalised and kept on the
// hemisphere of ref (docs/method.md).
template <typename Scalar>
Quat<Scalar> integrate_orientation(const Quat<Scalar>& q_cmd, const Vec<Scalar, 3>& omega, Scalar tau,
                                   const Quat<Scalar>& ref) {
  Quat<Scalar> next = quat_multiply(quat_exp_pure<Scalar>(Scalar(0.5) * tau * omega), q_cmd);
  next /= next.norm();
  return on_hemisphere(next, ref);
}

}  // namespace incontact
