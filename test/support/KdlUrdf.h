//===- KdlUrdf.h - An Orocos KDL tree straight from urdfdom -----*- C++ -*-===//
//
// The reference for URDF models: the KDL tree built from urdfdom's model the
// way kdl_parser builds it, with nothing from ILK's importer, so tests
// compare two independent readings of the same file.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_TEST_SUPPORT_KDLURDF_H
#define ILK_TEST_SUPPORT_KDLURDF_H

#include "ilk/Parse/RobotModel.h"

#include <Eigen/Core>
#include <kdl/tree.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <urdf_model/model.h>

#include <memory>
#include <string>
#include <vector>

namespace ilk {

/// The KDL tree of \p U: one segment per link, named after it, whose joint
/// carries the URDF joint's name (fixed joints become Joint::Fixed), with the
/// link's inertia as kdl_parser reads it.
bool buildKdlTree(const urdf::ModelInterface &U, KDL::Tree &Out,
                  std::string &Err);

/// KDL's inverse dynamics (TreeIdSolver_RNE) of the URDF file of an ILK
/// model, in ILK's coordinates: a mimic joint is a KDL joint driven by its
/// leader's coordinate, and its torque is summed into that coordinate times
/// the multiplier.
class KdlTreeDynamics {
public:
  bool load(const std::string &Path, const RobotModel &RM, std::string &Err);
  /// Joint forces at (q, qd, qdd) with gravity -G along z.
  Eigen::VectorXd id(const Eigen::VectorXd &Q, const Eigen::VectorXd &Qd,
                     const Eigen::VectorXd &Qdd, double G) const;
  /// The same into \p Out (of Q's size), with gravity -9.81 along z and no
  /// allocation but KDL's own (for timings).
  void id(const Eigen::VectorXd &Q, const Eigen::VectorXd &Qd,
          const Eigen::VectorXd &Qdd, Eigen::VectorXd &Out) const;

private:
  void run(KDL::TreeIdSolver_RNE &S, const Eigen::VectorXd &Q,
           const Eigen::VectorXd &Qd, const Eigen::VectorXd &Qdd,
           Eigen::VectorXd &Out) const;
  struct Map {
    unsigned QNr;
    int Coord;
    double Scale, Offset;
  };
  KDL::Tree Tree;
  std::vector<Map> Joints;
  std::shared_ptr<KDL::TreeIdSolver_RNE> Solver; ///< gravity -9.81 along z
  /// The last other gravity asked for, and its solver (mass matrices are
  /// read with none).
  mutable std::shared_ptr<KDL::TreeIdSolver_RNE> OtherSolver;
  mutable double OtherG = 0;
  mutable KDL::JntArray Kq, Kqd, Kqdd, Tau;
  mutable KDL::WrenchMap Ext;
};

} // namespace ilk

#endif // ILK_TEST_SUPPORT_KDLURDF_H
