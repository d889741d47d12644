//===- RobotModel.cpp - A robot's links, joints and frames ----------------===//
#include "ilk/Parse/RobotModel.h"
#include "ilk/IR/Geometry.h"
#include "ilk/Support/Format.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <unordered_map>

using namespace ilk;
using Eigen::Matrix3d;

static Matrix3d rotX(double A) {
  double C = exactCos(A), S = exactSin(A);
  Matrix3d R;
  R << 1, 0, 0, 0, C, -S, 0, S, C;
  return R;
}
static Matrix3d rotY(double A) {
  double C = exactCos(A), S = exactSin(A);
  Matrix3d R;
  R << C, 0, S, 0, 1, 0, -S, 0, C;
  return R;
}
static Matrix3d rotZ(double A) {
  double C = exactCos(A), S = exactSin(A);
  Matrix3d R;
  R << C, -S, 0, S, C, 0, 0, 0, 1;
  return R;
}

RigidPose ilk::poseFromKinDSL(const double T[3], const double R[3]) {
  RigidPose P;
  P.R = rotX(R[0]) * rotY(R[1]) * rotZ(R[2]);
  P.P = Eigen::Vector3d(T[0], T[1], T[2]);
  return P;
}

RigidPose ilk::poseFromURDF(const double Xyz[3], const double Rpy[3]) {
  RigidPose P;
  P.R = rotZ(Rpy[2]) * rotY(Rpy[1]) * rotX(Rpy[0]);
  P.P = Eigen::Vector3d(Xyz[0], Xyz[1], Xyz[2]);
  return P;
}

// Both decompositions take the middle angle from atan2 (well conditioned
// near +-pi/2, where asin is not), the first from the matrix, and the last
// from what remains once the other two are undone, so that their combination
// is exact even near gimbal lock, where each alone is ill-determined.
Eigen::Vector3d ilk::kinDSLAnglesOf(const Eigen::Matrix3d &R) {
  // R = Rx(a) Ry(b) Rz(c); third column = (sin b, -sin a cos b, cos a cos b).
  double B = std::atan2(R(0, 2), std::hypot(R(0, 0), R(0, 1)));
  double A = std::atan2(-R(1, 2), R(2, 2));
  Eigen::Matrix3d Rz = rotY(B).transpose() * rotX(A).transpose() * R;
  return Eigen::Vector3d(A, B, std::atan2(Rz(1, 0), Rz(0, 0)));
}

Eigen::Vector3d ilk::urdfRpyOf(const Eigen::Matrix3d &R) {
  // R = Rz(y) Ry(p) Rx(r); first column = (cos y cos p, sin y cos p, -sin p).
  double P = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  double Y = std::atan2(R(1, 0), R(0, 0));
  Eigen::Matrix3d Rx = rotY(P).transpose() * rotZ(Y).transpose() * R;
  return Eigen::Vector3d(std::atan2(Rx(2, 1), Rx(1, 1)), P, Y);
}

void RobotModel::setFloatingBase() {
  if (FloatingBase)
    return;
  FloatingBase = true;
  FloatingLoc = Loc;
}

std::string RobotModel::getFloatingJointName() const {
  return FloatingJointName.empty() ? Links[0].Name + "_floating"
                                   : FloatingJointName;
}

int RobotModel::findLink(const std::string &N) const {
  for (size_t I = 0; I < Links.size(); ++I)
    if (Links[I].Name == N)
      return int(I);
  return -1;
}

int RobotModel::findJoint(const std::string &N) const {
  for (size_t I = 0; I < Joints.size(); ++I)
    if (Joints[I].Name == N)
      return int(I);
  return -1;
}

unsigned RobotModel::getNumDofs() const { return NumDofs; }

std::vector<int> RobotModel::getCoordJoints() const {
  std::vector<int> Out(getNumDofs(), -1);
  for (size_t I = 0; I < Joints.size(); ++I)
    if (Joints[I].Coord >= 0)
      Out[Joints[I].Coord] = int(I);
  return Out;
}

bool RobotModel::computeFrames(DiagEngine *Diags) {
  Frames.clear();
  Shadowed.clear();
  bool Fr = Source == Format::KinDSL;
  auto Spelled = [&](const std::string &N) { return Fr ? "fr_" + N : N; };
  std::unordered_map<std::string, int> Taken;
  // Link frames first, then user frames (their names are the user's), then
  // joint frames, which take the first free one of <j>, j_<j>, j_<j>_2, ...
  // so that no two frames share a name whatever the model calls things. The
  // Frames vector keeps the order links, joints, user frames.
  std::vector<ModelFrame> LinkFs, JointFs, UserFs;
  for (size_t L = 0; L < Links.size(); ++L) {
    ModelFrame F{
        ModelFrame::LinkFrame, Spelled(Links[L].Name), {}, int(L), -1, -1,
        Links[L].Loc};
    Taken.emplace(F.Name, int(LinkFs.size()));
    LinkFs.push_back(F);
  }
  bool Ok = true;
  for (size_t L = 0; L < Links.size(); ++L)
    for (size_t U = 0; U < Links[L].Frames.size(); ++U) {
      const UserFrame &UF = Links[L].Frames[U];
      auto It = Taken.find(UF.Name);
      if (It != Taken.end()) {
        Ok = false;
        if (Diags) {
          auto E = Diags->error(UF.Loc);
          E << "frame name '" << UF.Name << "' is already taken";
          const ModelFrame &By = It->second < int(LinkFs.size())
                                     ? LinkFs[It->second]
                                     : UserFs[It->second - LinkFs.size()];
          E.attachNote(By.Loc) << "by this definition";
        }
        continue;
      }
      Taken.emplace(UF.Name, int(LinkFs.size() + UserFs.size()));
      UserFs.push_back(ModelFrame{
          ModelFrame::User, UF.Name, {}, int(L), -1, int(U), UF.Loc});
    }
  for (size_t J = 0; J < Joints.size(); ++J) {
    const std::string &Base = Joints[J].Name;
    std::string Name = Spelled(Base);
    for (unsigned K = 1; Taken.count(Name); ++K)
      Name = Spelled("j_" + Base + (K > 1 ? "_" + std::to_string(K) : ""));
    Taken.emplace(Name, -1);
    JointFs.push_back(ModelFrame{
        ModelFrame::JointFrame, Name, {}, -1, int(J), -1, Joints[J].Loc});
  }
  for (auto *V : {&LinkFs, &JointFs, &UserFs})
    Frames.insert(Frames.end(), V->begin(), V->end());
  // Alternative spellings: bare names for fr_ frames, fr_ names for bare
  // ones. One that two frames would share, or that is another frame's name,
  // is dropped and remembered, so that a query using it hears why.
  std::unordered_map<std::string, int> AliasCount;
  std::vector<std::pair<int, std::string>> Cands;
  for (size_t I = 0; I < Frames.size(); ++I) {
    const ModelFrame &F = Frames[I];
    if (F.K == ModelFrame::User)
      continue;
    std::string Bare = F.K == ModelFrame::LinkFrame ? Links[F.Link].Name
                                                    : Joints[F.Joint].Name;
    std::string Alt = Fr ? Bare : "fr_" + Bare;
    if (Alt != F.Name)
      Cands.push_back({int(I), Alt});
  }
  for (auto &[I, A] : Cands)
    ++AliasCount[A];
  for (auto &[I, A] : Cands) {
    if (AliasCount[A] == 1 && !Taken.count(A))
      Frames[I].Aliases.push_back(A);
    else
      Shadowed.push_back({A, I});
  }
  NumDofs = 0;
  for (const ModelJoint &J : Joints)
    NumDofs = std::max(NumDofs, unsigned(J.Coord + 1));
  return Ok;
}

bool RobotModel::checkValues(DiagEngine &Diags) {
  bool Ok = true;
  auto InRange = [](double V) { return std::fabs(V) <= MaxModelValue; };
  auto Vec = [](const Eigen::Vector3d &V) {
    return "(" + formatNumber(V[0]) + ", " + formatNumber(V[1]) + ", " +
           formatNumber(V[2]) + ")";
  };
  auto OutOfRange = [&](Location L, const std::string &What) {
    Ok = false;
    Diags.error(L) << What << " is outside ILK's numeric range: values must "
                   << "lie within +-" << MaxModelValue
                   << " so that no kinematic quantity overflows";
  };
  auto CheckPose = [&](const RigidPose &P, Location L, const std::string &Of) {
    if (!P.P.allFinite() || !InRange(P.P.cwiseAbs().maxCoeff()))
      OutOfRange(L, "translation " + Vec(P.P) + " of " + Of);
  };
  for (const ModelJoint &J : Joints) {
    CheckPose(J.Origin, J.Loc, "joint '" + J.Name + "'");
    if (J.HasLimits && !(InRange(J.Lower) && InRange(J.Upper)))
      OutOfRange(J.Loc, "limit [" + formatNumber(J.Lower) + ", " +
                            formatNumber(J.Upper) + "] of joint '" + J.Name +
                            "'");
    if (J.MimicOf >= 0 &&
        !(InRange(J.MimicMultiplier) && InRange(J.MimicOffset)))
      OutOfRange(J.Loc, "mimic multiplier " + formatNumber(J.MimicMultiplier) +
                            " or offset " + formatNumber(J.MimicOffset) +
                            " of joint '" + J.Name + "'");
  }
  for (Link &L : Links) {
    for (const UserFrame &U : L.Frames)
      CheckPose(U.Pose, U.Loc, "frame '" + U.Name + "'");
    InertiaSpec &I = L.Inertia;
    if (!I.Present)
      continue;
    const double Moments[6] = {I.Ix, I.Iy, I.Iz, I.Ixy, I.Ixz, I.Iyz};
    bool Finite = InRange(I.Mass) && I.CoM.allFinite() &&
                  InRange(I.CoM.cwiseAbs().maxCoeff());
    for (double M : Moments)
      Finite &= std::fabs(M) <= MaxModelValue * MaxModelValue;
    if (!Finite) {
      OutOfRange(I.Loc, "the inertia of link '" + L.Name + "' (mass " +
                            formatNumber(I.Mass) + ", centre of mass " +
                            Vec(I.CoM) + ")");
      continue;
    }
    if (I.Mass < 0) {
      Ok = false;
      Diags.error(I.MassLoc.isKnown() ? I.MassLoc : I.Loc)
          << "mass of link '" << L.Name << "' must not be negative, but is "
          << I.Mass;
      continue;
    }
    // The tensor about the centre of mass (parallel axes back from the
    // reference point) must be positive semi-definite, or the exporters would
    // write an inertia no simulator accepts. (Real URDFs break the triangle
    // inequality of the principal moments by a few percent, TALOS's gripper
    // motors among them; that is left to the simulators that care.)
    Eigen::Matrix3d Io;
    Io << I.Ix, -I.Ixy, -I.Ixz, -I.Ixy, I.Iy, -I.Iyz, -I.Ixz, -I.Iyz, I.Iz;
    const Eigen::Vector3d &C = I.CoM;
    // Its eigenvalues do not depend on the axes (RefFrame's or the link's).
    Eigen::Matrix3d Ic = getLinkInertia(L).AboutCoM;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ES(Ic,
                                                      Eigen::EigenvaluesOnly);
    Eigen::Vector3d P = ES.eigenvalues();
    double Scale =
        std::max({1e-12, Io.cwiseAbs().maxCoeff(), I.Mass * C.squaredNorm()});
    bool Valid = P.minCoeff() >= -1e-9 * Scale;
    if (!Valid) {
      Diags.warning(I.Loc)
          << "the inertia of link '" << L.Name
          << "' is not physically valid (principal moments about the centre "
          << "of mass " << Vec(P) << " must not be negative); "
          << "it is dropped: the kinematics do not use it, the exporters "
          << "write none";
      I = InertiaSpec();
    }
  }
  return Ok;
}

std::vector<int> RobotModel::findAmbiguous(const std::string &N) const {
  std::vector<int> Out;
  for (const auto &[A, F] : Shadowed)
    if (A == N)
      Out.push_back(F);
  if (Out.empty())
    return Out;
  for (size_t I = 0; I < Frames.size(); ++I)
    if (Frames[I].Name == N)
      Out.insert(Out.begin(), int(I));
  if (Out.size() < 2)
    Out.clear();
  return Out;
}

int RobotModel::findFrame(const std::string &N) const {
  for (size_t I = 0; I < Frames.size(); ++I)
    if (Frames[I].Name == N)
      return int(I);
  for (size_t I = 0; I < Frames.size(); ++I)
    for (const std::string &A : Frames[I].Aliases)
      if (A == N)
        return int(I);
  return -1;
}

std::vector<std::string> RobotModel::getFrameSpellings() const {
  std::vector<std::string> Out;
  for (const ModelFrame &F : Frames) {
    Out.push_back(F.Name);
    for (const std::string &A : F.Aliases)
      Out.push_back(A);
  }
  return Out;
}

LinkInertia ilk::getLinkInertia(const Link &L) {
  LinkInertia Out;
  const InertiaSpec &I = L.Inertia;
  if (!I.Present)
    return Out;
  // KinDSL: moments about the origin of RefFrame (the link frame when
  // empty), in its coordinates, products with opposite sign; CoM in the
  // same coordinates.
  RigidPose Ref;
  for (const UserFrame &F : L.Frames)
    if (!I.RefFrame.empty() && F.Name == I.RefFrame)
      Ref = F.Pose;
  Eigen::Matrix3d Io;
  Io << I.Ix, -I.Ixy, -I.Ixz, -I.Ixy, I.Iy, -I.Iyz, -I.Ixz, -I.Iyz, I.Iz;
  const Eigen::Vector3d &C = I.CoM;
  Eigen::Matrix3d Ic =
      Io - I.Mass * (C.squaredNorm() * Eigen::Matrix3d::Identity() -
                     C * C.transpose());
  Out.Mass = I.Mass;
  Out.CoM = Ref.P + Ref.R * C;
  Out.AboutCoM = Ref.R * Ic * Ref.R.transpose();
  return Out;
}

InertiaSpec ilk::inertiaFromCoMFrame(double Mass, const RigidPose &Frame,
                                     const Eigen::Matrix3d &Ic, Location L) {
  InertiaSpec S;
  S.Present = true;
  S.Mass = Mass;
  S.Loc = L;
  const Eigen::Vector3d &C = Frame.P;
  // Rotated into the link frame, then moved to its origin (parallel axes).
  Eigen::Matrix3d Io = Frame.R * Ic * Frame.R.transpose() +
                       Mass * (C.squaredNorm() * Eigen::Matrix3d::Identity() -
                               C * C.transpose());
  S.CoM = C;
  S.Ix = Io(0, 0);
  S.Iy = Io(1, 1);
  S.Iz = Io(2, 2);
  S.Ixy = -Io(0, 1);
  S.Ixz = -Io(0, 2);
  S.Iyz = -Io(1, 2);
  return S;
}
