// The shared AnySkill behind the FRI session's two calls (port/session.hpp), for the host
// programs that run the remote side: `incontact controller` and `incontact experiment --fri`.
#pragma once

#include <cstdint>

#include "incontact/host/any_skill.hpp"
#include "incontact/port/session.hpp"
#include "incontact/port/skill_client.hpp"

namespace incontact::host {

// The AnySkillStep's belief is reserved once for the largest model, so a step does not allocate.
// Until the skill is seeded (or when it is not ready) it holds the mirrored pose with the
// session's safe MON values.
class AnySkillClient {
 public:
  using Scalar = double;
  AnySkillClient(AnySkill& skill, const port::SessionConfig<double>& config) : skill_(skill) {
    hold_.stiffness = config.safe_stiffness;
    hold_.damping = config.safe_damping;
  }
  void seed(const Pose<double>& mirrored) {
    seeded_ = skill_.reset(mirrored);
    hold_.pose = mirrored;
  }
  ImpedanceCommand<double> command(const port::Measurement<double>& m) {
    skill_.step(m.pose, m.wrench, step_);
    if (!seeded_ || (step_.status & step_status::not_ready) != 0) return hold_;
    return step_.command;
  }
  std::uint8_t last_status() const { return step_.status; }
  const AnySkillStep& last_step() const { return step_; }
  int belief_argmax() const {
    std::size_t best = 0;
    for (std::size_t i = 1; i < step_.belief.size(); ++i)
      if (step_.belief[i] > step_.belief[best]) best = i;
    return static_cast<int>(best);
  }

 private:
  AnySkill& skill_;
  AnySkillStep step_;
  ImpedanceCommand<double> hold_{};
  bool seeded_ = false;
};

}  // namespace incontact::host
