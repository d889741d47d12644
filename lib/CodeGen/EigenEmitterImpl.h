//===- EigenEmitterImpl.h - Shared state of the Eigen emitter ---*- C++ -*-===//
#ifndef ILK_LIB_CODEGEN_EIGENEMITTERIMPL_H
#define ILK_LIB_CODEGEN_EIGENEMITTERIMPL_H

#include "ilk/CodeGen/EigenEmitter.h"
#include "ilk/IR/FrameGraph.h"

#include <iosfwd>
#include <map>
#include <memory>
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
    /// Has ik.pos ops: takes the solver settings and returns diagnostics.
    bool HasIKPos = false;
    /// Has ik.vel ops: optional diagnostics (a pointer, null by default).
    bool HasIKVel = false;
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

  /// The solver of function \p F.
  const Solver *solverOf(const Function *F) const {
    for (const Solver &S : Solvers)
      if (S.F == F)
        return &S;
    return nullptr;
  }
  bool anyIK() const {
    for (const Solver &S : Solvers)
      if (S.HasIKPos || S.HasIKVel)
        return true;
    return false;
  }

  const Module &M;
  DiagEngine &Diags;
  const EigenOptions &Opts;
  std::unique_ptr<FrameGraph> G;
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
