// eq. 8 evaluated literally one step at a time (the benchmark's reference): every product of
// pose likelihoods recomputed inside the sums, O(N^2 t_max^2) per step. Alphas are stored
// normalised with their log scale so nothing underflows; the result is exact eq. 8.
#pragma once

#include <cmath>
#include <vector>

#include "incontact/prepared_model.hpp"

namespace incontact::test {

template <class Spec>
class LiteralEq8 {
 public:
  using Scalar = typename Spec::Scalar;
  static constexpr int N = Spec::N;

  explicit LiteralEq8(const PreparedModel<Spec>& p) : p_(p) {}

  // log_q: log Q_i(t). Returns the normalised alpha_t (the paper's belief).
  const std::vector<double>& step(const Vec<Scalar, N>& log_q) {
    const int t_max = p_.t_max;
    const int t = static_cast<int>(history_.size()) + 1;  // 1-based time of this step
    Entry now;
    now.max_log_q = double(log_q.maxCoeff());
    now.q.resize(N);
    for (int i = 0; i < N; ++i) now.q[i] = std::exp(double(log_q(i)) - now.max_log_q);
    history_.push_back(now);
    // Every term is scaled relative to the log scale of the d = 1 terms, which all others are
    // close to (each is about log p(x_1..t)).
    const double reference = now.max_log_q + (t > 1 ? history_[t - 2].log_norm : 0.0);
    std::vector<double> alpha(N, 0.0);
    for (int d = 1; d <= std::min(t_max, t); ++d) {
      const int start = t - d + 1;  // the segment covers start..t
      double log_scale = 0;         // sum of the Q scales over the segment, plus alpha's scale
      for (int s = start; s <= t; ++s) log_scale += history_[s - 1].max_log_q;
      if (d < t) log_scale += history_[t - d - 1].log_norm;
      const double factor = std::exp(log_scale - reference);
      for (int i = 0; i < N; ++i) {
        double sum = 0;
        if (d < t) {
          for (int j = 0; j < N; ++j) {
            double prod = 1;  // prod_{s=t-d+1}^{t} Q_i(x_s), recomputed for every j (literal eq. 8)
            for (int s = start; s <= t; ++s) prod *= history_[s - 1].q[i];
            sum += history_[t - d - 1].alpha[j] * double(p_.transition(j, i)) * double(p_.duration_pmf(d - 1, i)) * prod;
          }
        } else {  // the initial segment (docs/method.md)
          double prod = 1;
          for (int s = 1; s <= t; ++s) prod *= history_[s - 1].q[i];
          sum = double(p_.initial(i)) * double(p_.duration_pmf(t - 1, i)) * prod;
        }
        alpha[i] += factor * sum;
      }
    }
    double total = 0;
    for (double a : alpha) total += a;
    for (double& a : alpha) a /= total;
    history_.back().alpha = alpha;
    history_.back().log_norm = std::log(total) + reference;
    return history_.back().alpha;
  }

 private:
  struct Entry {
    std::vector<double> q, alpha;
    double max_log_q = 0, log_norm = 0;
  };
  const PreparedModel<Spec>& p_;
  std::vector<Entry> history_;
};

}  // namespace incontact::test
