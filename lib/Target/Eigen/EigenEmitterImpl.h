//===- EigenEmitterImpl.h - Shared state of the Eigen emitter ---*- C++ -*-===//
#ifndef ILK_LIB_CODEGEN_EIGENEMITTERIMPL_H
#define ILK_LIB_CODEGEN_EIGENEMITTERIMPL_H

#include "ilk/CodeGen/CFamilyEmitter.h"
#include "ilk/CodeGen/CppNames.h"
#include "ilk/CodeGen/EmissionPlan.h"
#include "ilk/Target/EigenEmitter.h"

#include <iosfwd>
#include <map>
#include <memory>
#include <set>
#include <vector>

namespace ilk {

/// The Eigen back end's view of a module: the emission plan, and the C++
/// names of everything (solvers, parameters, mc_config members, Jacobian
/// typedefs) with the checks of what Eigen cannot hold.
struct EigenModel : TargetModel {

  /// A solver of the plan with its C++ names.
  struct Solver : TargetSolver {
    std::vector<std::string> OutTypes;
    /// --api kingen: per Jacobian output, the column of the 6 x dofs (6 x
    /// (6 + dofs) across a floating base) output each of the IR's columns
    /// goes to; empty for outputs of the IR's own shape.
    std::vector<std::vector<unsigned>> WideCols;
    /// Bodies printed in parts (BodySplit), per overload (without, with the
    /// sines and cosines given): the parts' functions and the type of the
    /// record they pass values on in.
    std::vector<std::string> PartNames[2];
    std::string RecordType[2];
  };
  struct McMember {
    std::string Name;
    const std::vector<double> *Nums; ///< the literal, top three rows
  };

  EigenModel(const Module &M, DiagEngine &D, const CodeGenOptions &O)
      : TargetModel(M, D, O) {}
  LogicalResult collect();
  /// Reports values too large for Eigen's fixed-size matrices.
  LogicalResult checkSizes(const Function &F) const;
  std::string cppType(const Type &T) const;
  /// Statements (each indented by \p Ind) setting \p Dst, of output \p K's
  /// IR type, from \p Src, of its C++ type: the path's columns of a widened
  /// (--api kingen) Jacobian, else a copy. IK takes the path's columns.
  std::string narrowOutput(const Solver &S, size_t K, const std::string &Dst,
                           const std::string &Src,
                           const std::string &Ind) const;
  /// A one-line description of what a value of type \p T is.
  std::string describe(const Type &T) const;
  /// Emits the function; with \p GivenTrig, the overload whose sines and
  /// cosines of q come from the arguments sin_q and cos_q.
  void emitFunction(const Solver &S, std::ostream &OS, bool GivenTrig) const;
  /// How the body of \p S computes sines and cosines.
  TrigStrategy trigStrategy(bool GivenTrig) const {
    return GivenTrig                                      ? TrigStrategy::Given
           : Opts.TrigMode == CodeGenOptions::Trig::Batch ? TrigStrategy::Batch
                                                          : TrigStrategy::Libm;
  }
  /// The outputs --api kingen widens, which the body copies.
  static std::vector<bool> widened(const Solver &S) {
    std::vector<bool> W;
    for (const auto &C : S.WideCols)
      W.push_back(!C.empty());
    return W;
  }
  /// The declaration of the function (without ';' or body): with \p Body,
  /// unread arguments are commented out and mc only named when read.
  std::string signature(const Solver &S, bool GivenTrig,
                        const BodyPlan *Body) const;

  /// Whether the package has batch entry points (not with --api kingen).
  bool hasBatch() const;
  /// The declaration of the batch entry point of \p S (EigenBatch.cpp), for
  /// the header or, with \p Definition, without the default argument.
  std::string batchSignature(const Solver &S, bool Definition) const;
  /// The source file of the batch entry points.
  std::string batchSource(const std::string &Banner) const;

  /// The name of the package's Python module (ilkc --python).
  std::string pythonModuleName() const { return Robot + "_cpp"; }
  /// The source of that module (PythonBinding.cpp).
  std::string pythonBinding(const std::string &Banner) const;

  /// A scope for parameter and local names: it avoids every namespace-level
  /// name, the fixed parameter names (mc, cfg, dbg, sin_q, ...), the ik_
  /// prefix of the names IK code uses and the C library's macros.
  NameScope localScope() const {
    NameScope S(LocalReserved);
    S.reservePrefix("ik_");
    reserveCLibraryMacros(S);
    return S;
  }

  /// The solver of function \p F.
  const Solver &solverOf(const Function *F) const {
    return Solvers[Plan.indexOf(F)];
  }

  std::vector<Solver> Solvers;
  std::vector<McMember> McMembers;             ///< sorted by name
  std::vector<std::string> ConstantNames;      ///< per Plan.constants()
  std::map<std::string, std::string> Typedefs; ///< name -> type
  std::set<std::string> LocalReserved;         ///< see localScope()
};

} // namespace ilk

#endif // ILK_LIB_CODEGEN_EIGENEMITTERIMPL_H
