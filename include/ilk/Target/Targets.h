//===- Targets.h - The registry of back ends --------------------*- C++ -*-===//
//
// Every back end turns a verified module into the files of a package; the
// table (Targets.def) is the one place the tools learn which there are.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_CODEGEN_TARGETS_H
#define ILK_CODEGEN_TARGETS_H

#include "ilk/CodeGen/CodeGenOptions.h"
#include "ilk/CodeGen/TastePackage.h"
#include "ilk/IR/IR.h"
#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/PackageDirectory.h"

#include <string>
#include <vector>

namespace ilk {

/// Emits the package of verified module \p M into \p Files; reports what the
/// target cannot translate, with locations, and fails. \p PackageName, when
/// given, receives the name the package's build system knows it by.
using EmitPackageFn = LogicalResult (*)(const Module &M, DiagEngine &Diags,
                                        const CodeGenOptions &Opts,
                                        FileMap &Files,
                                        std::string *PackageName);

struct Target {
  const char *Name;
  const char *Description;
  EmitPackageFn Emit;
  /// The package finds the installed ILK runtime (ilk-runtimeConfig.cmake).
  bool UsesRuntimePackage;
  /// It prints the original tool chain's API too (--api kingen).
  bool KinGenAPI;
  /// ilkc --python adds a compiled Python module to its package.
  bool PythonModule;
  /// Describes its package to a TASTE bridge (Taste.h); null: no --taste.
  TastePackageFn Taste;
  /// It takes the module lowered to scalars (prepareModuleFor).
  bool ScalarIR;
};

/// The back ends, in table order; the first is the default.
const std::vector<Target> &getTargets();
/// The target called \p Name, or null.
const Target *findTarget(const std::string &Name);
/// "eigen, c99, python": for help texts and messages; with \p Has, only
/// the targets it accepts ("eigen or c99").
std::string listTargetNames();
std::string listTargetNames(bool (*Has)(const Target &),
                            const char *Sep = " or ");

} // namespace ilk

#endif // ILK_CODEGEN_TARGETS_H
