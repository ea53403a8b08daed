// Scene configuration: every scene parameter in one documented place (docs/simulator.md).
// Units: m, kg, N, Nm, rad, s. Positions in the robot base frame.
#pragma once

#include <limits>
#include <string>

#include <string>

#include "incontact/sim/arm_model.hpp"

namespace incontact::sim {

enum class SceneKind { button, handle };

// A push button on a slider along -z (travel s >= 0 downwards). Net spring force on the cap
// (its weight is compensated, so this curve is the force that must be applied):
//   s in [0, click_travel):               preload + stiffness * s        (rises to click_force)
//   s in [click_travel, snap_end_travel): falls linearly to snap_force    (the snap-through)
//   s in [snap_end_travel, stop_travel]:  snap_force + stiffness * (s - snap_end_travel)
// and a joint stop at stop_travel. `clicked` turns on when s passes click_travel and off again
// when s falls below release_travel.
struct ButtonParams {
  Vec3 cap_top = Vec3(0.55, 0.0, 0.20);  // centre of the cap's top surface at rest (no offset)
  double z_offset = 0.0;   // m, moves the whole button along z (the paper moves it +-2 cm)
  double cap_radius = 0.015;  // m, a round cap (a cylinder along z)
  double cap_height = 0.012;
  double cap_mass = 0.03;
  double preload = 3.0;          // N at s = 0
  double stiffness = 1000.0;     // N/m
  double click_travel = 0.012;   // m: click_force = preload + stiffness * click_travel = 15 N
  double snap_end_travel = 0.013;
  double snap_force = 9.0;       // N right after the snap
  double stop_travel = 0.015;    // m, hard stop
  double release_travel = 0.003;
  double damping = 2.0;          // N s/m, viscous
  double click_force() const { return preload + stiffness * click_travel; }
  double spring_force(double s) const;  // the curve above
  Vec3 top() const { return cap_top + Vec3(0, 0, z_offset); }
};

// A door-handle lever on a hinge along -x (angle >= 0 turns the free end down), resting on a
// stop at 0 with a preloaded return spring, turning to a stop at stop_angle. The lever's weight
// is compensated.
struct HandleParams {
  Vec3 pivot = Vec3(0.52, -0.08, 0.30);  // hinge point; the lever extends along +y
  double z_offset = 0.0;
  double length = 0.13;     // m
  double width = 0.02;      // m (x)
  double thickness = 0.02;  // m (z)
  double mass = 0.2;
  double grip = 0.10;       // m from the pivot to where the finger pushes
  double preload = 0.6;     // Nm at angle 0
  double stiffness = 1.5;   // Nm/rad
  double damping = 0.01;    // Nm s/rad
  double stop_angle = 0.6981317007977318;  // 40 deg
  double at_stop_tolerance = 0.008726646259971648;  // 0.5 deg
  double return_torque(double angle) const { return preload + stiffness * angle; }
  Vec3 hinge() const { return pivot + Vec3(0, 0, z_offset); }
};

// The hand's hook (the handle tool, besides its finger pad at the TCP): a finger that goes
// under the lever, joined to the hand by a web beside it, a C-shaped jaw open towards +x of the
// TCP frame (the lever's width direction). The hand slides the jaw over the lever along +x,
// then the pad turns the lever down and the finger lifts it back: both by contact.
// Positions in the TCP frame (base axes when the tool points down), m.
struct HookParams {
  double jaw = 0.024;            // from the pad's bottom to the finger's top: lever + 4 mm
  double finger_radius = 0.004;  // a capsule along x
  double finger_from = -0.015;   // x of the capsule's axis ends: from the web to
  double finger_to = 0.006;      //   under the lever's far half
  double web_x = -0.018;         // a capsule along z beside the lever (its side is at -0.01)
  double web_radius = 0.003;
  double finger_z(double pad_radius) const { return -(pad_radius + jaw + finger_radius); }
};

struct SceneConfig;

// Scene parameters a reproduction can be tried on that the demonstrations did not see (the
// options of incontact teach, experiment and campaign; docs/simulator.md, "Scene options").
// NaN keeps the scene's value.
struct SceneChanges {
  double button_offset = 0;  // m, added to the button's height (every condition's)
  double click_force = std::numeric_limits<double>::quiet_NaN();       // N: the click travel follows
  double button_stiffness = std::numeric_limits<double>::quiet_NaN();  // N/m of the spring
  double button_travel = std::numeric_limits<double>::quiet_NaN();     // m to the hard stop
  double lever_torque = std::numeric_limits<double>::quiet_NaN();      // Nm, the return spring's preload
  double lever_stop = std::numeric_limits<double>::quiet_NaN();        // rad, the stop angle
  // Applies the changes; false with a message when the result is not a working scene.
  bool apply(SceneConfig& scene, std::string& error) const;
};

struct SceneConfig {
  SceneKind kind = SceneKind::button;
  ButtonParams button;
  HandleParams handle;
  ToolParams pen;   // the button tool: a pen with a soft tip
  ToolParams hand = ToolParams{0.5, 0.06, 0.14, 0.012, 0.03};  // the handle tool: a fixed-finger hand
  HookParams hook;  // the hand's hook (handle scene only)
  double start_height = 0.05;  // m, the start TCP is this far above the nominal contact point
  // rad: the start TCP turned about its own z axis, the tool's axis (0: the TCP frame is the
  // base frame, tool pointing down). The tools are round about that axis, so only the frame
  // the KRC reports in turns (the FRI frame test, tests/port/test_end_to_end.cpp).
  double tool_yaw = 0;
  // Contact of the tool tip: the pen's soft tip 2e4 N/m, 150 N s/m (1 mm per 20 N); the
  // handle scene's finger pad 2e5 N/m, 400 N s/m (docs/simulator.md).
  double contact_kp = 2e4;
  double contact_kd = 150.0;
  double friction = 0.5;

  static SceneConfig button_scene(double z_offset = 0.0);
  static SceneConfig handle_scene();
  const ToolParams& tool() const { return kind == SceneKind::button ? pen : hand; }
  // The nominal contact TCP (tip centre touching the cap top / the lever's grip at rest) and
  // the start TCP above it, for the nominal (not offset) scene.
  Vec3 nominal_contact_tcp() const;
  Vec3 start_tcp() const { return nominal_contact_tcp() + Vec3(0, 0, start_height); }
  Eigen::Quaterniond start_orientation() const { return Eigen::Quaterniond(Eigen::AngleAxisd(tool_yaw, Vec3::UnitZ())); }
};

bool parse_scene_kind(const std::string& name, SceneKind& kind);
const char* scene_name(SceneKind kind);

}  // namespace incontact::sim
