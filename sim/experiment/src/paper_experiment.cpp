#include "incontact/experiment/paper_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "incontact/experiment/named.hpp"
#include "incontact/sim/scene.hpp"

namespace incontact::experiment {
namespace {

const Condition kButton[] = {
    {"1", "pose only, constant k", Feed::pose_only, 0.0, 0.015, 0.543, 10.769, "not pressed"},
    {"2", "pose + force, constant k", Feed::pose_force, 0.0, 0.015, 0.555, 8.301, "not pressed"},
    {"3", "pose + force + stiffness (eq. 20)", Feed::full, 0.0, 0.015, 0.613, 4.737, "pressed"},
    {"4a", "as 3, button 2 cm lower", Feed::full, -0.02, 0.021, 0.534, 5.316, "pressed"},
    {"4b", "as 3, button 2 cm higher", Feed::full, 0.02, 0.016, 0.547, 4.483, "pressed"},
};
const Condition kHandle[] = {
    {"handle", "pose + force + stiffness (eq. 20)", Feed::full, 0.0, 0.023, 2.874, 6.547, "reached the stop"},
};

SkillOptions paper_with(PositionIntegration integration, incontact::BeliefKind belief,
                        incontact::Conditioning conditioning, double radius) {
  SkillOptions o = incontact::paper_options();
  o.position_integration = integration;
  o.belief = belief;
  o.conditioning = conditioning;
  o.conditioning_radius = radius;
  return o;
}

const Variant kVariants[] = {
    {"default", "the library's defaults: the F/T sensor's contact in the command (held, released and masked axes, "
                "damping), x* from x*, occupancy belief, bounded GMR, physical covariance floors (docs/method.md)",
     [] { return SkillOptions{}; }, true},
    {"paper", "segment-end belief (eq. 8), separate conditioning (eq. 11), x* from the measured x (eq. 12 as pinned)",
     [] { return incontact::paper_options(); }, true},
    {"commanded", "as paper, but x* integrated from the last commanded x* (as eq. 13 does for q*)",
     [] { return paper_with(PositionIntegration::commanded, incontact::BeliefKind::segment_end, incontact::Conditioning::separate, 0); },
     true},
    {"occupancy", "occupancy belief, separate conditioning, x* from x*",
     [] { return paper_with(PositionIntegration::commanded, incontact::BeliefKind::occupancy, incontact::Conditioning::separate, 0); },
     true},
    {"joint", "segment-end belief, joint conditioning on [x; q], x* from x*",
     [] { return paper_with(PositionIntegration::commanded, incontact::BeliefKind::segment_end, incontact::Conditioning::joint, 0); },
     true},
    {"bounded", "as commanded, with the conditioning offsets of eq. 9-11 bounded to 3 standard deviations of the "
                "states' support",
     [] { return paper_with(PositionIntegration::commanded, incontact::BeliefKind::segment_end, incontact::Conditioning::separate, 3); },
     true},
    {"touch-evidence", "default, but the belief sees measured touch (touch_evidence 0.02)",
     [] { SkillOptions o; o.touch_evidence = 0.02; return o; }, false},
    {"no-tempering", "default, but log Q untempered (evidence_weight 1)",
     [] { SkillOptions o; o.evidence_weight = 1; return o; }, false},
    {"tempered-0.03", "default, but the evidence weight before (evidence_weight 0.03)",
     [] { SkillOptions o; o.evidence_weight = 0.03; return o; }, false},
    {"measured-contact", "default, but the stiffness drop and f* wait for measured contact (measured_contact on)",
     [] { SkillOptions o; o.measured_contact = true; return o; }, false},
    {"clock", "default, but a state expecting touch waits for it (contact_clock on)",
     [] { SkillOptions o; o.contact_clock = true; return o; }, false},
    {"full-wait", "clock, and the whole of a state expecting touch waits for it (touch_wait_fraction 1)",
     [] { SkillOptions o; o.contact_clock = true; o.touch_wait_fraction = 1; return o; }, false},
    {"no-hold", "default, but x* advances into a measured contact (hold_contact_axes off)",
     [] { SkillOptions o; o.hold_contact_axes = false; return o; }, false},
    {"no-follow", "default, but x* keeps its offset on a released axis (follow_released_axes off)",
     [] { SkillOptions o; o.follow_released_axes = false; return o; }, false},
    {"no-mask", "default, but GMR conditions on the pushed axis (mask_pushed_axes off)",
     [] { SkillOptions o; o.mask_pushed_axes = false; return o; }, false},
    {"no-damping", "default, but no damping injection (contact_damping_mass 0)",
     [] { SkillOptions o; o.contact_damping_mass = 0; return o; }, false},
    {"damping-at-rest", "default, but the injected damping resists all of v (damp_relative_to_regression off)",
     [] { SkillOptions o; o.damp_relative_to_regression = false; return o; }, false},
    {"measured-q", "default, but GMR conditions on the measured q (regression_orientation measured, eq. 10-11)",
     [] { SkillOptions o; o.regression_orientation = incontact::RegressionOrientation::measured; return o; }, false},
    {"measured-x", "default, but x* from the measured x (eq. 12 as pinned)",
     [] { SkillOptions o; o.position_integration = PositionIntegration::measured; return o; }, false},
    {"segment-end", "default, but the segment-end belief (eq. 8)",
     [] { SkillOptions o; o.belief = incontact::BeliefKind::segment_end; return o; }, false},
    {"unbounded", "default, but GMR offsets unbounded (conditioning_radius 0)",
     [] { SkillOptions o; o.conditioning_radius = 0; return o; }, false},
    {"no-settle", "default, but q* from eq. 13 alone, not drawn towards E[q | x] (settle_rate 0)",
     [] { SkillOptions o; o.settle_rate = 0; return o; }, false},
};
constexpr double kLetBack = 2.0 * 3.14159265358979323846 / 180;  // rad: the lever is back
constexpr double kTouch = 1.0;  // N: the tool pushes on the button's cap

// One line on what a button run's press was made of: whether the tool reached the cap, and
// how the feed-forward force and the stiffness compare with the button's preload and click.
std::string press_cause(const Result& r) {
  const sim::ButtonParams b = sim::SceneConfig::button_scene(r.condition->z_offset).button;
  const double click_force = b.preload + b.stiffness * b.click_travel;
  char line[512];
  if (r.contact_time <= 0) {
    std::snprintf(line, sizeof line, "the tool never pushed on the cap (peak push %.1f N)", r.peak_push);
  } else {
    std::snprintf(line, sizeof line,
                  "%.2f s on the cap; the feed-forward pushed at most %.1f N (the cap moves past %.0f N, clicks at "
                  "%.0f N) at stiffness down to %.0f N/m; peak push %.1f N, travel %.2f mm",
                  r.contact_time, r.feedforward_push, b.preload, click_force, r.contact_stiffness, r.peak_push,
                  r.extreme);
  }
  return line;
}

const char* yes_no(bool b) { return b ? "yes" : "no"; }

}  // namespace

Conditions experiment_conditions(bool button) {
  return button ? Conditions{kButton, 5} : Conditions{kHandle, 1};
}

bool select_variants(const std::string& list, std::vector<const Variant*>& out, std::string& error) {
  out.clear();
  if (list.empty()) {
    for (const Variant& v : kVariants)
      if (v.in_table) out.push_back(&v);
    return true;
  }
  return select_named(list, kVariants, sizeof kVariants / sizeof kVariants[0], "variants", "variant", out, error);
}

void score_run(const std::vector<TraceRow>& rows, bool button, double period, Result& r) {
  for (const TraceRow& row : rows) {
    if (button) {
      r.success = r.success || row.scene.click_count > 0;
      r.peak_push = std::max(r.peak_push, -row.measured_wrench[2]);
      r.extreme = std::max(r.extreme, row.scene.button_travel * 1e3);
      if (-row.measured_wrench[2] > kTouch) {
        r.contact_time += period;
        r.feedforward_push = std::max(r.feedforward_push, -row.command.wrench[2]);
        const double k = row.command.stiffness[2];
        r.contact_stiffness = r.contact_stiffness < 0 ? k : std::min(r.contact_stiffness, k);
      }
    } else {
      r.success = r.success || row.scene.reached_stop;
      r.peak_push = std::max(r.peak_push, row.measured_wrench.head<3>().norm());
      r.extreme = std::max(r.extreme, row.scene.lever_angle * 180.0 / 3.14159265358979323846);
    }
    if (row.status & step_status::lost_track) ++r.lost_track_ticks;
  }
  // The handle succeeds as its demonstrations do: the stop reached and the lever let back (2 deg).
  if (!button && !rows.empty()) r.success = r.success && rows.back().scene.lever_angle < kLetBack;
}

void write_table_csv(const std::string& path, const std::vector<Result>& results) {
  std::ofstream f(path);
  f << "condition,variant,position_m,orientation_deg,force_n,success,completed,peak_push_n,extreme,lost_track_ticks,"
       "paper_position_m,paper_orientation_deg,paper_force_n\n";
  char line[512];
  for (const Result& r : results) {
    std::snprintf(line, sizeof line, "%s,%s,%.17g,%.17g,%.17g,%d,%d,%.17g,%.17g,%d,%g,%g,%g\n", r.condition->name,
                  r.variant->name, r.errors.position, r.errors.orientation, r.errors.force, r.success ? 1 : 0,
                  r.completed ? 1 : 0, r.peak_push, r.extreme, r.lost_track_ticks, r.condition->paper_position,
                  r.condition->paper_orientation, r.condition->paper_force);
    f << line;
  }
}

void write_fri_csv(const std::string& path, const std::vector<Result>& results, const std::string& remote) {
  std::ofstream f(path);
  f << "condition,variant,remote,completed,success,lockstep_success,clicks,max_travel_mm,reached_stop,fri_starts,fallbacks,"
       "link_losses,sent,answered,misses,answer_p50_us,answer_p99_us,answer_p999_us,answer_max_us\n";
  char line[768];
  for (const Result& r : results) {
    if (!r.fri_run) continue;
    const FriOutcome& o = r.fri;
    std::snprintf(line, sizeof line, "%s,%s,\"%s\",%d,%d,%d,%d,%.3f,%d,%d,%d,%u,%u,%u,%u,%.0f,%.0f,%.0f,%.0f\n",
                  r.condition->name, r.variant->name, remote.c_str(), r.fri_completed ? 1 : 0, r.fri_success ? 1 : 0,
                  r.success ? 1 : 0, o.clicks, o.max_travel * 1e3, o.reached_stop ? 1 : 0, o.fri_starts, o.fallbacks,
                  o.link_losses, o.sent, o.answered, o.misses, o.answer_p50 * 1e6, o.answer_p99 * 1e6,
                  o.answer_p999 * 1e6, o.answer_max * 1e6);
    f << line;
  }
}

double demonstrated_peak(const std::vector<DemoTrace>& demos) {
  double peak = 0;
  for (const DemoTrace& d : demos)
    for (const DemoSample& x : d) peak = std::max(peak, x.force.norm());
  return peak;
}

void write_faults_csv(const std::string& path, const std::vector<Result>& results, double demo_peak) {
  std::ofstream f(path);
  f << "condition,variant,faults,verdict,success,sim_failed,peak_force_n,demo_peak_n,fri_starts,fallbacks,link_losses,"
       "misses,max_tcp_speed,fault_origin_s,stalled_s,clicks,max_travel_mm,max_lever_deg,reached_stop\n";
  char line[768];
  for (const Result& r : results) {
    for (const FaultRun& run : r.fault_runs) {
      const FriOutcome& o = run.outcome;
      std::snprintf(line, sizeof line, "%s,%s,%s,%s,%d,%d,%.3f,%.3f,%d,%d,%u,%u,%.4f,%.3f,%.3f,%d,%.3f,%.3f,%d\n",
                    r.condition->name, r.variant->name, run.profile->name, to_string(run.verdict), run.success ? 1 : 0,
                    o.sim_failed ? 1 : 0, o.peak_force, demo_peak, o.fri_starts, o.fallbacks, o.link_losses, o.misses,
                    o.max_tcp_speed, o.fault_origin_at, o.stalled_at, o.clicks, o.max_travel * 1e3,
                    o.max_lever_angle * 180.0 / 3.14159265358979323846, o.reached_stop ? 1 : 0);
      f << line;
    }
  }
}

bool select_conditions(const Conditions& all, const std::string& list, std::vector<const Condition*>& out,
                       std::string& error) {
  out.clear();
  if (list.empty()) {
    for (int c = 0; c < all.count; ++c) out.push_back(&all.data[c]);
    return true;
  }
  if (!select_named(list, all.data, static_cast<std::size_t>(all.count), "conditions", "condition", out, error)) {
    return false;
  }
  std::sort(out.begin(), out.end());  // the table's order (its entries are one array)
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return true;
}

void write_report(const std::string& path, const sim::SceneConfig& scene, int states, int demos, int ticks,
                  double period, const std::vector<Result>& results, bool plots, int fri_period_ms,
                  const std::string& training, const std::string& fri_remote) {
  const bool button = scene.kind == sim::SceneKind::button;
  std::ofstream f(path);
  char line[1024];
  f << "# " << (button ? "Button" : "Handle") << " experiment (simulation)\n\n";
  f << "Generated by `incontact experiment " << (button ? "button" : "handle") << "`: " << demos
    << " demonstrations, " << states << " states, closed loop in lockstep (skill at "
    << static_cast<int>(std::lround(1.0 / period)) << " Hz, physics at 1 kHz) for " << ticks
    << " command periods. " << training << " Method, definitions and discussion: docs/experiments.md.\n\n";
  f << "RMSE: per demonstration over the common length (min of the two lengths, samples paired by "
       "time index from the start, no alignment), measured pose (forward kinematics) and F/T force "
       "against the demonstration; Euclidean norm over x y z (m), rotation angle 2 acos|<q, q_d>| (deg), "
       "norm over fx fy fz (N); then averaged over the demonstrations.\n\n";
  if (button) {
    std::snprintf(line, sizeof line, "Success: the button clicked (its travel past %.0f mm, at %.0f N) at least once.",
                  scene.button.click_travel * 1e3, scene.button.click_force());
  } else {
    std::snprintf(line, sizeof line,
                  "Success: the lever reached its %.0f deg stop, and it was let back (below %.0f deg) at the end.",
                  scene.handle.stop_angle * 180 / 3.14159265358979323846, kLetBack * 180 / 3.14159265358979323846);
  }
  f << line << "\n\n";
  for (const Variant& v : kVariants) {
    bool ran = false;
    for (const Result& r : results) ran = ran || r.variant == &v;
    if (!ran) continue;
    f << "## Variant `" << v.name << "`: " << v.what << "\n\n";
    f << "| condition | what is sent | position (m) | orientation (deg) | force (N) | " << (button ? "pressed" : "stop")
      << " | peak push (N) | " << (button ? "max travel (mm)" : "max angle (deg)")
      << " | paper: position / orientation / force | paper outcome |\n";
    f << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Result& r : results) {
      if (r.variant != &v) continue;
      std::snprintf(line, sizeof line, "| %s | %s | %.4f | %.3f | %.3f | %s%s | %.1f | %.2f | %.3f / %.3f / %.3f | %s |\n",
                    r.condition->name, r.condition->what, r.errors.position, r.errors.orientation, r.errors.force,
                    yes_no(r.success), r.completed ? "" : " (stopped: see below)", r.peak_push, r.extreme,
                    r.condition->paper_position, r.condition->paper_orientation, r.condition->paper_force,
                    r.condition->paper_outcome);
      f << line;
    }
    f << "\n";
  }
  bool any_error = false;
  for (const Result& r : results) {
    if (r.completed) continue;
    if (!any_error) f << "## Runs that stopped early\n\n";
    any_error = true;
    f << "- " << r.condition->name << " / " << r.variant->name << ": " << r.error << "\n";
  }
  if (any_error) f << "\n";
  if (button) {
    auto find = [&](const char* c, const char* v) -> const Result* {
      for (const Result& r : results)
        if (std::string(r.condition->name) == c && std::string(r.variant->name) == v) return &r;
      return nullptr;
    };
    for (const char* variant : {"default", "paper", "commanded", "bounded"}) {
      const Result* r1 = find("1", variant);
      const Result* r2 = find("2", variant);
      const Result* r3 = find("3", variant);
      const Result* r4a = find("4a", variant);
      const Result* r4b = find("4b", variant);
      if (!r1 || !r2 || !r3 || !r4a || !r4b) continue;
      f << "## The paper's expectations (variant `" << variant << "`)\n\n";
      f << "- conditions 1 and 2 do not press the button: " << (!r1->success && !r2->success ? "holds" : "DOES NOT HOLD")
        << " (1: " << yes_no(r1->success) << ", 2: " << yes_no(r2->success) << ")\n";
      f << "- conditions 3, 4a and 4b press it: "
        << (r3->success && r4a->success && r4b->success ? "holds" : "DOES NOT HOLD") << " (3: " << yes_no(r3->success)
        << ", 4a: " << yes_no(r4a->success) << ", 4b: " << yes_no(r4b->success) << ")\n";
      const bool order = r3->errors.force < r2->errors.force && r2->errors.force < r1->errors.force;
      std::snprintf(line, sizeof line, "- force RMSE 3 < 2 < 1: %s (%.3f, %.3f, %.3f N)\n",
                    order ? "holds" : "DOES NOT HOLD", r3->errors.force, r2->errors.force, r1->errors.force);
      f << line << "\n";
    }
    f << "## Why the outcomes differ from the paper\n\n"
         "In the paper the skill presses by its feed-forward force: on the cap the stiffness falls (eq. 20) "
         "and the belief moves on through the press states by their durations, whose f* pushes the cap "
         "down. Every run whose outcome differs from the paper's, and what its press was made of:\n\n";
    for (const Result& r : results) {
      const bool paper_pressed = std::string(r.condition->paper_outcome) == "pressed";
      if (r.success == paper_pressed) continue;
      f << "- " << r.condition->name << " / " << r.variant->name << ": " << (r.success ? "pressed" : "not pressed")
        << ", " << press_cause(r) << "\n";
    }
    f << "\nThe variant default is the library's: its belief sees the pose, as the paper's does, but tempered "
         "(evidence weight 0.002) so that it follows the states' durations; its stiffness and feed-forward follow "
         "the belief, as in the paper; and the measured wrench shapes the command: x* held along a measured push, "
         "released axes followed, pushed axes masked in the regression, damping where the stiffness is released "
         "(docs/method.md, \"Measured contact\"). The paper-form variants (paper, commanded, occupancy, joint, "
         "bounded) have none of that: their untempered evidence moves the belief through the states in a fraction "
         "of their durations, so their presses, when there are any, come from the setpoint or the stiffness, not "
         "from the press states' feed-forward (docs/experiments.md, \"Ablation\"). One demonstration set is one "
         "sample: `incontact campaign` counts over many.\n\n";
  } else {
    f << "## The paper's expectation\n\n";
    for (const Result& r : results) {
      f << "- the lever reaches its stop and is let back (variant `" << r.variant->name << "`): " << (r.success ? "holds" : "DOES NOT HOLD")
        << "\n";
    }
    f << "\n";
  }
  bool any_fri = false;
  for (const Result& r : results) any_fri = any_fri || r.fri_run;
  if (any_fri) {
    f << "## The FRI path (real time, two processes over loopback UDP)\n\n";
    if (fri_remote.empty()) {
      f << "Each run again with `incontact robot` as its own process and this one as the remote side "
           "(port::Session, port::SkillRate, the same limits), friOpen(" << fri_period_ms << " ms). RMSE from the "
           "measurement datagrams (float on the wire), one row per skill step.\n\n";
    } else {
      f << "The runs that send the full command, in the variant default, again with `incontact robot` and the "
           "remote side `" << fri_remote << "` as two processes of their own, friOpen(" << fri_period_ms
        << " ms). RMSE from the robot's trace (the measurements as sent), one row per answered cycle in CMD.\n\n";
    }
    f << "| condition | variant | lockstep: " << (button ? "pressed" : "stop") << " | FRI: " << (button ? "pressed" : "stop")
      << " | same outcome | FRI position (m) | FRI orientation (deg) | FRI force (N) | FRI " << (button ? "max travel (mm)" : "max angle (deg)")
      << " | link losses | answer p50 / p99 / max (us) |\n";
    f << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    int same = 0, runs = 0;
    for (const Result& r : results) {
      if (!r.fri_run) continue;
      ++runs;
      same += r.fri_success == r.success ? 1 : 0;
      std::snprintf(line, sizeof line, "| %s | %s | %s | %s%s | %s | %.4f | %.3f | %.3f | %.2f | %u | %.0f / %.0f / %.0f |\n",
                    r.condition->name, r.variant->name, yes_no(r.success), yes_no(r.fri_success),
                    r.fri_completed ? "" : " (stopped: see below)", yes_no(r.fri_success == r.success),
                    r.fri_errors.position, r.fri_errors.orientation, r.fri_errors.force,
                    button ? r.fri.max_travel * 1e3 : r.fri.max_lever_angle * 180.0 / 3.14159265358979323846,
                    r.fri.link_losses, r.fri.answer_p50 * 1e6, r.fri.answer_p99 * 1e6, r.fri.answer_max * 1e6);
      f << line;
    }
    f << "\nSame task outcome in " << same << " of " << runs << " runs.\n\n";
    for (const Result& r : results) {
      if (r.fri_run && !r.fri_completed) f << "- FRI " << r.condition->name << " / " << r.variant->name << ": " << r.fri_error << "\n";
    }
  }
  if (plots) {
    f << "## Figures\n\n";
    if (button) {
      f << "Figures of the variant `commanded` (the paper variant never reaches the button).\n\n";
      f << "- Fig. 3 style, |force| mixture and P(C|F) per axis: ![](fig3_contact_model.png)\n";
      f << "- Fig. 4-5 style, pose and force of condition 3 against the demonstrations and the commanded profile: "
           "![](fig45_reproduction.png)\n";
      f << "- Fig. 6 style, stiffness against the belief (condition 3): ![](fig6_stiffness.png)\n";
      f << "- Fig. 7 style, tool-z force under conditions 1-3: ![](fig7_conditions.png)\n";
      f << "- Fig. 8 style, tool-z force under 4a/4b: ![](fig8_displaced.png)\n";
    } else {
      f << "- Fig. 3 style, |force| mixture and P(C|F) per axis: ![](fig3_contact_model.png)\n";
      f << "- Fig. 4-5 style, pose and force against the demonstrations and the commanded profile: "
           "![](fig45_reproduction.png)\n";
      f << "- Fig. 6 style, stiffness against the belief: ![](fig6_stiffness.png)\n";
    }
  }
}

}  // namespace incontact::experiment
