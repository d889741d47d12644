//===- URDFFuzzer.cpp - libFuzzer target for the URDF importer ------------===//
//
// Reads arbitrary bytes as a URDF model (ILK's checks, then urdfdom); ILK
// lowered from a model that imports (with the default query) must verify.
//
//===----------------------------------------------------------------------===//
#include "FuzzInput.h"
#include "ilk/Parse/URDF.h"

using namespace ilk;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  if (Size > 30000)
    return 0;
  FuzzInput In("fuzz.urdf", Data, Size);
  auto Model = parseURDF(In.SM, In.Diags, In.File);
  if (Model)
    checkDefaultLowering(*Model, In);
  return 0;
}
