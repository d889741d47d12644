//===- PackageSkeleton.h - What the C-family packages share -----*- C++ -*-===//
//
// The Eigen and C99 package writers build the same package: a header, the
// solvers' source, robot-defs.h with the coordinate tables, and per solver
// the same generated tests. This is their common part: which tests a
// solver gets and in what order, the coordinate and IK-test tables, and the
// calls the tests make; the writers keep only their language's text (most
// of it in Templates/).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_LIB_CODEGEN_PACKAGESKELETON_H
#define ILK_LIB_CODEGEN_PACKAGESKELETON_H

#include "ilk/CodeGen/BatchKernel.h"
#include "ilk/CodeGen/CFamilyEmitter.h"
#include "ilk/CodeGen/ReferenceData.h"
#include "ilk/IR/IK.h"
#include "ilk/Support/PackageDirectory.h"

#include <string>
#include <vector>

namespace ilk {

/// One generated test of a package: test/<solver>-<kind> of one solver.
struct PackageTest {
  enum Kind {
    IK,     ///< IK solver: FK of its solution against its target
    Batch,  ///< batch entry point against single calls
    Main,   ///< prints the outputs at fixed inputs
    Timing, ///< times the solver
    Cmp,    ///< poses against the reference file written with it
    Ref,    ///< every output at fixed inputs of every kind against the
            ///< evaluator's values (solvers Cmp cannot drive)
  } K;
  const TargetSolver *S;
  std::string Name; ///< <solver>-<kind>
};

/// The tests of \p Solvers, solver by solver, each in the order of
/// \p Order: IK for IK solvers of the form tests call (HasIKForm, with
/// coordinates); the others for \p Testable solvers, Batch where
/// \p HasBatch and the solver has a batch entry point, Cmp where it has a
/// pose output; Ref for the solvers without IK that are not \p Testable
/// (a floating base's pose or twist among their inputs).
template <class SolverT, class TestableFn>
std::vector<PackageTest>
packageTests(const TargetModel &E, const std::vector<SolverT> &Solvers,
             const std::vector<PackageTest::Kind> &Order, bool HasBatch,
             TestableFn &&Testable) {
  static const char *const Suffix[] = {"-ik",     "-batch", "-main",
                                       "-timing", "-cmp",   "-ref"};
  std::vector<PackageTest> T;
  for (const SolverT &S : Solvers)
    for (PackageTest::Kind K : Order) {
      const bool Has = K == PackageTest::IK ? E.Dofs && S.HasIKForm
                       : K == PackageTest::Ref
                           ? E.Dofs && !Testable(S) && !S.HasIKForm &&
                                 !S.HasIKPos && !S.HasIKVel
                           : Testable(S) &&
                                 (K != PackageTest::Batch ||
                                  (HasBatch && hasBatchEntry(S))) &&
                                 (K != PackageTest::Cmp || S.HasPose);
      if (Has)
        T.push_back({K, &S, S.Name + Suffix[K]});
    }
  return T;
}

/// Writes test/<name><Ext> of each of \p Tests, the text \p Write gives,
/// and the reference file of each Cmp test.
template <class WriteFn>
void writeTests(const Module &M, const std::vector<PackageTest> &Tests,
                const char *Ext, FileMap &Files, WriteFn &&Write) {
  for (const PackageTest &T : Tests) {
    Files["test/" + T.Name + Ext] = Write(T);
    if (T.K == PackageTest::Cmp)
      Files["test/" + T.S->Name + "-reference.txt"] =
          writeReferencePoses(M, *T.S->F, T.S->Name);
  }
}

/// "<Prefix>in[0]", ..., "<Prefix>in[N-1]": the inputs tests read.
std::vector<std::string> inputArray(size_t N, const std::string &Prefix = "");

/// `<Ind><Fn>(<Args>);` and a newline.
std::string callStatement(const std::string &Ind, const std::string &Fn,
                          const std::vector<std::string> &Args);

/// The coordinate tables of robot-defs.h: C literals separated by ", ",
/// booleans spelled \p True and \p False.
struct CoordinateLists {
  std::string Names;             ///< the joints' names
  bool AnyLimits = false;        ///< some joint has position limits
  std::string Has, Lower, Upper; ///< the position limits (0.0 where none)
};
CoordinateLists coordinateLists(const TargetModel &E, const char *True,
                                const char *False);

/// The tables of an IK test over the coordinates of \p Info: their indices,
/// the ranges targets are drawn from (one turn where unbounded) and whether
/// each is bounded (\p True, \p False).
struct IKTestLists {
  bool Pos;      ///< position IK (else velocity IK)
  IKSpace Space; ///< what of the target it solves for
  size_t K;      ///< coordinates it solves for
  std::string Coords, Lo, Hi, Bounded;
};
IKTestLists ikTestLists(const Module &M, const IKForm &F, const char *True,
                        const char *False);

/// The checks of a position IK test's errors of space \p Space: \p Pos
/// (the position error), \p Rot (the orientation error), as it has them.
std::string ikErrorChecks(IKSpace Space, const std::string &Pos,
                          const std::string &Rot);

} // namespace ilk

#endif // ILK_LIB_CODEGEN_PACKAGESKELETON_H
