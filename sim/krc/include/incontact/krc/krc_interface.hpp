// The KRC's side of FRI as a state machine without sockets or physics: it stamps outgoing
// measurements, matches answers to them, keeps the statistics and quality, and implements the
// KRL calls friOpen / friStart / friStop / friClose with refusals and fallbacks modelled on a
// real KRC's (docs/fri-port.md). It keeps the setpoint as a real KRC reports it: cmdCartPos is
// the KRL setpoint ($POS_ACT_CMD, where KRL holds the robot) and cmdCartPosFriOffset what FRI
// added, the applied setpoint their composition (port::applied_setpoint); and the drives'
// power. The simulated robot (simulated_robot.hpp) drives it.
#pragma once

#include <cstdint>
#include <string>

#include "incontact/krc/link_statistics.hpp"
#include "incontact/port/codec.hpp"
#include "incontact/port/fri_types.hpp"
#include "incontact/port/lwr4.hpp"

namespace incontact::krc {

namespace fri = port::fri;

// Ranges a commanded value must lie in (else friStart refuses / CMD falls back to MON): from 0
// to the LWR 4+'s maxima (port/lwr4.hpp; the remote's limits keep above the minima).
struct CommandRanges {
  float translational_stiffness_max = static_cast<float>(port::lwr4::kTranslationalStiffnessMax);  // N/m
  float rotational_stiffness_max = static_cast<float>(port::lwr4::kRotationalStiffnessMax);        // Nm/rad
  float damping_max = static_cast<float>(port::lwr4::kDampingMax);
  float force_max = static_cast<float>(port::lwr4::kForceMax);    // N per axis
  float torque_max = static_cast<float>(port::lwr4::kTorqueMax);  // Nm per axis
  float start_position_tolerance = 0.005f;      // m: friStart's cartPos vs the current setpoint
  float start_rotation_tolerance = 0.05f;       // rad
  // In CMD, per cycle since the last applied command (a bridged miss allows two steps): a
  // larger step is a jump and falls back to MON (docs/fri-port.md, "Command checks").
  float setpoint_speed_max = 1.0f;              // m/s, cartPos translation
  float setpoint_rotation_speed_max = 2.0f;     // rad/s, cartPos rotation
  float joint_speed_max = 2.0f;                 // rad/s, jntPos per joint (flag 0x0001)
  // Slack on top of speed x time, for the float rounding of a command that stands still.
  float setpoint_step_slack = 0.001f;           // m
  float rotation_step_slack = 0.01f;            // rad
  float joint_step_slack = 0.005f;              // rad
  // The commanded pose may lie at most this far from the measured one (the KRC's maximum
  // Cartesian deviation): farther falls back to MON, an arm cannot be dragged away or wound up.
  float cart_deviation_max = 0.1f;              // m
  float rotation_deviation_max = 0.5f;          // rad
  float joint_start_tolerance = 0.02f;          // rad: friStart's jntPos vs the measured joints
  float joint_deviation_max = 0.3f;             // rad: jntPos vs the measured joints in CMD
};

// $stiffness.strategy: the KRC's controller, set by KRL before friOpen.
enum class Strategy : int { joint_position = 10, cart_impedance = 20, joint_impedance = 30 };
// The strategy's number (10, 20, 30) as a Strategy; false if none.
bool parse_strategy(long number, Strategy& out);
const char* to_string(Strategy s);
// Whether friStart accepts `flags` under `s`: empty when it does, else the reason. Each
// strategy permits a set of fields and requires its setpoint (10: jntPos only; 20: cartPos,
// and addTcpFT, cartStiffness, cartDamping, jntPos; 30: jntPos, and addJntTrq, jntStiffness,
// jntDamping); the fields not commanded keep the KRL's values.
std::string check_flags(Strategy s, std::uint32_t flags);

struct KrcEvents {
  std::uint32_t sent = 0;
  std::uint32_t answered = 0;       // on time, matching the outstanding measurement
  std::uint32_t late = 0;           // answers to an older measurement
  std::uint32_t rejected = 0;       // malformed datagrams
  std::uint32_t fri_start_refused = 0;
  std::uint32_t fallbacks = 0;      // CMD -> MON not asked for by KRL
  std::uint32_t applied = 0;        // commands applied in CMD
  // Fallbacks by reason (each also counted in `fallbacks`): the command checks in CMD.
  std::uint32_t invalid_values = 0;     // not finite, not rigid, out of range
  std::uint32_t translation_jumps = 0;  // cartPos translation step per cycle
  std::uint32_t rotation_jumps = 0;     // cartPos rotation step per cycle
  std::uint32_t joint_jumps = 0;        // jntPos step per cycle
  std::uint32_t deviations = 0;         // commanded pose too far from the measured one
  std::uint32_t speed_stops = 0;        // the KRC's speed monitoring stopped the arm (any state)
  // Largest move of the applied setpoint from one command to the next in CMD, per cycle
  // between them (m): what the remote's step limit bounds. Holds by the KRC itself (a
  // fallback, drives off) are not commands and not counted.
  double max_command_step = 0;
};

enum class AnswerKind : std::uint8_t { on_time, late, rejected };

class KrcInterface {
 public:
  explicit KrcInterface(const CommandRanges& ranges = {}, Strategy strategy = Strategy::cart_impedance)
      : ranges_(ranges), strategy_(strategy) {}
  Strategy strategy() const { return strategy_; }

  // KRL friOpen(T) with the robot held at `krl_setpoint`: OFF -> MON, statistics restart,
  // no FRI offset yet.
  void fri_open(double period_s, const fri::FrameArray& krl_setpoint);
  // KRL friStart(): MON -> CMD if quality, flags and values allow and the remote's cartPos is
  // the applied setpoint; else false + message().
  bool fri_start();
  // KRL friStop(): CMD -> MON.
  void fri_stop();
  // KRL friClose(): -> OFF.
  void fri_close();

  // Stamps head, intf, robot.power and the setpoint (cmdCartPos, cmdCartPosFriOffset) of the
  // next measurement; the caller has filled the arm's values (msrCartPos and msrJntPos are
  // kept: the commands are checked against them).
  void stamp(fri::MsrDatagram& msr, double now);
  // A datagram from the remote: an answer to the outstanding measurement or not.
  AnswerKind receive(const std::uint8_t* data, std::size_t size, double now);
  // The cycle's deadline passed: records it as answered or missed, updates quality, and in
  // CMD checks the answer (flags, ranges, steps). Returns true when a command is to be
  // applied this cycle (CMD, drives on and a valid answer came in time): its cartPos is then
  // the applied setpoint.
  bool end_cycle();
  // The robot stops where it is (a fallback, drives switched off): `pose` becomes the applied
  // setpoint; the KRL setpoint stays, so the FRI offset is what moved the robot there.
  void hold_at(const fri::FrameArray& pose);
  // The same for the joints (the joint strategies' setpoint, cmdJntPos + its FRI offset); at
  // friOpen `krl` too is the KRL's joint setpoint.
  void hold_joints_at(const fri::JointArray& q, bool krl = false);
  // Drive power (robot.power): with a drive off nothing is applied, in CMD neither.
  void set_drives_powered(bool on) { power_ = on ? fri::kAllDrivesPowered : 0; }
  bool drives_powered() const { return power_ == fri::kAllDrivesPowered; }
  const fri::FrameArray& krl_setpoint() const { return krl_setpoint_; }
  const fri::FrameArray& applied_setpoint() const { return applied_; }

  fri::State state() const { return state_; }
  fri::Quality quality() const { return stats_.quality(); }
  const LinkStatistics& statistics() const { return stats_; }
  const KrcEvents& events() const { return events_; }
  const std::string& message() const { return message_; }
  double period() const { return period_; }
  // The newest valid answer (the remote's command); answered_this_cycle() if it came in time.
  const fri::CmdDatagram& last_answer() const { return answer_; }
  bool has_answer() const { return has_answer_; }
  // Whether the outstanding measurement was answered in time, and how long that took (s).
  bool answered() const { return answered_; }
  double latency() const { return latency_; }
  std::int32_t remote_status() const { return has_answer_ ? answer_.krl.integer[0] : 0; }
  // The remote's ready flag as the KRL program waits for it: $FRI_FRM_INT[1] > 0 (the
  // project's controller sends 1, KUKA's samples 10; docs/fri-port.md, "Handshake").
  bool remote_ready() const { return remote_status() > 0; }
  // $FRI_TO_INT[i + 1], the KRL's integers to the remote, sent in every measurement from the
  // next one on; $FRI_TO_INT[1] = kStopRequest asks the remote to stop.
  void set_to_remote_int(std::size_t i, std::int32_t v) { to_remote_.integer[i] = v; }
  static constexpr std::int32_t kStopRequest = -1;
  // The KRC's speed monitoring stopped the arm (the caller holds it): CMD falls back to MON.
  void speed_stop(const std::string& why);
  // Set when CMD fell back to MON since the last call (then cleared).
  bool take_fallback();

  // Value checks shared by friStart and CMD (empty string when valid).
  std::string check_values(const fri::CommandData& c) const;
  // The CMD checks of a valid command against the applied one and the measured arm: the
  // steps per cycle (`cycles` since the last applied command) and the deviation. Empty when
  // it may be applied, else the reason; `counter` then names the KrcEvents count.
  std::string check_motion(const fri::CommandData& c, long cycles, std::uint32_t KrcEvents::** counter) const;

 private:
  void fall_back(const std::string& why, std::uint32_t KrcEvents::*counter = nullptr);

  CommandRanges ranges_;
  Strategy strategy_;
  fri::JointArray krl_joints_{};      // the KRL's joint setpoint (cmdJntPos)
  LinkStatistics stats_;
  KrcEvents events_;
  fri::State state_ = fri::State::off;
  double period_ = 0.01;
  std::uint16_t seq_ = 0;
  std::uint16_t last_received_seq_ = 0;  // sendSeqCount of the last datagram decoded (reflSeqCount)
  fri::KrlData to_remote_{};
  bool outstanding_ = false;
  double sent_at_ = 0;
  bool answered_ = false;
  std::string invalid_answer_;  // why the answer to the outstanding measurement was refused
  double latency_ = 0;
  fri::CmdDatagram answer_{};
  bool has_answer_ = false;
  std::uint32_t start_flags_ = 0;
  fri::FrameArray krl_setpoint_{};
  fri::FrameArray applied_{};
  fri::JointArray applied_joints_{};  // the last applied jntPos (flag 0x0001)
  fri::FrameArray measured_pose_{};   // msrCartPos of the outstanding measurement
  fri::JointArray measured_joints_{}; // msrJntPos of it
  long cycles_since_applied_ = 0;  // in CMD, since the last applied command or the hold
  std::uint16_t power_ = fri::kAllDrivesPowered;
  bool fallback_flag_ = false;
  std::string message_;
};

}  // namespace incontact::krc
