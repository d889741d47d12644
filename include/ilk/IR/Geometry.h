//===- Geometry.h - Numeric helpers of models and literals ------*- C++ -*-===//
//
// What the verifier, the front ends and the interpreter agree on about
// numbers: when a literal is a rotation, and the sines and cosines of
// model angles.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_IR_GEOMETRY_H
#define ILK_IR_GEOMETRY_H

#include <Eigen/Core>

namespace ilk {

/// True if \p R is orthonormal (to 1e-9) with determinant +1: what a `const`
/// rotation must be.
bool isRotationMatrix(const Eigen::Matrix3d &R);

/// Exact sine and cosine at multiples of pi/2 (within a few ulps), so that
/// model angles written as PI/2 fold to exact 0 and +-1.
double exactSin(double X);
double exactCos(double X);

/// The 6x6 matrix of an inertia literal [m, hx, hy, hz, Ixx, Ixy, Ixz, Iyy,
/// Iyz, Izz]: [[I, [h]x], [[h]x^T, m 1]], mapping a twist [w; v] to the
/// force [I w + h x v; m v - h x w] (docs/LangRef.md).
Eigen::Matrix<double, 6, 6> inertiaFromLiteral(const double *Lit);
/// The literal of such a matrix (its I, h and m blocks).
void inertiaToLiteral(const Eigen::Matrix<double, 6, 6> &M, double *Lit);

} // namespace ilk

#endif // ILK_IR_GEOMETRY_H
