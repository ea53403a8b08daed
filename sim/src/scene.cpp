#include "incontact/sim/scene.hpp"

#include <cmath>

#include "incontact/quaternion.hpp"


namespace incontact::sim {

double ButtonParams::spring_force(double s) const {
  if (s < click_travel) return preload + stiffness * s;
  if (s < snap_end_travel) {
    double u = (s - click_travel) / (snap_end_travel - click_travel);
    return click_force() + u * (snap_force - click_force());
  }
  return snap_force + stiffness * (s - snap_end_travel);
}

SceneConfig SceneConfig::button_scene(double z_offset) {
  SceneConfig c;
  c.kind = SceneKind::button;
  c.button.z_offset = z_offset;
  return c;
}

bool SceneChanges::apply(SceneConfig& scene, std::string& error) const {
  ButtonParams& b = scene.button;
  b.z_offset += button_offset;
  // A spring or click force equal to the scene's own changes nothing (its travels stay bitwise).
  const bool new_spring = !std::isnan(button_stiffness) && button_stiffness != b.stiffness;
  const bool new_click = !std::isnan(click_force) && click_force != b.click_force();
  if (new_spring) {
    if (!(button_stiffness > 0)) return error = "the button's stiffness must be > 0 N/m", false;
    const double click = b.click_force();
    b.stiffness = button_stiffness;
    if (!new_click) b.click_travel = (click - b.preload) / b.stiffness;  // the click force stays
  }
  if (new_click) {
    if (!(click_force > b.preload)) return error = "the click force must exceed the preload (" + std::to_string(b.preload) + " N)", false;
    b.click_travel = (click_force - b.preload) / b.stiffness;
  }
  if (new_spring || new_click) {  // the snap, stop and release follow the click
    b.snap_end_travel = b.click_travel + 0.001;
    b.stop_travel = b.snap_end_travel + 0.002;
    b.release_travel = 0.25 * b.click_travel;
  }
  if (!std::isnan(button_travel)) b.stop_travel = button_travel;
  if (!(b.stop_travel >= b.snap_end_travel)) {
    return error = "the button's travel must reach past its click (" + std::to_string(b.snap_end_travel) + " m)", false;
  }
  HandleParams& h = scene.handle;
  if (!std::isnan(lever_torque)) {
    if (!(lever_torque > 0)) return error = "the lever's return torque must be > 0 Nm", false;
    h.preload = lever_torque;
  }
  if (!std::isnan(lever_stop)) {
    constexpr double lowest_deg = 3, highest_deg = 80;  // the stop angle is given in degrees (--lever-stop)
    if (!(lever_stop >= lowest_deg * kRadiansPerDegree && lever_stop <= highest_deg * kRadiansPerDegree)) {
      return error = "the lever's stop must be 3..80 deg", false;
    }
    h.stop_angle = lever_stop;
  }
  return true;
}

SceneConfig SceneConfig::handle_scene() {
  SceneConfig c;
  c.kind = SceneKind::handle;
  c.contact_kp = 2e5;  // the finger pad
  c.contact_kd = 400.0;
  return c;
}

Vec3 SceneConfig::nominal_contact_tcp() const {
  if (kind == SceneKind::button) {
    return button.cap_top + Vec3(0, 0, pen.tip_radius);
  }
  return handle.pivot + Vec3(0, handle.grip, 0.5 * handle.thickness + hand.tip_radius);
}

bool parse_scene_kind(const std::string& name, SceneKind& kind) {
  if (name == "button") {
    kind = SceneKind::button;
    return true;
  }
  if (name == "handle") {
    kind = SceneKind::handle;
    return true;
  }
  return false;
}

const char* scene_name(SceneKind kind) { return kind == SceneKind::button ? "button" : "handle"; }

}  // namespace incontact::sim
