#include "incontact/sim/scene.hpp"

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

SceneConfig SceneConfig::handle_scene() {
  SceneConfig c;
  c.kind = SceneKind::handle;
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
