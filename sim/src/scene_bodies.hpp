// One scene's bodies in the ODE world (private to sim/src): the part the tool works on, its
// joint and spring, its state, and the geoms the scene's tool adds besides its tip. Simulation
// drives every scene through this interface only (button_scene.cpp, handle_scene.cpp).
#pragma once

#include <ode/ode.h>

#include <functional>
#include <memory>

#include "incontact/sim/scene.hpp"
#include "incontact/sim/simulation.hpp"

namespace incontact::sim {

class SceneBodies {
 public:
  // Fixes a tool geom to the tool body, at a pose given in the TCP frame.
  using PlaceToolGeom = std::function<void(dGeomID geom, const Vec3& position, const Mat3& rotation)>;

  virtual ~SceneBodies() = default;
  // The tool's geoms, created in `space`: by default a sphere of tip_radius at the TCP.
  virtual void add_tool_geoms(dSpaceID space, const PlaceToolGeom& place, double tip_radius) const;
  // Creates the part: its body (weight compensated), geom and joint to the world.
  virtual void build(dWorldID world, dSpaceID space) = 0;
  // The part's spring and damper, before each step.
  virtual void apply_forces() const = 0;
  // The scene's state after each step.
  virtual void update_state(SceneState& state) const = 0;

  dBodyID body() const { return body_; }
  dGeomID geom() const { return geom_; }

 protected:
  // The part as a cylinder (round, collided through libccd) of `mass`, `radius` and `length`
  // centred at `centre`, its axis along the world's `axis` (1 = x, 2 = y, 3 = z): body and geom.
  void create_cylinder(dWorldID world, dSpaceID space, double mass, double radius, double length, int axis,
                       const Vec3& centre);

  dBodyID body_ = nullptr;
  dGeomID geom_ = nullptr;
  dJointID joint_ = nullptr;
};

std::unique_ptr<SceneBodies> make_button_bodies(const SceneConfig& scene);
std::unique_ptr<SceneBodies> make_handle_bodies(const SceneConfig& scene);
std::unique_ptr<SceneBodies> make_scene_bodies(const SceneConfig& scene);

}  // namespace incontact::sim
