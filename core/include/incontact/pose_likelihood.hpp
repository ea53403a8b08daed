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
};

// The pose z = [x; q], q already on the model's hemisphere.
template <class Spec>
PoseLikelihood<Spec> pose_likelihood(const PreparedModel<Spec>& p, const Vec<typename Spec::Scalar, kPoseDim>& pose) {
  using Scalar = typename Spec::Scalar;
  PoseLikelihood<Spec> out;
  out.min_mahalanobis_squared = std::numeric_limits<Scalar>::infinity();
  for (int i = 0; i < Spec::N; ++i) {
    const Scalar m2 = mahalanobis_squared_inverse_diagonal<Scalar, kPoseDim>(p.pose_cholesky[i], pose, p.pose_mean.col(i));
    out.mahalanobis_squared(i) = m2;
    out.log_q(i) = p.pose_log_normaliser(i) - Scalar(0.5) * m2;
    if (m2 < out.min_mahalanobis_squared) out.min_mahalanobis_squared = m2;
  }
  return out;
}

}  // namespace incontact
