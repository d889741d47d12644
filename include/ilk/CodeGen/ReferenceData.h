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

namespace ilk {

/// The reference poses of \p F, a function of joint states only, as text:
/// two comment lines naming \p Solver, then for 20 deterministic
/// configurations one line with the joint positions followed, per pose
/// output, by its position and row-major rotation (other joint-state
/// arguments are zero).
std::string writeReferencePoses(const Module &M, const Function &F,
                                const std::string &Solver);

} // namespace ilk

#endif // ILK_CODEGEN_REFERENCEDATA_H
