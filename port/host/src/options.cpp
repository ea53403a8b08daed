#include "incontact/host/options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace incontact::host {

const std::vector<OptionInfo>& skill_options() {
  static const std::vector<OptionInfo> table = {
      {"belief", true, false, "ends|occupancy: eq. 8 'segment ends at t' (default) or 'state active at t'"},
      {"conditioning", true, false, "separate|joint: eq. 11 as in the paper (default) or joint on [x; q]"},
      {"initial-segment", true, false, "standard|printed: the first segment (docs/method.md; default standard)"},
      {"stiffness-law", true, false, "compliant|printed: eq. 20 (docs/method.md; default compliant in contact)"},
      {"integrate", true, false, "measured|commanded: x* from the measured (eq. 12, default) or the last commanded x"},
      {"conditioning-radius", true, false,
       "R: bound GMR's conditioning offsets to R standard deviations (default 0: eq. 9-11 as printed)"},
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
    return choose(value, shown, "compliant", StiffnessLaw::compliant_in_contact, "printed", StiffnessLaw::printed,
                  o.stiffness_law, error);
  }
  if (name == "integrate") {
    return choose(value, shown, "measured", PositionIntegration::measured, "commanded", PositionIntegration::commanded,
                  o.position_integration, error);
  }
  if (name == "conditioning-radius") {
    if (!parse_number(value, shown, o.conditioning_radius, error)) return false;
    if (!(o.conditioning_radius >= 0)) {
      error = shown + " must not be negative";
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
