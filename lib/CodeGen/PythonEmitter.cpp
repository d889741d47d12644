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
#include "ilk/CodeGen/PythonEmitter.h"
#include "ilk/CodeGen/CppNames.h"
#include "ilk/CodeGen/EmissionPlan.h"
#include "ilk/IR/IK.h"
#include "ilk/IR/Parser.h"
#include "ilk/IR/Printer.h"
#include "ilk/Passes/Pass.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/Escape.h"
#include "ilk/Support/PtrMap.h"

#include <cmath>
#include <set>
#include <sstream>

using namespace ilk;

namespace {
struct Embedded {
  const char *Name;
  const char *Text;
};
const Embedded RuntimeTable[] = {
#include "PythonRuntime.inc"
};
} // namespace

std::vector<std::pair<std::string, std::string>>
ilk::getPythonRuntimeFiles(bool WithIK) {
  std::vector<std::pair<std::string, std::string>> Files;
  for (const Embedded &E : RuntimeTable)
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
static const char *const ModuleNames[] = {
    "DOFS",       "JOINT_NAMES",  "LOWER_LIMITS", "UPPER_LIMITS",
    "IKPosConfig", "IKPosDebug", "IKVelDebug",   "status_name",
    "cfg",        "debug"};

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

/// The trailing shape of a value of type \p T in the generated API.
static std::vector<unsigned> shapeOf(const Type &T) {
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
    return {6};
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

static std::string shapeText(const std::vector<unsigned> &S) {
  std::string Out = "(...";
  for (unsigned D : S)
    Out += ", " + std::to_string(D);
  return Out + ")";
}

static const LayoutWords PyLayout = {" (4x4 homogeneous matrix)",
                                     " [angular; linear]",
                                     ", rows [angular; linear])"};

namespace {

/// One element of a value: a Python expression, or a constant known here.
struct Elem {
  std::string Text;
  bool IsConst = false;
  double C = 0;
  static Elem constant(double V) {
    Elem E;
    E.IsConst = true;
    E.C = V;
    E.Text = pyDouble(V);
    if (std::signbit(V) && !std::isnan(V))
      E.Text = "(" + E.Text + ")";
    return E;
  }
};

/// A value: its elements, or (an argument, an IK result) a whole array
/// whose elements are read when first needed.
struct PyVal {
  std::vector<Elem> E;
  std::string Whole;
};

class PythonWriter {
public:
  PythonWriter(const Module &M, DiagEngine &Diags, const CodeGenOptions &Opts)
      : M(M), Diags(Diags), Opts(Opts), Plan(M) {}
  LogicalResult run(FileMap &Files, std::string *PackageName);

private:
  void writeFunction(const SolverPlan &S, std::ostream &OS);
  std::string describeArg(const Value &A) const;
  std::string moduleDoc() const;

  const Module &M;
  DiagEngine &Diags;
  const CodeGenOptions &Opts;
  ModulePlan Plan;
  std::string Package;
  std::vector<std::string> FnNames; ///< per Plan.solvers()
  std::vector<std::string> ResultTypes;
  std::vector<std::vector<std::string>> ResultFields;
  std::set<std::string> Globals;
};

/// The body of one generated function.
class BodyWriter {
public:
  BodyWriter(const Module &M, const ModulePlan &Plan,
             const Function &F, const std::vector<std::string> &FnNames,
             const std::vector<std::string> &ArgNames, std::ostream &OS)
      : M(M), Plan(Plan), F(F), FnNames(FnNames), ArgNames(ArgNames), OS(OS) {}
  /// Writes the statements; returns the output expressions.
  std::vector<std::string> run();
  bool UsesPosIK = false;

private:
  const std::vector<Elem> &elems(const Value *V);
  /// The value as an array of the batch shape.
  std::string whole(const Value *V);
  std::string local(const std::string &Expr) {
    std::string N = "_t" + std::to_string(Next++);
    OS << "    " << N << " = " << Expr << "\n";
    return N;
  }
  Elem localElem(const std::string &Expr) {
    Elem E;
    E.Text = local(Expr);
    return E;
  }
  /// A non-constant operand for a call that takes arrays only.
  std::string arrayOf(const Elem &E) {
    return E.IsConst ? "(_z + " + E.Text + ")" : E.Text;
  }
  void op(const Op &O);
  void ikOp(const Op &O);

  const Module &M;
  const ModulePlan &Plan;
  const Function &F;
  const std::vector<std::string> &FnNames;
  const std::vector<std::string> &ArgNames;
  std::ostream &OS;
  PtrMap<Value, PyVal> Vals;
  unsigned Next = 0;
};

} // namespace

const std::vector<Elem> &BodyWriter::elems(const Value *V) {
  PyVal &P = Vals[V];
  if (P.E.empty() && !P.Whole.empty()) {
    // Read once, contiguous (_ilk.elements).
    std::vector<unsigned> Shape = shapeOf(V->Ty);
    std::string L = local("_ilk.elements(_xp, " + P.Whole + ", " +
                          std::to_string(Shape.size()) + ")");
    unsigned N = V->Ty.isPose() ? 16 : 1;
    if (!V->Ty.isPose())
      for (unsigned D : Shape)
        N *= D;
    for (unsigned I = 0; I < N; ++I) {
      if (V->Ty.isPose() && I >= 12)
        break; // the bottom row is not an element of a pose
      Elem E;
      E.Text = L + "[" + std::to_string(I) + "]";
      P.E.push_back(E);
    }
  }
  return P.E;
}

std::string BodyWriter::whole(const Value *V) {
  PyVal &P = Vals[V];
  if (!P.Whole.empty())
    return P.Whole;
  std::string List = "[";
  const std::vector<Elem> &E = P.E;
  for (size_t I = 0; I < E.size(); ++I)
    List += (I ? ", " : "") + E[I].Text;
  List += "]";
  std::string Expr =
      V->Ty.isPose()
          ? "_ilk.pose(_xp, " + List + ", _z)"
          : "_ilk.assemble(_xp, " + List + ", _z, " +
                shapeTuple(shapeOf(V->Ty)) + ")";
  P.Whole = local(Expr);
  return P.Whole;
}

void BodyWriter::op(const Op &O) {
  auto A = [&](unsigned I) -> const Elem & {
    return elems(O.Operands[I])[0];
  };
  auto Set = [&](Elem E) { Vals[&O.Result].E = {std::move(E)}; };
  auto Binary = [&](const char *Sym, double (*Fold)(double, double)) {
    const Elem &X = A(0), &Y = A(1);
    if (X.IsConst && Y.IsConst)
      return Set(Elem::constant(Fold(X.C, Y.C)));
    Set(localElem(X.Text + " " + Sym + " " + Y.Text));
  };
  auto Call = [&](const char *Fn, double (*Fold)(double)) {
    const Elem &X = A(0);
    if (X.IsConst)
      return Set(Elem::constant(Fold(X.C)));
    Set(localElem(std::string("_xp.") + Fn + "(" + X.Text + ")"));
  };
  auto Part = [&](unsigned Begin, unsigned N) {
    const std::vector<Elem> &Src = elems(O.Operands[0]);
    Vals[&O.Result].E.assign(Src.begin() + Begin, Src.begin() + Begin + N);
  };
  switch (O.Kind) {
  case OpKind::Const: {
    std::vector<Elem> E;
    for (double V : O.Nums)
      E.push_back(Elem::constant(V));
    Vals[&O.Result].E = E;
    return;
  }
  case OpKind::Add:
    return Binary("+", [](double X, double Y) { return X + Y; });
  case OpKind::Sub:
    return Binary("-", [](double X, double Y) { return X - Y; });
  case OpKind::Mul:
    return Binary("*", [](double X, double Y) { return X * Y; });
  case OpKind::Div:
    return Binary("/", [](double X, double Y) { return X / Y; });
  case OpKind::Neg:
    if (A(0).IsConst)
      return Set(Elem::constant(-A(0).C));
    return Set(localElem("-" + A(0).Text));
  case OpKind::Sin:
    return Call("sin", [](double X) { return std::sin(X); });
  case OpKind::Cos:
    return Call("cos", [](double X) { return std::cos(X); });
  case OpKind::Sqrt:
    return Call("sqrt", [](double X) { return std::sqrt(X); });
  case OpKind::Atan2: {
    const Elem &Y = A(0), &X = A(1);
    if (Y.IsConst && X.IsConst)
      return Set(Elem::constant(std::atan2(Y.C, X.C)));
    return Set(
        localElem("_xp.arctan2(" + arrayOf(Y) + ", " + arrayOf(X) + ")"));
  }
  case OpKind::JStateGet:
  case OpKind::Vec3Get:
    return Part(O.getIndex(), 1);
  case OpKind::Rot3Get:
    return Part(O.getRow() * 3 + O.getColumn(), 1);
  case OpKind::TwistAng:
  case OpKind::AccelAng:
    return Part(0, 3);
  case OpKind::TwistLin:
  case OpKind::AccelLin:
    return Part(3, 3);
  case OpKind::PoseRot:
  case OpKind::PosePos: {
    const std::vector<Elem> &P = elems(O.Operands[0]);
    std::vector<Elem> E;
    for (unsigned R = 0; R < 3; ++R)
      if (O.Kind == OpKind::PosePos)
        E.push_back(P[R * 4 + 3]);
      else
        for (unsigned C = 0; C < 3; ++C)
          E.push_back(P[R * 4 + C]);
    Vals[&O.Result].E = E;
    return;
  }
  case OpKind::JacGet: {
    const std::vector<Elem> &J = elems(O.Operands[0]);
    unsigned N = O.Operands[0]->Ty.N;
    std::vector<Elem> E;
    for (unsigned R = 0; R < 6; ++R)
      E.push_back(J[R * N + O.getIndex()]);
    Vals[&O.Result].E = E;
    return;
  }
  case OpKind::PoseMake: {
    std::vector<Elem> Rot = elems(O.Operands[0]), Pos = elems(O.Operands[1]);
    std::vector<Elem> E;
    for (unsigned R = 0; R < 3; ++R) {
      for (unsigned C = 0; C < 3; ++C)
        E.push_back(Rot[R * 3 + C]);
      E.push_back(Pos[R]);
    }
    Vals[&O.Result].E = E;
    return;
  }
  case OpKind::JacMake: {
    std::vector<Elem> E;
    for (unsigned R = 0; R < 6; ++R)
      for (const Value *Col : O.Operands)
        E.push_back(elems(Col)[R]);
    Vals[&O.Result].E = E;
    return;
  }
  case OpKind::Vec3Make:
  case OpKind::Rot3Make:
  case OpKind::JStateMake:
  case OpKind::TwistMake:
  case OpKind::AccelMake: {
    std::vector<Elem> E;
    for (const Value *V : O.Operands)
      for (const Elem &X : elems(V))
        E.push_back(X);
    Vals[&O.Result].E = E;
    return;
  }
  ILK_IK_OP_CASES:
    return ikOp(O);
  default:
    ilk_unreachable("a geometric op after lower-to-scalar");
  }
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
  const IKSpace Space = getIKSpace(O.Kind);
  const char *SpaceName = Space == IKSpace::Linear    ? "'linear'"
                          : Space == IKSpace::Angular ? "'angular'"
                                                      : "'pose'";
  std::string Coords = "[";
  for (size_t I = 0; I < Info.Coords.size(); ++I)
    Coords += (I ? ", " : "") + std::to_string(Info.Coords[I]);
  Coords += "]";
  const std::string FK = FnNames[Plan.indexOf(Info.FK)];
  const std::string Flat = "_ilk.flat(_xp, ";
  std::string Q = local(Flat + whole(O.Operands[0]) + ", _b, (" +
                        std::to_string(N) + ",))");
  const std::vector<Elem> &T = elems(O.Operands[1]);
  auto Vec = [&](std::vector<Elem> E, const std::vector<unsigned> &Shape) {
    std::string List = "[";
    for (size_t I = 0; I < E.size(); ++I)
      List += (I ? ", " : "") + E[I].Text;
    return local(Flat + "_ilk.assemble(_xp, " + List + "], _z, " +
                 shapeTuple(Shape) + "), _b, " + shapeTuple(Shape) + ")");
  };
  std::string R;
  if (!isPositionIK(O.Kind)) {
    // The twist [angular; linear] the runtime reads the requested half of.
    std::vector<Elem> V(6, Elem::constant(0));
    for (unsigned I = 0; I < T.size(); ++I)
      V[(Space == IKSpace::Linear ? 3 : 0) + I] = T[I];
    std::string Tw = Vec(V, {6});
    std::string J = local(FK + "(" + Q + ")[" + std::to_string(Info.JacOut) +
                          "]");
    R = local("_ilk_ik.ik_vel(_xp, " + J + ", " + SpaceName + ", " + Tw +
              ", " + Coords + ", " + std::to_string(N) + ", debug)");
    std::string Qd = local(R + "[0]");
    OS << "    _dbg = _ilk.unflat_debug(" << R << "[1], _b)\n";
    Vals[&O.Result].Whole = local("_ilk.unflat(" + Qd + ", _b)");
    return;
  }
  UsesPosIK = true;
  std::vector<Elem> P(3, Elem::constant(0)), Rot(9, Elem::constant(0));
  Rot[0] = Rot[4] = Rot[8] = Elem::constant(1);
  if (Space == IKSpace::Linear)
    P = T;
  else if (Space == IKSpace::Angular)
    Rot = T;
  else
    for (unsigned Row = 0; Row < 3; ++Row) {
      for (unsigned C = 0; C < 3; ++C)
        Rot[Row * 3 + C] = T[Row * 4 + C];
      P[Row] = T[Row * 4 + 3];
    }
  std::string PD = Vec(P, {3}), RD = Vec(Rot, {3, 3});
  std::vector<double> Lo, Hi;
  getCoordLimits(M, Info.Coords, Lo, Hi);
  OS << "    def _fk(_q):\n        _r = " << FK << "(_q)\n        return _r["
     << Info.PoseOut << "], _r[" << Info.JacOut << "]\n";
  R = local("_ilk_ik.ik_pos(_xp, _fk, " + std::string(SpaceName) + ", " + PD +
            ", " + RD + ", " + Q + ", " + Coords + ", " + pyList(Lo) + ", " +
            pyList(Hi) + ", cfg if cfg is not None else _ilk_ik.IKPosConfig())");
  OS << "    _dbg = _ilk.unflat_debug(" << R << "[1], _b)\n";
  Vals[&O.Result].Whole = local("_ilk.unflat(" + R + "[0], _b)");
}

std::vector<std::string> BodyWriter::run() {
  for (size_t I = 0; I < F.Args.size(); ++I)
    Vals[F.Args[I].get()].Whole = ArgNames[I];
  // Liveness: what the return reads, transitively.
  PtrSet<Op> Live;
  PtrSet<Value> Used;
  for (size_t I = F.Body.size(); I-- > 0;) {
    const Op &O = *F.Body[I];
    if (O.hasResult() && !Used.count(&O.Result))
      continue;
    Live.insert(&O);
    for (const Value *V : O.Operands)
      Used.insert(V);
  }
  std::vector<std::string> Outs;
  for (const auto &O : F.Body) {
    if (!Live.count(O.get()))
      continue;
    if (O->Kind != OpKind::Return) {
      op(*O);
      continue;
    }
    for (const Value *V : O->Operands)
      Outs.push_back(whole(V));
  }
  return Outs;
}

std::string PythonWriter::describeArg(const Value &A) const {
  if (A.Ty.isJState())
    return "joint state (" + std::to_string(A.Ty.N) + " coordinates)";
  return describeValue(M, Plan.getFrameGraph(), A.Ty, PyLayout);
}

void PythonWriter::writeFunction(const SolverPlan &S, std::ostream &OS) {
  const Function &F = *S.F;
  size_t Index = Plan.indexOf(&F);
  NameScope Locals(Globals);
  Locals.reservePrefix("_");
  for (const char *K : PythonKeywords)
    Locals.reserve(K);
  std::vector<std::string> ArgNames;
  for (const auto &A : F.Args)
    ArgNames.push_back(Locals.unique(cppIdentifier(M.str(A->Name))));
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
  if (VelIK)
    OS << (ArgNames.empty() && !PosIK ? "" : ", ") << "debug=False";
  OS << "):\n    \"\"\"";
  if (S.HasIKForm)
    OS << "IK solver: " << pythonStringText(describeIKResult(M, S.Form))
       << ".\n";
  else
    OS << "Solver " << pythonStringText(M.str(F.Name)) << ".\n";
  OS << "\n    Arguments (NumPy arrays or PyTorch tensors, any leading shape "
        "...):\n";
  for (size_t I = 0; I < F.Args.size(); ++I)
    OS << "      " << ArgNames[I] << ": " << shapeText(shapeOf(F.Args[I]->Ty))
       << ", " << pythonStringText(describeArg(*F.Args[I])) << "\n";
  if (PosIK)
    OS << "      cfg: IKPosConfig, the solver's settings (docs/IK.md); "
          "None: the defaults\n";
  if (VelIK)
    OS << "      debug: also return an IKVelDebug\n";
  OS << "\n    Returns";
  if (F.Outputs.size() > 1)
    OS << " a named tuple (" << FnNames[Index] << "_result)";
  OS << ", arrays of the arguments' kind, dtype and device:\n";
  for (size_t K = 0; K < F.Outputs.size(); ++K) {
    const Type &T = F.Outputs[K].Ty;
    std::string D = T.isJState() && S.HasIKForm
                        ? describeIKResult(M, S.Form)
                        : describeValue(M, Plan.getFrameGraph(), T, PyLayout);
    OS << "      " << ResultFields[Index][K] << ": " << shapeText(shapeOf(T))
       << ", " << pythonStringText(D) << "\n";
  }
  if (PosIK)
    OS << "    and an IKPosDebug of arrays of the leading shape (status, "
          "iterations, errors).\n";
  if (VelIK)
    OS << "    With debug=True, also an IKVelDebug.\n";
  OS << "    \"\"\"\n";

  OS << "    _xp, (";
  for (const std::string &A : ArgNames)
    OS << A << ", ";
  OS << "), _b, _z = _ilk.arguments(" << pyString(FnNames[Index]) << ", (";
  for (size_t I = 0; I < F.Args.size(); ++I)
    OS << "(" << pyString(ArgNames[I]) << ", " << ArgNames[I] << ", "
       << shapeTuple(shapeOf(F.Args[I]->Ty)) << "), ";
  OS << "))\n";
  BodyWriter BW(M, Plan, F, FnNames, ArgNames, OS);
  std::vector<std::string> Outs = BW.run();
  std::string Result;
  for (size_t K = 0; K < Outs.size(); ++K)
    Result += (K ? ", " : "") + Outs[K];
  if (F.Outputs.size() > 1)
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

LogicalResult PythonWriter::run(FileMap &Files, std::string *PackageName) {
  Package =
      Opts.Namespace.empty() ? cppIdentifier(M.str(M.Name)) : Opts.Namespace;
  NameScope G;
  G.reservePrefix("_");
  for (const char *K : PythonKeywords)
    G.reserve(K);
  for (const char *N : ModuleNames)
    G.reserve(N);
  for (const SolverPlan &S : Plan.solvers())
    FnNames.push_back(G.unique(cppIdentifier(M.str(S.F->Name))));
  for (const SolverPlan &S : Plan.solvers()) {
    size_t I = Plan.indexOf(S.F);
    std::string T = "_" + FnNames[I] + "_result";
    NameScope Fields;
    Fields.reservePrefix("_");
    for (const char *K : PythonKeywords)
      Fields.reserve(K);
    std::vector<std::string> FieldNames;
    for (const FuncOutput &O : S.F->Outputs)
      FieldNames.push_back(Fields.unique(cppIdentifier(M.str(O.Name))));
    ResultTypes.push_back(T);
    ResultFields.push_back(FieldNames);
  }
  Globals = G.used();

  std::ostringstream OS;
  OS << moduleDoc() << "# Generated by ILK";
  if (!Opts.Origin.empty())
    OS << " from " << commentText(Opts.Origin);
  OS << ". Do not edit.\nimport collections as _collections\n\nfrom . import "
        "_ilk\n";
  bool AnyIK = Plan.anyIK();
  if (AnyIK)
    OS << "from . import _ilk_ik\nfrom ._ilk_ik import IKPosConfig, "
          "IKPosDebug, IKVelDebug, status_name\n";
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
  OS << "\n\n__all__ = [";
  for (const std::string &N : FnNames)
    OS << pyString(N) << ", ";
  OS << "\"DOFS\", \"JOINT_NAMES\", \"LOWER_LIMITS\", \"UPPER_LIMITS\"";
  if (AnyIK)
    OS << ", \"IKPosConfig\", \"IKPosDebug\", \"IKVelDebug\", \"status_name\"";
  OS << "]\n";
  Files["__init__.py"] = OS.str();
  for (auto &RF : getPythonRuntimeFiles(AnyIK))
    Files[RF.first] = RF.second;
  if (PackageName)
    *PackageName = Package;
  (void)Diags;
  return success();
}

/// Whether some op of \p M is geometric (the module was not lowered).
static bool needsLowering(const Module &M) {
  for (const auto &F : M.Functions)
    for (const auto &O : F->Body)
      if (hasProp(O->Kind, Geometric))
        return true;
  return false;
}

LogicalResult ilk::emitPythonPackage(const Module &M, DiagEngine &Diags,
                                     const CodeGenOptions &Opts,
                                     FileMap &Files,
                                     std::string *PackageName) {
  if (!needsLowering(M))
    return PythonWriter(M, Diags, Opts).run(Files, PackageName);
  // The array code has no geometric runtime: a copy of the module is
  // lowered to scalars (and nothing else, at -O0).
  SourceMgr &SM = Diags.getSourceMgr();
  uint32_t Id = SM.addBuffer("<lowered for python>", printModuleToString(M, SM));
  std::unique_ptr<Module> Copy = parseModule(SM, Diags, M.getSymbols(), Id);
  if (!Copy)
    return failure();
  PassManager PM;
  PM.setVerifyEach(false);
  PM.add("lower-to-scalar");
  PM.add("dce");
  if (failed(PM.run(*Copy, Diags)))
    return failure();
  return PythonWriter(*Copy, Diags, Opts).run(Files, PackageName);
}
