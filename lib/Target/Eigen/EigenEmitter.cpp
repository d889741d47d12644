//===- EigenEmitter.cpp - ILK to Eigen C++: the solvers -------------------===//
//
// Each function becomes one C++ function of straight-line code. Values become
// locals named after their ILK names; a value returned only once is computed
// straight into its output parameter. Constant poses become members of the
// `mc_config` struct. The dispatch is one switch over the op table without a
// default, so a new op that is not handled here is a compiler warning.
//
//===----------------------------------------------------------------------===//
#include "EigenEmitterImpl.h"
#include "ilk/CodeGen/BatchKernel.h"
#include "ilk/CodeGen/CFamilyEmitter.h"
#include "ilk/CodeGen/CppNames.h"
#include "ilk/IR/IK.h"
#include "ilk/Support/Format.h"

#include <algorithm>
#include <ostream>

using namespace ilk;

/// The Eigen row of the C-family syntax table.
static const CSyntax EigenSyntax = {
    /*Math=*/"std::",
    /*Runtime=*/"ilk::",
    /*Infinity=*/"std::numeric_limits<double>::infinity()",
    /*TableConst=*/"const ",
    /*Arrow=*/".",
    /*CommentOpen=*/"// ",
    /*CommentClose=*/"",
    /*AxisOpen=*/"ilk::vector3_t(",
    /*AxisClose=*/")",
    /*Vec3=*/"ilk::vector3_t",
    /*Rot3=*/"ilk::rot_m_t",
    /*Pose=*/"ilk::pose_t",
    /*Motion=*/"ilk::twist_t",
    /*Inertia=*/"ilk::inertia_t",
    /*ByPointer=*/false,
    /*Parenthesize=*/false,
    /*OneDeclaratorPerLine=*/false,
    /*SinCosCount=*/false,
    /*TypedefRecord=*/false,
    /*VoidParams=*/false,
};

std::string EigenModel::cppType(const Type &T) const {
  return cFamilyType(EigenSyntax, T, [&](const Type &S) {
    const std::string N = std::to_string(S.N);
    return S.isJac()     ? "ilk::jacobian_t<" + N + ">"
           : S.N == Dofs ? std::string("joint_state")
                         : "ilk::joint_state_t<" + N + ">";
  });
}

std::string EigenModel::narrowOutput(const Solver &S, size_t K,
                                     const std::string &Dst,
                                     const std::string &Src,
                                     const std::string &Ind) const {
  const std::vector<unsigned> &Wide = S.WideCols[K];
  if (Wide.empty())
    return Ind + Dst + " = " + Src + ";\n";
  std::string Out;
  for (size_t C = 0; C < Wide.size(); ++C)
    Out += Ind + Dst + ".col(" + std::to_string(C) + ") = " + Src + ".col(" +
           std::to_string(Wide[C]) + ");\n";
  return Out;
}

std::string EigenModel::describe(const Type &T) const {
  return describeValue(M, Plan.getFrameGraph(), T,
                       {"", " [angular; linear]", ")"});
}

/// Eigen refuses fixed-size objects above EIGEN_STACK_ALLOCATION_LIMIT
/// (128 KiB, 16384 doubles) at compile time; the generated code holds every
/// value in one, and position IK a K x K matrix for its K coordinates.
static constexpr unsigned EigenMaxFixedDoubles = 16384;

LogicalResult EigenModel::checkSizes(const Function &F) const {
  return TargetModel::checkSizes(
      F, EigenMaxFixedDoubles,
      " Eigen allows in a fixed-size matrix on the stack "
      "(EIGEN_STACK_ALLOCATION_LIMIT): the Eigen back end supports up to "
      "16384 joint coordinates and Jacobians of up to 2730 columns",
      [](size_t K, unsigned) { return K * K; },
      [](size_t K, size_t, unsigned) {
        const std::string N = std::to_string(K);
        return "position IK over " + N + " coordinates needs a " + N + "x" + N +
               " matrix, more than Eigen allows on the stack "
               "(EIGEN_STACK_ALLOCATION_LIMIT, 16384 doubles): the Eigen back "
               "end solves position IK over up to 128 coordinates";
      });
}

LogicalResult EigenModel::collect() {
  Robot =
      Opts.Namespace.empty() ? cppIdentifier(M.str(M.Name)) : Opts.Namespace;
  // Namespace-level names: the generated ones, then the solvers, then the
  // Jacobian typedefs. Parameters and locals avoid all of them (an output
  // named dofs_count or joint_state would shadow what the signature and the
  // body refer to), and the fixed names of function bodies.
  NameScope Globals({"mc_config", "joint_state", "Jacobian_t", "dofs_count",
                     "joint_names", "joint_has_limits", "joint_lower",
                     "joint_upper", "joint_velocity_limits",
                     "joint_effort_limits", "mc", Robot});
  std::map<std::string, std::string> TypedefSeen;
  bool Ok = true;
  for (const SolverPlan &SP : Plan.solvers()) {
    Solver S;
    static_cast<SolverPlan &>(S) = SP;
    S.Name = uniqueSolverName(Globals, M.str(SP.F->Name));
    Solvers.push_back(S);
  }
  for (Solver &S : Solvers)
    for (size_t K = 0; K < S.F->Outputs.size(); ++K) {
      const FuncOutput &O = S.F->Outputs[K];
      std::string Ty = cppType(O.Ty);
      S.WideCols.emplace_back();
      if (O.Ty.isJac() && Opts.Api == CodeGenOptions::API::KinGen) {
        // The seed's API: a column per coordinate, zero off the path.
        const FrameGraph &G = Plan.getFrameGraph();
        int A = M.findFrame(O.Ty.Target), B = M.findFrame(O.Ty.Ref);
        unsigned Base = G.crossesFreeJoint(A, B) ? 6 : 0;
        for (unsigned C = 0; C < Base; ++C)
          S.WideCols.back().push_back(C);
        for (uint32_t C : G.getPathCoords(M, A, B))
          S.WideCols.back().push_back(Base + C);
        Ty = Base ? "ilk::jacobian_t<" + std::to_string(Base + Dofs) + ">"
                  : "Jacobian_t";
      }
      if (O.Ty.isJac()) {
        // A named Jacobian type per output, as the seed's API has them.
        std::string TD = "t_" + cppIdentifier(M.str(O.Name));
        auto It = TypedefSeen.find(TD);
        if (It != TypedefSeen.end() && It->second != Ty)
          TD = Globals.unique(TD);
        else if (It == TypedefSeen.end())
          Globals.reserve(TD);
        TypedefSeen[TD] = Ty;
        Typedefs[TD] = Ty;
        Ty = TD;
      }
      S.OutTypes.push_back(Ty);
    }
  // The arrays naming Jacobian columns, and the parts of large bodies, are
  // namespace-level names too.
  for (Solver &S : Solvers)
    S.nameColumnArrays(M, Globals);
  for (Solver &S : Solvers)
    for (bool Given : {false, true}) {
      if (Given && !S.TrigGiven)
        continue;
      BodySplit Split = splitBody(BodyPlan(S, trigStrategy(Given), widened(S)),
                                  Opts.MaxFunctionElements);
      const std::string Base = S.Name + (Given ? "_given" : "");
      for (size_t P = 0; P < Split.Parts.size(); ++P)
        S.PartNames[Given].push_back(
            Globals.unique(Base + "_part" + std::to_string(P + 1)));
      if (Split.isSplit())
        S.RecordType[Given] = Globals.unique(Base + "_record");
    }
  LocalReserved = Globals.used();
  for (const char *N : {"mc", "cfg", "dbg", "vel_dbg", "sin_q", "cos_q",
                        "count", "status", "opts"})
    LocalReserved.insert(N);
  for (Solver &S : Solvers) {
    Ok &= succeeded(checkSizes(*S.F));
    S.nameParameters(M, localScope());
  }
  // mc_config members, named after their frame pair.
  NameScope Members;
  for (const ConstantPose &C : Plan.constants())
    ConstantNames.push_back(
        Members.unique(cppIdentifier(M.str(C.Target) + "__" + M.str(C.Ref))));
  std::set<std::pair<std::string, std::string>> Pairs;
  for (size_t I = 0; I < ConstantNames.size(); ++I) {
    const ConstantPose &C = Plan.constants()[I];
    McMembers.push_back({ConstantNames[I], &C.Nums});
    Pairs.insert({M.str(C.Target), M.str(C.Ref)});
  }
  // --api kingen: the unoptimized module's constants are members too.
  for (const CodeGenOptions::ConstantPoseText &C : Opts.KinGenConstants)
    if (Pairs.insert({C.Target, C.Ref}).second)
      McMembers.push_back(
          {Members.unique(cppIdentifier(C.Target + "__" + C.Ref)), &C.Nums});
  std::sort(
      McMembers.begin(), McMembers.end(),
      [](const McMember &A, const McMember &B) { return A.Name < B.Name; });
  return Ok ? success() : failure();
}

namespace {
/// Prints one function body as Eigen C++: values are Eigen's fixed-size
/// matrices, constant poses members of mc_config.
class FunctionEmitter : public CFamilyEmitter {
public:
  FunctionEmitter(const EigenModel &E, const EigenModel::Solver &S,
                  std::ostream &OS, bool GivenTrig)
      : CFamilyEmitter(E, S, OS,
                       BodyPlan(S, E.trigStrategy(GivenTrig), E.widened(S)),
                       EigenSyntax, E.localScope(), S.PartNames[GivenTrig],
                       S.RecordType[GivenTrig]),
        E(E), S(S), Given(GivenTrig) {}

private:
  std::string typeName(const Type &T) const override { return E.cppType(T); }
  std::string signature() const override { return E.signature(S, Given, &B); }
  std::string argDecl(size_t I) const override {
    const Type &T = F.Args[I]->Ty;
    return (T.isF64() ? "double " : "const " + E.cppType(T) + " &") +
           S.ArgNames[I];
  }
  std::string outDecl(size_t K) const override {
    return S.OutTypes[K] + " &" + S.OutNames[K];
  }
  CName constantName(unsigned I) override {
    return {CName::Object, "mc." + E.ConstantNames[I]};
  }
  std::string constantsParam(bool Decl) const override {
    return Decl ? "const mc_config &mc" : "mc";
  }
  void prologue(bool) override {}
  void epilogue() override {}
  void partPrologue(const BodySplit::Part &) override {}
  std::string element(const CName &N, const Type &T, unsigned R,
                      unsigned C) const override {
    return T.cols() == 1
               ? N.S + "(" + std::to_string(R) + ")"
               : N.S + "(" + std::to_string(R) + ", " + std::to_string(C) + ")";
  }
  /// `R << a, b, ...;` after the declaration.
  void commaInit(const Op &O, const std::vector<std::string> &Parts) {
    decl(O);
    OS << "  " << name(&O.Result).S << " <<";
    for (size_t I = 0; I < Parts.size(); ++I)
      OS << (I ? ", " : " ") << Parts[I];
    OS << ";\n";
  }
  void emitElements(const Op &O,
                    const std::vector<std::string> &Elems) override {
    if (O.Kind != OpKind::Vec3Make)
      return commaInit(O, Elems);
    assign(O, typeName(O.getType()) + "(" + Elems[0] + ", " + Elems[1] + ", " +
                  Elems[2] + ")");
  }
  void emitStack(const Op &O) override {
    if (O.getType().cols() == 1)
      return commaInit(O, {scalar(O.Operands[0]), scalar(O.Operands[1])});
    decl(O);
    for (size_t I = 0; I < O.Operands.size(); ++I)
      OS << "  " << name(&O.Result).S << ".col(" << I
         << ") = " << name(O.Operands[I]).S << ";\n";
  }
  void emitSlice(const Op &O, unsigned Row, unsigned Col) override {
    const Value *V = O.Operands[0];
    const std::string &A = name(V).S;
    if (V->Ty.isJac())
      return assign(O, A + ".col(" + std::to_string(Col) + ")");
    const char *Fn = V->Ty.isPose() ? (Col ? "position" : "rotation")
                     : Row          ? "linear"
                                    : "angular";
    assign(O, std::string("ilk::") + Fn + "(" + A + ")");
  }
  void emitMotionArith(const Op &O, bool Neg) override {
    const std::string &A = name(O.Operands[0]).S;
    assign(O, Neg ? "-" + A : A + " + " + name(O.Operands[1]).S);
  }
  void emitReturn(const Op &O) override;
  void emitIKSolve(const Op &O, const IKInfo &Info) override;
  void writePiece(const CName &Out, const Type &OutTy,
                  const OutputPiece &P) override;

  const EigenModel &E;
  const EigenModel::Solver &S;
  bool Given;
};
} // namespace

void FunctionEmitter::writePiece(const CName &Out, const Type &OutTy,
                                 const OutputPiece &P) {
  const std::string &T = Out.S;
  const Value *V = P.Src;
  const int R0 = int(P.Row), C0 = int(P.Col);
  if (!V) { // a pose's bottom row
    OS << "  " << T << ".row(" << R0 << ") << 0.0, 0.0, 0.0, 1.0;\n";
    return;
  }
  // The output is a column vector (jstate, vec3, twist) or a matrix.
  bool Vector = OutTy.cols() == 1;
  unsigned Rows = V->Ty.rows(), Cols = V->Ty.cols();
  OS << "  ";
  if (V->Ty.isF64() && Vector)
    OS << T << "(" << R0 << ")";
  else if (V->Ty.isF64())
    OS << T << "(" << R0 << ", " << C0 << ")";
  else if (Vector)
    OS << T << ".segment<" << Rows << ">(" << R0 << ")";
  else if (Cols == 1 && Rows == OutTy.rows())
    OS << T << ".col(" << C0 << ")";
  else
    OS << T << ".block<" << Rows << ", " << Cols << ">(" << R0 << ", " << C0
       << ")";
  OS << " = " << name(V).S << ";\n";
}

void FunctionEmitter::emitReturn(const Op &O) {
  for (size_t K = 0; K < O.Operands.size(); ++K) {
    if (const int *D = B.DirectOut.lookup(O.Operands[K]); D && *D == int(K))
      continue;
    const std::string &A = name(O.Operands[K]).S;
    const std::vector<unsigned> &Wide = S.WideCols[K];
    if (Wide.empty()) {
      OS << "  " << S.OutNames[K] << " = " << A << ";\n";
      continue;
    }
    OS << "  " << S.OutNames[K] << ".setZero();\n";
    for (size_t C = 0; C < Wide.size(); ++C)
      OS << "  " << S.OutNames[K] << ".col(" << Wide[C] << ") = " << A
         << ".col(" << C << ");\n";
  }
}

void FunctionEmitter::emitIKSolve(const Op &O, const IKInfo &Info) {
  const EigenModel::Solver *Fk = &E.solverOf(Info.FK);
  const std::string &R = name(&O.Result).S;
  const std::string &Q = name(O.Operands[0]).S, &Target = name(O.Operands[1]).S;
  IKSpace Space = getIKSpace(O.Kind);
  const char *SpaceName = Space == IKSpace::Linear    ? "ilk::ik_space::linear"
                          : Space == IKSpace::Angular ? "ilk::ik_space::angular"
                                                      : "ilk::ik_space::pose";
  // The forward function's outputs: the pose and Jacobian used, and any
  // others it computes.
  // A widened (--api kingen) Jacobian is narrowed to the path's columns,
  // which the runtime's solvers take.
  const std::vector<unsigned> &Wide = Fk->WideCols[Info.JacOut];
  auto FkCall = [&](const std::string &In, const std::string &T,
                    const std::string &J, const std::string &Ind) {
    for (size_t K2 = 0; K2 < Fk->OutNames.size(); ++K2)
      if (K2 != Info.PoseOut && (K2 != Info.JacOut || !Wide.empty()))
        OS << Ind << Fk->OutTypes[K2] << " ik_unused" << K2 << ";\n";
    OS << Ind << Fk->Name << "(mc, " << In;
    for (size_t K2 = 0; K2 < Fk->OutNames.size(); ++K2)
      OS << ", "
         << (K2 == Info.PoseOut ? T
             : K2 == Info.JacOut && Wide.empty()
                 ? J
                 : "ik_unused" + std::to_string(K2));
    OS << ");\n";
    if (!Wide.empty())
      OS << E.narrowOutput(*Fk, Info.JacOut, J,
                           "ik_unused" + std::to_string(Info.JacOut), Ind);
  };
  const std::string JacType = E.cppType(Fk->F->Outputs[Info.JacOut].Ty);
  if (isPositionIK(O.Kind)) {
    OS << "    auto ik_fk = [&mc](const joint_state &ik_q, ilk::pose_t "
          "&ik_T, "
       << JacType << " &ik_J) {\n";
    FkCall("ik_q", "ik_T", "ik_J", "      ");
    std::string P = Space == IKSpace::Pose
                        ? "ilk::vector3_t(ilk::position(" + Target + "))"
                    : Space == IKSpace::Linear ? Target
                                               : "ilk::vector3_t::Zero()";
    std::string Rot = Space == IKSpace::Pose
                          ? "ilk::rot_m_t(ilk::rotation(" + Target + "))"
                      : Space == IKSpace::Angular ? Target
                                                  : "ilk::rot_m_t::Identity()";
    OS << "    };\n    ilk::ik_pos_solve(ik_fk, " << SpaceName << ", " << P
       << ", " << Rot << ", " << Q << ", ik_coords, ik_lo, ik_hi, cfg, " << R
       << ", dbg);\n  }\n";
    return;
  }
  OS << "    ilk::pose_t ik_T;\n    " << JacType << " ik_J;\n";
  FkCall(Q, "ik_T", "ik_J", "    ");
  OS << "    ilk::vector6_t ik_v;\n    ik_v << "
     << (Space == IKSpace::Pose     ? Target
         : Space == IKSpace::Linear ? "ilk::vector3_t::Zero(), " + Target
                                    : Target + ", ilk::vector3_t::Zero()")
     << ";\n    ilk::ik_vel_solve(ik_J, " << SpaceName << ", ik_v, ik_coords, "
     << R << ", " << (S.HasIKPos ? "vel_dbg" : "dbg") << ");\n  }\n";
}

std::string EigenModel::signature(const Solver &S, bool GivenTrig,
                                  const BodyPlan *Body) const {
  const Function &F = *S.F;
  std::string Out = "void " + S.Name + "(const mc_config &" +
                    (!Body || Body->ReadsConstants ? "mc" : "/*mc*/");
  if (S.HasIKPos)
    Out += std::string(", const ilk::ik_pos_cfg &") +
           (!Body || Body->LivePosIK ? "cfg" : "/*cfg*/");
  for (size_t I = 0; I < F.Args.size(); ++I) {
    const Type &T = F.Args[I]->Ty;
    bool Used = !Body || Body->usesArg(I);
    Out += ", ";
    Out += T.isF64() ? "double " : "const " + cppType(T) + " &";
    Out += Used ? S.ArgNames[I] : "/*" + S.ArgNames[I] + "*/";
    if (GivenTrig && I == 0)
      Out +=
          ", const " + cppType(T) + " &sin_q, const " + cppType(T) + " &cos_q";
  }
  for (size_t K = 0; K < F.Outputs.size(); ++K)
    Out += ", " + S.OutTypes[K] + " &" + S.OutNames[K];
  if (S.HasIKPos)
    Out += std::string(", ilk::ik_pos_dbg &") +
           (!Body || Body->LivePosIK ? "dbg" : "/*dbg*/");
  if (S.HasIKVel) {
    std::string N = S.HasIKPos ? "vel_dbg" : "dbg";
    Out += ", ilk::ik_vel_dbg *" +
           (!Body || Body->LiveVelIK ? N : "/*" + N + "*/") +
           (Body ? "" : " = nullptr");
  }
  return Out + ")";
}

void EigenModel::emitFunction(const Solver &S, std::ostream &OS,
                              bool GivenTrig) const {
  FunctionEmitter(*this, S, OS, GivenTrig).run();
}
