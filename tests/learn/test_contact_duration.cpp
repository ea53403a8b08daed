// The contact mixture EM (eq. 17) and the duration M-step on the truncated support.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "incontact/learn/contact_em.hpp"
#include "incontact/learn/duration_fit.hpp"
#include "synthetic.hpp"

namespace incontact::learn {
namespace {

ContactFitResult fit(const std::vector<double>& f, const ContactFitOptions& o = {}) {
  const double* start = f.data();
  const int length = static_cast<int>(f.size());
  return fit_contact_mixture(ScalarSeries{&start, &length, 1, 1, 0}, o);
}

TEST(ContactEm, RecoversAKnownMixture) {
  Random rng(5);
  const double phi = 0.3, rate = 2.0, mean = 15.0, stddev = 2.0;
  std::vector<double> f(40000);
  for (double& v : f) {
    if (rng.uniform() < phi) {
      v = mean + stddev * rng.normal();
    } else {
      v = -std::log(1 - rng.uniform()) / rate;
    }
    if (rng.uniform() < 0.5) v = -v;  // the sign of f_j is irrelevant: the EM sees |f_j|
  }
  const ContactFitResult r = fit(f);
  EXPECT_FALSE(r.no_contact);
  EXPECT_NEAR(r.mixture.phi, phi, 0.01);
  EXPECT_NEAR(r.mixture.rate, rate, 0.05);
  EXPECT_NEAR(r.mixture.mean, mean, 0.05);
  EXPECT_NEAR(r.mixture.stddev, stddev, 0.05);
  EXPECT_LT(r.iterations, 500);
  // eq. 18/19: a state whose mean force is the contact mean is in contact, one at 0 is not.
  EXPECT_GT(r.mixture.contact_probability(15.0), 0.999);
  EXPECT_LT(r.mixture.contact_probability(0.2), 1e-6);
}

TEST(ContactEm, AxisThatNeverSeesContact) {
  Random rng(6);
  std::vector<double> noise(5000);
  for (double& v : noise) v = 0.05 * rng.normal();
  ContactFitResult r = fit(noise);
  EXPECT_TRUE(r.no_contact);
  EXPECT_EQ(r.mixture.phi, 0.0);
  EXPECT_TRUE(r.mixture.valid());
  EXPECT_EQ(r.mixture.contact_probability(0.01), 0.0);  // eta = 0: the axis stays stiff
  std::vector<double> zeros(1000, 0.0);
  r = fit(zeros);
  EXPECT_EQ(r.mixture.phi, 0.0);
  EXPECT_EQ(r.mixture.rate, ContactFitOptions{}.rate_max);
  EXPECT_TRUE(r.mixture.valid());
}

TEST(ContactEm, NoiseAboveTheFloorStillGivesNegligibleContact) {
  // Exponential noise of mean 0.3 N, occasionally above mean_min = 1 N, never in contact.
  Random rng(7);
  std::vector<double> f(20000);
  for (double& v : f) v = -0.3 * std::log(1 - rng.uniform());
  const ContactFitResult r = fit(f);
  EXPECT_FALSE(r.no_contact);
  EXPECT_LT(r.mixture.phi, 0.02);
  EXPECT_NEAR(r.mixture.rate, 1 / 0.3, 0.15);
  EXPECT_LT(r.mixture.contact_probability(0.3), 0.01);
  EXPECT_TRUE(r.mixture.valid());
}

TEST(ContactEm, LikelihoodDoesNotDecrease) {
  Random rng(8);
  std::vector<double> f(3000);
  for (double& v : f) v = rng.uniform() < 0.5 ? 8 + 3 * rng.normal() : -std::log(1 - rng.uniform());
  double previous = -kInfinity;
  for (int it = 1; it <= 30; ++it) {
    ContactFitOptions o;
    o.max_iterations = it;
    o.tolerance = 0;
    const double ll = fit(f, o).log_likelihood;
    EXPECT_GE(ll, previous - 1e-9 * std::fabs(ll)) << it;
    previous = ll;
  }
}

// A truncated discrete Gaussian on 1..t_max with its mass piled against d = 1: the exact
// M-step matches the table's moments to the weights' moments; the untruncated (pbdlib)
// moment estimate does not, and scores lower.
TEST(DurationFit, ExactMStepMatchesTruncatedMoments) {
  const int t_max = 40;
  std::vector<double> table(t_max), w(t_max);
  duration_table(2.0, 9.0, t_max, table.data());
  for (int d = 0; d < t_max; ++d) w[d] = 50.0 * table[d];
  DurationLimits limits;
  limits.mean_min = -100;  // let the mean go where the data put it
  limits.relative_sd_max = 1e300;  // the unconstrained M-step (the spread cap: CovarianceFloors.*)
  double mean = 10, var = 50;
  const double start_score = duration_score(w.data(), t_max, mean, var);
  const int steps = fit_duration(w.data(), t_max, limits, mean, var);
  EXPECT_GT(steps, 0);
  EXPECT_NEAR(mean, 2.0, 1e-5);
  EXPECT_NEAR(var, 9.0, 1e-4);
  std::vector<double> fitted(t_max);
  duration_table(mean, var, t_max, fitted.data());
  double m1w = 0, m1p = 0, m2w = 0, m2p = 0, total = 0;
  for (int d = 1; d <= t_max; ++d) {
    total += w[d - 1];
    m1w += w[d - 1] * d, m2w += w[d - 1] * d * d;
    m1p += fitted[d - 1] * d, m2p += fitted[d - 1] * d * d;
  }
  EXPECT_NEAR(m1p, m1w / total, 1e-7);
  EXPECT_NEAR(m2p, m2w / total, 1e-6);
  double mm = 0, mv = 0;
  ASSERT_TRUE(duration_moments(w.data(), t_max, limits, mm, mv));
  EXPECT_GT(mm, 3.0);  // the truncated moments are biased
  EXPECT_GT(duration_score(w.data(), t_max, mean, var), duration_score(w.data(), t_max, mm, mv) + 0.5);
  EXPECT_GT(duration_score(w.data(), t_max, mean, var), start_score);
}

TEST(DurationFit, NeverLowersTheScoreAndRespectsLimits) {
  Random rng(9);
  DurationLimits limits;
  limits.variance_min = 2.0;
  for (int trial = 0; trial < 200; ++trial) {
    const int t_max = 5 + static_cast<int>(rng.uniform() * 100);
    std::vector<double> w(t_max, 0.0);
    const int spikes = 1 + static_cast<int>(rng.uniform() * 4);
    for (int k = 0; k < spikes; ++k) w[static_cast<int>(rng.uniform() * t_max)] += rng.uniform() * 10;
    double mean = 1 + rng.uniform() * t_max, var = 2 + rng.uniform() * 100;
    const double before = duration_score(w.data(), t_max, mean, var);
    fit_duration(w.data(), t_max, limits, mean, var);
    EXPECT_GE(duration_score(w.data(), t_max, mean, var), before) << trial;
    EXPECT_GE(var, limits.variance_min);
    EXPECT_GE(mean, limits.mean_min);
  }
}

TEST(DurationFit, TableIsNormalisedOverItsSupport) {
  std::vector<double> table(30);
  duration_table(29.0, 25.0, 30, table.data());
  double total = 0;
  for (double p : table) total += p;
  EXPECT_NEAR(total, 1.0, 1e-14);
  EXPECT_GT(table[28], table[27]);
  EXPECT_GT(table[28], table[29]);
}

}  // namespace
}  // namespace incontact::learn
