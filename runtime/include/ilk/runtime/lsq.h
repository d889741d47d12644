//===- lsq.h - Least squares and damped least squares -----------*- C++ -*-===//
//
// Part of the ILK runtime. Fixed-size, allocation-free solvers for J x = b.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_RUNTIME_LSQ_H
#define ILK_RUNTIME_LSQ_H

#include "ilk/runtime/core-types.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>

namespace ilk {

/// Minimum-norm least-squares solution of A x = b (singular values below
/// rcond times the largest are treated as zero). Returns the rank.
template <int R, int C>
int least_squares(const Matrix<R, C> &A, const Matrix<R, 1> &b, Matrix<C, 1> &x,
                  double rcond = 1e-10) {
  Eigen::JacobiSVD<Matrix<R, C>> Svd(A,
                                     Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto &S = Svd.singularValues();
  const double Tol = rcond * (S.size() ? S(0) : 0.0);
  x.setZero();
  int Rank = 0;
  for (int I = 0; I < S.size(); ++I) {
    if (!(S(I) > Tol))
      break;
    x += Svd.matrixV().col(I) * (Svd.matrixU().col(I).dot(b) / S(I));
    ++Rank;
  }
  return Rank;
}

/// Damped least squares: x minimizes |A x - b|^2 + lambda^2 |x|^2, that is
/// x = A^T (A A^T + lambda^2 I)^-1 b.
template <int R, int C>
void damped_least_squares(const Matrix<R, C> &A, const Matrix<R, 1> &b,
                          double lambda, Matrix<C, 1> &x) {
  Matrix<R, R> M = A * A.transpose();
  M.diagonal().array() += lambda * lambda;
  x = A.transpose() * M.ldlt().solve(b);
}

/// The singular values of A, largest first.
template <int R, int C>
Matrix<(R < C ? R : C), 1> singular_values(const Matrix<R, C> &A) {
  return Eigen::JacobiSVD<Matrix<R, C>>(A).singularValues();
}

} // namespace ilk

#endif // ILK_RUNTIME_LSQ_H
