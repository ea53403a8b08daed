// Validation of a Model and the constants the control step needs, computed once
// (eq. 2, 7, 9-11, 19-20): nothing here is recomputed per cycle.
#pragma once

#include <array>
#include <cstdint>
#include <cmath>

#include "incontact/linalg.hpp"
#include "incontact/model.hpp"
#include "incontact/quaternion.hpp"

namespace incontact {

// Index of the pose marginal [x; q] inside z (eq. 7).
template <int ForceDim>
constexpr int pose_index(int k) {
  return k < 3 ? ObservationLayout<ForceDim>::position + k
               : ObservationLayout<ForceDim>::orientation + (k - 3);
}

// Everything the step reads, and nothing else (the raw covariances are not kept): a plain
// struct of public fixed-size members, so a firmware build can fill it from flash.
template <class Spec>
struct PreparedModel {
  using Scalar = typename Spec::Scalar;
  static constexpr int N = Spec::N;
  static constexpr int TMax = Spec::TMax;
  static constexpr int F = Spec::ForceDim;

  Scalar period = Scalar(0);
  int t_max = 0;
  Vec<Scalar, N> initial;
  Mat<Scalar, N, N> transition;  // A, with a_jj = 1 for a final state (prepare)

  // Pose marginal Q_i (eq. 7): mean, lower Cholesky factor with its diagonal inverted
  // (inverse_diagonal_cholesky), log normaliser -1/2 (7 log 2 pi + log det S_i).
  Mat<Scalar, kPoseDim, N> pose_mean;
  std::array<Mat<Scalar, kPoseDim, kPoseDim>, N> pose_cholesky;
  Vec<Scalar, N> pose_log_normaliser;

  // GMR (eq. 9-11): output means and the gains S_ab S_bb^-1.
  Mat<Scalar, 3, N> velocity_mean;
  Mat<Scalar, 4, N> orientation_rate_mean;
  Mat<Scalar, F, N> force_mean;
  std::array<Mat<Scalar, 3, 3>, N> gain_velocity_position;     // S_xdot,x S_xx^-1   (eq. 9)
  std::array<Mat<Scalar, 4, 4>, N> gain_rate_orientation;      // S_qdot,q S_qq^-1   (eq. 10)
  std::array<Mat<Scalar, F, 4>, N> gain_force_orientation;     // S_f,q S_qq^-1      (eq. 11)
  std::array<Mat<Scalar, F, 3>, N> gain_force_position;        // S_f,x S_xx^-1      (eq. 11)
  // Joint conditioning on [x; q] (the textbook form, an option; docs/method.md).
  std::array<Mat<Scalar, 3, kPoseDim>, N> joint_gain_velocity;
  std::array<Mat<Scalar, 4, kPoseDim>, N> joint_gain_rate;
  std::array<Mat<Scalar, F, kPoseDim>, N> joint_gain_force;

  // pD_i(d) at (d - 1, i), normalised over d = 1..t_max, zero beyond (eq. 2, docs/method.md).
  Mat<Scalar, TMax, N> duration_pmf;
  Vec<Scalar, N> duration_expected;  // sum_d d pD_i(d), steps (the contact clock's wait)

  Mat<Scalar, F, N> contact_probability;  // eta (eq. 19)
  // Contact evidence (docs/method.md, "Measured contact"). touch_scale: per force axis the
  // force spread of the quietest state (free space: sensor noise and drift). tau (touch
  // expectation): each state's mean force through touch_function. Onset: tau of the state times
  // 1 - tau of the state it is mostly entered from. touch_push_mask: bit k set where state i
  // pushes along pose axis k (pushes_along); pushed_axes: their union over the states.
  // touch_pose_cholesky: the pose marginal's factor with the pushed axes ordered last
  // (touch_pose_order), packed lower triangle (packed_index), its diagonal inverted.
  Vec<Scalar, F> touch_scale;
  Mat<Scalar, F, N> touch_expectation;
  Mat<Scalar, F, N> touch_onset;
  std::array<Vec<Scalar, kPackedPoseDim>, N> touch_pose_cholesky;
  std::array<std::uint8_t, N> touch_push_mask;
  std::uint8_t pushed_axes = 0;
  bool pushed_axis(int a) const { return (pushed_axes >> a) & 1u; }
  Vec<Scalar, 6> stiffness_min;
  Vec<Scalar, 6> stiffness_max;
  Vec<Scalar, 6> damping;
  Vec<Scalar, 4> hemisphere;  // reference quaternion of the demonstrations (docs/method.md, Data)
};

// Measured touch along one axis: 0 below 3 free-space spreads, 1 beyond 6, smooth between.
template <typename Scalar>
Scalar touch_function(Scalar scale, Scalar abs_force) {
  Scalar u = (abs_force - Scalar(3) * scale) / (Scalar(3) * scale);
  u = u < Scalar(0) ? Scalar(0) : (u > Scalar(1) ? Scalar(1) : u);
  return u * u * (Scalar(3) - Scalar(2) * u);
}

// Whether a state with touch expectations tau pushes along pose axis k (a position axis with a
// touch expectation > 1/2).
template <typename Scalar, int F>
bool pushes_along(const Vec<Scalar, F>& tau, int k) {
  return k < 3 && k < F && tau(k) > Scalar(0.5);
}

// The pose axes with those in push_mask (bit k: axis k) last.
inline void touch_pose_order(std::uint8_t push_mask, int (&order)[kPoseDim]) {
  int n = 0;
  for (int k = 0; k < kPoseDim; ++k) {
    if (!((push_mask >> k) & 1u)) order[n++] = k;
  }
  for (int k = 0; k < kPoseDim; ++k) {
    if ((push_mask >> k) & 1u) order[n++] = k;
  }
}

// Validates a model: finite values, probabilities, zero-diagonal stochastic transitions (a row
// of zeros marks a final state), symmetric positive-definite covariances, t_max within the
// capacity, contact model, stiffness range. Index names the state, row or axis concerned.
template <class Spec>
ModelCheck check_model(const Model<Spec>& m) {
  using Scalar = typename Spec::Scalar;
  constexpr int N = Spec::N;
  const Scalar tol = probability_sum_tolerance<Scalar>() * Scalar(N);

  if (!std::isfinite(m.period)) return {ModelError::non_finite, -1};
  if (!(m.period > Scalar(0))) return {ModelError::period_not_positive, -1};
  if (m.t_max < 1 || m.t_max > Spec::TMax) return {ModelError::t_max_out_of_range, -1};
  if (!all_finite(m.initial) || !all_finite(m.transition) || !all_finite(m.mean) ||
      !all_finite(m.duration_mean) || !all_finite(m.duration_variance) ||
      !all_finite(m.contact_probability) || !all_finite(m.stiffness_min) ||
      !all_finite(m.stiffness_max) || !all_finite(m.damping)) {
    return {ModelError::non_finite, -1};
  }
  for (int i = 0; i < N; ++i) {
    if (!all_finite(m.covariance[i])) return {ModelError::non_finite, i};
  }

  if (m.initial.minCoeff() < Scalar(0) || std::fabs(m.initial.sum() - Scalar(1)) > tol) {
    return {ModelError::initial_not_distribution, -1};
  }
  for (int j = 0; j < N; ++j) {
    if (m.transition.row(j).minCoeff() < Scalar(0)) return {ModelError::transition_negative, j};
    if (m.transition(j, j) != Scalar(0)) return {ModelError::transition_self_loop, j};
    const Scalar row_sum = m.transition.row(j).sum();
    if (row_sum != Scalar(0) && std::fabs(row_sum - Scalar(1)) > tol) {
      return {ModelError::transition_row_not_stochastic, j};
    }
  }
  for (int i = 0; i < N; ++i) {
    const auto& s = m.covariance[i];
    const Scalar scale = s.cwiseAbs().maxCoeff();
    if ((s - s.transpose()).cwiseAbs().maxCoeff() > scale * probability_sum_tolerance<Scalar>()) {
      return {ModelError::covariance_not_symmetric, i};
    }
    Mat<Scalar, Spec::ObsDim, Spec::ObsDim> l;
    if (!cholesky_lower<Scalar, Spec::ObsDim>(s, l)) return {ModelError::covariance_not_positive_definite, i};
  }
  for (int i = 0; i < N; ++i) {
    const Scalar qn = m.mean.col(i).template segment<4>(Spec::Layout::orientation).norm();
    if (qn < Scalar(0.5) || qn > Scalar(1.5)) return {ModelError::orientation_mean_not_unit, i};
  }
  for (int i = 0; i < N; ++i) {
    if (!(m.duration_mean(i) > Scalar(0))) return {ModelError::duration_mean_not_positive, i};
    if (!(m.duration_variance(i) > Scalar(0))) return {ModelError::duration_variance_not_positive, i};
  }
  for (int j = 0; j < Spec::ForceDim; ++j) {
    if (!m.contact[j].valid()) return {ModelError::contact_mixture_invalid, j};
  }
  for (int i = 0; i < N; ++i) {
    if (m.contact_probability.col(i).minCoeff() < Scalar(0) ||
        m.contact_probability.col(i).maxCoeff() > Scalar(1)) {
      return {ModelError::contact_probability_out_of_range, i};
    }
  }
  for (int a = 0; a < 6; ++a) {
    if (m.stiffness_min(a) < Scalar(0) || m.stiffness_min(a) > m.stiffness_max(a)) {
      return {ModelError::stiffness_range_invalid, a};
    }
    if (m.damping(a) < Scalar(0)) return {ModelError::damping_negative, a};
  }
  return {};
}

// The contact-evidence constants of p from m (after p's transitions).
template <class Spec>
void prepare_touch(const Model<Spec>& m, PreparedModel<Spec>& p) {
  using Scalar = typename Spec::Scalar;
  using L = typename Spec::Layout;
  constexpr int N = Spec::N;
  constexpr int F = Spec::ForceDim;
  for (int a = 0; a < F; ++a) {
    Scalar quiet = std::numeric_limits<Scalar>::infinity();
    for (int i = 0; i < N; ++i) {
      const Scalar v = m.covariance[i](L::force + a, L::force + a);
      if (v < quiet) quiet = v;
    }
    p.touch_scale(a) = std::sqrt(quiet);
  }
  for (int i = 0; i < N; ++i) {
    for (int a = 0; a < F; ++a) {
      p.touch_expectation(a, i) = touch_function(p.touch_scale(a), std::fabs(m.mean(L::force + a, i)));
    }
  }
  for (int i = 0; i < N; ++i) {
    int from = -1;  // the state i is mostly entered from
    Scalar best = Scalar(0);
    for (int j = 0; j < N; ++j) {
      if (j != i && m.transition(j, i) > best) best = m.transition(j, i), from = j;
    }
    for (int a = 0; a < F; ++a) {
      const Scalar before = from >= 0 ? p.touch_expectation(a, from) : Scalar(0);
      p.touch_onset(a, i) = p.touch_expectation(a, i) * (Scalar(1) - before);
    }
    std::uint8_t mask = 0;
    for (int k = 0; k < kPoseDim; ++k) {
      if (pushes_along<Scalar, F>(p.touch_expectation.col(i), k)) mask |= std::uint8_t(1u << k);
    }
    p.touch_push_mask[i] = mask;
    p.pushed_axes |= mask;
    int order[kPoseDim];
    touch_pose_order(mask, order);
    Mat<Scalar, kPoseDim, kPoseDim> s, l;
    for (int r = 0; r < kPoseDim; ++r) {
      for (int c = 0; c < kPoseDim; ++c) s(r, c) = m.covariance[i](pose_index<F>(order[r]), pose_index<F>(order[c]));
    }
    // A permutation of a positive-definite marginal (checked by prepare) stays positive definite.
    cholesky_lower<Scalar, kPoseDim>(s, l);
    for (int r = 0; r < kPoseDim; ++r) {
      for (int c = 0; c < r; ++c) p.touch_pose_cholesky[i](packed_index(r, c)) = l(r, c);
      p.touch_pose_cholesky[i](packed_index(r, r)) = Scalar(1) / l(r, r);
    }
  }
}

// Validates m and fills p with the constants of the step. p is untouched on failure.
template <class Spec>
ModelCheck prepare(const Model<Spec>& m, PreparedModel<Spec>& p) {
  using Scalar = typename Spec::Scalar;
  using L = typename Spec::Layout;
  constexpr int N = Spec::N;
  constexpr int F = Spec::ForceDim;

  const ModelCheck check = check_model(m);
  if (!check.ok()) return check;

  // Pose marginals first: a failure here must leave p untouched.
  std::array<Mat<Scalar, kPoseDim, kPoseDim>, N> pose_chol;
  for (int i = 0; i < N; ++i) {
    Mat<Scalar, kPoseDim, kPoseDim> s;
    for (int r = 0; r < kPoseDim; ++r) {
      for (int c = 0; c < kPoseDim; ++c) s(r, c) = m.covariance[i](pose_index<F>(r), pose_index<F>(c));
    }
    if (!cholesky_lower<Scalar, kPoseDim>(s, pose_chol[i])) {
      return {ModelError::covariance_not_positive_definite, i};
    }
  }

  p.period = m.period;
  p.t_max = m.t_max;
  p.initial = m.initial;
  p.transition = m.transition;
  // A state with no outgoing transition is final: online its segments restart, so the belief
  // rests there once the task is done instead of losing all its mass (docs/method.md).
  for (int j = 0; j < N; ++j) {
    if (m.transition.row(j).sum() == Scalar(0)) p.transition(j, j) = Scalar(1);
  }
  p.contact_probability = m.contact_probability;
  p.stiffness_min = m.stiffness_min;
  p.stiffness_max = m.stiffness_max;
  p.damping = m.damping;

  const Scalar log_2pi = Scalar(1.83787706640934548356);
  for (int i = 0; i < N; ++i) {
    const auto& s = m.covariance[i];
    const auto& mu = m.mean.col(i);
    p.pose_cholesky[i] = inverse_diagonal_cholesky<Scalar, kPoseDim>(pose_chol[i]);
    for (int k = 0; k < kPoseDim; ++k) p.pose_mean(k, i) = mu(pose_index<F>(k));
    p.pose_log_normaliser(i) =
        -Scalar(0.5) * (Scalar(kPoseDim) * log_2pi + log_determinant_from_cholesky<Scalar, kPoseDim>(pose_chol[i]));

    p.velocity_mean.col(i) = mu.template segment<3>(L::velocity);
    p.orientation_rate_mean.col(i) = mu.template segment<4>(L::orientation_rate);
    p.force_mean.col(i) = mu.template segment<F>(L::force);

    // Separate conditionings (eq. 9-11).
    Mat<Scalar, 3, 3> l_xx;
    Mat<Scalar, 4, 4> l_qq;
    cholesky_lower<Scalar, 3>(s.template block<3, 3>(L::position, L::position), l_xx);
    cholesky_lower<Scalar, 4>(s.template block<4, 4>(L::orientation, L::orientation), l_qq);
    p.gain_velocity_position[i] = regression_gain<Scalar, 3, 3>(s.template block<3, 3>(L::velocity, L::position), l_xx);
    p.gain_rate_orientation[i] =
        regression_gain<Scalar, 4, 4>(s.template block<4, 4>(L::orientation_rate, L::orientation), l_qq);
    p.gain_force_orientation[i] = regression_gain<Scalar, F, 4>(s.template block<F, 4>(L::force, L::orientation), l_qq);
    p.gain_force_position[i] = regression_gain<Scalar, F, 3>(s.template block<F, 3>(L::force, L::position), l_xx);

    // Joint conditioning on [x; q].
    Mat<Scalar, 3, kPoseDim> s_v;
    Mat<Scalar, 4, kPoseDim> s_r;
    Mat<Scalar, F, kPoseDim> s_f;
    for (int k = 0; k < kPoseDim; ++k) {
      s_v.col(k) = s.template block<3, 1>(L::velocity, pose_index<F>(k));
      s_r.col(k) = s.template block<4, 1>(L::orientation_rate, pose_index<F>(k));
      s_f.col(k) = s.template block<F, 1>(L::force, pose_index<F>(k));
    }
    p.joint_gain_velocity[i] = regression_gain<Scalar, 3, kPoseDim>(s_v, pose_chol[i]);
    p.joint_gain_rate[i] = regression_gain<Scalar, 4, kPoseDim>(s_r, pose_chol[i]);
    p.joint_gain_force[i] = regression_gain<Scalar, F, kPoseDim>(s_f, pose_chol[i]);

    // Gaussian duration table over 1..t_max, normalised (eq. 2; sigmaD is a variance).
    Scalar max_log = -std::numeric_limits<Scalar>::infinity();
    for (int d = 1; d <= m.t_max; ++d) {
      const Scalar u = Scalar(d) - m.duration_mean(i);
      const Scalar lp = -u * u / (Scalar(2) * m.duration_variance(i));
      p.duration_pmf(d - 1, i) = lp;
      if (lp > max_log) max_log = lp;
    }
    Scalar total = Scalar(0);
    for (int d = 1; d <= m.t_max; ++d) {
      p.duration_pmf(d - 1, i) = std::exp(p.duration_pmf(d - 1, i) - max_log);
      total += p.duration_pmf(d - 1, i);
    }
    for (int d = 1; d <= m.t_max; ++d) p.duration_pmf(d - 1, i) /= total;
    p.duration_expected(i) = Scalar(0);
    for (int d = 1; d <= m.t_max; ++d) p.duration_expected(i) += Scalar(d) * p.duration_pmf(d - 1, i);
    for (int d = m.t_max + 1; d <= Spec::TMax; ++d) p.duration_pmf(d - 1, i) = Scalar(0);
  }

  // Hemisphere reference: the normalised sum of the states' mean quaternions, each put on the
  // hemisphere of the first (docs/method.md, Data).
  const Quat<Scalar> first = p.pose_mean.template block<4, 1>(3, 0);
  Quat<Scalar> sum = Quat<Scalar>::Zero();
  for (int i = 0; i < N; ++i) sum += on_hemisphere<Scalar>(p.pose_mean.template block<4, 1>(3, i), first);
  const Scalar norm = sum.norm();
  p.hemisphere = norm > Scalar(0.5) ? Quat<Scalar>(sum / norm) : Quat<Scalar>(first / first.norm());
  prepare_touch(m, p);
  return {};
}

}  // namespace incontact
