// The "client" role: incontact::SkillController behind the Session's skill interface
// (seed on entry into CMD, one command per new measurement). Pure, no heap.
#pragma once

#include <cstdint>

#include "incontact/port/limits.hpp"
#include "incontact/port/session.hpp"
#include "incontact/skill_controller.hpp"

namespace incontact::port {

template <class Spec>
class SkillClient {
 public:
  using Scalar = typename Spec::Scalar;

  explicit SkillClient(SkillController<Spec>& skill) : skill_(skill) {}

  void seed(const Pose<Scalar>& mirrored) {
    seeded_ = skill_.reset(mirrored);
    hold_.pose = mirrored;
    hold_.wrench.setZero();
    hold_.stiffness = skill_.model().stiffness_max;
    hold_.damping = skill_.model().damping;
  }

  ImpedanceCommand<Scalar> command(const Measurement<Scalar>& m) {
    const SkillStep<Spec> s = skill_.step(m.pose, m.wrench);
    last_status_ = s.status;
    last_belief_ = s.belief;
    if (!seeded_ || (s.status & step_status::not_ready) != 0) return hold_;  // never the zero pose
    return s.command;
  }

  std::uint8_t last_status() const { return last_status_; }
  int belief_argmax() const {
    int best = 0;
    for (int i = 1; i < Spec::N; ++i)
      if (last_belief_(i) > last_belief_(best)) best = i;
    return best;
  }

 private:
  SkillController<Spec>& skill_;
  ImpedanceCommand<Scalar> hold_{};
  Vec<Scalar, Spec::N> last_belief_ = Vec<Scalar, Spec::N>::Zero();
  std::uint8_t last_status_ = step_status::not_ready;
  bool seeded_ = false;
};

// The feed-forward envelope the skill demonstrated, for LimitsConfig::wrench_min/max: per
// axis, the extremes of the states' mean force (and torque when ForceDim is 6), which eq. 11
// blends; zero for the axes the model does not have.
template <class Spec>
void demonstrated_wrench_envelope(const PreparedModel<Spec>& model, Vec6<typename Spec::Scalar>& low,
                                  Vec6<typename Spec::Scalar>& high) {
  low.setZero();
  high.setZero();
  low.template head<Spec::ForceDim>() = model.force_mean.rowwise().minCoeff();
  high.template head<Spec::ForceDim>() = model.force_mean.rowwise().maxCoeff();
}

}  // namespace incontact::port
