//===- FuzzInput.h - The fuzzed bytes as a source file ----------*- C++ -*-===//
//
// What every fuzz target starts with: the input as a named buffer of a
// source manager, and a diagnostics engine whose output goes nowhere (the
// harnesses judge results, not messages); and what the model importers'
// targets end with: a model that imports lowers to ILK that verifies, for
// the default query and for the dynamics solvers.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_FUZZ_FUZZINPUT_H
#define ILK_FUZZ_FUZZINPUT_H

#include "ilk/IR/Verifier.h"
#include "ilk/Parse/Lowering.h"
#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/SourceMgr.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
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

/// Lowers \p Model with the default query, and with every dynamics solver
/// (which read the inertias); aborts when a result does not verify (the
/// front end let through a model lowering cannot handle).
inline void checkDefaultLowering(const RobotModel &Model, FuzzInput &In) {
  Query Dyn;
  for (DynamicsKind K :
       {DynamicsKind::Inverse, DynamicsKind::Gravity, DynamicsKind::Bias,
        DynamicsKind::MassMatrix, DynamicsKind::Forward}) {
    SolverSpec S;
    S.K = SolverSpec::Dynamics;
    S.DynKind = K;
    S.Name = std::string("dyn") + getDynamicsKeyword(K);
    Dyn.Solvers.push_back(S);
  }
  for (const Query &Q : {getDefaultQuery(Model), Dyn}) {
    SymbolTable Syms;
    auto M = lowerToILK(Model, Q, Syms, In.Diags);
    if (M && failed(verifyModule(*M, In.Diags))) {
      std::fprintf(stderr, "lowered ILK does not verify:\n%s\n",
                   In.Sink.str().c_str());
      std::abort();
    }
  }
}

} // namespace ilk

#endif // ILK_FUZZ_FUZZINPUT_H
