//===- C99EmitterImpl.h - Shared state of the C99 emitter -------*- C++ -*-===//
#ifndef ILK_LIB_CODEGEN_C99EMITTERIMPL_H
#define ILK_LIB_CODEGEN_C99EMITTERIMPL_H

#include "ilk/CodeGen/CFamilyEmitter.h"
#include "ilk/CodeGen/CppNames.h"
#include "ilk/CodeGen/EmissionPlan.h"
#include "ilk/Target/C99Emitter.h"

#include <iosfwd>
#include <set>
#include <vector>

namespace ilk {

/// The C99 back end's view of a module: the emission plan and the C names
/// of everything (solvers, parameters, types), with the checks of what the
/// C99 code cannot hold.
struct C99Model : TargetModel {
  /// A solver of the plan with its C names.
  struct Solver : TargetSolver {
    /// A body printed in parts (BodySplit): their functions and the type
    /// of the record they pass values on in.
    std::vector<std::string> PartNames;
    std::string RecordType;
    /// The stack bound's constant <solver>_stack_bytes and its macro
    /// <ROBOT>_<SOLVER>_STACK_BYTES (C99PackageWriter, StackBound.h).
    std::string StackConst, StackMacro;
  };

  C99Model(const Module &M, DiagEngine &D, const CodeGenOptions &O)
      : TargetModel(M, D, O) {}
  LogicalResult collect();
  /// Reports values too large for the stack of the generated code.
  LogicalResult checkSizes(const Function &F) const;

  /// <ROBOT>_DOFS_COUNT, the macro of the number of joint coordinates.
  std::string dofsMacro() const;
  /// The C type of a value of type \p T.
  std::string cType(const Type &T) const;
  /// The joint-state struct of \p N coordinates, the Jacobian struct of \p N
  /// columns.
  std::string jstateType(unsigned N) const;
  std::string jacType(unsigned N) const;
  /// The declaration of \p S (without ';' or body).
  std::string signature(const Solver &S) const;
  /// The parameter declarations of argument \p I and output \p K of \p S.
  std::string argDecl(const Solver &S, size_t I) const;
  std::string outDecl(const Solver &S, size_t K) const;
  /// How the bodies compute sines and cosines (--trig).
  TrigStrategy trigStrategy() const {
    return Opts.TrigMode == CodeGenOptions::Trig::Batch ? TrigStrategy::Batch
                                                        : TrigStrategy::Libm;
  }
  /// Prints the definitions of every solver, and before them the IK
  /// callbacks they call, into \p OS.
  void emitSolvers(std::ostream &OS) const;
  /// The declaration of the batch entry point of \p S (C99Batch.cpp).
  std::string batchSignature(const Solver &S) const;
  /// The source file of the batch entry points: their kernels, chunks,
  /// threads and per-configuration fallbacks.
  std::string batchSource(const std::string &Banner) const;

  /// A scope for parameter and local names: it avoids every file-level
  /// name, C keywords and the names of <math.h>, and the prefixes of the
  /// generator's own names (ik_, ilk_) and reserved ones (_).
  NameScope localScope() const;

  const Solver &solverOf(const Function *F) const {
    return Solvers[Plan.indexOf(F)];
  }

  std::vector<Solver> Solvers;
  std::vector<std::string> ConstNames; ///< per Plan.constants()
  std::set<unsigned> JStateSizes;      ///< sizes other than Dofs in use
  std::set<unsigned> JacSizes;         ///< Jacobian column counts in use
  std::set<std::string> Globals;       ///< names of file scope
};

} // namespace ilk

#endif // ILK_LIB_CODEGEN_C99EMITTERIMPL_H
