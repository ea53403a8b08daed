// eq. 6-8 evaluated literally, as the reference for the fast filter: every product of pose
// likelihoods recomputed, O(N^2 t_max^2) per step, in the log domain in double.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "incontact/forward_filter.hpp"

namespace incontact::test {

inline double log_sum_exp(const std::vector<double>& terms) {
  double m = -std::numeric_limits<double>::infinity();
  for (double t : terms) m = std::max(m, t);
  if (!std::isfinite(m)) return m;
  double s = 0;
  for (double t : terms) s += std::exp(t - m);
  return m + std::log(s);
}

inline double safe_log(double v) { return v > 0 ? std::log(v) : -std::numeric_limits<double>::infinity(); }

struct LiteralBelief {
  std::vector<std::vector<double>> segment_end;  // h of eq. 8, [t][i]
  std::vector<std::vector<double>> occupancy;    // P(state i active at t | x_1..t), [t][i]
};

// log_q[t][i] = log Q_i(x_t, q_t) (t from 0); pmf[d-1][i] = pD_i(d); a[j][i] = a_ji.
inline LiteralBelief literal_eq8(const std::vector<std::vector<double>>& log_q, const std::vector<double>& pi,
                                 const std::vector<std::vector<double>>& a,
                                 const std::vector<std::vector<double>>& pmf, int t_max, InitialSegment initial) {
  const int T = static_cast<int>(log_q.size());
  const int N = static_cast<int>(pi.size());
  std::vector<std::vector<double>> log_alpha(T, std::vector<double>(N));
  const auto log_product = [&](int i, int from, int to) {  // sum_{s=from}^{to} log Q_i(s), 1-based
    double s = 0;
    for (int k = from; k <= to; ++k) s += log_q[k - 1][i];
    return s;
  };
  // log b_i,u: a segment of i starts at u (1-based).
  const auto log_start = [&](int i, int u) {
    if (u == 1) return safe_log(pi[i]);
    std::vector<double> terms;
    for (int j = 0; j < N; ++j) terms.push_back(log_alpha[u - 2][j] + safe_log(a[j][i]));
    return log_sum_exp(terms);
  };
  for (int t = 1; t <= T; ++t) {
    for (int i = 0; i < N; ++i) {
      std::vector<double> terms;
      if (initial == InitialSegment::printed && t == 1) {
        terms.push_back(safe_log(pi[i]) + log_q[0][i]);  // eq. 6 as printed
      } else {
        for (int d = 1; d <= std::min(t_max, t - 1); ++d) {  // eq. 8
          for (int j = 0; j < N; ++j) {
            terms.push_back(log_alpha[t - d - 1][j] + safe_log(a[j][i]) + safe_log(pmf[d - 1][i]) +
                            log_product(i, t - d + 1, t));
          }
        }
        if (initial == InitialSegment::standard && t <= t_max) {  // initial segment (docs/method.md)
          terms.push_back(safe_log(pi[i]) + safe_log(pmf[t - 1][i]) + log_product(i, 1, t));
        }
      }
      log_alpha[t - 1][i] = log_sum_exp(terms);
    }
  }
  LiteralBelief out;
  for (int t = 1; t <= T; ++t) {
    const double norm = log_sum_exp(log_alpha[t - 1]);
    std::vector<double> h(N), occ_log(N);
    for (int i = 0; i < N; ++i) h[i] = std::exp(log_alpha[t - 1][i] - norm);
    out.segment_end.push_back(h);
    // Occupancy by brute force: every segment of i that covers t, by start u and duration d.
    for (int i = 0; i < N; ++i) {
      std::vector<double> terms;
      for (int u = std::max(1, t - t_max + 1); u <= t; ++u) {
        if (initial == InitialSegment::printed && u == 1) {
          if (t == 1) terms.push_back(safe_log(pi[i]) + log_q[0][i]);
          continue;
        }
        const double start = log_start(i, u);
        for (int d = t - u + 1; d <= t_max; ++d) {
          terms.push_back(start + safe_log(pmf[d - 1][i]) + log_product(i, u, t));
        }
      }
      occ_log[i] = log_sum_exp(terms);
    }
    const double occ_norm = log_sum_exp(occ_log);
    std::vector<double> occ(N);
    for (int i = 0; i < N; ++i) occ[i] = std::exp(occ_log[i] - occ_norm);
    out.occupancy.push_back(occ);
  }
  return out;
}

}  // namespace incontact::test
