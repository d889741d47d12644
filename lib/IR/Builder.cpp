//===- Builder.cpp - Creating ops and rewriting function bodies -----------===//
#include "ilk/IR/Builder.h"

using namespace ilk;

std::unique_ptr<Op> ilk::makeOp(OpKind K, Type Ty, std::vector<Value *> Ops,
                                Location Loc) {
  auto O = std::make_unique<Op>(K, Loc);
  O->Result.Ty = Ty;
  O->Operands = std::move(Ops);
  return O;
}

std::unique_ptr<Op> ilk::makeConst(double V, Location Loc) {
  return makeConst(Type::f64(), {V}, Loc);
}

std::unique_ptr<Op> ilk::makeConst(Type Ty, std::vector<double> Nums,
                                   Location Loc) {
  auto O = makeOp(OpKind::Const, Ty, {}, Loc);
  O->Nums = std::move(Nums);
  return O;
}

bool ilk::getConstF64(const Value *V, double &Out) {
  if (!V->Def || V->Def->Kind != OpKind::Const || !V->Ty.isF64() ||
      V->Def->Nums.size() != 1)
    return false;
  Out = V->Def->Nums[0];
  return true;
}

bool ilk::isConstant(const Value *V) {
  return V->Def && V->Def->Kind == OpKind::Const;
}

BodyRewriter::BodyRewriter(Function &F) : F(F), Old(std::move(F.Body)) {
  F.Body.clear();
  // Sized up front: rehashing dominated large functions.
  Order.reserve(Old.size() + F.Args.size());
  New.reserve(Old.size());
  for (const auto &A : F.Args)
    Order[A.get()] = unsigned(Order.size());
}

std::unique_ptr<Op> BodyRewriter::take(size_t I) {
  std::unique_ptr<Op> O = std::move(Old[I]);
  for (Value *&V : O->Operands) {
    if (Value **To = Repl.lookup(V))
      V = *To;
  }
  return O;
}

void BodyRewriter::keep(std::unique_ptr<Op> O) {
  if (O->hasResult())
    Order[&O->Result] = unsigned(Order.size());
  New.push_back(std::move(O));
}

void BodyRewriter::replace(std::unique_ptr<Op> O, Value *V) {
  Repl[&O->Result] = V;
  Dropped.push_back(std::move(O));
  Changed = true;
}

Value *BodyRewriter::insert(std::unique_ptr<Op> O) {
  Value *R = O->getResult();
  keep(std::move(O));
  Changed = true;
  return R;
}

unsigned BodyRewriter::getOrder(const Value *V) const {
  const unsigned *N = Order.lookup(V);
  return N ? *N : ~0u;
}

bool BodyRewriter::finish() {
  if (Done)
    return Changed;
  Done = true;
  F.Body = std::move(New);
  Dropped.clear();
  Old.clear();
  return Changed;
}
