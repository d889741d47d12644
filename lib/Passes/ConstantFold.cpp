//===- ConstantFold.cpp - Evaluate ops on constants -----------------------===//
//
// Replaces an op whose operands are all constants by the constant it
// computes (with the Evaluator, so folding and ilk-run agree), and applies
// the scalar identities of ScalarIdentities.h (x*0 = 0, x*1 = x, x+0 = x,
// x-x = 0, -(-x) = x, ...) and composition with an identity pose. Results that
// are not finite are left unfolded.
//
//===----------------------------------------------------------------------===//
#include "ilk/IR/Builder.h"
#include "ilk/IR/FrameGraph.h"
#include "ilk/IR/Geometry.h"
#include "ilk/Interp/Evaluator.h"
#include "ilk/Passes/Pass.h"
#include "ilk/Passes/ScalarIdentities.h"
#include "ilk/Support/ErrorHandling.h"

#include <Eigen/Core>
#include <cmath>

using namespace ilk;

namespace {

class ConstantFold : public Pass {
public:
  const char *getName() const override { return "constant-fold"; }
  bool run(Module &M, DiagEngine &Diags) override;

private:
  bool foldConstant(BodyRewriter &R, std::unique_ptr<Op> &O);
  bool foldIdentity(BodyRewriter &R, std::unique_ptr<Op> &O);
  Value *materialize(BodyRewriter &R, const Type &T, const RtValue &V,
                     Location Loc, Symbol Name);

  const Module *Mod = nullptr;
  std::unique_ptr<Evaluator> Eval;
  std::unique_ptr<FrameGraph> Graph;
};

} // namespace

Value *ConstantFold::materialize(BodyRewriter &R, const Type &T,
                                 const RtValue &V, Location Loc, Symbol Name) {
  auto Named = [&](Value *Res) {
    Res->Name = Name;
    return Res;
  };
  auto Rot = [&](const Eigen::Matrix3d &Rm) -> Value * {
    if (isRotationMatrix(Rm)) {
      RtValue X = Rm;
      return R.insert(makeConst(
          Type::rot3(), Evaluator::valueToLiteral(Type::rot3(), X), Loc));
    }
    std::vector<Value *> Elems;
    for (int I = 0; I < 9; ++I)
      Elems.push_back(R.insert(makeConst(Rm(I / 3, I % 3), Loc)));
    return R.insert(makeOp(OpKind::Rot3Make, Type::rot3(), Elems, Loc));
  };
  if (T.isPose()) {
    Eigen::Matrix3d Rm = V.topLeftCorner<3, 3>();
    int A = Mod->findFrame(T.Target), B = Mod->findFrame(T.Ref);
    bool Rigid = A >= 0 && B >= 0 && Graph->sameBody(A, B);
    if (!Rigid || !isRotationMatrix(Rm)) {
      // A constant pose must relate rigidly attached frames; spell other
      // constant poses as pose.make of a rotation and a position.
      Value *Rv = Rot(Rm);
      RtValue P = V.block<3, 1>(0, 3);
      Value *Pv = R.insert(makeConst(
          Type::vec3(), Evaluator::valueToLiteral(Type::vec3(), P), Loc));
      return Named(R.insert(makeOp(OpKind::PoseMake, T, {Rv, Pv}, Loc)));
    }
  }
  if (T.Kind == TypeKind::Rot3)
    return Named(Rot(V));
  return Named(R.insert(makeConst(T, Evaluator::valueToLiteral(T, V), Loc)));
}

bool ConstantFold::foldConstant(BodyRewriter &R, std::unique_ptr<Op> &O) {
  if (!hasProp(O->Kind, Pure) || hasProp(O->Kind, ConstantLike) ||
      O->Operands.empty())
    return false;
  std::vector<RtValue> Vals;
  for (const Value *V : O->Operands) {
    if (!isConstant(V))
      return false;
    Vals.push_back(Evaluator::literalToValue(V->Ty, V->Def->Nums));
  }
  std::vector<const RtValue *> Ptrs;
  for (const RtValue &V : Vals)
    Ptrs.push_back(&V);
  RtValue Res;
  Eval->evalOp(*O, Ptrs, Res);
  if (!Res.allFinite())
    return false;
  // pose.make and rot3.make of constants that cannot become a `const` are
  // already in folded form; refolding them would never reach a fixpoint.
  if (O->Kind == OpKind::Rot3Make && !isRotationMatrix(Res))
    return false;
  if (O->Kind == OpKind::PoseMake) {
    int A = Mod->findFrame(O->getType().Target);
    int B = Mod->findFrame(O->getType().Ref);
    if (A < 0 || B < 0 || !Graph->sameBody(A, B) ||
        !isRotationMatrix(Res.topLeftCorner<3, 3>()))
      return false;
  }
  Value *C = materialize(R, O->getType(), Res, O->Loc, O->Result.Name);
  R.replace(std::move(O), C);
  return true;
}

static bool isIdentityPose(const Value *V) {
  if (!isConstant(V) || !V->Ty.isPose())
    return false;
  static const double Id[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
  for (int I = 0; I < 12; ++I)
    if (V->Def->Nums[I] != Id[I])
      return false;
  return true;
}

bool ConstantFold::foldIdentity(BodyRewriter &R, std::unique_ptr<Op> &O) {
  auto Replace = [&](Value *V) {
    R.replace(std::move(O), V);
    return true;
  };
  auto Insert = [&](std::unique_ptr<Op> New) {
    New->Result.Name = O->Result.Name;
    return Replace(R.insert(std::move(New)));
  };
  Value *A = O->Operands.empty() ? nullptr : O->Operands[0];
  Value *B = O->Operands.size() > 1 ? O->Operands[1] : nullptr;
  if (O->getType().isF64() && O->Kind != OpKind::Const) {
    ScalarSimplification S = simplifyScalarOp(O->Kind, A, B);
    switch (S.K) {
    case ScalarSimplification::None:
      return false;
    case ScalarSimplification::Constant:
      return Insert(makeConst(S.Number, O->Loc));
    case ScalarSimplification::Operand:
      return Replace(S.V);
    case ScalarSimplification::NegatedOperand:
      return Insert(makeOp(OpKind::Neg, Type::f64(), {S.V}, O->Loc));
    }
    ilk_unreachable("covered simplification kinds");
  }
  switch (O->Kind) {
  case OpKind::PoseCompose:
    // compose(I, T) = T and compose(T, I) = T keep the result type exactly.
    if (isIdentityPose(A) && B->Ty == O->getType())
      return Replace(B);
    if (isIdentityPose(B) && A->Ty == O->getType())
      return Replace(A);
    return false;
  default:
    return false;
  }
}

bool ConstantFold::run(Module &M, DiagEngine &) {
  Mod = &M;
  Eval = std::make_unique<Evaluator>(M);
  Graph = std::make_unique<FrameGraph>(M);
  bool Changed = false;
  for (auto &F : M.Functions) {
    BodyRewriter R(*F);
    for (size_t I = 0; I < R.size(); ++I) {
      std::unique_ptr<Op> O = R.take(I);
      if (foldConstant(R, O) || foldIdentity(R, O))
        continue;
      R.keep(std::move(O));
    }
    Changed |= R.finish();
  }
  return Changed;
}

std::unique_ptr<Pass> ilk::createConstantFoldPass() {
  return std::make_unique<ConstantFold>();
}
