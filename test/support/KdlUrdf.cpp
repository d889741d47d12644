//===- KdlUrdf.cpp - An Orocos KDL tree straight from urdfdom -------------===//
#include "KdlUrdf.h"

#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <limits>
#include <sstream>

using namespace ilk;

static KDL::Vector toKdl(const urdf::Vector3 &V) {
  return KDL::Vector(V.x, V.y, V.z);
}

static KDL::Frame toKdl(const urdf::Pose &P) {
  return KDL::Frame(KDL::Rotation::Quaternion(P.rotation.x, P.rotation.y,
                                              P.rotation.z, P.rotation.w),
                    toKdl(P.position));
}

static KDL::Joint toKdl(const urdf::Joint &J) {
  KDL::Frame F = toKdl(J.parent_to_joint_origin_transform);
  switch (J.type) {
  case urdf::Joint::REVOLUTE:
  case urdf::Joint::CONTINUOUS:
    return KDL::Joint(J.name, F.p, F.M * toKdl(J.axis), KDL::Joint::RotAxis);
  case urdf::Joint::PRISMATIC:
    return KDL::Joint(J.name, F.p, F.M * toKdl(J.axis), KDL::Joint::TransAxis);
  default:
    return KDL::Joint(J.name, KDL::Joint::Fixed);
  }
}

/// As kdl_parser: mass and centre of mass from the inertial origin, the
/// tensor (about the centre of mass, in the inertial frame) rotated into the
/// link frame.
static KDL::RigidBodyInertia toKdl(const urdf::InertialSharedPtr &I) {
  if (!I)
    return KDL::RigidBodyInertia::Zero();
  KDL::Frame O = toKdl(I->origin);
  KDL::RotationalInertia Ic(I->ixx, I->iyy, I->izz, I->ixy, I->ixz, I->iyz);
  KDL::RigidBodyInertia AtCoM(0, KDL::Vector::Zero(), Ic);
  return KDL::RigidBodyInertia(I->mass, O.p,
                               (O.M * AtCoM).getRotationalInertia());
}

static bool addChildren(const urdf::Link &L, KDL::Tree &T, std::string &Err) {
  for (const auto &C : L.child_links) {
    const urdf::Joint &J = *C->parent_joint;
    KDL::Segment S(C->name, toKdl(J), toKdl(J.parent_to_joint_origin_transform),
                   toKdl(C->inertial));
    if (!T.addSegment(S, L.name)) {
      Err = "KDL refused segment " + C->name;
      return false;
    }
    if (!addChildren(*C, T, Err))
      return false;
  }
  return true;
}

bool ilk::buildKdlTree(const urdf::ModelInterface &U, KDL::Tree &Out,
                       std::string &Err) {
  urdf::LinkConstSharedPtr Root = U.getRoot();
  if (!Root) {
    Err = "no root link";
    return false;
  }
  Out = KDL::Tree(Root->name);
  return addChildren(*Root, Out, Err);
}

bool KdlTreeDynamics::load(const std::string &Path, const RobotModel &RM,
                           std::string &Err) {
  std::ifstream In(Path);
  std::stringstream SS;
  SS << In.rdbuf();
  urdf::ModelInterfaceSharedPtr U = urdf::parseURDF(SS.str());
  if (!U) {
    Err = "urdfdom refused " + Path;
    return false;
  }
  if (!buildKdlTree(*U, Tree, Err))
    return false;
  for (const auto &[Name, Seg] : Tree.getSegments()) {
    const KDL::Joint &J = Seg.segment.getJoint();
    if (J.getType() == KDL::Joint::None)
      continue;
    int JI = RM.findJoint(J.getName());
    if (JI < 0) {
      Err = "ILK has no joint " + J.getName();
      return false;
    }
    Map Mp{GetTreeElementQNr(Seg), 0, 1, 0};
    const ModelJoint *MJ = &RM.Joints[size_t(JI)];
    while (MJ->MimicOf >= 0) {
      Mp.Offset = Mp.Scale * MJ->MimicOffset + Mp.Offset;
      Mp.Scale *= MJ->MimicMultiplier;
      MJ = &RM.Joints[size_t(MJ->MimicOf)];
    }
    Mp.Coord = MJ->Coord;
    Joints.push_back(Mp);
  }
  Solver =
      std::make_shared<KDL::TreeIdSolver_RNE>(Tree, KDL::Vector(0, 0, -9.81));
  unsigned N = Tree.getNrOfJoints();
  Kq.resize(N), Kqd.resize(N), Kqdd.resize(N), Tau.resize(N);
  return true;
}

Eigen::VectorXd KdlTreeDynamics::id(const Eigen::VectorXd &Q,
                                    const Eigen::VectorXd &Qd,
                                    const Eigen::VectorXd &Qdd,
                                    double G) const {
  Eigen::VectorXd Out(Q.size());
  if (G == 9.81) {
    id(Q, Qd, Qdd, Out);
    return Out;
  }
  if (!OtherSolver || OtherG != G) {
    OtherSolver =
        std::make_shared<KDL::TreeIdSolver_RNE>(Tree, KDL::Vector(0, 0, -G));
    OtherG = G;
  }
  run(*OtherSolver, Q, Qd, Qdd, Out);
  return Out;
}

void KdlTreeDynamics::id(const Eigen::VectorXd &Q, const Eigen::VectorXd &Qd,
                         const Eigen::VectorXd &Qdd,
                         Eigen::VectorXd &Out) const {
  run(*Solver, Q, Qd, Qdd, Out);
}

void KdlTreeDynamics::run(KDL::TreeIdSolver_RNE &S, const Eigen::VectorXd &Q,
                          const Eigen::VectorXd &Qd, const Eigen::VectorXd &Qdd,
                          Eigen::VectorXd &Out) const {
  for (const Map &Mp : Joints) {
    Kq(Mp.QNr) = Mp.Scale * Q(Mp.Coord) + Mp.Offset;
    Kqd(Mp.QNr) = Mp.Scale * Qd(Mp.Coord);
    Kqdd(Mp.QNr) = Mp.Scale * Qdd(Mp.Coord);
  }
  Out.setZero();
  if (S.CartToJnt(Kq, Kqd, Kqdd, Ext, Tau) < 0) {
    Out.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  for (const Map &Mp : Joints)
    Out(Mp.Coord) += Mp.Scale * Tau(Mp.QNr);
}
