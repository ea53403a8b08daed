// A trained skill as the model the core runs (model.hpp): the HSMM cast to Spec::Scalar, the
// contact mixtures and eta per state (eq. 19), the controller's ranges (eq. 14, 20).
#pragma once

#include <cmath>

#include "incontact/learn/train_types.hpp"
#include "incontact/model.hpp"
#include "incontact/types.hpp"

namespace incontact::learn {

// Controller ranges written into the model (eq. 14, 20). Paper defaults.
struct ControllerRanges {
  Vec<double, 6> stiffness_min = Vec<double, 6>::Zero();
  Vec<double, 6> stiffness_max = (Vec<double, 6>() << 2000, 2000, 2000, 200, 200, 200).finished();
  Vec<double, 6> damping = Vec<double, 6>::Constant(0.7);
};

// Copies a trained skill into the model type the core runs; eta from eq. 19. Returns false
// when Spec::N differs from the trained number of states or t_max exceeds Spec::TMax.
template <class Spec, int MaxStates>
bool to_model(const TrainedSkill<Spec::ForceDim, MaxStates>& skill, double period, const ControllerRanges& ranges,
              Model<Spec>& m) {
  using Scalar = typename Spec::Scalar;
  constexpr int N = Spec::N;
  constexpr int F = Spec::ForceDim;
  const auto& h = skill.hsmm;
  if (h.states != N || h.t_max > Spec::TMax || h.t_max < 1) return false;
  m.period = static_cast<Scalar>(period);
  m.t_max = h.t_max;
  for (int i = 0; i < N; ++i) {
    m.initial(i) = static_cast<Scalar>(h.initial(i));
    for (int j = 0; j < N; ++j) m.transition(i, j) = static_cast<Scalar>(h.transition(i, j));
    m.mean.col(i) = h.mean[i].template cast<Scalar>();
    m.covariance[i] = h.covariance[i].template cast<Scalar>();
    m.duration_mean(i) = static_cast<Scalar>(h.duration_mean(i));
    m.duration_variance(i) = static_cast<Scalar>(h.duration_variance(i));
  }
  for (int k = 0; k < F; ++k) {
    m.contact[k].phi = static_cast<Scalar>(skill.contact[k].phi);
    m.contact[k].rate = static_cast<Scalar>(skill.contact[k].rate);
    m.contact[k].mean = static_cast<Scalar>(skill.contact[k].mean);
    m.contact[k].stddev = static_cast<Scalar>(skill.contact[k].stddev);
    for (int i = 0; i < N; ++i) {
      const double mu_f = std::fabs(h.mean[i](ObservationLayout<F>::force + k));
      m.contact_probability(k, i) = static_cast<Scalar>(skill.contact[k].contact_probability(mu_f));  // eq. 19
    }
  }
  m.stiffness_min = ranges.stiffness_min.template cast<Scalar>();
  m.stiffness_max = ranges.stiffness_max.template cast<Scalar>();
  m.damping = ranges.damping.template cast<Scalar>();
  return true;
}

}  // namespace incontact::learn
