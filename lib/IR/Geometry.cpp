//===- Geometry.cpp - Numeric helpers of models and literals --------------===//
#include "ilk/IR/Geometry.h"

#include <Eigen/LU>
#include <cmath>

using namespace ilk;
using Eigen::Matrix3d;

/// True if \p X is a non-zero multiple K of pi/2 up to rounding; sets K
/// modulo 4.
static bool isQuarterTurn(double X, int &K) {
  if (!(std::fabs(X) < 1e6))
    return false;
  double Q = X / (M_PI / 2);
  double R = std::nearbyint(Q);
  if (R == 0 || std::fabs(Q - R) > 1e-15 * std::fabs(R))
    return false;
  K = int(std::fmod(R, 4.0));
  if (K < 0)
    K += 4;
  return true;
}

double ilk::exactSin(double X) {
  static const double S[] = {0, 1, 0, -1};
  int K;
  return isQuarterTurn(X, K) ? S[K] : std::sin(X);
}

double ilk::exactCos(double X) {
  static const double C[] = {1, 0, -1, 0};
  int K;
  return isQuarterTurn(X, K) ? C[K] : std::cos(X);
}

bool ilk::isRotationMatrix(const Eigen::Matrix3d &R) {
  double Err = (R.transpose() * R - Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return Err <= 1e-9 && R.determinant() > 0;
}
