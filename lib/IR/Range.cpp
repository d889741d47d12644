//===- Range.cpp - Intervals of scalar values from the joint limits -------===//
#include "ilk/IR/Range.h"

#include "ilk/IR/IR.h"

#include <algorithm>
#include <cmath>

using namespace ilk;

Range ilk::getCoordRange(const Module &M, uint32_t Coord) {
  Range R;
  for (const Joint &J : M.Joints) {
    if (J.isFree() || J.Coord != Coord || !J.HasLimits || J.Scale == 0.0)
      continue;
    // Lower <= s q + o <= Upper.
    double A = (J.Lower - J.Offset) / J.Scale;
    double B = (J.Upper - J.Offset) / J.Scale;
    if (A > B)
      std::swap(A, B);
    R.Lo = std::max(R.Lo, A);
    R.Hi = std::min(R.Hi, B);
  }
  return R;
}

// Deeper expressions are not worth following: joint positions are a product
// and a sum away from the coordinates.
static constexpr unsigned MaxDepth = 8;

static Range rangeOf(const Module &M, const Value &V, unsigned Depth) {
  const Range Unbounded;
  const Op *D = V.Def;
  if (!D || Depth > MaxDepth || !V.Ty.isF64())
    return Unbounded;
  auto Operand = [&](unsigned I) {
    return rangeOf(M, *D->Operands[I], Depth + 1);
  };
  switch (D->Kind) {
  case OpKind::Const:
    return {D->Nums[0], D->Nums[0]};
  case OpKind::JStateGet: {
    const Value &Q = *D->Operands[0];
    if (Q.Def || Q.ArgNo != 0 || !Q.Ty.isJState() || D->Ints.empty() ||
        D->Ints[0] < 0)
      return Unbounded;
    return getCoordRange(M, uint32_t(D->Ints[0]));
  }
  case OpKind::Neg: {
    Range A = Operand(0);
    return {-A.Hi, -A.Lo};
  }
  case OpKind::Add: {
    Range A = Operand(0), B = Operand(1);
    return {A.Lo + B.Lo, A.Hi + B.Hi};
  }
  case OpKind::Sub: {
    Range A = Operand(0), B = Operand(1);
    return {A.Lo - B.Hi, A.Hi - B.Lo};
  }
  case OpKind::Mul: {
    Range A = Operand(0), B = Operand(1);
    const double P[4] = {A.Lo * B.Lo, A.Lo * B.Hi, A.Hi * B.Lo, A.Hi * B.Hi};
    // inf * 0 is NaN: such a product is unbounded.
    for (double X : P)
      if (std::isnan(X))
        return Unbounded;
    return {*std::min_element(P, P + 4), *std::max_element(P, P + 4)};
  }
  default:
    return Unbounded;
  }
}

Range ilk::getValueRange(const Module &M, const Value &V) {
  Range R = rangeOf(M, V, 0);
  // An empty intersection of limits, or NaN from limits of opposite
  // infinities: claim nothing.
  if (!(R.Lo <= R.Hi))
    return Range();
  return R;
}
