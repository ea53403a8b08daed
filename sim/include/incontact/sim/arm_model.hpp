// KUKA LWR 4+ rigid-body model: the one parameter table that both the ODE bodies and the
// emulated controller's dynamics (gravity, Coriolis, mass matrix) are built from
// (docs/simulator.md, "The arm" and "ODE settings").
//
// Frames: everything in the robot base frame. At q = 0 the arm stands straight up along +z
// and every link frame coincides with the base frame, so each link's centre of mass, inertia
// and joint axis are given in base coordinates at q = 0.
// TCP frame: origin at the tool-tip centre; axes are the flange axes turned 180 deg about the
// flange y axis, so with the tool pointing down (-z of base) the TCP orientation is the
// identity and the TCP z axis points from the tip back towards the flange.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace incontact::sim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat7 = Eigen::Matrix<double, 7, 7>;
using Mat67 = Eigen::Matrix<double, 6, 7>;

inline constexpr int kJoints = 7;

// One rigid link: mass, centre of mass (base frame at q = 0), inertia about the COM.
struct LinkParams {
  double mass = 0;
  Vec3 com = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
};

// A tool rigidly mounted on the flange through the F/T sensor (flange frame = base axes at q = 0,
// origin at the flange point).
struct ToolParams {
  double mass = 0.3;          // kg, sensor + tool, below the sensor's measuring plane
  double com_offset = 0.05;   // m along flange z
  double length = 0.12;       // m from the flange to the tip centre (the TCP)
  double tip_radius = 0.005;  // m, the spherical tip
  double radius = 0.02;       // m, the tool body treated as a cylinder for its inertia
};

struct ArmParams {
  std::array<Vec3, kJoints> joint_origin;  // a point on each joint axis, base frame, q = 0
  std::array<Vec3, kJoints> joint_axis;    // unit axes, base frame, q = 0
  Vec3 flange = Vec3::Zero();              // flange point at q = 0
  std::array<LinkParams, kJoints> links;   // link i is moved by joint i (no tool)
  Vec7 q_min, q_max;                        // rad
  Vec7 tau_max;                             // Nm
  Vec7 rotor_inertia;  // kg m^2 reflected rotor inertia, added to each link about its own axis

  // LWR 4+: kinematics, limits and identified masses (docs/simulator.md); inertias of solid
  // cylinders fitted to each link's size (the published inertias are not consistent).
  static ArmParams lwr4();
};

// Forward kinematics of every link at one configuration.
struct Kinematics {
  std::array<Mat3, kJoints> R;      // link orientations
  std::array<Vec3, kJoints> origin; // joint points (on the axes)
  std::array<Vec3, kJoints> axis;   // joint axes
  std::array<Vec3, kJoints> com;    // link centres of mass (link 7 includes the tool)
  Vec3 flange_pos = Vec3::Zero();
  Mat3 flange_R = Mat3::Identity();
  Vec3 tcp_pos = Vec3::Zero();
  Mat3 tcp_R = Mat3::Identity();
};

class ArmModel {
 public:
  ArmModel(const ArmParams& arm, const ToolParams& tool);

  const ArmParams& arm() const { return arm_; }
  const ToolParams& tool() const { return tool_; }
  // Link i's dynamic parameters incl. rotor inertia; link 7 is the composite link 7 + tool.
  const LinkParams& dynamic_link(int i) const { return dyn_[i]; }
  // Link i as an ODE body (incl. rotor inertia; link 7 without the tool).
  const LinkParams& body_link(int i) const { return body_[i]; }
  LinkParams tool_body() const;  // the tool alone, base frame at q = 0
  Vec3 tcp_at_zero() const;      // TCP point at q = 0
  static Mat3 tcp_rotation_in_flange();  // 180 deg about flange y

  void kinematics(const Vec7& q, Kinematics& k) const;
  // Geometric Jacobian at the TCP, base frame, rows [linear; angular].
  Mat67 jacobian(const Kinematics& k) const;
  // Inverse dynamics (recursive Newton-Euler): tau = M qdd + C qd + g, with gravity vector g_vec.
  Vec7 inverse_dynamics(const Kinematics& k, const Vec7& qd, const Vec7& qdd, const Vec3& g_vec) const;
  Mat7 mass_matrix(const Kinematics& k) const;       // composite rigid bodies, symmetric
  Mat7 mass_matrix_rnea(const Kinematics& k) const;  // column by column from inverse dynamics
  Vec7 gravity_torque(const Kinematics& k, const Vec3& g_vec) const;

  // Damped least-squares IK for the TCP pose, from q_seed, fixed iteration count
  // (deterministic); a weak pull towards q_seed resolves the redundancy. Returns the
  // remaining position error (m) + orientation error (rad).
  double inverse_kinematics(const Vec3& pos, const Eigen::Quaterniond& orient, const Vec7& q_seed, Vec7& q) const;

 private:
  ArmParams arm_;
  ToolParams tool_;
  std::array<LinkParams, kJoints> dyn_;
  std::array<LinkParams, kJoints> body_;
};

// Orientation error as a rotation vector (base frame) taking `from` to `to` the short way.
Vec3 rotation_error(const Eigen::Quaterniond& to, const Eigen::Quaterniond& from);

}  // namespace incontact::sim
