//===- Dynamics.h - Rigid-body dynamics written as ILK ops ------*- C++ -*-===//
//
// Inverse dynamics (RNEA), the generalized gravity and bias forces, the
// joint-space inertia matrix (CRBA) and forward dynamics (CRBA with the
// branch-induced sparse LTDL factorization), unrolled over the model's tree
// at generation time. The recursions are ILK's spatial ops (twists,
// accelerations, forces, constant inertias), the factorization and the
// centre of mass f64 ops; every back end prints them (docs/Dynamics.md).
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

/// Whether the dynamics of \p RM can be generated; if not, says why in
/// \p Why and where in \p Where.
bool checkDynamics(const RobotModel &RM, std::string &Why, Location &Where);

/// The arguments of a dynamics solver (null: not an argument).
struct DynamicsArgs {
  Value *Q = nullptr, *Qd = nullptr;
  Value *In = nullptr; ///< qdd (Inverse), tau (Forward)
  /// A floating base's (docs/Frontend.md): base_pose (read for gravity),
  /// base_twist, base_accel (Inverse).
  Value *BasePose = nullptr, *BaseTwist = nullptr, *BaseAccel = nullptr;
};

/// The ILK names of the model's bodies: per model joint (moving ones), the
/// ILK joint, its joint frame and its successor (the child link's frame);
/// the base link's frame, and a floating base's world.
struct DynamicsFrames {
  std::vector<Symbol> Joint, JointFrame, Child;
  Symbol Base, World;
};

/// Appends to \p F the ops computing \p K for \p RM, returning the result:
/// a jstate of n (+ 6 first with a floating base: the wrench on the base,
/// or for FD its base_accel), or of its square, row-major, for the mass
/// matrix. \p Gravity is the gravity acceleration in the base link's
/// coordinates (the world's with a floating base). Null, with \p Why set,
/// when forward dynamics is undefined (M singular at every configuration).
Value *buildDynamics(Function &F, const RobotModel &RM,
                     const DynamicsFrames &Frames, DynamicsKind K,
                     const Eigen::Vector3d &Gravity, const DynamicsArgs &A,
                     Location L, std::string &Why);

/// The centre of mass of \p RM (a vec3: in the base link's coordinates, or
/// the world's with a floating base, from A.BasePose) and its Jacobian (a
/// row-major jstate<3 (6 + n)> or <3 n>: d com / dt = J [base_twist; qd]),
/// appended to \p F; nulls, with \p Why set, when the robot has no mass.
std::pair<Value *, Value *> buildCentreOfMass(Function &F, const RobotModel &RM,
                                              const DynamicsArgs &A, Location L,
                                              std::string &Why);

} // namespace ilk

#endif // ILK_PARSE_DYNAMICS_H
