//===- KdlUrdf.cpp - An Orocos KDL tree straight from urdfdom -------------===//
#include "KdlUrdf.h"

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
