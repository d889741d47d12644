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

#include "ilk/IR/IR.h"
#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/PackageDirectory.h"

#include <map>
#include <string>

namespace ilk {

struct EigenOptions {
  /// Text placed in the header banners, e.g. how the package was made.
  std::string Origin;
  /// How sines and cosines are computed: one libm call each, or all joint
  /// angles of a call at once with the runtime's vectorized polynomial
  /// (ilk/runtime/sincos.h).
  enum class Trig { Libm, Batch } TrigMode = Trig::Batch;
  /// The C++ namespace, file stem and package suffix; empty: the robot name
  /// made an identifier. Lets one program link several variants of a robot.
  std::string Namespace;
};

/// Reads the value of a --namespace option into \p Opts; false with \p Err
/// set when it is not a usable C++ identifier.
bool parseNamespace(const std::string &Name, EigenOptions &Opts,
                    std::string &Err);

/// Reads the value of a --trig option ("libm" or "batch") into \p Opts.
bool parseTrigMode(const std::string &Name, EigenOptions &Opts);

/// The help text of the --trig option, shared by the tools.
extern const char *const TrigOptionHelp;
/// The help text of the --namespace option.
extern const char *const NamespaceOptionHelp;

/// Emits the package of \p M into \p Files. Reports untranslatable ops with
/// their locations and returns failure. \p PackageName, when given, receives
/// the CMake package name (`ilk_<robot>`).
LogicalResult emitEigenPackage(const Module &M, DiagEngine &Diags,
                               const EigenOptions &Opts, FileMap &Files,
                               std::string *PackageName = nullptr);

} // namespace ilk

#endif // ILK_CODEGEN_EIGENEMITTER_H
