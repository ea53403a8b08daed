#include "incontact/learn/duration_fit.hpp"

#include <cmath>
#include <limits>

namespace incontact::learn {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double log_normaliser(double mean, double variance, int t_max) {
  double max_log = -kInfinity;
  for (int d = 1; d <= t_max; ++d) {
    const double u = d - mean;
    const double lp = -u * u / (2 * variance);
    max_log = lp > max_log ? lp : max_log;
  }
  double total = 0;
  for (int d = 1; d <= t_max; ++d) {
    const double u = d - mean;
    total += std::exp(-u * u / (2 * variance) - max_log);
  }
  return max_log + std::log(total);
}

void clamp(const DurationLimits& limits, double& mean, double& variance) {
  if (!(variance >= limits.variance_min)) variance = limits.variance_min;
  if (variance > limits.variance_max) variance = limits.variance_max;
  if (!(mean >= limits.mean_min)) mean = limits.mean_min;
  if (mean > limits.mean_max) mean = limits.mean_max;
  const double cap = limits.relative_sd_max * mean;
  if (variance > cap * cap) variance = cap * cap > limits.variance_min ? cap * cap : limits.variance_min;
}

}  // namespace

void duration_table(double mean, double variance, int t_max, double* table) {
  const double log_z = log_normaliser(mean, variance, t_max);
  for (int d = 1; d <= t_max; ++d) {
    const double u = d - mean;
    table[d - 1] = std::exp(-u * u / (2 * variance) - log_z);
  }
}

double duration_score(const double* weights, int t_max, double mean, double variance) {
  const double log_z = log_normaliser(mean, variance, t_max);
  double s = 0;
  for (int d = 1; d <= t_max; ++d) {
    if (weights[d - 1] == 0) continue;
    const double u = d - mean;
    s += weights[d - 1] * (-u * u / (2 * variance) - log_z);
  }
  return s;
}

bool duration_moments(const double* weights, int t_max, const DurationLimits& limits, double& mean,
                      double& variance) {
  double w = 0, m = 0;
  for (int d = 1; d <= t_max; ++d) {
    w += weights[d - 1];
    m += weights[d - 1] * d;
  }
  if (!(w > 1e-12)) return false;
  m /= w;
  double v = 0;
  for (int d = 1; d <= t_max; ++d) v += weights[d - 1] * (d - m) * (d - m);
  v /= w;
  mean = m;
  variance = v;
  clamp(limits, mean, variance);
  return true;
}

int fit_duration(const double* weights, int t_max, const DurationLimits& limits, double& mean,
                 double& variance) {
  double w = 0, c = 0;
  for (int d = 1; d <= t_max; ++d) {
    w += weights[d - 1];
    c += weights[d - 1] * d;
  }
  if (!(w > 1e-12)) return 0;
  c /= w;
  double spread = 0;
  for (int d = 1; d <= t_max; ++d) spread += weights[d - 1] * (d - c) * (d - c);
  const double s = std::sqrt(spread / w) > 1 ? std::sqrt(spread / w) : 1.0;
  // Target moments of u = (d - c) / s under the weights.
  double e1 = 0, e2 = 0;
  for (int d = 1; d <= t_max; ++d) {
    const double u = (d - c) / s;
    e1 += weights[d - 1] * u;
    e2 += weights[d - 1] * u * u;
  }
  e1 /= w;
  e2 /= w;

  double best_mean = mean, best_variance = variance;
  double best = duration_score(weights, t_max, mean, variance);
  double mm = mean, mv = variance;
  if (duration_moments(weights, t_max, limits, mm, mv)) {
    const double score = duration_score(weights, t_max, mm, mv);
    if (score > best) best = score, best_mean = mm, best_variance = mv;
  }
  int steps = 0;
  for (int iteration = 0; iteration < 50; ++iteration) {
    // Natural parameters of p(u) ~ exp(a u + b u^2) at the best point.
    const double b = -s * s / (2 * best_variance);
    const double a = s * (best_mean - c) / best_variance;
    double max_log = -kInfinity;
    for (int d = 1; d <= t_max; ++d) {
      const double u = (d - c) / s;
      const double lp = a * u + b * u * u;
      max_log = lp > max_log ? lp : max_log;
    }
    double z = 0, m1 = 0, m2 = 0, m3 = 0, m4 = 0;
    for (int d = 1; d <= t_max; ++d) {
      const double u = (d - c) / s;
      const double p = std::exp(a * u + b * u * u - max_log);
      z += p;
      m1 += p * u;
      m2 += p * u * u;
      m3 += p * u * u * u;
      m4 += p * u * u * u * u;
    }
    m1 /= z, m2 /= z, m3 /= z, m4 /= z;
    const double c11 = m2 - m1 * m1, c12 = m3 - m1 * m2, c22 = m4 - m2 * m2;
    const double det = c11 * c22 - c12 * c12;
    if (!(det > 1e-300)) break;
    const double g1 = e1 - m1, g2 = e2 - m2;
    const double da = (c22 * g1 - c12 * g2) / det;
    const double db = (c11 * g2 - c12 * g1) / det;
    bool improved = false;
    double step = 1.0;
    for (int halving = 0; halving < 30; ++halving, step *= 0.5) {
      const double na = a + step * da, nb = b + step * db;
      if (!(nb < 0)) continue;
      double nv = -s * s / (2 * nb);
      double nm = c + na * nv / s;
      clamp(limits, nm, nv);
      const double score = duration_score(weights, t_max, nm, nv);
      if (score > best) {
        const double gain = score - best;
        best = score, best_mean = nm, best_variance = nv;
        improved = gain > 1e-13 * (std::fabs(score) + 1);
        ++steps;
        break;
      }
    }
    if (!improved) break;
  }
  mean = best_mean;
  variance = best_variance;
  return steps;
}

}  // namespace incontact::learn
