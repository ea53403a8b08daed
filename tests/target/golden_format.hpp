// The on-target golden files (skill_<cfg>.bin, make-golden.sh): a header, then per step the
// measured pose and wrench fed to SkillController::step, the SkillStep the host computed and
// the wrench's allowance (wrench_allowance in golden_tool.cpp), all in the Spec's Scalar,
// little-endian.
// Shared by the host generator (golden_tool.cpp) and the
// firmware (firmware/skill_replay.cpp); no heap, so both can include it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "incontact/skill_controller.hpp"

namespace incontact::target_golden {

inline constexpr char kMagic[8] = {'I', 'C', 'G', 'O', 'L', 'D', '3', '\0'};
inline constexpr int kFixtureTMax = 100;  // t_max of the fixture models: the firmware's TMax
inline constexpr int kInputValues = kPoseDim + 6;  // [x; q; f; t]: pose, then wrench (base frame)
inline constexpr int kWrenchFirst = 7;            // the wrench's first output value (pack)
inline constexpr int kWrenchAllowanceValues = 6;  // one per wrench axis, after the outputs

struct Header {
  char magic[8];
  std::uint32_t scalar_bytes;
  std::uint32_t states;
  std::uint32_t force_dim;
  std::uint32_t steps;
  std::uint32_t input_values;
  std::uint32_t output_values;
};
static_assert(sizeof(Header) == 32, "no padding: the header is read as bytes");

// x*, q*, wrench, stiffness, damping, belief, status.
template <class Spec>
constexpr int output_values() {
  return 3 + 4 + 6 + 6 + 6 + Spec::N + 1;
}

// Where each output value comes from (one place for the layout), and its name for messages.
template <class Spec>
void pack(const SkillStep<Spec>& s, typename Spec::Scalar* out) {
  using Scalar = typename Spec::Scalar;
  const ImpedanceCommand<Scalar>& c = s.command;
  int k = 0;
  for (int i = 0; i < 3; ++i) out[k++] = c.pose.position(i);
  for (int i = 0; i < 4; ++i) out[k++] = c.pose.orientation(i);
  for (int i = 0; i < 6; ++i) out[k++] = c.wrench(i);
  for (int i = 0; i < 6; ++i) out[k++] = c.stiffness(i);
  for (int i = 0; i < 6; ++i) out[k++] = c.damping(i);
  for (int i = 0; i < Spec::N; ++i) out[k++] = s.belief(i);
  out[k++] = static_cast<Scalar>(s.status);
}

inline const char* output_name(int k) {
  if (k < 3) return "position";
  if (k < 7) return "orientation";
  if (k < 13) return "wrench";
  if (k < 19) return "stiffness";
  if (k < 25) return "damping";
  return "belief/status";
}

// Agreement of a target's value `got` with the host's `expected` (docs/porting.md, Golden
// tests): |got - expected| <= relative * |expected| + absolute. Bitwise agreement is not
// expected across libm implementations (exp/log differ by a few ULP); the status byte must
// match exactly.
template <typename Scalar>
struct Tolerance;
template <>
struct Tolerance<float> {
  static constexpr float relative = 1e-5f;
  static constexpr float absolute = 1e-6f;
};
template <>
struct Tolerance<double> {
  static constexpr double relative = 1e-12;
  static constexpr double absolute = 1e-14;
};

// `scale` is the magnitude of the operands when the value is a difference of large terms:
// the stiffness k_max - sum h eta (k_max - k_min) (eq. 20) near contact is a few N/m left
// from 2000 N/m, so its rounding error is relative to k_max, not to the result.
// `allowance` is what the value may move because the values it is computed from moved within
// their own tolerances (the wrench's, from the belief and the stiffness: wrench_allowance).
template <typename Scalar>
Scalar allowed_deviation(Scalar expected, Scalar scale = Scalar(0), Scalar allowance = Scalar(0)) {
  Scalar magnitude = expected < Scalar(0) ? -expected : expected;
  if (scale > magnitude) magnitude = scale;
  return Tolerance<Scalar>::relative * magnitude + Tolerance<Scalar>::absolute + allowance;
}

template <typename Scalar>
bool within_tolerance(Scalar got, Scalar expected, Scalar scale = Scalar(0), Scalar allowance = Scalar(0)) {
  const Scalar diff = got > expected ? got - expected : expected - got;
  return diff <= allowed_deviation(expected, scale, allowance);
}

// Scalars per step in the file: the input, the outputs, the wrench's allowance.
inline std::size_t record_values(const Header& h) {
  return h.input_values + h.output_values + kWrenchAllowanceValues;
}

// The operand scale of output value k (see within_tolerance): k_max for the stiffness.
template <class Spec>
typename Spec::Scalar output_scale(const PreparedModel<Spec>& model, int k) {
  if (k >= 13 && k < 19) return model.stiffness_max(k - 13);
  return typename Spec::Scalar(0);
}

template <typename Scalar>
Pose<Scalar> unpack_pose(const Scalar* in) {
  Pose<Scalar> p;
  for (int i = 0; i < 3; ++i) p.position(i) = in[i];
  for (int i = 0; i < 4; ++i) p.orientation(i) = in[3 + i];
  return p;
}

template <typename Scalar>
Vec<Scalar, 6> unpack_wrench(const Scalar* in) {
  Vec<Scalar, 6> w;
  for (int i = 0; i < 6; ++i) w(i) = in[kPoseDim + i];
  return w;
}

}  // namespace incontact::target_golden
