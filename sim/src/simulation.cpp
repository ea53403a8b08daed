#include "incontact/sim/simulation.hpp"

#include <ode/ode.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "incontact/quaternion.hpp"
#include "incontact/random.hpp"
#include "incontact/sim/text.hpp"
#include "scene_bodies.hpp"

namespace incontact::sim {

namespace {

constexpr int kMaxContactJoints = 16;
constexpr double kPositionServoTime = 0.005;  // s, joint position mode: the error closed per second / this
constexpr double kBrakeTorque = 1000.0;  // Nm per joint, far above the arm's gravity load
constexpr double kMaxJointSpeed = 10.0;  // rad/s; the LWR 4+ is far slower, beyond is a blow-up
constexpr double kMaxBodyDistance = 5.0;  // m from the base

void ensure_ode_initialised() {
  static bool done = false;
  if (!done) {
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
    done = true;
  }
}

Vec3 to_vec(const dReal* v) { return Vec3(v[0], v[1], v[2]); }

Mat3 to_mat(const dReal* r) {  // ODE dMatrix3: 3 rows of 4
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i * 4 + j];
  return m;
}

void set_body_pose(dBodyID b, const Vec3& p, const Mat3& R) {
  dMatrix3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = R(i, j);
    r[i * 4 + 3] = 0;
  }
  dBodySetPosition(b, p.x(), p.y(), p.z());
  dBodySetRotation(b, r);
  dBodySetLinearVel(b, 0, 0, 0);
  dBodySetAngularVel(b, 0, 0, 0);
}

void set_mass(dBodyID b, const LinkParams& l) {
  dMass m;
  dMassSetZero(&m);
  const Mat3& I = l.inertia;
  dMassSetParameters(&m, l.mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
  dBodySetMass(b, &m);
}

bool finite(const Vec6& v) { return v.allFinite(); }

}  // namespace

struct Simulation::Ode {
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  std::array<dBodyID, kJoints> link{};
  std::array<dJointID, kJoints> hinge{};
  dBodyID tool = nullptr;
  dJointID sensor = nullptr;
  dJointFeedback sensor_feedback{};
  std::array<dGeomID, 3> tool_geom{};  // the tip (pen tip / finger pad); the hand's hook finger and web
  int n_tool_geoms = 0;
  std::unique_ptr<SceneBodies> scene;  // the button's cap or the handle's lever
  std::array<dJointFeedback, kMaxContactJoints> contact_feedback{};
  std::array<dJointID, kMaxContactJoints> contact_joint{};
  int n_contacts = 0;
  ~Ode() {
    if (contacts) dJointGroupDestroy(contacts);
    if (space) dSpaceDestroy(space);  // destroys the geoms it holds
    if (world) dWorldDestroy(world);  // destroys bodies and joints
  }
};

Vec7 start_posture(const SceneConfig& scene) {
  ArmModel model(ArmParams::lwr4(), scene.tool());
  Vec7 seed;
  seed << 0.0, -0.56, 0.0, 1.54, 0.0, -1.05, 0.0;  // elbow up, arm in the x-z plane
  Vec7 q;
  model.inverse_kinematics(scene.start_tcp(), scene.start_orientation(), seed, q);
  return q;
}

Simulation::Simulation(const SimulationConfig& config)
    : config_(config), model_(ArmParams::lwr4(), config.scene.tool()), ode_(new Ode) {
  rng_state_ = config.seed;
  law_.settings = config.controller;
  law_.gravity = Vec3(0, 0, config.physics.gravity);
  ode_->scene = make_scene_bodies(config.scene);
  build();
}

Simulation::~Simulation() = default;

void Simulation::fail(const std::string& why) {
  if (error_.empty()) {
    std::ostringstream s;
    s << "simulation stopped at t = " << time_ << " s: " << why;
    error_ = s.str();
  }
}

void Simulation::build() {
  ensure_ode_initialised();
  dRandSetSeed(config_.physics.ode_seed);
  Ode& o = *ode_;
  o.world = dWorldCreate();
  dWorldSetGravity(o.world, 0, 0, config_.physics.gravity);
  o.space = dSimpleSpaceCreate(nullptr);
  o.contacts = dJointGroupCreate(0);
  const ArmParams& arm = model_.arm();

  // Build at q = 0 (hinge zero angles are taken here), then move to the start posture.
  for (int i = 0; i < kJoints; ++i) {
    o.link[i] = dBodyCreate(o.world);
    set_mass(o.link[i], model_.body_link(i));
    Vec3 c = model_.body_link(i).com;
    dBodySetPosition(o.link[i], c.x(), c.y(), c.z());
    o.hinge[i] = dJointCreateHinge(o.world, nullptr);
    dJointAttach(o.hinge[i], o.link[i], i == 0 ? nullptr : o.link[i - 1]);
    const Vec3& a = arm.joint_origin[i];
    const Vec3& ax = arm.joint_axis[i];
    dJointSetHingeAnchor(o.hinge[i], a.x(), a.y(), a.z());
    dJointSetHingeAxis(o.hinge[i], ax.x(), ax.y(), ax.z());
    dJointSetHingeParam(o.hinge[i], dParamLoStop, arm.q_min[i]);
    dJointSetHingeParam(o.hinge[i], dParamHiStop, arm.q_max[i]);
  }
  const LinkParams tool = model_.tool_body();
  flange_from_tool_com_ = arm.flange - tool.com;
  tcp_from_tool_com_ = model_.tcp_at_zero() - tool.com;
  o.tool = dBodyCreate(o.world);
  set_mass(o.tool, tool);
  dBodySetPosition(o.tool, tool.com.x(), tool.com.y(), tool.com.z());
  o.sensor = dJointCreateFixed(o.world, nullptr);
  dJointAttach(o.sensor, o.tool, o.link[kJoints - 1]);
  dJointSetFixed(o.sensor);
  dJointSetFeedback(o.sensor, &o.sensor_feedback);
  // Tool geoms, placed in the TCP frame (the body frame at q = 0 is the flange frame).
  const double tip_radius = config_.scene.tool().tip_radius;
  auto add_tool_geom = [&](dGeomID g, const Vec3& p_tcp, const Mat3& R_tcp) {
    const Mat3 Rf = ArmModel::tcp_rotation_in_flange();
    const Vec3 p = tcp_from_tool_com_ + Rf * p_tcp;
    const Mat3 R = Rf * R_tcp;
    dMatrix3 r;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) r[i * 4 + j] = R(i, j);
      r[i * 4 + 3] = 0;
    }
    dGeomSetBody(g, o.tool);
    dGeomSetOffsetPosition(g, p.x(), p.y(), p.z());
    dGeomSetOffsetRotation(g, r);
    o.tool_geom[o.n_tool_geoms++] = g;
  };
  o.scene->add_tool_geoms(o.space, add_tool_geom, tip_radius);
  o.scene->build(o.world, o.space);

  // Move the arm to the scene's start posture.
  law_.q_rest = start_posture(config_.scene);
  model_.kinematics(law_.q_rest, arm_.kin);
  for (int i = 0; i < kJoints; ++i) {
    Vec3 c = arm_.kin.origin[i] + arm_.kin.R[i] * (model_.body_link(i).com - arm.joint_origin[i]);
    set_body_pose(o.link[i], c, arm_.kin.R[i]);
  }
  set_body_pose(o.tool, arm_.kin.flange_pos + arm_.kin.flange_R * (tool.com - arm.flange), arm_.kin.flange_R);
  read_joint_state();
  for (int i = 0; i < kJoints; ++i) {
    if (std::abs(arm_.q[i] - law_.q_rest[i]) > 1e-9) {
      fail(sim::text("internal: hinge %d reads %g rad after placement", i + 1, arm_.q[i]));
      return;
    }
  }
  cmd_.pose = tcp_pose();
  set_gravity_compensation();
  // The sensor reads the tool at rest until the first step.
  const Vec3 weight_s = arm_.kin.flange_R.transpose() * Vec3(0, 0, tool.mass * config_.physics.gravity);
  ft_raw_.head<3>() = weight_s;
  ft_raw_.tail<3>() = Vec3(0, 0, model_.tool().com_offset).cross(weight_s);
  ft_raw_ += config_.sensor.bias;

  for (int g = 0; g < o.n_tool_geoms; ++g) {
    dContactGeom probe[8];
    int n = dCollide(o.tool_geom[g], o.scene->geom(), 8, probe, sizeof(dContactGeom));
    for (int i = 0; i < n; ++i) {
      if (probe[i].depth > 0) {
        fail(std::string("initial interpenetration: the tool ") + (g == 0 ? "tip" : "hook") + " penetrates the " +
             scene_name(config_.scene.kind) + " by " + sim::text("%.3g mm", probe[i].depth * 1e3));
        return;
      }
    }
  }
}

void Simulation::read_joint_state() {
  for (int i = 0; i < kJoints; ++i) {
    arm_.q[i] = dJointGetHingeAngle(ode_->hinge[i]);
    arm_.qd[i] = dJointGetHingeAngleRate(ode_->hinge[i]);
  }
  model_.kinematics(arm_.q, arm_.kin);
}

bool Simulation::check_state() {
  for (int i = 0; i < kJoints; ++i) {
    if (!std::isfinite(arm_.q[i]) || !std::isfinite(arm_.qd[i])) {
      fail(sim::text("blow-up: joint %d state is not finite", i + 1));
      return false;
    }
    if (std::abs(arm_.qd[i]) > kMaxJointSpeed) {
      fail(sim::text("blow-up: joint %d speed %.3g rad/s exceeds %g rad/s", i + 1, arm_.qd[i], kMaxJointSpeed));
      return false;
    }
  }
  const dBodyID bodies[] = {ode_->link[0], ode_->link[1], ode_->link[2], ode_->link[3], ode_->link[4],
                            ode_->link[5], ode_->link[6], ode_->tool, ode_->scene->body()};
  for (dBodyID b : bodies) {
    Vec3 p = to_vec(dBodyGetPosition(b));
    Vec3 v = to_vec(dBodyGetLinearVel(b));
    Vec3 w = to_vec(dBodyGetAngularVel(b));
    if (!p.allFinite() || !v.allFinite() || !w.allFinite() || p.norm() > kMaxBodyDistance ||
        v.norm() > 20.0 || w.norm() > 50.0) {
      fail("blow-up: a body left the bounded state (position, velocity or spin)");
      return false;
    }
  }
  return true;
}

bool Simulation::set_joint_command(ControlMode mode, const JointCommand& c) {
  if (!ok()) return false;
  if (!c.q.allFinite() || !c.torque.allFinite() || !c.stiffness.allFinite() || !c.damping.allFinite()) {
    fail("bad joint command: a value is not finite (NaN or infinity)");
    return false;
  }
  const ArmParams& arm = model_.arm();
  for (int i = 0; i < kJoints; ++i) {
    if (c.q[i] < arm.q_min[i] || c.q[i] > arm.q_max[i] || c.stiffness[i] < 0 ||
        c.stiffness[i] > port::lwr4::kJointStiffnessMax || c.damping[i] < 0 ||
        c.damping[i] > config_.limits.max_damping || std::abs(c.torque[i]) > arm.tau_max[i]) {
      fail(sim::text("bad joint command: joint %d q %.6g, stiffness %.6g, damping %.6g, torque %.6g out of range", i + 1, c.q[i],
               c.stiffness[i], c.damping[i], c.torque[i]));
      return false;
    }
  }
  if (mode == ControlMode::cart_impedance) {
    fail("bad joint command: not a joint mode");
    return false;
  }
  mode_ = mode;
  joint_cmd_ = c;
  return true;
}

bool Simulation::set_command(const Pose<double>& pose, const Vec6& wrench, const Vec6& stiffness,
                             const Vec6& damping) {
  if (!ok()) return false;
  if (mode_ == ControlMode::joint_position && !brakes_) {
    for (int i = 0; i < kJoints; ++i) dJointSetHingeParam(ode_->hinge[i], dParamFMax, 0);  // the servo off
  }
  mode_ = ControlMode::cart_impedance;
  const CommandLimits& L = config_.limits;
  if (!pose.position.allFinite() || !pose.orientation.allFinite() || !finite(wrench) ||
      !finite(stiffness) || !finite(damping)) {
    fail("bad command: a value is not finite (NaN or infinity)");
    return false;
  }
  double qn = pose.orientation.norm();
  if (qn < 0.9 || qn > 1.1) {
    fail(sim::text("bad command: quaternion norm %.6g is not close to 1", qn));
    return false;
  }
  for (int i = 0; i < 3; ++i) {
    if (std::abs(pose.position[i]) > L.max_position) {
      fail(sim::text("bad command: position %.6g m out of range +-%g m", pose.position[i], L.max_position));
      return false;
    }
    if (stiffness[i] < 0 || stiffness[i] > L.max_translational_stiffness ||
        stiffness[i + 3] < 0 || stiffness[i + 3] > L.max_rotational_stiffness) {
      fail(sim::text("bad command: stiffness %.6g / %.6g out of range [0, %g] N/m, [0, %g] Nm/rad",
               stiffness[i], stiffness[i + 3], L.max_translational_stiffness, L.max_rotational_stiffness));
      return false;
    }
    if (std::abs(wrench[i]) > L.max_force || std::abs(wrench[i + 3]) > L.max_torque) {
      fail(sim::text("bad command: feed-forward wrench %.6g N / %.6g Nm out of range", wrench[i], wrench[i + 3]));
      return false;
    }
  }
  for (int i = 0; i < 6; ++i) {
    if (damping[i] < 0 || damping[i] > L.max_damping) {
      fail(sim::text("bad command: damping ratio %.6g out of range [0, %g]", damping[i], L.max_damping));
      return false;
    }
  }
  cmd_.pose.position = pose.position;
  cmd_.pose.orientation = pose.orientation / qn;
  cmd_.wrench = wrench;
  cmd_.stiffness = stiffness;
  cmd_.damping = damping;
  return true;
}

void Simulation::set_gravity_compensation() {
  cmd_.pose = tcp_pose();
  cmd_.wrench.setZero();
  cmd_.stiffness.setZero();
  cmd_.damping.setZero();
}

void Simulation::set_brakes(bool engaged) {
  brakes_ = engaged;
  for (int i = 0; i < kJoints; ++i) {
    dJointSetHingeParam(ode_->hinge[i], dParamVel, 0);
    dJointSetHingeParam(ode_->hinge[i], dParamFMax, engaged ? kBrakeTorque : 0);
  }
}

void Simulation::set_hand_wrench(const Vec6& wrench_at_tcp) { hand_wrench_ = wrench_at_tcp; }

Pose<double> Simulation::tcp_pose() const {
  Pose<double> p;
  p.position = arm_.kin.tcp_pos;
  Eigen::Quaterniond q(arm_.kin.tcp_R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // the qw >= 0 hemisphere
  p.orientation = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  return p;
}

Vec6 Simulation::tcp_twist() const { return jacobian() * arm_.qd; }
Mat67 Simulation::jacobian() const { return model_.jacobian(arm_.kin); }
Mat7 Simulation::mass_matrix() const { return model_.mass_matrix(arm_.kin); }
Vec7 Simulation::gravity_torque() const {
  return model_.gravity_torque(arm_.kin, Vec3(0, 0, config_.physics.gravity));
}

Vec7 Simulation::external_torque() const {
  Mat67 J = jacobian();
  Mat67 Jf = J;  // flange Jacobian: linear part about the flange point
  for (int i = 0; i < kJoints; ++i) {
    Jf.block<3, 1>(0, i) = arm_.kin.axis[i].cross(arm_.kin.flange_pos - arm_.kin.origin[i]);
  }
  Vec6 hand_at_flange;
  hand_at_flange.head<3>() = hand_wrench_.head<3>();
  hand_at_flange.tail<3>() =
      hand_wrench_.tail<3>() + (arm_.kin.tcp_pos - arm_.kin.flange_pos).cross(Vec3(hand_wrench_.head<3>()));
  return J.transpose() * contact_wrench_on_tool_ + Jf.transpose() * hand_at_flange;
}

void Simulation::apply_controller() {
  if (mode_ == ControlMode::cart_impedance) {
    const KrcLawResult r = krc_law(model_, law_, arm_, cmd_.pose, cmd_.wrench, cmd_.stiffness, cmd_.damping);
    tau_cmd_ = r.tau;
    if (r.error) fail(r.error);
    return;
  }
  const JointCommand& c = joint_cmd_;
  if (mode_ == ControlMode::joint_impedance) {
    tau_cmd_ = joint_impedance_law(model_, law_, arm_, c.q, c.torque, c.stiffness, c.damping).tau;
    return;
  }
  // Joint position: the compensation as torque, the servo as a velocity-level motor.
  tau_cmd_ = joint_impedance_law(model_, law_, arm_, arm_.q, Vec7::Zero(), Vec7::Zero(), Vec7::Zero()).tau;
  const ArmParams& arm = model_.arm();
  for (int i = 0; i < kJoints; ++i) {
    const double v = (c.q[i] - arm_.q[i]) / kPositionServoTime;
    const double v_max = port::lwr4::kJointSpeedMaxDeg[i] * kRadiansPerDegree;
    dJointSetHingeParam(ode_->hinge[i], dParamVel, std::min(v_max, std::max(-v_max, v)));
    dJointSetHingeParam(ode_->hinge[i], dParamFMax, arm.tau_max[i]);
  }
}

void Simulation::collide() {
  Ode& o = *ode_;
  o.n_contacts = 0;
  const SceneConfig& sc = config_.scene;
  const double h = config_.physics.dt;
  const int max = std::min(8, config_.physics.max_contacts);
  for (int g = 0; g < o.n_tool_geoms; ++g) {  // the only pairs that can touch: tool geoms x part
    dContact contact[8];
    int n = dCollide(o.tool_geom[g], o.scene->geom(), max, &contact[0].geom, sizeof(dContact));
    for (int i = 0; i < n && o.n_contacts < kMaxContactJoints; ++i) {
      dContact& ct = contact[i];
      ct.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      ct.surface.mu = sc.friction;
      ct.surface.soft_erp = h * sc.contact_kp / (h * sc.contact_kp + sc.contact_kd);
      ct.surface.soft_cfm = 1.0 / (h * sc.contact_kp + sc.contact_kd);
      dJointID j = dJointCreateContact(o.world, o.contacts, &ct);
      dJointAttach(j, dGeomGetBody(ct.geom.g1), dGeomGetBody(ct.geom.g2));
      dJointSetFeedback(j, &o.contact_feedback[o.n_contacts]);
      o.contact_joint[o.n_contacts] = j;
      ++o.n_contacts;
    }
  }
}

void Simulation::read_feedback() {
  Ode& o = *ode_;
  const Vec3 tool_com = to_vec(dBodyGetPosition(o.tool));
  const Mat3 Rs = to_mat(dBodyGetRotation(o.tool));
  const Vec3 flange = tool_com + Rs * flange_from_tool_com_;
  const Vec3 tcp = tool_com + Rs * tcp_from_tool_com_;

  // Contacts: the force each contact joint applies on the tool.
  contact_force_sum_.setZero();
  Vec3 torque_tcp = Vec3::Zero();
  for (int i = 0; i < o.n_contacts; ++i) {
    const dJointFeedback& fb = o.contact_feedback[i];
    bool tool_first = dJointGetBody(o.contact_joint[i], 0) == o.tool;
    Vec3 f = to_vec(tool_first ? fb.f1 : fb.f2);
    Vec3 t = to_vec(tool_first ? fb.t1 : fb.t2);
    contact_force_sum_ += f;
    torque_tcp += t + (tool_com - tcp).cross(f);
  }
  contact_count_ = o.n_contacts;
  contact_wrench_on_tool_.head<3>() = contact_force_sum_;
  contact_wrench_on_tool_.tail<3>() = torque_tcp;

  // Sensor: the tool's load on the flange = minus the joint's wrench on the tool, about the flange.
  const dJointFeedback& fb = o.sensor_feedback;
  Vec3 f1 = to_vec(fb.f1);
  Vec3 t1 = to_vec(fb.t1) + (tool_com - flange).cross(f1);
  Random rng(rng_state_);
  Vec6 raw;
  raw.head<3>() = Rs.transpose() * (-f1);
  raw.tail<3>() = Rs.transpose() * (-t1);
  const SensorSettings& ss = config_.sensor;
  for (int i = 0; i < 6; ++i) {
    double sigma = i < 3 ? ss.force_noise : ss.torque_noise;
    if (sigma > 0) raw[i] += sigma * rng.normal();
  }
  // The slow bias drift: an Ornstein-Uhlenbeck step per axis.
  const double h = config_.physics.dt;
  for (int i = 0; i < 6; ++i) {
    const double sd = i < 3 ? ss.force_drift : ss.torque_drift;
    if (sd > 0) drift_[i] += -drift_[i] * h / ss.drift_time + sd * std::sqrt(2.0 * h / ss.drift_time) * rng.normal();
  }
  rng_state_ = rng.next();
  ft_raw_ = raw + ss.bias + drift_;
}

Vec6 Simulation::ft_compensated() const {
  const Mat3 Rs = to_mat(dBodyGetRotation(ode_->tool));
  const double m = model_.tool().mass;
  Vec3 weight_s = Rs.transpose() * Vec3(0, 0, m * config_.physics.gravity);
  Vec3 com_s(0, 0, model_.tool().com_offset);
  Vec6 w;
  w.head<3>() = ft_raw_.head<3>() - weight_s;
  w.tail<3>() = ft_raw_.tail<3>() - com_s.cross(weight_s);
  return w;
}

Vec6 Simulation::tool_wrench() const {
  const Mat3 Rs = to_mat(dBodyGetRotation(ode_->tool));
  const Vec6 c = ft_compensated();
  const Vec3 f_env_on_tool = Rs * c.head<3>();
  const Vec3 tcp_from_flange = Rs * Vec3(0, 0, model_.tool().length);
  const Vec3 t_tcp = Rs * c.tail<3>() - tcp_from_flange.cross(f_env_on_tool);
  Vec6 w;
  w.head<3>() = -f_env_on_tool;
  w.tail<3>() = -t_tcp;
  return w;
}

bool Simulation::step() {
  if (!ok()) return false;  // the state was checked after the last step (and is valid after build)
  Ode& o = *ode_;
  if (brakes_) {
    tau_cmd_.setZero();
  } else {
    apply_controller();
  }
  if (!tau_cmd_.allFinite()) {
    fail("blow-up: the controller torque is not finite");
    return false;
  }
  for (int i = 0; i < kJoints; ++i) dJointAddHingeTorque(o.hinge[i], tau_cmd_[i]);
  if (hand_wrench_.squaredNorm() > 0) {
    Vec3 F = hand_wrench_.head<3>();
    Vec3 T = hand_wrench_.tail<3>() + (arm_.kin.tcp_pos - arm_.kin.flange_pos).cross(F);
    dBodyAddForceAtPos(o.link[kJoints - 1], F.x(), F.y(), F.z(), arm_.kin.flange_pos.x(),
                       arm_.kin.flange_pos.y(), arm_.kin.flange_pos.z());
    dBodyAddTorque(o.link[kJoints - 1], T.x(), T.y(), T.z());
  }
  o.scene->apply_forces();
  collide();
  dWorldStep(o.world, config_.physics.dt);
  read_feedback();
  dJointGroupEmpty(o.contacts);
  ++steps_;
  time_ = static_cast<double>(steps_) * config_.physics.dt;
  read_joint_state();
  o.scene->update_state(scene_);
  return check_state();
}

}  // namespace incontact::sim
