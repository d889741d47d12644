//===- OctaveEmitter.cpp - ILK to Octave/MATLAB array code ----------------===//
//
// Every solver becomes a function file of straight-line array code: each
// scalar of the lowered program is a 1xN row, one element per
// configuration, so one statement computes it for the whole batch (the
// Python back end's printer, CodeGen/ArrayBody.h, with MATLAB's syntax).
// Arguments carry the batch in their last dimension (a joint state n x N, a
// pose 4x4xN); so do the outputs. The code uses only what MATLAB and Octave
// share: `%` comments, `~=`, `end`, single-quoted strings.
//
//===----------------------------------------------------------------------===//
#include "ilk/Target/OctaveEmitter.h"
#include "ilk/CodeGen/ArrayBody.h"
#include "ilk/CodeGen/EmbeddedFiles.h"
#include "ilk/CodeGen/EmissionPlan.h"
#include "ilk/IR/IK.h"
#include "ilk/IR/OpCases.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/Escape.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

using namespace ilk;

// MATLAB's and Octave's keywords, and the functions generated code calls:
// a solver or argument of one of these names would shadow it.
static const char *const Reserved[] = {
    // Keywords (iskeyword in MATLAB and Octave).
    "break", "case", "catch", "classdef", "continue", "do", "else", "elseif",
    "end", "end_try_catch", "end_unwind_protect", "endclassdef", "endenum",
    "endevents", "endfor", "endfunction", "endif", "endmethods", "endparfor",
    "endproperties", "endspmd", "endswitch", "endwhile", "enum", "events",
    "for", "function", "global", "if", "methods", "otherwise", "parfor",
    "persistent", "properties", "return", "spmd", "switch", "try", "until",
    "unwind_protect", "unwind_protect_cleanup", "while", "__FILE__", "__LINE__",
    // What the generated code calls or names.
    "abs", "acos", "all", "atan2", "cos", "double", "error", "floor", "ilk",
    "isfinite", "nargin", "nargout", "numel", "reshape", "sin", "size", "sqrt",
    "struct", "zeros", "ans", "pi", "eps", "Inf", "NaN", "inf", "nan", "i", "j",
    "true", "false", "varargin", "varargout"};

std::string ilk::octaveIdentifier(NameScope &Scope, const std::string &Name) {
  std::string S;
  for (char C : Name)
    S += std::isalnum((unsigned char)C) ? C : '_';
  if (S.empty() || !std::isalpha((unsigned char)S[0]))
    S = "x" + S;
  // namelengthmax is 63: room for NameScope's "_<n>" suffix.
  if (S.size() > 56)
    S.resize(56);
  return Scope.unique(S);
}

static std::string octaveDouble(double V) {
  if (std::isnan(V))
    return "NaN";
  if (std::isinf(V))
    return V > 0 ? "Inf" : "-Inf";
  return cppDouble(V);
}

/// The matrix shape of a value of type \p T per configuration (rows,
/// columns): the batch is the next dimension.
static std::pair<unsigned, unsigned> octaveShape(const Type &T) {
  if (T.isPose())
    return {4, 4};
  return {T.rows(), T.cols()};
}

static std::string shapeText(const Type &T) {
  auto [R, C] = octaveShape(T);
  return C == 1 ? std::to_string(R) + "xN"
                : std::to_string(R) + "x" + std::to_string(C) + "xN";
}

static const LayoutWords OctaveLayout = {" (4x4 homogeneous matrix)",
                                         " [angular; linear]",
                                         ", rows [angular; linear])"};

namespace {

/// The body of one function file.
class OctaveBody : public ArrayBodyWriter {
public:
  OctaveBody(const Module &M, const ModulePlan &Plan, const Function &F,
             const std::vector<std::string> &ArgNames, std::ostream &OS,
             const std::vector<std::string> &FnNames, bool HasPosIK,
             size_t NumOuts)
      : ArrayBodyWriter(M, Plan, F, ArgNames, OS, Syntax), FnNames(FnNames),
        HasPosIK(HasPosIK), NumOuts(NumOuts) {}
  /// The local functions the body calls (IK's forward callbacks).
  std::string Locals;

private:
  static const ArraySyntax Syntax;
  void readWhole(const Value *V, Val &P) override;
  std::string assemble(const std::vector<unsigned> &E, const Type &T,
                       int Out) override;
  void ikOp(const Op &O) override;
  /// `[~, ~, Name] = fk(Q)`: output \p Out of forward function \p FK.
  std::string fkOutputs(const IKInfo &Info, const std::vector<unsigned> &Want,
                        const std::vector<std::string> &Names,
                        const std::string &Q);

  const std::vector<std::string> &FnNames;
  bool HasPosIK;
  size_t NumOuts; ///< the function's outputs before its IK diagnostics
  unsigned NextFK = 0;
  std::string release(const std::vector<std::string> &) override {
    return ""; // `clear` in a function is slower than the memory it frees
  }
  /// Appends element \p I to \p S as an entry of a matrix literal: a
  /// row of the batch, parenthesized (in brackets, `a -b` is two entries).
  void entry(Stmt &S, unsigned I) {
    if (isConst(I)) {
      S.push_back({"(" + constText(Nodes[I].C) + " + ilk_z)"});
      return;
    }
    bool Leaf = Nodes[I].K == Node::Leaf;
    S.push_back({Leaf ? "" : "("});
    S.push_back({"", int(I)});
    S.push_back({Leaf ? "" : ")"});
  }
};

const ArraySyntax OctaveBody::Syntax = {
    /*Indent=*/"  ",        /*End=*/";",
    /*Mul=*/".*",
    /*Div=*/"./",           /*NotEqual=*/"~=",
    /*CallPrefix=*/"",
    /*Sin=*/"sin",          /*Cos=*/"cos",
    /*Sqrt=*/"sqrt",
    /*Acos=*/"acos",        /*Floor=*/"floor",
    /*Atan2=*/"atan2",
    /*Where=*/"ilk.select", /*Zero=*/"ilk_z",
    /*TempPrefix=*/"ilk_t",
    /*MaxInlineDepth=*/24,  /*Number=*/octaveDouble};

void OctaveBody::readWhole(const Value *V, Val &P) {
  // The elements in ILK literal order (row-major, a pose's top three
  // rows), each a 1xN row of the argument read column-major.
  auto [Rows, Cols] = octaveShape(V->Ty);
  unsigned N = V->Ty.isPose() ? 12 : Rows * Cols;
  std::string Src = P.Whole;
  if (Cols > 1) {
    Src = fresh();
    stmt(Src, {{"reshape(" + P.Whole + ", " + std::to_string(Rows * Cols) +
                ", [])"}});
  }
  unsigned Stride = V->Ty.isPose() ? 4 : Cols;
  for (unsigned I = 0; I < N; ++I) {
    unsigned R = I / Stride, C = I % Stride;
    P.E.push_back(leaf(Src + "(" + std::to_string(C * Rows + R + 1) + ", :)"));
  }
}

std::string OctaveBody::fkOutputs(const IKInfo &Info,
                                  const std::vector<unsigned> &Want,
                                  const std::vector<std::string> &Names,
                                  const std::string &Q) {
  unsigned Last = 0;
  for (unsigned W : Want)
    Last = std::max(Last, W);
  std::string L = "[";
  for (unsigned K = 0; K <= Last; ++K) {
    std::string N = "~";
    for (size_t I = 0; I < Want.size(); ++I)
      if (Want[I] == K)
        N = Names[I];
    L += (K ? ", " : "") + N;
  }
  return L + "] = " + FnNames[Plan.indexOf(Info.FK)] + "(" + Q + ")";
}

void OctaveBody::ikOp(const Op &O) {
  const IKInfo &Info = Plan.ikInfo(O);
  const unsigned N = O.getType().N;
  const char *SpaceName = ikSpaceLiteral(O);
  std::string Coords = "[";
  for (size_t I = 0; I < Info.Coords.size(); ++I)
    Coords += (I ? ", " : "") + std::to_string(Info.Coords[I] + 1);
  Coords += "]";
  std::string Q = whole(O.Operands[0]);
  const IKTarget T = ikTarget(O);
  std::string R = fresh();
  if (!isPositionIK(O.Kind)) {
    // The twist [angular; linear] the runtime reads the requested half of.
    std::string Tw = assemble(T.Twist, Type::twist({}, {}, {}, {}), -1);
    std::string J = fresh();
    stmt("", {{fkOutputs(Info, {Info.JacOut}, {J}, Q)}});
    std::string Call = "ilk.ik_vel(" + J + ", " + SpaceName + ", " + Tw + ", " +
                       Coords + ", " + std::to_string(N) + ")";
    if (HasPosIK)
      stmt(R, {{Call}});
    else
      stmt("", {{"if nargout > " + std::to_string(NumOuts) + "\n    [" + R +
                 ", dbg] = " + Call + ";\n  else\n    " + R + " = " + Call +
                 ";\n  end"}});
  } else {
    std::string PD = assemble(T.Pos, Type::vec3(), -1);
    std::string RD = assemble(T.Rot, Type::rot3(), -1);
    std::vector<double> Lo, Hi;
    getCoordLimits(M, Info.Coords, Lo, Hi);
    auto Row = [](const std::vector<double> &V) {
      std::string S = "[";
      for (size_t I = 0; I < V.size(); ++I)
        S += (I ? ", " : "") + octaveDouble(V[I]);
      return S + "]";
    };
    // The runtime's iterates call the forward function through a local
    // function returning the pose and the Jacobian.
    std::string FK = "ilk_fk" + std::to_string(NextFK++);
    Locals += "\nfunction [T, J] = " + FK + "(q)\n  " +
              fkOutputs(Info, {Info.PoseOut, Info.JacOut}, {"T", "J"}, "q") +
              ";\nend\n";
    stmt("", {{"[" + R + ", dbg] = ilk.ik_pos(@" + FK + ", " + SpaceName +
               ", " + PD + ", " + RD + ", " + Q + ", " + Coords + ", " +
               Row(Lo) + ", " + Row(Hi) + ", cfg)"}});
  }
  Vals[&O.Result].Whole = R;
}

std::string OctaveBody::assemble(const std::vector<unsigned> &E, const Type &T,
                                 int) {
  auto [Rows, Cols] = octaveShape(T);
  std::string Name = fresh();
  if (T.isF64()) {
    Stmt S;
    entry(S, E[0]);
    stmt(Name, S);
    return Name;
  }
  // Column-major: the matrix literal's rows are the elements (r, c) in
  // the order reshape reads them.
  std::vector<unsigned> ColMajor;
  for (unsigned C = 0; C < Cols; ++C)
    for (unsigned R = 0; R < Rows; ++R) {
      if (T.isPose() && R == 3)
        ColMajor.push_back(constant(C == 3 ? 1 : 0));
      else
        ColMajor.push_back(E[R * (T.isPose() ? 4 : Cols) + C]);
    }
  Stmt S{{Cols > 1 ? "reshape([" : "["}};
  for (size_t I = 0; I < ColMajor.size(); ++I) {
    if (I)
      S.push_back({"; "});
    entry(S, ColMajor[I]);
  }
  S.push_back({Cols > 1 ? "], " + std::to_string(Rows) + ", " +
                              std::to_string(Cols) + ", [])"
                        : "]"});
  stmt(Name, S);
  return Name;
}

class OctaveWriter {
public:
  OctaveWriter(const Module &M, const CodeGenOptions &Opts)
      : M(M), Opts(Opts), Plan(M) {}
  LogicalResult run(DiagEngine &Diags, FileMap &Files,
                    std::string *PackageName);

private:
  std::string function(const SolverPlan &S);
  std::string info();
  std::string header(const std::string &Name, const std::string &Summary);

  const Module &M;
  const CodeGenOptions &Opts;
  ModulePlan Plan;
  std::string Robot;
  std::vector<std::string> FnNames; ///< by Plan.indexOf
  std::vector<std::vector<std::string>> ArgNames, OutNames;
};

} // namespace

std::string OctaveWriter::header(const std::string &Name,
                                 const std::string &Summary) {
  std::string Upper;
  for (char C : Name)
    Upper += char(std::toupper((unsigned char)C));
  return "%" + Upper + " " + Summary + "\n";
}

std::string OctaveWriter::function(const SolverPlan &S) {
  const Function &F = *S.F;
  size_t I = Plan.indexOf(&F);
  const std::vector<std::string> &Args = ArgNames[I], &Outs = OutNames[I];
  bool PosIK = false, VelIK = false;
  for (const auto &O : F.Body)
    if (isIKOp(O->Kind))
      (isPositionIK(O->Kind) ? PosIK : VelIK) = true;
  std::ostringstream OS;
  std::string Sig;
  std::vector<std::string> SigOuts = Outs, SigArgs = Args;
  if (PosIK || VelIK)
    SigOuts.push_back("dbg");
  if (PosIK)
    SigArgs.push_back("cfg");
  if (!SigOuts.empty()) {
    Sig = "[";
    for (size_t K = 0; K < SigOuts.size(); ++K)
      Sig += (K ? ", " : "") + SigOuts[K];
    Sig += "] = ";
  }
  Sig += FnNames[I] + "(";
  for (size_t K = 0; K < SigArgs.size(); ++K)
    Sig += (K ? ", " : "") + SigArgs[K];
  Sig += ")";
  OS << "function " << Sig << "\n"
     << header(FnNames[I], "Solver " + commentText(M.str(F.Name)) + " of " +
                               commentText(M.str(M.Name)) +
                               ", generated by ILK.")
     << "%   " << Sig << "\n%\n"
     << "%   Arguments (the last dimension, N, counts configurations):\n";
  for (size_t K = 0; K < F.Args.size(); ++K) {
    const Type &T = F.Args[K]->Ty;
    OS << "%     " << Args[K] << ": " << shapeText(T) << ", "
       << commentText(
              T.isJState()
                  ? "joint state (" + std::to_string(T.N) + " coordinates)"
                  : describeValue(M, Plan.getFrameGraph(), T, OctaveLayout))
       << "\n";
  }
  if (PosIK)
    OS << "%     cfg: (optional) the solver's settings, a struct of "
          "ilk.ik_pos_config's\n%       fields (docs/IK.md); missing or []: "
          "the defaults\n";
  OS << "%   Outputs (N configurations):\n";
  for (size_t K = 0; K < F.Outputs.size(); ++K)
    OS << "%     " << Outs[K] << ": " << shapeText(F.Outputs[K].Ty) << ", "
       << commentText(S.HasIKForm && F.Outputs[K].Ty.isJState()
                          ? describeIKResult(M, S.Form)
                          : describeValue(M, Plan.getFrameGraph(),
                                          F.Outputs[K].Ty, OctaveLayout))
       << "\n";
  if (PosIK)
    OS << "%     dbg: per configuration (1xN fields) status (0 converged, "
          "1 iteration\n%       budget, 2 time budget, 3 singular, 4 "
          "invalid input; ilk.status_name),\n%       iter_count, restarts, "
          "pos_error, or_error; actual_pos (3xN), actual_or\n%       (3x3xN)"
          ", the pose reached\n";
  else if (VelIK)
    OS << "%     dbg: (optional) per configuration singular_values (SxN, "
          "largest\n%       first), rank, manipulability, damping (1xN)\n";
  OS << "%\n%   Generated by ILK";
  if (!Opts.Origin.empty())
    OS << " from " << commentText(Opts.Origin);
  OS << ". Do not edit. See " << Robot << "_info and docs/Octave.md.\n";
  std::string Takes = FnNames[I] + " takes " + std::to_string(Args.size()) +
                      (Args.size() == 1 ? " argument" : " arguments");
  if (PosIK)
    OS << "  if nargin < " << Args.size() << " || nargin > " << Args.size() + 1
       << "\n    error('ilk:nargin', " << matlabString(Takes + " and cfg")
       << ");\n  end\n  if nargin < " << Args.size() + 1
       << "\n    cfg = [];\n  end\n";
  else
    OS << "  if nargin ~= " << Args.size() << "\n    error('ilk:nargin', "
       << matlabString(Takes) << ");\n  end\n";
  OS << "  ilk_n = ilk.batch_size(" << matlabString(FnNames[I]);
  for (size_t K = 0; K < F.Args.size(); ++K) {
    auto [R, C] = octaveShape(F.Args[K]->Ty);
    OS << ", " << Args[K] << ", " << R << ", " << C << ", "
       << matlabString(Args[K]);
  }
  OS << ");\n  ilk_z = zeros(1, ilk_n);\n";
  OctaveBody B(M, Plan, F, Args, OS, FnNames, PosIK, Outs.size());
  std::vector<std::string> Results = B.run();
  for (size_t K = 0; K < Results.size(); ++K)
    OS << "  " << Outs[K] << " = " << Results[K] << ";\n";
  OS << "end\n" << B.Locals;
  return OS.str();
}

std::string OctaveWriter::info() {
  std::ostringstream OS;
  const std::string Fn = Robot + "_info";
  const unsigned Dofs = Plan.getNumDofs();
  OS << "function info = " << Fn << "()\n"
     << header(Fn, "What the generated functions of " +
                       commentText(M.str(M.Name)) + " compute.")
     << "%   INFO = " << Fn
     << "() is a struct: robot, dofs, joint_names (by coordinate),\n"
        "%   lower_limits, upper_limits (-Inf/Inf: none), velocity_limits,\n"
        "%   effort_limits (0: not given), solvers, and columns: per solver "
        "and\n%   Jacobian output, the joint of each column.\n"
        "%\n%   Generated by ILK. Do not edit. See docs/Octave.md.\n";
  auto Row = [&](auto Get) {
    std::string S = "[";
    for (unsigned C = 0; C < Dofs; ++C)
      S += (C ? ", " : "") + octaveDouble(Get(Plan.getCoordJoint(C)));
    return S + "]";
  };
  auto Cell = [](const std::vector<std::string> &V) {
    std::string S = "{";
    for (size_t I = 0; I < V.size(); ++I)
      S += (I ? ", " : "") + matlabString(V[I]);
    return S + "}";
  };
  std::vector<std::string> Joints;
  for (unsigned C = 0; C < Dofs; ++C)
    Joints.push_back(M.str(Plan.getCoordJoint(C).Name));
  OS << "  info = struct();\n  info.robot = " << matlabString(M.str(M.Name))
     << ";\n  info.dofs = " << Dofs
     << ";\n  info.joint_names = " << Cell(Joints)
     << ";\n  info.lower_limits = "
     << Row([](const Joint &J) { return J.HasLimits ? J.Lower : -INFINITY; })
     << ";\n  info.upper_limits = "
     << Row([](const Joint &J) { return J.HasLimits ? J.Upper : INFINITY; })
     << ";\n  info.velocity_limits = "
     << Row([](const Joint &J) { return J.MaxVelocity; })
     << ";\n  info.effort_limits = "
     << Row([](const Joint &J) { return J.MaxEffort; })
     << ";\n  info.solvers = " << Cell(FnNames) << ";\n"
     << "  info.columns = struct();\n";
  for (const SolverPlan &S : Plan.solvers()) {
    size_t I = Plan.indexOf(S.F);
    OS << "  info.columns." << FnNames[I] << " = struct();\n";
    for (size_t K = 0; K < S.F->Outputs.size(); ++K)
      if (S.F->Outputs[K].Ty.isJac())
        OS << "  info.columns." << FnNames[I] << "." << OutNames[I][K] << " = "
           << Cell(Plan.jacobianColumns(S.F->Outputs[K].Ty)) << ";\n";
  }
  OS << "end\n";
  return OS.str();
}

LogicalResult OctaveWriter::run(DiagEngine &Diags, FileMap &Files,
                                std::string *PackageName) {
  for (const auto &F : M.Functions)
    for (const auto &O : F->Body) {
      if (hasProp(O->Kind, Geometric)) {
        Diags.error(O->Loc)
            << "the Octave back end takes a module lowered to scalars: run "
               "lower-to-scalar first (ilkc and ilk-translate do)";
        return failure();
      }
    }
  NameScope Global;
  for (const char *R : Reserved)
    Global.reserve(R);
  Global.reservePrefix("ilk_");
  Robot = octaveIdentifier(Global, Opts.Namespace.empty() ? M.str(M.Name)
                                                          : Opts.Namespace);
  Global.reserve(Robot + "_info");
  FnNames.resize(M.Functions.size());
  ArgNames.resize(M.Functions.size());
  OutNames.resize(M.Functions.size());
  for (const SolverPlan &S : Plan.solvers()) {
    size_t I = Plan.indexOf(S.F);
    FnNames[I] = octaveIdentifier(Global, M.str(S.F->Name));
  }
  for (const SolverPlan &S : Plan.solvers()) {
    size_t I = Plan.indexOf(S.F);
    // Locals avoid the functions (a call would read the variable).
    NameScope Locals(Global.used());
    Locals.reservePrefix("ilk_");
    Locals.reserve("cfg"); // IK solvers' settings and diagnostics
    Locals.reserve("dbg");
    for (const auto &A : S.F->Args)
      ArgNames[I].push_back(octaveIdentifier(Locals, M.str(A->Name)));
    for (const FuncOutput &O : S.F->Outputs)
      OutNames[I].push_back(octaveIdentifier(Locals, M.str(O.Name)));
    Files[FnNames[I] + ".m"] = function(S);
  }
  Files[Robot + "_info.m"] = info();
  // The IK runtime only where a solver calls it.
  for (const EmbeddedFile &E : getEmbeddedFiles(EmbeddedSet::OctaveRuntime))
    if (Plan.anyIK() || std::string(E.Name) == "+ilk/batch_size.m" ||
        std::string(E.Name) == "+ilk/select.m")
      Files[E.Name] = E.Text;
  if (PackageName)
    *PackageName = Robot;
  return success();
}

LogicalResult ilk::emitOctavePackage(const Module &M, DiagEngine &Diags,
                                     const CodeGenOptions &Opts, FileMap &Files,
                                     std::string *PackageName) {
  return OctaveWriter(M, Opts).run(Diags, Files, PackageName);
}
