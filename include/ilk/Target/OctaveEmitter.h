//===- OctaveEmitter.h - ILK to Octave/MATLAB array code --------*- C++ -*-===//
//
// The Octave back end (docs/Octave.md): one function file per solver, array
// code over a batch of configurations (one column, or page, each) that runs
// unchanged in GNU Octave and MATLAB, a <robot>_info function and the +ilk
// runtime package. It is the array printer of the Python back end
// (CodeGen/ArrayBody.h) with another syntax.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_TARGET_OCTAVEEMITTER_H
#define ILK_TARGET_OCTAVEEMITTER_H

#include "ilk/CodeGen/CodeGenOptions.h"
#include "ilk/CodeGen/CppNames.h"
#include "ilk/IR/IR.h"
#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/PackageDirectory.h"

#include <string>

namespace ilk {

/// Emits the Octave package of verified module \p M, lowered to scalars
/// (Targets.def, ScalarIR), into \p Files; \p PackageName, when given,
/// receives the robot's name its functions are prefixed with.
LogicalResult emitOctavePackage(const Module &M, DiagEngine &Diags,
                                const CodeGenOptions &Opts, FileMap &Files,
                                std::string *PackageName = nullptr);

/// A MATLAB identifier for \p Name (letters, digits, '_', starting with a
/// letter, at most 63 characters, no keyword), unique in \p Scope.
std::string octaveIdentifier(NameScope &Scope, const std::string &Name);

} // namespace ilk

#endif // ILK_TARGET_OCTAVEEMITTER_H
