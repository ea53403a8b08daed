// The one velocity filter of the project (docs/method.md, Data): xdot and qdot are derived from the
// recorded pose by a causal first-order backward difference, the same at training and at
// reproduction:
//   v_0 = 0                       (a demonstration starts at rest)
//   v_t = (p_t - p_{t-1}) / tau   (t >= 1)
// applied component-wise to x (3) and to q (4, after the hemisphere flip, so qdot is the
// quaternion derivative of eq. 10). Header-only, Eigen fixed-size only: the online side can
// include it as it is.
#pragma once

#include "incontact/quaternion.hpp"
#include "incontact/types.hpp"

namespace incontact::learn {

template <typename Scalar, int Dim>
Vec<Scalar, Dim> backward_difference(const Vec<Scalar, Dim>& current, const Vec<Scalar, Dim>& previous,
                                     Scalar period) {
  return (current - previous) / period;
}

// Stateful form for a stream of samples (one per control period).
template <typename Scalar>
class PoseDifferenceFilter {
 public:
  explicit PoseDifferenceFilter(Scalar period) : period_(period) {}

  void reset() { started_ = false; }

  // Feeds the pose at t; writes xdot_t and qdot_t.
  void update(const Vec<Scalar, 3>& position, const Vec<Scalar, 4>& orientation, Vec<Scalar, 3>& velocity,
              Vec<Scalar, 4>& orientation_rate) {
    if (!started_) {
      velocity.setZero();
      orientation_rate.setZero();
      started_ = true;
    } else {
      velocity = backward_difference<Scalar, 3>(position, last_position_, period_);
      orientation_rate = backward_difference<Scalar, 4>(orientation, last_orientation_, period_);
    }
    last_position_ = position;
    last_orientation_ = orientation;
  }

 private:
  Scalar period_;
  bool started_ = false;
  Vec<Scalar, 3> last_position_ = Vec<Scalar, 3>::Zero();
  Vec<Scalar, 4> last_orientation_ = Vec<Scalar, 4>::Zero();
};

}  // namespace incontact::learn
