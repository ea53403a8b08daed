// Safety limits applied to every command before it is sent: a configuration table and the
// stateful filter that enforces it. Each intervention is counted. Pure, no heap.
#pragma once

#include <cmath>
#include <cstdint>

#include "incontact/impedance_command.hpp"
#include "incontact/port/lwr4.hpp"
#include "incontact/port/wire_map.hpp"

namespace incontact::port {

// Finite, with a quaternion whose norm (0.5..2) a normalisation can trust: else the limits
// hold the last valid command.
template <typename Scalar>
bool usable(const ImpedanceCommand<Scalar>& c) {
  return all_finite(c) && c.pose.orientation.norm() > Scalar(0.5) && c.pose.orientation.norm() < Scalar(2);
}

// [t t t r r r]: a translational and a rotational value on their three axes each.
template <typename Scalar>
Vec6<Scalar> per_axis(double translational, double rotational) {
  const Scalar t = static_cast<Scalar>(translational), r = static_cast<Scalar>(rotational);
  return (Vec6<Scalar>() << t, t, t, r, r, r).finished();
}

template <typename Scalar>
struct LimitsConfig {
  // The controller's accepted ranges. Defaults: the LWR 4+'s (lwr4.hpp).
  Vec6<Scalar> stiffness_min = per_axis<Scalar>(lwr4::kTranslationalStiffnessMin, lwr4::kRotationalStiffnessMin);
  Vec6<Scalar> stiffness_max = per_axis<Scalar>(lwr4::kTranslationalStiffnessMax, lwr4::kRotationalStiffnessMax);
  Vec6<Scalar> damping_min = per_axis<Scalar>(lwr4::kDampingMin, lwr4::kDampingMin);
  Vec6<Scalar> damping_max = per_axis<Scalar>(lwr4::kDampingMax, lwr4::kDampingMax);
  // Largest stiffness change per second (N/m/s, Nm/rad/s).
  Vec6<Scalar> stiffness_rate_max = per_axis<Scalar>(20000, 2000);
  // The demonstrated feed-forward envelope [wrench_min, wrench_max] widened by wrench_margin.
  Vec6<Scalar> wrench_min = Vec6<Scalar>::Zero();
  Vec6<Scalar> wrench_max = Vec6<Scalar>::Zero();
  Vec6<Scalar> wrench_margin = per_axis<Scalar>(2, 0.2);
  // Largest commanded target motion per second: no jump in the setpoint.
  Scalar linear_speed_max = Scalar(0.25);   // m/s
  Scalar angular_speed_max = Scalar(1.0);   // rad/s
  // Largest distance of the setpoint from the measured pose (the spring's stretch): a target
  // that runs ahead of a blocked arm (eq. 12-13 integrated from x*, q*) is pulled back to this
  // radius, so the stiffness never winds up a large force, and a later hold at the arm's pose
  // stays within the step limit's reach (the KRC refuses a jumping setpoint).
  Scalar tracking_distance_max = Scalar(0.02);  // m
  Scalar tracking_angle_max = Scalar(0.2);      // rad
};

struct LimitCounters {
  std::uint32_t non_finite_held = 0;
  std::uint32_t stiffness_clamped = 0;
  std::uint32_t damping_clamped = 0;
  std::uint32_t stiffness_rate_limited = 0;
  std::uint32_t wrench_bounded = 0;
  std::uint32_t pose_step_limited = 0;
  std::uint32_t tracking_bounded = 0;  // setpoint pulled back towards the measured pose
};

template <typename Scalar>
class Limits {
 public:
  explicit Limits(const LimitsConfig<Scalar>& config = {}) : config_(config) {}
  const LimitsConfig<Scalar>& config() const { return config_; }
  void configure(const LimitsConfig<Scalar>& config) { config_ = config; }
  const LimitCounters& counters() const { return counters_; }
  const ImpedanceCommand<Scalar>& last() const { return last_; }

  // Starts from a known safe command (what was sent last, e.g. the MON mirror).
  void reset(const ImpedanceCommand<Scalar>& held) { last_ = held; }

  // Limits `c` in place relative to the previous output, dt seconds ago, and, given the pose
  // the command was computed from, to the tracking bound around it.
  void apply(ImpedanceCommand<Scalar>& c, Scalar dt, const Pose<Scalar>* measured = nullptr) {
    if (!usable(c)) {  // hold the last valid command
      ++counters_.non_finite_held;
      c = last_;
      return;
    }
    if (clamp(c.stiffness, config_.stiffness_min, config_.stiffness_max)) ++counters_.stiffness_clamped;
    if (clamp(c.damping, config_.damping_min, config_.damping_max)) ++counters_.damping_clamped;
    const Vec6<Scalar> step = config_.stiffness_rate_max * dt;
    const Vec6<Scalar> low = last_.stiffness - step;
    const Vec6<Scalar> high = last_.stiffness + step;
    if (clamp(c.stiffness, low, high)) ++counters_.stiffness_rate_limited;
    const Vec6<Scalar> wrench_low = config_.wrench_min - config_.wrench_margin;
    const Vec6<Scalar> wrench_high = config_.wrench_max + config_.wrench_margin;
    if (clamp(c.wrench, wrench_low, wrench_high)) ++counters_.wrench_bounded;
    if (measured != nullptr && bound_tracking(c.pose, *measured)) ++counters_.tracking_bounded;
    if (limit_pose_step(c.pose, dt)) ++counters_.pose_step_limited;
    last_ = c;
  }

 private:
  static bool clamp(Vec6<Scalar>& v, const Vec6<Scalar>& low, const Vec6<Scalar>& high) {
    const Vec6<Scalar> clamped = v.cwiseMax(low).cwiseMin(high);
    const bool changed = (clamped.array() != v.array()).any();
    v = clamped;
    return changed;
  }

  // Moves `pose` onto the tracking bound around `measured` if it lies beyond it.
  bool bound_tracking(Pose<Scalar>& pose, const Pose<Scalar>& measured) const {
    return move_within(measured, pose, config_.tracking_distance_max, config_.tracking_angle_max);
  }

  bool limit_pose_step(Pose<Scalar>& pose, Scalar dt) {
    return move_within(last_.pose, pose, config_.linear_speed_max * dt, config_.angular_speed_max * dt);
  }

  // Pulls `pose` towards `from` until it is within `distance` (m) and `angle` (rad) of it.
  static bool move_within(const Pose<Scalar>& from, Pose<Scalar>& pose, Scalar distance, Scalar angle) {
    bool moved = false;
    const Vec3<Scalar> delta = pose.position - from.position;
    const Scalar norm = delta.norm();
    if (norm > distance) {
      pose.position = from.position + delta * (distance / norm);
      moved = true;
    }
    const Vec<Scalar, 4>& a = from.orientation;
    Eigen::Quaternion<Scalar> qa(a(0), a(1), a(2), a(3));
    Eigen::Quaternion<Scalar> qb(pose.orientation(0), pose.orientation(1), pose.orientation(2), pose.orientation(3));
    qa.normalize();
    qb.normalize();
    const Scalar between = qa.angularDistance(qb);
    if (between > angle) {
      const Eigen::Quaternion<Scalar> q = qa.slerp(angle / between, qb);
      pose.orientation = Vec<Scalar, 4>(q.w(), q.x(), q.y(), q.z());
      moved = true;
    }
    return moved;
  }

  LimitsConfig<Scalar> config_;
  LimitCounters counters_{};
  ImpedanceCommand<Scalar> last_{};
};

}  // namespace incontact::port
