// The simulated robot: an LWR 4+ in ODE under an emulated KRC Cartesian impedance controller
// (eq. 14), an F/T sensor between flange and tool, and a scene (button or door handle).
//
// Use: create a fresh Simulation per run (this is what makes runs bitwise reproducible), then
//   sim.set_command(pose, wrench, stiffness, damping);   // e.g. every 10 steps (100 Hz)
//   for (int i = 0; i < 10; ++i) if (!sim.step()) { report(sim.error()); break; }
// The command is held until changed. Every quantity is in the robot base frame unless named
// "sensor"; forces follow the project convention: f is the wrench the TOOL EXERTS ON THE
// ENVIRONMENT (pressing a button down gives fz < 0), see docs/simulator.md.
//
// Errors never abort: a bad command (NaN, out of range), a blown-up state (non-finite or
// out-of-bounds joint state, positions or torques) or an initial interpenetration of the
// scene puts the simulation in an error state; step() then returns false and error() says why.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "incontact/sim/arm_model.hpp"
#include "incontact/sim/krc_law.hpp"
#include "incontact/sim/scene.hpp"
#include "incontact/port/lwr4.hpp"
#include "incontact/types.hpp"

namespace incontact::sim {

struct PhysicsSettings {
  double dt = 0.001;  // s, one dWorldStep (exact Dantzig solver, docs/simulator.md)
  double gravity = -9.81;
  int max_contacts = 4;  // per geom pair
  std::uint32_t ode_seed = 1;  // dRandSetSeed
};

// F/T sensor noise (seeded Gaussian per sample) and a constant bias, in the sensor frame.
struct SensorSettings {
  double force_noise = 0.0;   // N, standard deviation
  double torque_noise = 0.0;  // Nm
  Vec6 bias = Vec6::Zero();
  // Slow bias drift (a tared sensor wanders): an Ornstein-Uhlenbeck process per axis, zero at
  // the start, stationary standard deviation force_drift (N) / torque_drift (Nm), time constant
  // drift_time (s).
  double force_drift = 0.0;
  double torque_drift = 0.0;
  double drift_time = 5.0;
};

// Command range the emulated KRC accepts (out of range -> error, like a KRC safety stop): the
// LWR 4+'s maxima (port/lwr4.hpp).
struct CommandLimits {
  double max_position = 2.0;  // m, |x| per axis
  double max_translational_stiffness = port::lwr4::kTranslationalStiffnessMax;  // N/m
  double max_rotational_stiffness = port::lwr4::kRotationalStiffnessMax;        // Nm/rad
  double max_damping = port::lwr4::kDampingMax;                                 // normalised ratio
  double max_force = port::lwr4::kForceMax;                                     // N per axis
  double max_torque = port::lwr4::kTorqueMax;                                   // Nm per axis
};

struct SimulationConfig {
  SceneConfig scene;
  PhysicsSettings physics;
  ControllerSettings controller;
  SensorSettings sensor;
  CommandLimits limits;
  std::uint64_t seed = 1;  // sensor noise
};

// The KRC's joint control modes beside Cartesian impedance (eq. 14): joint impedance
// (strategy 30, krc_law.hpp) and joint position (strategy 10: a stiff servo, ODE's hinge motor
// driving each joint towards q within kPositionServoTime, up to its torque limit, over the
// gravity compensation).
enum class ControlMode : std::uint8_t { cart_impedance, joint_impedance, joint_position };

struct JointCommand {
  Vec7 q = Vec7::Zero();          // rad
  Vec7 torque = Vec7::Zero();     // Nm, feed-forward (joint impedance)
  Vec7 stiffness = Vec7::Zero();  // Nm/rad (joint impedance)
  Vec7 damping = Vec7::Zero();    // normalised ratios (joint impedance)
};

struct Command {
  Pose<double> pose;        // TCP pose, base frame, quaternion w first
  Vec6 wrench = Vec6::Zero();     // feed-forward F_cmd [force; torque], base frame (tool on env)
  Vec6 stiffness = Vec6::Zero();  // N/m x3, Nm/rad x3, per base axis
  Vec6 damping = Vec6::Zero();    // normalised ratios zeta
};

struct SceneState {
  double button_travel = 0;  // m, >= 0 pressed
  bool clicked = false;      // currently past the click (until released)
  int click_count = 0;       // clicks since the start
  double lever_angle = 0;    // rad, >= 0 turned down
  bool at_stop = false;      // lever at its stop now
  bool reached_stop = false; // lever has been at its stop since the start
};

class Simulation {
 public:
  explicit Simulation(const SimulationConfig& config);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Holds this command until the next call. Returns false (error state) if it is not finite or
  // out of range; the quaternion is normalised (norm must be within 10% of 1).
  bool set_command(const Pose<double>& pose, const Vec6& wrench, const Vec6& stiffness,
                   const Vec6& damping);
  bool set_command(const Command& c) { return set_command(c.pose, c.wrench, c.stiffness, c.damping); }
  // A joint mode's command, held until the next set_command or set_joint_command; false
  // (error state) if not finite, q outside the joint limits, or a gain or torque out of range.
  bool set_joint_command(ControlMode mode, const JointCommand& c);
  ControlMode control_mode() const { return mode_; }
  const JointCommand& joint_command() const { return joint_cmd_; }
  // Gravity-compensation mode (teaching): zero stiffness and damping, no feed-forward.
  void set_gravity_compensation();
  // Drives off: every joint's brake holds it at rest (an ODE hinge motor at zero speed, up to
  // kBrakeTorque), the controller applies no torque; off again: the controller drives.
  void set_brakes(bool engaged);
  bool brakes() const { return brakes_; }
  // An external wrench applied by a (simulated) hand on the flange body, given as force and
  // torque about the TCP, base frame. Held until changed. Used by the demonstrator.
  void set_hand_wrench(const Vec6& wrench_at_tcp);

  bool step();             // one physics step; false when in the error state
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  double time() const { return time_; }
  long steps() const { return steps_; }
  double dt() const { return config_.physics.dt; }
  const SimulationConfig& config() const { return config_; }
  const ArmModel& model() const { return model_; }

  const Vec7& q() const { return arm_.q; }
  const Vec7& qd() const { return arm_.qd; }
  Pose<double> tcp_pose() const;       // measured (forward kinematics of the joint angles)
  Vec6 tcp_twist() const;              // J qd
  const Command& command() const { return cmd_; }
  const Kinematics& kinematics() const { return arm_.kin; }
  Mat67 jacobian() const;
  Mat7 mass_matrix() const;
  Vec7 gravity_torque() const;
  const Vec7& commanded_torque() const { return tau_cmd_; }  // after saturation, last step
  const Vec7& measured_torque() const { return tau_cmd_; }   // ideal joint torque sensors
  // External joint torque, ideal estimate J_tcp^T w_contact + J_flange^T w_hand (KRC's
  // estimate with a perfect model), and the TCP wrench the environment exerts on the tool.
  Vec7 external_torque() const;
  Vec6 external_wrench_on_tool() const { return contact_wrench_on_tool_; }

  // F/T sensor. raw: the wrench the tool exerts on the flange through the sensor, about the
  // sensor origin (flange point), sensor (flange) frame, with tool weight, bias and noise.
  const Vec6& ft_raw() const { return ft_raw_; }
  // Tool weight removed (the environment's wrench on the tool), sensor frame.
  Vec6 ft_compensated() const;
  // Project convention: wrench the tool exerts on the environment, base frame, torque about
  // the TCP. This is what demonstrations record as f (and t).
  Vec6 tool_wrench() const;
  // Ground truth: sum of the contact forces on the tool (base frame, from contact feedback).
  const Vec3& contact_force_on_tool() const { return contact_force_sum_; }
  int contact_count() const { return contact_count_; }

  const SceneState& scene_state() const { return scene_; }

 private:
  struct Ode;
  void fail(const std::string& why);
  void read_joint_state();
  bool check_state();
  void build();
  void apply_controller();
  void collide();
  void read_feedback();

  SimulationConfig config_;
  ArmModel model_;
  std::unique_ptr<Ode> ode_;
  std::string error_;
  double time_ = 0;
  long steps_ = 0;
  ArmState arm_;
  KrcLawParams law_;
  Vec3 flange_from_tool_com_ = Vec3::Zero(), tcp_from_tool_com_ = Vec3::Zero();  // q = 0 offsets
  Command cmd_;
  Vec6 hand_wrench_ = Vec6::Zero();
  bool brakes_ = false;
  ControlMode mode_ = ControlMode::cart_impedance;
  JointCommand joint_cmd_;
  Vec7 tau_cmd_ = Vec7::Zero();
  Vec6 ft_raw_ = Vec6::Zero();
  Vec6 contact_wrench_on_tool_ = Vec6::Zero();
  Vec3 contact_force_sum_ = Vec3::Zero();
  int contact_count_ = 0;
  SceneState scene_;
  std::uint64_t rng_state_ = 0;
  Vec6 drift_ = Vec6::Zero();  // the F/T sensor's bias drift
};

// The start posture of a scene (IK of start_tcp with the tool pointing down); the same for
// every run of that scene.
Vec7 start_posture(const SceneConfig& scene);

}  // namespace incontact::sim
