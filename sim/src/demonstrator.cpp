#include "incontact/sim/demonstrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "incontact/random.hpp"

namespace incontact::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Quaterniond turn_about(const Vec3& axis, double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis));
}

double min_jerk(double u) {
  u = std::min(1.0, std::max(0.0, u));
  return u * u * u * (10 - 15 * u + 6 * u * u);
}


// The simulated hand: a Cartesian spring-damper from the TCP to a moving target.
struct Hand {
  double k = 1000.0, d = 80.0;  // N/m, N s/m
  double kr = 30.0, dr = 2.0;   // Nm/rad, Nm s/rad
  double press = -1;            // N >= 0: pushes down with this force (damped), not its z spring
  Vec6 wrench(const Simulation& sim, const Vec3& target, const Vec3& target_vel,
              const Eigen::Quaterniond& orient) const {
    const Pose<double> p = sim.tcp_pose();
    const Vec6 v = sim.tcp_twist();
    const Eigen::Vector4d& q = p.orientation;
    Vec6 w;
    w.head<3>() = k * (target - p.position) + d * (target_vel - v.head<3>());
    w.tail<3>() = kr * rotation_error(orient, Eigen::Quaterniond(q[0], q[1], q[2], q[3])) - dr * v.tail<3>();
    if (press >= 0) w(2) = -press - d * v(2);
    return w;
  }
};

// How one demonstration differs from the next: a person's kinesthetic teaching
// (docs/simulator.md, "The demonstrator's variability"); every half-range below is scaled by
// TeachOptions::variability.
struct Variation {
  double tempo;                  // the whole demonstration's time scale, 1 +- 0.15
  std::array<double, 9> timing;  // per-phase time factors, 1 +- 0.15
  double force;                  // push force (button) / depth (handle) factor, 1 +- 0.2
  Vec3 offset;                   // contact point offset, +-2 mm in x and y (narrow near contact)
  Vec3 via;                      // free-space detour at mid-approach: +-1.5 cm x, y; +-0.8 cm z
  double bulge;                  // lateral bulge of the handle's approach, +-4 mm
  Eigen::Quaterniond tilt;       // +-2 degrees about x and y
  double stretch;                // the whole demonstration's length, 1 +- tempo_spread
  Vec3 ft_offset;                // the sensor's force offset (sensor frame), +-ft_offset per axis
};

// Draws in a fixed order; the optional variations come last, so that with their defaults every
// earlier draw, and so every committed fixture, stays the same.
Variation draw(std::uint64_t seed, int index, const TeachOptions& opt) {
  const double scale = opt.variability;
  Random r(seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(index) * 0xd1b54a32d192ed03ULL + 1);
  auto around = [&](double centre, double half) { return centre + scale * r.uniform(-half, half); };
  Variation v;
  for (int i = 0; i < 7; ++i) v.timing[i] = around(1.0, 0.15);
  v.force = around(1.0, opt.force_spread);
  v.offset = Vec3(around(0, 0.002), around(0, 0.002), 0);
  v.bulge = around(0, 0.004);
  const double ax = around(0, 2.0) * kPi / 180, ay = around(0, 2.0) * kPi / 180;
  v.tilt = turn_about(Vec3::UnitX(), ax) * turn_about(Vec3::UnitY(), ay);
  for (int i = 7; i < 9; ++i) v.timing[i] = around(1.0, 0.15);
  v.tempo = around(1.0, 0.15);
  v.via = Vec3(around(0, 0.015), around(0, 0.015), around(0, 0.008));
  v.stretch = around(1.0, opt.tempo_spread);
  for (double& f : v.timing) f *= v.stretch;  // every phase: the button's descent speed too
  for (int i = 0; i < 3; ++i) v.ft_offset[i] = r.uniform(-opt.ft_offset, opt.ft_offset);
  return v;
}

// Runs the simulation with the hand following `script(t, target, orient)` (returns false when
// the script has ended), recording every sample_period.
template <typename Script>
void run(Simulation& sim, const TeachOptions& opt, const Hand& hand, Script script, Demonstration& demo,
         double max_time) {
  const long every = std::max(1L, std::lround(opt.sample_period / sim.dt()));
  Vec3 prev_target = sim.tcp_pose().position;
  long k = 0;
  while (sim.time() < max_time) {
    Vec3 target;
    Eigen::Quaterniond orient;
    if (!script(sim.time(), target, orient)) break;
    const Vec3 target_vel = (target - prev_target) / sim.dt();
    prev_target = target;
    if (sim.steps() % every == 0) {
      DemoSample s;
      s.t = static_cast<double>(k) * opt.sample_period;
      s.pose = sim.tcp_pose();
      s.wrench = sim.tool_wrench();
      demo.samples.push_back(s);
      ++k;
    }
    sim.set_hand_wrench(hand.wrench(sim, target, target_vel, orient));
    if (!sim.step()) {
      demo.error = sim.error();
      return;
    }
  }
}

double peak_force(const Demonstration& d) {
  double peak = 0;
  for (const DemoSample& s : d.samples) peak = std::max(peak, s.wrench.head<3>().norm());
  return peak;
}

// What a scene's demonstration ends with: its success and the scene's words for the summary.
struct Outcome {
  bool success = false;
  const char* verdict = "FAILED";
  std::string detail;
};

// The person's press (docs/simulator.md, "The demonstrator"): a minimum-jerk approach with a
// free-space detour to 5 mm above the cap, a descent at 2 cm/s until the cap pushes back, then
// a press built up to push_force over 1 s (the cap travels, clicks and stops), held 1.6 s,
// relaxed over 0.4 s, and a retreat to the start.
Outcome press_button(Simulation& sim, const SceneConfig& scene, const Variation& v, const TeachOptions& opt,
                     Demonstration& demo) {
  const Vec3 start = sim.tcp_pose().position;
  const Vec3 above = scene.button.top() + Vec3(0, 0, scene.pen.tip_radius + 0.005) + v.offset;
  auto phase = [&](double seconds, int i) { return seconds * v.tempo * v.timing[i]; };
  const double t_dwell = phase(0.5, 0), t_approach = phase(2.6, 1);
  const double touch_speed = 0.02 / (v.tempo * v.timing[2]);  // m/s of the hand's target
  const double t_build = phase(1.0, 3), t_hold = phase(1.6, 4), t_relax = phase(0.4, 4);
  const double t_retreat = phase(1.6, 5), t_end = phase(0.5, 6);
  const double push = opt.push_force * v.force;
  const double t_press_start = t_dwell + t_approach;
  const Eigen::Quaterniond orient = v.tilt;
  Hand hand;
  enum class Step { approach, descend, press, retreat } step = Step::approach;
  double t_step = 0, z_target = above.z(), z_touch = above.z(), f_touch = 0;
  Vec3 retreat_from = above;
  auto script = [&](double t, Vec3& target, Eigen::Quaterniond& q) {
    q = orient;
    if (t < t_dwell) {
      target = start;
      return true;
    }
    if (step == Step::approach) {
      if (t < t_press_start) {
        const double u = (t - t_dwell) / t_approach;
        target = start + min_jerk(u) * (above - start) + std::sin(kPi * u) * v.via;
        return true;
      }
      step = Step::descend;
    }
    if (step == Step::descend) {
      z_target -= touch_speed * sim.dt();
      target = Vec3(above.x(), above.y(), z_target);
      if (sim.contact_force_on_tool().z() > 1.0) {  // the cap pushes back: the person feels the touch
        step = Step::press;
        t_step = t;
        z_touch = sim.tcp_pose().position.z();
        f_touch = hand.k * (z_touch - z_target);
      }
      return t - t_press_start < 8.0;  // gives up after 8 s
    }
    if (step == Step::press) {
      const double u = t - t_step;
      double f = push;
      if (u < t_build) {
        f = f_touch + (push - f_touch) * min_jerk(u / t_build);
      } else if (u > t_build + t_hold) {
        f = push * (1 - min_jerk((u - t_build - t_hold) / t_relax));
      }
      hand.press = f;
      target = Vec3(above.x(), above.y(), z_touch);
      if (u < t_build + t_hold + t_relax) return true;
      hand.press = -1;
      step = Step::retreat;
      t_step = t;
      retreat_from = sim.tcp_pose().position;
    }
    const double u = (t - t_step) / t_retreat;
    target = retreat_from + min_jerk(u) * (start + v.offset - retreat_from);
    return t < t_step + t_retreat + t_end;
  };
  run(sim, opt, hand, script, demo, 40.0);
  const SceneState& st = sim.scene_state();
  Outcome out;
  out.success = demo.error.empty() && st.click_count >= 1 && !st.clicked;
  if (out.success) out.verdict = "clicked";
  out.detail = "clicks " + std::to_string(st.click_count);
  return out;
}

Outcome turn_handle(Simulation& sim, const SceneConfig& scene, const Variation& v, const TeachOptions& opt,
                    Demonstration& demo) {
  const HandleParams& h = scene.handle;
  const Vec3 start = sim.tcp_pose().position;
  const Vec3 hinge = h.hinge();
  const double surface = 0.5 * h.thickness + scene.hand.tip_radius;
  const double depth = 0.008 * v.force;              // hand target below the lever surface
  const double overshoot = 6.0 * kPi / 180;          // target angle beyond the stop
  const double open = 0.5 * (scene.hook.jaw - h.thickness);  // pad above the lever, centred jaw
  const Vec3 grip(v.offset.x(), h.grip + 2 * v.offset.y(), 0);
  auto on_lever = [&](double angle, double below) {  // hand target on the turned lever
    Vec3 r = grip + Vec3(0, 0, surface - below);
    return Vec3(hinge + turn_about(-Vec3::UnitX(), angle) * r);
  };
  // Beside the lever: the jaw's finger clears the lever's -x side by 5 mm.
  const Vec3 slide(-(scene.hook.finger_to + scene.hook.finger_radius + 0.5 * h.width + 0.005), 0, 0);
  const Vec3 beside = on_lever(0, -open) + slide, hooked = on_lever(0, -open);
  const double t_dwell = 0.5 * v.timing[0], t_approach = 1.6 * v.timing[1], t_hook = 0.8 * v.timing[7];
  const double t_turn = 1.6 * v.timing[2], t_hold = 0.4 * v.timing[3], t_return = 1.4 * v.timing[4];
  const double t_release = 0.8 * v.timing[8], t_retreat = 1.3 * v.timing[5], t_end = 0.4 * v.timing[6];
  const double t1 = t_dwell + t_approach, t2 = t1 + t_hook, t3 = t2 + t_turn, t4 = t3 + t_hold;
  const double t5 = t4 + t_return, t6 = t5 + t_release, t7 = t6 + t_retreat, t8 = t7 + t_end;
  const double top = h.stop_angle + overshoot;
  Hand hand;
  hand.k = 1500;
  hand.d = 100;
  // Approach: sideways in the first third (the finger clears the lever's top), down beside the
  // lever; hook: slide the jaw over it; turn it down with the pad to the stop, hold, bring it
  // back up in the jaw; release: slide out; retreat: up, sideways in the last third.
  auto script = [&](double t, Vec3& target, Eigen::Quaterniond& q) {
    double angle = 0;
    if (t < t_dwell) {
      target = start;
    } else if (t < t1) {
      double u = (t - t_dwell) / t_approach;
      Vec3 d = beside - start;
      target = start + Vec3(min_jerk(3 * u) * d.x(), min_jerk(u) * d.y() + v.bulge * std::sin(kPi * u),
                            min_jerk(u) * d.z());
    } else if (t < t2) {
      target = beside + min_jerk((t - t1) / t_hook) * (hooked - beside);
    } else if (t < t5) {
      double below = depth;
      if (t < t3) {
        double u = (t - t2) / t_turn;
        angle = top * min_jerk(u);
        below = -open + (depth + open) * min_jerk(3 * u);
      } else if (t < t4) {
        angle = top;
      } else {
        double u = (t - t4) / t_return;
        angle = top * (1 - min_jerk(u));
        below = depth + (-open - depth) * min_jerk(u);
      }
      target = on_lever(angle, below);
    } else if (t < t6) {
      target = hooked + min_jerk((t - t5) / t_release) * (beside - hooked);
    } else {
      double u = (t - t6) / t_retreat;
      Vec3 d = start - beside;
      target = beside + Vec3(min_jerk(3 * u - 2) * d.x(), min_jerk(u) * d.y(), min_jerk(u) * d.z());
    }
    q = turn_about(-Vec3::UnitX(), angle) * v.tilt;
    return t < t8;
  };
  run(sim, opt, hand, script, demo, 30.0);
  const SceneState& st = sim.scene_state();
  Outcome out;
  out.success = demo.error.empty() && st.reached_stop && st.lever_angle < 2.0 * kPi / 180;
  if (out.success) out.verdict = "reached the stop";
  out.detail = st.reached_stop ? "lever reached its stop" : "lever never at its stop";
  return out;
}

}  // namespace

Demonstration demonstrate(const SceneConfig& scene, std::uint64_t seed, int index, const TeachOptions& options) {
  SimulationConfig cfg;
  cfg.scene = scene;
  cfg.physics = options.physics;
  cfg.sensor = options.sensor;
  cfg.seed = seed * 0xbf58476d1ce4e5b9ULL + static_cast<std::uint64_t>(index) + 7;
  const Variation v = draw(seed, index, options);
  if (options.ft_offset > 0) cfg.sensor.bias.head<3>() += v.ft_offset;
  Simulation sim(cfg);
  Demonstration demo;
  if (!sim.ok()) {
    demo.error = sim.error();
    return demo;
  }
  const Outcome out = scene.kind == SceneKind::button ? press_button(sim, scene, v, options, demo)
                                                      : turn_handle(sim, scene, v, options, demo);
  demo.success = out.success;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s: %s, peak force %.1f N, %zu samples (%.2f s)", out.verdict,
                out.detail.c_str(), peak_force(demo), demo.samples.size(),
                static_cast<double>(demo.samples.size()) * options.sample_period);
  demo.summary = buf;
  return demo;
}

}  // namespace incontact::sim
