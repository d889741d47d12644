//===- TasteConfigFuzzer.cpp - libFuzzer target for TASTE configs ---------===//
//
// Reads arbitrary bytes as a TASTE config.yml; the reader must report or
// accept without crashing or hanging, and what it accepts must hold the
// required fields.
//
//===----------------------------------------------------------------------===//
#include "FuzzInput.h"
#include "ilk/Taste/TasteConfig.h"

using namespace ilk;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  if (Size > 20000)
    return 0;
  FuzzInput In("config.yml", Data, Size);
  TasteConfig C;
  if (!readTasteConfig(In.File, In.SM, In.Diags, C))
    return 0;
  if (!C.BlockName.Given || !C.RobotName.Given || C.Functions.empty() ||
      !isTasteInterfaceType(C.InterfaceType.Value)) {
    std::fprintf(stderr, "accepted a config without its required fields\n");
    std::abort();
  }
  return 0;
}
