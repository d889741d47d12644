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

} // namespace ilk

#endif // ILK_IR_GEOMETRY_H
