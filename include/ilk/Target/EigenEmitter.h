//===- EigenEmitter.h - ILK to Eigen C++ ------------------------*- C++ -*-===//
//
// Translates an ILK module into the files of a C++ package (docs/CodeGen.md):
// <robot>.h/.cpp with the solvers, robot-defs.h, CMakeLists.txt, metadata.yml
// and generated tests. Geometric ops become calls into the ILK runtime,
// scalar ops plain C++ expressions, so modules at any optimization level
// translate.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_CODEGEN_EIGENEMITTER_H
#define ILK_CODEGEN_EIGENEMITTER_H

#include "ilk/CodeGen/CodeGenOptions.h"
#include "ilk/CodeGen/TastePackage.h"
#include "ilk/IR/IR.h"
#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/PackageDirectory.h"

#include <map>
#include <string>

namespace ilk {

/// The Eigen back end (Targets.def): emits the package of verified module
/// \p M into \p Files. Reports what Eigen cannot hold (fixed-size limits)
/// with locations and fails. \p PackageName, when given, receives the CMake
/// package name (`ilk_<robot>`).
LogicalResult emitEigenPackage(const Module &M, DiagEngine &Diags,
                               const CodeGenOptions &Opts, FileMap &Files,
                               std::string *PackageName = nullptr);

/// The Eigen package of \p M as a TASTE bridge wraps it (Targets.def).
LogicalResult describeEigenPackage(const Module &M, DiagEngine &Diags,
                                   const CodeGenOptions &Opts, TastePackage &P);

} // namespace ilk

#endif // ILK_CODEGEN_EIGENEMITTER_H
