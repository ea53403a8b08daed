// Random valid models and pose sequences for property tests of the core.
#pragma once

#include <vector>

#include "incontact/model.hpp"
#include "incontact/prepared_model.hpp"
#include "incontact/random.hpp"

namespace incontact::test {

// A left-to-right-ish model along a random path: states spaced a few centimetres apart,
// covariances B B^T + diagonal at the scales of a real demonstration.
template <class Spec>
Model<Spec> random_model(Random& rng, int t_max) {
  using Scalar = typename Spec::Scalar;
  using L = typename Spec::Layout;
  constexpr int N = Spec::N;
  constexpr int D = Spec::ObsDim;
  Model<Spec> m;
  m.period = Scalar(0.01);
  m.t_max = t_max;
  for (int i = 0; i < N; ++i) m.initial(i) = Scalar(i == 0 ? 0.7 : 0.3 / (N > 1 ? N - 1 : 1));
  if (N == 1) m.initial(0) = Scalar(1);
  m.transition.setZero();
  for (int j = 0; j < N; ++j) {
    double total = 0;
    double w[N];
    for (int i = 0; i < N; ++i) {
      w[i] = i == j ? 0.0 : (i == (j + 1) % N ? 4.0 : rng.uniform(0.01, 0.5));
      total += w[i];
    }
    for (int i = 0; i < N; ++i) m.transition(j, i) = Scalar(N == 1 ? 0.0 : w[i] / total);
  }
  Vec<double, 3> x(0.5, 0.0, 0.4);
  for (int i = 0; i < N; ++i) {
    Vec<double, D> mu = Vec<double, D>::Zero();
    x += Vec<double, 3>(rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.01));
    Vec<double, 4> q(1.0, rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
    q.normalize();
    mu.template segment<3>(L::position) = x;
    mu.template segment<3>(L::velocity) = Vec<double, 3>(rng.normal(), rng.normal(), rng.normal()) * 0.05;
    mu.template segment<4>(L::orientation) = q;
    mu.template segment<4>(L::orientation_rate) = Vec<double, 4>(rng.normal(), rng.normal(), rng.normal(), rng.normal()) * 0.02;
    for (int k = 0; k < Spec::ForceDim; ++k) mu(L::force + k) = rng.normal() * 5.0;
    Mat<double, D, D> b;
    for (int r = 0; r < D; ++r) {
      for (int c = 0; c < D; ++c) b(r, c) = rng.normal();
    }
    Vec<double, D> scale;
    for (int k = 0; k < D; ++k) {
      scale(k) = k < L::velocity ? 0.01 : k < L::orientation ? 0.03 : k < L::orientation_rate ? 0.01
               : k < L::force ? 0.01 : 1.0;
    }
    Mat<double, D, D> s = scale.asDiagonal() * (b * b.transpose() / double(D) + 0.2 * Mat<double, D, D>::Identity()) *
                          scale.asDiagonal();
    s = 0.5 * (s + s.transpose()).eval();
    m.mean.col(i) = mu.template cast<Scalar>();
    m.covariance[i] = s.template cast<Scalar>();
    m.covariance[i] = (Scalar(0.5) * (m.covariance[i] + m.covariance[i].transpose())).eval();
    m.duration_mean(i) = Scalar(rng.uniform(3.0, 0.5 * t_max));
    m.duration_variance(i) = Scalar(rng.uniform(2.0, 20.0));
  }
  for (int j = 0; j < Spec::ForceDim; ++j) {
    m.contact[j] = ContactMixture<Scalar>{Scalar(0.4), Scalar(2.0), Scalar(8.0), Scalar(2.0)};
  }
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < Spec::ForceDim; ++j) {
      m.contact_probability(j, i) = m.contact[j].contact_probability(m.mean(L::force + j, i));
    }
  }
  m.stiffness_min.setZero();
  m.stiffness_max << Scalar(2000), Scalar(2000), Scalar(2000), Scalar(200), Scalar(200), Scalar(200);
  m.damping.setConstant(Scalar(0.7));
  return m;
}

// Poses [x; q] that visit the states in order, each for a random number of steps, drawn from
// the state's pose marginal.
template <class Spec>
std::vector<Vec<typename Spec::Scalar, kPoseDim>> random_poses(Random& rng, const Model<Spec>& m, int steps) {
  using Scalar = typename Spec::Scalar;
  std::vector<Vec<Scalar, kPoseDim>> out;
  int state = 0;
  while (static_cast<int>(out.size()) < steps) {
    Mat<double, kPoseDim, kPoseDim> s;
    Vec<double, kPoseDim> mu;
    for (int r = 0; r < kPoseDim; ++r) {
      mu(r) = double(m.mean(pose_index<Spec::ForceDim>(r), state));
      for (int c = 0; c < kPoseDim; ++c) {
        s(r, c) = double(m.covariance[state](pose_index<Spec::ForceDim>(r), pose_index<Spec::ForceDim>(c)));
      }
    }
    Mat<double, kPoseDim, kPoseDim> l;
    cholesky_lower<double, kPoseDim>(s, l);
    const int d = rng.integer(2, 2 + static_cast<int>(double(m.duration_mean(state))));
    for (int k = 0; k < d && static_cast<int>(out.size()) < steps; ++k) {
      Vec<double, kPoseDim> e;
      for (int r = 0; r < kPoseDim; ++r) e(r) = rng.normal();
      out.push_back((mu + l * e).template cast<Scalar>());
    }
    state = (state + 1) % Spec::N;
  }
  return out;
}

}  // namespace incontact::test
