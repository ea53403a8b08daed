// EM for the per-axis contact mixture of eq. 17 over F = |f_j|: an exponential (not in
// contact, eq. 15) and a Gaussian (in contact, eq. 16), with floors (docs/training.md).
#pragma once

#include "incontact/contact.hpp"

namespace incontact::learn {

// Samples of one scalar over several sequences: value(s, t) = starts[s][t * stride + offset].
struct ScalarSeries {
  const double* const* starts;
  const int* lengths;
  int count;
  int stride;
  int offset;
};

struct ContactFitOptions {
  double mean_min = 1.0;     // N: the in-contact Gaussian sits at least this far from 0
  double stddev_min = 0.1;   // N
  double rate_min = 1e-3;    // 1/N
  double rate_max = 1e3;     // 1/N (an axis reading exactly 0 would send lambda to infinity)
  int max_iterations = 500;
  double tolerance = 1e-10;  // relative change of the mixture log likelihood
};

struct ContactFitResult {
  ContactMixture<double> mixture;
  int iterations = 0;
  double log_likelihood = 0;  // of |f| under the fitted mixture
  bool no_contact = false;    // every |f| below mean_min: phi = 0 without EM
};

// Fits eq. 17 by EM; every M-step is the exact maximiser under the floors (each bound is a
// clamp of a one-dimensional concave problem), so the likelihood does not decrease.
ContactFitResult fit_contact_mixture(const ScalarSeries& abs_force, const ContactFitOptions& options);

// log of eq. 17 at F >= 0.
double contact_mixture_log_density(const ContactMixture<double>& m, double force);

}  // namespace incontact::learn
