//===- C99Taste.cpp - The C99 package as a TASTE bridge sees it -----------===//
#include "C99EmitterImpl.h"
#include "ilk/CodeGen/C99Runtime.h"
#include "ilk/Support/Format.h"
#include "ilk/Target/C99Emitter.h"

using namespace ilk;

LogicalResult ilk::describeC99Package(const Module &M, DiagEngine &Diags,
                                      const CodeGenOptions &Opts,
                                      TastePackage &P) {
  C99Model E(M, Diags, Opts);
  if (failed(E.collect()))
    return failure();
  P.Lang = TasteLang::C;
  addTasteSolvers(
      E, "",
      [&](const C99Model::Solver &S, size_t I) {
        return E.cType(S.F->Args[I]->Ty);
      },
      [&](const C99Model::Solver &S, size_t K) {
        return E.cType(S.F->Outputs[K].Ty);
      },
      P);
  P.Sources = {E.Robot + ".c"};
  for (const auto &[Name, Text] : getC99RuntimeFiles(E.anyIK()))
    if (endsWith(Name, ".c"))
      P.Sources.push_back(Name);
  P.Globals = E.Globals;
  P.GlobalsAre = "name";
  P.IKPosCfg = "ilk_ik_pos_cfg";
  P.IKPosDbg = "ilk_ik_pos_dbg";
  P.CarriesC99Runtime = true;
  return success();
}
