// FRI 1.0 (KUKA LWR 4+) datagrams as the project's own types, declared from
// docs/fri-wire.md (never from KUKA's header). These are wire-level values: arrays
// keep the wire's order (wrench Fx Fy Fz Tz Ty Tx, frames 3x4 row-major). The mapping to the
// project's base-frame types lives in wire_map.hpp alone.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace incontact::port::fri {

inline constexpr std::size_t kMsrSize = 916;  // measurement datagram, KRC -> remote
inline constexpr std::size_t kCmdSize = 376;  // command datagram, remote -> KRC
inline constexpr std::uint16_t kMsrId = 0x2006;
inline constexpr std::uint16_t kCmdId = 0x1005;
inline constexpr std::uint16_t kDefaultRemotePort = 49938;
inline constexpr int kJoints = 7;      // A1 A2 E1 A3 A4 A5 A6
inline constexpr int kFrame = 12;      // top 3 rows of a 4x4 homogeneous matrix, row-major
inline constexpr int kCartDof = 6;     // X Y Z then RZ RY RX on the wire
inline constexpr int kKrlValues = 16;  // $FRI_TO_REA[1..16] etc.

enum class State : std::uint16_t { off = 0, mon = 1, cmd = 2 };
enum class Quality : std::uint16_t { unacceptable = 0, bad = 1, ok = 2, perfect = 3 };

// The KRC's names, for status lines and messages.
inline const char* to_string(State s) {
  switch (s) {
    case State::off: return "OFF";
    case State::mon: return "MON";
    case State::cmd: return "CMD";
  }
  return "?";
}
inline const char* to_string(Quality q) {
  switch (q) {
    case Quality::unacceptable: return "UNACCEPTABLE";
    case Quality::bad: return "BAD";
    case Quality::ok: return "OK";
    case Quality::perfect: return "PERFECT";
  }
  return "?";
}
// Reported in robot.control. KRL's $stiffness.strategy numbers are 10 / 20 / 30.
enum class Control : std::uint16_t { other = 0, position = 1, cart_impedance = 2, joint_impedance = 3 };

namespace flags {
inline constexpr std::uint32_t joint_position = 0x0001;
inline constexpr std::uint32_t joint_torque = 0x0004;
inline constexpr std::uint32_t joint_stiffness = 0x0010;
inline constexpr std::uint32_t joint_damping = 0x0020;
inline constexpr std::uint32_t cart_position = 0x0100;
inline constexpr std::uint32_t tcp_wrench = 0x0400;
inline constexpr std::uint32_t cart_stiffness = 0x1000;
inline constexpr std::uint32_t cart_damping = 0x2000;
// Cartesian impedance: pose, feed-forward wrench, stiffness and damping (= 0x3500).
inline constexpr std::uint32_t cart_impedance = cart_position | tcp_wrench | cart_stiffness | cart_damping;
}  // namespace flags

using JointArray = std::array<float, kJoints>;
using FrameArray = std::array<float, kFrame>;
using CartArray = std::array<float, kCartDof>;

struct Header {
  std::uint16_t send_seq = 0;  // sender's own counter, +1 per datagram, wraps 65535 -> 0
  std::uint16_t refl_seq = 0;  // the peer's send_seq this datagram answers
  std::uint16_t packet_size = 0;
  std::uint16_t datagram_id = 0;
};

// KRL exchange: msr carries $FRI_TO_REA/INT/BOOL, cmd lands in $FRI_FRM_REA/INT/BOOL.
struct KrlData {
  std::array<float, kKrlValues> real{};
  std::array<std::int32_t, kKrlValues> integer{};
  std::uint16_t boolean = 0;
  std::uint16_t fill = 0;
};

// Interface statistics: averages over the last 100 packets.
struct Statistics {
  float answer_rate = 0;
  float latency = 0;
  float jitter = 0;
  float miss_rate = 0;
  std::uint32_t miss_counter = 0;
};

struct InterfaceState {
  float timestamp = 0;  // s
  State state = State::off;
  Quality quality = Quality::unacceptable;
  float desired_msr_sample_time = 0;  // s
  float desired_cmd_sample_time = 0;  // s
  float safety_limits = 0;
  Statistics stat{};
};

inline constexpr std::uint16_t kAllDrivesPowered = 0x7F;  // robot.power: one bit per drive

struct RobotState {
  std::uint16_t power = 0;  // bit per drive, kAllDrivesPowered = all 7 on
  Control control = Control::other;
  std::uint16_t error = 0;
  std::uint16_t warning = 0;
  JointArray temperature{};
};

struct RobotData {
  JointArray msr_jnt_pos{};
  FrameArray msr_cart_pos{};
  JointArray cmd_jnt_pos{};
  JointArray cmd_jnt_pos_fri_offset{};
  FrameArray cmd_cart_pos{};
  FrameArray cmd_cart_pos_fri_offset{};
  JointArray msr_jnt_trq{};
  JointArray est_ext_jnt_trq{};
  CartArray est_ext_tcp_ft{};                  // Fx Fy Fz Tz Ty Tx
  std::array<float, 6 * kJoints> jacobian{};    // 6x7 row-major, rows X Y Z RZ RY RX
  std::array<float, kJoints * kJoints> mass_matrix{};
  JointArray gravity{};
};

struct CommandData {
  std::uint32_t cmd_flags = 0;
  JointArray jnt_pos{};
  FrameArray cart_pos{};
  JointArray add_jnt_trq{};
  CartArray add_tcp_ft{};  // Fx Fy Fz Tz Ty Tx
  JointArray jnt_stiffness{};
  JointArray jnt_damping{};
  CartArray cart_stiffness{};  // N/m x3, then Nm/rad in RZ RY RX order
  CartArray cart_damping{};    // normalised damping ratios, same order
};

struct MsrDatagram {
  Header head{};
  KrlData krl{};
  InterfaceState intf{};
  RobotState robot{};
  RobotData data{};
};

struct CmdDatagram {
  Header head{};
  KrlData krl{};
  CommandData cmd{};
};

}  // namespace incontact::port::fri
