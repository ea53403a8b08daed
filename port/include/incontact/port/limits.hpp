// Safety limits applied to every command before it is sent: a configuration table and the
// stateful filter that enforces it. Each intervention is counted. Pure, no heap.
#pragma once

#include <cmath>
#include <cstdint>

#include "incontact/port/wire_map.hpp"
#include "incontact/types.hpp"

namespace incontact::port {

// What the remote side asks of the KRC each cycle (eq. 14), project conventions (base frame).
template <typename Scalar>
struct CartesianCommand {
  Pose<Scalar> pose{};
  Vec6<Scalar> wrench = Vec6<Scalar>::Zero();     // feed-forward F_cmd [f; torque]
  Vec6<Scalar> stiffness = Vec6<Scalar>::Zero();  // k_c: N/m (3), Nm/rad (3)
  Vec6<Scalar> damping = Vec6<Scalar>::Constant(Scalar(0.7));  // d_c, normalised ratios
};

template <typename Scalar>
bool all_finite(const CartesianCommand<Scalar>& c) {
  return c.pose.position.allFinite() && c.pose.orientation.allFinite() && c.wrench.allFinite() &&
         c.stiffness.allFinite() && c.damping.allFinite() && c.pose.orientation.norm() > Scalar(0.5) &&
         c.pose.orientation.norm() < Scalar(2);
}

template <typename Scalar>
struct LimitsConfig {
  // The controller's accepted ranges. Defaults: LWR 4+ Cartesian impedance ranges.
  Vec6<Scalar> stiffness_min = (Vec6<Scalar>() << 0.01, 0.01, 0.01, 0.01, 0.01, 0.01).finished();
  Vec6<Scalar> stiffness_max = (Vec6<Scalar>() << 5000, 5000, 5000, 300, 300, 300).finished();
  Vec6<Scalar> damping_min = Vec6<Scalar>::Constant(Scalar(0.1));
  Vec6<Scalar> damping_max = Vec6<Scalar>::Constant(Scalar(1.0));
  // Largest stiffness change per second (N/m/s, Nm/rad/s).
  Vec6<Scalar> stiffness_rate_max = (Vec6<Scalar>() << 20000, 20000, 20000, 2000, 2000, 2000).finished();
  // The demonstrated feed-forward envelope [wrench_min, wrench_max] widened by wrench_margin.
  Vec6<Scalar> wrench_min = Vec6<Scalar>::Zero();
  Vec6<Scalar> wrench_max = Vec6<Scalar>::Zero();
  Vec6<Scalar> wrench_margin = (Vec6<Scalar>() << 2, 2, 2, 0.2, 0.2, 0.2).finished();
  // Largest commanded target motion per second: no jump in the setpoint.
  Scalar linear_speed_max = Scalar(0.25);   // m/s
  Scalar angular_speed_max = Scalar(1.0);   // rad/s
  // A setpoint this close to the measured pose asks the arm to stay where it is (the skill's
  // hold): it is sent at once, without the step limit, which would otherwise keep a stale
  // target far from the arm (and the spring force towards it) for many cycles.
  Scalar hold_distance = Scalar(0.001);  // m
  Scalar hold_angle = Scalar(0.01);      // rad
};

struct LimitCounters {
  std::uint32_t non_finite_held = 0;
  std::uint32_t stiffness_clamped = 0;
  std::uint32_t damping_clamped = 0;
  std::uint32_t stiffness_rate_limited = 0;
  std::uint32_t wrench_bounded = 0;
  std::uint32_t pose_step_limited = 0;
  std::uint32_t hold_accepted = 0;  // a hold at the measured pose sent without the step limit
};

template <typename Scalar>
class Limits {
 public:
  explicit Limits(const LimitsConfig<Scalar>& config = {}) : config_(config) {}
  const LimitsConfig<Scalar>& config() const { return config_; }
  void configure(const LimitsConfig<Scalar>& config) { config_ = config; }
  const LimitCounters& counters() const { return counters_; }
  const CartesianCommand<Scalar>& last() const { return last_; }

  // Starts from a known safe command (what was sent last, e.g. the MON mirror).
  void reset(const CartesianCommand<Scalar>& held) { last_ = held; }

  // Limits `c` in place relative to the previous output, dt seconds ago; `measured` (the
  // pose the command was computed from) lets a hold at the arm's pose through at once.
  void apply(CartesianCommand<Scalar>& c, Scalar dt, const Pose<Scalar>* measured = nullptr) {
    if (!all_finite(c)) {  // hold the last valid command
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
    if (measured != nullptr && at_pose(c.pose, *measured)) {
      if (!at_pose(c.pose, last_.pose)) ++counters_.hold_accepted;
    } else if (limit_pose_step(c.pose, dt)) {
      ++counters_.pose_step_limited;
    }
    last_ = c;
  }

 private:
  static bool clamp(Vec6<Scalar>& v, const Vec6<Scalar>& low, const Vec6<Scalar>& high) {
    const Vec6<Scalar> clamped = v.cwiseMax(low).cwiseMin(high);
    const bool changed = (clamped.array() != v.array()).any();
    v = clamped;
    return changed;
  }

  bool at_pose(const Pose<Scalar>& a, const Pose<Scalar>& b) const {
    if ((a.position - b.position).norm() > config_.hold_distance) return false;
    const Scalar dot = std::fabs(a.orientation.normalized().dot(b.orientation.normalized()));
    return Scalar(2) * std::acos(dot < Scalar(1) ? dot : Scalar(1)) <= config_.hold_angle;
  }

  bool limit_pose_step(Pose<Scalar>& pose, Scalar dt) {
    bool limited = false;
    const Vec3<Scalar> delta = pose.position - last_.pose.position;
    const Scalar max_step = config_.linear_speed_max * dt;
    const Scalar distance = delta.norm();
    if (distance > max_step) {
      pose.position = last_.pose.position + delta * (max_step / distance);
      limited = true;
    }
    const Vec<Scalar, 4>& a = last_.pose.orientation;
    Eigen::Quaternion<Scalar> from(a(0), a(1), a(2), a(3));
    Eigen::Quaternion<Scalar> to(pose.orientation(0), pose.orientation(1), pose.orientation(2), pose.orientation(3));
    from.normalize();
    to.normalize();
    const Scalar angle = from.angularDistance(to);
    const Scalar max_angle = config_.angular_speed_max * dt;
    if (angle > max_angle) {
      const Eigen::Quaternion<Scalar> q = from.slerp(max_angle / angle, to);
      pose.orientation = Vec<Scalar, 4>(q.w(), q.x(), q.y(), q.z());
      limited = true;
    }
    return limited;
  }

  LimitsConfig<Scalar> config_;
  LimitCounters counters_{};
  CartesianCommand<Scalar> last_{};
};

}  // namespace incontact::port
