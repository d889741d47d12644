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

/// A scalar of the lowered program over the batch: a constant, an element
/// of an array (`_t0[3]`), or arithmetic on other scalars. Scalars used
/// once are written inline into their user (NumPy then reuses the
/// temporaries' memory); the others become locals, deleted after their
/// last use, so that only the frontier of the program is alive at a time.
struct Node {
  enum Kind { Const, Leaf, Neg, Binary, Call } K = Const;
  double C = 0;
  std::string Text; ///< Leaf: the expression; Binary: operator; Call: name
  std::vector<unsigned> Args;
  unsigned Uses = 0, Left = 0;
  unsigned Depth = 0; ///< of its expression, when written inline
  std::string Name;   ///< of its local, once written
};

/// A statement: text and, between it, references to scalars.
struct Part {
  std::string Text;
  int Node = -1;
};
using Stmt = std::vector<Part>;

/// A value: its scalars, or (an argument, an IK result) a whole array whose
/// elements are read when first needed.
struct PyVal {
  std::vector<unsigned> E;
  std::string Whole;
};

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

/// The body of one generated function.
class BodyWriter {
public:
  BodyWriter(const Module &M, const ModulePlan &Plan, const Function &F,
             const std::vector<std::string> &FnNames,
             const std::vector<std::string> &ArgNames, std::ostream &OS)
      : M(M), Plan(Plan), F(F), FnNames(FnNames), ArgNames(ArgNames), OS(OS) {}
  /// Writes the statements; returns the output expressions.
  std::vector<std::string> run();
  /// The body of a forward solver (_ilk.blocked): outputs into _o.
  bool Blocked = false;
  /// The function has position IK: its velocity IK reports no diagnostics.
  bool HasPosIK = false;

private:
  const std::vector<unsigned> &elems(const Value *V);
  /// A local holding the value as an array of the batch shape; when
  /// assembled here for output \p Out of a blocked body, written into
  /// _o[Out].
  std::string whole(const Value *V, int Out = -1);
  /// A local holding the array of type \p T of scalars \p E (into
  /// _o[Out] when Out >= 0).
  std::string assemble(const std::vector<unsigned> &E, const Type &T, int Out);
  std::string fresh() { return "_t" + std::to_string(Next++); }
  /// The comparison `x < y` (a boolean array).
  unsigned less(unsigned X, unsigned Y) {
    Node N;
    N.K = Node::Binary;
    N.Text = "<";
    N.Args = {X, Y};
    return node(N);
  }
  unsigned node(Node N) {
    for (unsigned A : N.Args)
      ++Nodes[A].Uses;
    Nodes.push_back(std::move(N));
    return unsigned(Nodes.size() - 1);
  }
  unsigned constant(double V) {
    Node N;
    N.C = V;
    return node(N);
  }
  /// Appends statement `<Name> = <Parts>` (no name: the parts alone).
  void stmt(const std::string &Name, Stmt Parts) {
    if (!Name.empty())
      Parts.insert(Parts.begin(), Part{Name + " = "});
    for (const Part &P : Parts)
      if (P.Node >= 0)
        ++Nodes[P.Node].Uses;
    Stmts.push_back(std::move(Parts));
  }
  /// "[a, b, ...]" of scalars \p E, as parts.
  Stmt list(const std::vector<unsigned> &E);
  void op(const Op &O);
  void ikOp(const Op &O);

  // Emission.
  std::string ref(unsigned N, std::vector<std::string> &Dead);
  std::string expr(unsigned N, std::vector<std::string> &Dead, unsigned &Depth);
  void emit(const std::string &Line, std::vector<std::string> &Dead);

  const Module &M;
  const ModulePlan &Plan;
  const Function &F;
  const std::vector<std::string> &FnNames;
  const std::vector<std::string> &ArgNames;
  std::ostream &OS;
  PtrMap<Value, PyVal> Vals;
  std::vector<Node> Nodes;
  std::vector<Stmt> Stmts;
  unsigned Next = 0;
};

} // namespace

/// Inline expressions deeper than this become locals (Python's parser
/// limits nesting).
static const unsigned MaxInlineDepth = 24;

static std::string constText(double V) {
  std::string T = pyDouble(V);
  return std::signbit(V) && !std::isnan(V) ? "(" + T + ")" : T;
}

Stmt BodyWriter::list(const std::vector<unsigned> &E) {
  Stmt S{{"["}};
  for (size_t I = 0; I < E.size(); ++I) {
    if (I)
      S.push_back({", "});
    S.push_back({"", int(E[I])});
  }
  S.push_back({"]"});
  return S;
}

const std::vector<unsigned> &BodyWriter::elems(const Value *V) {
  PyVal &P = Vals[V];
  if (P.E.empty() && !P.Whole.empty()) {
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
    for (unsigned I = 0; I < N; ++I) {
      Node E;
      E.K = Node::Leaf;
      E.Text = L + "[" + std::to_string(I) + "]";
      P.E.push_back(node(E));
    }
  }
  return P.E;
}

std::string BodyWriter::whole(const Value *V, int Out) {
  PyVal &P = Vals[V];
  if (P.Whole.empty())
    P.Whole = assemble(P.E, V->Ty, Out);
  return P.Whole;
}

std::string BodyWriter::assemble(const std::vector<unsigned> &E, const Type &T,
                                 int Out) {
  Stmt S{{T.isPose() ? "_ilk.pose(_xp, " : "_ilk.assemble(_xp, "}};
  for (Part &X : list(E))
    S.push_back(X);
  std::string Dest = Out < 0 ? "" : ", _o[" + std::to_string(Out) + "]";
  S.push_back({T.isPose()
                   ? ", _z" + Dest + ")"
                   : ", _z, " + shapeTuple(pythonShape(T)) + Dest + ")"});
  std::string Name = fresh();
  stmt(Name, S);
  return Name;
}

void BodyWriter::op(const Op &O) {
  auto A = [&](unsigned I) { return elems(O.Operands[I])[0]; };
  auto Set = [&](unsigned N) { Vals[&O.Result].E = {N}; };
  auto IsConst = [&](unsigned N) { return Nodes[N].K == Node::Const; };
  auto Binary = [&](const char *Sym, double (*Fold)(double, double)) {
    unsigned X = A(0), Y = A(1);
    if (IsConst(X) && IsConst(Y))
      return Set(constant(Fold(Nodes[X].C, Nodes[Y].C)));
    Node N;
    N.K = Node::Binary;
    N.Text = Sym;
    N.Args = {X, Y};
    Set(node(N));
  };
  auto Call = [&](const char *Fn, double (*Fold)(double)) {
    unsigned X = A(0);
    if (IsConst(X))
      return Set(constant(Fold(Nodes[X].C)));
    Node N;
    N.K = Node::Call;
    N.Text = Fn;
    N.Args = {X};
    Set(node(N));
  };
  std::vector<unsigned> Moved;
  if (structuralElements<unsigned>(
          O, [&](const Value *V) { return elems(V); }, Moved)) {
    Vals[&O.Result].E = Moved;
    return;
  }
  switch (O.Kind) {
  case OpKind::Const: {
    std::vector<unsigned> E;
    for (double V : O.Nums)
      E.push_back(constant(V));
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
  case OpKind::Neg: {
    unsigned X = A(0);
    if (IsConst(X))
      return Set(constant(-Nodes[X].C));
    Node N;
    N.K = Node::Neg;
    N.Args = {X};
    return Set(node(N));
  }
  case OpKind::Sin:
    return Call("sin", [](double X) { return std::sin(X); });
  case OpKind::Cos:
    return Call("cos", [](double X) { return std::cos(X); });
  case OpKind::Sqrt:
    return Call("sqrt", [](double X) { return std::sqrt(X); });
  case OpKind::Acos:
    return Call("arccos", [](double X) { return std::acos(X); });
  case OpKind::Floor:
    return Call("floor", [](double X) { return std::floor(X); });
  case OpKind::Lt: {
    // A float array, so that arithmetic and outputs keep float64; a select
    // tests the comparison itself.
    unsigned X = A(0), Y = A(1);
    if (IsConst(X) && IsConst(Y))
      return Set(constant(Nodes[X].C < Nodes[Y].C ? 1.0 : 0.0));
    Node Z;
    Z.K = Node::Leaf;
    Z.Text = "_z";
    Node N;
    N.K = Node::Binary;
    N.Text = "+";
    N.Args = {node(Z), less(X, Y)};
    return Set(node(N));
  }
  case OpKind::Select: {
    unsigned C = A(0);
    if (IsConst(C))
      return Set(Nodes[C].C != 0.0 ? A(1) : A(2));
    const Op *Def = O.Operands[0]->Def;
    unsigned Cond;
    if (Def && Def->Kind == OpKind::Lt) {
      Cond = less(elems(Def->Operands[0])[0], elems(Def->Operands[1])[0]);
    } else {
      Node Ne;
      Ne.K = Node::Binary;
      Ne.Text = "!=";
      Ne.Args = {C, constant(0.0)};
      Cond = node(Ne);
    }
    Node N;
    N.K = Node::Call;
    N.Text = "where";
    N.Args = {Cond, A(1), A(2)};
    return Set(node(N));
  }
  case OpKind::Atan2: {
    unsigned Y = A(0), X = A(1);
    if (IsConst(Y) && IsConst(X))
      return Set(constant(std::atan2(Nodes[Y].C, Nodes[X].C)));
    Node N;
    N.K = Node::Call;
    N.Text = "arctan2";
    N.Args = {Y, X};
    return Set(node(N));
  }
  ILK_IK_OP_CASES:
    return ikOp(O);
  ILK_MOVE_OP_CASES:
    ilk_unreachable("a make or get op structuralElements did not take");
  ILK_GEOMETRIC_OP_CASES:
    ilk_unreachable("a geometric op after lower-to-scalar");
  case OpKind::Return:
    ilk_unreachable("the return op is written with the outputs");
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
  // The runtime takes (B, ...) arrays: the batch flattened.
  std::string Q = fresh();
  stmt(Q, {{"_ilk.flat(_xp, " + whole(O.Operands[0]) + ", _b, (" +
            std::to_string(N) + ",))"}});
  const std::vector<unsigned> T = elems(O.Operands[1]);
  auto Flat = [&](const std::vector<unsigned> &E,
                  const std::vector<unsigned> &Shape) {
    Stmt S{{"_ilk.flat(_xp, _ilk.assemble(_xp, "}};
    for (Part &X : list(E))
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
    std::vector<unsigned> V(6, constant(0));
    for (unsigned I = 0; I < T.size(); ++I)
      V[(Space == IKSpace::Linear ? 3 : 0) + I] = T[I];
    std::string Tw = Flat(V, {6});
    std::string J = fresh();
    stmt(J, {{FK + "(" + Q + ")[" + std::to_string(Info.JacOut) + "]"}});
    stmt(R, {{"_ilk_ik.ik_vel(_xp, " + J + ", " + SpaceName + ", " + Tw + ", " +
              Coords + ", " + std::to_string(N) + ", " +
              (HasPosIK ? "False" : "debug") + ")"}});
  } else {
    std::vector<unsigned> P(3, constant(0)), Rot(9, constant(0));
    Rot[0] = Rot[4] = Rot[8] = constant(1);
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
    std::string PD = Flat(P, {3}), RD = Flat(Rot, {3, 3});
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

std::string BodyWriter::expr(unsigned I, std::vector<std::string> &Dead,
                             unsigned &Depth) {
  const Node &N = Nodes[I];
  std::vector<std::string> A;
  unsigned D = 0;
  for (unsigned X : N.Args) {
    unsigned DX = 0;
    std::string T;
    if (N.K == Node::Call && Nodes[X].K == Node::Const)
      T = "(_z + " + constText(Nodes[X].C) + ")"; // calls take arrays only
    else
      T = ref(X, Dead);
    const Node &C = Nodes[X];
    bool Inlined = C.Name.empty() && C.K != Node::Const && C.K != Node::Leaf;
    if (Inlined && (C.K == Node::Binary || C.K == Node::Neg))
      T = "(" + T + ")";
    if (Inlined)
      DX = C.Depth;
    D = std::max(D, DX);
    A.push_back(T);
  }
  Depth = D + 1;
  switch (N.K) {
  case Node::Neg:
    return "-" + A[0];
  case Node::Binary:
    return A[0] + " " + N.Text + " " + A[1];
  case Node::Call: {
    std::string L = "_xp." + N.Text + "(" + A[0];
    for (size_t I = 1; I < A.size(); ++I)
      L += ", " + A[I];
    return L + ")";
  }
  default:
    ilk_unreachable("leaves have no expression");
  }
}

std::string BodyWriter::ref(unsigned I, std::vector<std::string> &Dead) {
  Node &N = Nodes[I];
  if (N.K == Node::Const)
    return constText(N.C);
  if (N.K == Node::Leaf)
    return N.Text;
  if (N.Name.empty()) {
    unsigned Depth = 0;
    std::string E = expr(I, Dead, Depth);
    if (N.Uses == 1 && Depth < MaxInlineDepth) {
      N.Depth = Depth;
      return E;
    }
    // Written before the statement being built, which may still read
    // what E reads: deletions wait for the end of that statement (Dead).
    N.Name = fresh();
    N.Left = N.Uses;
    OS << "    " << N.Name << " = " << E << "\n";
  }
  if (--N.Left == 0)
    Dead.push_back(N.Name);
  return N.Name;
}

void BodyWriter::emit(const std::string &Line, std::vector<std::string> &Dead) {
  OS << "    " << Line << "\n";
  if (Dead.empty())
    return;
  OS << "    del ";
  for (size_t I = 0; I < Dead.size(); ++I)
    OS << (I ? ", " : "") << Dead[I];
  OS << "\n";
  Dead.clear();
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
    for (size_t K = 0; K < O->Operands.size(); ++K) {
      const Value *V = O->Operands[K];
      int Out = Blocked ? int(K) : -1;
      // An argument returned as it is is assembled anew: of the batch's
      // shape and dtype, and not the caller's array.
      Outs.push_back(V->ArgNo >= 0 ? assemble(elems(V), V->Ty, Out)
                                   : whole(V, Out));
    }
  }
  for (const Stmt &S : Stmts) {
    std::vector<std::string> Dead;
    std::string Line;
    for (const Part &P : S)
      Line += P.Node >= 0 ? ref(unsigned(P.Node), Dead) : P.Text;
    emit(Line, Dead);
  }
  return Outs;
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
