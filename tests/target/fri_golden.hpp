// The on-target FRI golden files (skill_<cfg>.fri): the measurement datagrams of the golden
// poses and wrenches as the KRC would send them, the reply datagrams the host's
// Session<SkillClient> answered and their WireAllowance. Shared by the host generator and the
// firmware: both build
// the same measurements here, the firmware checks that its encoder gives the host's bytes,
// decodes them, runs its own session and compares the decoded replies field by field.
#pragma once

#include <cstdint>

#include "golden_format.hpp"
#include "incontact/port/codec.hpp"
#include "incontact/port/session.hpp"
#include "incontact/port/skill_client.hpp"
#include "incontact/port/wire_map.hpp"

namespace incontact::target_golden {

namespace fri = incontact::port::fri;

inline constexpr char kFriMagic[8] = {'I', 'C', 'F', 'R', 'I', '2', '\0', '\0'};
inline constexpr std::uint32_t kFriMonitorSteps = 5;  // MON first, then CMD
inline constexpr double kFriPeriod = 0.01;             // s, the fixtures' period

struct FriHeader {
  char magic[8];
  std::uint32_t steps;
  std::uint32_t msr_bytes;
  std::uint32_t cmd_bytes;
  std::uint32_t reserved;
};
static_assert(sizeof(FriHeader) == 24, "no padding: the header is read as bytes");

// Per datagram after the reply: how far add_tcp_ft's forces and torques may move on a target
// (the sums over the axes of the base-frame wrench's allowance, golden_tool.cpp: the wire's
// rotation into the TCP frame moves a component by at most that).
struct WireAllowance {
  float force;
  float torque;
};
static_assert(sizeof(WireAllowance) == 8, "no padding: read as bytes");

// Step k's measurement: both frames at the golden pose, the golden wrench (base frame, the
// tool on the environment) as estExtTcpFT, MON for the first steps, then CMD.
template <typename Scalar>
fri::MsrDatagram fri_measurement(std::uint32_t k, const Pose<Scalar>& pose, const Vec<Scalar, 6>& wrench) {
  fri::MsrDatagram m;
  m.head.send_seq = static_cast<std::uint16_t>(k + 1);
  m.intf.timestamp = static_cast<float>(kFriPeriod * k);
  m.intf.state = k < kFriMonitorSteps ? fri::State::mon : fri::State::cmd;
  m.intf.quality = fri::Quality::perfect;
  m.intf.desired_msr_sample_time = static_cast<float>(kFriPeriod);
  m.intf.desired_cmd_sample_time = static_cast<float>(kFriPeriod);
  m.robot.power = 0x7F;
  m.robot.control = fri::Control::cart_impedance;
  m.data.msr_cart_pos = port::frame_from_pose(pose);
  m.data.cmd_cart_pos = m.data.msr_cart_pos;
  m.data.cmd_cart_pos_fri_offset = port::kIdentityFrame;
  m.data.est_ext_tcp_ft = port::est_ext_tcp_ft_from_wrench<Scalar>(wrench, port::rotation_of<Scalar>(m.data.msr_cart_pos));
  return m;
}

inline double fri_time(std::uint32_t k) { return kFriPeriod * k; }

// Reply fields that differ beyond Tolerance<float> (wire values are float32) or, for the
// integer fields, at all. Returns the count; `first` names the first one. The stiffness is
// compared at the operand scale `stiffness_scale` (the largest k_max, see within_tolerance),
// add_tcp_ft with its allowance.
inline int fri_reply_differences(const fri::CmdDatagram& got, const fri::CmdDatagram& want, float stiffness_scale,
                                 const WireAllowance& allowance, const char*& first) {
  int count = 0;
  first = "";
  auto exact = [&](bool same, const char* name) {
    if (!same && count++ == 0) first = name;
  };
  auto floats = [&](const float* a, const float* b, int n, const char* name, float scale = 0.0f) {
    for (int i = 0; i < n; ++i) exact(within_tolerance(a[i], b[i], scale), name);
  };
  for (int i = 0; i < fri::kCartDof; ++i) {  // Fx Fy Fz, then the torques
    exact(within_tolerance(got.cmd.add_tcp_ft[i], want.cmd.add_tcp_ft[i], 0.0f,
                           i < 3 ? allowance.force : allowance.torque),
          "add_tcp_ft");
  }
  exact(got.head.send_seq == want.head.send_seq && got.head.refl_seq == want.head.refl_seq, "head");
  for (int i = 0; i < fri::kKrlValues; ++i) exact(got.krl.integer[i] == want.krl.integer[i], "krl.integer");
  exact(got.krl.boolean == want.krl.boolean, "krl.boolean");
  floats(got.krl.real.data(), want.krl.real.data(), fri::kKrlValues, "krl.real");
  exact(got.cmd.cmd_flags == want.cmd.cmd_flags, "cmd_flags");
  floats(got.cmd.jnt_pos.data(), want.cmd.jnt_pos.data(), fri::kJoints, "jnt_pos");
  floats(got.cmd.cart_pos.data(), want.cmd.cart_pos.data(), fri::kFrame, "cart_pos");
  floats(got.cmd.add_jnt_trq.data(), want.cmd.add_jnt_trq.data(), fri::kJoints, "add_jnt_trq");
  floats(got.cmd.jnt_stiffness.data(), want.cmd.jnt_stiffness.data(), fri::kJoints, "jnt_stiffness");
  floats(got.cmd.jnt_damping.data(), want.cmd.jnt_damping.data(), fri::kJoints, "jnt_damping");
  floats(got.cmd.cart_stiffness.data(), want.cmd.cart_stiffness.data(), fri::kCartDof, "cart_stiffness",
         stiffness_scale);
  floats(got.cmd.cart_damping.data(), want.cmd.cart_damping.data(), fri::kCartDof, "cart_damping");
  return count;
}

}  // namespace incontact::target_golden
