//===- Canonicalize.cpp - Canonical forms and local simplifications -------===//
//
//  - commutative ops: constants second, otherwise operands in definition
//    order, so that CSE sees a*b and b*a as one;
//  - taking apart what was just built: vec3.get(vec3.make(a,b,c), 1) = b,
//    pose.pos(pose.make(R, p)) = p, jac.get(jac.make(..), i), ...;
//  - negations: a + (-b) = a - b, (-a) + b = b - a, a - (-b) = a + b,
//    (-a) * (-b) = a * b, (-a) * c = a * (-c), -(a - b) = b - a;
//  - geometry: inverse(inverse(T)) = T, T o inverse(T) = identity,
//    neg(neg(v)) = v.
//
//===----------------------------------------------------------------------===//
#include "ilk/IR/Builder.h"
#include "ilk/Passes/Pass.h"

using namespace ilk;

namespace {
class Canonicalize : public Pass {
public:
  const char *getName() const override { return "canonicalize"; }
  bool run(Module &M, DiagEngine &Diags) override;
};
} // namespace

static const Op *defOf(const Value *V, OpKind K) {
  return V->Def && V->Def->Kind == K ? V->Def : nullptr;
}

static bool simplify(BodyRewriter &R, std::unique_ptr<Op> &O) {
  auto Replace = [&](Value *V) {
    R.replace(std::move(O), V);
    return true;
  };
  auto Insert = [&](std::unique_ptr<Op> New) {
    New->Result.Name = O->Result.Name;
    return Replace(R.insert(std::move(New)));
  };
  auto Scalar = [&](OpKind K, Value *X, Value *Y) {
    return Insert(makeOp(K, Type::f64(), {X, Y}, O->Loc));
  };
  Value *A = O->Operands.empty() ? nullptr : O->Operands[0];
  Value *B = O->Operands.size() > 1 ? O->Operands[1] : nullptr;
  auto Index = [&]() { return int64_t(O->getIndex()); };
  auto Forward = [&](OpKind MakeKind, int64_t I) {
    const Op *Mk = defOf(A, MakeKind);
    if (!Mk || I < 0 || I >= int64_t(Mk->Operands.size()))
      return false;
    return Replace(Mk->Operands[I]);
  };

  switch (O->Kind) {
  case OpKind::Add:
    if (const Op *N = defOf(B, OpKind::Neg))
      return Scalar(OpKind::Sub, A, N->Operands[0]);
    if (const Op *N = defOf(A, OpKind::Neg))
      return Scalar(OpKind::Sub, B, N->Operands[0]);
    return false;
  case OpKind::Sub:
    if (const Op *N = defOf(B, OpKind::Neg))
      return Scalar(OpKind::Add, A, N->Operands[0]);
    return false;
  case OpKind::Mul: {
    const Op *NA = defOf(A, OpKind::Neg), *NB = defOf(B, OpKind::Neg);
    if (NA && NB)
      return Scalar(OpKind::Mul, NA->Operands[0], NB->Operands[0]);
    double C;
    if (NA && getConstF64(B, C))
      return Scalar(OpKind::Mul, NA->Operands[0],
                    R.insert(makeConst(-C, O->Loc)));
    return false;
  }
  case OpKind::Neg:
    if (const Op *S = defOf(A, OpKind::Sub))
      return Scalar(OpKind::Sub, S->Operands[1], S->Operands[0]);
    return false;
  case OpKind::Vec3Get:
    return Forward(OpKind::Vec3Make, Index());
  case OpKind::JStateGet:
    return Forward(OpKind::JStateMake, Index());
  case OpKind::Rot3Get:
    return Forward(OpKind::Rot3Make, O->getRow() * 3 + O->getColumn());
  case OpKind::JacGet:
    return Forward(OpKind::JacMake, Index());
  case OpKind::PoseRot:
    return Forward(OpKind::PoseMake, 0);
  case OpKind::PosePos:
    return Forward(OpKind::PoseMake, 1);
  case OpKind::TwistAng:
    return Forward(OpKind::TwistMake, 0);
  case OpKind::TwistLin:
    return Forward(OpKind::TwistMake, 1);
  case OpKind::AccelAng:
    return Forward(OpKind::AccelMake, 0);
  case OpKind::AccelLin:
    return Forward(OpKind::AccelMake, 1);
  case OpKind::PoseInverse:
    if (const Op *I = defOf(A, OpKind::PoseInverse))
      return Replace(I->Operands[0]);
    return false;
  case OpKind::TwistNeg:
    if (const Op *N = defOf(A, OpKind::TwistNeg))
      if (N->Operands[0]->Ty == O->getType())
        return Replace(N->Operands[0]);
    return false;
  case OpKind::PoseCompose: {
    const Op *IA = defOf(A, OpKind::PoseInverse);
    const Op *IB = defOf(B, OpKind::PoseInverse);
    if ((IA && IA->Operands[0] == B) || (IB && IB->Operands[0] == A))
      return Insert(makeConst(O->getType(),
                              {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}, O->Loc));
    return false;
  }
  default:
    return false;
  }
}

bool Canonicalize::run(Module &M, DiagEngine &) {
  bool Changed = false;
  for (auto &F : M.Functions) {
    BodyRewriter R(*F);
    for (size_t I = 0; I < R.size(); ++I) {
      std::unique_ptr<Op> O = R.take(I);
      if (hasProp(O->Kind, Commutative) && O->Operands.size() == 2) {
        Value *&X = O->Operands[0], *&Y = O->Operands[1];
        bool CX = isConstant(X), CY = isConstant(Y);
        if ((CX && !CY) || (CX == CY && R.getOrder(Y) < R.getOrder(X))) {
          std::swap(X, Y);
          R.markChanged();
        }
      }
      if (simplify(R, O))
        continue;
      R.keep(std::move(O));
    }
    Changed |= R.finish();
  }
  return Changed;
}

std::unique_ptr<Pass> ilk::createCanonicalizePass() {
  return std::make_unique<Canonicalize>();
}
