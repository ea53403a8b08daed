// The online forward variable of the HSMM (eq. 6-8) by the residual-duration recursion of
// Yu and Kobayashi (2003): O(N t_max + N^2) per step with an N x t_max table, normalised
// every step (docs/method.md, eq. 6-8 pinned).
//
// R(r-1, i) is the probability, jointly with the poses so far, that state i is active now and
// its segment ends r - 1 steps from now (r = 1..t_max). With b_i the probability that a
// segment of i starts now (pi_i at the first step, sum_j alpha_j a_ji after it):
//   R_t(r, i) = Q_i(t) [ b_i,t pD_i(r) + R_{t-1}(r + 1, i) ]
// and alpha_i,t = R_t(1, i) is eq. 8 with the standard initial-segment term.
#pragma once

#include <cstdint>
#include <limits>

#include "incontact/prepared_model.hpp"

// The table pass reads the duration table and writes the residual table: they never alias.
#if defined(__GNUC__) || defined(__clang__)
#define INCONTACT_RESTRICT __restrict__
#else
#define INCONTACT_RESTRICT
#endif

namespace incontact {

// What the belief h means (docs/method.md): the paper's "segment of i ends at t" (eq. 8,
// default) or "state i is active at t" (occupancy).
enum class BeliefKind : std::uint8_t { segment_end, occupancy };

// The first segment (docs/method.md): the standard initial-segment term (default), or eq. 6-8 as
// printed, which forces the first segment to end at t = 1.
enum class InitialSegment : std::uint8_t { standard, printed };

// No release (ForwardFilter::update's default).
struct NoRelease {
  double operator()(int, int&) const { return 0; }
};

template <class Spec>
class ForwardFilter {
 public:
  using Scalar = typename Spec::Scalar;
  static constexpr int N = Spec::N;
  static constexpr int TMax = Spec::TMax;

  void reset() {
    residual_.setZero();
    alpha_.setZero();
    carried_.setZero();
    for (int i = 0; i < N; ++i) extent_[i] = 0;
    steps_ = 0;
  }

  // From now on each state's column of p is passed over only where it can be non-zero: up to
  // its duration's support (the last d with pD_i(d) > 0), and in a step where no segment of the
  // state starts, up to where its entries were already 0 (shift_state). The entries skipped
  // are 0 and stay 0, so the result is the same, bit for bit, at less cost. Once per model
  // (the scan costs N t_max compares).
  void limit_to_support(const PreparedModel<Spec>& p) {
    for (int i = 0; i < N; ++i) {
      int last = 0;
      for (int k = 0; k < p.t_max; ++k)
        if (p.duration_pmf(k, i) > Scalar(0)) last = k;
      support_[i] = static_cast<std::uint16_t>(last + 1);
    }
  }

  // Advances one step with the pose log-likelihoods log Q_i(t). Returns false, changing
  // nothing, when the pose is impossible under every reachable state (the normaliser
  // vanishes): the caller treats that as lost track.
  // clock (optional): the rate at which each state's segment advances. With wait_fraction < 1
  // only a segment with less than that fraction of the state's expected duration left is
  // slowed, the others advance at 1; with 1 every segment of the state is slowed.
  // release (optional): (*release)(i, to) is the share of state i's segments going on after now
  // that ends now as segments of state `to` (set by it, i on entry) instead: the mass moves, the
  // total stays. A callable, not a table, keeps the N shares off the caller's stack.
  template <class Release = NoRelease>
  bool update(const PreparedModel<Spec>& p, const Vec<Scalar, N>& log_q, InitialSegment initial,
              const Vec<Scalar, N>* clock = nullptr, Scalar wait_fraction = Scalar(1),
              const Release* release = nullptr) {
    const bool first = steps_ == 0;
    Vec<Scalar, N> entry;  // b_i: a segment of i starts now
    if (first) {
      entry = p.initial;
    } else {
      entry = p.transition.transpose() * alpha_;  // sum_j alpha_j a_ji (eq. 8)
    }
    // The mass each state takes into this step: segments starting now and segments carried
    // on (every term non-negative: no cancellation, even in float).
    Vec<Scalar, N> weight;
    for (int i = 0; i < N; ++i) weight(i) = entry(i) + carried_(i);

    // Q_i scaled by the largest one among the states that have mass: the same factor for
    // every state, so it cancels in the normalisation, and no reachable state underflows.
    Scalar max_log_q = -std::numeric_limits<Scalar>::infinity();
    for (int i = 0; i < N; ++i) {
      if (weight(i) > Scalar(0) && log_q(i) > max_log_q) max_log_q = log_q(i);
    }
    if (!std::isfinite(max_log_q)) return false;
    Vec<Scalar, N> q_scaled;
    for (int i = 0; i < N; ++i) q_scaled(i) = weight(i) > Scalar(0) ? std::exp(log_q(i) - max_log_q) : Scalar(0);

    // The total of the updated table, known before writing it (sum_r pD_i(r) = 1).
    Scalar total = Scalar(0);
    for (int i = 0; i < N; ++i) total += q_scaled(i) * weight(i);
    if (!(total > std::numeric_limits<Scalar>::min()) || !std::isfinite(total)) return false;

    if (first && initial == InitialSegment::printed) {
      // alpha_i,1 = pi_i Q_i(1) (eq. 6 as printed): the first segment ends at t = 1.
      for (int i = 0; i < N; ++i) {
        residual_.col(i).setZero();
        residual_(0, i) = entry(i) * q_scaled(i) / total;
        alpha_(i) = residual_(0, i);
        carried_(i) = Scalar(0);
        extent_[i] = 1;
      }
    } else {
      for (int i = 0; i < N; ++i) {
        if (clock != nullptr && (*clock)(i) < Scalar(1)) {
          const Scalar wait_below =
              wait_fraction < Scalar(1) ? wait_fraction * p.duration_expected(i) : Scalar(p.t_max);
          wait_state(p, i, q_scaled(i) / total, entry(i), (*clock)(i), wait_below);
        } else {
          shift_state(p, i, q_scaled(i) / total, entry(i));
        }
      }
      if (release != nullptr) {
        for (int i = 0; i < N; ++i) {
          int to = i;
          const Scalar h = static_cast<Scalar>((*release)(i, to));
          if (h > Scalar(0)) end_as(p, i, h, to);
        }
      }
    }
    ++steps_;
    return true;
  }

  // The belief h: alpha or occupancy, normalised. Returns false (h untouched) when it has no
  // mass, e.g. no segment can end now.
  bool belief(BeliefKind kind, Vec<Scalar, N>& h) const {
    const Vec<Scalar, N> v = kind == BeliefKind::segment_end ? alpha_ : Vec<Scalar, N>(alpha_ + carried_);
    const Scalar sum = v.sum();
    if (!(sum > std::numeric_limits<Scalar>::min()) || !std::isfinite(sum)) return false;
    h = v / sum;
    return true;
  }

  int steps() const { return steps_; }
  const Vec<Scalar, N>& alpha() const { return alpha_; }

 private:
  // One state's column of the recursion, R(r) = scale (b pD(r) + R(r + 1)), in one pass that
  // also sums what carries on to the next step (r >= 2). Four partial sums, in a fixed order,
  // keep the pass from being bound by one addition chain (the same order on every platform:
  // results stay bitwise). Where no segment of the state starts (b = 0) the column only shifts,
  // so the pass stops where its entries were already 0 (extent_): the same bits, and a state
  // the belief has not reached, or has left, costs nothing.
  void shift_state(const PreparedModel<Spec>& p, int i, Scalar scale, Scalar b) {
    const int t_max = p.t_max;
    Scalar* INCONTACT_RESTRICT r = residual_.col(i).data();
    const Scalar* INCONTACT_RESTRICT pmf = p.duration_pmf.col(i).data();
    if (t_max == 1) {
      r[0] = scale * b * pmf[0];
      alpha_(i) = r[0];
      carried_(i) = Scalar(0);
      return;
    }
    r[0] = scale * (b * pmf[0] + r[1]);
    Scalar m0 = Scalar(0), m1 = Scalar(0), m2 = Scalar(0), m3 = Scalar(0);
    const int full = support_[i] > 0 ? support_[i] : t_max;
    // The entries this pass must write: from `reach` on they are 0 and stay 0.
    const int reach = b > Scalar(0) || support_[i] == 0 || extent_[i] > full ? full : extent_[i];
    extent_[i] = static_cast<std::uint16_t>(b > Scalar(0) ? full : (reach > 0 ? reach - 1 : 0));
    // Blocks of four from k = 1 while k + 4 < t_max and k < reach, counted beforehand: one
    // pointer compare per block.
    const int block_limit = reach < t_max - 4 ? reach : t_max - 4;
    const int blocks = block_limit > 1 ? (block_limit - 1 + 3) / 4 : 0;
    Scalar* rk = r + 1;
    const Scalar* pk = pmf + 1;
    for (Scalar* const end = r + 1 + 4 * blocks; rk != end; rk += 4, pk += 4) {
      rk[0] = scale * (b * pk[0] + rk[1]);
      rk[1] = scale * (b * pk[1] + rk[2]);
      rk[2] = scale * (b * pk[2] + rk[3]);
      rk[3] = scale * (b * pk[3] + rk[4]);
      m0 += rk[0];
      m1 += rk[1];
      m2 += rk[2];
      m3 += rk[3];
    }
    int k = 1 + 4 * blocks;
    if (k < reach) {  // else every entry from k on is 0 and stays 0 (adding them changes no sum)
      for (; k + 1 < t_max; ++k) {
        r[k] = scale * (b * pmf[k] + r[k + 1]);
        m0 += r[k];
      }
      r[t_max - 1] = scale * b * pmf[t_max - 1];
      m0 += r[t_max - 1];
    }
    alpha_(i) = r[0];
    carried_(i) = (m0 + m1) + (m2 + m3);
  }

  // As shift_state, but a segment in progress with fewer than `wait_below` steps left advances
  // with probability `rate` and waits (its residual duration does not count down) otherwise:
  // the belief waits in a state whose progress is held (an extension, docs/method.md).
  void wait_state(const PreparedModel<Spec>& p, int i, Scalar scale, Scalar b, Scalar rate, Scalar wait_below) {
    const int t_max = p.t_max;
    Scalar* r = residual_.col(i).data();
    const Scalar* pmf = p.duration_pmf.col(i).data();
    const Scalar hold = Scalar(1) - rate;
    // Indices k < waiting hold segments that wait (k >= 1) or receive them slowed.
    int waiting = t_max;
    if (wait_below < Scalar(t_max)) {
      waiting = wait_below > Scalar(0) ? static_cast<int>(wait_below) : 0;
      if (Scalar(waiting) < wait_below) ++waiting;  // ceil: k < wait_below <=> k < waiting
    }
    Scalar carried = Scalar(0);
    // r[k] (ends k steps from now) from segments with k + 1 steps left that advanced, and from
    // those with k left that waited.
    int k = 0;
    if (waiting >= 2) {
      r[0] = scale * (b * pmf[0] + rate * r[1]);
      for (k = 1; k + 1 < waiting; ++k) {
        r[k] = scale * (b * pmf[k] + rate * r[k + 1] + hold * r[k]);
        carried += r[k];
      }
    }
    if (k < waiting) {  // k = waiting - 1: it waits, the segments arriving from k + 1 do not
      const Scalar next = k + 1 < t_max ? r[k + 1] : Scalar(0);
      r[k] = k > 0 ? scale * (b * pmf[k] + next + hold * r[k]) : scale * (b * pmf[k] + next);
      if (k > 0) carried += r[k];
      ++k;
    }
    const int end = support_[i] > 0 && support_[i] < t_max ? support_[i] : t_max;  // beyond: 0, stays 0
    for (; k < end; ++k) {
      const Scalar next = k + 1 < t_max ? r[k + 1] : Scalar(0);
      r[k] = scale * (b * pmf[k] + next);
      if (k > 0) carried += r[k];
    }
    alpha_(i) = r[0];
    carried_(i) = carried;
    extent_[i] = static_cast<std::uint16_t>(end);
  }

  // A share h of the segments of i that go on after now ends now as a segment of `to`.
  void end_as(const PreparedModel<Spec>& p, int i, Scalar h, int to) {
    Scalar* r = residual_.col(i).data();
    const Scalar keep = Scalar(1) - h;
    const int end = extent_[i] < p.t_max ? extent_[i] : p.t_max;
    for (int k = 1; k < end; ++k) r[k] *= keep;
    residual_(0, to) += h * carried_(i);
    alpha_(to) = residual_(0, to);
    carried_(i) *= keep;
    if (extent_[to] < 1) extent_[to] = 1;
  }

  Mat<Scalar, TMax, N> residual_;
  Vec<Scalar, N> alpha_;  // R(0, i): segments ending now
  Vec<Scalar, N> carried_;  // sum_{r >= 2} R(r, i): segments of i that go on after now
  static_assert(TMax <= 65535, "the support is kept in 16 bits");
  std::uint16_t support_[N] = {};  // per state: entries from here on are 0 (0: not known)
  std::uint16_t extent_[N] = {};   // per state: residual_ entries from here on are 0 now
  int steps_ = 0;
};

}  // namespace incontact
