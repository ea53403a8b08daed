// Data-quality checks on a read demonstration set (docs/demo-format.md, "Data-quality
// warnings"): a frozen or stale F/T channel, a force offset in free space, a demonstration far
// from the others. Each finding is a warning naming the file, the columns and the time;
// `train --strict` refuses them.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "incontact/host/format.hpp"
#include "incontact/learn/demo_csv.hpp"

namespace incontact::host {

struct DemoQualityLimits {
  double frozen_seconds = 0.5;      // |f| within frozen_band of a run's first value this long: frozen
  double frozen_band = 0.005;       // N (Nm): a live sensor's noise moves |f| further
  double stale_fraction = 0.3;      // more samples than this with |f| repeating (stale_band): stale
  double stale_band = 0.002;        // N (Nm)
  double contact_share = 0.5;       // contact samples: |f| >= this x the demonstration's 95th percentile
  double free_space_metres = 0.02;  // free space: this far back from the contact surface along -n
  double offset_newtons = 4;        // free-space median |f| this far above the others' median
  double far_ratio = 3;             // median nearest distance this many times the others' median
  double far_metres = 0.01;         // and at least this
  int far_points = 300;             // samples per demonstration in the distance check
};

namespace detail {

inline double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

inline double quantile_of(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// |f| (first = 0) or |torque| (first = 3) of every sample of demonstration d.
template <class Set>
std::vector<double> magnitudes(const Set& set, int d, int first) {
  using L = typename Set::Layout;
  std::vector<double> m(static_cast<std::size_t>(set.length[d]));
  for (int t = 0; t < set.length[d]; ++t) m[t] = set.sequence(d)[t].template segment<3>(L::force + first).norm();
  return m;
}

// Median |f| where the tool is in free space: at least `free_space_metres` back from the
// demonstration's contact surface, along the mean direction n of its contact force (the force
// the tool exerts points into the surface). -1 when the demonstration has no such samples.
template <class Set>
double free_space_force(const Set& set, int d, const DemoQualityLimits& lim) {
  using L = typename Set::Layout;
  const std::vector<double> m = magnitudes(set, d, 0);
  const double contact = lim.contact_share * quantile_of(m, 0.95);
  Vec<double, 3> n = Vec<double, 3>::Zero();
  for (int t = 0; t < set.length[d]; ++t) {
    if (m[t] >= contact) n += set.sequence(d)[t].template segment<3>(L::force);
  }
  if (!(n.norm() > 0)) return -1;
  n.normalize();
  std::vector<double> depth, free;
  for (int t = 0; t < set.length[d]; ++t) {
    if (m[t] >= contact) depth.push_back(n.dot(set.sequence(d)[t].template segment<3>(L::position)));
  }
  const double surface = median_of(depth);
  for (int t = 0; t < set.length[d]; ++t) {
    if (surface - n.dot(set.sequence(d)[t].template segment<3>(L::position)) > lim.free_space_metres) {
      free.push_back(m[t]);
    }
  }
  return free.empty() ? -1 : median_of(free);
}

}  // namespace detail

template <class Set>
std::vector<std::string> demo_quality_warnings(const Set& set, const DemoQualityLimits& lim = {}) {
  using L = typename Set::Layout;
  std::vector<std::string> out;
  const int demos = set.count;
  // Frozen and stale channels, on |f| and |torque| (a frame change turns a frozen reading but
  // keeps its magnitude).
  for (int d = 0; d < demos; ++d) {
    const double tau = set.period[d];
    for (int first = 0; first < Set::kForceDim; first += 3) {
      const char* columns = first == 0 ? "fx,fy,fz" : "tx,ty,tz";
      const char* unit = first == 0 ? "N" : "Nm";
      const std::vector<double> m = detail::magnitudes(set, d, first);
      int run_start = 0, best_start = 0, best_length = 1, repeats = 0;
      for (int t = 1; t <= set.length[d]; ++t) {
        if (t < set.length[d]) repeats += std::fabs(m[t] - m[t - 1]) <= lim.stale_band;
        if (t < set.length[d] && std::fabs(m[t] - m[run_start]) <= lim.frozen_band) continue;
        if (t - run_start > best_length) best_length = t - run_start, best_start = run_start;
        run_start = t;
      }
      if ((best_length - 1) * tau >= lim.frozen_seconds) {
        out.push_back(format("%s: columns %s: t = %.2f-%.2f s: the magnitude stays at %.4g %s for %.2f s (a frozen "
                             "F/T channel?)",
                             set.name[d].data(), columns, best_start * tau, (best_start + best_length - 1) * tau,
                             m[best_start], unit, (best_length - 1) * tau));
      }
      if (set.length[d] > 1 && repeats > lim.stale_fraction * (set.length[d] - 1)) {
        out.push_back(format("%s: columns %s: t = 0.00-%.2f s: the magnitude repeats its previous value in %.0f %% "
                             "of the samples (a stale or slower F/T stream?)",
                             set.name[d].data(), columns, (set.length[d] - 1) * tau,
                             100.0 * repeats / (set.length[d] - 1)));
      }
    }
  }
  if (demos < 3) return out;  // the comparisons below need others to compare with
  // A force offset in free space, against the other demonstrations' free-space median.
  std::vector<double> free(demos);
  for (int d = 0; d < demos; ++d) free[d] = detail::free_space_force(set, d, lim);
  for (int d = 0; d < demos; ++d) {
    std::vector<double> others;
    for (int e = 0; e < demos; ++e) {
      if (e != d && free[e] >= 0) others.push_back(free[e]);
    }
    if (free[d] < 0 || others.empty()) continue;
    const double reference = detail::median_of(others);
    if (free[d] - reference > lim.offset_newtons) {
      out.push_back(format("%s: columns fx,fy,fz: t = 0.00-%.2f s: median |f| %.3g N where the tool is %.0f mm or "
                           "more back from its contact surface, against %.3g N for the others (a force offset in "
                           "free space?)",
                           set.name[d].data(), (set.length[d] - 1) * set.period[d], free[d],
                           lim.free_space_metres * 1000, reference));
    }
  }
  // A demonstration far from the others: the median distance of its positions to the nearest
  // position of any other demonstration.
  std::vector<double> nearest(demos);
  for (int d = 0; d < demos; ++d) {
    const int step_d = std::max(1, set.length[d] / lim.far_points);
    std::vector<double> dist;
    for (int t = 0; t < set.length[d]; t += step_d) {
      const auto x = set.sequence(d)[t].template segment<3>(L::position);
      double best = learn::kInfinity;
      for (int e = 0; e < demos; ++e) {
        if (e == d) continue;
        const int step_e = std::max(1, set.length[e] / lim.far_points);
        for (int s = 0; s < set.length[e]; s += step_e) {
          best = std::min(best, (set.sequence(e)[s].template segment<3>(L::position) - x).squaredNorm());
        }
      }
      dist.push_back(std::sqrt(best));
    }
    nearest[d] = detail::median_of(dist);
  }
  for (int d = 0; d < demos; ++d) {
    std::vector<double> others;
    for (int e = 0; e < demos; ++e) {
      if (e != d) others.push_back(nearest[e]);
    }
    const double reference = detail::median_of(others);
    if (nearest[d] > lim.far_metres && nearest[d] > lim.far_ratio * reference) {
      out.push_back(format("%s: columns x,y,z: t = 0.00-%.2f s: median distance %.3g m to the nearest position of "
                           "another demonstration, against %.3g m for the others (far from the others)",
                           set.name[d].data(), (set.length[d] - 1) * set.period[d], nearest[d], reference));
    }
  }
  return out;
}

}  // namespace incontact::host
