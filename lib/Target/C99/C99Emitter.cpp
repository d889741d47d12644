//===- C99Emitter.cpp - ILK to C99: the solvers ---------------------------===//
//
// Each function becomes one C function of straight-line code over the
// emission plan, like the Eigen back end's: values are locals named after
// their ILK names, a value returned once is computed straight into its
// output, constant poses are `static const` objects of the source file.
// Aggregates are structs of double arrays (ilk/ilk_types.h), written element
// by element or by the C99 runtime's functions; every expression is
// parenthesized as MISRA C:2012 rule 12.1 asks. The dispatch is one switch
// over the op table without a default, so a new op is a compiler warning.
//
//===----------------------------------------------------------------------===//
#include "C99EmitterImpl.h"
#include "ilk/CodeGen/BatchKernel.h"
#include "ilk/CodeGen/CFamilyEmitter.h"
#include "ilk/IR/IK.h"
#include "ilk/Support/Escape.h"
#include "ilk/Support/Format.h"

#include <cctype>
#include <sstream>

using namespace ilk;

std::string C99Model::dofsMacro() const {
  std::string S;
  for (char C : Robot)
    S += char(std::toupper((unsigned char)C));
  return S + "_DOFS_COUNT";
}

std::string C99Model::jstateType(unsigned N) const {
  return N == Dofs ? Robot + "_joint_state"
                   : Robot + "_jstate" + std::to_string(N) + "_t";
}

std::string C99Model::jacType(unsigned N) const {
  return N == Dofs ? Robot + "_jacobian_t"
                   : Robot + "_jacobian" + std::to_string(N) + "_t";
}

/// The C99 row of the C-family syntax table.
static const CSyntax C99Syntax = {
    /*Math=*/"",
    /*Runtime=*/"ilk_",
    /*Infinity=*/"HUGE_VAL",
    /*TableConst=*/"static const ",
    /*Arrow=*/"->",
    /*CommentOpen=*/"/* ",
    /*CommentClose=*/" */",
    /*AxisOpen=*/"",
    /*AxisClose=*/"",
    /*Vec3=*/"ilk_vec3_t",
    /*Rot3=*/"ilk_rot_t",
    /*Pose=*/"ilk_pose_t",
    /*Motion=*/"ilk_twist_t",
    /*Inertia=*/"ilk_inertia_t",
    /*ByPointer=*/true,
    /*Parenthesize=*/true,
    /*OneDeclaratorPerLine=*/true,
    /*SinCosCount=*/true,
    /*TypedefRecord=*/true,
    /*VoidParams=*/true,
};

std::string C99Model::cType(const Type &T) const {
  return cFamilyType(C99Syntax, T, [&](const Type &S) {
    return S.isJac() ? jacType(S.N) : jstateType(S.N);
  });
}

/// The generated code keeps every value, and position IK its work array,
/// on the stack: 512 KiB in one object is more than any embedded target's
/// stack, and a sign of a model error rather than a robot.
static constexpr size_t C99MaxStackDoubles = 65536;

LogicalResult C99Model::checkSizes(const Function &F) const {
  return TargetModel::checkSizes(
      F, C99MaxStackDoubles,
      " the C99 back end keeps in one object on the stack: it supports up to "
      "65536 joint coordinates and Jacobians of up to 10922 columns",
      [](size_t K, unsigned Dofs) { return 3 * size_t(Dofs) + 33 * K + K * K; },
      [](size_t K, size_t Work, unsigned Dofs) {
        return "position IK over " + std::to_string(K) + " of " +
               std::to_string(Dofs) + " coordinates needs a work array of " +
               std::to_string(Work) +
               " doubles (3 per joint coordinate, 33 per IK coordinate and "
               "its square), more than the " +
               std::to_string(C99MaxStackDoubles) +
               " the C99 back end keeps on the stack: position IK over up to "
               "238 coordinates of a robot fits";
      });
}

/// Names a C translation unit must not redefine beyond the C library's
/// macros (reserveCLibraryMacros): the keywords C has and C++ has not, and
/// the functions and types of <math.h>, <stdint.h> and <stddef.h>.
static const char *const CReserved[] = {
    "restrict", "inline",     "_Bool",  "_Complex", "_Imaginary", "sin",
    "cos",      "tan",        "sqrt",   "atan2",    "fabs",       "isfinite",
    "isnan",    "isinf",      "size_t", "uint64_t", "int64_t",    "exp",
    "log",      "pow",        "floor",  "ceil",     "fmin",       "fmax",
    "signbit",  "fpclassify", "math",   "main",     "ilk",        "ptrdiff_t",
    "wchar_t"};

NameScope C99Model::localScope() const {
  NameScope S(Globals);
  for (const char *N : CReserved)
    S.reserve(N);
  // The fixed parameter names of the solvers and their batch forms.
  for (const char *N : {"cfg", "dbg", "vel_dbg", "count", "status", "opts"})
    S.reserve(N);
  // The runtime's names, the generator's and C's reserved ones.
  for (const char *P : {"ik_", "ilk_", "ILK_", "_"})
    S.reservePrefix(P);
  reserveCLibraryMacros(S);
  return S;
}

LogicalResult C99Model::collect() {
  Robot =
      Opts.Namespace.empty() ? cppIdentifier(M.str(M.Name)) : Opts.Namespace;
  // The runtime's names begin with ilk_ (and ILK_ for macros), reserved
  // names with _.
  std::string Upper;
  for (char C : Robot)
    Upper += char(std::toupper((unsigned char)C));
  if (Robot.empty() || Robot[0] == '_' || Upper.rfind("ILK_", 0) == 0 ||
      Upper == "ILK") {
    if (!Opts.Namespace.empty()) {
      Diags.error(Location())
          << "the C99 back end cannot use the prefix '" << Robot
          << "': names beginning with 'ilk_' or '_' are its runtime's or "
             "reserved; choose another --namespace";
      return failure();
    }
    Robot = "x_" + Robot;
  }
  // File-scope names: the types, constants and macros of the robot, then
  // the solvers (a solver called joint_state becomes
  // <robot>_joint_state_2).
  NameScope G;
  for (const char *N :
       {"_joint_state", "_jacobian_t", "_dofs_count", "_joint_names",
        "_joint_has_limits", "_joint_lower", "_joint_upper",
        "_joint_velocity_limits", "_joint_effort_limits"})
    G.reserve(Robot + N);
  for (const char *N : CReserved)
    G.reserve(N);
  G.reserve(dofsMacro());
  auto NoteType = [&](const Type &T) {
    if (T.isJState() && T.N != Dofs)
      JStateSizes.insert(T.N);
    if (T.isJac())
      JacSizes.insert(T.N);
  };
  for (const auto &FP : M.Functions) {
    for (const auto &A : FP->Args)
      NoteType(A->Ty);
    for (const FuncOutput &O : FP->Outputs)
      NoteType(O.Ty);
    for (const auto &O : FP->Body)
      if (O->hasResult())
        NoteType(O->getType());
  }
  for (unsigned N : JStateSizes)
    G.reserve(jstateType(N));
  for (unsigned N : JacSizes)
    G.reserve(jacType(N));
  bool Ok = true;
  for (const SolverPlan &SP : Plan.solvers()) {
    Solver S;
    static_cast<SolverPlan &>(S) = SP;
    S.Name =
        uniqueSolverName(G, Robot + "_" + cppIdentifier(M.str(SP.F->Name)));
    Solvers.push_back(S);
  }
  // The arrays naming Jacobian columns, and the parts of large bodies, are
  // file-scope names too.
  for (Solver &S : Solvers)
    S.nameColumnArrays(M, G);
  for (Solver &S : Solvers) {
    BodySplit Split =
        splitBody(BodyPlan(S, trigStrategy()), Opts.MaxFunctionElements);
    for (size_t P = 0; P < Split.Parts.size(); ++P)
      S.PartNames.push_back(G.unique(S.Name + "_part" + std::to_string(P + 1)));
    if (Split.isSplit())
      S.RecordType = G.unique(S.Name + "_record");
  }
  // The stack bounds' constants are file-scope names; their macros are
  // unique among the macros (two solvers may differ in case only).
  NameScope Macros;
  Macros.reserve(dofsMacro());
  for (Solver &S : Solvers) {
    S.StackConst = G.unique(S.Name + "_stack_bytes");
    std::string Upper = S.Name + "_STACK_BYTES";
    for (char &C : Upper)
      C = char(std::toupper((unsigned char)C));
    S.StackMacro = Macros.unique(Upper);
  }
  // Constant poses: static objects of the source file, named after their
  // frame pair.
  NameScope Consts;
  for (const ConstantPose &C : Plan.constants())
    ConstNames.push_back(Consts.unique(
        "mc_" + cppIdentifier(M.str(C.Target) + "__" + M.str(C.Ref))));
  Globals = G.used();
  for (const std::string &N : ConstNames)
    Globals.insert(N);
  for (Solver &S : Solvers) {
    Ok &= succeeded(checkSizes(*S.F));
    S.nameParameters(M, localScope());
  }
  return Ok ? success() : failure();
}

std::string C99Model::argDecl(const Solver &S, size_t I) const {
  const Type &T = S.F->Args[I]->Ty;
  return T.isF64() ? "double " + S.ArgNames[I]
                   : "const " + cType(T) + " *" + S.ArgNames[I];
}

std::string C99Model::outDecl(const Solver &S, size_t K) const {
  return cType(S.F->Outputs[K].Ty) + " *" + S.OutNames[K];
}

std::string C99Model::signature(const Solver &S) const {
  const Function &F = *S.F;
  std::string Out = (S.HasIKPos ? "ilk_ik_status " : "void ") + S.Name + "(";
  std::vector<std::string> Params;
  if (S.HasIKPos)
    Params.push_back("const ilk_ik_pos_cfg *cfg");
  for (size_t I = 0; I < F.Args.size(); ++I)
    Params.push_back(argDecl(S, I));
  for (size_t K = 0; K < F.Outputs.size(); ++K)
    Params.push_back(outDecl(S, K));
  if (S.HasIKPos)
    Params.push_back("ilk_ik_pos_dbg *dbg");
  if (S.HasIKVel)
    Params.push_back(std::string("ilk_ik_vel_dbg *") +
                     (S.HasIKPos ? "vel_dbg" : "dbg"));
  if (Params.empty())
    Params.push_back("void");
  for (size_t I = 0; I < Params.size(); ++I)
    Out += (I ? ", " : "") + Params[I];
  return Out + ")";
}

namespace {
/// Prints one function body as C99: values are structs of double arrays,
/// constant poses static objects of the functions reading them, and each
/// forward function position IK calls gets a callback of the IK runtime.
class FunctionEmitter : public CFamilyEmitter {
public:
  FunctionEmitter(const C99Model &E, const C99Model::Solver &S,
                  std::ostream &OS, std::ostream &Callbacks,
                  std::set<std::string> &CallbackNames)
      : CFamilyEmitter(E, S, OS, BodyPlan(S, E.trigStrategy()), C99Syntax,
                       E.localScope(), S.PartNames, S.RecordType),
        E(E), S(S), Callbacks(Callbacks), CallbackNames(CallbackNames) {}

private:
  /// Element (R, C) of a value of type \p T in its array.
  static unsigned index(const Type &T, unsigned R, unsigned C) {
    return R * T.cols() + C;
  }
  /// The array of a struct value.
  std::string data(const Value *V) { return data(name(V)); }
  static std::string data(const CName &N) {
    return N.S + (N.K == CName::Pointer ? "->data" : ".data");
  }
  /// Element I of the result of \p O is \p Expr.
  void set(const Op &O, unsigned I, const std::string &Expr) {
    OS << "  " << elem(&O.Result, I) << " = " << Expr << ";\n";
  }
  /// The definition of constant pose \p I of the plan.
  void printConstant(unsigned I);

  std::string typeName(const Type &T) const override { return E.cType(T); }
  std::string signature() const override { return E.signature(S); }
  std::string argDecl(size_t I) const override { return E.argDecl(S, I); }
  std::string outDecl(size_t K) const override { return E.outDecl(S, K); }
  CName constantName(unsigned I) override {
    UsedConsts.insert(I);
    return {CName::Object, E.ConstNames[I]};
  }
  std::string constantsParam(bool) const override { return ""; }
  void prologue(bool Parts) override;
  void epilogue() override {
    if (S.HasIKPos)
      OS << "  return dbg->status;\n";
  }
  void partPrologue(const BodySplit::Part &P) override {
    for (const Op *C : P.Constants)
      printConstant(E.Plan.constantOf(*C));
  }
  std::string element(const CName &N, const Type &T, unsigned R,
                      unsigned C) const override {
    return data(N) + "[" + std::to_string(index(T, R, C)) + "]";
  }
  void emitElements(const Op &O,
                    const std::vector<std::string> &Elems) override {
    decl(O);
    for (unsigned I = 0; I < Elems.size(); ++I)
      set(O, I, Elems[I]);
  }
  void emitStack(const Op &O) override {
    const Type &T = O.getType();
    decl(O);
    if (T.cols() == 1) {
      for (unsigned I = 0; I < 6; ++I)
        set(O, I, elem(O.Operands[I / 3], I % 3));
      return;
    }
    for (unsigned C = 0; C < O.Operands.size(); ++C)
      for (unsigned Row = 0; Row < 6; ++Row)
        set(O, index(T, Row, C), elem(O.Operands[C], Row));
  }
  void emitSlice(const Op &O, unsigned Row, unsigned Col) override {
    const Type &T = O.getType();
    const Value *V = O.Operands[0];
    decl(O);
    for (unsigned R = 0; R < T.rows(); ++R)
      for (unsigned C = 0; C < T.cols(); ++C)
        set(O, index(T, R, C), element(name(V), V->Ty, Row + R, Col + C));
  }
  void emitMotionArith(const Op &O, bool Neg) override {
    decl(O);
    for (unsigned I = 0; I < 6; ++I)
      set(O, I,
          Neg ? "-" + elem(O.Operands[0], I)
              : elem(O.Operands[0], I) + " + " + elem(O.Operands[1], I));
  }
  void emitReturn(const Op &O) override;
  void emitIKSolve(const Op &O, const IKInfo &Info) override;
  /// The IK callback evaluating the forward function of \p Info.
  std::string callback(const IKInfo &Info);
  void writePiece(const CName &Out, const Type &OutTy,
                  const OutputPiece &P) override;

  const C99Model &E;
  const C99Model::Solver &S;
  std::set<unsigned> UsedConsts; ///< constant poses the body reads
  std::ostream &Callbacks;
  std::set<std::string> &CallbackNames;
};

} // namespace

void FunctionEmitter::printConstant(unsigned I) {
  const ConstantPose &C = E.Plan.constants()[I];
  OS << "  /* The pose of " << cBlockCommentText(M.str(C.Target)) << " wrt "
     << cBlockCommentText(M.str(C.Ref)) << ". */\n  static const ilk_pose_t "
     << E.ConstNames[I] << " = {{";
  for (double V : C.Nums)
    OS << cppDouble(V) << ", ";
  OS << "0.0, 0.0, 0.0, 1.0}};\n";
}

void FunctionEmitter::prologue(bool Parts) {
  // Constant poses are objects of the function that reads them (MISRA
  // C:2012 rule 8.9): a body shares none with another.
  if (!Parts)
    for (unsigned I : UsedConsts)
      printConstant(I);
  // Arguments nothing reads (a pose of fixed frames ignores q): used, for
  // -Wunused-parameter and MISRA rule 2.7.
  for (size_t I = 0; I < F.Args.size(); ++I)
    if (!B.usesArg(I))
      OS << "  (void)" << S.ArgNames[I] << ";\n";
  if (Parts)
    return;
  // The settings and diagnostics of IK ops nothing needs (ILK without dce):
  // read, and the status says nothing was left to solve.
  if (S.HasIKPos && !B.LivePosIK)
    OS << "  static const ilk_ik_pos_dbg ik_none = {0, {{0.0, 0.0, 0.0}}, "
          "{{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}}, ILK_IK_CONVERGED, "
          "0, 0.0, 0.0};\n  (void)cfg;\n  *dbg = ik_none;\n";
  if (S.HasIKVel && !B.LiveVelIK)
    OS << "  (void)" << (S.HasIKPos ? "vel_dbg" : "dbg") << ";\n";
}

void FunctionEmitter::writePiece(const CName &Out, const Type &OutTy,
                                 const OutputPiece &P) {
  auto At = [&](unsigned R, unsigned C) {
    return Out.S + "->data[" +
           std::to_string(index(OutTy, P.Row + R, P.Col + C)) + "]";
  };
  const Value *V = P.Src;
  if (!V) { // a pose's bottom row
    for (unsigned C = 0; C < 4; ++C)
      OS << "  " << At(0, C) << " = " << (C == 3 ? "1.0" : "0.0") << ";\n";
    return;
  }
  if (V->Ty.isF64()) {
    OS << "  " << At(0, 0) << " = " << scalar(V) << ";\n";
    return;
  }
  for (unsigned R = 0; R < V->Ty.rows(); ++R)
    for (unsigned C = 0; C < V->Ty.cols(); ++C)
      OS << "  " << At(R, C) << " = " << elem(V, index(V->Ty, R, C)) << ";\n";
}

void FunctionEmitter::emitReturn(const Op &O) {
  for (size_t K = 0; K < O.Operands.size(); ++K) {
    if (const int *D = B.DirectOut.lookup(O.Operands[K]); D && *D == int(K))
      continue;
    const Value *V = O.Operands[K];
    const CName &N = name(V);
    OS << "  *" << S.OutNames[K] << " = "
       << (V->Ty.isF64()           ? scalar(V)
           : N.K == CName::Pointer ? "*" + N.S
                                   : N.S)
       << ";\n";
  }
}

std::string FunctionEmitter::callback(const IKInfo &Info) {
  const C99Model::Solver &Fk = E.solverOf(Info.FK);
  std::string Name = "ik_fk_" + Fk.Name;
  if (!CallbackNames.insert(Name).second)
    return Name;
  const Function &FF = *Fk.F;
  const unsigned K = FF.Outputs[Info.JacOut].Ty.N;
  std::ostringstream &C = static_cast<std::ostringstream &>(Callbacks);
  C << "\n/* " << Fk.Name
    << " for the IK runtime: joint positions in, pose and Jacobian out. */\n"
    << "static void " << Name
    << "(const void *ctx, const double q[], double pose[16], double jac[]) "
       "{\n"
    << "  " << E.jstateType(E.Dofs) << " x;\n";
  for (size_t O = 0; O < FF.Outputs.size(); ++O)
    C << "  " << E.cType(FF.Outputs[O].Ty) << " out" << O << ";\n";
  C << "  int i;\n  (void)ctx;\n  for (i = 0; i < " << E.Dofs
    << "; i++) {\n    x.data[i] = q[i];\n  }\n"
    << "  " << (Fk.HasIKPos ? "(void)" : "") << Fk.Name << "(&x";
  for (size_t O = 0; O < FF.Outputs.size(); ++O)
    C << ", &out" << O;
  C << ");\n  for (i = 0; i < 16; i++) {\n    pose[i] = out" << Info.PoseOut
    << ".data[i];\n  }\n  for (i = 0; i < " << 6 * K
    << "; i++) {\n    jac[i] = out" << Info.JacOut << ".data[i];\n  }\n}\n";
  return Name;
}

void FunctionEmitter::emitIKSolve(const Op &O, const IKInfo &Info) {
  const C99Model::Solver &Fk = E.solverOf(Info.FK);
  const Value *R = &O.Result;
  const Value *Q = O.Operands[0], *Target = O.Operands[1];
  const size_t K = Info.Coords.size();
  const IKSpace Space = getIKSpace(O.Kind);
  const char *SpaceName = Space == IKSpace::Linear    ? "ILK_IK_SPACE_LINEAR"
                          : Space == IKSpace::Angular ? "ILK_IK_SPACE_ANGULAR"
                                                      : "ILK_IK_SPACE_POSE";
  if (isPositionIK(O.Kind)) {
    const size_t Work = 3 * size_t(E.Dofs) + 33 * K + K * K;
    OS << "    double ik_work[" << Work << "];\n"
       << "    double ik_p[3] = {0.0, 0.0, 0.0};\n"
       << "    double ik_r[9] = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, "
          "1.0};\n"
       << "    ilk_ik_pos_problem ik_prob;\n    int ik_i;\n"
       << "    ik_prob.fk = &" << callback(Info) << ";\n"
       << "    ik_prob.ctx = NULL;\n"
       << "    ik_prob.space = " << SpaceName << ";\n"
       << "    ik_prob.n = " << E.Dofs << ";\n    ik_prob.k = " << K << ";\n"
       << "    ik_prob.coords = ik_coords;\n    ik_prob.lo = ik_lo;\n"
       << "    ik_prob.hi = ik_hi;\n    ik_prob.work = ik_work;\n"
       << "    ik_prob.work_size = " << Work << ";\n";
    if (Space == IKSpace::Pose)
      OS << "    for (ik_i = 0; ik_i < 3; ik_i++) {\n"
         << "      ik_p[ik_i] = " << data(Target) << "[(4 * ik_i) + 3];\n"
         << "      ik_r[3 * ik_i] = " << data(Target) << "[4 * ik_i];\n"
         << "      ik_r[(3 * ik_i) + 1] = " << data(Target)
         << "[(4 * ik_i) + 1];\n"
         << "      ik_r[(3 * ik_i) + 2] = " << data(Target)
         << "[(4 * ik_i) + 2];\n    }\n";
    else if (Space == IKSpace::Linear)
      OS << "    for (ik_i = 0; ik_i < 3; ik_i++) {\n      ik_p[ik_i] = "
         << data(Target) << "[ik_i];\n    }\n";
    else
      OS << "    for (ik_i = 0; ik_i < 9; ik_i++) {\n      ik_r[ik_i] = "
         << data(Target) << "[ik_i];\n    }\n";
    OS << "    (void)ilk_ik_pos_solve(&ik_prob, ik_p, ik_r, " << data(Q)
       << ", cfg, " << data(R) << ", dbg);\n  }\n";
    return;
  }
  const Function &FF = *Fk.F;
  OS << "    double ik_v[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};\n";
  for (size_t O2 = 0; O2 < FF.Outputs.size(); ++O2)
    OS << "    " << E.cType(FF.Outputs[O2].Ty) << " ik_out" << O2 << ";\n";
  OS << "    int ik_i;\n    " << (Fk.HasIKPos ? "(void)" : "") << Fk.Name << "("
     << ref(Q);
  for (size_t O2 = 0; O2 < FF.Outputs.size(); ++O2)
    OS << ", &ik_out" << O2;
  OS << ");\n";
  if (Space == IKSpace::Pose)
    OS << "    for (ik_i = 0; ik_i < 6; ik_i++) {\n      ik_v[ik_i] = "
       << data(Target) << "[ik_i];\n    }\n";
  else
    OS << "    for (ik_i = 0; ik_i < 3; ik_i++) {\n      ik_v["
       << (Space == IKSpace::Linear ? "3 + ik_i" : "ik_i")
       << "] = " << data(Target) << "[ik_i];\n    }\n";
  OS << "    ilk_ik_vel_solve(ik_out" << Info.JacOut << ".data, " << K << ", "
     << SpaceName << ", ik_v, ik_coords, " << E.Dofs << ", " << data(R) << ", "
     << (S.HasIKPos ? "vel_dbg" : "dbg") << ");\n  }\n";
}

void C99Model::emitSolvers(std::ostream &OS) const {
  std::ostringstream Bodies, Callbacks;
  std::set<std::string> CallbackNames;
  for (const Solver &S : Solvers) {
    Bodies << "\n";
    FunctionEmitter(*this, S, Bodies, Callbacks, CallbackNames).run();
  }
  OS << Callbacks.str() << Bodies.str();
}
