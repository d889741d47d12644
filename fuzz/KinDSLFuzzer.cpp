//===- KinDSLFuzzer.cpp - libFuzzer target for KinDSL models --------------===//
//
// Parses arbitrary bytes as a KinDSL model; ILK lowered from a model that
// parses (with the default query) must verify. Lowering may refuse a valid
// model (one without moving joints) with an error.
//
//===----------------------------------------------------------------------===//
#include "FuzzInput.h"
#include "ilk/IR/Verifier.h"
#include "ilk/Parse/Frontend.h"
#include "ilk/Parse/Lowering.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

using namespace ilk;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  if (Size > 20000)
    return 0;
  FuzzInput In("fuzz.kindsl", Data, Size);
  SourceMgr &SM = In.SM;
  DiagEngine &Diags = In.Diags;
  std::ostringstream &Sink = In.Sink;
  const uint32_t F = In.File;
  auto Model = parseKinDSL(SM, Diags, F, ParamSet());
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
