//===- IRFuzzer.cpp - libFuzzer target for the ILK parser and verifier ----===//
//
// Parses arbitrary bytes as ILK and verifies the module. Valid modules must
// print, parse back to the same text, and survive -O2 with the verifier on;
// any failure of those invariants aborts so the fuzzer records it.
//
//===----------------------------------------------------------------------===//
#include "FuzzInput.h"
#include "ilk/IR/Parser.h"
#include "ilk/IR/Printer.h"
#include "ilk/IR/Verifier.h"
#include "ilk/Passes/Pass.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

using namespace ilk;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  if (Size > 20000)
    return 0;
  FuzzInput In("fuzz.ilk", Data, Size);
  SourceMgr &SM = In.SM;
  DiagEngine &Diags = In.Diags;
  std::ostringstream &Sink = In.Sink;
  const uint32_t File = In.File;
  SymbolTable Syms;
  auto M = parseModule(SM, Diags, Syms, File);
  if (!M || failed(verifyModule(*M, Diags)))
    return 0;
  PrintOptions PO;
  PO.NativeFile = File;
  std::string Text = printModuleToString(*M, SM, PO);
  uint32_t Again = SM.addBuffer("again.ilk", Text);
  auto M2 = parseModule(SM, Diags, Syms, Again);
  if (!M2 || failed(verifyModule(*M2, Diags))) {
    std::fprintf(stderr, "printed module does not parse:\n%s\n%s\n",
                 Text.c_str(), Sink.str().c_str());
    std::abort();
  }
  PO.NativeFile = Again;
  if (printModuleToString(*M2, SM, PO) != Text) {
    std::fprintf(stderr, "print/parse is not the identity:\n%s\n",
                 Text.c_str());
    std::abort();
  }
  PassManager PM;
  PM.add("O2");
  if (failed(PM.run(*M2, Diags))) {
    std::fprintf(stderr, "-O2 failed on a valid module:\n%s\n%s\n",
                 Text.c_str(), Sink.str().c_str());
    std::abort();
  }
  return 0;
}
