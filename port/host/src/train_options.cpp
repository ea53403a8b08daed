// The options of `incontact train` by name (train.hpp): one parser for every front end.
#include <algorithm>
#include <string>
#include <vector>

#include "incontact/host/options.hpp"
#include "incontact/host/train.hpp"

namespace incontact::host {

namespace {

// "0", "2000 200" or six values: the shortest of the forms six_values reads.
std::string six_text(const Vec<double, 6>& v) {
  const bool linear = v(0) == v(1) && v(1) == v(2), angular = v(3) == v(4) && v(4) == v(5);
  if (linear && angular && v(0) == v(3)) return number_text(v(0));
  if (linear && angular) return number_text(v(0)) + " " + number_text(v(3));
  std::string s;
  for (int k = 0; k < 6; ++k) s += (k ? " " : "") + number_text(v(k));
  return s;
}

std::string floors_text(const learn::CovarianceFloor& f) {
  if (!f.any()) return "none";
  std::string s;
  for (double x : {f.position, f.velocity, f.orientation, f.orientation_rate, f.force, f.torque}) {
    s += (s.empty() ? "" : ",") + number_text(x);
  }
  return s;
}

}  // namespace

const std::vector<OptionInfo>& train_options() {
  static const std::vector<OptionInfo> table = [] {
    const TrainRequest d{};
    const learn::TrainOptions& o = d.options;
    const std::string max = std::to_string(kTrainMaxStates);
    return std::vector<OptionInfo>{
        {"states", true, false, "number of HSMM states, or auto: the lowest BIC over states-min..states-max",
         "N in 1.." + max + "|auto", ""},
        {"states-min", true, false, "lowest state count auto tries", "N in 1.." + max, std::to_string(d.states_min)},
        {"states-max", true, false, "highest state count auto tries", "N in 1.." + max, std::to_string(d.states_max)},
        {"durations", true, false, "explicit-duration EM, or pbdlib's HMM EM + counted durations", "em|counted",
         o.durations == learn::DurationMode::em ? "em" : "counted"},
        {"wrench", false, false, "6-axis wrench demonstrations (columns tx,ty,tz)", "", ""},
        {"kmin", true, true, "stiffness lower bound: 1 value, 2 (N/m Nm/rad) or 6", "K... >= 0",
         six_text(d.ranges.stiffness_min)},
        {"kmax", true, true, "stiffness upper bound: 1 value, 2 (N/m Nm/rad) or 6", "K... >= kmin",
         six_text(d.ranges.stiffness_max)},
        {"damping", true, true, "normalised damping ratios: 1 value, 2 or 6", "D... >= 0", six_text(d.ranges.damping)},
        {"max-iterations", true, false, "EM iteration cap", "I >= 1", std::to_string(o.max_iterations)},
        {"tolerance", true, false, "stop when the relative objective change is below R", "R >= 0",
         number_text(o.tolerance)},
        {"gamma", true, false, "t_max = G * ceil(T_max / N), eq. 3", "G in (0, 2]", number_text(o.gamma)},
        {"fully-connected", false, false, "start from uniform pi and A instead of left-to-right", "", ""},
        {"covariance-prior", true, false, "weight of the covariance prior, in samples", "NU > 0",
         number_text(o.covariance_prior_weight)},
        {"covariance-prior-relative", true, false, "its scale, a fraction of each dimension's variance", "R >= 0",
         number_text(o.covariance_prior_relative)},
        {"floors", true, false,
         "covariance floors (standard deviations; m, m/s, 1, 1/s, N, Nm; none: off; docs/training.md, \"Floors\")",
         "P,V,Q,R,F[,T] >= 0|none", floors_text(o.floor)},
        {"duration-spread", true, false, "duration standard deviation <= C x its mean (1e300: off)", "C > 0",
         number_text(o.duration_limits.relative_sd_max)},
        {"resample", true, false,
         "resample every demonstration onto the period TAU (linear; the quaternion normalised-linear; "
         "docs/demo-format.md)",
         "TAU in [0.0001, 1] s", ""},
        {"tare", true, false,
         "subtract from each demonstration's wrench its mean over the first S seconds (a sensor offset; "
         "the demonstration must start in free space)",
         "S in [0, 10] s (0: off)", ""},
        {"strict", false, false, "refuse the demonstrations when a data-quality check warns", "", ""},
        {"quiet", false, false, "no per-iteration progress", "", ""},
    };
  }();
  return table;
}

namespace {

// One value (all six axes), two (linear, angular) or six.
bool six_values(const std::vector<std::string>& values, const std::string& shown, Vec<double, 6>& out,
                std::string& error) {
  std::vector<double> x(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!parse_number(values[k], shown, x[k], error)) return false;
  }
  if (x.size() == 1) {
    out.setConstant(x[0]);
  } else if (x.size() == 2) {
    out << x[0], x[0], x[0], x[1], x[1], x[1];
  } else if (x.size() == 6) {
    for (int k = 0; k < 6; ++k) out(k) = x[k];
  } else {
    error = shown + " takes 1, 2 (linear angular) or 6 values";
    return false;
  }
  return true;
}

bool one_int(const std::vector<std::string>& values, const std::string& shown, int& out, std::string& error) {
  long v = 0;
  if (values.size() != 1) {
    error = shown + " takes one value";
    return false;
  }
  if (!parse_integer(values[0], shown, v, error)) return false;
  if (v < -1000000000 || v > 1000000000) {
    error = shown + ": '" + values[0] + "' is out of range";
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

bool one_number(const std::vector<std::string>& values, const std::string& shown, double& out, std::string& error) {
  if (values.size() != 1) {
    error = shown + " takes one value";
    return false;
  }
  return parse_number(values[0], shown, out, error);
}

}  // namespace

bool set_train_option(TrainRequest& rq, const std::string& name, const std::vector<std::string>& values,
                      const std::string& shown, std::string& error) {
  learn::TrainOptions& o = rq.options;
  const bool flag = name == "wrench" || name == "fully-connected" || name == "quiet" || name == "strict";
  if (flag && !values.empty()) {
    error = shown + " takes no value";
    return false;
  }
  if (name == "wrench") {
    rq.wrench = true;
  } else if (name == "fully-connected") {
    o.left_to_right = false;
  } else if (name == "quiet") {
    rq.iterations = false;
  } else if (name == "strict") {
    rq.strict = true;
  } else if (name == "resample") {
    return one_number(values, shown, rq.resample_period, error);
  } else if (name == "tare") {
    return one_number(values, shown, rq.tare_seconds, error);
  } else if (name == "states") {
    if (values.size() == 1 && values[0] == "auto") {
      rq.states = 0;
      return true;
    }
    long v = 0;
    if (values.size() != 1 || !parse_integer(values[0], shown, v, error) || v < 1 || v > kTrainMaxStates) {
      error = shown + " takes 1.." + std::to_string(kTrainMaxStates) + " or auto";
      return false;
    }
    rq.states = static_cast<int>(v);
  } else if (name == "states-min") {
    return one_int(values, shown, rq.states_min, error);
  } else if (name == "states-max") {
    return one_int(values, shown, rq.states_max, error);
  } else if (name == "durations") {
    if (values.size() == 1 && values[0] == "em") {
      o.durations = learn::DurationMode::em;
    } else if (values.size() == 1 && values[0] == "counted") {
      o.durations = learn::DurationMode::counted;
    } else {
      error = shown + " takes em or counted";
      return false;
    }
  } else if (name == "max-iterations") {
    return one_int(values, shown, o.max_iterations, error);
  } else if (name == "tolerance") {
    return one_number(values, shown, o.tolerance, error);
  } else if (name == "gamma") {
    return one_number(values, shown, o.gamma, error);
  } else if (name == "covariance-prior") {
    return one_number(values, shown, o.covariance_prior_weight, error);
  } else if (name == "covariance-prior-relative") {
    return one_number(values, shown, o.covariance_prior_relative, error);
  } else if (name == "floors") {
    learn::CovarianceFloor& f = o.floor;
    if (values.size() == 1 && values[0] == "none") {
      f = learn::CovarianceFloor::none();
      return true;
    }
    const std::string text = values.empty() ? std::string() : values[0];
    double x[6] = {0, 0, 0, 0, 0, f.torque};
    int n = 0;
    std::size_t at = 0;
    while (n < 6 && at <= text.size()) {
      const std::size_t comma = std::min(text.find(',', at), text.size());
      if (!parse_number(text.substr(at, comma - at), shown, x[n], error)) return false;
      ++n;
      at = comma + 1;
      if (comma == text.size()) break;
    }
    if (n < 5 || at < text.size()) {
      error = shown + " takes none or P,V,Q,R,F[,T], got '" + text + "'";
      return false;
    }
    for (double v : x) {
      if (!(v >= 0)) {
        error = shown + ": a floor must not be negative";
        return false;
      }
    }
    f = learn::CovarianceFloor{x[0], x[1], x[2], x[3], x[4], x[5]};
  } else if (name == "duration-spread") {
    if (!one_number(values, shown, o.duration_limits.relative_sd_max, error)) return false;
    if (!(o.duration_limits.relative_sd_max > 0)) {
      error = shown + " must be > 0";
      return false;
    }
  } else if (name == "kmin") {
    return six_values(values, shown, rq.ranges.stiffness_min, error);
  } else if (name == "kmax") {
    return six_values(values, shown, rq.ranges.stiffness_max, error);
  } else if (name == "damping") {
    return six_values(values, shown, rq.ranges.damping, error);
  } else {
    error = "unknown training option " + shown;
    return false;
  }
  return true;
}

bool check_train_request(const TrainRequest& rq, const std::string& prefix, std::string& error) {
  const learn::TrainOptions& o = rq.options;
  const std::string max = std::to_string(kTrainMaxStates);
  if (rq.states < 0 || rq.states > kTrainMaxStates) {
    error = prefix + "states takes 1.." + max + " or auto";
  } else if (!rq.states && (rq.states_min < 1 || rq.states_max > kTrainMaxStates || rq.states_min > rq.states_max)) {
    error = "need 1 <= " + prefix + "states-min <= " + prefix + "states-max <= " + max;
  } else if (o.max_iterations < 1) {
    error = prefix + "max-iterations must be at least 1";
  } else if (!(o.gamma > 0 && o.gamma <= 2)) {
    error = prefix + "gamma must be in (0, 2]";
  } else if (!(o.covariance_prior_weight > 0) || !(o.covariance_prior_relative >= 0)) {
    error = "the covariance prior weight must be > 0 and its relative scale >= 0";
  } else if (!(o.tolerance >= 0)) {
    error = prefix + "tolerance must not be negative";
  } else if (!(rq.resample_period == 0 || (rq.resample_period >= 1e-4 && rq.resample_period <= 1))) {
    error = prefix + "resample takes a period in [0.0001, 1] s";
  } else if (!(rq.tare_seconds >= 0 && rq.tare_seconds <= 10)) {
    error = prefix + "tare takes a time in [0, 10] s (0: off)";
  }
  for (int a = 0; a < 6 && error.empty(); ++a) {
    if (!(rq.ranges.stiffness_min(a) >= 0 && rq.ranges.stiffness_min(a) <= rq.ranges.stiffness_max(a))) {
      error = "need 0 <= " + prefix + "kmin <= " + prefix + "kmax on every axis";
    } else if (!(rq.ranges.damping(a) >= 0)) {
      error = prefix + "damping must be >= 0";
    }
  }
  return error.empty();
}

}  // namespace incontact::host
