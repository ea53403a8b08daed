// Explicit-duration EM: the forward pass against a literal segment sum, recovery of a known
// HSMM, the objective never decreasing, the pbdlib-like counted mode, BIC.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <Eigen/Eigenvalues>

#include "incontact/learn/hsmm_train.hpp"
#include "synthetic.hpp"

namespace incontact::learn {
namespace {

constexpr int kForce = 3;
constexpr int kDim = ObservationLayout<kForce>::dim;
constexpr int kMaxStates = 8;
constexpr int kMaxDuration = 256;
constexpr int kMaxSamples = 600;
constexpr int kMaxDemos = 10;
using TrainerT = Trainer<kForce, kMaxStates, kMaxDuration, kMaxSamples, kMaxDemos>;
using Skill = TrainedSkill<kForce, kMaxStates>;
using Truth = test::TrueHsmm<kDim, kMaxStates>;

std::unique_ptr<test::SyntheticSet<kDim, kMaxDemos, kMaxSamples>> draw(const Truth& h, int demos, std::uint64_t seed) {
  return test::draw_set<kDim, kMaxStates, kMaxDemos, kMaxSamples>(h, demos, seed);
}

double log_gauss(const Vec<double, kDim>& z, const Vec<double, kDim>& m, const Mat<double, kDim, kDim>& s) {
  Mat<double, kDim, kDim> l;
  EXPECT_TRUE((cholesky_lower<double, kDim>(s, l)));
  return -0.5 * (mahalanobis_squared<double, kDim>(l, z, m) + log_determinant_from_cholesky<double, kDim>(l) +
                 kDim * std::log(2 * M_PI));
}

double log_add(double a, double b) {
  const double m = a > b ? a : b;
  if (m == -kInfinity) return m;
  return m + std::log(std::exp(a - m) + std::exp(b - m));
}

// log P(O) by the literal segment recursion: F_t(j) = sum_d start_{t-d+1}(j) pD_j(d)
// prod b_j, start_1 = pi, start_s(j) = sum_i F_{s-1}(i) a_ij, P(O) = sum_j F_T(j). O(T^2 N^2).
double reference_log_likelihood(const HsmmParameters<kDim, kMaxStates>& p, const Vec<double, kDim>* z, int len) {
  const int n = p.states;
  std::vector<std::vector<double>> logb(len, std::vector<double>(n));
  for (int t = 0; t < len; ++t)
    for (int j = 0; j < n; ++j) logb[t][j] = log_gauss(z[t], p.mean[j], p.covariance[j]);
  std::vector<std::vector<double>> table(n, std::vector<double>(p.t_max));
  for (int j = 0; j < n; ++j) duration_table(p.duration_mean(j), p.duration_variance(j), p.t_max, table[j].data());
  std::vector<std::vector<double>> end(len, std::vector<double>(n, -kInfinity));
  for (int t = 0; t < len; ++t) {
    for (int j = 0; j < n; ++j) {
      double acc = -kInfinity;
      double prod = 0;
      for (int d = 1; d <= p.t_max && d <= t + 1; ++d) {
        const int s = t - d + 1;  // segment covers s..t
        prod += logb[s][j];
        double start = -kInfinity;
        if (s == 0) {
          start = std::log(p.initial(j));
        } else {
          for (int i = 0; i < n; ++i) start = log_add(start, end[s - 1][i] + std::log(p.transition(i, j)));
        }
        acc = log_add(acc, start + std::log(table[j][d - 1]) + prod);
      }
      end[t][j] = acc;
    }
  }
  double total = -kInfinity;
  for (int j = 0; j < n; ++j) total = log_add(total, end[len - 1][j]);
  return total;
}

TEST(HsmmForward, MatchesLiteralSegmentSum) {
  // A small fully connected model (not left-to-right) so every path term matters.
  const Truth truth = test::make_left_to_right<kDim, kMaxStates>(3, 11, 2.0, 6.0, 2.0);
  auto data = draw(truth, 2, 12);
  HsmmParameters<kDim, kMaxStates> p;
  p.states = 3;
  p.t_max = 14;
  p.initial.head(3) << 0.5, 0.3, 0.2;
  p.transition.topLeftCorner(3, 3) << 0, 0.7, 0.3, 0.4, 0, 0.6, 0.5, 0.5, 0;
  for (int j = 0; j < 3; ++j) {
    p.mean[j] = truth.mean[j];
    p.covariance[j] = (truth.stddev[j].cwiseAbs2() * 4.0).asDiagonal();
    p.duration_mean(j) = 4.0 + j;
    p.duration_variance(j) = 3.0 + j;
  }
  auto trainer = std::make_unique<TrainerT>();
  for (int d = 0; d < 2; ++d) {
    TrainError error;
    int demo;
    data->list.count = 1;
    const auto* z = data->list.data[d];
    data->list.data[0] = z;
    data->list.length[0] = 30;
    const double fast = trainer->log_likelihood(data->list, p, error, demo);
    ASSERT_EQ(error, TrainError::none);
    const double literal = reference_log_likelihood(p, z, 30);
    EXPECT_NEAR(fast, literal, 1e-9 * std::fabs(literal)) << "demo " << d;
    EXPECT_TRUE(std::isfinite(literal));
  }
}

// Two states in order; the demonstration opens with a sample at state 1's mean, 80 sd (3,200
// nats) from state 0, the only state it can be in at t = 1. Scaled by the best of all states,
// the step underflows to zero; the likelihood itself is finite.
struct FarSampleCase {
  Truth truth = test::make_left_to_right<kDim, kMaxStates>(2, 5, 4.0, 12.0, 2.0);
  HsmmParameters<kDim, kMaxStates> p;
  std::vector<Vec<double, kDim>> z;
  double gap_nats = 0;  // log b_1(z_1) - log b_0(z_1)
  FarSampleCase() {
    p.states = 2;
    p.t_max = 24;
    p.initial.head(2) << 1, 0;
    p.transition.topLeftCorner(2, 2) << 0, 1, 0, 0;
    for (int j = 0; j < 2; ++j) {
      truth.mean[j].setConstant(j == 0 ? 0.0 : 1.0);
      p.mean[j] = truth.mean[j];
      p.covariance[j] = Mat<double, kDim, kDim>::Identity() * (j == 0 ? kDim / (80.0 * 80.0) : 1.0);
      p.duration_mean(j) = 12;
      p.duration_variance(j) = 4;
    }
    Random rng(7);
    for (int t = 0; t < 24; ++t) {
      Vec<double, kDim> x = truth.mean[t < 12 ? 0 : 1];
      for (int k = 0; k < kDim; ++k) x(k) += (t < 12 ? 0.01 / std::sqrt(kDim) : 0.5) * rng.normal();
      z.push_back(x);
    }
    z[0] = truth.mean[1];
    gap_nats = log_gauss(z[0], p.mean[1], p.covariance[1]) - log_gauss(z[0], p.mean[0], p.covariance[0]);
  }
};

TEST(HsmmForward, ASampleThousandsOfNatsFromTheReachableStatesKeepsAFiniteLikelihood) {
  FarSampleCase c;
  ASSERT_GT(c.gap_nats, 3000);
  auto trainer = std::make_unique<TrainerT>();
  SequenceList<kDim, kMaxDemos> list;
  list.count = 1;
  list.data[0] = c.z.data();
  list.length[0] = static_cast<int>(c.z.size());
  TrainError error;
  int demo;
  const double fast = trainer->log_likelihood(list, c.p, error, demo);
  ASSERT_EQ(error, TrainError::none) << to_string(error);
  const double literal = reference_log_likelihood(c.p, c.z.data(), list.length[0]);
  ASSERT_TRUE(std::isfinite(literal));
  EXPECT_NEAR(fast, literal, 1e-9 * std::fabs(literal));
}

// log P(O) of an HMM by the literal log-domain forward recursion.
double reference_hmm_log_likelihood(const Vec<double, kMaxStates>& pi, const Mat<double, kMaxStates, kMaxStates>& a,
                                    const HsmmParameters<kDim, kMaxStates>& p, const Vec<double, kDim>* z, int len) {
  const int n = p.states;
  std::vector<double> f(n), g(n);
  for (int j = 0; j < n; ++j) f[j] = std::log(pi(j)) + log_gauss(z[0], p.mean[j], p.covariance[j]);
  for (int t = 1; t < len; ++t) {
    for (int j = 0; j < n; ++j) {
      double acc = -kInfinity;
      for (int i = 0; i < n; ++i) acc = log_add(acc, f[i] + std::log(a(i, j)));
      g[j] = acc + log_gauss(z[t], p.mean[j], p.covariance[j]);
    }
    f = g;
  }
  double total = -kInfinity;
  for (int j = 0; j < n; ++j) total = log_add(total, f[j]);
  return total;
}

TEST(HmmForward, CountedModesForwardKeepsAFiniteLikelihoodForAFarSample) {
  FarSampleCase c;
  auto w = std::make_unique<TrainerT::Workspace>();
  ASSERT_TRUE(w->prepare(c.p));
  w->hmm_initial.setZero();
  w->hmm_initial.head(2) << 1, 0;
  w->hmm_transition.setZero();
  w->hmm_transition.topLeftCorner(2, 2) << 11.0 / 12, 1.0 / 12, 0, 1;
  const int len = static_cast<int>(c.z.size());
  w->emissions(c.z.data(), len, 2);
  w->reset_accumulators(2);
  double ll = 0;
  ASSERT_TRUE(hmm_forward_backward(*w, c.z.data(), len, 2, ll));
  const double literal = reference_hmm_log_likelihood(w->hmm_initial, w->hmm_transition, c.p, c.z.data(), len);
  ASSERT_TRUE(std::isfinite(literal));
  EXPECT_NEAR(ll, literal, 1e-9 * std::fabs(literal));
  // The posteriors still sum to one sample per step.
  EXPECT_NEAR(w->weight[0] + w->weight[1], len, 1e-9 * len);
}

TrainOptions options_for(int states, DurationMode mode, test::ProgressLog* log) {
  TrainOptions o;
  o.states = states;
  o.durations = mode;
  o.max_iterations = 100;
  o.tolerance = 1e-9;
  // The unconstrained estimator (the known HSMMs' spreads are unit-free): the floors and the
  // duration cap have tests of their own (CovarianceFloors.*).
  o.floor = CovarianceFloor::none();
  o.duration_limits.relative_sd_max = 1e300;
  if (log) {
    o.progress = &test::ProgressLog::record;
    o.progress_context = log;
  }
  return o;
}

TEST(HsmmTrain, RecoversKnownLeftToRightHsmm) {
  const Truth truth = test::make_left_to_right<kDim, kMaxStates>(4, 21, 6.0, 40.0, 4.0);
  auto data = draw(truth, 8, 22);
  auto trainer = std::make_unique<TrainerT>();
  auto skill = std::make_unique<Skill>();
  test::ProgressLog log;
  const TrainSummary s = trainer->train(data->list, options_for(4, DurationMode::em, &log), *skill);
  ASSERT_TRUE(s.ok()) << to_string(s.error);
  EXPECT_TRUE(s.converged);
  const auto& h = skill->hsmm;
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT((h.mean[i] - truth.mean[i]).cwiseAbs().maxCoeff(), 0.03) << "state " << i;
    const Vec<double, kDim> var = h.covariance[i].diagonal();
    for (int k = 0; k < kDim; ++k) {
      EXPECT_NEAR(std::sqrt(var(k)), truth.stddev[i](k), 0.25 * truth.stddev[i](k)) << "state " << i << " dim " << k;
    }
    EXPECT_NEAR(h.duration_mean(i), truth.duration_mean[i], 3.0) << "state " << i;
    EXPECT_NEAR(std::sqrt(h.duration_variance(i)), truth.duration_stddev[i], 2.0) << "state " << i;
    if (i + 1 < 4) {
      EXPECT_GT(h.transition(i, i + 1), 1 - 1e-9);
    }
  }
  EXPECT_NEAR(h.initial(0), 1.0, 1e-12);
  EXPECT_EQ(h.transition.row(3).sum(), 0.0);  // final state
}

// t_max of eq. 3 with gamma = 2.
// Every M-step covariance respects Sigma >= diag(floor^2): in the floor-whitened space no
// eigenvalue is below 1. Without the floors the same data give states narrower than them.
TEST(CovarianceFloors, EveryStateRespectsThem) {
  const Truth truth = test::make_left_to_right<kDim, kMaxStates>(4, 21, 6.0, 40.0, 4.0);
  auto data = draw(truth, 8, 22);
  for (const bool floors : {false, true}) {
    TrainOptions o = options_for(4, DurationMode::em, nullptr);
    if (floors) {
      o.floor = CovarianceFloor{0.12, 0.09, 0.11, 0.08, 0.15, 0.1};  // above every true spread (0.05-0.1)
      o.duration_limits.relative_sd_max = 0.05;
    }
    auto trainer = std::make_unique<TrainerT>();
    auto skill = std::make_unique<Skill>();
    ASSERT_TRUE(trainer->train(data->list, o, *skill).ok());
    double lowest = 1e300, widest_duration = 0;
    for (int i = 0; i < 4; ++i) {
      Vec<double, kDim> f;
      for (int k = 0; k < kDim; ++k) {
        f(k) = k < 3 ? 0.12 : k < 6 ? 0.09 : k < 10 ? 0.11 : k < 14 ? 0.08 : 0.15;
      }
      const Mat<double, kDim, kDim> w = f.cwiseInverse().asDiagonal() * skill->hsmm.covariance[i] * f.cwiseInverse().asDiagonal();
      lowest = std::min(lowest, Eigen::SelfAdjointEigenSolver<Mat<double, kDim, kDim>>(w).eigenvalues().minCoeff());
      widest_duration = std::max(widest_duration, std::sqrt(skill->hsmm.duration_variance(i)) / skill->hsmm.duration_mean(i));
    }
    if (floors) {
      EXPECT_GE(lowest, 1 - 1e-9);
      EXPECT_LE(widest_duration, 0.05 + 1e-12);
    } else {
      EXPECT_LT(lowest, 0.5);  // the data alone: narrower than the floors
      EXPECT_GT(widest_duration, 0.05);
    }
  }
}

TEST(HsmmTrain, TMaxFromEquation3) {
  const Truth truth = test::make_left_to_right<kDim, kMaxStates>(4, 31, 6.0, 30.0, 3.0);
  auto data = draw(truth, 3, 32);
  int longest = 0;
  for (int d = 0; d < 3; ++d) longest = std::max(longest, data->list.length[d]);
  auto trainer = std::make_unique<TrainerT>();
  auto skill = std::make_unique<Skill>();
  TrainOptions o = options_for(4, DurationMode::em, nullptr);
  o.max_iterations = 1;
  ASSERT_TRUE(trainer->train(data->list, o, *skill).ok());
  EXPECT_EQ(skill->hsmm.t_max, 2 * ((longest + 3) / 4));
}

void expect_monotone(const test::ProgressLog& log, const char* what) {
  ASSERT_GE(log.count, 3) << what;
  for (int k = 1; k < log.count; ++k) {
    // The objective EM maximises must not decrease beyond rounding of a sum of ~1e4 terms.
    const double slack = 1e-12 * std::fabs(log.entries[k - 1].objective);
    EXPECT_GE(log.entries[k].objective, log.entries[k - 1].objective - slack) << what << " iteration " << k;
    EXPECT_EQ(log.entries[k].iteration, k);
  }
  EXPECT_GT(log.entries[log.count - 1].objective, log.entries[0].objective) << what;
}

TEST(HsmmTrain, ObjectiveNeverDecreasesOnSeveralDataSets) {
  auto trainer = std::make_unique<TrainerT>();
  auto skill = std::make_unique<Skill>();
  struct Case {
    int true_states, states;
    double separation, duration, duration_stddev;
    bool left_to_right;
    std::uint64_t seed;
  };
  const Case cases[] = {
      {4, 4, 6.0, 40.0, 4.0, true, 1},   // the generating N
      {5, 3, 3.0, 30.0, 8.0, true, 2},   // too few states
      {3, 6, 1.5, 50.0, 10.0, true, 3},  // too many states, overlapping Gaussians
      {4, 4, 2.0, 25.0, 6.0, false, 4},  // fully connected start
  };
  for (const Case& c : cases) {
    const Truth truth = test::make_left_to_right<kDim, kMaxStates>(c.true_states, c.seed, c.separation, c.duration,
                                                                   c.duration_stddev);
    auto data = draw(truth, 6, c.seed + 100);
    for (DurationMode mode : {DurationMode::em, DurationMode::counted}) {
      test::ProgressLog log;
      TrainOptions o = options_for(c.states, mode, &log);
      o.left_to_right = c.left_to_right;
      o.max_iterations = 40;
      const TrainSummary s = trainer->train(data->list, o, *skill);
      ASSERT_TRUE(s.ok()) << to_string(s.error);
      expect_monotone(log, mode == DurationMode::em ? "em" : "counted");
    }
  }
}

// The plain log likelihood also never decreases when the regulariser is negligible against
// the data (the covariance prior is the only term between the two).
TEST(HsmmTrain, LogLikelihoodNonDecreasingWithWeakPrior) {
  const Truth truth = test::make_left_to_right<kDim, kMaxStates>(4, 41, 3.0, 35.0, 5.0);
  auto data = draw(truth, 6, 42);
  auto trainer = std::make_unique<TrainerT>();
  auto skill = std::make_unique<Skill>();
  test::ProgressLog log;
  TrainOptions o = options_for(4, DurationMode::em, &log);
  o.covariance_prior_weight = 1e-6;
  ASSERT_TRUE(trainer->train(data->list, o, *skill).ok());
  ASSERT_GE(log.count, 3);
  for (int k = 1; k < log.count; ++k) {
    EXPECT_GE(log.entries[k].log_likelihood,
              log.entries[k - 1].log_likelihood - 1e-12 * std::fabs(log.entries[k - 1].log_likelihood))
        << k;
  }
}

TEST(HsmmTrain, CountedModeRecoversDurationsAndTransitions) {
  const Truth truth = test::make_left_to_right<kDim, kMaxStates>(4, 51, 6.0, 40.0, 4.0);
  auto data = draw(truth, 8, 52);
  auto trainer = std::make_unique<TrainerT>();
  auto skill = std::make_unique<Skill>();
  const TrainSummary s = trainer->train(data->list, options_for(4, DurationMode::counted, nullptr), *skill);
  ASSERT_TRUE(s.ok()) << to_string(s.error);
  const auto& h = skill->hsmm;
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT((h.mean[i] - truth.mean[i]).cwiseAbs().maxCoeff(), 0.03);
    EXPECT_NEAR(h.duration_mean(i), truth.duration_mean[i], 3.0);
    if (i + 1 < 4) {
      EXPECT_EQ(h.transition(i, i + 1), 1.0);
    }
    EXPECT_EQ(h.transition(i, i), 0.0);
  }
  EXPECT_EQ(h.initial(0), 1.0);
  // On well separated data both modes find the same segmentation: same log likelihood to 1e-3,
  // either way (they agree to 15 digits here).
  auto skill_em = std::make_unique<Skill>();
  const TrainSummary e = trainer->train(data->list, options_for(4, DurationMode::em, nullptr), *skill_em);
  ASSERT_TRUE(e.ok());
  std::printf("log likelihood: counted %.15g, em %.15g\n", s.log_likelihood, e.log_likelihood);
  EXPECT_NEAR(e.log_likelihood, s.log_likelihood, 1e-3);
}

TEST(HsmmTrain, BicPicksTheGeneratingNumberOfStates) {
  for (int true_states : {3, 5}) {
    const Truth truth = test::make_left_to_right<kDim, kMaxStates>(true_states, 60 + true_states, 5.0, 30.0, 4.0);
    auto data = draw(truth, 6, 70 + true_states);
    auto trainer = std::make_unique<TrainerT>();
    auto skill = std::make_unique<Skill>();
    int best = 0;
    double best_bic = kInfinity;
    for (int n = 2; n <= 7; ++n) {
      TrainOptions o = options_for(n, DurationMode::em, nullptr);
      o.max_iterations = 60;
      const TrainSummary s = trainer->train(data->list, o, *skill);
      ASSERT_TRUE(s.ok()) << n << ": " << to_string(s.error);
      EXPECT_EQ(s.free_parameters, hsmm_free_parameters(n, kDim));
      if (s.bic < best_bic) best_bic = s.bic, best = n;
    }
    EXPECT_EQ(best, true_states);
  }
}

TEST(HsmmTrain, RejectsTooShortDemonstrationsAndCapacity) {
  const Truth truth = test::make_left_to_right<kDim, kMaxStates>(4, 81, 6.0, 20.0, 0.5);
  auto data = draw(truth, 2, 82);
  auto trainer = std::make_unique<TrainerT>();
  auto skill = std::make_unique<Skill>();
  TrainOptions o = options_for(8, DurationMode::em, nullptr);
  o.min_samples_per_state = 3;
  data->list.length[1] = 20;  // 20 < 8 * 3
  TrainSummary s = trainer->train(data->list, o, *skill);
  EXPECT_EQ(s.error, TrainError::too_few_samples);
  EXPECT_EQ(s.demo, 1);
  o.states = 9;
  EXPECT_EQ(trainer->train(data->list, o, *skill).error, TrainError::states_out_of_range);
  data->list.count = 0;
  o.states = 2;
  EXPECT_EQ(trainer->train(data->list, o, *skill).error, TrainError::no_demonstrations);
}

}  // namespace
}  // namespace incontact::learn
