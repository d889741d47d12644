//===- EigenTaste.cpp - The Eigen package as a TASTE bridge sees it -------===//
#include "EigenEmitterImpl.h"
#include "ilk/Target/EigenEmitter.h"

using namespace ilk;

LogicalResult ilk::describeEigenPackage(const Module &M, DiagEngine &Diags,
                                        const CodeGenOptions &Opts,
                                        TastePackage &P) {
  EigenModel E(M, Diags, Opts);
  if (failed(E.collect()))
    return failure();
  // The bridge's code is outside the namespace: package types are
  // qualified.
  auto Qualify = [&](const std::string &Ty) {
    return Ty.find("::") == std::string::npos && Ty != "double"
               ? E.Robot + "::" + Ty
               : Ty;
  };
  P.Lang = TasteLang::Cxx;
  addTasteSolvers(
      E, E.Robot + "::",
      [&](const EigenModel::Solver &S, size_t I) {
        return Qualify(E.cppType(S.F->Args[I]->Ty));
      },
      [&](const EigenModel::Solver &S, size_t K) {
        return Qualify(S.OutTypes[K]);
      },
      P);
  P.Sources = {E.Robot + ".cpp"};
  P.Globals = {E.Robot};
  P.GlobalsAre = "namespace";
  P.IKPosCfg = "ilk::ik_pos_cfg";
  P.IKPosDbg = "ilk::ik_pos_dbg";
  return success();
}
