//===- Verifier.h - Structural and geometric checks of ILK -----*- C++ -*-===//
//
// Checks, each reported at the offending item's location:
//  - module facts: unique frame/joint/function names, frames form a forest
//    declared parents-first, every joint moves exactly one frame, unit joint
//    axes, ordered limits, every coordinate below the dof count is driven;
//  - types: frames named by types exist, sizes are positive;
//  - functions: body ends in `return`, values are defined before use in the
//    same function, `return` matches the declared outputs;
//  - every op: operand and result kinds, and geometric semantics — poses
//    compose only as (A wrt B) with (B wrt C), constant poses relate rigidly
//    attached frames, joint poses and twists use the joint's own frames, a
//    Jacobian column's joint lies between its target and reference with the
//    matching polarity, twist transport uses the pose of its coordinate
//    frame, twist and acceleration sums chain their bodies.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_IR_VERIFIER_H
#define ILK_IR_VERIFIER_H

#include "ilk/IR/IR.h"
#include "ilk/Support/Diagnostics.h"

namespace ilk {

LogicalResult verifyModule(const Module &M, DiagEngine &Diags);

} // namespace ilk

#endif // ILK_IR_VERIFIER_H
