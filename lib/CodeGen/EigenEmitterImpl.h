//===- EigenEmitterImpl.h - Shared state of the Eigen emitter ---*- C++ -*-===//
#ifndef ILK_LIB_CODEGEN_EIGENEMITTERIMPL_H
#define ILK_LIB_CODEGEN_EIGENEMITTERIMPL_H

#include "ilk/CodeGen/EigenEmitter.h"

#include <iosfwd>
#include <map>
#include <vector>

namespace ilk {

/// A double as a C++ literal that reads back exactly ("1.0", "0.13585").
std::string cppDouble(double V);

/// What the generated files need to know about a module: C++ names of
/// everything, the constant poses of mc_config, the Jacobian typedefs.
struct EigenModel {

  struct Solver {
    const Function *F = nullptr;
    std::string Name;
    std::vector<std::string> ArgNames, OutNames, OutTypes;
    bool AllJState = true; ///< inputs are joint states only (q, qd, qdd)
    bool HasPose = false;
    /// Every sine and cosine is of a plain coordinate of the first input:
    /// an overload taking them precomputed is emitted.
    bool TrigGiven = false;
  };
  struct McMember {
    std::string Name, Base;
    std::vector<double> Nums; ///< const literal: top three rows of the pose
  };

  EigenModel(const Module &M, DiagEngine &D, const EigenOptions &O)
      : M(M), Diags(D), Opts(O) {}
  LogicalResult collect();
  std::string cppType(const Type &T) const;
  /// A one-line description of what a value of type \p T is.
  std::string describe(const Type &T) const;
  /// Emits the function; with \p GivenTrig, the overload whose sines and
  /// cosines of q come from the arguments sin_q and cos_q.
  void emitFunction(const Solver &S, std::ostream &OS, bool GivenTrig) const;
  /// The declaration of the function (without ';' or body).
  std::string signature(const Solver &S, bool GivenTrig,
                        const std::vector<bool> *UsedArgs, bool UsesMc) const;

  const Module &M;
  DiagEngine &Diags;
  const EigenOptions &Opts;
  std::string Robot; ///< the C++ namespace
  unsigned Dofs = 0;
  std::vector<int> CoordJoint; ///< joint index of each coordinate
  std::vector<Solver> Solvers;
  std::vector<McMember> McMembers;
  std::map<const Op *, std::string> ConstMember;
  std::map<std::string, std::string> Typedefs; ///< name -> type
};

} // namespace ilk

#endif // ILK_LIB_CODEGEN_EIGENEMITTERIMPL_H
