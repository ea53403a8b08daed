// The per-cycle step a controller board runs: measured pose in, impedance command out.
// Reads top to bottom: belief (eq. 6-8), regression (eq. 9-11), commanded pose (eq. 12-13),
// stiffness (eq. 20). No heap, no exceptions, fixed-size state: sizeof(SkillController) is
// its whole memory.
#pragma once

#include <cstdint>

#include "incontact/forward_filter.hpp"
#include "incontact/gmr.hpp"
#include "incontact/impedance_command.hpp"
#include "incontact/pose_likelihood.hpp"
#include "incontact/prepared_model.hpp"
#include "incontact/quaternion.hpp"
#include "incontact/stiffness.hpp"

namespace incontact {

// Status bits of a step; 0 is a normal step.
namespace step_status {
inline constexpr std::uint8_t ok = 0;
inline constexpr std::uint8_t lost_track = 1u << 0;       // pose implausible under every state: holding
inline constexpr std::uint8_t belief_held = 1u << 1;      // no segment can end now: previous belief kept
inline constexpr std::uint8_t bad_measurement = 1u << 2;  // non-finite or non-unit pose: holding
inline constexpr std::uint8_t not_ready = 1u << 3;        // no model, or reset() not called
}  // namespace step_status

// What eq. 12 integrates the commanded position from.
enum class PositionIntegration : std::uint8_t {
  measured,   // x*_{t+1} = x_t + tau xdot*_t: eq. 12 as pinned (docs/method.md)
  commanded,  // x*_{t+1} = x*_t + tau xdot*_t: as eq. 13 does for q* (docs/method.md)
};

// The orientation GMR conditions on (eq. 10-11) and eq. 13 turns the rate into omega at.
enum class RegressionOrientation : std::uint8_t {
  measured,   // the measured q: eq. 10-11 as printed
  commanded,  // the last commanded q*, the orientation eq. 13 integrates (docs/method.md)
};

// The defaults are the combination the campaign supports (docs/experiments.md, "Ablation");
// paper_options() is the paper's form. Every departure is an extension documented in
// docs/method.md.
struct SkillOptions {
  BeliefKind belief = BeliefKind::occupancy;
  Conditioning conditioning = Conditioning::separate;
  InitialSegment initial_segment = InitialSegment::standard;
  StiffnessLaw stiffness_law = StiffnessLaw::compliant_in_contact;
  PositionIntegration position_integration = PositionIntegration::commanded;
  RegressionOrientation regression_orientation = RegressionOrientation::commanded;
  // > 0: GMR's conditioning offsets bounded to this many standard deviations of each state's
  // pose marginal (gmr.hpp, an extension); 0: eq. 9-11 as printed.
  double conditioning_radius = 3;
  // Eq. 11's conditioning terms scaled by this, in [0, 1] (1: as printed; 0: f* is the
  // belief-weighted state means). A regression fitted to a few demonstrations extrapolates to
  // poses a new one visits (docs/method.md, "Real demonstrations").
  double force_gain = 1;
  // Measured contact g_a = touch_function(|f_a|) from the measured wrench (docs/method.md,
  // "Measured contact"). touch_evidence > 0: the belief sees touch with this error rate and
  // discounts the position along the axes a touching state pushes (0, default: the pose-only
  // belief; no campaign or real-set fold measured a benefit, docs/experiments.md).
  double touch_evidence = 0;
  // log Q of every step scaled by this: 100 Hz samples are strongly correlated, and at 1 the
  // evidence compounds and shortens the belief's durations (1: eq. 7 as printed). At 0.002 the
  // belief follows the durations, the pose correcting it slowly.
  double evidence_weight = 0.002;
  // On: the stiffness drop (eq. 20 with sum h eta g) and the feed-forward force (f* g) wait
  // for measured contact. Off (default): both follow the belief (eq. 20, eq. 11), as in the
  // paper (docs/method.md, "Measured contact").
  bool measured_contact = false;
  // > 0 (N): measured touch is full from no less than this force (touch_function's scale at
  // least a sixth of it, no touch below half of it), for a sensor whose free-space offsets reach
  // the model's touch scale; 0: the model's scale (6 spreads of its quietest state's force).
  double full_touch_force = 0;
  // With measured_contact: f*_a waits for a measured force pointing the way f*_a pushes
  // (f*_a f_a > 0); a force the other way (a lift, an offset) is no surface to push against.
  bool signed_contact_gate = false;
  // With measured_contact: where the gate holds f*_a back, f*_a is the free states' (no touch
  // expectation above 1/2) belief-weighted mean force instead of 0, the force the
  // demonstrations measured there. Off: 0.
  bool gate_to_free_means = false;
  // A state that expects touch (its onset) waits, its duration not counting down, until touch
  // is measured (off by default: no campaign or real-set fold measured a benefit).
  bool contact_clock = false;
  // The mirror for the end of a contact: a state that expects touch where the state it leaves to
  // does not (its release) waits the same way while touch is measured. Off: as before (the
  // contact states end by their durations, however long the contact lasts).
  bool release_clock = false;
  // The mirror for the start of a contact: a state expecting no touch where the state it leaves to
  // expects it (its approach) waits the same way until touch is measured.
  bool approach_clock = false;
  // > 0 (1/s): once touch along a state's push has been measured (touch >= 1/2, the force
  // pointing the way its mean does), the state's segments end at this rate times
  // prod_a (1 - g_a) over the axes it pushes along, as segments of the last state of its contact
  // (the state its run of touching states leaves from): a contact that has ended leaves the
  // contact states now, not when their durations run out. 0 (default): by their durations.
  double release_rate = 0;
  // What of such a state waits: a segment with less than this fraction of the state's expected
  // duration left; one with more counts down (1: the whole segment waits).
  double touch_wait_fraction = 0.25;
  // x* does not advance into a measured contact along an axis the skill pushes along (some
  // state's touch expectation > 1/2: the force channel pushes there); it may move out of it,
  // and it slides freely along the others (friction is no push).
  bool hold_contact_axes = true;
  // Where the stiffness is released and x* lies behind the push ((x* - x) f < 0) or the
  // regressed velocity backs off from it (xdot* f < 0), x* starts from
  // x* - (1 - k / k_max) g (x* - x): a released axis keeps no setpoint offset to spring back
  // with when the stiffness returns (docs/method.md, "Released axes").
  bool follow_released_axes = true;
  // GMR does not condition on the position along the axes a touching state pushes.
  bool mask_pushed_axes = true;
  // > 0 (kg): where the stiffness is released, the wrench adds the damping the release took
  // away (the KRC's damping is a ratio, D = 2 zeta sqrt(k Lambda); Lambda about this mass).
  double contact_damping_mass = 4;
  // That damping resists v - g xdot* (the departure from the regressed velocity where the tool
  // touches) instead of all of v: a touching axis moves at the demonstrated speed unresisted.
  bool damp_relative_to_regression = true;
  // > 0 (1/s): where the regressed rotation is slower than settle_speed, q* is drawn at this
  // rate towards the believed states' orientation given the measured position (E[q | x],
  // conditional_orientation_whitened), the pull fading linearly to 0 at settle_speed. Eq. 13 alone
  // keeps any tilt q* took on; 0: eq. 13 as printed (docs/method.md, "Settling q*").
  double settle_rate = 5;
  double settle_speed = 10;  // deg/s; not > 0: no pull
  // Lost track when the smallest squared Mahalanobis distance of the pose to any state's
  // pose marginal exceeds this (7 degrees of freedom; 1e3 is about 30 standard deviations).
  double lost_track_mahalanobis_squared = 1e3;
  // A measured quaternion is refused when | |q| - 1 | exceeds this.
  double quaternion_norm_tolerance = 1e-3;
};

// The paper's form (Racca et al., IROS 2016): pose-only belief at segment ends, x* from the
// measured x (eq. 12), unbounded GMR, the stiffness and f* from the belief alone.
inline SkillOptions paper_options() {
  SkillOptions o;
  o.belief = BeliefKind::segment_end;
  o.position_integration = PositionIntegration::measured;
  o.regression_orientation = RegressionOrientation::measured;
  o.conditioning_radius = 0;
  o.touch_evidence = 0;
  o.evidence_weight = 1;
  o.measured_contact = false;
  o.contact_clock = false;
  o.hold_contact_axes = false;
  o.follow_released_axes = false;
  o.mask_pushed_axes = false;
  o.contact_damping_mass = 0;
  o.settle_rate = 0;
  return o;
}

// Whether any option reads the measured wrench.
inline bool reads_wrench(const SkillOptions& o) {
  return o.touch_evidence > 0 || o.measured_contact || o.contact_clock || o.release_clock || o.approach_clock || o.release_rate > 0 ||
         o.hold_contact_axes ||
         o.follow_released_axes || o.mask_pushed_axes ||
         o.contact_damping_mass > 0;
}

// One step's output: the impedance command (eq. 14), the belief it came from, the status.
template <class Spec>
struct SkillStep {
  using Scalar = typename Spec::Scalar;
  ImpedanceCommand<Scalar> command{};
  // f*: the force channel's feed-forward (eq. 11 and the force options), the command's wrench
  // before the injected damping (contact_damping_mass) adds to it.
  Vec<Scalar, Spec::ForceDim> force = Vec<Scalar, Spec::ForceDim>::Zero();
  Vec<Scalar, Spec::N> belief = Vec<Scalar, Spec::N>::Zero();  // h
  std::uint8_t status = step_status::not_ready;
};

template <class Spec>
class SkillController {
 public:
  using Scalar = typename Spec::Scalar;
  static constexpr int N = Spec::N;
  static constexpr int F = Spec::ForceDim;

  // Validates and prepares the model; on failure the controller is not ready.
  ModelCheck load(const Model<Spec>& model, const SkillOptions& options = {}) {
    ready_ = false;
    const ModelCheck check = prepare(model, model_);
    if (check.ok()) configure(options);
    return check;
  }

  // Takes an already prepared model (a firmware's flash copy, see incontact export).
  void load_prepared(const PreparedModel<Spec>& prepared, const SkillOptions& options = {}) {
    model_ = prepared;
    configure(options);
  }

  // Starts a reproduction from the measured pose: the belief restarts and q* is seeded.
  bool reset(const Pose<Scalar>& measured) {
    if (!loaded_ || !valid_pose(measured)) return false;
    filter_.reset();
    has_previous_ = false;
    touched_ = 0;
    belief_ = model_.initial;
    last_.command.pose.orientation = on_hemisphere<Scalar>(measured.orientation.normalized(), model_.hemisphere);
    last_.command.pose.position = measured.position;
    last_.command.wrench.setZero();
    last_.force.setZero();
    last_.command.stiffness = modulated_stiffness(model_, belief_, options_.stiffness_law);
    last_.command.damping = model_.damping;
    last_.belief = belief_;
    last_.status = step_status::ok;
    ready_ = true;
    return true;
  }

  // A step without a force measurement: the contact options see no contact.
  SkillStep<Spec> step(const Pose<Scalar>& measured) { return step(measured, Vec<Scalar, 6>::Zero().eval()); }

  // measured: the pose; wrench: the measured wrench [f; t] in the base frame (what the tool
  // exerts), read only by the contact options.
  SkillStep<Spec> step(const Pose<Scalar>& measured, const Vec<Scalar, 6>& wrench) {
    SkillStep<Spec> out = last_;
    if (!ready_) {
      out.status = step_status::not_ready;
      return out;
    }
    if (!valid_pose(measured) || (reads_wrench_ && !all_finite(wrench))) {
      return hold(out, last_.command.pose.position, step_status::bad_measurement);
    }

    const Vec<Scalar, 3> x = measured.position;
    const Quat<Scalar> q = on_hemisphere<Scalar>(measured.orientation.normalized(), model_.hemisphere);
    Vec<Scalar, kPoseDim> pose;
    pose << x, q;

    // Measured contact per force axis (touch_function, docs/method.md).
    Vec<Scalar, F> g = Vec<Scalar, F>::Ones();
    if (reads_wrench_) {
      for (int a = 0; a < F; ++a) g(a) = touch_function(model_.touch_scale(a), std::fabs(wrench(a)));
    }

    // Belief over the states from the pose marginal (eq. 6-8), with measured touch as evidence.
    const PoseLikelihood<Spec> lik = pose_likelihood(model_, pose);
    Vec<Scalar, N> log_q = lik.log_q;
    if (options_.touch_evidence > 0) {
      log_q = touch_log_likelihood(model_, pose, g, static_cast<Scalar>(options_.touch_evidence));
    }
    if (options_.evidence_weight != 1.0) log_q *= static_cast<Scalar>(options_.evidence_weight);
    Vec<Scalar, N> clock = Vec<Scalar, N>::Ones();  // the rate at which each state's segment advances
    if (options_.contact_clock) {
      for (int i = 0; i < N; ++i) {
        for (int a = 0; a < F; ++a) clock(i) *= Scalar(1) - model_.touch_onset(a, i) * (Scalar(1) - g(a));
      }
    }
    if (options_.release_clock || options_.approach_clock) {
      for (int i = 0; i < N; ++i) {
        const int to = leaves_to(i);
        if (to < 0) continue;
        for (int a = 0; a < F; ++a) {
          const Scalar tau = model_.touch_expectation(a, i), tau_to = model_.touch_expectation(a, to);
          if (options_.release_clock) clock(i) *= Scalar(1) - tau * (Scalar(1) - tau_to) * g(a);
          if (options_.approach_clock) clock(i) *= Scalar(1) - (Scalar(1) - tau) * tau_to * (Scalar(1) - g(a));
        }
      }
    }
    if (options_.release_rate > 0) remember_touch(g, wrench);
    const auto release = [&](int i, int& to) { return contact_release(g, i, to); };
    const bool clocked = options_.contact_clock || options_.release_clock || options_.approach_clock;
    if (lik.min_mahalanobis_squared > lost_track_threshold_ ||
        !filter_.update(model_, log_q, options_.initial_segment, clocked ? &clock : nullptr,
                        static_cast<Scalar>(options_.touch_wait_fraction),
                        options_.release_rate > 0 ? &release : nullptr)) {
      return hold(out, x, step_status::lost_track);
    }
    std::uint8_t status = step_status::ok;
    if (!filter_.belief(options_.belief, belief_)) status |= step_status::belief_held;

    // Regression of velocity, quaternion rate and force (eq. 9-11) at [x; q] or [x; q*].
    Mat<Scalar, F, N> pushed;  // how much each state pushes along each axis now: tau g
    for (int i = 0; i < N; ++i) pushed.col(i) = model_.touch_expectation.col(i).cwiseProduct(g);
    Vec<Scalar, kPoseDim> input = pose;
    Vec<Scalar, N> input_distances = lik.mahalanobis_squared;  // the bound's, of the input
    if (options_.regression_orientation == RegressionOrientation::commanded) {
      input.template tail<4>() = last_.command.pose.orientation;
      if (options_.conditioning_radius > 0) input_distances = mahalanobis_squared_at_orientation(model_, lik, input);
    }
    const GmrOutput<Spec> regression =
        regress(model_, belief_, input, options_.conditioning, static_cast<Scalar>(options_.conditioning_radius),
                input_distances, options_.mask_pushed_axes ? &pushed : nullptr, static_cast<Scalar>(options_.force_gain));

    ImpedanceCommand<Scalar>& cmd = out.command;
    cmd.stiffness = modulated_stiffness(model_, belief_, options_.stiffness_law,
                                        options_.measured_contact ? &g : nullptr);  // (eq. 20)
    // Commanded pose: x* from the measured or the last commanded x (eq. 12), q* from the
    // commanded q* (eq. 13).
    Vec<Scalar, 3> origin =
        options_.position_integration == PositionIntegration::commanded ? last_.command.pose.position : x;
    if (options_.follow_released_axes) {
      for (int a = 0; a < 3 && a < F; ++a) {
        const Scalar offset = origin(a) - x(a);
        const bool behind = offset * wrench(a) < Scalar(0);
        const bool leaving = regression.velocity(a) * wrench(a) < Scalar(0);  // demonstrated motion backs off
        if (!behind && !leaving) continue;
        if (!(model_.stiffness_max(a) > Scalar(0))) continue;  // never stiff: nothing released
        // k is within [k_min, k_max], k_min >= 0 (modulated_stiffness, prepare): released in [0, 1].
        const Scalar released = Scalar(1) - cmd.stiffness(a) / model_.stiffness_max(a);
        origin(a) -= released * g(a) * offset;
      }
    }
    Vec<Scalar, 3> velocity = regression.velocity;
    if (options_.hold_contact_axes) {
      for (int a = 0; a < 3 && a < F; ++a) {
        if (model_.pushed_axis(a) && velocity(a) * wrench(a) > Scalar(0)) velocity(a) *= Scalar(1) - g(a);
      }
    }
    cmd.pose.position = origin + model_.period * velocity;
    const Quat<Scalar>& previous_q = last_.command.pose.orientation;
    Vec<Scalar, 3> omega = angular_velocity<Scalar>(regression.orientation_rate, Quat<Scalar>(input.template tail<4>()));
    const Scalar gate =  // the settling's share: 0 while the regressed rotation is fast
        settle_rate_ > Scalar(0) && settle_speed_ > Scalar(0)
            ? std::fmax(Scalar(0), Scalar(1) - omega.norm() / settle_speed_)
            : Scalar(0);
    Quat<Scalar> settled;
    if (gate > Scalar(0) &&
        conditional_orientation_whitened(model_, belief_, lik.whitened_position,
                                         static_cast<Scalar>(options_.conditioning_radius), settled)) {
      const Quat<Scalar> error = quat_multiply<Scalar>(on_hemisphere<Scalar>(settled, previous_q),
                                                       quat_conjugate<Scalar>(previous_q));
      omega += gate * Scalar(2) * settle_rate_ * error.template tail<3>();  // 2 vec(e): ~ the rotation q* -> qbar
    }
    cmd.pose.orientation = integrate_orientation<Scalar>(previous_q, omega, model_.period, model_.hemisphere);
    cmd.wrench.setZero();
    cmd.wrench.template head<F>() = regression.force;
    if (options_.measured_contact) {
      for (int a = 0; a < F; ++a) {
        const bool opposed = options_.signed_contact_gate && !(cmd.wrench(a) * wrench(a) > Scalar(0));
        const Scalar pass = opposed ? Scalar(0) : g(a);
        Scalar held_back = Scalar(0);  // what f*_a falls to where the gate closes
        for (int i = 0; options_.gate_to_free_means && i < N; ++i) {
          if (!touches(i)) held_back += belief_(i) * model_.force_mean(a, i);
        }
        cmd.wrench(a) = cmd.wrench(a) * pass + (Scalar(1) - pass) * held_back;
      }
    }
    out.force = cmd.wrench.template head<F>();
    cmd.damping = model_.damping;
    if (options_.contact_damping_mass > 0 && has_previous_) {
      const Scalar mass = static_cast<Scalar>(options_.contact_damping_mass);
      for (int a = 0; a < 3 && a < F; ++a) {
        const Scalar v = (x(a) - previous_x_(a)) / model_.period;
        const Scalar lost = Scalar(2) * model_.damping(a) * std::sqrt(mass) *
                            (std::sqrt(model_.stiffness_max(a)) - std::sqrt(cmd.stiffness(a)));
        const Scalar reference = options_.damp_relative_to_regression ? g(a) * regression.velocity(a) : Scalar(0);
        cmd.wrench(a) -= lost * (v - reference);
      }
    }
    previous_x_ = x;
    has_previous_ = true;
    out.belief = belief_;
    out.status = status;
    if (!all_finite(cmd)) return hold(last_, x, step_status::lost_track);  // never a NaN towards the robot
    last_ = out;
    return out;
  }

  const PreparedModel<Spec>& model() const { return model_; }
  const SkillOptions& options() const { return options_; }
  bool ready() const { return ready_; }

 private:
  // Whether state i pushes along some axis (pushes_along; the evaluation's contact states).
  bool touches(int i) const { return model_.touch_push_mask[i] != 0; }

  // The release option (SkillOptions::release_rate): touch is remembered per axis and sign.
  static std::uint8_t touch_bit(int a, bool positive) {
    return static_cast<std::uint8_t>(1u << (2 * a + (positive ? 1 : 0)));
  }
  void remember_touch(const Vec<Scalar, F>& g, const Vec<Scalar, 6>& wrench) {
    for (int a = 0; a < 3 && a < F; ++a) {  // the axes a state can push along
      if (g(a) >= Scalar(0.5) && wrench(a) != Scalar(0)) touched_ |= touch_bit(a, wrench(a) > Scalar(0));
    }
  }
  // The share of state i's segments that ends now, and in `to` the state they end as.
  Scalar contact_release(const Vec<Scalar, F>& g, int i, int& to) const {
    Scalar untouched = Scalar(1);
    bool pushes = false;
    for (int a = 0; a < 3 && a < F; ++a) {
      if (!((model_.touch_push_mask[i] >> a) & 1u)) continue;
      if (!(touched_ & touch_bit(a, model_.force_mean(a, i) > Scalar(0)))) continue;
      untouched *= Scalar(1) - g(a);
      pushes = true;
    }
    if (!pushes || !(untouched > Scalar(0))) return Scalar(0);
    // The last touching state of the run from i (bounded: at most N - 1 steps, no cycle back).
    to = i;
    for (int n = 0; n < N - 1; ++n) {
      const int next = leaves_to(to);
      if (next < 0 || next == i || !touches(next)) break;
      to = next;
    }
    return std::fmin(Scalar(1), static_cast<Scalar>(options_.release_rate) * model_.period * untouched);
  }

  // The state i mostly leaves to (the largest a_ij, j != i), -1 for a final state.
  int leaves_to(int i) const {
    int to = -1;
    Scalar best = Scalar(0);
    for (int j = 0; j < N; ++j) {
      if (j != i && model_.transition(i, j) > best) best = model_.transition(i, j), to = j;
    }
    return to;
  }

  void configure(const SkillOptions& options) {
    options_ = options;
    lost_track_threshold_ = static_cast<Scalar>(options.lost_track_mahalanobis_squared);
    quaternion_tolerance_ = static_cast<Scalar>(options.quaternion_norm_tolerance);
    settle_rate_ = static_cast<Scalar>(options.settle_rate);
    settle_speed_ = static_cast<Scalar>(options.settle_speed * kRadiansPerDegree);
    reads_wrench_ = reads_wrench(options);
    for (int a = 0; a < F; ++a) {  // the measured touch's scale only: each state's tau keeps the model's
      model_.touch_scale(a) = std::fmax(model_.touch_scale(a), static_cast<Scalar>(options.full_touch_force / 6));
    }
    filter_.limit_to_support(model_);
    loaded_ = true;
    ready_ = false;
  }

  bool valid_pose(const Pose<Scalar>& p) const {
    if (!all_finite(p.position) || !all_finite(p.orientation)) return false;
    return std::fabs(p.orientation.norm() - Scalar(1)) <= quaternion_tolerance_;
  }

  // Holds still: the commanded position is the given one, the orientation the last commanded,
  // no feed-forward wrench, stiffness k_max (a compliant axis, k_min = 0 in contact, would let
  // the arm drift instead of holding it); the belief is the last one.
  SkillStep<Spec> hold(SkillStep<Spec> out, const Vec<Scalar, 3>& position, std::uint8_t status) {
    out.command.pose.position = position;
    out.command.pose.orientation = last_.command.pose.orientation;
    out.command.wrench.setZero();
    out.force.setZero();
    out.command.stiffness = model_.stiffness_max;
    out.command.damping = model_.damping;
    out.belief = belief_;
    out.status = status;
    last_.command.pose.position = position;
    last_.command.wrench.setZero();
    last_.force.setZero();
    return out;
  }

  PreparedModel<Spec> model_{};
  SkillOptions options_{};
  ForwardFilter<Spec> filter_{};
  Vec<Scalar, N> belief_ = Vec<Scalar, N>::Zero();
  SkillStep<Spec> last_{};
  Scalar lost_track_threshold_ = Scalar(0);
  Scalar quaternion_tolerance_ = Scalar(0);
  Scalar settle_rate_ = Scalar(0);   // 1/s
  Scalar settle_speed_ = Scalar(1);  // rad/s
  Vec<Scalar, 3> previous_x_ = Vec<Scalar, 3>::Zero();  // the last measured position
  bool has_previous_ = false;
  std::uint8_t touched_ = 0;  // release_rate: bit 2a (+1 if positive) once touch along a was measured
  bool reads_wrench_ = false;
  bool loaded_ = false;
  bool ready_ = false;
};

}  // namespace incontact
