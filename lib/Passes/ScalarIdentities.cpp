//===- ScalarIdentities.cpp - Algebraic identities of f64 ops -------------===//
#include "ilk/Passes/ScalarIdentities.h"
#include "ilk/IR/Builder.h"

#include <cmath>

using namespace ilk;

ScalarSimplification ilk::simplifyScalarOp(OpKind K, Value *A, Value *B) {
  using S = ScalarSimplification;
  auto Constant = [](double C) {
    S R;
    R.K = S::Constant;
    R.Number = C;
    return R;
  };
  auto Same = [](Value *V, bool Negated = false) {
    S R;
    R.K = Negated ? S::NegatedOperand : S::Operand;
    R.V = V;
    return R;
  };
  // Constants that overflow are left alone: no value may become non-finite.
  auto Folded = [&](double C) { return std::isfinite(C) ? Constant(C) : S(); };
  double X = 0, Y = 0;
  bool CA = A && getConstF64(A, X), CB = B && getConstF64(B, Y);
  switch (K) {
  case OpKind::Mul:
    if (CA && CB && std::isfinite(X * Y))
      return Constant(X * Y);
    if ((CA && X == 0) || (CB && Y == 0))
      return Constant(0);
    if (CA && (X == 1 || X == -1))
      return Same(B, X == -1);
    if (CB && (Y == 1 || Y == -1))
      return Same(A, Y == -1);
    return S();
  case OpKind::Add:
    if (CA && CB)
      return Folded(X + Y);
    if (CA && X == 0)
      return Same(B);
    if (CB && Y == 0)
      return Same(A);
    return S();
  case OpKind::Sub:
    if (CA && CB)
      return Folded(X - Y);
    if (CB && Y == 0)
      return Same(A);
    if (CA && X == 0)
      return Same(B, true);
    if (A == B)
      return Constant(0);
    return S();
  case OpKind::Div:
    if (CB && (Y == 1 || Y == -1))
      return Same(A, Y == -1);
    return S();
  case OpKind::Neg:
    if (CA)
      return Constant(-X);
    if (A->Def && A->Def->Kind == OpKind::Neg)
      return Same(A->Def->Operands[0]);
    return S();
  default:
    return S();
  }
}
