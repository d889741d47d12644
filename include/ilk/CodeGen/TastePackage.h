//===- TastePackage.h - What a TASTE bridge learns of a package -*- C++ -*-===//
//
// The TASTE bridge (Taste.h) wraps the package of a C-family back end. It
// does not know the back ends: a target's row in Targets.def names the
// function describing its package in these terms (its language, the C or
// C++ names and types of its solvers, its sources and runtime types).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_CODEGEN_TASTEPACKAGE_H
#define ILK_CODEGEN_TASTEPACKAGE_H

#include "ilk/CodeGen/CodeGenOptions.h"
#include "ilk/CodeGen/EmissionPlan.h"
#include "ilk/IR/IR.h"
#include "ilk/Support/Diagnostics.h"

#include <set>
#include <string>
#include <vector>

namespace ilk {

/// The language of a TASTE bridge.
enum class TasteLang { Cxx, C };

/// A solver of the package as the bridge calls it.
struct TasteSolver {
  SolverPlan Plan;
  std::string Call; ///< the callable: ur5::fk1, ur5_fk1
  std::vector<std::string> ArgNames, OutNames;
  /// The types of locals holding the arguments and outputs.
  std::vector<std::string> ArgTypes, OutTypes;
};

/// The package a bridge wraps.
struct TastePackage {
  TasteLang Lang = TasteLang::C;
  std::string Robot; ///< its namespace or name prefix; <Robot>.h declares
  unsigned Dofs = 0;
  std::vector<TasteSolver> Solvers;
  /// The package's sources the bridge's build compiles, relative to the
  /// package directory.
  std::vector<std::string> Sources;
  /// Names of the package's scope a bridge's file-scope name must not be,
  /// and what they are ("namespace", "name").
  std::set<std::string> Globals;
  const char *GlobalsAre = "name";
  /// The runtime's types of position-IK settings and diagnostics.
  std::string IKPosCfg, IKPosDbg;
  /// The package carries the C99 runtime's headers (ilk/ilk_*.h), among
  /// them the ilk_dconv.h the bridge's conversions include; else the
  /// bridge directory carries that header itself.
  bool CarriesC99Runtime = false;
};

/// Describes model \p E in \p P: its robot name, coordinates and solvers
/// (TargetSolver with their names), each called <CallPrefix><name>, with the
/// local types \p ArgType(S, I) and \p OutType(S, K).
template <class ModelT, class ArgTypeFn, class OutTypeFn>
void addTasteSolvers(const ModelT &E, const std::string &CallPrefix,
                     ArgTypeFn &&ArgType, OutTypeFn &&OutType,
                     TastePackage &P) {
  P.Robot = E.Robot;
  P.Dofs = E.Dofs;
  for (const auto &S : E.Solvers) {
    TasteSolver T;
    T.Plan = S;
    T.Call = CallPrefix + S.Name;
    T.ArgNames = S.ArgNames;
    T.OutNames = S.OutNames;
    for (size_t I = 0; I < S.F->Args.size(); ++I)
      T.ArgTypes.push_back(ArgType(S, I));
    for (size_t K = 0; K < S.F->Outputs.size(); ++K)
      T.OutTypes.push_back(OutType(S, K));
    P.Solvers.push_back(T);
  }
}

/// Describes the package of verified module \p M emitted with \p Opts into
/// \p P; reports what the back end refuses and fails.
using TastePackageFn = LogicalResult (*)(const Module &M, DiagEngine &Diags,
                                         const CodeGenOptions &Opts,
                                         TastePackage &P);

} // namespace ilk

#endif // ILK_CODEGEN_TASTEPACKAGE_H
