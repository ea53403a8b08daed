// Small fixed-size dense linear algebra written out as bounded loops: Cholesky, triangular
// solves, log-determinant. No Eigen decomposition objects, so no hidden heap fallback on a
// target (docs/porting.md, "Embedded recipes") and the same operation order on every platform.
#pragma once

#include <cmath>

#include "incontact/types.hpp"

// A loop with a compile-time trip count written out by the compiler (GCC, Clang).
#if defined(__clang__)
#define INCONTACT_UNROLL(n) _Pragma("unroll")
#elif defined(__GNUC__)
#define INCONTACT_PRAGMA(x) _Pragma(#x)
#define INCONTACT_UNROLL(n) INCONTACT_PRAGMA(GCC unroll n)
#else
#define INCONTACT_UNROLL(n)
#endif

namespace incontact {

// Lower Cholesky factor L of a symmetric positive-definite A (A = L L^T). Returns false when
// A is not positive definite (a pivot <= 0 or non-finite); L is then unspecified.
template <typename Scalar, int M>
bool cholesky_lower(const Mat<Scalar, M, M>& a, Mat<Scalar, M, M>& l) {
  l.setZero();
  for (int j = 0; j < M; ++j) {
    Scalar d = a(j, j);
    for (int k = 0; k < j; ++k) d -= l(j, k) * l(j, k);
    if (!(d > Scalar(0)) || !std::isfinite(d)) return false;
    const Scalar ljj = std::sqrt(d);
    l(j, j) = ljj;
    for (int i = j + 1; i < M; ++i) {
      Scalar s = a(i, j);
      for (int k = 0; k < j; ++k) s -= l(i, k) * l(j, k);
      l(i, j) = s / ljj;
    }
  }
  return true;
}

// Solves L y = b in place (forward substitution), L lower triangular.
template <typename Scalar, int M>
void solve_lower_in_place(const Mat<Scalar, M, M>& l, Vec<Scalar, M>& b) {
  for (int i = 0; i < M; ++i) {
    Scalar s = b(i);
    for (int k = 0; k < i; ++k) s -= l(i, k) * b(k);
    b(i) = s / l(i, i);
  }
}

// Solves L^T y = b in place (back substitution), L lower triangular.
template <typename Scalar, int M>
void solve_lower_transposed_in_place(const Mat<Scalar, M, M>& l, Vec<Scalar, M>& b) {
  for (int i = M - 1; i >= 0; --i) {
    Scalar s = b(i);
    for (int k = i + 1; k < M; ++k) s -= l(k, i) * b(k);
    b(i) = s / l(i, i);
  }
}

// log det(A) from its Cholesky factor.
template <typename Scalar, int M>
Scalar log_determinant_from_cholesky(const Mat<Scalar, M, M>& l) {
  Scalar s = Scalar(0);
  for (int i = 0; i < M; ++i) s += std::log(l(i, i));
  return Scalar(2) * s;
}

// G = S_ab S_bb^-1 (a regression gain), from the Cholesky factor of S_bb, column by column of
// G^T = S_bb^-1 S_ba (vector right-hand sides only: docs/porting.md).
template <typename Scalar, int A, int B>
Mat<Scalar, A, B> regression_gain(const Mat<Scalar, A, B>& s_ab, const Mat<Scalar, B, B>& l_bb) {
  Mat<Scalar, A, B> g;
  for (int r = 0; r < A; ++r) {
    Vec<Scalar, B> col = s_ab.row(r).transpose();
    solve_lower_in_place<Scalar, B>(l_bb, col);
    solve_lower_transposed_in_place<Scalar, B>(l_bb, col);
    g.row(r) = col.transpose();
  }
  return g;
}

// Squared Mahalanobis distance (z - m)^T S^-1 (z - m) from the Cholesky factor of S.
template <typename Scalar, int M>
Scalar mahalanobis_squared(const Mat<Scalar, M, M>& l, const Vec<Scalar, M>& z, const Vec<Scalar, M>& m) {
  Vec<Scalar, M> y = z - m;
  solve_lower_in_place<Scalar, M>(l, y);
  return y.squaredNorm();
}

// Rows From..To-1 of the whitening y = L^-1 (z - m), from L with its diagonal replaced by the
// reciprocals (inverse_diagonal_cholesky: the control step multiplies where a solve would
// divide); y[0..From) are the earlier rows' and `sum` their squared norm. Returns the squared
// norm through row To - 1, summed row by row. Unrolled (M is a compile-time 7): the same
// operations in the same order, without the triangular loops' per-entry overhead (docs/
// method.md, "Memory and cost").
template <typename Scalar, int M, int From, int To, typename Mean>
Scalar whiten_rows_inverse_diagonal(const Mat<Scalar, M, M>& l_inv_diag, const Vec<Scalar, M>& z, const Mean& m,
                                    Scalar* y, Scalar sum) {
  static_assert(0 <= From && From <= To && To <= M, "rows within the factor");
  INCONTACT_UNROLL(8)
  for (int i = From; i < To; ++i) {
    Scalar s = z(i) - m(i);
    INCONTACT_UNROLL(8)
    for (int k = 0; k < i; ++k) s -= l_inv_diag(i, k) * y[k];
    y[i] = s * l_inv_diag(i, i);
    sum += y[i] * y[i];
  }
  return sum;
}

// Squared Mahalanobis distance from L with its diagonal inverted (the rows above, all of them).
template <typename Scalar, int M, typename Mean>
Scalar mahalanobis_squared_inverse_diagonal(const Mat<Scalar, M, M>& l_inv_diag, const Vec<Scalar, M>& z,
                                            const Mean& m) {
  Scalar y[M];
  return whiten_rows_inverse_diagonal<Scalar, M, 0, M>(l_inv_diag, z, m, y, Scalar(0));
}

// L with 1 / L(i, i) on the diagonal, the form mahalanobis_squared_inverse_diagonal takes.
template <typename Scalar, int M>
Mat<Scalar, M, M> inverse_diagonal_cholesky(Mat<Scalar, M, M> l) {
  for (int i = 0; i < M; ++i) l(i, i) = Scalar(1) / l(i, i);
  return l;
}

template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& m) {
  for (int c = 0; c < m.cols(); ++c) {
    for (int r = 0; r < m.rows(); ++r) {
      if (!std::isfinite(m(r, c))) return false;
    }
  }
  return true;
}

}  // namespace incontact
