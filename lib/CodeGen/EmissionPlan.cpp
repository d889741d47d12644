//===- EmissionPlan.cpp - What every back end prints ----------------------===//
#include "ilk/CodeGen/EmissionPlan.h"
#include "ilk/CodeGen/CppNames.h"
#include "ilk/IR/Range.h"
#include "ilk/Support/ErrorHandling.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

using namespace ilk;

std::string ilk::describeValue(const Module &M, const FrameGraph &G,
                               const Type &T, const LayoutWords &L) {
  auto S = [&](Symbol X) { return M.str(X); };
  switch (T.Kind) {
  case TypeKind::Pose:
    return "pose of " + S(T.Target) + " wrt " + S(T.Ref) + L.Pose;
  case TypeKind::Twist:
  case TypeKind::Accel:
  case TypeKind::Jac: {
    std::string K = T.isJac()
                        ? "Jacobian (6x" + std::to_string(T.N) + L.JacobianEnd
                    : T.isTwist() ? std::string("twist") + L.Motion
                                  : std::string("acceleration") + L.Motion;
    std::string D = K + " of " + S(T.Target) + " wrt " + S(T.Ref);
    if (T.Point != T.Target)
      D += " at the origin of " + S(T.Point);
    D += ", in " + S(T.Coord) + " coordinates";
    if (T.isJac() &&
        G.crossesFreeJoint(M.findFrame(T.Target), M.findFrame(T.Ref)))
      D += "; its first 6 columns are per component of the floating base's "
           "body twist";
    return D;
  }
  default:
    return typeToString(T, M.getSymbols());
  }
}

bool ilk::speedAndEffort(const ModulePlan &P, std::string &Vel,
                         std::string &Eff) {
  bool Any = false;
  Vel.clear();
  Eff.clear();
  for (unsigned C = 0; C < P.getNumDofs(); ++C) {
    const Joint &J = P.getCoordJoint(C);
    Any |= J.MaxVelocity != 0.0 || J.MaxEffort != 0.0;
    Vel += std::string(C ? ", " : "") + cppDouble(J.MaxVelocity);
    Eff += std::string(C ? ", " : "") + cppDouble(J.MaxEffort);
  }
  return Any;
}

bool ilk::isBaseInput(const Value &Arg) {
  return Arg.Ty.isPose() || Arg.Ty.isTwist() || Arg.Ty.isAccel();
}

std::string ilk::describeIKResult(const Module &M, const IKForm &F) {
  const Type &P = F.Info.FK->Outputs[F.Info.PoseOut].Ty;
  const IKSpace S = getIKSpace(F.IK->Kind);
  const std::string Of =
      " of " + M.str(P.Target) + " wrt " + M.str(P.Ref) + " (docs/IK.md)";
  if (isPositionIK(F.IK->Kind))
    return std::string("joint positions within the limits reaching the ") +
           (S == IKSpace::Linear    ? "position"
            : S == IKSpace::Angular ? "orientation"
                                    : "pose") +
           Of;
  return std::string("joint velocities realizing the ") +
         (S == IKSpace::Linear    ? "linear velocity"
          : S == IKSpace::Angular ? "angular velocity"
                                  : "twist") +
         Of;
}

static bool isTrig(const Op &O) {
  return O.Kind == OpKind::Sin || O.Kind == OpKind::Cos;
}

//===----------------------------------------------------------------------===//
// ModulePlan
//===----------------------------------------------------------------------===//

ModulePlan::ModulePlan(const Module &M) : M(M), G(M), Dofs(M.getNumDofs()) {
  // The joint named after each coordinate: the one that is the coordinate
  // itself (scale 1, offset 0) if any.
  CoordJoint.assign(Dofs, -1);
  auto Plain = [&](int J) {
    return M.Joints[J].Scale == 1.0 && M.Joints[J].Offset == 0.0;
  };
  for (size_t J = 0; J < M.Joints.size(); ++J) {
    if (M.Joints[J].isFree())
      continue;
    int &C = CoordJoint[M.Joints[J].Coord];
    if (C < 0 || (Plain(int(J)) && !Plain(C)))
      C = int(J);
  }
  for (const auto &FP : M.Functions) {
    const Function &F = *FP;
    SolverPlan S;
    S.F = &F;
    for (const auto &A : F.Args)
      S.AllJState &= A->Ty.isJState() && A->Ty.N == Dofs;
    for (const FuncOutput &O : F.Outputs)
      S.HasPose |= O.Ty.isPose();
    bool AnyTrig = false;
    bool PlainTrig = !F.Args.empty() && F.Args[0]->Ty.isJState();
    for (const auto &O : F.Body) {
      if (isTrig(*O)) {
        AnyTrig = true;
        if (getValueRange(M, *O->Operands[0]).within(SmallTrigBound))
          S.SmallTrig.insert(O->Operands[0]);
        const Op *D = O->Operands[0]->Def;
        PlainTrig &= D && D->Kind == OpKind::JStateGet &&
                     D->Operands[0] == F.Args[0].get();
      }
      S.HasIKPos |= isPositionIK(O->Kind);
      S.HasIKVel |= isIKOp(O->Kind) && !isPositionIK(O->Kind);
      if (isIKOp(O->Kind))
        IK[O.get()] = getVerifiedIKInfo(M, G, *O);
      if (O->Kind == OpKind::Const && O->getType().isPose()) {
        const Type &T = O->getType();
        unsigned Found = unsigned(Constants.size());
        for (unsigned I = 0; I < Constants.size(); ++I)
          if (Constants[I].Target == T.Target && Constants[I].Ref == T.Ref &&
              Constants[I].Nums == O->Nums)
            Found = I;
        if (Found == Constants.size())
          Constants.push_back({T.Target, T.Ref, O->Nums});
        ConstantIndex[O.get()] = Found;
      }
    }
    // IK code calls the forward function with its own sines and cosines.
    S.TrigGiven = AnyTrig && PlainTrig && !S.HasIKPos && !S.HasIKVel;
    Solvers.push_back(std::move(S));
  }
  for (SolverPlan &S : Solvers)
    S.HasIKForm = matchIKForm(*S.F, S.Form);
}

const Joint &ModulePlan::getCoordJoint(unsigned C) const {
  ILK_ASSERT(C < Dofs && CoordJoint[C] >= 0, "a coordinate no joint moves");
  return M.Joints[CoordJoint[C]];
}

const SolverPlan &ModulePlan::solverOf(const Function *F) const {
  return Solvers[indexOf(F)];
}

size_t ModulePlan::indexOf(const Function *F) const {
  for (size_t I = 0; I < Solvers.size(); ++I)
    if (Solvers[I].F == F)
      return I;
  ilk_unreachable("function of another module");
}

bool ModulePlan::anyIK() const {
  for (const SolverPlan &S : Solvers)
    if (S.HasIKPos || S.HasIKVel)
      return true;
  return false;
}

unsigned ModulePlan::constantOf(const Op &O) const {
  auto It = ConstantIndex.find(&O);
  ILK_ASSERT(It != ConstantIndex.end(), "not a constant pose of the module");
  return It->second;
}

const IKInfo &ModulePlan::ikInfo(const Op &O) const {
  auto It = IK.find(&O);
  ILK_ASSERT(It != IK.end(), "not an ik op of the module");
  return It->second;
}

const Joint &ModulePlan::joint(const Op &O) const { return M.getJointOf(O); }

std::vector<std::string> ModulePlan::jacobianColumns(const Type &T) const {
  std::vector<std::string> Out;
  int A = M.findFrame(T.Target), B = M.findFrame(T.Ref);
  if (G.crossesFreeJoint(A, B)) {
    std::string Free = "base";
    for (const Joint &J : M.Joints)
      if (J.isFree())
        Free = M.str(J.Name);
    for (const char *C : {"wx", "wy", "wz", "vx", "vy", "vz"})
      Out.push_back(Free + ":" + C);
  }
  for (uint32_t C : G.getPathCoords(M, A, B))
    Out.push_back(M.str(getCoordJoint(C).Name));
  ILK_ASSERT(Out.size() == T.N, "a Jacobian type of other columns");
  return Out;
}

bool ModulePlan::isForward(const Op &O) const { return G.isForwardJointOp(O); }

bool ModulePlan::matchIKForm(const Function &F, IKForm &Out) const {
  if (F.Outputs.size() != 1 || !F.Outputs[0].Ty.isJState())
    return false;
  const Op *IKOp = nullptr;
  const Op *Make = nullptr;
  for (const auto &O : F.Body) {
    if (isIKOp(O->Kind)) {
      if (IKOp)
        return false;
      IKOp = O.get();
    } else if (O->Kind == OpKind::PoseMake && !Make) {
      Make = O.get();
    } else if (O->Kind != OpKind::Return) {
      return false;
    }
  }
  const Op *Ret = F.getReturn();
  if (!IKOp || !Ret || Ret->Operands.size() != 1 ||
      Ret->Operands[0] != &IKOp->Result)
    return false;
  auto IsArg = [&](const Value *V) { return V && V->ArgNo >= 0; };
  const Value *Q = IKOp->Operands[0], *Tgt = IKOp->Operands[1];
  if (!IsArg(Q))
    return false;
  std::string Roles(F.Args.size(), '?');
  Roles[size_t(Q->ArgNo)] = 'g';
  bool Pos = isPositionIK(IKOp->Kind);
  IKSpace Space = getIKSpace(IKOp->Kind);
  if (Make && Tgt == &Make->Result) {
    const Value *R = Make->Operands[0], *P = Make->Operands[1];
    if (!Pos || Space != IKSpace::Pose || !IsArg(R) || !IsArg(P))
      return false;
    Roles[size_t(R->ArgNo)] = 'r';
    Roles[size_t(P->ArgNo)] = 'p';
  } else if (IsArg(Tgt) && !Make) {
    char Role = Pos ? (Space == IKSpace::Pose     ? 'T'
                       : Space == IKSpace::Linear ? 'p'
                                                  : 'r')
                    : (Space == IKSpace::Pose ? 'V' : 'v');
    Roles[size_t(Tgt->ArgNo)] = Role;
  } else {
    return false;
  }
  if (Roles.find('?') != std::string::npos)
    return false;
  Out.IK = IKOp;
  Out.Info = ikInfo(*IKOp);
  Out.Roles = Roles;
  return true;
}

//===----------------------------------------------------------------------===//
// BodyPlan
//===----------------------------------------------------------------------===//

BodyPlan::BodyPlan(const SolverPlan &S, TrigStrategy Trig,
                   const std::vector<bool> &Copied)
    : S(S), Trig(Trig) {
  const Function &F = *S.F;
  const bool Given = Trig == TrigStrategy::Given;
  ILK_ASSERT(!Given || S.TrigGiven, "precomputed trig for a solver without");
  size_t N = F.Args.size() + F.Body.size();
  Live.reserve(N);
  Inlined.reserve(N);
  Uses.reserve(N);
  // Liveness. With the sines and cosines given, trig ops read no operand.
  for (size_t I = F.Body.size(); I-- > 0;) {
    const Op &O = *F.Body[I];
    if (O.hasResult() && !Uses.count(&O.Result) && hasProp(O.Kind, Pure))
      continue;
    Live.insert(&O);
    if (!(Given && isTrig(O)))
      for (const Value *V : O.Operands)
        ++Uses[V];
  }
  // The batch: arguments of sin/cos that depend on no other sin/cos are
  // computed first and evaluated together.
  PtrSet<Op> Before; // ops not emitted in the main sequence
  if (Trig == TrigStrategy::Batch) {
    std::unordered_set<const Value *> TrigDependent;
    std::unordered_map<const Value *, unsigned> ArgIndex;
    for (const auto &O : F.Body) {
      if (!Live.count(O.get()) || !O->hasResult())
        continue;
      bool Dep = isTrig(*O);
      for (const Value *V : O->Operands)
        Dep |= TrigDependent.count(V) > 0;
      if (Dep)
        TrigDependent.insert(&O->Result);
      if (isTrig(*O) && !TrigDependent.count(O->Operands[0]) &&
          ArgIndex.emplace(O->Operands[0], TrigArgs.size()).second)
        TrigArgs.push_back(O->Operands[0]);
    }
    if (TrigArgs.size() < 2) // nothing to gain over one libm call
      TrigArgs.clear();
    // The angles the joint limits bound first: one call of the runtime's
    // small form takes them.
    TrigSmall =
        unsigned(std::stable_partition(
                     TrigArgs.begin(), TrigArgs.end(),
                     [&](const Value *V) { return S.SmallTrig.count(V) > 0; }) -
                 TrigArgs.begin());
    for (unsigned I = 0; I < TrigArgs.size(); ++I)
      ArgIndex[TrigArgs[I]] = I;
    if (!TrigArgs.empty()) {
      // The ops the arguments need, in program order, before the batch.
      std::unordered_set<const Op *> Need;
      std::vector<const Value *> Work(TrigArgs.begin(), TrigArgs.end());
      while (!Work.empty()) {
        const Value *V = Work.back();
        Work.pop_back();
        if (!V->Def || !Need.insert(V->Def).second)
          continue;
        for (const Value *X : V->Def->Operands)
          Work.push_back(X);
      }
      for (const auto &O : F.Body) {
        if (!Live.count(O.get()) || !isTrig(*O))
          continue;
        auto It = ArgIndex.find(O->Operands[0]);
        if (It == ArgIndex.end())
          continue;
        TrigSlot[O.get()] = It->second;
        Before.insert(O.get());
      }
      for (const auto &O : F.Body)
        if (Need.count(O.get()) && Before.insert(O.get()))
          Statements.push_back({Statement::Compute, O.get()});
      Statements.push_back({Statement::TrigBatch, nullptr});
    }
  }
  // Results that go straight into an output parameter; aggregates built only
  // for an output are written into it element by element.
  if (const Op *Ret = F.getReturn())
    for (size_t K = 0; K < Ret->Operands.size(); ++K) {
      const Value *V = Ret->Operands[K];
      // A precomputed sine or cosine is read, not computed: the return
      // copies it.
      if (!V->Def || V->Def->Kind == OpKind::Const || Uses[V] != 1 ||
          isPrecomputedTrig(*V->Def) || (K < Copied.size() && Copied[K]))
        continue;
      DirectOut[V] = int(K);
      std::vector<const Op *> Work = {V->Def};
      while (!Work.empty()) {
        const Op *D = Work.back();
        Work.pop_back();
        if (!hasProp(D->Kind, Builds))
          continue;
        Inlined.insert(D);
        for (const Value *X : D->Operands)
          if (X->Def && !X->Ty.isF64() && Uses[X] == 1)
            Work.push_back(X->Def);
      }
    }
  for (const auto &O : F.Body) {
    if (!Live.count(O.get()))
      continue;
    if (isIKOp(O->Kind))
      (isPositionIK(O->Kind) ? LivePosIK : LiveVelIK) = true;
    if (O->Kind == OpKind::Const && O->getType().isPose() &&
        !DirectOut.count(&O->Result))
      ReadsConstants = true;
  }
  ReadsConstants |= LivePosIK || LiveVelIK; // the forward function takes mc

  for (const auto &O : F.Body) {
    if (!Live.count(O.get()) || Before.count(O.get()) || (Given && isTrig(*O)))
      continue;
    if (!Inlined.count(O.get()))
      Statements.push_back({Statement::Compute, O.get()});
    else if (DirectOut.count(&O->Result)) // the top of an inlined tree
      Statements.push_back({Statement::WriteOutput, O.get()});
  }
}

bool BodyPlan::isPrecomputedTrig(const Op &O) const {
  return isTrig(O) && (Trig == TrigStrategy::Given || TrigSlot.count(&O));
}

void ilk::keepConstantPoses(const Module &M, CodeGenOptions &O) {
  ModulePlan P(M);
  for (const ConstantPose &C : P.constants())
    O.KinGenConstants.push_back({M.str(C.Target), M.str(C.Ref), C.Nums});
}

std::vector<OutputPiece> ilk::outputPieces(const BodyPlan &B, const Op &Top) {
  std::vector<OutputPiece> Out;
  // (value, row, column) of what is left to place, in order.
  auto Place = [&](auto &&Self, const Value *V, unsigned R0,
                   unsigned C0) -> void {
    const Op *D = V->Def;
    if (!D || !B.Inlined.count(D)) {
      Out.push_back({V, R0, C0});
      return;
    }
    switch (D->Kind) {
    case OpKind::PoseMake:
      Self(Self, D->Operands[0], R0, C0);
      Self(Self, D->Operands[1], R0, C0 + 3);
      Out.push_back({nullptr, R0 + 3, C0});
      return;
    case OpKind::Rot3Make:
      for (unsigned I = 0; I < 9; ++I)
        Out.push_back({D->Operands[I], R0 + I / 3, C0 + I % 3});
      return;
    case OpKind::Vec3Make:
    case OpKind::JStateMake:
      for (unsigned I = 0; I < D->Operands.size(); ++I)
        Out.push_back({D->Operands[I], R0 + I, C0});
      return;
    case OpKind::TwistMake:
    case OpKind::AccelMake:
      Self(Self, D->Operands[0], R0, C0);
      Self(Self, D->Operands[1], R0 + 3, C0);
      return;
    case OpKind::JacMake:
      for (unsigned I = 0; I < D->Operands.size(); ++I)
        Self(Self, D->Operands[I], R0, C0 + I);
      return;
    default:
      ilk_unreachable("an inlined op that is not a make op");
    }
  };
  Place(Place, &Top.Result, 0, 0);
  return Out;
}

/// The elements a statement writes: the measure of a part's size.
static size_t elementsOf(const BodyPlan &B, const Statement &St) {
  switch (St.K) {
  case Statement::TrigBatch:
    return 2 * B.TrigArgs.size();
  case Statement::WriteOutput:
  case Statement::Compute:
    if (!St.O->hasResult())
      return 1;
    return size_t(St.O->getType().rows()) * St.O->getType().cols();
  }
  ilk_unreachable("covered statement kinds");
}

size_t ilk::bodyElements(const BodyPlan &B) {
  size_t Total = 0;
  for (const Statement &St : B.Statements)
    Total += elementsOf(B, St);
  return Total;
}

BodySplit ilk::splitBody(const BodyPlan &B, size_t MaxElements) {
  BodySplit Out;
  const Function &F = *B.S.F;
  if (B.LivePosIK || B.LiveVelIK || B.S.HasIKPos || B.S.HasIKVel)
    return Out;
  const size_t Total = bodyElements(B);
  if (MaxElements == 0 || Total <= MaxElements)
    return Out;
  const size_t PartElements = std::max<size_t>(1, MaxElements / 2);
  // Parts of about PartElements; the last one takes a short remainder.
  std::vector<size_t> Begins = {0};
  size_t Size = 0, Left = Total;
  for (size_t I = 0; I < B.Statements.size(); ++I) {
    size_t E = elementsOf(B, B.Statements[I]);
    if (Size >= PartElements && Left > PartElements / 2) {
      Begins.push_back(I);
      Size = 0;
    }
    Size += E;
    Left -= E;
  }
  std::unordered_map<const Value *, size_t> ArgIndex;
  for (size_t I = 0; I < F.Args.size(); ++I)
    ArgIndex[F.Args[I].get()] = I;
  // Locals are the results of Compute statements the back ends name: not
  // outputs computed in place, literals, constant poses or precomputed trig
  // (other constants, a vec3 say, are locals).
  auto IsLocal = [&](const Value *V) {
    const Op *D = V->Def;
    return D && !B.DirectOut.count(V) && !B.Inlined.count(D) &&
           !(D->Kind == OpKind::Const &&
             (D->getType().isF64() || D->getType().isPose())) &&
           !B.isPrecomputedTrig(*D);
  };
  // Output pieces of locals are written where the local is computed.
  PtrMap<Value, size_t> StatementOf;
  for (size_t I = 0; I < B.Statements.size(); ++I) {
    const Statement &St = B.Statements[I];
    if (St.O && St.O->hasResult() && IsLocal(&St.O->Result))
      StatementOf[&St.O->Result] = I;
  }
  for (size_t I = 0; I < B.Statements.size(); ++I) {
    const Statement &St = B.Statements[I];
    if (St.K != Statement::WriteOutput || St.O->getType().isF64())
      continue;
    std::vector<OutputPiece> &L = Out.Late[I];
    for (const OutputPiece &P : outputPieces(B, *St.O))
      if (const size_t *J = P.Src ? StatementOf.lookup(P.Src) : nullptr)
        Out.Early[*J].push_back({St.O, P});
      else
        L.push_back(P);
  }
  // The values a statement reads by name: an op's operands, the pieces of
  // a WriteOutput left to it, and the locals written early after it.
  auto Reads = [&](size_t I, auto &&Visit) {
    const Statement &St = B.Statements[I];
    if (St.K == Statement::TrigBatch) {
      for (const Value *V : B.TrigArgs)
        Visit(V);
    } else if (St.K == Statement::Compute) {
      // The return copies only the outputs not computed in place.
      for (size_t K = 0; K < St.O->Operands.size(); ++K) {
        const Value *V = St.O->Operands[K];
        const int *D = B.DirectOut.lookup(V);
        if (St.O->Kind != OpKind::Return || !D || *D != int(K))
          Visit(V);
      }
    } else if (auto L = Out.Late.find(I); L != Out.Late.end()) {
      for (const OutputPiece &P : L->second)
        if (P.Src)
          Visit(P.Src);
    } else { // a scalar output
      Visit(&St.O->Result);
    }
    if (auto E = Out.Early.find(I); E != Out.Early.end())
      for (const auto &[Top, P] : E->second)
        Visit(&Top->Result);
  };
  PtrMap<Value, unsigned> Defined;
  Out.Parts.resize(Begins.size());
  for (unsigned P = 0; P < Begins.size(); ++P) {
    BodySplit::Part &Pt = Out.Parts[P];
    Pt.Begin = Begins[P];
    Pt.End = P + 1 < Begins.size() ? Begins[P + 1] : B.Statements.size();
    Pt.Args.assign(F.Args.size(), false);
    Pt.Outs.assign(F.Outputs.size(), false);
    PtrSet<Op> Consts;
    for (size_t I = Pt.Begin; I < Pt.End; ++I) {
      const Statement &St = B.Statements[I];
      if (St.K == Statement::TrigBatch)
        Pt.Record = Out.RecordTrig = true;
      // A WriteOutput whose pieces were all written early writes nothing.
      auto L = Out.Late.find(I);
      bool Writes = St.K != Statement::WriteOutput || L == Out.Late.end() ||
                    !L->second.empty();
      if (St.O && St.O->hasResult()) {
        if (const int *K = B.DirectOut.lookup(&St.O->Result); K && Writes)
          Pt.Outs[size_t(*K)] = true;
        else if (IsLocal(&St.O->Result))
          Defined[&St.O->Result] = P;
      }
      if (St.K == Statement::Compute && St.O->Kind == OpKind::Return)
        for (size_t K = 0; K < St.O->Operands.size(); ++K) {
          const int *D = B.DirectOut.lookup(St.O->Operands[K]);
          if (!D || *D != int(K))
            Pt.Outs[K] = true;
        }
      Reads(I, [&](const Value *V) {
        if (auto It = ArgIndex.find(V); It != ArgIndex.end())
          Pt.Args[It->second] = true;
        if (const int *K = B.DirectOut.lookup(V))
          Pt.Outs[size_t(*K)] = true;
        const Op *D = V->Def;
        if (!D)
          return;
        if (D->Kind == OpKind::Const && D->getType().isPose() &&
            Consts.insert(D))
          Pt.Constants.push_back(D);
        if (B.isPrecomputedTrig(*D)) {
          if (B.Trig == TrigStrategy::Given)
            (D->Kind == OpKind::Sin ? Pt.GivenSin : Pt.GivenCos) = true;
          else
            Pt.Record = true;
        }
        const unsigned *DP = Defined.lookup(V);
        if (DP && *DP < P) {
          Pt.Record = true;
          if (!Out.DefPart.count(V)) {
            Out.DefPart[V] = *DP;
            Out.Parts[*DP].Record = true;
          }
        }
      });
    }
  }
  // The record's members in the order of the body.
  for (unsigned P = 0; P < Out.Parts.size(); ++P) {
    BodySplit::Part &Pt = Out.Parts[P];
    for (size_t I = Pt.Begin; I < Pt.End; ++I) {
      const Statement &St = B.Statements[I];
      if (St.K == Statement::TrigBatch)
        Pt.WritesRecord = true;
      if (St.O && St.O->hasResult() && Out.DefPart.count(&St.O->Result)) {
        Out.Crossing.push_back(&St.O->Result);
        Pt.WritesRecord = true;
      }
    }
  }
  return Out;
}
