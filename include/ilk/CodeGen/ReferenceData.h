//===- ReferenceData.h - Reference poses for generated tests ----*- C++ -*-===//
//
// The data a package's generated tests compare the emitted code with. It is
// computed by ILK's evaluator, the reference semantics, independent of the
// code any back end emits, so every back end's package uses the same file.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_CODEGEN_REFERENCEDATA_H
#define ILK_CODEGEN_REFERENCEDATA_H

#include "ilk/IR/IR.h"

#include <string>
#include <vector>

namespace ilk {

/// The reference poses of \p F, a function of joint states only, as text:
/// two comment lines naming \p Solver, then for 20 deterministic
/// configurations one line with the joint positions followed, per pose
/// output, by its position and row-major rotation (other joint-state
/// arguments are zero).
std::string writeReferencePoses(const Module &M, const Function &F,
                                const std::string &Solver);

/// One evaluation of a function: every argument and every output as its
/// elements, row-major (a pose 4x4, a twist [w; v], a Jacobian 6xN).
struct ReferenceCase {
  std::vector<std::vector<double>> In, Out;
};

/// \p N evaluations of \p F by ILK's evaluator at deterministic inputs of
/// every argument type: joint values in [-3, 3], poses of random rotations
/// and translations in [-1, 1], every other element in [-1, 1]. For the
/// tests of solvers the reference poses cannot drive (a floating base's
/// pose and twist).
std::vector<ReferenceCase> referenceCases(const Module &M, const Function &F,
                                          unsigned N);

} // namespace ilk

#endif // ILK_CODEGEN_REFERENCEDATA_H
