// The door handle's bodies: a lever on a hinge along -x with a preloaded return spring
// (HandleParams::return_torque), stops at 0 and stop_angle, the stop state; and the hand's
// hook (HookParams) on the tool.
#include "scene_bodies.hpp"

namespace incontact::sim {

namespace {

class HandleBodies final : public SceneBodies {
 public:
  HandleBodies(const HandleParams& handle, const HookParams& hook, double pad_radius)
      : h_(handle), hook_(hook), pad_radius_(pad_radius) {}

  void add_tool_geoms(dSpaceID space, const PlaceToolGeom& place, double tip_radius) const override {
    SceneBodies::add_tool_geoms(space, place, tip_radius);
    const double z = hook_.finger_z(pad_radius_);
    const Mat3 along_x = Eigen::AngleAxisd(0.5 * 3.14159265358979323846, Vec3::UnitY()).toRotationMatrix();
    place(dCreateCapsule(space, hook_.finger_radius, hook_.finger_to - hook_.finger_from),
          Vec3(0.5 * (hook_.finger_from + hook_.finger_to), 0, z), along_x);
    place(dCreateCapsule(space, hook_.web_radius, -z), Vec3(hook_.web_x, 0, 0.5 * z), Mat3::Identity());
  }

  void build(dWorldID world, dSpaceID space) override {
    // The lever's grip: a round bar along y (its diameter the lever's thickness).
    create_cylinder(world, space, h_.mass, 0.5 * h_.thickness, h_.length, 2, h_.hinge() + Vec3(0, 0.5 * h_.length, 0));
    joint_ = dJointCreateHinge(world, nullptr);
    dJointAttach(joint_, body_, nullptr);
    const Vec3 p = h_.hinge();
    dJointSetHingeAnchor(joint_, p.x(), p.y(), p.z());
    dJointSetHingeAxis(joint_, -1, 0, 0);
    dJointSetHingeParam(joint_, dParamLoStop, 0.0);
    dJointSetHingeParam(joint_, dParamHiStop, h_.stop_angle);
  }

  void apply_forces() const override {
    double a = dJointGetHingeAngle(joint_);
    double w = dJointGetHingeAngleRate(joint_);
    dJointAddHingeTorque(joint_, -(h_.return_torque(a) + h_.damping * w));
  }

  void update_state(SceneState& state) const override {
    double a = dJointGetHingeAngle(joint_);
    state.lever_angle = a;
    state.at_stop = a >= h_.stop_angle - h_.at_stop_tolerance;
    state.reached_stop = state.reached_stop || state.at_stop;
  }

 private:
  HandleParams h_;
  HookParams hook_;
  double pad_radius_;
};

}  // namespace

std::unique_ptr<SceneBodies> make_handle_bodies(const SceneConfig& scene) {
  return std::make_unique<HandleBodies>(scene.handle, scene.hook, scene.hand.tip_radius);
}

}  // namespace incontact::sim
