//===- ClosedFormIK.h - Closed-form IK written as ILK ops -------*- C++ -*-===//
//
// `method: analytic` IK solvers. The chain between the solver's frames is
// classified at generation time (which axes intersect or are parallel,
// within ClosedFormTolerance), the subproblem decomposition of that family
// is chosen once, and the solution is written as straight-line ILK scalar
// ops (sqrt, atan2, acos, floor, lt, select): one program that the passes
// optimize and every back end prints. Every branch has a fixed slot; see
// docs/IK.md.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_PARSE_CLOSEDFORMIK_H
#define ILK_PARSE_CLOSEDFORMIK_H

#include "ilk/IR/IR.h"
#include "ilk/Parse/RobotModel.h"

#include <optional>
#include <string>
#include <vector>

namespace ilk {

/// Axes closer than this to parallel (rad), or lines closer than this to
/// intersecting (m), are taken as parallel or intersecting.
constexpr double ClosedFormTolerance = 1e-9;

/// One revolute joint of the chain, with every joint at angle 0.
struct ClosedFormJoint {
  unsigned Joint = 0;    ///< index in Module::Joints
  Eigen::Vector3d Axis;  ///< unit axis, in reference coordinates
  Eigen::Vector3d Point; ///< a point of the axis, in reference coordinates
};

/// The chain from the reference frame to the target frame.
struct ClosedFormChain {
  std::vector<ClosedFormJoint> Joints; ///< from the reference outwards
  RigidPose Tool;        ///< the target frame wrt the reference, angles 0
  int Free = -1;         ///< index in Joints of the joint given as an input
  bool Position = false; ///< position only (`vect: linear`)
};

/// The decomposition chosen for a chain.
struct ClosedFormPlan {
  enum Family {
    /// Three joints, position only: axes 2 and 3 parallel (a leg).
    Position3Parallel,
    /// Three joints, position only: axes 1 and 2 intersect.
    Position3Intersecting,
    /// Six joints: axes 4, 5, 6 intersect (spherical wrist) and the first
    /// three are one of the position families.
    SphericalWristParallel,
    SphericalWristIntersecting,
    /// Six joints: axes 2, 3, 4 parallel and 5, 6 intersect (UR arms).
    ThreeParallel
  } K;
  unsigned NumSolutions = 0;
  /// The family holds for the chain reversed (the target's joints first,
  /// e.g. a spherical wrist at the base): the program solves the inverse
  /// target on the reversed chain.
  bool Reversed = false;
  std::string describe() const;

private:
  std::string describeFamily() const;
};

/// Picks the family of \p C. On failure returns nothing and says in \p Why
/// which test failed.
std::optional<ClosedFormPlan> classifyClosedForm(const ClosedFormChain &C,
                                                 std::string &Why);

/// The values a closed-form solver computes.
struct ClosedFormResult {
  Value *Solutions = nullptr; ///< jstate<NumSolutions * dofs>, slot-major
  Value *Kinds = nullptr;     ///< jstate<NumSolutions>: 0, 1 or 2
  Value *Count = nullptr;     ///< f64: the number of slots of kind 0
};

/// Appends to \p F the ops that solve \p C by \p P for the target given by
/// \p Pos (vec3) and \p Rot (rot3, null for a position-only chain), with
/// \p FreeAngle (f64, the joint position of the free joint) when the chain
/// has one. Coordinates not on the chain are 0 (the free one is the input).
ClosedFormResult buildClosedFormIK(Module &M, Function &F,
                                   const ClosedFormChain &C,
                                   const ClosedFormPlan &P, Value *Pos,
                                   Value *Rot, Value *FreeAngle, Location L);

/// Appends the choice of the solution nearest to \p QRef: returns the joint
/// state and its kind (2 and \p QRef itself when no slot is within limits).
std::pair<Value *, Value *> buildNearestSolution(Module &M, Function &F,
                                                 const ClosedFormResult &R,
                                                 unsigned NumSolutions,
                                                 Value *QRef, Location L);

} // namespace ilk

#endif // ILK_PARSE_CLOSEDFORMIK_H
