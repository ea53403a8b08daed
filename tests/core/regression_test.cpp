// GMR (eq. 9-11), pose integration (eq. 12-13), contact model (eq. 18-19), stiffness (eq. 20).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include "incontact/contact.hpp"
#include "incontact/gmr.hpp"
#include "incontact/pose_likelihood.hpp"
#include "incontact/quaternion.hpp"
#include "incontact/stiffness.hpp"
#include "random_model.hpp"

namespace incontact {
namespace {

using D4 = SkillSpec<double, 4, 30>;
using W3 = SkillSpec<double, 3, 30, 6>;
using L = D4::Layout;

// The conditional mean of b given a from the full joint Gaussian, by Eigen's dynamic solver.
Eigen::VectorXd conditional_mean(const Eigen::VectorXd& mu, const Eigen::MatrixXd& s, const std::vector<int>& out,
                                 const std::vector<int>& in, const Eigen::VectorXd& given) {
  Eigen::MatrixXd s_oi(out.size(), in.size()), s_ii(in.size(), in.size());
  Eigen::VectorXd mu_o(out.size()), mu_i(in.size());
  for (std::size_t r = 0; r < out.size(); ++r) {
    mu_o(r) = mu(out[r]);
    for (std::size_t c = 0; c < in.size(); ++c) s_oi(r, c) = s(out[r], in[c]);
  }
  for (std::size_t r = 0; r < in.size(); ++r) {
    mu_i(r) = mu(in[r]);
    for (std::size_t c = 0; c < in.size(); ++c) s_ii(r, c) = s(in[r], in[c]);
  }
  return mu_o + s_oi * s_ii.ldlt().solve(given - mu_i);
}

std::vector<int> range(int from, int n) {
  std::vector<int> v;
  for (int k = 0; k < n; ++k) v.push_back(from + k);
  return v;
}

// A belief with every state between 0.1 and 1 before normalising: each term counts.
template <int N>
Vec<double, N> spread_belief(Random& rng) {
  Vec<double, N> h;
  for (int i = 0; i < N; ++i) h(i) = rng.uniform(0.1, 1.0);
  return h / h.sum();
}

template <class Spec>
void check_gmr_against_conditionals(std::uint64_t seed) {
  constexpr int F = Spec::ForceDim;
  using Lay = typename Spec::Layout;
  Random rng(seed);
  const Model<Spec> m = test::random_model<Spec>(rng, 30);
  PreparedModel<Spec> p;
  ASSERT_TRUE(prepare(m, p).ok());
  const Vec<double, Spec::N> h = spread_belief<Spec::N>(rng);
  Vec<double, kPoseDim> pose;
  pose << 0.52, 0.01, 0.38, 0.99, 0.05, -0.03, 0.08;
  const Eigen::VectorXd x = pose.head<3>(), q = pose.tail<4>(), xq = pose;

  Eigen::VectorXd v_sep = Eigen::VectorXd::Zero(3), r_sep = Eigen::VectorXd::Zero(4), f_sep = Eigen::VectorXd::Zero(F);
  Eigen::VectorXd v_joint = v_sep, r_joint = r_sep, f_joint = f_sep;
  std::vector<int> pose_in = range(Lay::position, 3);
  for (int k : range(Lay::orientation, 4)) pose_in.push_back(k);
  for (int i = 0; i < Spec::N; ++i) {
    const Eigen::VectorXd mu = m.mean.col(i);
    const Eigen::MatrixXd s = m.covariance[i];
    v_sep += h(i) * conditional_mean(mu, s, range(Lay::velocity, 3), range(Lay::position, 3), x);        // (9)
    r_sep += h(i) * conditional_mean(mu, s, range(Lay::orientation_rate, 4), range(Lay::orientation, 4), q);  // (10)
    // (11): two separate conditionings added, each around its own mean.
    const Eigen::VectorXd mu_f = mu.segment(Lay::force, F);
    f_sep += h(i) * (conditional_mean(mu, s, range(Lay::force, F), range(Lay::orientation, 4), q) - mu_f +
                     conditional_mean(mu, s, range(Lay::force, F), range(Lay::position, 3), x));
    v_joint += h(i) * conditional_mean(mu, s, range(Lay::velocity, 3), pose_in, xq);
    r_joint += h(i) * conditional_mean(mu, s, range(Lay::orientation_rate, 4), pose_in, xq);
    f_joint += h(i) * conditional_mean(mu, s, range(Lay::force, F), pose_in, xq);
  }
  const GmrOutput<Spec> sep = regress(p, h, pose, Conditioning::separate);
  const GmrOutput<Spec> joint = regress(p, h, pose, Conditioning::joint);
  EXPECT_LE((sep.velocity - v_sep).norm(), 1e-10 * (1 + v_sep.norm()));
  EXPECT_LE((sep.orientation_rate - r_sep).norm(), 1e-10 * (1 + r_sep.norm()));
  EXPECT_LE((sep.force - f_sep).norm(), 1e-10 * (1 + f_sep.norm()));
  EXPECT_LE((joint.velocity - v_joint).norm(), 1e-10 * (1 + v_joint.norm()));
  EXPECT_LE((joint.orientation_rate - r_joint).norm(), 1e-10 * (1 + r_joint.norm()));
  EXPECT_LE((joint.force - f_joint).norm(), 1e-10 * (1 + f_joint.norm()));
  // The two forms are different regressions: the test above could not pass with one for both.
  EXPECT_GT((sep.force - joint.force).norm(), 1e-6);
}

TEST(Gmr, MatchesTheConditionalGaussianFormula) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) check_gmr_against_conditionals<D4>(seed);
  check_gmr_against_conditionals<W3>(9);
}

// SkillOptions::force_gain: f* = sum_i h_i (mu_f,i + L (E[f | q] - mu_f,i + E[f | x] - mu_f,i)), each
// conditional from the raw covariances; L = 0 gives the belief-weighted state means. Velocity
// and rotation rate do not depend on it.
TEST(Gmr, ForceGainScalesOnlyTheForcesConditioningTerms) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Random rng(seed);
    const Model<D4> m = test::random_model<D4>(rng, 30);
    PreparedModel<D4> p;
    ASSERT_TRUE(prepare(m, p).ok());
    const Vec<double, D4::N> h = spread_belief<D4::N>(rng);
    Vec<double, kPoseDim> pose = p.pose_mean.col(1);
    pose.head<3>() += Vec<double, 3>(0.004, -0.003, 0.002);
    pose.tail<4>() = (pose.tail<4>() + Vec<double, 4>(0.01, -0.02, 0.015, 0.005)).normalized();
    const Eigen::VectorXd x = pose.head<3>(), q = pose.tail<4>();
    for (double gain : {0.0, 0.3, 1.0}) {
      Eigen::VectorXd f = Eigen::VectorXd::Zero(3);
      for (int i = 0; i < D4::N; ++i) {
        const Eigen::VectorXd mu = m.mean.col(i);
        const Eigen::MatrixXd sigma = m.covariance[i];
        const Eigen::VectorXd mu_f = mu.segment(L::force, 3);
        const Eigen::VectorXd terms = conditional_mean(mu, sigma, range(L::force, 3), range(L::orientation, 4), q) -
                                      mu_f + conditional_mean(mu, sigma, range(L::force, 3), range(L::position, 3), x) -
                                      mu_f;
        f += h(i) * (mu_f + gain * terms);
      }
      const Vec<double, D4::N> none = Vec<double, D4::N>::Zero();
      const GmrOutput<D4> out = regress(p, h, pose, Conditioning::separate, 0.0, none, nullptr, gain);
      const GmrOutput<D4> printed = regress(p, h, pose, Conditioning::separate);
      EXPECT_LE((out.force - f).norm(), 1e-10 * (1 + f.norm())) << "gain " << gain;
      EXPECT_EQ(out.velocity, printed.velocity);
      EXPECT_EQ(out.orientation_rate, printed.orientation_rate);
      if (gain == 1.0) {
        EXPECT_EQ(out.force, printed.force);  // bit for bit: the default changes nothing
      }
    }
  }
}

// The bounded offsets (gmr.hpp, SkillOptions::conditioning_radius): inside the radius of every
// state nothing changes; far outside, each state's term is the one at its radius along the same
// ray, so the output no longer grows with the distance.
TEST(Gmr, BoundedOffsetsChangeNothingInsideAndStopGrowingOutside) {
  Random rng(4);
  const Model<D4> m = test::random_model<D4>(rng, 30);
  PreparedModel<D4> p;
  ASSERT_TRUE(prepare(m, p).ok());
  Vec<double, D4::N> h = Vec<double, D4::N>::Zero();
  h(2) = 1.0;  // one state: its term alone
  Vec<double, kPoseDim> at_mean = p.pose_mean.col(2);
  Vec<double, kPoseDim> direction;
  direction << 1, -2, 0.5, 0, 0, 0, 0;
  const double d2_unit = mahalanobis_squared_inverse_diagonal<double, kPoseDim>(
      p.pose_cholesky[2], Vec<double, kPoseDim>(at_mean + direction), p.pose_mean.col(2));
  const Vec<double, kPoseDim> one_sd = direction / std::sqrt(d2_unit);  // 1 standard deviation away
  const Vec<double, kPoseDim> inside = at_mean + 2.0 * one_sd;
  const GmrOutput<D4> free_in = regress(p, h, inside, Conditioning::separate);
  const GmrOutput<D4> bound_in =
      regress(p, h, inside, Conditioning::separate, 3.0, pose_likelihood(p, inside).mahalanobis_squared);
  EXPECT_EQ(free_in.force, bound_in.force);
  EXPECT_EQ(free_in.velocity, bound_in.velocity);
  const GmrOutput<D4> at_radius = regress(p, h, Vec<double, kPoseDim>(at_mean + 3.0 * one_sd), Conditioning::separate);
  const Vec<double, kPoseDim> far_pose = at_mean + 50.0 * one_sd;
  const GmrOutput<D4> far =
      regress(p, h, far_pose, Conditioning::separate, 3.0, pose_likelihood(p, far_pose).mahalanobis_squared);
  EXPECT_LE((far.force - at_radius.force).norm(), 1e-9 * (1 + at_radius.force.norm()));
  EXPECT_LE((far.velocity - at_radius.velocity).norm(), 1e-9 * (1 + at_radius.velocity.norm()));
  // unbounded, the far pose extrapolates ~50/3 times the offset term
  const GmrOutput<D4> far_free = regress(p, h, far_pose, Conditioning::separate);
  const double term_at_radius = (at_radius.force - p.force_mean.col(2)).norm();
  EXPECT_NEAR((far_free.force - p.force_mean.col(2)).norm(), term_at_radius * 50.0 / 3.0, 1e-6 * term_at_radius * 17);
}

// conditional_orientation_whitened (SkillOptions::settle_rate), from the pose likelihood's
// whitened position offsets as the step gives them: E[q | x] = sum_i h_i (mu_q + S_qx S_xx^-1
// (x - mu_x)), normalised, from the raw covariances; bounded, each state's offset is cut to R
// standard deviations of its position marginal along the same ray.
TEST(Gmr, ConditionalOrientationIsTheBeliefsConditionalPoseMean) {
  Random rng(6);
  const Model<D4> m = test::random_model<D4>(rng, 30);
  PreparedModel<D4> p;
  ASSERT_TRUE(prepare(m, p).ok());
  const Vec<double, D4::N> h = spread_belief<D4::N>(rng);
  auto expected = [&](const Vec<double, 3>& x, double radius) {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(4);
    for (int i = 0; i < D4::N; ++i) {
      const Eigen::VectorXd mu = m.mean.col(i);
      const Eigen::MatrixXd s = m.covariance[i];
      Eigen::VectorXd dx = x - mu.segment<3>(L::position);
      const double d = std::sqrt(dx.dot(s.block<3, 3>(L::position, L::position).ldlt().solve(dx)));
      if (radius > 0 && d > radius) dx *= radius / d;
      sum += h(i) * conditional_mean(mu, s, range(L::orientation, 4), range(L::position, 3),
                                     Eigen::VectorXd(mu.segment<3>(L::position) + dx));
    }
    return Vec<double, 4>(sum.normalized());
  };
  const Vec<double, 3> near = 0.5 * (p.pose_mean.col(1).head<3>() + p.pose_mean.col(2).head<3>());
  const Vec<double, 3> far = near + Vec<double, 3>(0.3, -0.2, 0.1);
  auto whitened = [&](const Vec<double, 3>& x) {  // the orientation does not enter the offsets
    Vec<double, kPoseDim> pose;
    pose << x, 1.0, 0.0, 0.0, 0.0;
    return pose_likelihood(p, pose).whitened_position;
  };
  Quat<double> got;
  for (const Vec<double, 3>& x : {near, far}) {
    ASSERT_TRUE(conditional_orientation_whitened(p, h, whitened(x), 0.0, got));
    EXPECT_LE((got - expected(x, 0)).norm(), 1e-10);
    ASSERT_TRUE(conditional_orientation_whitened(p, h, whitened(x), 3.0, got));
    EXPECT_LE((got - expected(x, 3)).norm(), 1e-10);
  }
  // The cut matters far away (the unbounded mean there is another orientation) ...
  EXPECT_GT((expected(far, 3) - expected(far, 0)).norm(), 1e-2);
  // ... and the mean moves with x: the cross-covariance is really used.
  const Vec<double, 4> unconditional = (p.pose_mean.bottomRows<4>() * h).normalized();
  EXPECT_GT((expected(near, 0) - unconditional).norm(), 1e-3);
  // No state believed: no direction, the output untouched.
  const Quat<double> before = got;
  EXPECT_FALSE(conditional_orientation_whitened(p, Vec<double, D4::N>::Zero().eval(), whitened(near), 3.0, got));
  EXPECT_EQ(got, before);
}

// Touch evidence (docs/method.md, "Measured contact"): the push masks follow tau > 1/2; with
// no measured touch the pose term is the full Mahalanobis distance (eq. 7), and with full touch
// a state that surely pushes along an axis no longer sees the position along it.
TEST(TouchEvidence, PushMasksFollowTheTouchExpectation) {
  Random rng(9);
  const Model<W3> m = test::random_model<W3>(rng, 30);
  PreparedModel<W3> p;
  ASSERT_TRUE(prepare(m, p).ok());
  std::uint8_t any = 0;
  for (int i = 0; i < W3::N; ++i) {
    for (int k = 0; k < kPoseDim; ++k) {
      const bool pushes = k < 3 && p.touch_expectation(k, i) > 0.5;
      EXPECT_EQ(((p.touch_push_mask[i] >> k) & 1u) != 0, pushes) << i << " " << k;
    }
    any |= p.touch_push_mask[i];
  }
  EXPECT_EQ(p.pushed_axes, any);
  EXPECT_NE(any, 0);  // the test needs a pushing state
}

TEST(TouchEvidence, WithoutTouchThePoseTermIsTheFullMahalanobisDistance) {
  Random rng(9);
  const Model<W3> m = test::random_model<W3>(rng, 30);
  PreparedModel<W3> p;
  ASSERT_TRUE(prepare(m, p).ok());
  const double eps = 0.02;
  for (int trial = 0; trial < 20; ++trial) {
    const int s = trial % W3::N;
    Vec<double, kPoseDim> pose = p.pose_mean.col(s);
    for (int k = 0; k < 3; ++k) pose(k) += rng.normal() * 0.02;
    const Vec<double, W3::N> touch = touch_log_likelihood(p, pose, Vec<double, 6>::Zero(), eps);
    const PoseLikelihood<W3> plain = pose_likelihood(p, pose);
    for (int i = 0; i < W3::N; ++i) {
      double expected = plain.log_q(i);
      for (int a = 0; a < 6; ++a) expected += std::log(eps + (1 - 2 * eps) * (1 - p.touch_expectation(a, i)));
      EXPECT_NEAR(touch(i), expected, 1e-9 * (1 + std::fabs(expected))) << trial << " " << i;
    }
  }
}

TEST(TouchEvidence, FullTouchHidesThePositionAlongASurePush) {
  using Lw = W3::Layout;
  Random rng(9);
  Model<W3> m = test::random_model<W3>(rng, 30);
  const int i = 1;  // pushes down hard (tau_z = 1), no force along x and y
  m.mean(Lw::force + 0, i) = 0;
  m.mean(Lw::force + 1, i) = 0;
  m.mean(Lw::force + 2, i) = -100;
  PreparedModel<W3> p;
  ASSERT_TRUE(prepare(m, p).ok());
  ASSERT_EQ(p.touch_push_mask[i], 4u);
  ASSERT_EQ(p.touch_expectation(2, i), 1.0);
  const Vec<double, kPoseDim> at = p.pose_mean.col(i);
  Vec<double, kPoseDim> along = at, across = at;
  along(2) += 0.05;
  across(0) += 0.05;
  const Vec<double, 6> g = Vec<double, 6>::Ones();
  const double base = touch_log_likelihood(p, at, g, 0.02)(i);
  EXPECT_NEAR(touch_log_likelihood(p, along, g, 0.02)(i), base, 1e-9 * (1 + std::fabs(base)));
  EXPECT_LT(touch_log_likelihood(p, across, g, 0.02)(i), base - 1.0);
  // without measured touch the position along the push counts again
  const Vec<double, 6> none = Vec<double, 6>::Zero();
  EXPECT_LT(touch_log_likelihood(p, along, none, 0.02)(i), touch_log_likelihood(p, at, none, 0.02)(i) - 1.0);
}

TEST(PoseIntegration, ConstantRotationMatchesTheClosedForm) {
  // qdot = 1/2 omega (x) q for a constant omega: after n steps q = exp(n tau omega / 2) (x) q0.
  const Vec<double, 3> omega(0.3, -0.2, 0.5);
  const double tau = 0.01;
  Quat<double> q0(0.9, 0.1, 0.3, -0.2);
  q0.normalize();
  Quat<double> q = q0;
  for (int n = 0; n < 500; ++n) {
    const Quat<double> qdot = 0.5 * quat_multiply<double>(Quat<double>(0, omega(0), omega(1), omega(2)), q);
    q = integrate_orientation<double>(q, angular_velocity<double>(qdot, q), tau, q0);
  }
  Quat<double> expected = quat_multiply<double>(quat_exp_pure<double>(0.5 * 500 * tau * omega), q0);
  expected = on_hemisphere<double>(expected, q0);
  EXPECT_LE((q - expected).norm(), 1e-12);
  EXPECT_NEAR(q.norm(), 1.0, 1e-14);
}

TEST(PoseIntegration, StaysOnTheReferenceHemisphere) {
  const Quat<double> ref(1, 0, 0, 0);
  Quat<double> q(0.2, 0.97979589711327, 0, 0);  // near 180 degrees about x
  for (int n = 0; n < 100; ++n) {
    q = integrate_orientation<double>(q, Vec<double, 3>(2.0, 0, 0), 0.01, ref);
    EXPECT_GE(q.dot(ref), 0.0);
  }
}

TEST(Contact, ProbabilityMatchesHandComputedMixture) {
  // phi 0.3, lambda 0.5 /N, mu 10 N, sigma 2 N at F = 9 N:
  // P(F|C) = exp(-0.125) / (2 sqrt(2 pi)) = 0.17603266; P(F|NC) = 0.5 exp(-4.5) = 0.0055545
  // P(C|F) = 0.3*0.17603266 / (0.3*0.17603266 + 0.7*0.0055545) = 0.93143
  const ContactMixture<double> c{0.3, 0.5, 10.0, 2.0};
  const double pc = 0.3 * std::exp(-0.125) / (2.0 * std::sqrt(2.0 * M_PI));
  const double pnc = 0.7 * 0.5 * std::exp(-4.5);
  EXPECT_NEAR(c.contact_probability(9.0), pc / (pc + pnc), 1e-14);
  EXPECT_NEAR(c.contact_probability(9.0), 0.9314, 1e-4);
  EXPECT_NEAR(c.contact_probability(-9.0), c.contact_probability(9.0), 0.0);  // |f| (eq. 19)
  EXPECT_LT(c.contact_probability(0.1), 0.01);
  // No contact ever seen on the axis: phi = 0 gives eta = 0 (docs/method.md).
  EXPECT_EQ((ContactMixture<double>{0.0, 3.0, 1.0, 1.0}).contact_probability(50.0), 0.0);
  // Far in the tail neither density underflows into 0/0.
  EXPECT_NEAR(c.contact_probability(1e4), 0.0, 1e-300);
  EXPECT_TRUE(std::isfinite(c.contact_probability(1e4)));
  const ContactMixture<float> cf{0.3f, 0.5f, 10.0f, 2.0f};
  EXPECT_NEAR(cf.contact_probability(9.0f), 0.93143f, 1e-4f);
}

TEST(Stiffness, FollowsContactProbabilityWithinBounds) {
  Random rng(4);
  Model<D4> m = test::random_model<D4>(rng, 30);
  m.stiffness_min << 100, 50, 10, 5, 5, 5;
  m.contact_probability.setZero();
  m.contact_probability(2, 1) = 1.0;  // state 1 is in contact along z
  m.contact_probability(0, 1) = 0.5;
  PreparedModel<D4> p;
  ASSERT_TRUE(prepare(m, p).ok());
  Vec<double, 4> h(0.0, 1.0, 0.0, 0.0);
  Vec<double, 6> k = modulated_stiffness(p, h);
  EXPECT_DOUBLE_EQ(k(2), 10.0);                     // in contact: k_min
  EXPECT_DOUBLE_EQ(k(0), 2000.0 - 0.5 * 1900.0);    // half: halfway
  EXPECT_DOUBLE_EQ(k(1), 2000.0);                   // free: k_max
  EXPECT_DOUBLE_EQ(k(3), 200.0);                    // rotations keep k_max (3-force model)
  h << 0.25, 0.25, 0.25, 0.25;
  k = modulated_stiffness(p, h);
  EXPECT_DOUBLE_EQ(k(2), 2000.0 - 0.25 * 1990.0);
  const Vec<double, 6> printed = modulated_stiffness(p, h, StiffnessLaw::printed);
  EXPECT_DOUBLE_EQ(printed(2), 10.0 + 0.25 * 1990.0);
  // Constant (the paper's conditions 1 and 2): k_max whatever the belief and the contact.
  EXPECT_EQ(modulated_stiffness(p, h, StiffnessLaw::constant), m.stiffness_max);
  const Vec<double, 3> touching(1.0, 1.0, 1.0);
  EXPECT_EQ(modulated_stiffness(p, Vec<double, 4>(0.0, 1.0, 0.0, 0.0), StiffnessLaw::constant, &touching),
            m.stiffness_max);
  // Any belief, even an unnormalised one, stays within [k_min, k_max].
  for (int trial = 0; trial < 200; ++trial) {
    for (int i = 0; i < 4; ++i) h(i) = rng.uniform(0.0, 3.0);
    m.contact_probability(rng.integer(0, 2), rng.integer(0, 3)) = rng.uniform();
    ASSERT_TRUE(prepare(m, p).ok());
    for (StiffnessLaw law : {StiffnessLaw::compliant_in_contact, StiffnessLaw::printed}) {
      k = modulated_stiffness(p, h, law);
      for (int a = 0; a < 6; ++a) {
        EXPECT_GE(k(a), m.stiffness_min(a));
        EXPECT_LE(k(a), m.stiffness_max(a));
      }
    }
  }
}

TEST(Stiffness, WrenchModelModulatesRotationsToo) {
  Random rng(8);
  Model<W3> m = test::random_model<W3>(rng, 30);
  m.contact_probability.setZero();
  m.contact_probability(4, 0) = 1.0;  // torque about y in contact in state 0
  PreparedModel<W3> p;
  ASSERT_TRUE(prepare(m, p).ok());
  const Vec<double, 6> k = modulated_stiffness(p, Vec<double, 3>(1, 0, 0));
  EXPECT_DOUBLE_EQ(k(4), 0.0);
  EXPECT_DOUBLE_EQ(k(3), 200.0);
}

}  // namespace
}  // namespace incontact
