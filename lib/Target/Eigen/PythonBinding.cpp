//===- PythonBinding.cpp - The pybind11 module of an Eigen package --------===//
//
// `ilkc --python` adds python/module.cpp to the Eigen package: every solver
// on NumPy arrays with the API of the generated Python code (docs/Python.md),
// forward solvers through their batch entry points, IK solvers one single
// solve per target. The helpers are the template eigen/python-module.cpp;
// here each solver's function is written.
//
//===----------------------------------------------------------------------===//
#include "EigenEmitterImpl.h"
#include "ilk/CodeGen/BatchKernel.h"
#include "ilk/CodeGen/Templates.h"
#include "ilk/IR/IK.h"
#include "ilk/Support/Escape.h"
#include "ilk/Target/PythonEmitter.h"

#include <algorithm>
#include <sstream>

using namespace ilk;

static std::string braced(const std::vector<unsigned> &S) {
  std::string Out = "{";
  for (size_t I = 0; I < S.size(); ++I)
    Out += (I ? ", " : "") + std::to_string(S[I]);
  return Out + "}";
}

/// The declaration of \p Var, the single solver's argument of type \p T
/// for configuration K, read from batch array \p A (ilk::batch_map,
/// ilk::batch_pose).
static std::string readArg(const EigenModel &E, const Type &T,
                           const std::string &Var, const std::string &A) {
  if (T.isF64())
    return "const double " + Var + " = " + A + "[K]";
  std::string Decl = "const " + E.cppType(T) + " " + Var + " = ";
  if (T.isPose())
    return Decl + "ilk::batch_pose(" + A + ", K, N)";
  std::vector<unsigned> S = pythonShape(T);
  unsigned R = S[0], C = S.size() > 1 ? S[1] : 1;
  return Decl + "ilk::batch_map<" + std::to_string(R) + ", " +
         std::to_string(C) + ">(" + A + ", K, N)";
}

std::string EigenModel::pythonBinding(const std::string &Banner) const {
  const std::string Mod = pythonModuleName();
  std::ostringstream D;
  // The generated Python package's names (the C++ ones keep Python
  // keywords and may differ); the C++ names call the solvers.
  const PythonNames PN = getPythonNames(M);
  for (const Solver &S : Solvers) {
    const Function &F = *S.F;
    const size_t Idx = Plan.indexOf(&F);
    const std::string &Name = PN.Functions[Idx];
    const std::vector<std::string> &ArgNames = PN.Args[Idx],
                                   &OutNames = PN.Fields[Idx];
    const bool IK = S.HasIKPos || S.HasIKVel;
    const size_t NA = F.Args.size(), NO = F.Outputs.size();
    if (!NO)
      continue; // nothing to return, and no batch entry point
    D << "  m.def(" << cppStringLiteral(Name) << ", [m](";
    for (size_t I = 0; I < NA; ++I)
      D << "py::object a" << I << ", ";
    if (S.HasIKPos)
      D << "py::object cfg, ";
    if (S.HasIKVel && !S.HasIKPos)
      D << "bool debug, ";
    D << "unsigned threads" << (IK ? "" : ", py::object out")
      << ") -> py::object {\n";
    if (!IK) {
      // One configuration, read in place and computed by the single
      // solver: no NumPy call but the result arrays' creation.
      std::string Cond = "out.is_none()";
      for (size_t I = 0; I < NA; ++I) {
        const std::string P = "P" + std::to_string(I);
        D << "    const double *" << P << " = " << Cond << " ? ilk_single(a"
          << I << ", " << braced(pythonShape(F.Args[I]->Ty))
          << ") : nullptr;\n";
        Cond = P;
      }
      D << "    if (" << Cond << ") {\n      const std::size_t K = 0, N = 1;\n"
        << "      (void)K;\n      (void)N;\n";
      std::string Call = S.Name + "(ilk_mc()";
      for (size_t I = 0; I < NA; ++I) {
        D << "      "
          << readArg(*this, F.Args[I]->Ty, "A" + std::to_string(I),
                     "P" + std::to_string(I))
          << ";\n";
        Call += ", A" + std::to_string(I);
      }
      for (size_t K = 0; K < NO; ++K) {
        D << "      " << S.OutTypes[K] << " R" << K << ";\n";
        Call += ", R" + std::to_string(K);
      }
      D << "      " << Call << ");\n";
      std::string Res;
      for (size_t K = 0; K < NO; ++K)
        Res += (K ? ", " : "") + std::string("ilk_single_result(R") +
               std::to_string(K) + ", " + braced(pythonShape(F.Outputs[K].Ty)) +
               ")";
      if (NO > 1)
        Res = "m.attr(" + cppStringLiteral("_" + Name + "_result") + ")(" +
              Res + ")";
      D << "      return " << Res << ";\n    }\n";
    }
    D << "    const ilk_batch B = ilk_arguments(" << cppStringLiteral(Name)
      << ", {";
    for (size_t I = 0; I < NA; ++I)
      D << (I ? ", " : "") << "{" << cppStringLiteral(ArgNames[I]) << ", a" << I
        << ", " << braced(pythonShape(F.Args[I]->Ty)) << "}";
    D << "});\n    const std::size_t N = B.Count;\n";
    for (size_t I = 0; I < NA; ++I)
      D << "    const double *In" << I << " = B.in(" << I << ");\n";
    for (size_t K = 0; K < NO; ++K) {
      std::string Shape = braced(pythonShape(F.Outputs[K].Ty));
      D << "    py::array_t<double> O" << K << " = ";
      if (IK)
        D << "ilk_output(B, " << Shape << ");\n";
      else
        D << "out.is_none() ? ilk_output(B, " << Shape << ") : ilk_output_into("
          << cppStringLiteral(Name) << ", B, " << Shape << ", out, " << K
          << ", " << NO << ");\n";
      D << "    double *Out" << K << " = O" << K << ".mutable_data();\n";
    }
    if (!IK) {
      D << "    if (!out.is_none())\n      ilk_check_disjoint("
        << cppStringLiteral(Name) << ", B, {";
      for (size_t K = 0; K < NO; ++K)
        D << (K ? ", " : "") << "O" << K;
      D << "});\n";
    }
    D << "    ilk::batch_options Opts;\n    Opts.threads = threads;\n";
    // The singular values of the (first) velocity IK's task rows: as
    // many as rows or coordinates, whichever is fewer (ik.h).
    unsigned SvRows = 6;
    for (const auto &O : F.Body)
      if (isIKOp(O->Kind) && !isPositionIK(O->Kind)) {
        unsigned Rows = getIKSpace(O->Kind) == IKSpace::Pose ? 6 : 3;
        SvRows =
            std::min<unsigned>(Rows, unsigned(Plan.ikInfo(*O).Coords.size()));
        break;
      }
    if (S.HasIKPos)
      D << "    const ilk::ik_pos_cfg Cfg = ilk_cfg(cfg);\n"
           "    ilk_pos_dbg_arrays Dbg(B);\n";
    else if (S.HasIKVel)
      D << "    ilk_vel_dbg_arrays Dbg(B, " << SvRows << ");\n";
    if (!IK) {
      D << "    int Rc = 0;\n    if (N) {\n      py::gil_scoped_release "
           "NoGil;\n      Rc = "
        << S.Name << "_batch(ilk_mc(), N, ";
      for (size_t I = 0; I < NA; ++I)
        D << "In" << I << ", ";
      for (size_t K = 0; K < NO; ++K)
        D << "Out" << K << ", ";
      D << "Opts);\n    }\n    if (Rc)\n      throw std::runtime_error("
        << cppStringLiteral(Name + ": the batch entry point failed") << ");\n";
    } else {
      D << "    {\n      py::gil_scoped_release NoGil;\n"
           "      ilk::batch_run(N, Opts, [&](std::size_t Begin, std::size_t "
           "End) {\n        for (std::size_t K = Begin; K < End; ++K) {\n";
      std::string Call = S.Name + "(ilk_mc(), ";
      if (S.HasIKPos)
        Call += "Cfg, ";
      for (size_t I = 0; I < NA; ++I) {
        D << "          "
          << readArg(*this, F.Args[I]->Ty, "A" + std::to_string(I),
                     "In" + std::to_string(I))
          << ";\n";
        Call += "A" + std::to_string(I) + ", ";
      }
      for (size_t K = 0; K < NO; ++K) {
        D << "          " << S.OutTypes[K] << " R" << K << ";\n";
        Call += "R" + std::to_string(K) + ", ";
      }
      if (S.HasIKPos) {
        D << "          ilk::ik_pos_dbg G;\n";
        Call += "G";
        if (S.HasIKVel)
          Call += ", nullptr";
      } else {
        D << "          ilk::ik_vel_dbg G;\n";
        Call += "debug ? &G : nullptr";
      }
      D << "          " << Call << ");\n";
      for (size_t K = 0; K < NO; ++K)
        D << "          ilk_store(R" << K << ", Out" << K << ", K, N);\n";
      D << "          " << (S.HasIKPos ? "" : "if (debug)\n            ")
        << "Dbg.store(G, K, N);\n        }\n      }"
        << (balancedBatch(S) ? ", ilk::batch_schedule::balanced" : "")
        << ");\n    }\n";
    }
    std::string Res;
    for (size_t K = 0; K < NO; ++K) {
      const Type &T = F.Outputs[K].Ty;
      Res += (K ? ", " : "") + std::string("ilk_result(O") + std::to_string(K) +
             ", B, " + std::to_string(pythonShape(T).size()) + ", " +
             (T.isPose() ? "true" : "false") + ")";
    }
    if (NO > 1)
      Res = "m.attr(" + cppStringLiteral("_" + Name + "_result") + ")(" + Res +
            ")";
    if (S.HasIKPos)
      D << "    return py::make_tuple(" << Res << ", Dbg.result(B, m));\n";
    else if (S.HasIKVel)
      D << "    if (debug)\n      return py::make_tuple(" << Res
        << ", Dbg.result(B, m));\n    return " << Res << ";\n";
    else // poses get their bottom row also when written into out
      D << "    py::object Result = " << Res
        << ";\n    return out.is_none() ? Result : out;\n";
    D << "  }";
    for (size_t I = 0; I < NA; ++I)
      D << ", py::arg(" << cppStringLiteral(ArgNames[I]) << ")";
    if (S.HasIKPos)
      D << ", py::arg(\"cfg\") = py::none()";
    if (S.HasIKVel && !S.HasIKPos)
      D << ", py::arg(\"debug\") = false";
    D << ", py::kw_only(), py::arg(\"threads\") = 1"
      << (IK ? "" : ", py::arg(\"out\") = py::none()") << ",\n        ";
    // The docstring: what each argument and output is.
    std::string Doc = S.HasIKForm ? "IK solver: " + describeIKResult(M, S.Form)
                                  : "Solver " + M.str(F.Name);
    Doc += ".\n\nArguments (float64 NumPy arrays, any leading shape ...):\n";
    for (size_t I = 0; I < NA; ++I)
      Doc += "  " + ArgNames[I] + ": " + pythonShapeText(F.Args[I]->Ty) + ", " +
             pythonDescribeArg(Plan, S, I) + "\n";
    if (S.HasIKPos)
      Doc += "  cfg: IKPosConfig (docs/IK.md); None: the defaults\n";
    if (S.HasIKVel && !S.HasIKPos)
      Doc += "  debug: also return an IKVelDebug\n";
    Doc += "  threads: threads to share the batch between\n";
    if (!IK)
      Doc += "  out: the result of an earlier call with this batch shape, "
             "written again and returned\n";
    Doc += "\nReturns";
    if (NO > 1)
      Doc += " a named tuple (" + Name + "_result)";
    Doc += ":\n";
    for (size_t K = 0; K < NO; ++K)
      Doc += "  " + OutNames[K] + ": " + pythonShapeText(F.Outputs[K].Ty) +
             ", " + pythonDescribeOutput(Plan, S, K) + "\n";
    if (S.HasIKPos)
      Doc += "and an IKPosDebug of arrays of the leading shape.\n";
    D << cppStringLiteral(Doc) << ");\n";
    if (NO > 1) {
      D << "  m.attr(" << cppStringLiteral("_" + Name + "_result")
        << ") = py::module_::import(\"collections\").attr(\"namedtuple\")("
        << cppStringLiteral(Name + "_result") << ", py::make_tuple(";
      for (size_t K = 0; K < NO; ++K)
        D << (K ? ", " : "") << cppStringLiteral(OutNames[K]);
      // Found by pickle (worker processes return results) as
      // <module>._<name>_result.
      D << "), py::arg(\"module\") = " << cppStringLiteral(Mod)
        << ");\n  m.attr(" << cppStringLiteral("_" + Name + "_result")
        << ").attr(\"__qualname__\") = "
        << cppStringLiteral("_" + Name + "_result") << ";\n";
    }
  }
  std::string Doc = "Kinematics of " + M.str(M.Name) +
                    ": the compiled ILK C++ package on NumPy arrays "
                    "(docs/Python.md).";
  return renderTemplate("eigen/python-module.cpp",
                        {{"BANNER", Banner},
                         {"MODULE", Mod},
                         {"ROBOT", Robot},
                         {"DOC", cppStringLiteral(Doc)},
                         {"DOFS", std::to_string(Dofs)},
                         {"DEFS", D.str()}});
}
