//===- EigenEmitterImpl.h - Shared state of the Eigen emitter ---*- C++ -*-===//
#ifndef ILK_LIB_CODEGEN_EIGENEMITTERIMPL_H
#define ILK_LIB_CODEGEN_EIGENEMITTERIMPL_H

#include "ilk/CodeGen/CppNames.h"
#include "ilk/CodeGen/EigenEmitter.h"
#include "ilk/IR/FrameGraph.h"

#include <iosfwd>
#include <map>
#include <memory>
#include <set>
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
  /// Reports values too large for Eigen's fixed-size matrices.
  LogicalResult checkSizes(const Function &F) const;
  std::string cppType(const Type &T) const;
  /// A one-line description of what a value of type \p T is.
  std::string describe(const Type &T) const;
  /// Emits the function; with \p GivenTrig, the overload whose sines and
  /// cosines of q come from the arguments sin_q and cos_q.
  void emitFunction(const Solver &S, std::ostream &OS, bool GivenTrig) const;
  /// The declaration of the function (without ';' or body).
  std::string signature(const Solver &S, bool GivenTrig,
                        const std::vector<bool> *UsedArgs, bool UsesMc) const;

  /// A scope for parameter and local names: it avoids every namespace-level
  /// name, the fixed parameter names (mc, cfg, dbg, sin_q, ...) and the ik_
  /// prefix of the names IK code uses.
  NameScope localScope() const {
    NameScope S(LocalReserved);
    S.reservePrefix("ik_");
    return S;
  }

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
  std::set<std::string> LocalReserved;         ///< see localScope()
};

} // namespace ilk

#endif // ILK_LIB_CODEGEN_EIGENEMITTERIMPL_H
