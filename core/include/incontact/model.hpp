// The learned skill: HSMM parameters (eq. 1-5), the contact model (eq. 15-19) and the
// controller's stiffness and damping ranges (eq. 14, 20). What a model file holds.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "incontact/contact.hpp"
#include "incontact/types.hpp"

namespace incontact {

template <class Spec>
struct Model {
  using Scalar = typename Spec::Scalar;
  static constexpr int N = Spec::N;
  static constexpr int ObsDim = Spec::ObsDim;
  static constexpr int ForceDim = Spec::ForceDim;

  Scalar period = Scalar(0.01);  // tau, s: the control period of eq. 12-13
  int t_max = 1;                 // duration support 1..t_max (eq. 3), <= Spec::TMax
  Vec<Scalar, N> initial = Vec<Scalar, N>::Zero();        // pi
  Mat<Scalar, N, N> transition = Mat<Scalar, N, N>::Zero();  // A(j, i) = a_ji, zero diagonal
  Mat<Scalar, ObsDim, N> mean = Mat<Scalar, ObsDim, N>::Zero();  // column i = mu_i over z
  std::array<Mat<Scalar, ObsDim, ObsDim>, N> covariance{};       // Sigma_i over z
  Vec<Scalar, N> duration_mean = Vec<Scalar, N>::Ones();      // muD_i, steps
  Vec<Scalar, N> duration_variance = Vec<Scalar, N>::Ones();  // sigmaD_i, a variance (docs/method.md)
  std::array<ContactMixture<Scalar>, ForceDim> contact{};     // per force axis (eq. 17)
  Mat<Scalar, ForceDim, N> contact_probability = Mat<Scalar, ForceDim, N>::Zero();  // eta (eq. 19)
  Vec<Scalar, 6> stiffness_min = Vec<Scalar, 6>::Zero();   // k_min: N/m (3), Nm/rad (3)
  Vec<Scalar, 6> stiffness_max = Vec<Scalar, 6>::Zero();   // k_max
  Vec<Scalar, 6> damping = Vec<Scalar, 6>::Constant(Scalar(0.7));  // normalised ratios d_c
};

// Why a model was refused. Stable names: they appear in error messages and tests.
enum class ModelError : std::uint8_t {
  none,
  non_finite,
  period_not_positive,
  t_max_out_of_range,
  initial_not_distribution,
  transition_negative,
  transition_self_loop,
  transition_row_not_stochastic,
  covariance_not_symmetric,
  covariance_not_positive_definite,
  duration_mean_not_positive,
  duration_variance_not_positive,
  orientation_mean_not_unit,
  contact_mixture_invalid,
  contact_probability_out_of_range,
  stiffness_range_invalid,
  damping_negative,
};

inline const char* to_string(ModelError e) {
  switch (e) {
    case ModelError::none: return "ok";
    case ModelError::non_finite: return "non-finite value";
    case ModelError::period_not_positive: return "period is not positive";
    case ModelError::t_max_out_of_range: return "t_max outside 1..capacity";
    case ModelError::initial_not_distribution: return "initial probabilities are not a distribution";
    case ModelError::transition_negative: return "negative transition probability";
    case ModelError::transition_self_loop: return "transition has a self-loop (diagonal must be 0)";
    case ModelError::transition_row_not_stochastic: return "transition row does not sum to 1";
    case ModelError::covariance_not_symmetric: return "covariance is not symmetric";
    case ModelError::covariance_not_positive_definite: return "covariance is not positive definite";
    case ModelError::duration_mean_not_positive: return "duration mean is not positive";
    case ModelError::duration_variance_not_positive: return "duration variance is not positive";
    case ModelError::orientation_mean_not_unit: return "mean quaternion is far from unit norm";
    case ModelError::contact_mixture_invalid: return "contact mixture is invalid";
    case ModelError::contact_probability_out_of_range: return "contact probability outside [0, 1]";
    case ModelError::stiffness_range_invalid: return "stiffness range invalid (need 0 <= k_min <= k_max)";
    case ModelError::damping_negative: return "damping is negative";
  }
  return "unknown";
}

// The outcome of validating a model: the reason, and the state (or axis, or row) it concerns,
// -1 where it concerns the model as a whole.
struct ModelCheck {
  ModelError error = ModelError::none;
  int index = -1;
  constexpr bool ok() const { return error == ModelError::none; }
};

// Tolerance on sums of probabilities that a model file written in decimal must meet.
template <typename Scalar>
constexpr Scalar probability_sum_tolerance() {
  return std::numeric_limits<Scalar>::epsilon() * Scalar(1024);
}

}  // namespace incontact
