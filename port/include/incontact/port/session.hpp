// The remote side of FRI as one state machine: step(received bytes, now) -> reply bytes.
// No sockets, no heap, no exceptions: a transport feeds it, tests feed it directly.
//
// Skill (a template parameter, so tests use a fake and the controller application wraps
// incontact::SkillController) must provide:
//   using Scalar = float or double;
//   void seed(const Pose<Scalar>& mirrored);                   // on every entry into CMD
//   ImpedanceCommand<Scalar> command(const Measurement<Scalar>&); // once per new msr in CMD
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "incontact/port/codec.hpp"
#include "incontact/port/fri_types.hpp"
#include "incontact/port/krl_program.hpp"
#include "incontact/port/limits.hpp"
#include "incontact/port/wire_map.hpp"

namespace incontact::port {

// One decoded measurement in project conventions (wire_map.hpp).
template <typename Scalar>
struct Measurement {
  Pose<Scalar> pose{};        // msrCartPos
  Pose<Scalar> commanded{};   // the KRC's applied setpoint: cmdCartPos composed with cmdCartPosFriOffset
  Vec6<Scalar> wrench = Vec6<Scalar>::Zero();  // tool on environment, base frame
  double time = 0;            // the session's clock, s
  double krc_time = 0;        // intf.timestamp, s
  double period = 0.01;       // s, the KRC's measurement period T (Session::period)
};

enum class LinkState : std::uint8_t {
  waiting,     // no valid measurement yet
  monitoring,  // KRC in OFF/MON (or drives off): mirroring its setpoint
  commanding,  // KRC in CMD with every drive powered: the skill commands
  lost,        // watchdog_periods measurements missed: resume, or re-seed if the KRC left CMD
};

inline const char* to_string(LinkState state) {
  switch (state) {
    case LinkState::waiting: return "waiting";
    case LinkState::monitoring: return "monitoring";
    case LinkState::commanding: return "commanding";
    case LinkState::lost: return "lost";
  }
  return "unknown";
}

// What the remote tells the KRL program through $FRI_FRM_INT[1] (see port/krl/).
enum class RemoteStatus : std::int32_t { not_ready = 0, ready = 1, commanding = 2 };

template <typename Scalar>
struct SessionConfig {
  double default_period = 0.01;  // s, when msr.desiredMsrSampleTime is not usable
  int watchdog_periods = 3;      // this many missed measurements: link lost (missed_periods)
  // Sent in MON (and by SkillClient while its skill is not ready): the impedance the KRL
  // program holds the robot with (krl_program.hpp), so entering CMD changes nothing.
  Vec6<Scalar> safe_stiffness = (Vec6<Scalar>() << Vec3<Scalar>::Constant(Scalar(krl::kTranslationalStiffness)),
                                 Vec3<Scalar>::Constant(Scalar(krl::kRotationalStiffness)))
                                    .finished();
  Vec6<Scalar> safe_damping = Vec6<Scalar>::Constant(Scalar(krl::kDamping));
  LimitsConfig<Scalar> limits{};
  // false: the skill's feed-forward wrench is never sent (addTcpFT 0; the paper's condition 1).
  bool feed_forward = true;
  std::uint16_t first_send_seq = 0;
  // A msr whose counter is behind the last one by less than this is a late (reordered) copy.
  int stale_window = 100;
};

struct SessionCounters {
  std::uint32_t received = 0;     // datagrams handed to step()
  std::uint32_t accepted = 0;     // valid new measurements
  std::uint32_t replies = 0;
  std::uint32_t rejected_size = 0;
  std::uint32_t rejected_packet_size = 0;
  std::uint32_t rejected_id = 0;
  std::uint32_t rejected_non_finite = 0;  // NaN/inf in a field the session reads (read_fields_finite)
  std::uint32_t rejected_frame = 0;  // msrCartPos, cmdCartPos or its FRI offset not a rigid transform in reach
  std::uint32_t zero_offsets = 0;    // an all-zero cmdCartPosFriOffset, taken as no offset
  std::uint32_t rejected_state = 0;  // intf.state or intf.quality not one of FRI's values
  std::uint32_t non_finite_unread = 0;  // accepted with NaN/inf only in fields nobody reads
  std::uint32_t drives_off = 0;   // CMD measurements mirrored: not every drive powered
  std::uint32_t duplicates = 0;   // same sendSeqCount again: answered with the same command
  std::uint32_t stale = 0;        // older sendSeqCount: dropped
  std::uint32_t seeds = 0;        // skill re-seeded (entry into CMD)
  std::uint32_t resumes = 0;      // skill continued after a link loss the KRC rode through in CMD
  std::uint32_t link_losses = 0;  // watchdog trips
  std::uint32_t cycles_commanded = 0;
};

template <class Skill>
class Session {
 public:
  using Scalar = typename Skill::Scalar;

  explicit Session(Skill& skill, const SessionConfig<Scalar>& config = {})
      : skill_(skill), config_(config), limits_(config.limits), send_seq_(config.first_send_seq),
        period_(config.default_period) {}

  // Marks the skill ready; until then the remote only mirrors (RemoteStatus::not_ready).
  void set_ready(bool ready) { ready_ = ready; }

  // One cycle. The watchdog runs first (so a gap seen only when the next datagram arrives
  // counts the same); `rx` may be null/0 (receive timeout): only the watchdog runs. Returns the number
  // of reply bytes written to `tx` (kCmdSize) or 0 when nothing must be sent.
  std::size_t step(const std::uint8_t* rx, std::size_t rx_size, double now, std::uint8_t* tx, std::size_t tx_capacity) {
    run_watchdog(now);
    if (rx == nullptr || rx_size == 0) return 0;
    ++counters_.received;
    fri::MsrDatagram msr;
    const fri::DecodeResult decoded = fri::decode(rx, rx_size, msr);
    // friComm.h does not say what a KRC sends while FRI has added nothing: all zero is read
    // as no offset (the identity), counted; any other non-rigid offset is rejected below.
    if (decoded.ok() && all_zero(msr.data.cmd_cart_pos_fri_offset)) {
      msr.data.cmd_cart_pos_fri_offset = kIdentityFrame;
      ++counters_.zero_offsets;
    }
    if (!decoded.ok()) {
      count_rejection(decoded.status);
      return 0;  // never act on a bad datagram: the KRC holds its setpoint
    }
    if (!read_fields_finite(msr)) {
      ++counters_.rejected_non_finite;
      return 0;
    }
    if (!known_state(msr.intf)) {
      ++counters_.rejected_state;
      return 0;
    }
    const fri::FrameArray applied = applied_setpoint(msr.data);
    if (!plausible_frame(msr.data.msr_cart_pos) || !plausible_frame(msr.data.cmd_cart_pos) ||
        !plausible_frame(msr.data.cmd_cart_pos_fri_offset) || !plausible_frame(applied)) {
      ++counters_.rejected_frame;
      return 0;
    }
    if (have_msr_) {
      const int behind = static_cast<std::int16_t>(static_cast<std::uint16_t>(last_msr_.head.send_seq - msr.head.send_seq));
      if (behind == 0 && state_ != LinkState::lost) {
        ++counters_.duplicates;
        reply_.head.refl_seq = msr.head.send_seq;
        return send(tx, tx_capacity);
      }
      if (behind > 0 && behind < config_.stale_window && state_ != LinkState::lost) {
        ++counters_.stale;
        return 0;
      }
    }
    ++counters_.accepted;
    if (decoded.non_finite_count > 0) ++counters_.non_finite_unread;
    period_ = usable_period(msr.intf.desired_msr_sample_time) ? static_cast<double>(msr.intf.desired_msr_sample_time)
                                                              : config_.default_period;
    last_msr_ = msr;
    have_msr_ = true;
    last_valid_time_ = now;

    Measurement<Scalar> m = measurement(msr, applied, now);
    m.period = period_;
    const Mat3<Scalar> r_tcp = rotation_of<Scalar>(msr.data.msr_cart_pos);
    ImpedanceCommand<Scalar> c;
    const bool in_cmd = msr.intf.state == fri::State::cmd;
    const bool drives_on = msr.robot.power == fri::kAllDrivesPowered;
    if (in_cmd && !drives_on) ++counters_.drives_off;
    if (in_cmd && drives_on && ready_) {
      if (needs_seed_) enter_command(m);
      if (resume_) resume_command(m);
      c = skill_.command(m);
      if (!config_.feed_forward) c.wrench.setZero();
      limits_.apply(c, static_cast<Scalar>(period_), &m.pose);
      state_ = LinkState::commanding;
      ++counters_.cycles_commanded;
      fill_reply(c, r_tcp, RemoteStatus::commanding);
      reply_.cmd.cart_pos = frame_from_pose(c.pose);
    } else {
      // OFF/MON, drives off, or CMD before the skill is ready: mirror the KRC's applied
      // setpoint with safe values (KUKA's remote mirrors unless in CMD with power on).
      c = mirror(m);
      needs_seed_ = true;
      resume_ = false;
      state_ = LinkState::monitoring;
      fill_reply(c, r_tcp, ready_ ? RemoteStatus::ready : RemoteStatus::not_ready);
      reply_.cmd.cart_pos = applied;  // the setpoint as the KRC applies it: it cannot jump
    }
    reply_.head.refl_seq = msr.head.send_seq;
    return send(tx, tx_capacity);
  }

  LinkState state() const { return state_; }
  fri::Quality quality() const { return have_msr_ ? last_msr_.intf.quality : fri::Quality::unacceptable; }
  fri::State krc_state() const { return have_msr_ ? last_msr_.intf.state : fri::State::off; }
  const SessionCounters& counters() const { return counters_; }
  const LimitCounters& limit_counters() const { return limits_.counters(); }
  const fri::CmdDatagram& last_reply() const { return reply_; }
  // The last command the skill sent after the limits (base frame, before the wire's float).
  const ImpedanceCommand<Scalar>& last_command() const { return limits_.last(); }
  const fri::MsrDatagram& last_measurement() const { return last_msr_; }
  bool needs_seed() const { return needs_seed_; }
  bool resuming() const { return resume_; }
  double period() const { return period_; }

  // The watchdog's count. With T the measurement period (the KRC's desiredMsrSampleTime, else
  // config.default_period) and t0 the last valid measurement, measurement k is expected in the
  // period [t0 + kT, t0 + (k+1)T); it is missed once that period is over without a valid one.
  // So missed = floor((now - t0) / T) - 1 (at least 0): 2 missed at t0 + 3.9T, 3 at t0 + 4T.
  int missed_periods(double now) const {
    if (!have_msr_) return 0;
    const double periods = std::floor((now - last_valid_time_) / period_);
    return periods < 1 ? 0 : (periods > 1e6 ? 1000000 : static_cast<int>(periods) - 1);
  }

 private:
  // A rotation (orthonormal within 1e-3, det +1) and a translation within 10 m of the base.
  static bool plausible_frame(const fri::FrameArray& frame) {
    const Mat3<Scalar> r = rotation_of<Scalar>(frame);
    const Scalar orthogonality = (r * r.transpose() - Mat3<Scalar>::Identity()).cwiseAbs().maxCoeff();
    const Vec3<Scalar> t = translation_of<Scalar>(frame);
    return orthogonality < Scalar(1e-3) && r.determinant() > Scalar(0) && t.cwiseAbs().maxCoeff() < Scalar(10);
  }
  static bool all_zero(const fri::FrameArray& frame) {
    for (float v : frame)
      if (v != 0.0f) return false;
    return true;
  }
  static bool usable_period(float t) { return t >= 0.0005f && t <= 0.2f; }

  template <std::size_t K>
  static bool finite(const std::array<float, K>& values) {
    for (float v : values)
      if (!std::isfinite(v)) return false;
    return true;
  }
  // What the skill and the session read must be finite: the poses (measured, KRL setpoint,
  // FRI offset), the wrench and the KRC's clock. NaN or infinity elsewhere (statistics,
  // Jacobian, mass matrix, gravity, temperatures, joint values, KRL data) is only counted;
  // the sample time, when not usable, falls back to the default period.
  static bool read_fields_finite(const fri::MsrDatagram& msr) {
    const fri::RobotData& d = msr.data;
    return finite(d.msr_cart_pos) && finite(d.cmd_cart_pos) && finite(d.cmd_cart_pos_fri_offset) &&
           finite(d.est_ext_tcp_ft) && std::isfinite(msr.intf.timestamp);
  }
  static bool known_state(const fri::InterfaceState& intf) {
    return static_cast<std::uint16_t>(intf.state) <= static_cast<std::uint16_t>(fri::State::cmd) &&
           static_cast<std::uint16_t>(intf.quality) <= static_cast<std::uint16_t>(fri::Quality::perfect);
  }
  bool link_timed_out(double now) const { return missed_periods(now) >= config_.watchdog_periods; }

  void run_watchdog(double now) {
    if (state_ != LinkState::lost && link_timed_out(now)) lose_link();
  }

  // A link lost while commanding is resumed if the next measurement still says CMD with every
  // drive on (the KRC bridged the gap: it cannot re-enter CMD without the remote's answers);
  // anything else seen first (MON, drives off) re-seeds as every entry into CMD does.
  void lose_link() {
    if (state_ == LinkState::lost) return;
    resume_ = state_ == LinkState::commanding;
    state_ = LinkState::lost;
    ++counters_.link_losses;
  }

  void enter_command(const Measurement<Scalar>& m) {
    skill_.seed(m.commanded);  // from the applied (mirrored) setpoint, never stale targets
    limits_.reset(mirror(m));
    needs_seed_ = false;
    ++counters_.seeds;
  }

  // The skill goes on from its belief and targets; the limiter from the setpoint the KRC holds
  // (what it applied last) with the gains it last sent, so the next command cannot jump.
  void resume_command(const Measurement<Scalar>& m) {
    ImpedanceCommand<Scalar> held = limits_.last();
    held.pose = m.commanded;
    limits_.reset(held);
    resume_ = false;
    ++counters_.resumes;
  }

  ImpedanceCommand<Scalar> mirror(const Measurement<Scalar>& m) const {
    ImpedanceCommand<Scalar> c;
    c.pose = m.commanded;
    c.wrench.setZero();
    c.stiffness = config_.safe_stiffness;
    c.damping = config_.safe_damping;
    return c;
  }

  static Measurement<Scalar> measurement(const fri::MsrDatagram& msr, const fri::FrameArray& applied, double now) {
    Measurement<Scalar> m;
    m.pose = pose_from_frame<Scalar>(msr.data.msr_cart_pos);
    m.commanded = pose_from_frame<Scalar>(applied);
    m.wrench = wrench_from_est_ext_tcp_ft<Scalar>(msr.data.est_ext_tcp_ft, rotation_of<Scalar>(msr.data.msr_cart_pos));
    m.time = now;
    m.krc_time = static_cast<double>(msr.intf.timestamp);
    return m;
  }

  // Every flagged field valid; cmdFlags is the same constant in every reply (never changes in CMD).
  void fill_reply(const ImpedanceCommand<Scalar>& c, const Mat3<Scalar>& r_tcp, RemoteStatus status) {
    fri::CmdDatagram reply;
    reply.cmd.cmd_flags = fri::flags::cart_impedance;
    reply.cmd.add_tcp_ft = add_tcp_ft_from_wrench<Scalar>(c.wrench, r_tcp);
    reply.cmd.cart_stiffness = tcp_gains_from_base<Scalar>(c.stiffness, r_tcp);
    reply.cmd.cart_damping = tcp_gains_from_base<Scalar>(c.damping, r_tcp);
    // Not flagged; kept meaningful (the joint setpoint as applied, like KUKA's mirror) when
    // finite, else zero: a reply never carries a NaN.
    const fri::RobotData& d = last_msr_.data;
    fri::JointArray joints{};
    for (std::size_t j = 0; j < joints.size(); ++j) joints[j] = d.cmd_jnt_pos[j] + d.cmd_jnt_pos_fri_offset[j];
    if (finite(joints)) reply.cmd.jnt_pos = joints;
    reply.krl.integer[0] = static_cast<std::int32_t>(status);
    reply_ = reply;
  }

  std::size_t send(std::uint8_t* tx, std::size_t capacity) {
    reply_.head.send_seq = send_seq_;
    const std::size_t n = fri::encode(reply_, tx, capacity);
    if (n == 0) return 0;
    send_seq_ = static_cast<std::uint16_t>(send_seq_ + 1u);  // wraps 65535 -> 0
    ++counters_.replies;
    return n;
  }

  void count_rejection(fri::DecodeStatus status) {
    switch (status) {
      case fri::DecodeStatus::wrong_size: ++counters_.rejected_size; break;
      case fri::DecodeStatus::wrong_packet_size: ++counters_.rejected_packet_size; break;
      case fri::DecodeStatus::wrong_id: ++counters_.rejected_id; break;
      case fri::DecodeStatus::non_finite: ++counters_.rejected_non_finite; break;
      case fri::DecodeStatus::ok: break;
    }
  }

  Skill& skill_;
  SessionConfig<Scalar> config_;
  Limits<Scalar> limits_;
  LinkState state_ = LinkState::waiting;
  SessionCounters counters_{};
  fri::MsrDatagram last_msr_{};
  fri::CmdDatagram reply_{};
  std::uint16_t send_seq_;
  bool have_msr_ = false;
  bool needs_seed_ = true;
  bool resume_ = false;  // a link loss in CMD: resume on the next CMD measurement
  bool ready_ = true;
  double last_valid_time_ = 0;
  double period_ = 0.01;
};

}  // namespace incontact::port
