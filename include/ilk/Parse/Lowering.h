//===- Lowering.h - From a robot and a query to an ILK module ---*- C++ -*-===//
//
// The module's facts are the model's frames and movable joints; each forward
// solver of the query becomes a function, and each IK solver gets the forward
// solver it needs (pose and Jacobian of its frame pair), reusing an identical
// one the query already has. How outputs are computed (docs/Frontend.md):
//  - pose(A wrt B): composed along the tree path from A to B out of constant
//    poses and joint poses, memoized per (frame, reference) so every prefix
//    shared by several outputs is computed once;
//  - Jacobian(A wrt B in C): one jac.col per joint on the path (polarity -1
//    for joints crossed going up the tree), from the poses of the joint
//    frames and of A wrt C, summed per coordinate, in coordinate order;
//  - twist and acceleration (A wrt B in C): the body motion propagated from
//    B to A joint by joint (transport, then add the joint's twist), then
//    rotated into C.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_PARSE_LOWERING_H
#define ILK_PARSE_LOWERING_H

#include "ilk/IR/IR.h"
#include "ilk/Parse/Query.h"
#include "ilk/Parse/RobotModel.h"

#include <memory>

namespace ilk {

/// Lowers \p Q on \p M. Returns null after reporting located errors.
std::unique_ptr<Module> lowerToILK(const RobotModel &M, const Query &Q,
                                   SymbolTable &Syms, DiagEngine &Diags);

/// ilkc --info: which closed-form IK family (docs/IK.md) the chain from
/// frame \p Ref out to frame \p Target is in, or why it is in none. Chains
/// of 3 joints are tried for position, of 6 for the pose, of 7 for the pose
/// with each joint in turn given (`free:`).
std::string describeClosedForm(const RobotModel &M, const std::string &Target,
                               const std::string &Ref);

/// What the query made when none is given holds (ilkc --frames, --wrt).
struct DefaultQueryOptions {
  std::vector<FrameRef> Frames; ///< empty: every link and user frame
  FrameRef Wrt;                 ///< empty: the root link
};

/// The query used when none is given (docs/Frontend.md, "No query"): one
/// forward solver `fk` with the pose of every link and user frame (or of
/// \p O.Frames) wrt the root (or \p O.Wrt), and the Jacobian of every leaf
/// link (or of each of \p O.Frames) that some joint moves relative to it.
Query getDefaultQuery(const RobotModel &M, const DefaultQueryOptions &O = {});

} // namespace ilk

#endif // ILK_PARSE_LOWERING_H
