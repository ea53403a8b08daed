#include "incontact/host/options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace incontact::host {

const std::vector<OptionInfo>& skill_options() {
  static const std::vector<OptionInfo> table = {
      {"paper", false, false, "start from the paper's form (paper_options(): pose-only belief at segment ends, "
                              "x* from the measured x, unbounded GMR); later options change it"},
      {"belief", true, false, "ends|occupancy: eq. 8 'segment ends at t' or 'state active at t' (default)"},
      {"conditioning", true, false, "separate|joint: eq. 11 as in the paper (default) or joint on [x; q]"},
      {"initial-segment", true, false, "standard|printed: the first segment (docs/method.md; default standard)"},
      {"stiffness-law", true, false,
       "compliant|printed|constant: eq. 20 (docs/method.md; default compliant in contact), constant: k_max"},
      {"integrate", true, false, "measured|commanded: x* from the measured (eq. 12) or the last commanded x (default)"},
      {"regression-orientation", true, false,
       "measured|commanded: GMR conditions on the measured q (eq. 10-11) or the commanded q* (default)"},
      {"conditioning-radius", true, false,
       "R: bound GMR's conditioning offsets to R standard deviations (default 3; 0: eq. 9-11 as printed)"},
      {"touch-evidence", true, false, "EPS: the belief sees measured touch with this error rate (default 0.02; 0: pose only)"},
      {"evidence-weight", true, false, "W: log Q of each step scaled by W (default 0.002; 1: eq. 7 as printed)"},
      {"measured-contact", true, false, "on|off: stiffness drop and feed-forward wait for measured contact (default off)"},
      {"contact-clock", true, false, "on|off: a state expecting touch waits until touch is measured (default on)"},
      {"force-gain", true, false, "L in [0, 1]: eq. 11's conditioning terms scaled by L (default 1: as printed)"},
      {"release-clock", true, false,
       "on|off: a state ending a contact waits while touch is measured (default off)"},
      {"touch-wait-fraction", true, false,
       "F: of a state expecting touch, the last F of its expected duration waits for touch (default 0.25; 1: all)"},
      {"hold-contact-axes", true, false, "on|off: x* does not advance into a measured push (default on)"},
      {"follow-released-axes", true, false,
       "on|off: where the stiffness is released, x* starts from the measured x (default on)"},
      {"mask-pushed-axes", true, false, "on|off: GMR ignores the position along a touching state's push (default on)"},
      {"contact-damping-mass", true, false, "M: kg of damping injected where the stiffness is released (default 4; 0: off)"},
      {"damp-relative-to-regression", true, false,
       "on|off: that damping resists v - g xdot*, the departure from the regressed velocity (default on), or all of v"},
      {"settle-rate", true, false,
       "R: 1/s at which q* is drawn towards E[q | x] where the regressed rotation is slow (default 5; 0: eq. 13 alone)"},
      {"settle-speed", true, false, "W: deg/s of regressed rotation at which that pull has faded to 0 (default 10)"},
  };
  return table;
}

namespace {

// Sets `out` to the value whose word is `value`; false with "SHOWN takes A or B".
template <class Enum>
bool choose(const std::string& value, const std::string& shown, const char* first, Enum first_value,
            const char* second, Enum second_value, Enum& out, std::string& error) {
  if (value == first) {
    out = first_value;
  } else if (value == second) {
    out = second_value;
  } else {
    error = shown + " takes " + first + " or " + second;
    return false;
  }
  return true;
}

}  // namespace

bool set_skill_option(SkillOptions& o, const std::string& name, const std::string& value, const std::string& shown,
                      std::string& error) {
  if (name == "paper") {
    o = paper_options();
    return true;
  }
  bool* flag = name == "measured-contact" ? &o.measured_contact
               : name == "contact-clock"  ? &o.contact_clock
               : name == "release-clock"  ? &o.release_clock
               : name == "hold-contact-axes" ? &o.hold_contact_axes
               : name == "follow-released-axes" ? &o.follow_released_axes
               : name == "mask-pushed-axes"  ? &o.mask_pushed_axes
               : name == "damp-relative-to-regression" ? &o.damp_relative_to_regression
                                             : nullptr;
  if (flag != nullptr) return choose(value, shown, "on", true, "off", false, *flag, error);
  double* number = name == "touch-evidence"         ? &o.touch_evidence
                   : name == "evidence-weight"      ? &o.evidence_weight
                   : name == "touch-wait-fraction"  ? &o.touch_wait_fraction
                   : name == "contact-damping-mass" ? &o.contact_damping_mass
                   : name == "settle-rate"          ? &o.settle_rate
                   : name == "settle-speed"         ? &o.settle_speed
                                                    : nullptr;
  if (number != nullptr) {
    if (!parse_number(value, shown, *number, error)) return false;
    const bool ok = name == "touch-evidence"        ? *number >= 0 && *number < 0.5
                    : name == "evidence-weight"     ? *number > 0 && *number <= 1
                    : name == "touch-wait-fraction" ? *number >= 0 && *number <= 1
                    : name == "settle-speed"        ? *number > 0 && *number <= 360
                                                    : *number >= 0 && *number <= 100;
    if (!ok) {
      error = shown + ": " + value + " is out of range (touch-evidence 0..0.5, evidence-weight (0, 1], "
                                     "touch-wait-fraction 0..1, contact-damping-mass 0..100 kg, settle-rate "
                                     "0..100 1/s, settle-speed (0, 360] deg/s)";
      return false;
    }
    return true;
  }
  if (name == "belief") {
    return choose(value, shown, "ends", BeliefKind::segment_end, "occupancy", BeliefKind::occupancy, o.belief, error);
  }
  if (name == "conditioning") {
    return choose(value, shown, "separate", Conditioning::separate, "joint", Conditioning::joint, o.conditioning,
                  error);
  }
  if (name == "initial-segment") {
    return choose(value, shown, "standard", InitialSegment::standard, "printed", InitialSegment::printed,
                  o.initial_segment, error);
  }
  if (name == "stiffness-law") {
    if (value == "constant") {
      o.stiffness_law = StiffnessLaw::constant;
      return true;
    }
    if (choose(value, shown, "compliant", StiffnessLaw::compliant_in_contact, "printed", StiffnessLaw::printed,
               o.stiffness_law, error)) {
      return true;
    }
    error += " or constant";
    return false;
  }
  if (name == "integrate") {
    return choose(value, shown, "measured", PositionIntegration::measured, "commanded", PositionIntegration::commanded,
                  o.position_integration, error);
  }
  if (name == "regression-orientation") {
    return choose(value, shown, "measured", RegressionOrientation::measured, "commanded",
                  RegressionOrientation::commanded, o.regression_orientation, error);
  }
  if (name == "conditioning-radius") {
    if (!parse_number(value, shown, o.conditioning_radius, error)) return false;
    if (!(o.conditioning_radius >= 0)) {
      error = shown + " must not be negative";
      return false;
    }
    return true;
  }
  if (name == "force-gain") {
    if (!parse_number(value, shown, o.force_gain, error)) return false;
    if (!(o.force_gain >= 0 && o.force_gain <= 1)) {
      error = shown + ": " + value + " is outside [0, 1]";
      return false;
    }
    return true;
  }
  error = "unknown skill option " + shown;
  return false;
}

bool parse_number(const std::string& text, const std::string& shown, double& out, std::string& error) {
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(out)) {
    error = shown + ": '" + text + "' is not a number";
    return false;
  }
  return true;
}

bool parse_integer(const std::string& text, const std::string& shown, long& out, std::string& error) {
  char* end = nullptr;
  errno = 0;
  out = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0) {
    error = shown + ": '" + text + "' is not an integer";
    return false;
  }
  return true;
}

}  // namespace incontact::host
