// The emulated KRC's Cartesian impedance law (Racca et al., IROS 2016, eq. 14), as the
// simulator runs it every physics step: a pure function of the arm's state and the command.
//   tau = J^T (K (x_cmd - x) - D J qd + F_cmd) + N^T (k_null (q_rest - q) - d_null qd) + tau_dyn
// D_i = 2 zeta_i sqrt(K_i Lambda_ii), Lambda = (J M^-1 J^T)^-1, N^T = I - J^T Lambda J M^-1,
// tau_dyn = gravity + Coriolis/centrifugal from the arm model, then saturation at tau_max.
// (docs/simulator.md, "The emulated KRC").
#pragma once

#include "incontact/sim/arm_model.hpp"
#include "incontact/types.hpp"

namespace incontact::sim {

struct ControllerSettings {
  bool compensate_gravity = true;   // false: the arm sags (a physics check)
  bool compensate_coriolis = true;
  double null_stiffness = 10.0;     // Nm/rad towards the start posture
  double null_damping = 2.0;        // Nm s/rad
  bool saturate = true;
};

// The joint state and its forward kinematics.
struct ArmState {
  Vec7 q = Vec7::Zero();
  Vec7 qd = Vec7::Zero();
  Kinematics kin;
};

// What the law holds fixed during a run.
struct KrcLawParams {
  ControllerSettings settings;
  Vec7 q_rest = Vec7::Zero();       // the null space's rest posture
  Vec3 gravity = Vec3(0, 0, -9.81); // m/s^2, base frame
};

// The command's inputs to eq. 14: x_cmd (TCP pose, base frame, quaternion w first), F_cmd
// ([force; torque], base frame, tool on environment), K (N/m x3, Nm/rad x3), zeta (damping ratios).
struct KrcLawResult {
  Vec7 tau = Vec7::Zero();  // Nm, after saturation; NaN when `error` is set
  const char* error = nullptr;  // why the law has no torque (a blow-up), else nullptr
};
KrcLawResult krc_law(const ArmModel& model, const KrcLawParams& params, const ArmState& arm,
                     const Pose<double>& x_cmd, const Vec6& f_cmd, const Vec6& stiffness,
                     const Vec6& damping);

// The KRC's joint impedance ($stiffness.strategy 30): tau = K (q_cmd - q) - D qd + tau_ff +
// the compensations of `params.settings`, D_i = 2 zeta_i sqrt(K_i M_ii), saturated like eq. 14.
KrcLawResult joint_impedance_law(const ArmModel& model, const KrcLawParams& params, const ArmState& arm,
                                 const Vec7& q_cmd, const Vec7& tau_ff, const Vec7& stiffness, const Vec7& damping);

}  // namespace incontact::sim
