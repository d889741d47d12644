//===- C99Emitter.h - ILK to C99 --------------------------------*- C++ -*-===//
//
// Translates an ILK module into the files of a C99 package (docs/C99.md):
// <robot>.h/.c with the solvers, robot-defs.h, the C99 runtime the code
// needs (runtime/c99), a CMakeLists.txt, a plain Makefile and generated
// tests. The code uses no heap, no recursion, no variable-length arrays and
// no library but <math.h>; it is checked against MISRA C:2012.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_CODEGEN_C99EMITTER_H
#define ILK_CODEGEN_C99EMITTER_H

#include "ilk/CodeGen/CodeGenOptions.h"
#include "ilk/CodeGen/TastePackage.h"
#include "ilk/IR/IR.h"
#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/PackageDirectory.h"

#include <string>

namespace ilk {

/// The C99 back end (Targets.def): emits the package of verified module
/// \p M into \p Files. Reports what the generated C cannot hold (values too
/// large for the stack) with locations and fails. \p PackageName, when
/// given, receives the CMake package name (`ilk_<robot>_c99`).
LogicalResult emitC99Package(const Module &M, DiagEngine &Diags,
                             const CodeGenOptions &Opts, FileMap &Files,
                             std::string *PackageName = nullptr);

/// The C99 package of \p M as a TASTE bridge wraps it (Targets.def).
LogicalResult describeC99Package(const Module &M, DiagEngine &Diags,
                                 const CodeGenOptions &Opts, TastePackage &P);

} // namespace ilk

#endif // ILK_CODEGEN_C99EMITTER_H
