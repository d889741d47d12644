//===- C99Runtime.h - The C99 runtime a package carries ---------*- C++ -*-===//
//
// A C99 package is self-contained: the runtime files its code needs
// (runtime/c99/ilk in the source tree) are embedded into the compiler at
// build time and written into every package, under ilk/.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_CODEGEN_C99RUNTIME_H
#define ILK_CODEGEN_C99RUNTIME_H

#include <string>
#include <utility>
#include <vector>

namespace ilk {

/// The runtime files ("ilk/ilk_types.h", ...) and their text, in name
/// order; the IK files only \p WithIK.
std::vector<std::pair<std::string, std::string>>
getC99RuntimeFiles(bool WithIK);

} // namespace ilk

#endif // ILK_CODEGEN_C99RUNTIME_H
