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

Eigen::Matrix<double, 6, 6> ilk::inertiaFromLiteral(const double *Lit) {
  const double M = Lit[0], Hx = Lit[1], Hy = Lit[2], Hz = Lit[3];
  Eigen::Matrix<double, 6, 6> I;
  I << Lit[4], Lit[5], Lit[6], 0, -Hz, Hy, //
      Lit[5], Lit[7], Lit[8], Hz, 0, -Hx,  //
      Lit[6], Lit[8], Lit[9], -Hy, Hx, 0,  //
      0, Hz, -Hy, M, 0, 0,                 //
      -Hz, 0, Hx, 0, M, 0,                 //
      Hy, -Hx, 0, 0, 0, M;
  return I;
}

void ilk::inertiaToLiteral(const Eigen::Matrix<double, 6, 6> &M, double *Lit) {
  Lit[0] = M(3, 3);
  Lit[1] = M(2, 4);
  Lit[2] = M(0, 5);
  Lit[3] = M(1, 3);
  Lit[4] = M(0, 0);
  Lit[5] = M(0, 1);
  Lit[6] = M(0, 2);
  Lit[7] = M(1, 1);
  Lit[8] = M(1, 2);
  Lit[9] = M(2, 2);
}
