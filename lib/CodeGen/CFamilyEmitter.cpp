//===- CFamilyEmitter.cpp - One printer for C and C++ bodies --------------===//
//
// The body walk of both C-family back ends. The dispatch is one switch over
// the op table without a default, so a new op that is not handled here is a
// compiler warning (an error with ILK_WERROR) in every C-family target at
// once; the target's part of an op is a pure virtual of CFamilyEmitter.h.
//
//===----------------------------------------------------------------------===//
#include "ilk/CodeGen/CFamilyEmitter.h"
#include "ilk/IR/Geometry.h"
#include "ilk/IR/IK.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/Format.h"

#include <cmath>
#include <ostream>

using namespace ilk;

LogicalResult TargetModel::checkSizes(
    const Function &F, size_t Limit, const char *What,
    size_t (*IKSize)(size_t K, unsigned Dofs),
    std::string (*IKWhat)(size_t K, size_t Size, unsigned Dofs)) const {
  bool Ok = true;
  auto Check = [&](const Type &T, Location L, const std::string &Which) {
    size_t N = size_t(T.rows()) * T.cols();
    if (N <= Limit || !Ok)
      return;
    Ok = false;
    Diags.error(L) << Which << " of type " << typeToString(T, M.getSymbols())
                   << " holds " << unsigned(N) << " doubles, more than the "
                   << unsigned(Limit) << What;
  };
  for (const auto &A : F.Args)
    Check(A->Ty, F.Loc, "argument %" + M.str(A->Name));
  for (const FuncOutput &O : F.Outputs)
    Check(O.Ty, F.Loc, "output '" + M.str(O.Name) + "'");
  for (const auto &O : F.Body) {
    if (O->hasResult())
      Check(O->getType(), O->Loc, "the result");
    if (!Ok || !isIKOp(O->Kind) || !isPositionIK(O->Kind))
      continue;
    size_t K = Plan.ikInfo(*O).Coords.size();
    if (size_t Size = IKSize(K, Dofs); Size > Limit) {
      Ok = false;
      Diags.error(O->Loc) << IKWhat(K, Size, Dofs);
    }
  }
  return Ok ? success() : failure();
}

void TargetSolver::nameParameters(const Module &M, NameScope Params) {
  for (const auto &A : F->Args)
    ArgNames.push_back(Params.unique(M.str(A->Name)));
  for (const FuncOutput &O : F->Outputs)
    OutNames.push_back(Params.unique(M.str(O.Name)));
}

void TargetSolver::nameColumnArrays(const Module &M, NameScope &Globals) {
  for (const FuncOutput &O : F->Outputs)
    ColumnArrays.push_back(O.Ty.isJac() && O.Ty.N > 0
                               ? Globals.unique(Name + "_" +
                                                cppIdentifier(M.str(O.Name)) +
                                                "_columns")
                               : "");
}

CFamilyEmitter::CFamilyEmitter(const TargetModel &T, const TargetSolver &S,
                               std::ostream &OS, BodyPlan B, const CSyntax &Syn,
                               NameScope Scope,
                               const std::vector<std::string> &PartNames,
                               const std::string &RecordType)
    : T(T), M(T.M), S(S), F(*S.F), OS(OS), B(std::move(B)), Syn(Syn),
      Split(splitBody(this->B, T.Opts.MaxFunctionElements)),
      Scope(std::move(Scope)), PartNames(PartNames), RecordType(RecordType) {}

void CFamilyEmitter::run() {
  // Names: outputs computed in place take the output's name, f64 constants
  // are literals, constant poses the target's constants, precomputed sines
  // and cosines entries of sin_q/cos_q or of the batch's arrays.
  Names.reserve(F.Args.size() + F.Body.size());
  for (size_t I = 0; I < F.Args.size(); ++I) {
    CName N;
    N.K = F.Args[I]->Ty.isF64() ? CName::Scalar
          : Syn.ByPointer       ? CName::Pointer
                                : CName::Object;
    N.S = S.ArgNames[I];
    Names[F.Args[I].get()] = N;
    Scope.reserve(S.ArgNames[I]);
  }
  for (const std::string &N : S.OutNames)
    Scope.reserve(N);
  for (const auto &O : F.Body) {
    if (!B.Live.count(O.get()) || !O->hasResult())
      continue;
    const Value *V = &O->Result;
    const int *D = B.DirectOut.lookup(V);
    CName N;
    if (B.Trig == TrigStrategy::Given && B.isPrecomputedTrig(*O)) {
      const Type &QT = F.Args[0]->Ty;
      N.S = element({CName::Object, O->Kind == OpKind::Sin ? "sin_q" : "cos_q"},
                    QT, O->Operands[0]->Def->getIndex(), 0);
    } else if (D) {
      N.K = V->Ty.isF64()   ? (Syn.ByPointer ? CName::ScalarOut : CName::Scalar)
            : Syn.ByPointer ? CName::Pointer
                            : CName::Object;
      N.S = S.OutNames[*D];
    } else if (O->Kind == OpKind::Const && O->getType().isF64()) {
      N.S = num(O->Nums[0]);
    } else if (O->Kind == OpKind::Const && O->getType().isPose()) {
      N = constantName(T.Plan.constantOf(*O));
    } else {
      N.K = V->Ty.isF64() ? CName::Scalar : CName::Object;
      N.S = Scope.unique(V->Name ? M.str(V->Name) : "v");
    }
    Names[V] = N;
  }
  if (!B.TrigArgs.empty()) {
    TrigX = Scope.unique("trig_x");
    TrigS = Scope.unique("trig_s");
    TrigC = Scope.unique("trig_c");
    if (Split.RecordTrig) {
      Record = Scope.unique("live");
      TrigS = Record + Syn.Arrow + TrigS;
      TrigC = Record + Syn.Arrow + TrigC;
    }
    for (const auto &O : F.Body)
      if (const unsigned *Slot = B.TrigSlot.lookup(O.get()))
        Names[&O->Result].S = (O->Kind == OpKind::Sin ? TrigS : TrigC) + "[" +
                              std::to_string(*Slot) + "]";
  }
  if (Split.isSplit()) {
    if (Record.empty())
      Record = Scope.unique("live");
    return emitParts();
  }
  OS << signature() << " {\n";
  prologue(/*Parts=*/false);
  emitStatements(0, B.Statements.size());
  epilogue();
  OS << "}\n";
}

void CFamilyEmitter::emitStatements(size_t Begin, size_t End) {
  for (size_t I = Begin; I < End; ++I) {
    const Statement &St = B.Statements[I];
    switch (St.K) {
    case Statement::Compute:
      emitOp(*St.O);
      break;
    case Statement::TrigBatch:
      emitTrigBatch();
      break;
    case Statement::WriteOutput: {
      const CName &Out = name(&St.O->Result);
      if (St.O->getType().isF64()) {
        OS << "  " << (Out.K == CName::ScalarOut ? "*" : "") << Out.S << " = "
           << scalar(&St.O->Result) << ";\n";
        break;
      }
      auto Late = Split.Late.find(I);
      for (const OutputPiece &P :
           Late != Split.Late.end() ? Late->second : outputPieces(B, *St.O))
        writePiece(Out, St.O->getType(), P);
      break;
    }
    }
    if (St.O && St.O->hasResult() && Split.stored(&St.O->Result)) {
      const std::string &N = name(&St.O->Result).S;
      OS << "  " << Record << Syn.Arrow << N << " = " << N << ";\n";
    }
    if (auto Early = Split.Early.find(I); Early != Split.Early.end())
      for (const auto &[Top, P] : Early->second)
        writePiece(name(&Top->Result), Top->getType(), P);
  }
}

std::vector<std::string> CFamilyEmitter::partParams(const BodySplit::Part &Pt,
                                                    bool Decl) {
  std::vector<std::string> L;
  if (!Pt.Constants.empty())
    if (std::string C = constantsParam(Decl); !C.empty())
      L.push_back(C);
  for (size_t A = 0; A < F.Args.size(); ++A) {
    const std::string Q = Decl ? "const " + typeName(F.Args[A]->Ty) + " &" : "";
    if (Pt.Args[A])
      L.push_back(Decl ? argDecl(A) : S.ArgNames[A]);
    if (A == 0 && Pt.GivenSin)
      L.push_back(Q + "sin_q");
    if (A == 0 && Pt.GivenCos)
      L.push_back(Q + "cos_q");
  }
  for (size_t K = 0; K < F.Outputs.size(); ++K)
    if (Pt.Outs[K])
      L.push_back(Decl ? outDecl(K) : S.OutNames[K]);
  if (Pt.Record && Decl)
    L.push_back((Pt.WritesRecord ? "" : "const ") + RecordType +
                (Syn.ByPointer ? " *" : " &") + Record);
  else if (Pt.Record)
    L.push_back((Syn.ByPointer ? "&" : "") + Record);
  if (Decl && L.empty() && Syn.VoidParams)
    L.push_back("void");
  return L;
}

void CFamilyEmitter::emitParts() {
  // The record: every crossing value under its local name, and the batch's
  // sines and cosines.
  const bool HasRecord = !Split.Crossing.empty() || Split.RecordTrig;
  if (HasRecord) {
    OS << Syn.CommentOpen << "The values the parts of " << S.Name
       << " pass on (docs/CodeGen.md, \"Large bodies\")." << Syn.CommentClose
       << "\n"
       << (Syn.TypedefRecord ? "typedef struct {\n"
                             : "struct " + RecordType + " {\n");
    for (const Value *V : Split.Crossing)
      OS << "  " << typeName(V->Ty) << " " << name(V).S << ";\n";
    if (Split.RecordTrig) {
      const size_t Skip = Record.size() + std::string(Syn.Arrow).size();
      const std::string N = std::to_string(B.TrigArgs.size());
      OS << "  double " << TrigS.substr(Skip) << "[" << N
         << (Syn.OneDeclaratorPerLine ? "];\n  double " : "], ")
         << TrigC.substr(Skip) << "[" << N << "];\n";
    }
    OS << (Syn.TypedefRecord ? "} " + RecordType + ";\n\n" : "};\n\n");
  }
  PtrMap<Value, CName> Local = Names;
  for (unsigned P = 0; P < Split.Parts.size(); ++P) {
    const BodySplit::Part &Pt = Split.Parts[P];
    // Crossing values of earlier parts are read in the record.
    for (const Value *V : Split.Crossing) {
      Names[V] = Local[V];
      if (Split.readsRecord(V, P))
        Names[V].S = Record + Syn.Arrow + Local[V].S;
    }
    std::vector<std::string> Params = partParams(Pt, /*Decl=*/true);
    OS << "static void " << PartNames[P] << "(";
    for (size_t I = 0; I < Params.size(); ++I)
      OS << (I ? ", " : "") << Params[I];
    OS << ") {\n";
    partPrologue(Pt);
    emitStatements(Pt.Begin, Pt.End);
    OS << "}\n\n";
  }
  OS << signature() << " {\n";
  if (HasRecord)
    OS << "  " << RecordType << " " << Record << ";\n";
  prologue(/*Parts=*/true);
  for (unsigned P = 0; P < Split.Parts.size(); ++P) {
    std::vector<std::string> Args = partParams(Split.Parts[P], /*Decl=*/false);
    OS << "  " << PartNames[P] << "(";
    for (size_t I = 0; I < Args.size(); ++I)
      OS << (I ? ", " : "") << Args[I];
    OS << ");\n";
  }
  OS << "}\n";
}

void CFamilyEmitter::emitTrigBatch() {
  const std::string N = std::to_string(B.TrigArgs.size());
  OS << "  const double " << TrigX << "[" << N << "] = {";
  for (size_t I = 0; I < B.TrigArgs.size(); ++I)
    OS << (I ? ", " : "") << scalar(B.TrigArgs[I]);
  OS << "};\n";
  if (!Split.RecordTrig) // else the record has them
    OS << "  double " << TrigS << "[" << N
       << (Syn.OneDeclaratorPerLine ? "];\n  double " : "], ") << TrigC << "["
       << N << "];\n";
  // The angles the joint limits bound come first (BodyPlan::TrigSmall), for
  // the small form; a count, and the rest from their first element, where
  // the batch has both.
  const unsigned Small = B.TrigSmall;
  if (Small > 0)
    OS << "  " << Syn.Runtime << "sincos_small_batch(" << TrigX << ", " << TrigS
       << ", " << TrigC << ", " << Small << ");\n";
  if (Small == 0) {
    OS << "  " << Syn.Runtime << "sincos_batch(" << TrigX << ", " << TrigS
       << ", " << TrigC << (Syn.SinCosCount ? ", " + N : "") << ");\n";
  } else if (Small < B.TrigArgs.size()) {
    auto From = [&](const std::string &A) {
      return "&" + A + "[" + std::to_string(Small) + "]";
    };
    OS << "  " << Syn.Runtime << "sincos_batch(" << From(TrigX) << ", "
       << From(TrigS) << ", " << From(TrigC) << ", "
       << B.TrigArgs.size() - Small << ");\n";
  }
}

void CFamilyEmitter::decl(const Op &O) {
  if (!isDirect(O))
    OS << "  " << typeName(O.getType()) << " " << name(&O.Result).S << ";\n";
}

void CFamilyEmitter::assign(const Op &O, const std::string &Expr) {
  const CName &R = name(&O.Result);
  if (isDirect(O))
    OS << "  " << (R.K == CName::ScalarOut ? "*" : "") << R.S << " = " << Expr
       << ";\n";
  else
    OS << "  const " << typeName(O.getType()) << " " << R.S << " = " << Expr
       << ";\n";
}

void CFamilyEmitter::call(const Op &O, const std::string &Fn,
                          const std::string &Args) {
  decl(O);
  OS << "  " << Syn.Runtime << Fn << "(" << Args << ", " << ref(&O.Result)
     << ");\n";
}

std::string CFamilyEmitter::jointRate(const Joint &J, const Value *Q) {
  std::string X = elem(Q, J.Coord);
  return J.Scale != 1.0 ? paren(num(J.Scale) + " * " + X) : X;
}

std::string CFamilyEmitter::jointValue(const Joint &J, const Value *Q) {
  std::string X = jointRate(J, Q);
  return J.Offset != 0.0 ? paren(X + " + " + num(J.Offset)) : X;
}

std::string CFamilyEmitter::axis(const Joint &J) const {
  return num(J.Axis[0]) + ", " + num(J.Axis[1]) + ", " + num(J.Axis[2]);
}

void CFamilyEmitter::emitOp(const Op &O) {
  auto A = [&](unsigned I) { return scalar(O.Operands[I]); };
  auto Ref = [&](unsigned I) { return ref(O.Operands[I]); };
  auto Refs = [&]() {
    std::string L;
    for (unsigned I = 0; I < O.Operands.size(); ++I)
      L += (I ? ", " : "") + Ref(I);
    return L;
  };
  auto Binary = [&](const char *Opr) {
    assign(O, A(0) + " " + Opr + " " + A(1));
  };
  auto Math = [&](const char *Fn) {
    std::string L;
    for (unsigned I = 0; I < O.Operands.size(); ++I)
      L += (I ? ", " : "") + A(I);
    assign(O, Syn.Math + std::string(Fn) + "(" + L + ")");
  };
  auto Scalars = [&]() {
    std::vector<std::string> L;
    for (unsigned I = 0; I < O.Operands.size(); ++I)
      L.push_back(A(I));
    return L;
  };

  switch (O.Kind) {
  case OpKind::Const: {
    const Type &T = O.getType();
    if (T.isF64() || T.isPose())
      return; // a literal or a constant of the target
    std::vector<std::string> L;
    if (T.isInertia()) {
      Eigen::Matrix<double, 6, 6> I = inertiaFromLiteral(O.Nums.data());
      for (unsigned E = 0; E < 36; ++E)
        L.push_back(num(I(E / 6, E % 6)));
      return emitElements(O, L);
    }
    for (double V : O.Nums)
      L.push_back(num(V));
    return emitElements(O, L);
  }
  case OpKind::Add:
    return Binary("+");
  case OpKind::Sub:
    return Binary("-");
  case OpKind::Mul:
    return Binary("*");
  case OpKind::Div:
    return Binary("/");
  case OpKind::Neg: // of a literal -2.5: -(-2.5), not --2.5
    return assign(O, A(0)[0] == '-' ? "-(" + A(0) + ")" : "-" + A(0));
  case OpKind::Sin:
    return Math("sin");
  case OpKind::Cos:
    return Math("cos");
  case OpKind::Sqrt:
    return Math("sqrt");
  // With the polynomial sines (the default, --trig batch) the arctangent
  // is the runtime's too, so that batches vectorize it and equal the
  // single calls to the bit (ilk_sincos.h; the same C function in both C
  // targets).
  case OpKind::Atan2:
    if (T.Opts.TrigMode == CodeGenOptions::Trig::Batch)
      return assign(O, "ilk_atan2(" + A(0) + ", " + A(1) + ")");
    return Math("atan2");
  case OpKind::Acos:
    if (T.Opts.TrigMode == CodeGenOptions::Trig::Batch)
      return assign(O, "ilk_acos(" + A(0) + ")");
    return Math("acos");
  case OpKind::Floor:
    return Math("floor");
  // The C99 runtime's functions in both C targets (ctransforms.h includes
  // ilk_transforms.h): written once.
  case OpKind::Lt:
    return assign(O, "ilk_lt(" + A(0) + ", " + A(1) + ")");
  case OpKind::Select:
    return assign(O, "ilk_select(" + A(0) + ", " + A(1) + ", " + A(2) + ")");
  case OpKind::JStateGet:
  case OpKind::Vec3Get:
    return assign(O, elem(O.Operands[0], O.getIndex()));
  case OpKind::Rot3Get:
    return assign(O, element(name(O.Operands[0]), O.Operands[0]->Ty, O.getRow(),
                             O.getColumn()));
  case OpKind::JStateMake:
  case OpKind::Rot3Make:
  case OpKind::Vec3Make:
    return emitElements(O, Scalars());
  case OpKind::PoseMake:
    return call(O, "make_pose", Refs());
  case OpKind::PoseRot:
    return emitSlice(O, 0, 0);
  case OpKind::PosePos:
    return emitSlice(O, 0, 3);
  case OpKind::TwistMake:
  case OpKind::AccelMake:
  case OpKind::JacMake:
    return emitStack(O);
  case OpKind::TwistAng:
  case OpKind::AccelAng:
  case OpKind::ForceAng:
    return emitSlice(O, 0, 0);
  case OpKind::TwistLin:
  case OpKind::AccelLin:
  case OpKind::ForceLin:
    return emitSlice(O, 3, 0);
  case OpKind::JacGet:
    return emitSlice(O, 0, O.getIndex());
  case OpKind::PoseJoint: {
    const Joint &J = T.Plan.joint(O);
    std::string Fn = J.Kind == JointKind::Revolute ? "revolute_" : "prismatic_";
    Fn += T.Plan.isForward(O) ? "a_x_b" : "b_x_a";
    return call(O, Fn, axis(J) + ", " + jointValue(J, O.Operands[0]));
  }
  case OpKind::PoseCompose:
    return call(O, "compose", Refs());
  case OpKind::PoseInverse:
    return call(O, "inverse", Refs());
  case OpKind::JacCol: {
    const Joint &J = T.Plan.joint(O);
    std::string Lead = num(double(O.getPolarity()) * J.Scale) + ", " +
                       Syn.AxisOpen + axis(J) + Syn.AxisClose + ", ";
    if (J.Kind == JointKind::Revolute)
      return call(O, "jcol_revolute", Lead + Refs());
    return call(O, "jcol_prismatic", Lead + Ref(0));
  }
  case OpKind::TwistJoint:
  case OpKind::AccelJoint: {
    const Joint &J = T.Plan.joint(O);
    std::string Rate = jointRate(J, O.Operands[0]);
    if (!T.Plan.isForward(O))
      Rate = Syn.Parenthesize ? "(-" + Rate + ")" : "-(" + Rate + ")";
    std::vector<std::string> L;
    const bool Rev = J.Kind == JointKind::Revolute;
    for (unsigned Half = 0; Half < 2; ++Half)
      for (unsigned I = 0; I < 3; ++I) {
        const bool Moving = (Half == 0) == Rev;
        L.push_back(Moving && J.Axis[I] != 0.0
                        ? (J.Axis[I] == 1.0
                               ? Rate
                               : paren(num(J.Axis[I]) + " * " + Rate))
                        : "0.0");
      }
    return emitElements(O, L);
  }
  case OpKind::TwistTransport:
    return call(O, "twist_transport", Refs());
  case OpKind::TwistRotate:
  case OpKind::AccelRotate:
    return call(O, "motion_rotate", Refs());
  case OpKind::TwistAdd:
  case OpKind::TwistSum:
    return emitMotionArith(O, /*Neg=*/false);
  case OpKind::TwistNeg:
    return emitMotionArith(O, /*Neg=*/true);
  case OpKind::AccelTransport:
    return call(O, "accel_transport", Refs());
  case OpKind::AccelAdd:
    return call(O, "accel_add", Refs());
  case OpKind::InertiaApply:
    return call(O, "inertia_apply", Refs());
  case OpKind::InertiaTransport:
    return call(O, "inertia_transport", Refs());
  case OpKind::InertiaAdd: {
    std::vector<std::string> L;
    for (unsigned E = 0; E < 36; ++E)
      L.push_back(
          paren(elem(O.Operands[0], E) + " + " + elem(O.Operands[1], E)));
    return emitElements(O, L);
  }
  case OpKind::ForceInertial:
    return call(O, "force_inertial", Refs());
  case OpKind::ForceTransport:
    return call(O, "force_transport", Refs());
  case OpKind::ForceAdd:
    return emitMotionArith(O, /*Neg=*/false);
  case OpKind::ForceJoint: {
    // s a . n (revolute) or s a . f (prismatic).
    const Joint &J = T.Plan.joint(O);
    unsigned Half = J.Kind == JointKind::Revolute ? 0 : 3;
    std::string Dot;
    for (unsigned I = 0; I < 3; ++I) {
      std::string Term =
          paren(num(J.Axis[I]) + " * " + elem(O.Operands[0], Half + I));
      Dot = I ? paren(Dot + " + " + Term) : Term;
    }
    return assign(O, J.Scale == 1.0 ? Dot : num(J.Scale) + " * " + Dot);
  }
  ILK_IK_OP_CASES:
    return emitIK(O);
  case OpKind::Return:
    return emitReturn(O);
  }
}

void CFamilyEmitter::emitIK(const Op &O) {
  const IKInfo &Info = T.Plan.ikInfo(O);
  const size_t K = Info.Coords.size();
  decl(O);
  OS << "  {\n    " << Syn.TableConst << "int ik_coords[" << K << "] = {";
  for (size_t C = 0; C < K; ++C)
    OS << (C ? ", " : "") << Info.Coords[C];
  OS << "};\n";
  if (isPositionIK(O.Kind)) {
    std::vector<double> Lo, Hi;
    getCoordLimits(M, Info.Coords, Lo, Hi);
    auto Table = [&](const char *Name, const std::vector<double> &L) {
      OS << "    " << Syn.TableConst << "double " << Name << "[" << K
         << "] = {";
      for (size_t C = 0; C < K; ++C)
        OS << (C ? ", " : "")
           << (std::isinf(L[C])
                   ? std::string(L[C] < 0 ? "-" : "") + Syn.Infinity
                   : num(L[C]));
      OS << "};\n";
    };
    Table("ik_lo", Lo);
    Table("ik_hi", Hi);
  }
  emitIKSolve(O, Info);
}
