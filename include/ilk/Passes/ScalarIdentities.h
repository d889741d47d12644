//===- ScalarIdentities.h - Algebraic identities of f64 ops -----*- C++ -*-===//
//
// The one home of the scalar identities. constant-fold applies them to ops
// in a body; lower-to-scalar applies them while it builds, so that the naive
// expansion of large robots never materializes the ops a cleanup would
// delete. Both get the same rules from here.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_PASSES_SCALARIDENTITIES_H
#define ILK_PASSES_SCALARIDENTITIES_H

#include "ilk/IR/IR.h"

namespace ilk {

/// What an f64 op simplifies to: a constant, one of its operands, or the
/// negation of one.
struct ScalarSimplification {
  enum Kind : uint8_t { None, Constant, Operand, NegatedOperand };
  Kind K = None;
  double Number = 0;  ///< for Constant
  Value *V = nullptr; ///< for Operand and NegatedOperand

  explicit operator bool() const { return K != None; }
};

/// The simplification of `K(A, B)` (B is null for neg), by
///   c1 op c2 = c (when finite), -c = c', x*0 = 0, x*1 = x, x*-1 = -x,
///   x+0 = x, x-0 = x, 0-x = -x, x-x = 0, x/1 = x, x/-1 = -x, -(-x) = x,
/// commuted where the op commutes; None for anything else.
ScalarSimplification simplifyScalarOp(OpKind K, Value *A, Value *B);

} // namespace ilk

#endif // ILK_PASSES_SCALARIDENTITIES_H
