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
  EigenModel(const Module &M, DiagEngine &D) : M(M), Diags(D) {}

  struct Solver {
    const Function *F = nullptr;
    std::string Name;
    std::vector<std::string> ArgNames, OutNames, OutTypes;
    bool AllJState = true; ///< inputs are joint states only (q, qd, qdd)
    bool HasPose = false;
  };
  struct McMember {
    std::string Name, Base;
    std::vector<double> Nums; ///< const literal: top three rows of the pose
  };

  LogicalResult collect();
  std::string cppType(const Type &T) const;
  /// A one-line description of what a value of type \p T is.
  std::string describe(const Type &T) const;
  void emitFunction(const Solver &S, std::ostream &OS) const;

  const Module &M;
  DiagEngine &Diags;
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
