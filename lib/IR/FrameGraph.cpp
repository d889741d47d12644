//===- FrameGraph.cpp - Queries on a module's frame tree ------------------===//
#include "ilk/IR/FrameGraph.h"
#include "ilk/Support/ErrorHandling.h"

#include <algorithm>

using namespace ilk;

FrameGraph::FrameGraph(const Module &M) : M(M) {
  size_t N = M.Frames.size();
  Body.assign(N, -1);
  Root.assign(N, -1);
  Depth.assign(N, 0);
  In.assign(N, 0);
  Out.assign(N, 0);
  JointFrame.assign(M.Joints.size(), -1);
  JointSucc.assign(M.Joints.size(), -1);
  std::vector<std::vector<int>> Children(N);
  // The verifier guarantees parents precede children.
  for (size_t I = 0; I < N; ++I) {
    const Frame &F = M.Frames[I];
    if (F.Parent < 0) {
      Body[I] = Root[I] = int(I);
      continue;
    }
    ILK_ASSERT(F.Parent < int(I), "frame parent must precede the frame");
    Children[F.Parent].push_back(int(I));
    Root[I] = Root[F.Parent];
    Depth[I] = Depth[F.Parent] + 1;
    Body[I] = F.Joint < 0 ? Body[F.Parent] : int(I);
    if (F.Joint >= 0 && F.Joint < int(M.Joints.size())) {
      JointFrame[F.Joint] = F.Parent;
      JointSucc[F.Joint] = int(I);
    }
  }
  // Euler tour for O(1) ancestor tests.
  int Clock = 0;
  std::vector<std::pair<int, size_t>> Stack;
  for (size_t R = 0; R < N; ++R) {
    if (M.Frames[R].Parent >= 0)
      continue;
    Stack.push_back({int(R), 0});
    In[R] = Clock++;
    while (!Stack.empty()) {
      auto &[F, Next] = Stack.back();
      if (Next < Children[F].size()) {
        int C = Children[F][Next++];
        In[C] = Clock++;
        Stack.push_back({C, 0});
        continue;
      }
      Out[F] = Clock++;
      Stack.pop_back();
    }
  }
}

int FrameGraph::getPolarity(int J, int Target, int Ref) const {
  int S = JointSucc[J];
  if (S < 0)
    return 0;
  bool UnderTarget = isAncestor(S, Target);
  bool UnderRef = isAncestor(S, Ref);
  if (UnderTarget == UnderRef)
    return 0;
  return UnderTarget ? 1 : -1;
}

std::vector<FrameGraph::Step> FrameGraph::getPath(int From, int To) const {
  std::vector<Step> Up, Down;
  int A = From, B = To;
  while (Depth[A] > Depth[B]) {
    const Frame &F = M.Frames[A];
    Up.push_back({A, F.Parent, F.Joint, F.Joint < 0 ? 0 : -1});
    A = F.Parent;
  }
  while (Depth[B] > Depth[A]) {
    const Frame &F = M.Frames[B];
    Down.push_back({F.Parent, B, F.Joint, F.Joint < 0 ? 0 : 1});
    B = F.Parent;
  }
  while (A != B) {
    const Frame &FA = M.Frames[A];
    const Frame &FB = M.Frames[B];
    Up.push_back({A, FA.Parent, FA.Joint, FA.Joint < 0 ? 0 : -1});
    Down.push_back({FB.Parent, B, FB.Joint, FB.Joint < 0 ? 0 : 1});
    A = FA.Parent;
    B = FB.Parent;
  }
  Up.insert(Up.end(), Down.rbegin(), Down.rend());
  return Up;
}

std::vector<FrameGraph::Step> FrameGraph::getJointSteps(int Target,
                                                        int Ref) const {
  std::vector<Step> Out;
  for (const Step &S : getPath(Ref, Target))
    if (S.Joint >= 0)
      Out.push_back(S);
  return Out;
}

std::vector<uint32_t> FrameGraph::getPathCoords(const Module &Mod, int Target,
                                                int Ref) const {
  std::vector<uint32_t> C;
  for (const Step &S : getJointSteps(Target, Ref))
    if (!Mod.Joints[S.Joint].isFree())
      C.push_back(Mod.Joints[S.Joint].Coord);
  std::sort(C.begin(), C.end());
  C.erase(std::unique(C.begin(), C.end()), C.end());
  return C;
}

bool FrameGraph::crossesFreeJoint(int Target, int Ref) const {
  for (const Step &S : getJointSteps(Target, Ref))
    if (M.Joints[S.Joint].isFree())
      return true;
  return false;
}

bool FrameGraph::isForwardJointOp(const Op &O) const {
  int J = M.findJoint(O.Sym);
  ILK_ASSERT(J >= 0, "joint op naming no joint (unverified module)");
  int S = JointSucc[J];
  ILK_ASSERT(S >= 0, "joint op of a joint no frame names (unverified module)");
  // A pose names the joint's frames; a twist or acceleration relates the
  // bodies, so its target may be any frame on the successor's body.
  const Type &T = O.getType();
  if (T.isPose())
    return M.Frames[S].Name == T.Target;
  int Target = M.findFrame(T.Target);
  ILK_ASSERT(Target >= 0, "joint op of an unknown frame (unverified module)");
  return sameBody(Target, S);
}
