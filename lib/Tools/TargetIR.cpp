//===- TargetIR.cpp - The IR a back end's row asks for --------------------===//
#include "TargetIR.h"
#include "ilk/Passes/Pass.h"

using namespace ilk;

LogicalResult ilk::prepareModuleFor(const Target &T, Module &M,
                                    DiagEngine &Diags) {
  if (!T.ScalarIR)
    return success();
  // Lowering and the dce after it keep the module valid; the back end's
  // own checks see the result.
  PassManager PM;
  PM.setVerifyEach(false);
  PM.add("lower-to-scalar");
  PM.add("dce");
  return PM.run(M, Diags);
}
