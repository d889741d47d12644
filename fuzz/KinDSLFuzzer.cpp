//===- KinDSLFuzzer.cpp - libFuzzer target for KinDSL models --------------===//
//
// Parses arbitrary bytes as a KinDSL model; ILK lowered from a model that
// parses (with the default query) must verify. Lowering may refuse a valid
// model (one without moving joints) with an error.
//
//===----------------------------------------------------------------------===//
#include "FuzzInput.h"
#include "ilk/Parse/Frontend.h"

using namespace ilk;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  if (Size > 20000)
    return 0;
  FuzzInput In("fuzz.kindsl", Data, Size);
  auto Model = parseKinDSL(In.SM, In.Diags, In.File, ParamSet());
  if (Model)
    checkDefaultLowering(*Model, In);
  return 0;
}
