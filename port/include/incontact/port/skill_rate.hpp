// The skill at its own rate behind a faster KRC. A model's period tau is the demonstrations'
// sample period: the belief's durations count steps of tau (eq. 2-3) and eq. 12-13 integrate
// over tau. When the KRC measures every T = tau / k (friOpen(1) with a 10 ms model: k = 10),
// SkillRate steps the skill on every k-th measurement only, and on the k measurements until
// the next step sends the way from the previous command to the new one in k equal parts
// (position linearly, orientation by slerp), so the setpoint moves at the KRC's rate and
// reaches the skill's x*_{t+1} when the skill's next step is due. Stiffness, damping and
// wrench are the newest step's (Limits rate-limit the stiffness). k = round(tau / T), at
// least 1: at T = tau this is the client itself. Pure, no heap.
//
// Client: the Session's skill interface (session.hpp): seed(mirrored), command(measurement).
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Geometry>

#include "incontact/port/limits.hpp"
#include "incontact/port/session.hpp"

namespace incontact::port {

// The pose a fraction s in [0, 1] of the way from a to b (orientation by slerp, w first).
template <typename Scalar>
Pose<Scalar> interpolate_pose(const Pose<Scalar>& a, const Pose<Scalar>& b, Scalar s) {
  Pose<Scalar> out;
  out.position = a.position + s * (b.position - a.position);
  const Eigen::Quaternion<Scalar> qa(a.orientation(0), a.orientation(1), a.orientation(2), a.orientation(3));
  const Eigen::Quaternion<Scalar> qb(b.orientation(0), b.orientation(1), b.orientation(2), b.orientation(3));
  const Eigen::Quaternion<Scalar> q = qa.normalized().slerp(s, qb.normalized());
  out.orientation = Vec<Scalar, 4>(q.w(), q.x(), q.y(), q.z());
  return out;
}

// The number of KRC periods per skill step.
inline int skill_decimation(double skill_period, double krc_period) {
  if (!(skill_period > 0) || !(krc_period > 0)) return 1;
  const double k = std::round(skill_period / krc_period);
  return k < 1 ? 1 : (k > 100 ? 100 : static_cast<int>(k));
}

template <class Client>
class SkillRate {
 public:
  using Scalar = typename Client::Scalar;

  SkillRate(Client& client, double skill_period) : client_(client), skill_period_(skill_period) {}

  void seed(const Pose<Scalar>& mirrored) {
    client_.seed(mirrored);
    sent_ = mirrored;
    substep_ = 0;
  }

  ImpedanceCommand<Scalar> command(const Measurement<Scalar>& m) {
    if (substep_ == 0) {  // the skill's step is due
      decimation_ = skill_decimation(skill_period_, m.period);
      from_ = sent_;
      target_ = client_.command(m);
      ++skill_steps_;
    }
    ++substep_;
    ImpedanceCommand<Scalar> out = target_;
    if (substep_ < decimation_) {
      out.pose = interpolate_pose<Scalar>(from_, target_.pose,
                                          static_cast<Scalar>(substep_) / static_cast<Scalar>(decimation_));
    } else {
      substep_ = 0;  // exactly the skill's x*, q* on the last KRC period of the step
    }
    sent_ = out.pose;
    return out;
  }

  int decimation() const { return decimation_; }
  std::uint32_t skill_steps() const { return skill_steps_; }
  // True right after a measurement that stepped the skill.
  bool stepped() const { return substep_ == (decimation_ > 1 ? 1 : 0); }

 private:
  Client& client_;
  double skill_period_;
  int decimation_ = 1;
  int substep_ = 0;
  std::uint32_t skill_steps_ = 0;
  Pose<Scalar> from_{};  // the pose sent when the step began
  Pose<Scalar> sent_{};  // the pose sent last
  ImpedanceCommand<Scalar> target_{};
};

}  // namespace incontact::port
