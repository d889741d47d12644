//===- rots.h - Rotation vectors and orientation errors ---------*- C++ -*-===//
//
// Part of the ILK runtime. Unlike the original `orientationDistance`, these
// are exact for every angle, 180 degrees included.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_RUNTIME_ROTS_H
#define ILK_RUNTIME_ROTS_H

#include "ilk/runtime/core-types.h"

#include <cmath>

namespace ilk {

/// The rotation vector (axis times angle, angle in [0, pi]) of R: through
/// its quaternion, computed as Eigen's Quaternion(R) does, with every sum
/// written out left to right so that the C99 runtime (ilk_ik.c) computes
/// the same bits, whatever the vector instructions.
inline vector3_t rotation_vector(const rot_m_t &R) {
  double Q[4]; // x, y, z, w
  const double Trace = (R(0, 0) + R(1, 1)) + R(2, 2);
  if (Trace > 0) {
    double T = std::sqrt(Trace + 1.0);
    Q[3] = 0.5 * T;
    T = 0.5 / T;
    Q[0] = (R(2, 1) - R(1, 2)) * T;
    Q[1] = (R(0, 2) - R(2, 0)) * T;
    Q[2] = (R(1, 0) - R(0, 1)) * T;
  } else {
    int I = 0;
    if (R(1, 1) > R(0, 0))
      I = 1;
    if (R(2, 2) > R(I, I))
      I = 2;
    const int J = (I + 1) % 3, K = (J + 1) % 3;
    double T = std::sqrt(((R(I, I) - R(J, J)) - R(K, K)) + 1.0);
    Q[I] = 0.5 * T;
    T = 0.5 / T;
    Q[3] = (R(K, J) - R(J, K)) * T;
    Q[J] = (R(J, I) + R(I, J)) * T;
    Q[K] = (R(K, I) + R(I, K)) * T;
  }
  if (Q[3] < 0)
    for (double &X : Q)
      X = -X;
  const double S = std::sqrt((Q[0] * Q[0] + Q[1] * Q[1]) + Q[2] * Q[2]);
  if (S < 1e-300)
    return vector3_t::Zero();
  const double F = (2.0 * std::atan2(S, Q[3])) / S;
  return vector3_t(Q[0] * F, Q[1] * F, Q[2] * F);
}

/// The rotation that takes R_actual to R_desired, as a rotation vector in the
/// reference frame of both: log(R_desired * R_actual^T).
inline vector3_t orientation_error(const rot_m_t &R_desired,
                                   const rot_m_t &R_actual) {
  rot_m_t M;
  for (int I = 0; I < 3; ++I)
    for (int J = 0; J < 3; ++J)
      M(I, J) = (R_desired(I, 0) * R_actual(J, 0) +
                 R_desired(I, 1) * R_actual(J, 1)) +
                R_desired(I, 2) * R_actual(J, 2);
  return rotation_vector(M);
}

/// |V|, summed left to right.
inline double norm3(const vector3_t &V) {
  return std::sqrt((V(0) * V(0) + V(1) * V(1)) + V(2) * V(2));
}

/// The angle between two rotations, in [0, pi].
inline double orientation_distance(const rot_m_t &A, const rot_m_t &B) {
  return norm3(orientation_error(A, B));
}

} // namespace ilk

#endif // ILK_RUNTIME_ROTS_H
