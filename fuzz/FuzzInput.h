//===- FuzzInput.h - The fuzzed bytes as a source file ----------*- C++ -*-===//
//
// What every fuzz target starts with: the input as a named buffer of a
// source manager, and a diagnostics engine whose output goes nowhere (the
// harnesses judge results, not messages).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_FUZZ_FUZZINPUT_H
#define ILK_FUZZ_FUZZINPUT_H

#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/SourceMgr.h"

#include <cstdint>
#include <sstream>
#include <string>

namespace ilk {

struct FuzzInput {
  FuzzInput(const char *Name, const uint8_t *Data, size_t Size) {
    Diags.setOutput(&Sink);
    File = SM.addBuffer(
        Name, std::string(reinterpret_cast<const char *>(Data), Size));
  }
  SourceMgr SM;
  DiagEngine Diags{SM};
  std::ostringstream Sink; ///< the diagnostics, for abort messages
  uint32_t File = 0;
};

} // namespace ilk

#endif // ILK_FUZZ_FUZZINPUT_H
