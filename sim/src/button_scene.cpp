// The push button's bodies: a cap on a slider along -z, the click spring curve
// (ButtonParams::spring_force), a stop at stop_travel, the click state.
#include "scene_bodies.hpp"

namespace incontact::sim {

namespace {

constexpr double kPenShaft = 0.02;  // m, the pen's straight part above its round tip

class ButtonBodies final : public SceneBodies {
 public:
  explicit ButtonBodies(const ButtonParams& button) : b_(button) {}

  // The pen: a capsule along the tool axis whose lower hemisphere is centred at the TCP.
  void add_tool_geoms(dSpaceID space, const PlaceToolGeom& place, double tip_radius) const override {
    place(dCreateCapsule(space, tip_radius, kPenShaft), Vec3(0, 0, 0.5 * kPenShaft), Mat3::Identity());
  }

  void build(dWorldID world, dSpaceID space) override {
    create_cylinder(world, space, b_.cap_mass, b_.cap_radius, b_.cap_height, 3,
                    b_.top() - Vec3(0, 0, 0.5 * b_.cap_height));
    joint_ = dJointCreateSlider(world, nullptr);
    dJointAttach(joint_, body_, nullptr);
    dJointSetSliderAxis(joint_, 0, 0, -1);
    dJointSetSliderParam(joint_, dParamLoStop, 0.0);
    dJointSetSliderParam(joint_, dParamHiStop, b_.stop_travel);
  }

  void apply_forces() const override {
    double s = dJointGetSliderPosition(joint_);
    double v = dJointGetSliderPositionRate(joint_);
    dJointAddSliderForce(joint_, -(b_.spring_force(s) + b_.damping * v));
  }

  void update_state(SceneState& state) const override {
    double s = dJointGetSliderPosition(joint_);
    state.button_travel = s;
    if (!state.clicked && s >= b_.click_travel) {
      state.clicked = true;
      ++state.click_count;
    } else if (state.clicked && s < b_.release_travel) {
      state.clicked = false;
    }
  }

 private:
  ButtonParams b_;
};

}  // namespace

std::unique_ptr<SceneBodies> make_button_bodies(const SceneConfig& scene) {
  return std::make_unique<ButtonBodies>(scene.button);
}

}  // namespace incontact::sim
