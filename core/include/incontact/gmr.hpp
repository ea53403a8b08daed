// Gaussian mixture regression of the commanded velocity, quaternion rate and force from the
// pose (eq. 9-11), with the gains precomputed in PreparedModel.
#pragma once

#include <cmath>
#include <cstdint>

#include "incontact/prepared_model.hpp"
#include "incontact/quaternion.hpp"

namespace incontact {

// eq. 11 adds two separate conditionings (default); joint conditioning on [x; q] is the
// textbook form (docs/method.md, an option).
enum class Conditioning : std::uint8_t { separate, joint };

template <class Spec>
struct GmrOutput {
  Vec<typename Spec::Scalar, 3> velocity;                   // xdot*   (eq. 9)
  Vec<typename Spec::Scalar, 4> orientation_rate;           // qdot*   (eq. 10)
  Vec<typename Spec::Scalar, Spec::ForceDim> force;         // f*      (eq. 11)
};

// force_gain scales eq. 11's conditioning terms (1: as printed; 0: the belief-weighted state
// means; an extension, docs/method.md "Real demonstrations").
// offset_radius > 0 bounds each state's conditioning offset [x - mu_x; q - mu_q] to that many
// standard deviations of its pose marginal (Mahalanobis distance, the same as eq. 7's), keeping
// its direction: a linear regression fitted to millimetres of data is not extrapolated
// centimetres beyond it (an extension, docs/method.md). 0: eq. 9-11 as printed. The distances
// are the pose likelihood's (PoseLikelihood::mahalanobis_squared, the same step's).
template <class Spec>
GmrOutput<Spec> regress(const PreparedModel<Spec>& p, const Vec<typename Spec::Scalar, Spec::N>& h,
                        const Vec<typename Spec::Scalar, kPoseDim>& pose, Conditioning conditioning,
                        typename Spec::Scalar offset_radius,
                        const Vec<typename Spec::Scalar, Spec::N>& mahalanobis_squared,
                        const Mat<typename Spec::Scalar, Spec::ForceDim, Spec::N>* pushed = nullptr,
                        typename Spec::Scalar force_gain = typename Spec::Scalar(1)) {
  using Scalar = typename Spec::Scalar;
  // Sums kept local (not in `out`, which the compiler must assume may alias the model): the
  // same operations in the same order.
  Vec<Scalar, 3> velocity = Vec<Scalar, 3>::Zero();
  Vec<Scalar, 4> orientation_rate = Vec<Scalar, 4>::Zero();
  Vec<Scalar, Spec::ForceDim> force = Vec<Scalar, Spec::ForceDim>::Zero();
  const bool unit_gain = force_gain == Scalar(1);  // x * 1 = x: the same bits without the products
  for (int i = 0; i < Spec::N; ++i) {
    if (h(i) == Scalar(0)) continue;  // adds nothing (a state the belief is not in)
    Vec<Scalar, kPoseDim> dz = pose - p.pose_mean.col(i);
    if (offset_radius > Scalar(0)) {
      const Scalar d2 = mahalanobis_squared(i);
      if (d2 > offset_radius * offset_radius) dz *= offset_radius / std::sqrt(d2);
    }
    if (pushed != nullptr) {  // where a state pushes, the position along the push is not an input
      for (int a = 0; a < 3 && a < Spec::ForceDim; ++a) dz(a) *= Scalar(1) - (*pushed)(a, i);
    }
    const Vec<Scalar, 3> dx = dz.template head<3>();
    const Vec<Scalar, 4> dq = dz.template tail<4>();
    if (conditioning == Conditioning::separate) {
      velocity += h(i) * (p.velocity_mean.col(i) + p.gain_velocity_position[i] * dx);                  // (9)
      orientation_rate += h(i) * (p.orientation_rate_mean.col(i) + p.gain_rate_orientation[i] * dq);  // (10)
      if (unit_gain) {
        force += h(i) * (p.force_mean.col(i) + p.gain_force_orientation[i] * dq + p.gain_force_position[i] * dx);  // (11)
      } else {
        force += h(i) * (p.force_mean.col(i) + force_gain * (p.gain_force_orientation[i] * dq) +
                         force_gain * (p.gain_force_position[i] * dx));
      }
    } else {
      velocity += h(i) * (p.velocity_mean.col(i) + p.joint_gain_velocity[i] * dz);
      orientation_rate += h(i) * (p.orientation_rate_mean.col(i) + p.joint_gain_rate[i] * dz);
      if (unit_gain) {
        force += h(i) * (p.force_mean.col(i) + p.joint_gain_force[i] * dz);
      } else {
        force += h(i) * (p.force_mean.col(i) + force_gain * (p.joint_gain_force[i] * dz));
      }
    }
  }
  GmrOutput<Spec> out;
  out.velocity = velocity;
  out.orientation_rate = orientation_rate;
  out.force = force;
  return out;
}

// Eq. 9-11 as printed (no bound on the offsets).
template <class Spec>
GmrOutput<Spec> regress(const PreparedModel<Spec>& p, const Vec<typename Spec::Scalar, Spec::N>& h,
                        const Vec<typename Spec::Scalar, kPoseDim>& pose, Conditioning conditioning) {
  using Scalar = typename Spec::Scalar;
  return regress(p, h, pose, conditioning, Scalar(0), Vec<Scalar, Spec::N>::Zero().eval());
}

// E[q | x] under the belief: sum_i h_i (mu_q,i + S_qx,i S_xx,i^-1 (x - mu_x,i)), normalised,
// from each state's pose marginal (its factor L: S_qx S_xx^-1 = L_qx L_xx^-1), given the
// whitened offsets w_i = L_xx,i^-1 (x - mu_x,i) (PoseLikelihood::whitened_position). w_i is
// bounded to offset_radius (> 0) as regress() bounds its own offsets. Returns false, `out`
// untouched, when the mixture has no direction (states too weak or opposed).
template <class Spec>
bool conditional_orientation_whitened(const PreparedModel<Spec>& p, const Vec<typename Spec::Scalar, Spec::N>& h,
                                      const Mat<typename Spec::Scalar, 3, Spec::N>& whitened_position,
                                      typename Spec::Scalar offset_radius, Quat<typename Spec::Scalar>& out) {
  using Scalar = typename Spec::Scalar;
  constexpr Scalar kNegligible = Scalar(1e-9);
  Quat<Scalar> sum = Quat<Scalar>::Zero();
  for (int i = 0; i < Spec::N; ++i) {
    if (!(h(i) > kNegligible)) continue;
    Vec<Scalar, 3> w = whitened_position.col(i);
    const Scalar n2 = w.squaredNorm();
    if (offset_radius > Scalar(0) && n2 > offset_radius * offset_radius) w *= offset_radius / std::sqrt(n2);
    sum += h(i) * (p.pose_mean.col(i).template tail<4>() + p.pose_cholesky[i].template block<4, 3>(3, 0) * w);
  }
  const Scalar norm = sum.norm();
  if (!(norm > Scalar(1e-6))) return false;
  out = sum / norm;
  return true;
}

}  // namespace incontact
