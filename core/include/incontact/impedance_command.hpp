// What a Cartesian impedance controller is asked each cycle (eq. 14): the target pose, the
// feed-forward wrench, the stiffness and the damping, base frame, per base axis. One type from
// the skill's step to the KRC: the step's output (skill_controller.hpp), the FRI session and
// its limits (port/), the simulated KRC and the simulator (sim/). Only the FRI wire has its
// own shape (port/fri_types.hpp), converted in port/wire_map.hpp.
#pragma once

#include "incontact/linalg.hpp"
#include "incontact/types.hpp"

namespace incontact {

template <typename Scalar>
struct ImpedanceCommand {
  Pose<Scalar> pose{};                                // x* (eq. 12), q* (eq. 13): m, w-first quaternion
  Vec<Scalar, 6> wrench = Vec<Scalar, 6>::Zero();     // F_cmd = [f*; torque] (eq. 11, 14), tool on environment
  Vec<Scalar, 6> stiffness = Vec<Scalar, 6>::Zero();  // k_c (eq. 20): N/m x3, Nm/rad x3
  Vec<Scalar, 6> damping = Vec<Scalar, 6>::Zero();    // d_c: normalised damping ratios
};

// Every value finite (no NaN or infinity may reach a robot).
template <typename Scalar>
bool all_finite(const ImpedanceCommand<Scalar>& c) {
  return all_finite(c.pose.position) && all_finite(c.pose.orientation) && all_finite(c.wrench) &&
         all_finite(c.stiffness) && all_finite(c.damping);
}

}  // namespace incontact
