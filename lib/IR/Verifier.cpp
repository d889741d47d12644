//===- Verifier.cpp - Structural and geometric checks of ILK -------------===//
#include "ilk/IR/Verifier.h"
#include "ilk/IR/FrameGraph.h"
#include "ilk/IR/Geometry.h"
#include "ilk/IR/IK.h"
#include "ilk/Support/Format.h"
#include "ilk/Support/PtrMap.h"

#include <Eigen/Core>
#include <cmath>

#include <unordered_map>
#include <unordered_set>

using namespace ilk;

namespace {

class Verifier {
public:
  Verifier(const Module &M, DiagEngine &Diags) : M(M), Diags(Diags) {}
  LogicalResult run();

private:
  bool verifyFacts();
  /// \p Interface: the type of an argument or output.
  bool validType(const Type &T, Location L, const char *What,
                 bool Interface = false);
  void verifyFunction(const Function &F);
  void verifyOp(const Op &O);

  std::string str(Symbol S) const { return "@" + M.str(S); }
  std::string type(const Type &T) const {
    return "'" + typeToString(T, M.getSymbols()) + "'";
  }
  int frame(Symbol S) const { return M.findFrame(S); }
  bool sameBody(Symbol A, Symbol B) const {
    int FA = frame(A), FB = frame(B);
    return FA >= 0 && FB >= 0 && G->sameBody(FA, FB);
  }
  /// Motion types (twist, accel, jac) describe bodies: targets and
  /// references match up to rigid attachment; point and coordinates exactly.
  bool motionEqual(const Type &X, const Type &Y) const {
    return X.Kind == Y.Kind && X.N == Y.N && sameBody(X.Target, Y.Target) &&
           sameBody(X.Ref, Y.Ref) && X.Point == Y.Point && X.Coord == Y.Coord;
  }
  bool compatible(const Type &X, const Type &Y) const {
    return X.isMotion() ? motionEqual(X, Y) : X == Y;
  }

  const Module &M;
  DiagEngine &Diags;
  std::unique_ptr<FrameGraph> G;
  const Function *CurF = nullptr;
  bool Failed = false;
  std::unordered_set<const Value *> BadValues;
};

/// Reports errors of one op, prefixed with its name.
class OpCheck {
public:
  OpCheck(const Op &O, DiagEngine &D, const Module &M, bool &Failed)
      : O(O), D(D), M(M), Failed(Failed) {}

  InFlightDiag err() {
    Failed = true;
    Ok = false;
    InFlightDiag E = D.error(O.Loc);
    E << "'" << O.getName() << "' op ";
    return E;
  }
  std::string type(const Type &T) const {
    return "'" + typeToString(T, M.getSymbols()) + "'";
  }
  const Type &opTy(unsigned I) const { return O.Operands[I]->Ty; }
  bool operandKind(unsigned I, TypeKind K) {
    if (opTy(I).Kind == K)
      return true;
    err() << "operand #" << I << " must be " << getTypeKindName(K)
          << ", but got " << type(opTy(I));
    return false;
  }
  bool resultKind(TypeKind K) {
    if (O.getType().Kind == K)
      return true;
    err() << "result must be " << getTypeKindName(K) << ", but got "
          << type(O.getType());
    return false;
  }
  bool numOperands(size_t N) {
    if (O.Operands.size() == N)
      return true;
    err() << "takes " << N << " operands, but has " << O.Operands.size();
    return false;
  }
  bool Ok = true;

private:
  const Op &O;
  DiagEngine &D;
  const Module &M;
  bool &Failed;
};

} // namespace

bool Verifier::verifyFacts() {
  bool Ok = true;
  auto Err = [&](Location L) {
    Ok = false;
    return Diags.error(L);
  };
  std::unordered_map<Symbol, size_t> Seen;
  std::vector<bool> Duplicate(M.Joints.size(), false);
  int Free = -1;
  for (size_t I = 0; I < M.Joints.size(); ++I) {
    const Joint &J = M.Joints[I];
    auto [It, New] = Seen.emplace(J.Name, I);
    if (!New) {
      Duplicate[I] = true;
      auto E = Err(J.Loc);
      E << "redefinition of joint " << str(J.Name);
      E.attachNote(M.Joints[It->second].Loc) << "previous definition is here";
    }
    if (J.isFree()) {
      if (Free >= 0) {
        auto E = Err(J.Loc);
        E << "joint " << str(J.Name) << " is a second free joint; a module "
          << "has at most one floating base";
        E.attachNote(M.Joints[size_t(Free)].Loc) << "the first free joint";
      }
      Free = int(I);
      continue;
    }
    double N = std::sqrt(J.Axis[0] * J.Axis[0] + J.Axis[1] * J.Axis[1] +
                         J.Axis[2] * J.Axis[2]);
    if (!(std::fabs(N - 1.0) <= 1e-9))
      Err(J.Loc) << "axis of joint " << str(J.Name)
                 << " must be a unit vector, but its norm is " << N;
    if (!std::isfinite(J.Scale) || J.Scale == 0.0 || !std::isfinite(J.Offset))
      Err(J.Loc) << "joint " << str(J.Name)
                 << " needs a finite non-zero scale and a finite offset";
    if (J.HasLimits && !(J.Lower <= J.Upper))
      Err(J.Loc) << "limits of joint " << str(J.Name)
                 << " must satisfy lower <= upper, but are [" << J.Lower << ", "
                 << J.Upper << "]";
    if (!(J.MaxVelocity >= 0 && J.MaxEffort >= 0 &&
          std::isfinite(J.MaxVelocity) && std::isfinite(J.MaxEffort)))
      Err(J.Loc) << "the velocity and effort limits of joint " << str(J.Name)
                 << " must be finite and not negative, but are "
                 << J.MaxVelocity << " and " << J.MaxEffort;
  }
  uint32_t Dofs = M.getNumDofs();
  std::vector<bool> Driven(Dofs, false);
  for (const Joint &J : M.Joints)
    if (!J.isFree())
      Driven[J.Coord] = true;
  for (uint32_t C = 0; C < Dofs; ++C)
    if (!Driven[C]) {
      Err(M.Loc) << "joint coordinate " << C
                 << " is driven by no joint (coordinates must be 0.."
                 << Dofs - 1 << " without gaps)";
      break;
    }

  Seen.clear();
  std::vector<int> Moves(M.Joints.size(), 0);
  for (size_t I = 0; I < M.Frames.size(); ++I) {
    const Frame &F = M.Frames[I];
    auto [It, New] = Seen.emplace(F.Name, I);
    if (!New) {
      auto E = Err(F.Loc);
      E << "redefinition of frame " << str(F.Name);
      E.attachNote(M.Frames[It->second].Loc) << "previous definition is here";
    }
    if (F.Parent >= int(I)) {
      Err(F.Loc) << "parent of frame " << str(F.Name)
                 << " must be declared before it";
      continue;
    }
    if (F.Joint >= int(M.Joints.size())) {
      Err(F.Loc) << "frame " << str(F.Name) << " names an unknown joint";
      continue;
    }
    if (F.Joint >= 0) {
      if (F.Parent < 0) {
        Err(F.Loc) << "frame " << str(F.Name)
                   << " is moved by a joint but has no parent frame";
        continue;
      }
      if (++Moves[F.Joint] == 2)
        Err(F.Loc) << "joint " << str(M.Joints[F.Joint].Name)
                   << " moves more than one frame";
      // The floating base moves the robot relative to a root (the world).
      if (M.Joints[F.Joint].isFree() && M.Frames[F.Parent].Parent >= 0)
        Err(F.Loc) << "free joint " << str(M.Joints[F.Joint].Name)
                   << " must move frame " << str(F.Name)
                   << " relative to a root frame (the world), not "
                   << str(M.Frames[F.Parent].Name);
    }
  }
  for (size_t J = 0; J < M.Joints.size(); ++J)
    if (Moves[J] == 0 && !Duplicate[J])
      Err(M.Joints[J].Loc) << "joint " << str(M.Joints[J].Name)
                           << " moves no frame (use 'frame @f : @parent via "
                           << str(M.Joints[J].Name) << "')";

  Seen.clear();
  for (size_t I = 0; I < M.Functions.size(); ++I) {
    const Function &F = *M.Functions[I];
    auto [It, New] = Seen.emplace(F.Name, I);
    if (!New) {
      auto E = Err(F.Loc);
      E << "redefinition of function " << str(F.Name);
      E.attachNote(M.Functions[It->second]->Loc)
          << "previous definition is here";
    }
  }
  return Ok;
}

bool Verifier::validType(const Type &T, Location L, const char *What,
                         bool Interface) {
  if ((T.isJState() || T.isJac()) && T.N == 0) {
    Failed = true;
    Diags.error(L) << What << " type " << type(T) << " must have a size";
    return false;
  }
  if (T.isSpatialDynamics() && Interface) {
    Failed = true;
    Diags.error(L) << What << " type " << type(T)
                   << " is not allowed: forces and inertias are values "
                      "inside a function (docs/LangRef.md)";
    return false;
  }
  if (!T.hasFrames())
    return true;
  Symbol Fs[4] = {T.Target, T.Ref, T.Point, T.Coord};
  for (unsigned I = 0; I < 4; ++I)
    if ((I < 2 || !T.isPose()) &&
        !(T.isSpatialDynamics() && (I == 1 || (I == 0 && T.isForce()))) &&
        frame(Fs[I]) < 0) {
      Failed = true;
      std::vector<std::string> Names;
      for (const Frame &F : M.Frames)
        Names.push_back(M.str(F.Name));
      auto E = Diags.error(L);
      E << What << " type " << type(T) << " names unknown frame " << str(Fs[I]);
      std::string Near = closestMatch(M.str(Fs[I]), Names);
      if (!Near.empty())
        E << "; did you mean @" << Near << "?";
      return false;
    }
  return true;
}

void Verifier::verifyFunction(const Function &F) {
  CurF = &F;
  PtrMap<Value, size_t> DefIndex;
  DefIndex.reserve(F.Args.size() + F.Body.size());
  for (const auto &A : F.Args) {
    if (!validType(A->Ty, F.Loc, "argument", /*Interface=*/true))
      BadValues.insert(A.get());
    DefIndex[A.get()] = 0;
  }
  std::unordered_set<Symbol> OutNames;
  std::vector<bool> OutOk; // reported once here, skipped at the return
  for (const FuncOutput &Out : F.Outputs) {
    OutOk.push_back(validType(Out.Ty, Out.Loc.isKnown() ? Out.Loc : F.Loc,
                              "output",
                              /*Interface=*/true));
    if (!OutNames.insert(Out.Name).second) {
      Failed = true;
      Diags.error(Out.Loc.isKnown() ? Out.Loc : F.Loc)
          << "duplicate output name '" << M.str(Out.Name) << "'";
    }
  }
  if (!F.getReturn()) {
    Failed = true;
    Diags.error(F.Body.empty() ? F.Loc : F.Body.back()->Loc)
        << "function " << str(F.Name) << " must end with 'return'";
  }
  for (size_t I = 0; I < F.Body.size(); ++I) {
    const Op &O = *F.Body[I];
    bool Bad = false;
    for (size_t K = 0; K < O.Operands.size(); ++K) {
      const Value *V = O.Operands[K];
      if (!V || !DefIndex.count(V)) {
        Failed = Bad = true;
        Diags.error(O.Loc) << "'" << O.getName() << "' op operand #" << K
                           << " is not defined before its use in function "
                           << str(F.Name);
        continue;
      }
      if (BadValues.count(V))
        Bad = true;
    }
    if (O.Kind == OpKind::Return && I + 1 != F.Body.size()) {
      Failed = true;
      Diags.error(O.Loc) << "'return' must be the last operation of function "
                         << str(F.Name);
    }
    if (O.hasResult()) {
      if (!validType(O.getType(), O.Loc, "result"))
        Bad = true;
      DefIndex[&O.Result] = I + 1;
    }
    if (Bad) {
      if (O.hasResult())
        BadValues.insert(&O.Result);
      continue;
    }
    if (O.Kind == OpKind::Return) {
      if (O.Operands.size() != F.Outputs.size()) {
        Failed = true;
        Diags.error(O.Loc) << "'return' op returns " << O.Operands.size()
                           << " values, but function " << str(F.Name)
                           << " declares " << F.Outputs.size() << " outputs";
        continue;
      }
      for (size_t K = 0; K < F.Outputs.size(); ++K) {
        const Type &Want = F.Outputs[K].Ty;
        const Type &Got = O.Operands[K]->Ty;
        if (!OutOk[K] || compatible(Want, Got))
          continue;
        Failed = true;
        Diags.error(O.Loc) << "'return' op output #" << K << " '"
                           << M.str(F.Outputs[K].Name) << "' must be "
                           << type(Want) << ", but got " << type(Got);
      }
      continue;
    }
    verifyOp(O);
  }
}

void Verifier::verifyOp(const Op &O) {
  OpCheck C(O, Diags, M, Failed);
  const Type &T = O.getType();
  auto Ty = [&](unsigned I) -> const Type & { return O.Operands[I]->Ty; };
  // Structural arity for ops built in memory (the parser enforces it).
  const OpInfo &Info = getOpInfo(O.Kind);
  size_t WantOps = 0, WantInts = 0;
  bool Variadic = false, WantSym = false, WantNums = false;
  for (const char *P = Info.Signature; *P; ++P) {
    WantOps += *P == 'v';
    WantInts += *P == 'i';
    Variadic |= *P == 'V';
    WantSym |= *P == 's';
    WantNums |= *P == 'n';
  }
  if (!Variadic && !C.numOperands(WantOps))
    return;
  if (O.Ints.size() != WantInts || (WantSym && !O.Sym) ||
      (WantNums && O.Nums.empty())) {
    C.err() << "is missing attributes";
    return;
  }
  // The kinds Ops.def gives the operands and the result; 'q' is the
  // module's joint state (\p Operand is -1 for the result).
  auto IsModuleJState = [&](const Type &X, int Operand) {
    if (X.N == M.getNumDofs())
      return true;
    InFlightDiag E = C.err();
    if (Operand < 0)
      E << "result";
    else
      E << "operand #" << Operand;
    E << " must be jstate<" << M.getNumDofs()
      << "> (the module's joint coordinates), but got " << C.type(X);
    return false;
  };
  for (unsigned I = 0; I < O.Operands.size(); ++I) {
    char L = Info.Operands[Variadic ? 0 : I];
    std::optional<TypeKind> K = getKindOfLetter(L);
    if (K &&
        (!C.operandKind(I, *K) || (L == 'q' && !IsModuleJState(Ty(I), int(I)))))
      return;
  }
  if (std::optional<TypeKind> K = getKindOfLetter(Info.Result))
    if (!C.resultKind(*K) || (Info.Result == 'q' && !IsModuleJState(T, -1)))
      return;

  auto JointOf = [&](int &J, int &Jf, int &Succ) {
    J = M.findJoint(O.Sym);
    if (J < 0) {
      C.err() << "names unknown joint " << str(O.Sym);
      return false;
    }
    if (M.Joints[J].isFree()) {
      C.err() << "free joint " << str(O.Sym) << " has no joint coordinate: "
              << "the floating base's pose, twist and acceleration are "
                 "function arguments";
      return false;
    }
    Jf = G->getJointFrame(J);
    Succ = G->getSuccessorFrame(J);
    return Jf >= 0 && Succ >= 0;
  };
  auto FrameIs = [&](Symbol S, int F) { return frame(S) == F; };
  auto ExpectResult = [&](const Type &Want, bool Motion) {
    if (Motion ? motionEqual(T, Want) : T == Want)
      return true;
    C.err() << "result must be " << C.type(Want) << ", but got " << C.type(T);
    return false;
  };

  // The op's own rules, after the kinds.
  switch (O.Kind) {
  case OpKind::Const: {
    if (O.Nums.size() != T.numLiteralValues()) {
      C.err() << "a constant of type " << C.type(T) << " needs "
              << T.numLiteralValues() << " values, but has " << O.Nums.size();
      return;
    }
    for (double V : O.Nums)
      if (!std::isfinite(V)) {
        C.err() << "constant values must be finite";
        return;
      }
    if (T.Kind == TypeKind::Rot3 || T.isPose()) {
      Eigen::Matrix3d R;
      unsigned Stride = T.isPose() ? 4 : 3;
      for (unsigned I = 0; I < 3; ++I)
        for (unsigned J = 0; J < 3; ++J)
          R(I, J) = O.Nums[I * Stride + J];
      if (!isRotationMatrix(R)) {
        C.err() << "rotation is not orthonormal with determinant +1";
        return;
      }
    }
    if (T.isInertia() && O.Nums[0] < 0) {
      C.err() << "an inertia's mass must not be negative";
      return;
    }
    if (T.isPose()) {
      int A = frame(T.Target), B = frame(T.Ref);
      if (!G->connected(A, B)) {
        C.err() << "frames " << str(T.Target) << " and " << str(T.Ref)
                << " are not connected";
      } else if (!G->sameBody(A, B)) {
        auto Steps = G->getJointSteps(A, B);
        C.err() << "a constant pose needs rigidly attached frames, but joint "
                << str(M.Joints[Steps.front().Joint].Name) << " moves "
                << str(T.Target) << " relative to " << str(T.Ref);
      }
    }
    return;
  }
  case OpKind::Add:
  case OpKind::Sub:
  case OpKind::Mul:
  case OpKind::Div:
  case OpKind::Atan2:
  case OpKind::Acos:
  case OpKind::Floor:
  case OpKind::Lt:
  case OpKind::Select:
  case OpKind::Neg:
  case OpKind::Sin:
  case OpKind::Cos:
  case OpKind::Sqrt:
  case OpKind::Vec3Make:
  case OpKind::PoseMake:
  case OpKind::PoseRot:
  case OpKind::PosePos:
  case OpKind::TwistMake:
  case OpKind::AccelMake:
  case OpKind::TwistAng:
  case OpKind::TwistLin:
  case OpKind::AccelAng:
  case OpKind::AccelLin:
  case OpKind::ForceAng:
  case OpKind::ForceLin:
  case OpKind::Return:
    return; // the kinds are the whole rule
  case OpKind::JStateGet:
    if (O.Ints[0] < 0 || O.Ints[0] >= int64_t(Ty(0).N))
      C.err() << "index " << O.Ints[0] << " is out of range for "
              << C.type(Ty(0));
    return;
  case OpKind::JStateMake:
    if (O.Operands.empty()) {
      C.err() << "needs at least one operand";
      return;
    }
    ExpectResult(Type::jstate(O.Operands.size()), false);
    return;
  case OpKind::Vec3Get:
    if (O.Ints[0] < 0 || O.Ints[0] > 2)
      C.err() << "index " << O.Ints[0] << " is out of range 0..2";
    return;
  case OpKind::Rot3Make:
    if (O.Operands.size() != 9)
      C.err() << "takes 9 operands (row-major), but has " << O.Operands.size();
    return;
  case OpKind::Rot3Get:
    if (O.Ints[0] < 0 || O.Ints[0] > 2 || O.Ints[1] < 0 || O.Ints[1] > 2)
      C.err() << "index (" << O.Ints[0] << ", " << O.Ints[1]
              << ") is out of range 0..2";
    return;
  case OpKind::JacMake: {
    if (O.Operands.size() != T.N) {
      C.err() << "result " << C.type(T) << " has " << T.N << " columns, but "
              << O.Operands.size() << " were given";
      return;
    }
    Type Col = Type::twist(T.Target, T.Ref, T.Point, T.Coord);
    for (unsigned I = 0; I < O.Operands.size(); ++I)
      if (!motionEqual(Ty(I), Col)) {
        C.err() << "column #" << I << " must be " << C.type(Col) << ", but got "
                << C.type(Ty(I));
        return;
      }
    std::vector<uint32_t> Coords =
        G->getPathCoords(M, frame(T.Target), frame(T.Ref));
    // A floating base on the path contributes its six columns first.
    unsigned Base = G->crossesFreeJoint(frame(T.Target), frame(T.Ref)) ? 6 : 0;
    if (Base + Coords.size() != T.N) {
      C.err() << "the motion of " << str(T.Target) << " wrt " << str(T.Ref)
              << " depends on " << Coords.size() << " joint coordinates"
              << (Base ? " and the floating base's 6" : "") << ", so its "
              << "Jacobian has " << Base + Coords.size() << " columns, not "
              << T.N;
      return;
    }
    for (unsigned I = 0; I < O.Operands.size(); ++I) {
      const Op *D = O.Operands[I]->Def;
      if (!D || D->Kind != OpKind::JacCol)
        continue;
      if (I < Base) {
        C.err() << "column #" << I << " is one of the floating base's six, "
                << "but it is the column of joint " << str(D->Sym);
        return;
      }
      int J = M.findJoint(D->Sym);
      if (J >= 0 && M.Joints[J].Coord != Coords[I - Base]) {
        C.err() << "column #" << I << " is for joint coordinate "
                << Coords[I - Base] << ", but joint " << str(D->Sym)
                << " drives coordinate " << M.Joints[J].Coord;
        return;
      }
    }
    return;
  }
  case OpKind::JacGet:
    if (O.Ints[0] < 0 || O.Ints[0] >= int64_t(Ty(0).N)) {
      C.err() << "column " << O.Ints[0] << " is out of range for "
              << C.type(Ty(0));
      return;
    }
    ExpectResult(Type::twist(Ty(0).Target, Ty(0).Ref, Ty(0).Point, Ty(0).Coord),
                 true);
    return;

  case OpKind::PoseJoint: {
    int J, Jf, Succ;
    if (!JointOf(J, Jf, Succ))
      return;
    bool Fwd = FrameIs(T.Target, Succ) && FrameIs(T.Ref, Jf);
    bool Bwd = FrameIs(T.Target, Jf) && FrameIs(T.Ref, Succ);
    if (!Fwd && !Bwd)
      C.err() << "result must be pose<" << str(M.Frames[Succ].Name) << " wrt "
              << str(M.Frames[Jf].Name) << "> or its inverse (the frames of "
              << "joint " << str(O.Sym) << "), but got " << C.type(T);
    return;
  }
  case OpKind::PoseCompose:
    if (Ty(0).Ref != Ty(1).Target) {
      C.err() << "cannot compose " << C.type(Ty(0)) << " with " << C.type(Ty(1))
              << ": reference frame " << str(Ty(0).Ref)
              << " of the first is not the target frame " << str(Ty(1).Target)
              << " of the second";
      return;
    }
    ExpectResult(Type::pose(Ty(0).Target, Ty(1).Ref), false);
    return;
  case OpKind::PoseInverse:
    ExpectResult(Type::pose(Ty(0).Ref, Ty(0).Target), false);
    return;
  case OpKind::JacCol: {
    int J, Jf, Succ;
    if (!JointOf(J, Jf, Succ))
      return;
    if (O.Ints[0] != 1 && O.Ints[0] != -1) {
      C.err() << "polarity must be 1 or -1, not " << O.Ints[0];
      return;
    }
    if (!FrameIs(Ty(0).Target, Jf) && !FrameIs(Ty(0).Target, Succ)) {
      C.err() << "operand #0 must be the pose of the frame of joint "
              << str(O.Sym) << " (" << str(M.Frames[Jf].Name) << " or "
              << str(M.Frames[Succ].Name) << "), but got " << C.type(Ty(0));
      return;
    }
    if (Ty(0).Ref != T.Coord || Ty(1).Ref != T.Coord ||
        Ty(1).Target != T.Point) {
      C.err() << "operands must be pose<.. wrt " << str(T.Coord)
              << "> of the joint frame and pose<" << str(T.Point) << " wrt "
              << str(T.Coord) << "> for result " << C.type(T);
      return;
    }
    int Pol = G->getPolarity(J, frame(T.Target), frame(T.Ref));
    if (Pol == 0) {
      C.err() << "joint " << str(O.Sym) << " does not lie between "
              << str(T.Target) << " and " << str(T.Ref);
      return;
    }
    if (Pol != O.Ints[0])
      C.err() << "polarity of joint " << str(O.Sym) << " in the motion of "
              << str(T.Target) << " wrt " << str(T.Ref) << " is " << Pol
              << ", not " << O.Ints[0];
    return;
  }
  case OpKind::TwistJoint:
  case OpKind::AccelJoint: {
    int J, Jf, Succ;
    if (!JointOf(J, Jf, Succ))
      return;
    int A = frame(T.Target), B = frame(T.Ref);
    bool Fwd = G->sameBody(A, Succ) && G->sameBody(B, Jf);
    bool Bwd = G->sameBody(A, Jf) && G->sameBody(B, Succ);
    bool OnAxis = (FrameIs(T.Point, Jf) || FrameIs(T.Point, Succ)) &&
                  (FrameIs(T.Coord, Jf) || FrameIs(T.Coord, Succ));
    if ((!Fwd && !Bwd) || !OnAxis)
      C.err() << "result must relate the bodies joined by joint " << str(O.Sym)
              << " (" << str(M.Frames[Succ].Name) << " wrt "
              << str(M.Frames[Jf].Name) << " or the reverse), at and in one "
              << "of those two frames, but got " << C.type(T);
    return;
  }
  case OpKind::TwistTransport:
  case OpKind::AccelTransport: {
    bool Tw = O.Kind == OpKind::TwistTransport;
    const Type &P = Ty(0), &V = Ty(1);
    if (V.Point != P.Target || V.Coord != P.Target) {
      C.err() << "transport by " << C.type(P) << " needs a motion at and in "
              << str(P.Target) << ", but got " << C.type(V);
      return;
    }
    if (!Tw &&
        !motionEqual(Ty(2), Type::twist(V.Target, V.Ref, V.Point, V.Coord))) {
      C.err() << "operand #2 must be the twist matching " << C.type(V)
              << ", but got " << C.type(Ty(2));
      return;
    }
    ExpectResult(Type::motion(V.Kind, V.Target, V.Ref, P.Ref, P.Ref), true);
    return;
  }
  case OpKind::TwistRotate:
  case OpKind::AccelRotate: {
    const Type &P = Ty(0), &V = Ty(1);
    if (V.Coord != P.Target) {
      C.err() << "rotation by " << C.type(P) << " needs a motion in "
              << str(P.Target) << " coordinates, but got " << C.type(V);
      return;
    }
    ExpectResult(Type::motion(V.Kind, V.Target, V.Ref, V.Point, P.Ref), true);
    return;
  }
  case OpKind::TwistAdd:
  case OpKind::AccelAdd: {
    bool Tw = O.Kind == OpKind::TwistAdd;
    TypeKind K = Tw ? TypeKind::Twist : TypeKind::Accel;
    const Type &X = Ty(0), &Y = Ty(1);
    if (!sameBody(X.Ref, Y.Target) || X.Point != Y.Point ||
        X.Coord != Y.Coord) {
      C.err() << "cannot add " << C.type(X) << " and " << C.type(Y)
              << ": the reference body of the first must be the target body "
              << "of the second, at the same point and in the same "
              << "coordinates";
      return;
    }
    if (!Tw) {
      for (unsigned I = 0; I < 2; ++I) {
        const Type &A = Ty(I);
        if (!motionEqual(Ty(I + 2),
                         Type::twist(A.Target, A.Ref, A.Point, A.Coord))) {
          C.err() << "operand #" << I + 2 << " must be the twist matching "
                  << C.type(A) << ", but got " << C.type(Ty(I + 2));
          return;
        }
      }
    }
    ExpectResult(Type::motion(K, X.Target, Y.Ref, X.Point, X.Coord), true);
    return;
  }
  case OpKind::TwistSum:
    if (!motionEqual(Ty(0), Ty(1))) {
      C.err() << "cannot sum contributions to different motions "
              << C.type(Ty(0)) << " and " << C.type(Ty(1));
      return;
    }
    ExpectResult(Ty(0), true);
    return;
  case OpKind::TwistNeg:
    ExpectResult(Type::twist(Ty(0).Ref, Ty(0).Target, Ty(0).Point, Ty(0).Coord),
                 true);
    return;
  case OpKind::InertiaApply: {
    const Type &I = Ty(0), &V = Ty(1);
    if (!sameBody(V.Target, I.Target) || V.Point != I.Point ||
        V.Coord != I.Coord) {
      C.err() << "inertia " << C.type(I) << " applies to a motion of its "
              << "body at the same point in the same coordinates, not "
              << C.type(V);
      return;
    }
    ExpectResult(Type::force(I.Point, I.Coord), false);
    return;
  }
  case OpKind::ForceInertial: {
    const Type &I = Ty(0), &A = Ty(1);
    if (!sameBody(A.Target, I.Target) || A.Point != I.Point ||
        A.Coord != I.Coord) {
      C.err() << "inertia " << C.type(I) << " needs the acceleration of its "
              << "body at the same point in the same coordinates, not "
              << C.type(A);
      return;
    }
    if (!motionEqual(Ty(2), Type::twist(A.Target, A.Ref, A.Point, A.Coord))) {
      C.err() << "operand #2 must be the twist matching " << C.type(A)
              << ", but got " << C.type(Ty(2));
      return;
    }
    ExpectResult(Type::force(I.Point, I.Coord), false);
    return;
  }
  case OpKind::InertiaTransport:
  case OpKind::ForceTransport: {
    const Type &P = Ty(0), &X = Ty(1);
    if (X.Point != P.Target || X.Coord != P.Target) {
      C.err() << "transport by " << C.type(P) << " needs a value at and in "
              << str(P.Target) << ", but got " << C.type(X);
      return;
    }
    ExpectResult(X.isForce() ? Type::force(P.Ref, P.Ref)
                             : Type::inertia(X.Target, P.Ref, P.Ref),
                 false);
    return;
  }
  case OpKind::InertiaAdd:
  case OpKind::ForceAdd: {
    const Type &X = Ty(0), &Y = Ty(1);
    if (X.Point != Y.Point || X.Coord != Y.Coord) {
      C.err() << "cannot add " << C.type(X) << " and " << C.type(Y)
              << ": they must be about the same point in the same "
              << "coordinates";
      return;
    }
    ExpectResult(X, false);
    return;
  }
  case OpKind::ForceJoint: {
    int J, Jf, Succ;
    if (!JointOf(J, Jf, Succ))
      return;
    const Type &X = Ty(0);
    if (!(FrameIs(X.Point, Jf) || FrameIs(X.Point, Succ)) ||
        !(FrameIs(X.Coord, Jf) || FrameIs(X.Coord, Succ)))
      C.err() << "the force on joint " << str(O.Sym) << " must be at and in "
              << str(M.Frames[Succ].Name) << " or " << str(M.Frames[Jf].Name)
              << ", but got " << C.type(X);
    return;
  }
  ILK_IK_OP_CASES : {
    IKInfo IK;
    if (failed(getIKInfo(M, *G, O, CurF, IK, Diags))) {
      Failed = true;
      return;
    }
    const Type &P = IK.FK->Outputs[IK.PoseOut].Ty;
    IKSpace Space = getIKSpace(O.Kind);
    Type Want = Type::vec3();
    if (Space == IKSpace::Pose)
      Want = isPositionIK(O.Kind)
                 ? Type::pose(P.Target, P.Ref)
                 : Type::twist(P.Target, P.Ref, P.Target, P.Ref);
    else if (Space == IKSpace::Angular && isPositionIK(O.Kind))
      Want = Type::rot3();
    if (!compatible(Ty(1), Want))
      C.err() << "operand #1 must be " << C.type(Want) << " (the target of "
              << str(O.Sym) << "), but got " << C.type(Ty(1));
    return;
  }
  }
}

LogicalResult Verifier::run() {
  if (!M.Name) {
    Diags.error(M.Loc) << "module has no name";
    return failure();
  }
  if (!verifyFacts())
    return failure();
  G = std::make_unique<FrameGraph>(M);
  for (const auto &F : M.Functions)
    verifyFunction(*F);
  return Failed ? failure() : success();
}

LogicalResult ilk::verifyModule(const Module &M, DiagEngine &Diags) {
  return Verifier(M, Diags).run();
}
