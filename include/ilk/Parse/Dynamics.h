//===- Dynamics.h - Rigid-body dynamics written as ILK ops ------*- C++ -*-===//
//
// Inverse dynamics (RNEA), the generalized gravity and bias forces, the
// joint-space inertia matrix (CRBA) and forward dynamics (CRBA with the
// branch-induced sparse LTDL factorization), unrolled over the model's tree
// into f64 ops at generation time. Spatial inertias are constants folded as
// the program is built; every back end prints the ops (docs/Dynamics.md).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_PARSE_DYNAMICS_H
#define ILK_PARSE_DYNAMICS_H

#include "ilk/IR/IR.h"
#include "ilk/Parse/Query.h"
#include "ilk/Parse/RobotModel.h"

#include <Eigen/Core>
#include <string>

namespace ilk {

/// Whether the dynamics of \p RM can be generated (not yet for a floating
/// base); if not, says why in \p Why and where in \p Where.
bool checkDynamics(const RobotModel &RM, std::string &Why, Location &Where);

/// Appends to \p F the ops computing \p K for \p RM, returning the result
/// (jstate<n>, or jstate<n * n> row-major for the mass matrix). \p Q, \p Qd
/// and \p In (qdd for Inverse, tau for Forward) are jstate<n> arguments;
/// the kinds that do not read one take null. \p Gravity is the gravity
/// acceleration in the base link's coordinates. Null, with \p Why set,
/// when forward dynamics is undefined (a joint that moves no mass).
Value *buildDynamics(Function &F, const RobotModel &RM, DynamicsKind K,
                     const Eigen::Vector3d &Gravity, Value *Q, Value *Qd,
                     Value *In, Location L, std::string &Why);

} // namespace ilk

#endif // ILK_PARSE_DYNAMICS_H
