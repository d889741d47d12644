//===- IK.cpp - What an inverse-kinematics op refers to -------------------===//
#include "ilk/IR/IK.h"
#include "ilk/Support/ErrorHandling.h"

#include <limits>
#include <string>

using namespace ilk;

bool ilk::isIKOp(OpKind K) { return hasProp(K, Iterative); }

bool ilk::isPositionIK(OpKind K) {
  return K == OpKind::IKPos || K == OpKind::IKPosLin || K == OpKind::IKPosAng;
}

IKSpace ilk::getIKSpace(OpKind K) {
  switch (K) {
  case OpKind::IKVelLin:
  case OpKind::IKPosLin:
    return IKSpace::Linear;
  case OpKind::IKVelAng:
  case OpKind::IKPosAng:
    return IKSpace::Angular;
  default:
    return IKSpace::Pose;
  }
}

void ilk::getCoordLimits(const Module &M, const std::vector<uint32_t> &Coords,
                         std::vector<double> &Lo, std::vector<double> &Hi) {
  Lo.assign(Coords.size(), -std::numeric_limits<double>::infinity());
  Hi.assign(Coords.size(), std::numeric_limits<double>::infinity());
  for (size_t C = 0; C < Coords.size(); ++C)
    for (const Joint &J : M.Joints)
      if (!J.isFree() && J.Coord == Coords[C] && J.Scale == 1.0 &&
          J.Offset == 0.0 && J.HasLimits)
        Lo[C] = J.Lower, Hi[C] = J.Upper;
}

/// getIKInfo's checks; \p Err says why they fail.
static bool resolveIK(const Module &M, const FrameGraph &G, const Op &O,
                      const Function *Containing, IKInfo &Out,
                      std::string &Err) {
  const Function *F = M.findFunction(O.Sym);
  std::string Name = formatSymbol(M.str(O.Sym));
  if (!F) {
    Err = "names unknown function " + Name;
    return false;
  }
  if (F == Containing) {
    Err = "cannot use the function it is in (" + Name + ")";
    return false;
  }
  for (const auto &Op : F->Body)
    if (isIKOp(Op->Kind)) {
      Err = "needs a forward function, but " + Name + " has ik ops";
      return false;
    }
  if (F->Args.size() != 1 || !F->Args[0]->Ty.isJState() ||
      F->Args[0]->Ty.N != M.getNumDofs()) {
    Err = "needs " + Name + " to take exactly one jstate<" +
          std::to_string(M.getNumDofs()) + ">";
    return false;
  }
  int Pose = -1, Jac = -1;
  for (size_t K = 0; K < F->Outputs.size(); ++K) {
    const Type &T = F->Outputs[K].Ty;
    if (T.isPose() && Pose < 0)
      Pose = int(K);
    if (T.isJac() && Jac < 0)
      Jac = int(K);
  }
  if (Pose < 0 || Jac < 0) {
    Err = "needs " + Name + " to return a pose and a Jacobian";
    return false;
  }
  const Type &P = F->Outputs[Pose].Ty, &J = F->Outputs[Jac].Ty;
  // The forward function may not be verified yet: frames may be unknown.
  int A = M.findFrame(P.Target), B = M.findFrame(P.Ref);
  int JA = M.findFrame(J.Target), JB = M.findFrame(J.Ref);
  if (A < 0 || B < 0 || JA < 0 || JB < 0 || !G.sameBody(A, JA) ||
      !G.sameBody(B, JB) || J.Point != P.Target || J.Coord != P.Ref) {
    Err = "needs the Jacobian of " + Name + " to be of the pose's frames, at " +
          formatSymbol(M.str(P.Target)) + ", in " + formatSymbol(M.str(P.Ref));
    return false;
  }
  Out.FK = F;
  Out.PoseOut = unsigned(Pose);
  Out.JacOut = unsigned(Jac);
  Out.Target = A;
  Out.Ref = B;
  Out.Coords = G.getPathCoords(M, A, B);
  if (Out.Coords.size() != J.N) {
    Err = "needs the Jacobian of " + Name +
          " to have one column per "
          "coordinate between the frames";
    return false;
  }
  return true;
}

LogicalResult ilk::getIKInfo(const Module &M, const FrameGraph &G, const Op &O,
                             const Function *Containing, IKInfo &Out,
                             DiagEngine &Diags) {
  std::string Err;
  if (resolveIK(M, G, O, Containing, Out, Err))
    return success();
  Diags.error(O.Loc) << "'" << O.getName() << "' op " << Err;
  return failure();
}

IKInfo ilk::getVerifiedIKInfo(const Module &M, const FrameGraph &G,
                              const Op &O) {
  IKInfo Info;
  std::string Err;
  bool Ok = resolveIK(M, G, O, nullptr, Info, Err);
  ILK_ASSERT(Ok, "an ik op the verifier would reject");
  return Info;
}
