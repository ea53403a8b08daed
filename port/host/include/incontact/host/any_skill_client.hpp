// The shared AnySkill behind the FRI session (port/session.hpp), for the host programs that
// run the remote side: `incontact controller` and `incontact experiment --fri`. It is the
// firmware's port::SkillClient, hold rule included; only the stepping is AnySkill's.
#pragma once

#include "incontact/host/any_skill.hpp"
#include "incontact/port/skill_client.hpp"

namespace incontact::port {

// The AnySkillStep's belief is reserved once for the largest model, so a step does not allocate.
template <>
struct SkillStepping<host::AnySkill> {
  using Scalar = double;
  using Step = host::AnySkillStep;
  static void step(host::AnySkill& skill, const Pose<double>& measured, const Vec6<double>& wrench, Step& out) {
    skill.step(measured, wrench, out);
  }
};

}  // namespace incontact::port

namespace incontact::host {

using AnySkillClient = port::SkillClient<AnySkill>;

}  // namespace incontact::host
