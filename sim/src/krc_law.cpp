#include "incontact/sim/krc_law.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace incontact::sim {

namespace {

// In-place Cholesky factor (lower) of a small SPD matrix, the reciprocals of its diagonal in
// `inv_diag`; false if the matrix is not positive definite.
template <int N>
bool cholesky(Eigen::Matrix<double, N, N>& a, Eigen::Matrix<double, N, 1>& inv_diag) {
  for (int j = 0; j < N; ++j) {
    double d = a(j, j);
    for (int k = 0; k < j; ++k) d -= a(j, k) * a(j, k);
    if (!(d > 0)) return false;
    a(j, j) = std::sqrt(d);
    inv_diag[j] = 1.0 / a(j, j);
    for (int i = j + 1; i < N; ++i) {
      double s = a(i, j);
      for (int k = 0; k < j; ++k) s -= a(i, k) * a(j, k);
      a(i, j) = s * inv_diag[j];
    }
  }
  return true;
}

// b := L^-1 b (forward substitution, every column), with L from cholesky().
template <int N, int C>
void forward_solve(const Eigen::Matrix<double, N, N>& L, const Eigen::Matrix<double, N, 1>& inv_diag,
                   Eigen::Matrix<double, N, C>& b) {
  for (int c = 0; c < C; ++c) {
    for (int i = 0; i < N; ++i) {
      double s = b(i, c);
      for (int k = 0; k < i; ++k) s -= L(i, k) * b(k, c);
      b(i, c) = s * inv_diag[i];
    }
  }
}

KrcLawResult no_torque(const char* why) {
  KrcLawResult r;
  r.tau.setConstant(std::numeric_limits<double>::quiet_NaN());
  r.error = why;
  return r;
}

// The compensations of `params.settings` (gravity, Coriolis) added to tau, then the joint
// torque limits.
void add_compensation_and_saturate(const ArmModel& model, const KrcLawParams& params, const ArmState& arm, Vec7& tau) {
  const ControllerSettings& cs = params.settings;
  const Kinematics& kin = arm.kin;
  const Vec3& g = params.gravity;
  if (cs.compensate_gravity && cs.compensate_coriolis) {
    tau += model.inverse_dynamics(kin, arm.qd, Vec7::Zero(), g);
  } else if (cs.compensate_gravity) {
    tau += model.gravity_torque(kin, g);
  } else if (cs.compensate_coriolis) {
    tau += model.inverse_dynamics(kin, arm.qd, Vec7::Zero(), Vec3::Zero());
  }
  if (cs.saturate) {
    const Vec7& lim = model.arm().tau_max;
    for (int i = 0; i < kJoints; ++i) tau[i] = std::min(lim[i], std::max(-lim[i], tau[i]));
  }
}

}  // namespace

KrcLawResult krc_law(const ArmModel& model, const KrcLawParams& params, const ArmState& arm,
                     const Pose<double>& x_cmd, const Vec6& f_cmd, const Vec6& stiffness,
                     const Vec6& damping) {
  // With M = L L^T: Y = L^-1 J^T, J M^-1 J^T = Y^T Y = G G^T, Lambda = G^-T G^-1. Small
  // fixed-size loops (Eigen's solvers with matrix right-hand sides take a slow blocked path).
  const Kinematics& kin = arm.kin;
  const Mat67 J = model.jacobian(kin);
  Mat7 L = model.mass_matrix(kin);
  Vec7 l_inv;
  Vec6 g_inv;
  if (!cholesky(L, l_inv)) return no_torque("blow-up: the mass matrix is not positive definite");
  Eigen::Matrix<double, 7, 6> Y = J.transpose();
  forward_solve(L, l_inv, Y);
  Mat6 G = Y.transpose() * Y;
  if (!cholesky(G, g_inv)) {
    return no_torque("blow-up: J M^-1 J^T is not positive definite (a singular configuration)");
  }
  Mat6 Ginv = Mat6::Identity();  // lower triangular
  forward_solve(G, g_inv, Ginv);
  const Vec6 lambda_diag = Ginv.cwiseAbs2().colwise().sum().transpose();  // diag(Lambda)

  Vec6 e;
  e.head<3>() = x_cmd.position - kin.tcp_pos;
  const Eigen::Vector4d& c = x_cmd.orientation;
  e.tail<3>() = rotation_error(Eigen::Quaterniond(c[0], c[1], c[2], c[3]), Eigen::Quaterniond(kin.tcp_R));
  const Vec6 xd = J * arm.qd;
  Vec6 F;
  for (int i = 0; i < 6; ++i) {
    double K = stiffness[i];
    double D = 2.0 * damping[i] * std::sqrt(K * lambda_diag[i]);
    F[i] = K * e[i] - D * xd[i] + f_cmd[i];
  }
  KrcLawResult r;
  Vec7& tau = r.tau;
  tau = J.transpose() * F;  // (eq. 14)
  const ControllerSettings& cs = params.settings;
  Vec7 tau0 = cs.null_stiffness * (params.q_rest - arm.q) - cs.null_damping * arm.qd;
  // Dynamically consistent null space: tau0 - J^T Lambda J M^-1 tau0.
  Eigen::Matrix<double, 7, 1> z = tau0;
  forward_solve(L, l_inv, z);
  const Vec6 lambda_j_minv_tau0 = Ginv.transpose() * (Ginv * (Y.transpose() * z));
  tau += tau0 - J.transpose() * lambda_j_minv_tau0;
  add_compensation_and_saturate(model, params, arm, tau);
  return r;
}

KrcLawResult joint_impedance_law(const ArmModel& model, const KrcLawParams& params, const ArmState& arm,
                                 const Vec7& q_cmd, const Vec7& tau_ff, const Vec7& stiffness, const Vec7& damping) {
  const Mat7 m = model.mass_matrix(arm.kin);
  KrcLawResult r;
  for (int i = 0; i < kJoints; ++i) {
    const double d = 2.0 * damping[i] * std::sqrt(stiffness[i] * m(i, i));
    r.tau[i] = stiffness[i] * (q_cmd[i] - arm.q[i]) - d * arm.qd[i] + tau_ff[i];
  }
  add_compensation_and_saturate(model, params, arm, r.tau);
  return r;
}

}  // namespace incontact::sim
