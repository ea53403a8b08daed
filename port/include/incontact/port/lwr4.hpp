// The KUKA LWR 4+ command ranges of Cartesian impedance control through FRI 1.0, in one
// table. Project units and axes: base frame, [x y z | rx ry rz]; stiffness N/m and Nm/rad,
// damping a normalised damping ratio, the feed-forward wrench (addTcpFT) N and Nm per axis.
// Read by the remote side's limits (limits.hpp: clamps every command into the ranges), the
// emulated KRC (sim/krc/krc_interface.hpp: friStart refuses, CMD falls back to MON, above the
// maxima) and the simulator (sim/simulation.hpp: a command beyond them is an error).
#pragma once

namespace incontact::port::lwr4 {

// Cartesian stiffness, per translational and per rotational axis. Source: KUKA's FRI 1.0
// documentation of Cartesian impedance control (0.01 .. 5000 N/m, 0.01 .. 300 Nm/rad), as
// restated by the public remote-side libraries; not measured on a KRC here.
inline constexpr double kTranslationalStiffnessMin = 0.01;  // N/m
inline constexpr double kTranslationalStiffnessMax = 5000;  // N/m
inline constexpr double kRotationalStiffnessMin = 0.01;     // Nm/rad
inline constexpr double kRotationalStiffnessMax = 300;      // Nm/rad

// Damping, a normalised damping ratio per axis (same source: 0.1 .. 1.0; 0.7 is the usual).
inline constexpr double kDampingMin = 0.1;
inline constexpr double kDampingMax = 1.0;

// Feed-forward wrench per axis. KUKA documents no range for addTcpFT that the project has:
// these are the project's bounds, the emulated KRC's since its first version (docs/fri-port.md),
// well above what the skills command (under 20 N in every experiment here).
inline constexpr double kForceMax = 150;  // N
inline constexpr double kTorqueMax = 30;  // Nm

// Joint impedance (strategy 30) per joint, the same source as the Cartesian ranges (0.01 ..
// 5000 Nm/rad, damping ratio 0.1 .. 1.0); the feed-forward joint torque is bounded by the
// joint torque maxima A1..A7 (Nm, KUKA's LWR 4+ specification).
inline constexpr double kJointStiffnessMax = 5000;  // Nm/rad
inline constexpr double kJointTorqueMax[7] = {176, 176, 100, 100, 100, 38, 38};
// Joint limits A1..A7, +- deg (the same specification).
inline constexpr double kJointLimitDeg[7] = {170, 120, 170, 120, 170, 120, 170};

// Joint speed maxima A1..A7 (deg/s), KUKA's LWR 4+ specification; the emulated KRC's speed
// monitoring stops the arm above them (sim/krc/krc_cell.hpp).
inline constexpr double kJointSpeedMaxDeg[7] = {110, 110, 128, 128, 204, 184, 184};

}  // namespace incontact::port::lwr4
