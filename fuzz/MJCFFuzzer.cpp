//===- MJCFFuzzer.cpp - libFuzzer target for the MJCF importer ------------===//
//
// Reads arbitrary bytes as an MJCF model (relative <include>s name files of
// a folder that does not exist, absolute ones existing files, which must be
// regular: not /dev/zero); ILK
// lowered from a model that imports (with the default query) must verify.
//
//===----------------------------------------------------------------------===//
#include "FuzzInput.h"
#include "ilk/IR/Verifier.h"
#include "ilk/Parse/Lowering.h"
#include "ilk/Parse/MJCF.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

using namespace ilk;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  if (Size > 30000)
    return 0;
  FuzzInput In("/nonexistent-ilk-fuzz/fuzz.xml", Data, Size);
  SourceMgr &SM = In.SM;
  DiagEngine &Diags = In.Diags;
  std::ostringstream &Sink = In.Sink;
  const uint32_t F = In.File;
  auto Model = parseMJCF(SM, Diags, F);
  if (!Model)
    return 0;
  SymbolTable Syms;
  auto M = lowerToILK(*Model, getDefaultQuery(*Model), Syms, Diags);
  if (M && failed(verifyModule(*M, Diags))) {
    std::fprintf(stderr, "lowered ILK does not verify:\n%s\n",
                 Sink.str().c_str());
    std::abort();
  }
  return 0;
}
