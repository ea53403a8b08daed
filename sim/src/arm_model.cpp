#include "incontact/sim/arm_model.hpp"

#include "incontact/port/lwr4.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

namespace incontact::sim {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Solid cylinder along the axis `along` (0 = x, 1 = y, 2 = z), inertia about its COM.
Mat3 cylinder_inertia(double m, double r, double len, int along) {
  Mat3 I = Mat3::Zero();
  double across = m * (3 * r * r + len * len) / 12.0;
  for (int a = 0; a < 3; ++a) I(a, a) = (a == along) ? 0.5 * m * r * r : across;
  return I;
}

// Inertia about a point displaced by d from the COM (parallel axis).
Mat3 shifted(const Mat3& I, double m, const Vec3& d) {
  return I + m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

}  // namespace

ArmParams ArmParams::lwr4() {
  ArmParams p;
  // Joint points along z at q = 0: base to shoulder 0.3105, shoulder to elbow 0.4,
  // elbow to wrist 0.39, wrist to flange 0.078. Joints 3 and 5 sit half-way along their link.
  const double z[kJoints] = {0.1105, 0.3105, 0.5105, 0.7105, 0.9055, 1.1005, 1.1005};
  const Vec3 axes[kJoints] = {Vec3::UnitZ(), -Vec3::UnitY(), Vec3::UnitZ(), Vec3::UnitY(),
                              Vec3::UnitZ(), -Vec3::UnitY(), Vec3::UnitZ()};
  for (int i = 0; i < kJoints; ++i) {
    p.joint_origin[i] = Vec3(0, 0, z[i]);
    p.joint_axis[i] = axes[i];
  }
  p.flange = Vec3(0, 0, 1.1785);
  // Masses: Gaz, Flacco, De Luca 2016. COM mid-span of each link, cylinders sized to the link.
  const double mass[kJoints] = {4.19, 4.30, 3.66, 2.38, 1.70, 0.40, 0.65};
  const double com_z[kJoints] = {0.2105, 0.4105, 0.6105, 0.8080, 1.0030, 1.1205, 1.1600};
  const double radius[kJoints] = {0.07, 0.07, 0.065, 0.065, 0.06, 0.05, 0.04};
  const double len[kJoints] = {0.20, 0.20, 0.20, 0.195, 0.195, 0.06, 0.035};
  for (int i = 0; i < kJoints; ++i) {
    p.links[i].mass = mass[i];
    p.links[i].com = Vec3(0, 0, com_z[i]);
    p.links[i].inertia = cylinder_inertia(mass[i], radius[i], len[i], 2);
  }
  for (int i = 0; i < kJoints; ++i) {
    p.q_max[i] = port::lwr4::kJointLimitDeg[i] * kDeg;
    p.q_min[i] = -port::lwr4::kJointLimitDeg[i] * kDeg;
    p.tau_max[i] = port::lwr4::kJointTorqueMax[i];
  }
  // docs/simulator.md: ~0.05 kg m^2 per joint keeps the explicit controller stable on the wrist.
  p.rotor_inertia << 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05;
  return p;
}

ArmModel::ArmModel(const ArmParams& arm, const ToolParams& tool) : arm_(arm), tool_(tool) {
  for (int i = 0; i < kJoints; ++i) {
    body_[i] = arm_.links[i];
    const Vec3& a = arm_.joint_axis[i];
    body_[i].inertia += arm_.rotor_inertia[i] * a * a.transpose();
  }
  dyn_ = body_;
  // Composite link 7 + tool (the tool is welded to the flange through the sensor).
  LinkParams t = tool_body();
  LinkParams& l7 = dyn_[kJoints - 1];
  double m = l7.mass + t.mass;
  Vec3 c = (l7.mass * l7.com + t.mass * t.com) / m;
  l7.inertia = shifted(l7.inertia, l7.mass, l7.com - c) + shifted(t.inertia, t.mass, t.com - c);
  l7.mass = m;
  l7.com = c;
}

LinkParams ArmModel::tool_body() const {
  LinkParams t;
  t.mass = tool_.mass;
  t.com = arm_.flange + Vec3(0, 0, tool_.com_offset);
  t.inertia = cylinder_inertia(tool_.mass, tool_.radius, tool_.length, 2);
  return t;
}

Vec3 ArmModel::tcp_at_zero() const { return arm_.flange + Vec3(0, 0, tool_.length); }

Mat3 ArmModel::tcp_rotation_in_flange() {
  Mat3 r;
  r << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  return r;
}

void ArmModel::kinematics(const Vec7& q, Kinematics& k) const {
  Mat3 R = Mat3::Identity();
  Vec3 prev0 = Vec3::Zero();  // previous joint point at q = 0
  Vec3 prev = Vec3::Zero();   // previous joint point now
  for (int i = 0; i < kJoints; ++i) {
    Vec3 o = prev + R * (arm_.joint_origin[i] - prev0);
    Vec3 a0 = arm_.joint_axis[i];
    R = R * Eigen::AngleAxisd(q[i], a0).toRotationMatrix();
    k.R[i] = R;
    k.origin[i] = o;
    k.axis[i] = R * a0;
    k.com[i] = o + R * (dyn_[i].com - arm_.joint_origin[i]);
    prev = o;
    prev0 = arm_.joint_origin[i];
  }
  k.flange_R = R;
  k.flange_pos = prev + R * (arm_.flange - prev0);
  k.tcp_R = R * tcp_rotation_in_flange();
  k.tcp_pos = prev + R * (tcp_at_zero() - prev0);
}

Mat67 ArmModel::jacobian(const Kinematics& k) const {
  Mat67 J;
  for (int i = 0; i < kJoints; ++i) {
    J.block<3, 1>(0, i) = k.axis[i].cross(k.tcp_pos - k.origin[i]);
    J.block<3, 1>(3, i) = k.axis[i];
  }
  return J;
}

Vec7 ArmModel::inverse_dynamics(const Kinematics& k, const Vec7& qd, const Vec7& qdd,
                                const Vec3& g_vec) const {
  // World-frame RNEA. a_o: acceleration of the current joint point; gravity as base acceleration.
  std::array<Vec3, kJoints> w, wd, ac;
  Vec3 w_prev = Vec3::Zero(), wd_prev = Vec3::Zero(), a_o = -g_vec;
  for (int i = 0; i < kJoints; ++i) {
    if (i > 0) {
      Vec3 d = k.origin[i] - k.origin[i - 1];
      a_o = a_o + wd_prev.cross(d) + w_prev.cross(w_prev.cross(d));
    }
    w[i] = w_prev + k.axis[i] * qd[i];
    wd[i] = wd_prev + k.axis[i] * qdd[i] + w_prev.cross(k.axis[i] * qd[i]);
    Vec3 r = k.com[i] - k.origin[i];
    ac[i] = a_o + wd[i].cross(r) + w[i].cross(w[i].cross(r));
    w_prev = w[i];
    wd_prev = wd[i];
  }
  Vec7 tau;
  Vec3 f_next = Vec3::Zero(), n_next = Vec3::Zero();
  for (int i = kJoints - 1; i >= 0; --i) {
    const LinkParams& L = dyn_[i];
    Mat3 I = k.R[i] * L.inertia * k.R[i].transpose();
    Vec3 F = L.mass * ac[i];
    Vec3 N = I * wd[i] + w[i].cross(I * w[i]);
    Vec3 n = N + n_next + (k.com[i] - k.origin[i]).cross(F);
    if (i < kJoints - 1) n += (k.origin[i + 1] - k.origin[i]).cross(f_next);
    f_next = F + f_next;
    n_next = n;
    tau[i] = k.axis[i].dot(n);
  }
  return tau;
}

Mat7 ArmModel::mass_matrix_rnea(const Kinematics& k) const {
  Mat7 M;
  for (int j = 0; j < kJoints; ++j) {
    M.col(j) = inverse_dynamics(k, Vec7::Zero(), Vec7::Unit(j), Vec3::Zero());
  }
  return M;
}

Mat7 ArmModel::mass_matrix(const Kinematics& k) const {
  // Composite rigid bodies: links i..7 accelerated by a unit qdd_i (world frame).
  Mat7 M;
  double mass = 0;
  Vec3 first = Vec3::Zero();       // sum m c
  Mat3 second = Mat3::Zero();      // inertia of links i..7 about the base origin
  for (int i = kJoints - 1; i >= 0; --i) {
    const LinkParams& L = dyn_[i];
    const Vec3& c = k.com[i];
    mass += L.mass;
    first += L.mass * c;
    second += k.R[i] * L.inertia * k.R[i].transpose() +
              L.mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    const Vec3 cc = first / mass;
    const Mat3 Ic = second - mass * (cc.squaredNorm() * Mat3::Identity() - cc * cc.transpose());
    const Vec3& z = k.axis[i];
    const Vec3 F = mass * z.cross(cc - k.origin[i]);
    const Vec3 N = Ic * z;
    for (int j = 0; j <= i; ++j) {
      M(j, i) = k.axis[j].dot(N + (cc - k.origin[j]).cross(F));
      M(i, j) = M(j, i);
    }
  }
  return M;
}

Vec7 ArmModel::gravity_torque(const Kinematics& k, const Vec3& g_vec) const {
  return inverse_dynamics(k, Vec7::Zero(), Vec7::Zero(), g_vec);
}

Vec3 rotation_error(const Eigen::Quaterniond& to, const Eigen::Quaterniond& from) {
  Eigen::Quaterniond e = to * from.conjugate();
  if (e.w() < 0) e.coeffs() = -e.coeffs();
  Vec3 v = e.vec();
  double s = v.norm();
  if (s < 1e-12) return 2.0 * v;
  return (2.0 * std::atan2(s, e.w()) / s) * v;
}

double ArmModel::inverse_kinematics(const Vec3& pos, const Eigen::Quaterniond& orient, const Vec7& q_seed,
                                    Vec7& q) const {
  q = q_seed;
  Kinematics k;
  double err = 0;
  for (int it = 0; it < 300; ++it) {
    kinematics(q, k);
    Vec6 e;
    e.head<3>() = pos - k.tcp_pos;
    e.tail<3>() = rotation_error(orient, Eigen::Quaterniond(k.tcp_R));
    err = e.head<3>().norm() + e.tail<3>().norm();
    Mat67 J = jacobian(k);
    const double lambda2 = 1e-4;
    Mat6 JJt = J * J.transpose() + lambda2 * Mat6::Identity();
    Vec7 dq = J.transpose() * JJt.ldlt().solve(e);
    // Redundancy: pull towards the seed in the null space.
    Mat7 Nproj = Mat7::Identity() - J.transpose() * JJt.ldlt().solve(J);
    if (it < 200) dq += Nproj * (0.1 * (q_seed - q));  // the last iterations converge freely
    q += dq;
    for (int i = 0; i < kJoints; ++i) q[i] = std::min(arm_.q_max[i], std::max(arm_.q_min[i], q[i]));
  }
  return err;
}

}  // namespace incontact::sim
