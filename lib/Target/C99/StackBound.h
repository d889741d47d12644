//===- StackBound.h - Generation-time stack bounds of C99 code --*- C++ -*-===//
//
// The bound a C99 package's header states for each public solver
// (<ROBOT>_<SOLVER>_STACK_BYTES, docs/C99.md "Evidence"): a model of the
// package's own C text, computed before any compiler sees it, that
// `make evidence` then checks against what the compiler in use measures.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_LIB_TARGET_C99_STACKBOUND_H
#define ILK_LIB_TARGET_C99_STACKBOUND_H

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ilk {

/// The stack bound, in bytes, of every function in \p Roots, from the C
/// texts \p Texts (the package's sources and headers, which hold every type
/// and function the roots reach). A function's frame counts one 8-byte slot
/// per scalar of each parameter and each local (arrays by their length,
/// structs by their members, every block's locals at once), plus a fixed
/// overhead for the return address, saved registers and alignment. A root's
/// bound is the sum of the frames of every function it reaches, including
/// those whose address it takes (IK callbacks): it holds however the
/// compiler inlines, along any path. Library functions (libm) are not
/// counted. A root the model cannot size (an unknown type or array length)
/// has no entry.
std::map<std::string, uint64_t>
stackBounds(const std::vector<std::string> &Texts,
            const std::vector<std::string> &Roots);

} // namespace ilk

#endif // ILK_LIB_TARGET_C99_STACKBOUND_H
