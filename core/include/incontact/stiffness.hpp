// Stiffness modulation from the belief and each state's contact probability (eq. 20).
//
// The paper's text, its Fig. 6 and an axis that never sees contact staying stiff all ask for
// a compliant axis in contact and a stiff one in free space; eq. 20 as printed (read as
// k_min + sum_i h_i eta_i (k_max - k_min)) does the opposite. The default follows the text (docs/method.md, eq. 20):
//   k = k_max - sum_i h_i diag(eta_i) (k_max - k_min)
// and the printed form stays available as an option. Per axis, always within [k_min, k_max].
#pragma once

#include <cstdint>

#include "incontact/prepared_model.hpp"

namespace incontact {

enum class StiffnessLaw : std::uint8_t {
  compliant_in_contact,  // k_max - sum_i h_i eta_i (k_max - k_min)  (default)
  printed,               // k_min + sum_i h_i eta_i (k_max - k_min)   (eq. 20 as printed)
  constant,              // k_max throughout: no modulation (the paper's conditions 1 and 2)
};

template <class Spec>
Vec<typename Spec::Scalar, 6> modulated_stiffness(const PreparedModel<Spec>& p,
                                                  const Vec<typename Spec::Scalar, Spec::N>& h,
                                                  StiffnessLaw law = StiffnessLaw::compliant_in_contact,
                                                  const Vec<typename Spec::Scalar, Spec::ForceDim>* measured = nullptr) {
  using Scalar = typename Spec::Scalar;
  constexpr int F = Spec::ForceDim;
  Vec<Scalar, F> contact = p.contact_probability * h;  // sum_i h_i eta_i, per force axis
  if (measured != nullptr) contact = contact.cwiseProduct(*measured);
  Vec<Scalar, 6> k = p.stiffness_max;  // 3-force model: rotations keep k_max (docs/method.md)
  if (law == StiffnessLaw::constant) return k;
  for (int a = 0; a < F; ++a) {
    const Scalar range = p.stiffness_max(a) - p.stiffness_min(a);
    k(a) = law == StiffnessLaw::compliant_in_contact ? p.stiffness_max(a) - contact(a) * range
                                                     : p.stiffness_min(a) + contact(a) * range;
  }
  for (int a = 0; a < 6; ++a) {
    if (!(k(a) >= p.stiffness_min(a))) k(a) = p.stiffness_min(a);  // also catches NaN
    if (k(a) > p.stiffness_max(a)) k(a) = p.stiffness_max(a);
  }
  return k;
}

}  // namespace incontact
