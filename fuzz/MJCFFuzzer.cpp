//===- MJCFFuzzer.cpp - libFuzzer target for the MJCF importer ------------===//
//
// Reads arbitrary bytes as an MJCF model (relative <include>s name files of
// a folder that does not exist, absolute ones existing files, which must be
// regular: not /dev/zero); ILK lowered from a model that imports (with the
// default query) must verify.
//
//===----------------------------------------------------------------------===//
#include "FuzzInput.h"
#include "ilk/Parse/MJCF.h"

using namespace ilk;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  if (Size > 30000)
    return 0;
  FuzzInput In("/nonexistent-ilk-fuzz/fuzz.xml", Data, Size);
  auto Model = parseMJCF(In.SM, In.Diags, In.File);
  if (Model)
    checkDefaultLowering(*Model, In);
  return 0;
}
