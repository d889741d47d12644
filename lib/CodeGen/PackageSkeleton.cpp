//===- PackageSkeleton.cpp - What the C-family packages share -------------===//
#include "ilk/CodeGen/PackageSkeleton.h"
#include "ilk/Support/Escape.h"
#include "ilk/Support/Format.h"

#include <cmath>

using namespace ilk;

std::vector<std::string> ilk::inputArray(size_t N, const std::string &Prefix) {
  std::vector<std::string> V;
  for (size_t I = 0; I < N; ++I)
    V.push_back(Prefix + "in[" + std::to_string(I) + "]");
  return V;
}

std::string ilk::callStatement(const std::string &Ind, const std::string &Fn,
                               const std::vector<std::string> &Args) {
  std::string S = Ind + Fn + "(";
  for (size_t I = 0; I < Args.size(); ++I)
    S += (I ? ", " : "") + Args[I];
  return S + ");\n";
}

CoordinateLists ilk::coordinateLists(const TargetModel &E, const char *True,
                                     const char *False) {
  CoordinateLists L;
  for (unsigned C = 0; C < E.Dofs; ++C) {
    const Joint &J = E.Plan.getCoordJoint(C);
    const std::string Sep = C ? ", " : "";
    L.Names += Sep + cppStringLiteral(E.M.str(J.Name));
    L.AnyLimits |= J.HasLimits;
    L.Has += Sep + (J.HasLimits ? True : False);
    L.Lower += Sep + cppDouble(J.HasLimits ? J.Lower : 0.0);
    L.Upper += Sep + cppDouble(J.HasLimits ? J.Upper : 0.0);
  }
  return L;
}

IKTestLists ilk::ikTestLists(const Module &M, const IKForm &F, const char *True,
                             const char *False) {
  const IKInfo &Info = F.Info;
  std::vector<double> Lo, Hi;
  getCoordLimits(M, Info.Coords, Lo, Hi);
  IKTestLists L;
  L.Pos = isPositionIK(F.IK->Kind);
  L.Space = getIKSpace(F.IK->Kind);
  L.K = Info.Coords.size();
  for (size_t C = 0; C < Info.Coords.size(); ++C) {
    const std::string Sep = C ? ", " : "";
    L.Bounded +=
        Sep + (std::isfinite(Lo[C]) && std::isfinite(Hi[C]) ? True : False);
    L.Coords += Sep + std::to_string(Info.Coords[C]);
    // Targets of unbounded coordinates are drawn from one turn.
    L.Lo += Sep + cppDouble(std::isfinite(Lo[C]) ? Lo[C] : -3.141592653589793);
    L.Hi += Sep + cppDouble(std::isfinite(Hi[C]) ? Hi[C] : 3.141592653589793);
  }
  return L;
}

std::string ilk::ikErrorChecks(IKSpace Space, const std::string &Pos,
                               const std::string &Rot) {
  return (Space != IKSpace::Angular ? Pos : "") +
         (Space != IKSpace::Linear ? Rot : "");
}
