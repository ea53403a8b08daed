// The "client" role: a skill behind the Session's interface (session.hpp): seed on every entry
// into CMD, one command per new measurement. One client for the firmware (a compile-time
// SkillController<Spec>) and the host (host::AnySkill, any_skill_client.hpp), with one hold
// rule: while the skill is not seeded or not ready, the client sends what the session sends
// in MON, i.e. the mirrored setpoint with no wrench and the session's safe_stiffness and
// safe_damping (never the zero pose, never a model's gains). Pure, no heap.
#pragma once

#include <cstdint>

#include "incontact/port/limits.hpp"
#include "incontact/port/session.hpp"
#include "incontact/skill_controller.hpp"

namespace incontact::port {

// How a SkillClient steps its skill: Scalar, the Step it keeps (command, belief, status) and
// step(skill, measured pose, measured wrench, step). The compile-time controller here; host::AnySkill's in
// host/any_skill_client.hpp.
template <class Skill>
struct SkillStepping;

template <class Spec>
struct SkillStepping<SkillController<Spec>> {
  using Scalar = typename Spec::Scalar;
  using Step = SkillStep<Spec>;
  static void step(SkillController<Spec>& skill, const Pose<Scalar>& measured, const Vec6<Scalar>& wrench,
                   Step& out) {
    out = skill.step(measured, wrench);
  }
};

template <class Skill>
class SkillClient {
 public:
  using Stepping = SkillStepping<Skill>;
  using Scalar = typename Stepping::Scalar;
  using Step = typename Stepping::Step;

  // `session`: the configuration the Session is given (its MON values are the hold).
  SkillClient(Skill& skill, const SessionConfig<Scalar>& session) : skill_(skill) {
    hold_.wrench.setZero();
    hold_.stiffness = session.safe_stiffness;
    hold_.damping = session.safe_damping;
  }

  void seed(const Pose<Scalar>& mirrored) {
    seeded_ = skill_.reset(mirrored);
    hold_.pose = mirrored;
  }

  ImpedanceCommand<Scalar> command(const Measurement<Scalar>& m) {
    Stepping::step(skill_, m.pose, m.wrench, step_);
    if (!seeded_ || (step_.status & step_status::not_ready) != 0) return hold_;
    return step_.command;
  }

  const Step& last_step() const { return step_; }
  std::uint8_t last_status() const { return step_.status; }
  int belief_argmax() const {
    const int n = static_cast<int>(step_.belief.size());
    int best = 0;
    for (int i = 1; i < n; ++i)
      if (step_.belief[i] > step_.belief[best]) best = i;
    return best;
  }

 private:
  Skill& skill_;
  Step step_{};
  ImpedanceCommand<Scalar> hold_{};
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
