//===- FrameGraph.h - Queries on a module's frame tree ----------*- C++ -*-===//
//
// The frames of a module form a forest: each frame is rigidly attached to its
// parent or moved relative to it by one joint. FrameGraph answers the
// questions the verifier and the front end ask in constant or path time:
// which rigid body a frame belongs to, which joints lie between two frames
// and in which direction they are crossed.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_IR_FRAMEGRAPH_H
#define ILK_IR_FRAMEGRAPH_H

#include "ilk/IR/IR.h"

#include <vector>

namespace ilk {

class FrameGraph {
public:
  explicit FrameGraph(const Module &M);

  /// The topmost frame of the rigid body \p F belongs to (frames connected
  /// by rigid attachments share it).
  int getBody(int F) const { return Body[F]; }
  bool sameBody(int A, int B) const { return Body[A] == Body[B]; }
  /// True if \p A is \p B or one of its ancestors.
  bool isAncestor(int A, int B) const {
    return In[A] <= In[B] && Out[B] <= Out[A];
  }
  int getRoot(int F) const { return Root[F]; }
  bool connected(int A, int B) const { return Root[A] == Root[B]; }
  /// The frame a joint is attached to (its joint frame) and the frame it
  /// moves (the successor), or -1 when no frame names the joint.
  int getJointFrame(int J) const { return JointFrame[J]; }
  int getSuccessorFrame(int J) const { return JointSucc[J]; }
  /// Whether joint op \p O (pose.joint, twist.joint, accel.joint, of a
  /// verified module) is its joint's motion, the successor frame wrt the
  /// joint frame, rather than the inverse one.
  bool isForwardJointOp(const Op &O) const;

  /// Polarity of joint \p J in the relative motion of \p Target wrt \p Ref:
  /// +1 if walking from Ref to Target crosses it from its joint frame to its
  /// successor, -1 if the other way round, 0 if it is not on the path.
  int getPolarity(int J, int Target, int Ref) const;

  struct Step {
    int From, To; ///< consecutive frames on the path
    int Joint;    ///< joint of the edge, or -1 for a rigid attachment
    int Polarity; ///< +1 crossing the joint forward, -1 backward, 0 rigid
  };
  /// The edges walked from \p From to \p To (both must be connected).
  std::vector<Step> getPath(int From, int To) const;
  /// Joints crossed between Ref and Target, in path order from Ref.
  std::vector<Step> getJointSteps(int Target, int Ref) const;
  /// Whether the path between \p Target and \p Ref crosses a free joint
  /// (the floating base), whose six columns precede the coordinates' in
  /// their Jacobian.
  bool crossesFreeJoint(int Target, int Ref) const;
  /// Distinct joint coordinates on the path, ascending: the columns of a
  /// Jacobian of Target wrt Ref after the floating base's.
  std::vector<uint32_t> getPathCoords(const Module &M, int Target,
                                      int Ref) const;

private:
  const Module &M;
  std::vector<int> Body, Root, Depth, In, Out, JointFrame, JointSucc;
};

} // namespace ilk

#endif // ILK_IR_FRAMEGRAPH_H
