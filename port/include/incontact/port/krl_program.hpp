// What the KRL program (port/krl/incontact_fri.src) sets before friOpen: the Cartesian
// impedance it holds the robot with ($stiffness.cpstiffness, rotstiffness, cpdamping,
// rotdamping). The remote's mirror in MON commands the same (SessionConfig), so friStart
// changes nothing the robot feels; tests/port/test_session.cpp reads the .src against these.
#pragma once

namespace incontact::port::krl {

inline constexpr double kTranslationalStiffness = 2000;  // N/m, $stiffness.cpstiffness
inline constexpr double kRotationalStiffness = 200;      // Nm/rad, $stiffness.rotstiffness
inline constexpr double kDamping = 0.7;                  // $stiffness.cpdamping and rotdamping

}  // namespace incontact::port::krl
