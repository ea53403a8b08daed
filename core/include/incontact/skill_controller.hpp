// The per-cycle step a controller board runs: measured pose in, impedance command out.
// Reads top to bottom: belief (eq. 6-8), regression (eq. 9-11), commanded pose (eq. 12-13),
// stiffness (eq. 20). No heap, no exceptions, fixed-size state: sizeof(SkillController) is
// its whole memory.
#pragma once

#include <cstdint>

#include "incontact/forward_filter.hpp"
#include "incontact/gmr.hpp"
#include "incontact/impedance_command.hpp"
#include "incontact/pose_likelihood.hpp"
#include "incontact/prepared_model.hpp"
#include "incontact/quaternion.hpp"
#include "incontact/stiffness.hpp"

namespace incontact {

// Status bits of a step; 0 is a normal step.
namespace step_status {
inline constexpr std::uint8_t ok = 0;
inline constexpr std::uint8_t lost_track = 1u << 0;       // pose implausible under every state: holding
inline constexpr std::uint8_t belief_held = 1u << 1;      // no segment can end now: previous belief kept
inline constexpr std::uint8_t bad_measurement = 1u << 2;  // non-finite or non-unit pose: holding
inline constexpr std::uint8_t not_ready = 1u << 3;        // no model, or reset() not called
}  // namespace step_status

// What eq. 12 integrates the commanded position from.
enum class PositionIntegration : std::uint8_t {
  measured,   // x*_{t+1} = x_t + tau xdot*_t: eq. 12 as pinned (docs/method.md)
  commanded,  // x*_{t+1} = x*_t + tau xdot*_t: as eq. 13 does for q* (docs/method.md)
};

struct SkillOptions {
  BeliefKind belief = BeliefKind::segment_end;
  Conditioning conditioning = Conditioning::separate;
  InitialSegment initial_segment = InitialSegment::standard;
  StiffnessLaw stiffness_law = StiffnessLaw::compliant_in_contact;
  PositionIntegration position_integration = PositionIntegration::measured;
  // > 0: GMR's conditioning offsets bounded to this many standard deviations of each state's
  // pose marginal (gmr.hpp, an extension); 0: eq. 9-11 as printed.
  double conditioning_radius = 0;
  // Lost track when the smallest squared Mahalanobis distance of the pose to any state's
  // pose marginal exceeds this (7 degrees of freedom; 1e3 is about 30 standard deviations).
  double lost_track_mahalanobis_squared = 1e3;
  // A measured quaternion is refused when | |q| - 1 | exceeds this.
  double quaternion_norm_tolerance = 1e-3;
};

// One step's output: the impedance command (eq. 14), the belief it came from, the status.
template <class Spec>
struct SkillStep {
  using Scalar = typename Spec::Scalar;
  ImpedanceCommand<Scalar> command{};
  Vec<Scalar, Spec::N> belief = Vec<Scalar, Spec::N>::Zero();  // h
  std::uint8_t status = step_status::not_ready;
};

template <class Spec>
class SkillController {
 public:
  using Scalar = typename Spec::Scalar;
  static constexpr int N = Spec::N;
  static constexpr int F = Spec::ForceDim;

  // Validates and prepares the model; on failure the controller is not ready.
  ModelCheck load(const Model<Spec>& model, const SkillOptions& options = {}) {
    ready_ = false;
    const ModelCheck check = prepare(model, model_);
    if (check.ok()) configure(options);
    return check;
  }

  // Takes an already prepared model (a firmware's flash copy, see incontact export).
  void load_prepared(const PreparedModel<Spec>& prepared, const SkillOptions& options = {}) {
    model_ = prepared;
    configure(options);
  }

  // Starts a reproduction from the measured pose: the belief restarts and q* is seeded.
  bool reset(const Pose<Scalar>& measured) {
    if (!loaded_ || !valid_pose(measured)) return false;
    filter_.reset();
    belief_ = model_.initial;
    last_.command.pose.orientation = on_hemisphere<Scalar>(measured.orientation.normalized(), model_.hemisphere);
    last_.command.pose.position = measured.position;
    last_.command.wrench.setZero();
    last_.command.stiffness = modulated_stiffness(model_, belief_, options_.stiffness_law);
    last_.command.damping = model_.damping;
    last_.belief = belief_;
    last_.status = step_status::ok;
    ready_ = true;
    return true;
  }

  SkillStep<Spec> step(const Pose<Scalar>& measured) {
    SkillStep<Spec> out = last_;
    if (!ready_) {
      out.status = step_status::not_ready;
      return out;
    }
    if (!valid_pose(measured)) return hold(out, last_.command.pose.position, step_status::bad_measurement);

    const Vec<Scalar, 3> x = measured.position;
    const Quat<Scalar> q = on_hemisphere<Scalar>(measured.orientation.normalized(), model_.hemisphere);
    Vec<Scalar, kPoseDim> pose;
    pose << x, q;

    // Belief over the states from the pose marginal (eq. 6-8).
    const PoseLikelihood<Spec> lik = pose_likelihood(model_, pose);
    if (lik.min_mahalanobis_squared > lost_track_threshold_ ||
        !filter_.update(model_, lik.log_q, options_.initial_segment)) {
      return hold(out, x, step_status::lost_track);
    }
    std::uint8_t status = step_status::ok;
    if (!filter_.belief(options_.belief, belief_)) status |= step_status::belief_held;

    // Regression of velocity, quaternion rate and force (eq. 9-11).
    const GmrOutput<Spec> regression =
        regress(model_, belief_, pose, options_.conditioning, static_cast<Scalar>(options_.conditioning_radius),
                lik.mahalanobis_squared);

    // Commanded pose: x* from the measured or the last commanded x (eq. 12), q* from the
    // commanded q* (eq. 13).
    const Vec<Scalar, 3>& origin =
        options_.position_integration == PositionIntegration::commanded ? last_.command.pose.position : x;
    ImpedanceCommand<Scalar>& cmd = out.command;
    cmd.pose.position = origin + model_.period * regression.velocity;
    cmd.pose.orientation = integrate_orientation<Scalar>(last_.command.pose.orientation,
                                                         angular_velocity<Scalar>(regression.orientation_rate, q),
                                                         model_.period, model_.hemisphere);
    cmd.wrench.setZero();
    cmd.wrench.template head<F>() = regression.force;
    cmd.stiffness = modulated_stiffness(model_, belief_, options_.stiffness_law);  // (eq. 20)
    cmd.damping = model_.damping;
    out.belief = belief_;
    out.status = status;
    if (!all_finite(cmd)) return hold(last_, x, step_status::lost_track);  // never a NaN towards the robot
    last_ = out;
    return out;
  }

  const PreparedModel<Spec>& model() const { return model_; }
  const SkillOptions& options() const { return options_; }
  bool ready() const { return ready_; }

 private:
  void configure(const SkillOptions& options) {
    options_ = options;
    lost_track_threshold_ = static_cast<Scalar>(options.lost_track_mahalanobis_squared);
    quaternion_tolerance_ = static_cast<Scalar>(options.quaternion_norm_tolerance);
    loaded_ = true;
    ready_ = false;
  }

  bool valid_pose(const Pose<Scalar>& p) const {
    if (!all_finite(p.position) || !all_finite(p.orientation)) return false;
    return std::fabs(p.orientation.norm() - Scalar(1)) <= quaternion_tolerance_;
  }

  // Holds still: the commanded position is the given one, the orientation the last commanded,
  // no feed-forward wrench, stiffness k_max (a compliant axis, k_min = 0 in contact, would let
  // the arm drift instead of holding it); the belief is the last one.
  SkillStep<Spec> hold(SkillStep<Spec> out, const Vec<Scalar, 3>& position, std::uint8_t status) {
    out.command.pose.position = position;
    out.command.pose.orientation = last_.command.pose.orientation;
    out.command.wrench.setZero();
    out.command.stiffness = model_.stiffness_max;
    out.command.damping = model_.damping;
    out.belief = belief_;
    out.status = status;
    last_.command.pose.position = position;
    last_.command.wrench.setZero();
    return out;
  }

  PreparedModel<Spec> model_{};
  SkillOptions options_{};
  ForwardFilter<Spec> filter_{};
  Vec<Scalar, N> belief_ = Vec<Scalar, N>::Zero();
  SkillStep<Spec> last_{};
  Scalar lost_track_threshold_ = Scalar(0);
  Scalar quaternion_tolerance_ = Scalar(0);
  bool loaded_ = false;
  bool ready_ = false;
};

}  // namespace incontact
