//===- EigenTaste.cpp - The Eigen package as a TASTE bridge sees it -------===//
#include "EigenEmitterImpl.h"
#include "ilk/CodeGen/C99Runtime.h"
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
  P.Robot = E.Robot;
  P.Dofs = E.Dofs;
  for (const EigenModel::Solver &S : E.Solvers) {
    TasteSolver T;
    T.Plan = S;
    T.Call = E.Robot + "::" + S.Name;
    T.ArgNames = S.ArgNames;
    T.OutNames = S.OutNames;
    for (const auto &A : S.F->Args)
      T.ArgTypes.push_back(Qualify(E.cppType(A->Ty)));
    for (const std::string &Ty : S.OutTypes)
      T.OutTypes.push_back(Qualify(Ty));
    P.Solvers.push_back(T);
  }
  P.Sources = {E.Robot + ".cpp"};
  P.Globals = {E.Robot};
  P.GlobalsAre = "namespace";
  P.IKPosCfg = "ilk::ik_pos_cfg";
  P.IKPosDbg = "ilk::ik_pos_dbg";
  // The bridge's conversions use the C99 runtime's dconv helpers.
  for (const auto &[Name, Text] : getC99RuntimeFiles(false))
    if (Name == "ilk/ilk_dconv.h")
      P.Runtime[Name] = Text;
  return success();
}
