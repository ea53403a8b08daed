// log Q_i(x, q), the pose marginal of each state (eq. 7), in the log domain so that a pose
// far from every state never underflows (docs/method.md, eq. 6-8 pinned).
#pragma once

#include "incontact/linalg.hpp"
#include "incontact/prepared_model.hpp"

namespace incontact {

template <class Spec>
struct PoseLikelihood {
  Vec<typename Spec::Scalar, Spec::N> log_q;       // log Q_i
  Vec<typename Spec::Scalar, Spec::N> mahalanobis_squared;  // of the pose to each state
  typename Spec::Scalar min_mahalanobis_squared;   // over the states
  // The position's share, the same for any orientation: L_xx^-1 (x - mu_x) per state (the
  // first rows of the whitening).
  Mat<typename Spec::Scalar, 3, Spec::N> whitened_position;
};

// The pose z = [x; q], q already on the model's hemisphere.
template <class Spec>
PoseLikelihood<Spec> pose_likelihood(const PreparedModel<Spec>& p, const Vec<typename Spec::Scalar, kPoseDim>& pose) {
  using Scalar = typename Spec::Scalar;
  PoseLikelihood<Spec> out;
  out.min_mahalanobis_squared = std::numeric_limits<Scalar>::infinity();
  for (int i = 0; i < Spec::N; ++i) {
    Scalar y[kPoseDim];
    const Scalar x2 = whiten_rows_inverse_diagonal<Scalar, kPoseDim, 0, 3>(p.pose_cholesky[i], pose, p.pose_mean.col(i),
                                                                          y, Scalar(0));
    const Scalar m2 =
        whiten_rows_inverse_diagonal<Scalar, kPoseDim, 3, kPoseDim>(p.pose_cholesky[i], pose, p.pose_mean.col(i), y, x2);
    for (int r = 0; r < 3; ++r) out.whitened_position(r, i) = y[r];
    out.mahalanobis_squared(i) = m2;
    out.log_q(i) = p.pose_log_normaliser(i) - Scalar(0.5) * m2;
    if (m2 < out.min_mahalanobis_squared) out.min_mahalanobis_squared = m2;
  }
  return out;
}

// The squared Mahalanobis distances of [x; q] to each state, x the one `at` was computed for:
// only the orientation's rows are whitened anew (the same bits as pose_likelihood of it).
template <class Spec>
Vec<typename Spec::Scalar, Spec::N> mahalanobis_squared_at_orientation(const PreparedModel<Spec>& p,
                                                                      const PoseLikelihood<Spec>& at,
                                                                      const Vec<typename Spec::Scalar, kPoseDim>& pose) {
  using Scalar = typename Spec::Scalar;
  Vec<Scalar, Spec::N> out;
  for (int i = 0; i < Spec::N; ++i) {
    Scalar y[kPoseDim];
    Scalar x2 = Scalar(0);  // summed as the whitening sums it
    for (int r = 0; r < 3; ++r) {
      y[r] = at.whitened_position(r, i);
      x2 += y[r] * y[r];
    }
    out(i) = whiten_rows_inverse_diagonal<Scalar, kPoseDim, 3, kPoseDim>(p.pose_cholesky[i], pose, p.pose_mean.col(i), y, x2);
  }
  return out;
}

// log Q_i with measured contact g (per force axis, touch_function of the measured force) as
// evidence (docs/method.md, "Measured contact", an extension): the touch a state expects (tau)
// is seen with error rate epsilon, and along the axes the state pushes, the position is the
// push's doing: its whitened residual counts with weight 1 - tau g (the pushed axes are
// ordered last in touch_pose_cholesky, so their residual is conditional on the others).
template <class Spec>
Vec<typename Spec::Scalar, Spec::N> touch_log_likelihood(const PreparedModel<Spec>& p,
                                                         const Vec<typename Spec::Scalar, kPoseDim>& pose,
                                                         const Vec<typename Spec::Scalar, Spec::ForceDim>& g,
                                                         typename Spec::Scalar epsilon) {
  using Scalar = typename Spec::Scalar;
  Vec<Scalar, Spec::N> log_q;
  for (int i = 0; i < Spec::N; ++i) {
    const std::uint8_t mask = p.touch_push_mask[i];
    int order[kPoseDim];
    touch_pose_order(mask, order);
    const auto& l = p.touch_pose_cholesky[i];  // packed, inverse diagonal
    Scalar y[kPoseDim];
    Scalar m2 = Scalar(0);
    for (int r = 0; r < kPoseDim; ++r) {
      const int k = order[r];
      Scalar v = pose(k) - p.pose_mean(k, i);
      for (int c = 0; c < r; ++c) v -= l(packed_index(r, c)) * y[c];
      y[r] = v * l(packed_index(r, r));
      const Scalar w = ((mask >> k) & 1u) ? Scalar(1) - p.touch_expectation(k, i) * g(k) : Scalar(1);
      m2 += w * y[r] * y[r];
    }
    Scalar touch = Scalar(0);
    for (int a = 0; a < Spec::ForceDim; ++a) {
      const Scalar tau = p.touch_expectation(a, i);
      touch += std::log(epsilon + (Scalar(1) - Scalar(2) * epsilon) * (g(a) * tau + (Scalar(1) - g(a)) * (Scalar(1) - tau)));
    }
    log_q(i) = p.pose_log_normaliser(i) - Scalar(0.5) * m2 + touch;
  }
  return log_q;
}

}  // namespace incontact
