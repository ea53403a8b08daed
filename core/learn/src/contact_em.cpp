#include "incontact/learn/contact_em.hpp"

#include <cmath>
#include <limits>

namespace incontact::learn {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

double log_sum(double a, double b) {
  const double m = a > b ? a : b;
  if (m == -kInfinity) return m;
  return m + std::log(std::exp(a - m) + std::exp(b - m));
}

}  // namespace

double contact_mixture_log_density(const ContactMixture<double>& m, double force) {
  const double lc = m.phi > 0 ? std::log(m.phi) + m.log_contact(force) : -kInfinity;
  const double lnc = m.phi < 1 ? std::log(1 - m.phi) + m.log_no_contact(force) : -kInfinity;
  return log_sum(lc, lnc);
}

ContactFitResult fit_contact_mixture(const ScalarSeries& x, const ContactFitOptions& o) {
  ContactFitResult r;
  double n = 0, sum = 0, max = 0;
  for (int s = 0; s < x.count; ++s) {
    for (int t = 0; t < x.lengths[s]; ++t) {
      const double f = std::fabs(x.starts[s][t * x.stride + x.offset]);
      n += 1, sum += f;
      max = f > max ? f : max;
    }
  }
  auto& m = r.mixture;
  const double mean_all = n > 0 ? sum / n : 0;
  if (!(max >= o.mean_min)) {
    // No sample could be in contact: the axis stays stiff (phi = 0, eta = 0).
    m.phi = 0;
    m.rate = clamp(mean_all > 0 ? 1 / mean_all : o.rate_max, o.rate_min, o.rate_max);
    m.mean = o.mean_min;
    m.stddev = o.stddev_min > 1 ? o.stddev_min : 1.0;
    r.no_contact = true;
    for (int s = 0; s < x.count; ++s) {
      for (int t = 0; t < x.lengths[s]; ++t) {
        r.log_likelihood += m.log_no_contact(std::fabs(x.starts[s][t * x.stride + x.offset]));
      }
    }
    return r;
  }
  // Initialisation: split at the larger of the overall mean and mean_min.
  const double split = mean_all > o.mean_min ? mean_all : o.mean_min;
  double nc = 0, sc = 0, scc = 0, nn = 0, sn = 0;
  for (int s = 0; s < x.count; ++s) {
    for (int t = 0; t < x.lengths[s]; ++t) {
      const double f = std::fabs(x.starts[s][t * x.stride + x.offset]);
      if (f >= split) {
        nc += 1, sc += f, scc += f * f;
      } else {
        nn += 1, sn += f;
      }
    }
  }
  m.phi = clamp(nc / n, 0.01, 0.99);
  m.mean = clamp(sc / nc, o.mean_min, kInfinity);
  const double var0 = scc / nc - (sc / nc) * (sc / nc);
  m.stddev = std::sqrt(var0 > o.stddev_min * o.stddev_min ? var0 : o.stddev_min * o.stddev_min);
  m.rate = clamp(nn > 0 && sn > 0 ? nn / sn : o.rate_max, o.rate_min, o.rate_max);

  double previous = -kInfinity;
  for (int iteration = 0; iteration < o.max_iterations; ++iteration) {
    // E-step: responsibilities of contact; sufficient statistics. Per-iteration constants
    // hoisted so each sample costs one exp and one log1p.
    const double log_c0 = m.phi > 0 ? std::log(m.phi) - std::log(m.stddev) - 0.91893853320467274178 : -kInfinity;
    const double log_nc0 = m.phi < 1 ? std::log(1 - m.phi) + std::log(m.rate) : -kInfinity;
    const double inv_stddev = 1 / m.stddev;
    double ll = 0, w = 0, wf = 0, wff = 0, v = 0, vf = 0;
    for (int s = 0; s < x.count; ++s) {
      for (int t = 0; t < x.lengths[s]; ++t) {
        const double f = std::fabs(x.starts[s][t * x.stride + x.offset]);
        const double u = (f - m.mean) * inv_stddev;
        const double lc = log_c0 - 0.5 * u * u;
        const double lnc = log_nc0 - m.rate * f;
        double resp, total;
        if (lc >= lnc) {
          const double e = std::exp(lnc - lc);
          resp = 1 / (1 + e);
          total = lc + std::log1p(e);
        } else {
          const double e = std::exp(lc - lnc);
          resp = e / (1 + e);
          total = lnc + std::log1p(e);
        }
        ll += total;
        w += resp, wf += resp * f, wff += resp * f * f;
        v += 1 - resp, vf += (1 - resp) * f;
      }
    }
    r.log_likelihood = ll;
    r.iterations = iteration + 1;
    if (iteration > 0 && std::fabs(ll - previous) <= o.tolerance * std::fabs(ll)) break;
    previous = ll;
    // M-step under the floors.
    m.phi = w / n;
    if (w > 0) {
      m.mean = clamp(wf / w, o.mean_min, kInfinity);
      const double var = wff / w - 2 * m.mean * wf / w + m.mean * m.mean;
      m.stddev = std::sqrt(var > o.stddev_min * o.stddev_min ? var : o.stddev_min * o.stddev_min);
    }
    if (v > 0) m.rate = clamp(vf > 0 ? v / vf : o.rate_max, o.rate_min, o.rate_max);
  }
  return r;
}

}  // namespace incontact::learn
