#include "scene_bodies.hpp"

namespace incontact::sim {

void SceneBodies::add_tool_geoms(dSpaceID space, const PlaceToolGeom& place, double tip_radius) const {
  place(dCreateSphere(space, tip_radius), Vec3::Zero(), Mat3::Identity());
}

void SceneBodies::create_cylinder(dWorldID world, dSpaceID space, double mass, double radius, double length,
                                  int axis, const Vec3& centre) {
  body_ = dBodyCreate(world);
  dBodySetGravityMode(body_, 0);  // weight compensated: the spring curves are net forces
  dMass m;
  dMassSetCylinderTotal(&m, mass, axis, radius, length);
  dBodySetMass(body_, &m);
  dBodySetPosition(body_, centre.x(), centre.y(), centre.z());
  geom_ = dCreateCylinder(space, radius, length);  // along the geom's z
  dGeomSetBody(geom_, body_);
  if (axis != 3) {  // the geom's z onto the world's x or y
    const double half_turn = 0.5 * 3.14159265358979323846;
    const Mat3 r = axis == 1 ? Eigen::AngleAxisd(half_turn, Vec3::UnitY()).toRotationMatrix()
                             : Eigen::AngleAxisd(-half_turn, Vec3::UnitX()).toRotationMatrix();
    dMatrix3 m3;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m3[i * 4 + j] = r(i, j);
      m3[i * 4 + 3] = 0;
    }
    dGeomSetOffsetRotation(geom_, m3);
  }
}

std::unique_ptr<SceneBodies> make_scene_bodies(const SceneConfig& scene) {
  return scene.kind == SceneKind::button ? make_button_bodies(scene) : make_handle_bodies(scene);
}

}  // namespace incontact::sim
