//===- QueryFuzzer.cpp - libFuzzer targets for the two query syntaxes -----===//
//
// Parses arbitrary bytes as a query (the .dtdsl language, or YAML when built
// with ILK_FUZZ_YAML) against a fixed branched robot; a query that parses
// must lower to ILK that verifies, or be rejected with an error.
//
//===----------------------------------------------------------------------===//
#include "ilk/Parse/Frontend.h"
#include "ilk/Parse/Lowering.h"

#include <cstdio>
#include <cstdlib>

using namespace ilk;

static const char *Robot = R"(Robot r {
RobotBase base { children { torso via lift } frames { mount { translation = (0,0,0.1) rotation = (0,0,0) } } }
link torso { id = 1 children { la via ls  ra via rs } frames { camera { translation = (0.05,0,0.6) rotation = (0,PI/2.0,0) } } }
link la { id = 2 children { lb via le } }
link lb { id = 3 children {} frames { tool { translation = (0.25,0,0) rotation = (0,-PI/2.0,0) } } }
link ra { id = 4 children {} }
p_joint lift { ref_frame { translation = (0,0,0.3) rotation = (0,0,0) } }
r_joint ls { ref_frame { translation = (0,0.2,0.5) rotation = (-PI/2.0,0,0) } }
r_joint le { ref_frame { translation = (0.3,0,0) rotation = (0,0,0.3) } }
r_joint rs { ref_frame { translation = (0,-0.2,0.5) rotation = (PI/2.0,0,0) } }
})";

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  if (Size > 20000)
    return 0;
  SourceMgr SM;
  DiagEngine Diags(SM);
  // Look at messages only: printed diagnostics echo the input's text.
  bool Bug = false;
  // The message must start with it: user text (a robot name) may contain
  // the words too.
  Diags.setHandler([&](const Diagnostic &D) {
    Bug |= D.Message.rfind("the front end produced invalid ILK", 0) == 0;
  });
  static std::optional<RobotModel> Model = [] {
    SourceMgr S;
    DiagEngine D(S);
    return parseKinDSL(S, D, S.addBuffer("robot.kindsl", Robot), ParamSet());
  }();
  if (!Model)
    std::abort();
  uint32_t F = SM.addBuffer(
      "fuzz.query", std::string(reinterpret_cast<const char *>(Data), Size));
#ifdef ILK_FUZZ_YAML
  auto Q = parseQueryYAML(SM, Diags, F);
#else
  auto Q = parseQueryDSL(SM, Diags, F);
#endif
  if (!Q)
    return 0;
  SymbolTable Syms;
  unsigned Before = Diags.getNumErrors();
  auto M = lowerAndVerify(*Model, *Q, Syms, Diags);
  if (!M && Diags.getNumErrors() == Before) {
    std::fprintf(stderr, "a query was rejected without an error\n");
    std::abort();
  }
  if (Bug) {
    std::fprintf(stderr, "lowering produced invalid ILK\n");
    std::abort();
  }
  return 0;
}
