//===- PythonEmitter.cpp - ILK to NumPy/PyTorch array code ----------------===//
//
// Every function becomes straight-line array code: each scalar of the
// lowered program is an array of the batch's leading shape, so one Python
// statement computes it for every configuration at once, on NumPy arrays or
// PyTorch tensors (the namespace `_xp` comes from the arguments), and
// autograd differentiates it. As in the batch kernels (BatchKernel.cpp),
// aggregates are resolved to their elements at generation time; only the
// outputs are assembled into arrays.
//
//===----------------------------------------------------------------------===//
#include "ilk/Target/PythonEmitter.h"
#include "ilk/CodeGen/ArrayBody.h"
#include "ilk/CodeGen/CppNames.h"
#include "ilk/CodeGen/EmbeddedFiles.h"
#include "ilk/CodeGen/EmissionPlan.h"
#include "ilk/IR/IK.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/Escape.h"
#include "ilk/Support/PtrMap.h"

#include <cmath>
#include <set>
#include <sstream>

using namespace ilk;

std::vector<std::pair<std::string, std::string>>
ilk::getPythonRuntimeFiles(bool WithIK) {
  std::vector<std::pair<std::string, std::string>> Files;
  for (const EmbeddedFile &E : getEmbeddedFiles(EmbeddedSet::PythonRuntime))
    if (WithIK || std::string(E.Name) != "_ilk_ik.py")
      Files.push_back({E.Name, E.Text});
  return Files;
}

static const char *const PythonKeywords[] = {
    "False",  "None",   "True",    "and",      "as",       "assert", "async",
    "await",  "break",  "class",   "continue", "def",      "del",    "elif",
    "else",   "except", "finally", "for",      "from",     "global", "if",
    "import", "in",     "is",      "lambda",   "nonlocal", "not",    "or",
    "pass",   "raise",  "return",  "try",      "while",    "with",   "yield"};

/// The module-level names of the generated package besides the solvers.
static const char *const ModuleNames[] = {"DOFS",
                                          "JOINT_NAMES",
                                          "LOWER_LIMITS",
                                          "UPPER_LIMITS",
                                          "VELOCITY_LIMITS",
                                          "EFFORT_LIMITS",
                                          "IKPosConfig",
                                          "IKPosDebug",
                                          "IKVelDebug",
                                          "status_name",
                                          "CONVERGED",
                                          "ITERATION_BUDGET",
                                          "TIME_BUDGET",
                                          "SINGULAR",
                                          "INVALID_INPUT",
                                          "out",
                                          "cfg",
                                          "debug"};

/// A Python identifier for ILK name \p Name: cppIdentifier's, and a
/// trailing '_' on Python keywords (`lambda` -> `lambda_`).
static std::string pyIdentifier(const std::string &Name) {
  std::string S = cppIdentifier(Name);
  for (const char *K : PythonKeywords)
    if (S == K)
      return S + "_";
  return S;
}

static std::string pyDouble(double V) {
  if (std::isnan(V))
    return "float('nan')";
  if (std::isinf(V))
    return V > 0 ? "float('inf')" : "float('-inf')";
  return cppDouble(V);
}

static std::string pyString(const std::string &S) {
  return "\"" + pythonStringText(S) + "\"";
}

std::vector<unsigned> ilk::pythonShape(const Type &T) {
  switch (T.Kind) {
  case TypeKind::F64:
    return {};
  case TypeKind::Vec3:
    return {3};
  case TypeKind::Rot3:
    return {3, 3};
  case TypeKind::Pose:
    return {4, 4};
  case TypeKind::Twist:
  case TypeKind::Accel:
  case TypeKind::Force:
    return {6};
  case TypeKind::Inertia:
    return {6, 6};
  case TypeKind::Jac:
    return {6, T.N};
  case TypeKind::JState:
    return {T.N};
  }
  ilk_unreachable("type kind");
}

static std::string shapeTuple(const std::vector<unsigned> &S) {
  std::string Out = "(";
  for (size_t I = 0; I < S.size(); ++I)
    Out += (I ? ", " : "") + std::to_string(S[I]);
  return Out + (S.size() == 1 ? ",)" : ")");
}

std::string ilk::pythonShapeText(const Type &T) {
  std::string Out = "(...";
  for (unsigned D : pythonShape(T))
    Out += ", " + std::to_string(D);
  return Out + ")";
}

static const LayoutWords PyLayout = {" (4x4 homogeneous matrix)",
                                     " [angular; linear]",
                                     ", rows [angular; linear])"};

std::string ilk::pythonDescribeArg(const ModulePlan &P, const SolverPlan &S,
                                   size_t I) {
  const Type &T = S.F->Args[I]->Ty;
  if (T.isJState())
    return "joint state (" + std::to_string(T.N) + " coordinates)";
  return describeValue(P.getModule(), P.getFrameGraph(), T, PyLayout);
}

std::string ilk::pythonDescribeOutput(const ModulePlan &P, const SolverPlan &S,
                                      size_t K) {
  const Type &T = S.F->Outputs[K].Ty;
  if (T.isJState() && S.HasIKForm)
    return describeIKResult(P.getModule(), S.Form);
  return describeValue(P.getModule(), P.getFrameGraph(), T, PyLayout);
}

namespace {

class PythonWriter {
public:
  PythonWriter(const Module &M, const CodeGenOptions &Opts)
      : M(M), Opts(Opts), Plan(M) {}
  LogicalResult run(FileMap &Files, std::string *PackageName);

private:
  void writeFunction(const SolverPlan &S, std::ostream &OS);
  std::string moduleDoc() const;

  const Module &M;
  const CodeGenOptions &Opts;
  ModulePlan Plan;
  std::vector<std::string> FnNames; ///< per Plan.solvers()
  std::vector<std::string> ResultTypes;
  std::vector<std::vector<std::string>> ResultFields, ArgNamesOf;
};

/// The body of one generated function: NumPy/PyTorch array code.
class BodyWriter : public ArrayBodyWriter {
public:
  BodyWriter(const Module &M, const ModulePlan &Plan, const Function &F,
             const std::vector<std::string> &FnNames,
             const std::vector<std::string> &ArgNames, std::ostream &OS)
      : ArrayBodyWriter(M, Plan, F, ArgNames, OS, PySyntax), FnNames(FnNames) {}
  /// The body of a forward solver (_ilk.blocked): outputs into _o.
  bool Blocked = false;
  /// The function has position IK: its velocity IK reports no diagnostics.
  bool HasPosIK = false;

private:
  static const ArraySyntax PySyntax;
  void readWhole(const Value *V, Val &P) override;
  std::string assemble(const std::vector<unsigned> &E, const Type &T,
                       int Out) override;
  void ikOp(const Op &O) override;
  std::string release(const std::vector<std::string> &Names) override {
    std::string S = "del ";
    for (size_t I = 0; I < Names.size(); ++I)
      S += (I ? ", " : "") + Names[I];
    return S;
  }
  /// "[a, b, ...]" of scalars \p E, as parts.
  Stmt bracketed(const std::vector<unsigned> &E) {
    Stmt S{{"["}};
    for (Part &X : list(E))
      S.push_back(X);
    S.push_back({"]"});
    return S;
  }

  const std::vector<std::string> &FnNames;
};

} // namespace

/// Inline expressions deeper than this become locals (Python's parser
/// limits nesting).
const ArraySyntax BodyWriter::PySyntax = {
    /*Indent=*/"    ",     /*End=*/"",         /*Mul=*/"*",
    /*Div=*/"/",           /*NotEqual=*/"!=",  /*CallPrefix=*/"_xp.",
    /*Sin=*/"sin",         /*Cos=*/"cos",      /*Sqrt=*/"sqrt",
    /*Acos=*/"arccos",     /*Floor=*/"floor",  /*Atan2=*/"arctan2",
    /*Where=*/"where",     /*Zero=*/"_z",      /*TempPrefix=*/"_t",
    /*MaxInlineDepth=*/24, /*Number=*/pyDouble};

void BodyWriter::readWhole(const Value *V, Val &P) {
  // Read once, contiguous (_ilk.elements).
  std::vector<unsigned> Shape = pythonShape(V->Ty);
  std::string L = fresh();
  stmt(L, {{"_ilk.elements(_xp, " + P.Whole + ", " +
            std::to_string(Shape.size()) + ")"}});
  unsigned N = 1;
  for (unsigned D : Shape)
    N *= D;
  if (V->Ty.isPose())
    N = 12; // the bottom row is not an element of a pose
  for (unsigned I = 0; I < N; ++I)
    P.E.push_back(leaf(L + "[" + std::to_string(I) + "]"));
}

std::string BodyWriter::assemble(const std::vector<unsigned> &E, const Type &T,
                                 int Out) {
  Stmt S{{T.isPose() ? "_ilk.pose(_xp, " : "_ilk.assemble(_xp, "}};
  for (Part &X : bracketed(E))
    S.push_back(X);
  std::string Dest =
      Out < 0 || !Blocked ? "" : ", _o[" + std::to_string(Out) + "]";
  S.push_back({T.isPose()
                   ? ", _z" + Dest + ")"
                   : ", _z, " + shapeTuple(pythonShape(T)) + Dest + ")"});
  std::string Name = fresh();
  stmt(Name, S);
  return Name;
}

static std::string pyList(const std::vector<double> &V) {
  std::string S = "[";
  for (size_t I = 0; I < V.size(); ++I)
    S += (I ? ", " : "") + pyDouble(V[I]);
  return S + "]";
}

void BodyWriter::ikOp(const Op &O) {
  const IKInfo &Info = Plan.ikInfo(O);
  const unsigned N = O.getType().N;
  const char *SpaceName = ikSpaceLiteral(O);
  std::string Coords = "[";
  for (size_t I = 0; I < Info.Coords.size(); ++I)
    Coords += (I ? ", " : "") + std::to_string(Info.Coords[I]);
  Coords += "]";
  const std::string FK = FnNames[Plan.indexOf(Info.FK)];
  // The runtime takes (B, ...) arrays: the batch flattened.
  std::string Q = fresh();
  stmt(Q, {{"_ilk.flat(_xp, " + whole(O.Operands[0]) + ", _b, (" +
            std::to_string(N) + ",))"}});
  const IKTarget T = ikTarget(O);
  auto Flat = [&](const std::vector<unsigned> &E,
                  const std::vector<unsigned> &Shape) {
    Stmt S{{"_ilk.flat(_xp, _ilk.assemble(_xp, "}};
    for (Part &X : bracketed(E))
      S.push_back(X);
    S.push_back(
        {", _z, " + shapeTuple(Shape) + "), _b, " + shapeTuple(Shape) + ")"});
    std::string L = fresh();
    stmt(L, S);
    return L;
  };
  std::string R = fresh();
  if (!isPositionIK(O.Kind)) {
    // The twist [angular; linear] the runtime reads the requested half of.
    std::string Tw = Flat(T.Twist, {6});
    std::string J = fresh();
    stmt(J, {{FK + "(" + Q + ")[" + std::to_string(Info.JacOut) + "]"}});
    stmt(R, {{"_ilk_ik.ik_vel(_xp, " + J + ", " + SpaceName + ", " + Tw + ", " +
              Coords + ", " + std::to_string(N) + ", " +
              (HasPosIK ? "False" : "debug") + ")"}});
  } else {
    std::string PD = Flat(T.Pos, {3}), RD = Flat(T.Rot, {3, 3});
    std::vector<double> Lo, Hi;
    getCoordLimits(M, Info.Coords, Lo, Hi);
    // The runtime's iterates need none of the public function's checks:
    // the forward solver's body is called directly (_ilk.forward).
    std::string Shapes;
    for (const FuncOutput &Out : Info.FK->Outputs)
      Shapes += shapeTuple(pythonShape(Out.Ty)) + ", ";
    stmt("", {{"def _fk(_q):\n        _r = _ilk.forward(_xp, _" + FK +
               "_body, _q, (" + Shapes + "), " +
               (Info.FK->Outputs.size() > 1 ? "_" + FK + "_result" : "None") +
               ")\n        return _r[" + std::to_string(Info.PoseOut) +
               "], _r[" + std::to_string(Info.JacOut) + "]"}});
    stmt(R, {{"_ilk_ik.ik_pos(_xp, _fk, " + std::string(SpaceName) + ", " + PD +
              ", " + RD + ", " + Q + ", " + Coords + ", " + pyList(Lo) + ", " +
              pyList(Hi) +
              ", cfg if cfg is not None else _ilk_ik.IKPosConfig())"}});
  }
  // A function with position IK returns its (last) position IK's
  // diagnostics, as the C++ solver does; else its velocity IK's.
  if (isPositionIK(O.Kind) || !HasPosIK)
    stmt("_dbg", {{"_ilk.unflat_debug(" + R + "[1], _b)"}});
  std::string Res = fresh();
  stmt(Res, {{"_ilk.unflat(" + R + "[0], _b)"}});
  Vals[&O.Result].Whole = Res;
}

void PythonWriter::writeFunction(const SolverPlan &S, std::ostream &OS) {
  const Function &F = *S.F;
  size_t Index = Plan.indexOf(&F);
  const std::vector<std::string> &ArgNames = ArgNamesOf[Index];
  // The IK solvers' keywords.
  bool PosIK = false, VelIK = false;
  for (const auto &O : F.Body)
    if (isIKOp(O->Kind))
      (isPositionIK(O->Kind) ? PosIK : VelIK) = true;

  OS << "\n\ndef " << FnNames[Index] << "(";
  for (size_t I = 0; I < ArgNames.size(); ++I)
    OS << (I ? ", " : "") << ArgNames[I];
  if (PosIK)
    OS << (ArgNames.empty() ? "" : ", ") << "cfg=None";
  if (VelIK && !PosIK)
    OS << (ArgNames.empty() ? "" : ", ") << "debug=False";
  if (!PosIK && !VelIK)
    OS << (ArgNames.empty() ? "" : ", ") << "out=None";
  OS << "):\n    \"\"\"";
  if (S.HasIKForm)
    OS << "IK solver: " << pythonStringText(describeIKResult(M, S.Form))
       << ".\n";
  else
    OS << "Solver " << pythonStringText(M.str(F.Name)) << ".\n";
  OS << "\n    Arguments (NumPy arrays or PyTorch tensors, any leading shape "
        "...):\n";
  for (size_t I = 0; I < F.Args.size(); ++I)
    OS << "      " << ArgNames[I] << ": " << pythonShapeText(F.Args[I]->Ty)
       << ", " << pythonStringText(pythonDescribeArg(Plan, S, I)) << "\n";
  if (PosIK)
    OS << "      cfg: IKPosConfig, the solver's settings (docs/IK.md); "
          "None: the defaults\n";
  if (VelIK && !PosIK)
    OS << "      debug: also return an IKVelDebug\n";
  if (!PosIK && !VelIK)
    OS << "      out: an earlier result of the same shapes, written again "
          "and returned\n";
  OS << "\n    Returns";
  if (F.Outputs.size() > 1)
    OS << " a named tuple (" << FnNames[Index] << "_result)";
  OS << ", arrays of the arguments' kind, dtype and device:\n";
  for (size_t K = 0; K < F.Outputs.size(); ++K)
    OS << "      " << ResultFields[Index][K] << ": "
       << pythonShapeText(F.Outputs[K].Ty) << ", "
       << pythonStringText(pythonDescribeOutput(Plan, S, K)) << "\n";
  if (PosIK)
    OS << "    and an IKPosDebug of arrays of the leading shape (status, "
          "iterations, errors).\n";
  if (VelIK && !PosIK)
    OS << "    With debug=True, also an IKVelDebug.\n";
  OS << "    \"\"\"\n";

  std::string Check = "_ilk.arguments(" + pyString(FnNames[Index]) + ", (";
  for (size_t I = 0; I < F.Args.size(); ++I)
    Check += "(" + pyString(ArgNames[I]) + ", " + ArgNames[I] + ", " +
             shapeTuple(pythonShape(F.Args[I]->Ty)) + "), ";
  Check += "))";
  const bool Tuple = F.Outputs.size() > 1;
  if (!PosIK && !VelIK) {
    // Forward solvers: the body is a function of checked arrays, which
    // _ilk.blocked runs over cache-sized blocks of large NumPy batches.
    const std::string Body = "_" + FnNames[Index] + "_body";
    std::string In, Out;
    for (const auto &A : F.Args)
      In += shapeTuple(pythonShape(A->Ty)) + ", ";
    for (const FuncOutput &O : F.Outputs)
      Out += shapeTuple(pythonShape(O.Ty)) + ", ";
    OS << "    _xp, _a, _b, _z = " << Check << "\n    return _ilk.blocked(_xp, "
       << Body << ", _a, (" << In << "), _b, _z, (" << Out << "), "
       << (Tuple ? ResultTypes[Index] : "None") << ", out)\n\n\ndef " << Body
       << "(_xp, _z, _o";
    for (const std::string &A : ArgNames)
      OS << ", " << A;
    OS << "):\n";
  } else {
    OS << "    _xp, (";
    for (const std::string &A : ArgNames)
      OS << A << ", ";
    OS << "), _b, _z = " << Check << "\n";
  }
  BodyWriter BW(M, Plan, F, FnNames, ArgNames, OS);
  BW.Blocked = !PosIK && !VelIK;
  BW.HasPosIK = PosIK;
  std::vector<std::string> Outs = BW.run();
  std::string Result;
  for (size_t K = 0; K < Outs.size(); ++K)
    Result += (K ? ", " : "") + Outs[K];
  if (Tuple)
    Result = ResultTypes[Index] + "(" + Result + ")";
  if (PosIK)
    OS << "    return " << Result << ", _dbg\n";
  else if (VelIK)
    OS << "    if debug:\n        return " << Result << ", _dbg\n    return "
       << Result << "\n";
  else
    OS << "    return " << Result << "\n";
}

std::string PythonWriter::moduleDoc() const {
  std::ostringstream OS;
  OS << "\"\"\"Kinematics of " << pythonStringText(M.str(M.Name))
     << ", generated by ILK";
  if (!Opts.Origin.empty())
    OS << " from " << pythonStringText(Opts.Origin);
  OS << ".\n\nEvery function takes NumPy arrays (or what numpy.asarray takes)"
        " or PyTorch\ntensors, float64 or float32, with any leading (batch) "
        "shape, and returns\narrays of the same kind, dtype and device with "
        "the broadcast leading shape;\nthe code is straight-line array "
        "arithmetic, differentiable with autograd.\nPoses are 4x4 homogeneous "
        "matrices, twists, accelerations and Jacobian rows\n[angular; linear]. "
        "Wrong shapes or dtypes and NaN or infinite inputs raise\nValueError "
        "or TypeError. See docs/Python.md.\n\"\"\"\n";
  return OS.str();
}

PythonNames ilk::getPythonNames(const Module &M) {
  PythonNames N;
  NameScope G;
  G.reservePrefix("_");
  for (const char *K : PythonKeywords)
    G.reserve(K);
  for (const char *X : ModuleNames)
    G.reserve(X);
  for (const auto &F : M.Functions)
    N.Functions.push_back(G.unique(pyIdentifier(M.str(F->Name))));
  for (const auto &F : M.Functions) {
    // Arguments avoid every module-level name (an IK solver calls its
    // forward function by name); fields only each other.
    NameScope Locals(G.used()), Fields;
    for (NameScope *S : {&Locals, &Fields}) {
      S->reservePrefix("_");
      for (const char *K : PythonKeywords)
        S->reserve(K);
    }
    std::vector<std::string> Args, Outs;
    for (const auto &A : F->Args)
      Args.push_back(Locals.unique(pyIdentifier(M.str(A->Name))));
    for (const FuncOutput &O : F->Outputs)
      Outs.push_back(Fields.unique(pyIdentifier(M.str(O.Name))));
    N.Args.push_back(Args);
    N.Fields.push_back(Outs);
  }
  return N;
}

LogicalResult PythonWriter::run(FileMap &Files, std::string *PackageName) {
  PythonNames Names = getPythonNames(M);
  FnNames = Names.Functions;
  ResultFields = Names.Fields;
  ArgNamesOf = Names.Args;
  for (const std::string &F : FnNames)
    ResultTypes.push_back("_" + F + "_result");

  std::ostringstream OS;
  OS << moduleDoc() << "# Generated by ILK";
  if (!Opts.Origin.empty())
    OS << " from " << commentText(Opts.Origin);
  OS << ". Do not edit.\nimport collections as _collections\n\nfrom . import "
        "_ilk\n";
  bool AnyIK = Plan.anyIK();
  if (AnyIK)
    OS << "from . import _ilk_ik\nfrom ._ilk_ik import (CONVERGED, "
          "ITERATION_BUDGET, TIME_BUDGET, SINGULAR,\n    INVALID_INPUT, "
          "IKPosConfig, IKPosDebug, IKVelDebug, status_name)\n";
  const unsigned Dofs = Plan.getNumDofs();
  OS << "\n#: The number of joint coordinates.\nDOFS = " << Dofs
     << "\n#: The joint of each coordinate.\nJOINT_NAMES = (";
  for (unsigned C = 0; C < Dofs; ++C)
    OS << pyString(M.str(Plan.getCoordJoint(C).Name)) << ", ";
  OS << ")\n";
  std::vector<double> Lo, Hi;
  for (unsigned C = 0; C < Dofs; ++C) {
    const Joint &J = Plan.getCoordJoint(C);
    Lo.push_back(J.HasLimits ? J.Lower : -INFINITY);
    Hi.push_back(J.HasLimits ? J.Upper : INFINITY);
  }
  OS << "#: Position limits of each coordinate (infinite: none).\n"
        "LOWER_LIMITS = tuple("
     << pyList(Lo) << ")\nUPPER_LIMITS = tuple(" << pyList(Hi) << ")\n";
  std::vector<double> Vel, Eff;
  for (unsigned C = 0; C < Dofs; ++C) {
    const Joint &J = Plan.getCoordJoint(C);
    Vel.push_back(J.MaxVelocity != 0.0 ? J.MaxVelocity : INFINITY);
    Eff.push_back(J.MaxEffort != 0.0 ? J.MaxEffort : INFINITY);
  }
  OS << "#: Speed (rad/s or m/s) and effort (N m or N) limits of each "
        "coordinate\n#: (infinite: none given).\nVELOCITY_LIMITS = tuple("
     << pyList(Vel) << ")\nEFFORT_LIMITS = tuple(" << pyList(Eff) << ")\n";
  // The result types of solvers with several outputs.
  for (const SolverPlan &S : Plan.solvers()) {
    size_t I = Plan.indexOf(S.F);
    if (S.F->Outputs.size() < 2)
      continue;
    OS << ResultTypes[I] << " = _collections.namedtuple("
       << pyString(FnNames[I] + "_result") << ", (";
    for (const std::string &N : ResultFields[I])
      OS << pyString(N) << ", ";
    OS << "))\n";
  }
  for (const SolverPlan &S : Plan.solvers())
    writeFunction(S, OS);
  // The joint of each Jacobian column, as a function attribute.
  bool Columns = false;
  for (const SolverPlan &S : Plan.solvers()) {
    size_t I = Plan.indexOf(S.F);
    std::string Map;
    for (size_t K = 0; K < S.F->Outputs.size(); ++K) {
      const Type &T = S.F->Outputs[K].Ty;
      if (!T.isJac() || T.N == 0)
        continue;
      Map += (Map.empty() ? "" : ", ") + pyString(ResultFields[I][K]) + ": (";
      for (const std::string &C : Plan.jacobianColumns(T))
        Map += pyString(C) + ", ";
      Map += ")";
    }
    if (Map.empty())
      continue;
    if (!Columns)
      OS << "\n\n#: <solver>.columns: the joint of each column of its "
            "Jacobians, by output.";
    Columns = true;
    OS << "\n" << FnNames[I] << ".columns = {" << Map << "}";
  }
  if (Columns)
    OS << "\n";
  OS << "\n\n__all__ = [";
  for (const std::string &N : FnNames)
    OS << pyString(N) << ", ";
  OS << "\"DOFS\", \"JOINT_NAMES\", \"LOWER_LIMITS\", \"UPPER_LIMITS\", "
        "\"VELOCITY_LIMITS\",\n    \"EFFORT_LIMITS\"";
  if (AnyIK)
    OS << ", \"CONVERGED\", \"ITERATION_BUDGET\", \"TIME_BUDGET\", "
          "\"SINGULAR\",\n    \"INVALID_INPUT\", \"IKPosConfig\", "
          "\"IKPosDebug\", \"IKVelDebug\", \"status_name\"";
  OS << "]\n";
  Files["__init__.py"] = OS.str();
  for (auto &RF : getPythonRuntimeFiles(AnyIK))
    Files[RF.first] = RF.second;
  if (PackageName)
    *PackageName =
        Opts.Namespace.empty() ? cppIdentifier(M.str(M.Name)) : Opts.Namespace;
  return success();
}

LogicalResult ilk::emitPythonPackage(const Module &M, DiagEngine &Diags,
                                     const CodeGenOptions &Opts, FileMap &Files,
                                     std::string *PackageName) {
  // The array code has no geometric runtime: the driver lowers the module
  // to scalars first (Targets.def, ScalarIR).
  for (const auto &F : M.Functions)
    for (const auto &O : F->Body)
      if (hasProp(O->Kind, Geometric)) {
        Diags.error(O->Loc)
            << "the Python back end takes a module lowered to scalars: run "
               "lower-to-scalar first (ilkc and ilk-translate do)";
        return failure();
      }
  return PythonWriter(M, Opts).run(Files, PackageName);
}
