//===- TargetIR.h - The IR a back end's row asks for ------------*- C++ -*-===//
#ifndef ILK_LIB_TOOLS_TARGETIR_H
#define ILK_LIB_TOOLS_TARGETIR_H

#include "ilk/Target/Targets.h"

namespace ilk {

/// Turns verified module \p M into the IR target \p T takes (its
/// Targets.def row): lowered to scalars (lower-to-scalar, dce) for a
/// ScalarIR target, else as it is. The drivers call it before T.Emit, so
/// that no back end runs passes of its own.
LogicalResult prepareModuleFor(const Target &T, Module &M, DiagEngine &Diags);

} // namespace ilk

#endif // ILK_LIB_TOOLS_TARGETIR_H
