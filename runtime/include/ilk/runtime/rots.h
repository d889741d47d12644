//===- rots.h - Rotation vectors and orientation errors ---------*- C++ -*-===//
//
// Part of the ILK runtime. Unlike the original `orientationDistance`, these
// are exact for every angle, 180 degrees included.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_RUNTIME_ROTS_H
#define ILK_RUNTIME_ROTS_H

#include "ilk/runtime/core-types.h"

#include <Eigen/Geometry>
#include <cmath>

namespace ilk {

/// The rotation vector (axis times angle, angle in [0, pi]) of R.
inline vector3_t rotation_vector(const rot_m_t &R) {
  Eigen::Quaterniond Q(R);
  if (Q.w() < 0)
    Q.coeffs() = -Q.coeffs();
  const vector3_t V = Q.vec();
  const double S = V.norm();
  if (S < 1e-300)
    return vector3_t::Zero();
  const double Angle = 2 * std::atan2(S, Q.w());
  return V * (Angle / S);
}

/// The rotation that takes R_actual to R_desired, as a rotation vector in the
/// reference frame of both: log(R_desired * R_actual^T).
inline vector3_t orientation_error(const rot_m_t &R_desired,
                                   const rot_m_t &R_actual) {
  return rotation_vector(R_desired * R_actual.transpose());
}

/// The angle between two rotations, in [0, pi].
inline double orientation_distance(const rot_m_t &A, const rot_m_t &B) {
  return orientation_error(A, B).norm();
}

} // namespace ilk

#endif // ILK_RUNTIME_ROTS_H
