//===- KdlModel.cpp - An Orocos KDL chain of an ILK robot model -----------===//
#include "KdlModel.h"

#include <algorithm>

using namespace ilk;

static KDL::Frame toKdl(const RigidPose &P) {
  const Eigen::Matrix3d &R = P.R;
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1),
                                  R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(P.P(0), P.P(1), P.P(2)));
}

bool ilk::buildKdlChain(const RobotModel &M, const std::string &Base,
                        const std::string &Tip, KdlChain &Out,
                        std::string &Err) {
  int B = M.findLink(Base), T = M.findLink(Tip);
  if (B < 0 || T < 0) {
    Err = "no link '" + (B < 0 ? Base : Tip) + "'";
    return false;
  }
  std::vector<int> Path; // joints from Tip up to Base
  for (int L = T; L != B;) {
    int J = M.Links[L].ParentJoint;
    if (J < 0) {
      Err = "'" + Tip + "' does not descend from '" + Base + "'";
      return false;
    }
    Path.push_back(J);
    L = M.Joints[J].Parent;
  }
  std::reverse(Path.begin(), Path.end());
  Out = KdlChain();
  for (int J : Path) {
    const ModelJoint &MJ = M.Joints[J];
    KDL::Frame Origin = toKdl(MJ.Origin);
    KDL::Vector Axis =
        Origin.M * KDL::Vector(MJ.Axis(0), MJ.Axis(1), MJ.Axis(2));
    KDL::Joint KJ(MJ.Name, KDL::Joint::Fixed);
    if (MJ.Kind != ModelJointKind::Fixed) {
      KJ = KDL::Joint(MJ.Name, Origin.p, Axis,
                      MJ.Kind == ModelJointKind::Revolute
                          ? KDL::Joint::RotAxis
                          : KDL::Joint::TransAxis);
      if (MJ.MimicOf >= 0)
        Out.Joints.push_back(
            {M.Joints[MJ.MimicOf].Coord, MJ.MimicMultiplier, MJ.MimicOffset});
      else
        Out.Joints.push_back({MJ.Coord, 1.0, 0.0});
    }
    // As kdl_parser: the segment's tip is the child link frame, and the
    // child link's inertia (about its centre of mass) is the segment's.
    LinkInertia LI = getLinkInertia(M.Links[MJ.Child]);
    const Eigen::Matrix3d &I = LI.AboutCoM;
    KDL::RigidBodyInertia RB(LI.Mass,
                             KDL::Vector(LI.CoM(0), LI.CoM(1), LI.CoM(2)),
                             KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2),
                                                    I(0, 1), I(0, 2), I(1, 2)));
    Out.Chain.addSegment(KDL::Segment(M.Links[MJ.Child].Name, KJ, Origin, RB));
  }
  return true;
}

void KdlChain::toKdl(const Eigen::VectorXd &Q, KDL::JntArray &Out) const {
  Out.resize(unsigned(Joints.size()));
  for (size_t I = 0; I < Joints.size(); ++I)
    Out(unsigned(I)) = Joints[I].Scale * Q(Joints[I].Coord) + Joints[I].Offset;
}

Eigen::MatrixXd KdlChain::fromKdl(const KDL::Jacobian &J) const {
  std::vector<int> Coords;
  for (const Map &Mp : Joints)
    Coords.push_back(Mp.Coord);
  std::sort(Coords.begin(), Coords.end());
  Coords.erase(std::unique(Coords.begin(), Coords.end()), Coords.end());
  Eigen::MatrixXd Out = Eigen::MatrixXd::Zero(6, Eigen::Index(Coords.size()));
  for (size_t I = 0; I < Joints.size(); ++I) {
    auto Col = std::lower_bound(Coords.begin(), Coords.end(), Joints[I].Coord) -
               Coords.begin();
    for (int R = 0; R < 6; ++R)
      Out((R + 3) % 6, Col) += Joints[I].Scale * J(unsigned(R), unsigned(I));
  }
  return Out;
}

Eigen::Matrix4d ilk::toMatrix(const KDL::Frame &F) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int R = 0; R < 3; ++R) {
    for (int C = 0; C < 3; ++C)
      T(R, C) = F.M(R, C);
    T(R, 3) = F.p(R);
  }
  return T;
}
