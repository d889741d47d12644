//===- KdlModel.h - An Orocos KDL chain of an ILK robot model ---*- C++ -*-===//
//
// The reference peer of the tests and benchmarks: the chain between two
// links of a RobotModel, built the way kdl_parser builds it from a URDF, so
// KDL computes poses, Jacobians and (from the links' inertias, ILK's reading
// of them: test/support/KdlUrdf.h reads URDFs on its own) dynamics with its
// own code from the same geometry.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_TEST_SUPPORT_KDLMODEL_H
#define ILK_TEST_SUPPORT_KDLMODEL_H

#include "ilk/Parse/RobotModel.h"

#include <Eigen/Core>
#include <kdl/chain.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include <string>
#include <vector>

namespace ilk {

struct KdlChain {
  KDL::Chain Chain;
  /// For each moving KDL joint, in chain order: its angle is
  /// Scale * q(Coord) + Offset (mimic joints share a coordinate).
  struct Map {
    int Coord;
    double Scale, Offset;
  };
  std::vector<Map> Joints;

  /// The KDL joint array for the ILK joint state \p Q.
  void toKdl(const Eigen::VectorXd &Q, KDL::JntArray &Out) const;
  /// KDL's Jacobian ([linear; angular] rows, one column per KDL joint) as
  /// ILK's: [angular; linear] rows, one column per coordinate moving the
  /// chain, in ascending order, mimic joints summed into theirs.
  Eigen::MatrixXd fromKdl(const KDL::Jacobian &J) const;
};

/// The chain from link \p Base down to link \p Tip. False with \p Err set
/// when \p Tip does not descend from \p Base.
bool buildKdlChain(const RobotModel &M, const std::string &Base,
                   const std::string &Tip, KdlChain &Out, std::string &Err);

/// The homogeneous matrix of a KDL frame.
Eigen::Matrix4d toMatrix(const KDL::Frame &F);

} // namespace ilk

#endif // ILK_TEST_SUPPORT_KDLMODEL_H
