// Gaussian durations on the support 1..t_max (eq. 2, sigmaD a variance, the table normalised
// over its support: docs/method.md). Such a table is an exponential family in (d, d^2), so its
// exact M-step is moment matching of the *truncated discrete* distribution, not of the
// untruncated Gaussian (docs/training.md).
#pragma once

namespace incontact::learn {

struct DurationLimits {
  double variance_min = 1.0;    // steps^2
  double variance_max = 1e8;    // steps^2
  double mean_min = 1.0;        // steps
  double mean_max = 1e300;      // steps; the trainer caps it at t_max (the mean stays on the support)
  // sqrt(variance) <= this * mean: a phase's duration varies like a person's phase speed
  // (20-30 %), not over the whole support (docs/training.md, "Floors"). 1e300 = no cap.
  double relative_sd_max = 0.2;
};

// p(d) for d = 1..t_max into table[0..t_max), normalised to sum to 1.
void duration_table(double mean, double variance, int t_max, double* table);

// sum_d weights[d-1] log p(d; mean, variance) over 1..t_max: the durations' part of the EM
// objective.
double duration_score(const double* weights, int t_max, double mean, double variance);

// Weighted mean and variance of d (moments, the pbdlib estimate), variance clamped to limits.
// Returns false when the weights sum to (almost) 0; mean/variance are then untouched.
bool duration_moments(const double* weights, int t_max, const DurationLimits& limits, double& mean,
                      double& variance);

// Generalised M-step for one state: starting from the current (mean, variance), returns
// parameters within the limits whose duration_score is >= the current one (never lower), by
// damped Newton steps on the natural parameters of the truncated family with backtracking.
// Returns the number of Newton steps taken (0: the current parameters were kept or the
// moment estimate was already best).
int fit_duration(const double* weights, int t_max, const DurationLimits& limits, double& mean,
                 double& variance);

}  // namespace incontact::learn
