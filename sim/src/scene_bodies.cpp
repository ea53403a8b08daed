#include "scene_bodies.hpp"

namespace incontact::sim {

void SceneBodies::add_tool_geoms(dSpaceID, const PlaceToolGeom&) const {}

void SceneBodies::create_box(dWorldID world, dSpaceID space, double mass, const Vec3& size, const Vec3& centre) {
  body_ = dBodyCreate(world);
  dBodySetGravityMode(body_, 0);  // weight compensated: the spring curves are net forces
  dMass m;
  dMassSetBoxTotal(&m, mass, size.x(), size.y(), size.z());
  dBodySetMass(body_, &m);
  dBodySetPosition(body_, centre.x(), centre.y(), centre.z());
  geom_ = dCreateBox(space, size.x(), size.y(), size.z());
  dGeomSetBody(geom_, body_);
}

std::unique_ptr<SceneBodies> make_scene_bodies(const SceneConfig& scene) {
  return scene.kind == SceneKind::button ? make_button_bodies(scene) : make_handle_bodies(scene);
}

}  // namespace incontact::sim
