//===- IK.h - What an inverse-kinematics op refers to -----------*- C++ -*-===//
//
// The verifier, the evaluator and the C++ emitter all need the same facts
// about an ik.* op: its forward function, which of that function's outputs
// are the pose and the Jacobian of the frame pair, and the coordinates the
// Jacobian's columns stand for.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_IR_IK_H
#define ILK_IR_IK_H

#include "ilk/IR/FrameGraph.h"
#include "ilk/IR/IR.h"
#include "ilk/IR/OpCases.h"
#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/LogicalResult.h"

#include <vector>

namespace ilk {

enum class IKSpace { Linear, Angular, Pose };

bool isIKOp(OpKind K);
bool isPositionIK(OpKind K);
IKSpace getIKSpace(OpKind K);

struct IKInfo {
  const Function *FK = nullptr;
  unsigned PoseOut = 0, JacOut = 0; ///< output indices in FK
  int Target = -1, Ref = -1;        ///< frames of the pair
  std::vector<uint32_t> Coords;     ///< Jacobian columns, ascending
};

/// Position limits of coordinates \p Coords (of the joint that is each
/// coordinate itself), +-infinity where there are none.
void getCoordLimits(const Module &M, const std::vector<uint32_t> &Coords,
                    std::vector<double> &Lo, std::vector<double> &Hi);

/// Resolves the forward function of ik.* op \p O of a function of \p M and
/// checks it: a function other than the op's own, without ik.* ops, taking
/// only jstate<dofs>, with one pose<@A wrt @B> output and a jac<k, @A wrt @B>
/// output (at @A, in @B). On failure reports why, as an error at the op.
LogicalResult getIKInfo(const Module &M, const FrameGraph &G, const Op &O,
                        const Function *Containing, IKInfo &Out,
                        DiagEngine &Diags);

/// The same for an ik.* op of a verified module, where it cannot fail.
IKInfo getVerifiedIKInfo(const Module &M, const FrameGraph &G, const Op &O);

} // namespace ilk

#endif // ILK_IR_IK_H
