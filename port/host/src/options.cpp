#include "incontact/host/options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>

namespace incontact::host {

namespace {

enum class Kind : unsigned char { preset, flag, number, choice };

// One skill option: its name, meaning and the field of SkillOptions it sets. A flag is on|off,
// a number lies in [lo, hi] (an end open where said), a choice is one of `words`.
struct SkillRow {
  const char* name;
  const char* meta;  // a number's placeholder: "R"
  const char* help;
  Kind kind;
  bool SkillOptions::*flag = nullptr;
  double SkillOptions::*number = nullptr;
  double lo = 0, hi = 0;
  bool lo_open = false, hi_open = false;
  const char* unit = "";
  std::vector<const char*> words{};
  std::function<int(const SkillOptions&)> get{};
  std::function<void(SkillOptions&, int)> set{};
};

SkillRow preset(const char* name, const char* help) { return {name, "", help, Kind::preset}; }

SkillRow flag(const char* name, bool SkillOptions::*field, const char* help) {
  SkillRow r{name, "", help, Kind::flag};
  r.flag = field;
  return r;
}

SkillRow number(const char* name, const char* meta, double SkillOptions::*field, bool lo_open, double lo, double hi,
                bool hi_open, const char* unit, const char* help) {
  SkillRow r{name, meta, help, Kind::number};
  r.number = field;
  r.lo = lo, r.hi = hi, r.lo_open = lo_open, r.hi_open = hi_open, r.unit = unit;
  return r;
}

template <class Enum>
SkillRow choice(const char* name, Enum SkillOptions::*field, std::vector<std::pair<const char*, Enum>> words,
                const char* help) {
  SkillRow r{name, "", help, Kind::choice};
  std::vector<Enum> values;
  for (const auto& w : words) r.words.push_back(w.first), values.push_back(w.second);
  r.get = [field, values](const SkillOptions& o) {
    int k = 0;
    while (values[static_cast<std::size_t>(k)] != o.*field) ++k;
    return k;
  };
  r.set = [field, values](SkillOptions& o, int k) { o.*field = values[static_cast<std::size_t>(k)]; };
  return r;
}

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// The rows, in the order --help lists them; SkillOptions{} holds every default.
const std::vector<SkillRow>& rows() {
  using O = SkillOptions;
  static const std::vector<SkillRow> table = {
      preset("paper", "start from the paper's form (paper_options(): pose-only belief at segment ends, x* from the "
                      "measured x, unbounded GMR, no extension); later options change it"),
      choice("belief", &O::belief, {{"ends", BeliefKind::segment_end}, {"occupancy", BeliefKind::occupancy}},
             "eq. 8: 'a segment of the state ends at t' or 'the state is active at t'"),
      choice("conditioning", &O::conditioning, {{"separate", Conditioning::separate}, {"joint", Conditioning::joint}},
             "GMR conditions x and q separately (eq. 11 as printed) or jointly on [x; q]"),
      choice("initial-segment", &O::initial_segment,
             {{"standard", InitialSegment::standard}, {"printed", InitialSegment::printed}},
             "the first segment: the standard initial term, or eq. 6-8 as printed (it ends at t = 1)"),
      choice("stiffness-law", &O::stiffness_law,
             {{"compliant", StiffnessLaw::compliant_in_contact},
              {"printed", StiffnessLaw::printed},
              {"constant", StiffnessLaw::constant}},
             "eq. 20 as k_max - sum h eta (k_max - k_min), as printed (k_min + ...), or k_max throughout"),
      choice("integrate", &O::position_integration,
             {{"measured", PositionIntegration::measured}, {"commanded", PositionIntegration::commanded}},
             "eq. 12 integrates x* from the measured x (as printed) or from the last commanded x*"),
      choice("regression-orientation", &O::regression_orientation,
             {{"measured", RegressionOrientation::measured}, {"commanded", RegressionOrientation::commanded}},
             "GMR conditions on the measured q (eq. 10-11 as printed) or on the commanded q*"),
      number("conditioning-radius", "R", &O::conditioning_radius, false, 0, kUnbounded, true, "sd",
             "GMR's conditioning offsets bounded to R standard deviations of each state's pose (0: eq. 9-11 as "
             "printed)"),
      number("force-gain", "L", &O::force_gain, false, 0, 1, false, "",
             "eq. 11's conditioning terms scaled by L (1: as printed; 0: the belief-weighted state means)"),
      number("touch-evidence", "EPS", &O::touch_evidence, false, 0, 0.5, true, "",
             "the belief sees measured touch with this error rate (0: the pose only)"),
      number("evidence-weight", "W", &O::evidence_weight, true, 0, 1, false, "",
             "log Q of each step scaled by W (1: eq. 7 as printed)"),
      flag("measured-contact", &O::measured_contact,
           "the stiffness drop and the feed-forward force wait for measured contact (off: both follow the belief)"),
      number("full-touch-force", "N", &O::full_touch_force, false, 0, 1000, false, "N",
             "measured touch is full from no less than N newtons, none below N / 2 (0: the model's scale)"),
      flag("signed-contact-gate", &O::signed_contact_gate,
           "with measured contact, f* along an axis waits for a measured force pointing the way f* pushes"),
      flag("gate-to-free-means", &O::gate_to_free_means,
           "with measured contact, f* held back by the gate falls to the free states' mean force instead of 0"),
      flag("contact-clock", &O::contact_clock,
           "a state expecting touch waits, its duration not counting down, until touch is measured"),
      flag("release-clock", &O::release_clock,
           "a state ending a contact (its successor expects no touch) waits the same way while touch is measured"),
      flag("approach-clock", &O::approach_clock,
           "a state starting a contact (it expects no touch, its successor does) waits until touch is measured"),
      number("release-rate", "R", &O::release_rate, false, 0, 1000, false, "1/s",
             "once touch along a state's push was measured, its segments end at R per second times the "
             "share of no touch, into the last state of its contact (0: by their durations)"),
      number("touch-wait-fraction", "F", &O::touch_wait_fraction, false, 0, 1, false, "",
             "of a state expecting touch, the last F of its expected duration waits for touch (1: all of it)"),
      flag("hold-contact-axes", &O::hold_contact_axes,
           "x* does not advance into a measured push along an axis the skill pushes along"),
      flag("follow-released-axes", &O::follow_released_axes,
           "where the stiffness is released, x* starts from the measured x"),
      flag("mask-pushed-axes", &O::mask_pushed_axes, "GMR ignores the position along a touching state's push"),
      number("contact-damping-mass", "M", &O::contact_damping_mass, false, 0, 100, false, "kg",
             "damping mass added where the stiffness is released (0: none)"),
      flag("damp-relative-to-regression", &O::damp_relative_to_regression,
           "that damping resists v - g xdot*, the departure from the regressed velocity (off: all of v)"),
      number("settle-rate", "R", &O::settle_rate, false, 0, 100, false, "1/s",
             "rate at which q* is drawn towards E[q | x] while the regressed rotation is slow (0: eq. 13 alone)"),
      number("settle-speed", "W", &O::settle_speed, true, 0, 360, false, "deg/s",
             "regressed rotation speed at which that pull has faded to 0"),
  };
  return table;
}

const SkillRow* find(const std::string& name) {
  for (const SkillRow& r : rows()) {
    if (name == r.name) return &r;
  }
  return nullptr;
}

// "[0, 0.5)", "(0, 360] deg/s", "[0, inf) sd"; "on|off", "ends|occupancy".
std::string range_text(const SkillRow& r) {
  std::string s;
  if (r.kind == Kind::flag) return "on|off";
  if (r.kind == Kind::choice) {
    for (const char* w : r.words) s += (s.empty() ? "" : "|") + std::string(w);
    return s;
  }
  if (r.kind == Kind::preset) return "";
  s = std::string(r.lo_open ? "(" : "[") + number_text(r.lo) + ", " + (std::isinf(r.hi) ? "inf" : number_text(r.hi)) +
      (r.hi_open ? ")" : "]");
  return *r.unit ? s + " " + r.unit : s;
}

bool in_range(const SkillRow& r, double x) {
  return (r.lo_open ? x > r.lo : x >= r.lo) && (r.hi_open ? x < r.hi : x <= r.hi);
}

}  // namespace

const std::vector<OptionInfo>& skill_options() {
  static const std::vector<OptionInfo> table = [] {
    std::vector<OptionInfo> t;
    const SkillOptions defaults{};
    for (const SkillRow& r : rows()) {
      const std::string values = r.kind == Kind::number ? std::string(r.meta) + " in " + range_text(r) : range_text(r);
      t.push_back({r.name, r.kind != Kind::preset, false, r.help, values, skill_option_text(defaults, r.name)});
    }
    return t;
  }();
  return table;
}

bool set_skill_option(SkillOptions& o, const std::string& name, const std::string& value, const std::string& shown,
                      std::string& error) {
  const SkillRow* r = find(name);
  if (r == nullptr) {
    error = "unknown skill option " + shown;
    return false;
  }
  switch (r->kind) {
    case Kind::preset:
      o = paper_options();
      return true;
    case Kind::number: {
      double x = 0;
      if (!parse_number(value, shown, x, error)) return false;
      if (!in_range(*r, x)) {
        error = shown + ": " + value + " is out of range " + range_text(*r);
        return false;
      }
      o.*(r->number) = x;
      return true;
    }
    case Kind::flag:
    case Kind::choice: {
      const std::vector<const char*> words = r->kind == Kind::flag ? std::vector<const char*>{"on", "off"} : r->words;
      for (std::size_t k = 0; k < words.size(); ++k) {
        if (value != words[k]) continue;
        if (r->kind == Kind::flag) o.*(r->flag) = k == 0;
        else r->set(o, static_cast<int>(k));
        return true;
      }
      error = shown + " takes " + words[0];
      for (std::size_t k = 1; k < words.size(); ++k) error += std::string(" or ") + words[k];
      return false;
    }
  }
  return false;
}

std::string skill_option_text(const SkillOptions& o, const std::string& name) {
  const SkillRow* r = find(name);
  if (r == nullptr) return "";
  switch (r->kind) {
    case Kind::preset: return "";
    case Kind::flag: return o.*(r->flag) ? "on" : "off";
    case Kind::number: return number_text(o.*(r->number));
    case Kind::choice: return r->words[static_cast<std::size_t>(r->get(o))];
  }
  return "";
}

std::string options_usage(const std::vector<OptionInfo>& table) {
  std::string s;
  for (const OptionInfo& r : table) {
    s += std::string("  --") + r.name + (r.range.empty() ? "" : " " + r.range);
    s += r.fallback.empty() ? "\n" : "  (default " + r.fallback + ")\n";
    s += std::string("      ") + r.help + "\n";
  }
  return s;
}

std::string options_markdown(const std::vector<OptionInfo>& table) {
  std::string s = "| option | values | default | meaning |\n| --- | --- | --- | --- |\n";
  for (const OptionInfo& r : table) {
    std::string values = r.range.empty() ? "(a flag)" : "";
    for (char c : r.range) values += c == '|' ? std::string("\\|") : std::string(1, c);  // not a cell's end
    std::string help;
    for (const char* c = r.help; *c; ++c) help += *c == '|' ? std::string("\\|") : std::string(1, *c);
    s += std::string("| `--") + r.name + "` | " + values + " | " +
         (r.fallback.empty() ? "" : "`" + r.fallback + "`") + " | " + help + " |\n";
  }
  return s;
}

std::string option_summary(const OptionInfo& r) {
  std::string s = r.help;
  if (!r.range.empty() || !r.fallback.empty()) {
    s += " (" + r.range + (r.range.empty() || r.fallback.empty() ? "" : "; ") +
         (r.fallback.empty() ? "" : "default " + r.fallback) + ")";
  }
  return s;
}

std::string number_text(double x) {
  char buffer[32];
  // At least the integer digits (10, not 1e+01), up to 1e17.
  const int whole = std::isfinite(x) && std::abs(x) >= 1 && std::abs(x) < 1e17
                        ? static_cast<int>(std::floor(std::log10(std::abs(x)))) + 1
                        : 1;
  for (int digits = whole; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
    if (std::strtod(buffer, nullptr) == x) break;
  }
  return buffer;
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
