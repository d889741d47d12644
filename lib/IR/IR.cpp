//===- IR.cpp - ILK modules, functions and ops ----------------------------===//
#include "ilk/IR/IR.h"
#include "ilk/Support/ErrorHandling.h"

#include <algorithm>

using namespace ilk;

static const OpInfo OpTable[] = {
#define ILK_OP(Enum, Mnemonic, Signature, Operands, Result, Props)             \
  {Mnemonic, Signature, Operands, Result, Props},
#include "ilk/IR/Ops.def"
};

const OpInfo &ilk::getOpInfo(OpKind K) { return OpTable[unsigned(K)]; }

unsigned ilk::getNumOpKinds() { return sizeof(OpTable) / sizeof(OpTable[0]); }

std::optional<TypeKind> ilk::getKindOfLetter(char Letter) {
  switch (Letter) {
  case 'f':
    return TypeKind::F64;
  case '3':
    return TypeKind::Vec3;
  case 'r':
    return TypeKind::Rot3;
  case 'p':
    return TypeKind::Pose;
  case 't':
    return TypeKind::Twist;
  case 'a':
    return TypeKind::Accel;
  case 'J':
    return TypeKind::Jac;
  case 'F':
    return TypeKind::Force;
  case 'I':
    return TypeKind::Inertia;
  case 'j':
  case 'q':
    return TypeKind::JState;
  default:
    return std::nullopt;
  }
}

std::optional<OpKind> ilk::lookupOpKind(std::string_view Mnemonic) {
  for (unsigned I = 0, E = getNumOpKinds(); I != E; ++I)
    if (Mnemonic == OpTable[I].Mnemonic)
      return OpKind(I);
  return std::nullopt;
}

Value *Function::addArg(Symbol Name, Type Ty) {
  auto V = std::make_unique<Value>();
  V->Ty = Ty;
  V->ArgNo = int(Args.size());
  V->Name = Name;
  Args.push_back(std::move(V));
  return Args.back().get();
}

Op *Function::getReturn() const {
  if (Body.empty() || Body.back()->Kind != OpKind::Return)
    return nullptr;
  return Body.back().get();
}

Op *Function::append(std::unique_ptr<Op> O) {
  Body.push_back(std::move(O));
  return Body.back().get();
}

Value *Function::getArg(std::string_view N, const SymbolTable &Syms) const {
  for (const auto &A : Args)
    if (Syms.str(A->Name) == N)
      return A.get();
  return nullptr;
}

void Module::ensureIndex() const {
  if (IndexedFrames != Frames.size()) {
    FrameIndex.clear();
    for (size_t I = 0; I < Frames.size(); ++I)
      FrameIndex.emplace(Frames[I].Name, int(I));
    IndexedFrames = Frames.size();
  }
  if (IndexedJoints != Joints.size()) {
    JointIndex.clear();
    NumDofs = 0;
    for (size_t I = 0; I < Joints.size(); ++I) {
      JointIndex.emplace(Joints[I].Name, int(I));
      if (!Joints[I].isFree())
        NumDofs = std::max(NumDofs, Joints[I].Coord + 1);
    }
    IndexedJoints = Joints.size();
  }
}

void Module::reindex() {
  IndexedFrames = IndexedJoints = ~size_t(0);
  ensureIndex();
}

int Module::findFrame(Symbol S) const {
  ensureIndex();
  auto It = FrameIndex.find(S);
  return It == FrameIndex.end() ? -1 : It->second;
}

int Module::findJoint(Symbol S) const {
  ensureIndex();
  auto It = JointIndex.find(S);
  return It == JointIndex.end() ? -1 : It->second;
}

unsigned Op::getIndex() const {
  ILK_ASSERT((Kind == OpKind::JStateGet || Kind == OpKind::Vec3Get ||
              Kind == OpKind::JacGet) &&
                 Ints.size() == 1 && Ints[0] >= 0,
             "getIndex of an op without a verified index");
  return unsigned(Ints[0]);
}

unsigned Op::getRow() const {
  ILK_ASSERT(Kind == OpKind::Rot3Get && Ints.size() == 2 && Ints[0] >= 0,
             "getRow of an op without a verified row");
  return unsigned(Ints[0]);
}

unsigned Op::getColumn() const {
  ILK_ASSERT(Kind == OpKind::Rot3Get && Ints.size() == 2 && Ints[1] >= 0,
             "getColumn of an op without a verified column");
  return unsigned(Ints[1]);
}

int Op::getPolarity() const {
  ILK_ASSERT(Kind == OpKind::JacCol && Ints.size() == 1 &&
                 (Ints[0] == 1 || Ints[0] == -1),
             "getPolarity of an op without a verified polarity");
  return int(Ints[0]);
}

const Joint &Module::getJointOf(const Op &O) const {
  int J = findJoint(O.Sym);
  ILK_ASSERT(J >= 0, "joint op naming no joint (unverified module)");
  return Joints[J];
}

Function *Module::findFunction(Symbol S) const {
  for (const auto &F : Functions)
    if (F->Name == S)
      return F.get();
  return nullptr;
}

uint32_t Module::getNumDofs() const {
  ensureIndex();
  return NumDofs;
}
