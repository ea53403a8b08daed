// Compile-time shape of a skill and the Eigen fixed-size aliases used everywhere in core/.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace incontact {

// Layout of the observation z = [x; xdot; q; qdot; f] (docs/method.md, Data).
template <int ForceDim>
struct ObservationLayout {
  static_assert(ForceDim == 3 || ForceDim == 6, "force is 3 forces (paper) or a 6-wrench");
  static constexpr int position = 0;
  static constexpr int velocity = 3;
  static constexpr int orientation = 6;
  static constexpr int orientation_rate = 10;
  static constexpr int force = 14;
  static constexpr int dim = 14 + ForceDim;
};

// Everything a skill's size depends on, fixed at compile time:
// Scalar (float or double), N states, TMax the duration capacity (the model's own t_max <=
// TMax is a run-time value), ForceDim 3 (the paper) or 6 (the wrench extension).
template <typename Scalar_, int N_, int TMax_, int ForceDim_ = 3>
struct SkillSpec {
  static_assert(N_ >= 1 && TMax_ >= 1, "at least one state and one duration step");
  using Scalar = Scalar_;
  static constexpr int N = N_;
  static constexpr int TMax = TMax_;
  static constexpr int ForceDim = ForceDim_;
  using Layout = ObservationLayout<ForceDim_>;
  static constexpr int ObsDim = Layout::dim;
};

template <typename Scalar, int Rows>
using Vec = Eigen::Matrix<Scalar, Rows, 1>;
template <typename Scalar, int Rows, int Cols>
using Mat = Eigen::Matrix<Scalar, Rows, Cols>;

inline constexpr int kPoseDim = 7;  // [x; q], the marginal the belief uses (eq. 7)
inline constexpr int kPackedPoseDim = kPoseDim * (kPoseDim + 1) / 2;  // its lower triangle

// Entry (r, c), c <= r, of a lower triangle stored row by row.
constexpr int packed_index(int r, int c) { return r * (r + 1) / 2 + c; }

// A measured or commanded Cartesian pose, base frame. Quaternion w first (docs/method.md).
template <typename Scalar>
struct Pose {
  Vec<Scalar, 3> position = Vec<Scalar, 3>::Zero();
  Vec<Scalar, 4> orientation = Vec<Scalar, 4>(Scalar(1), Scalar(0), Scalar(0), Scalar(0));
};

}  // namespace incontact
