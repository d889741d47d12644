//===- RobotModel.cpp - A robot's links, joints and frames ----------------===//
#include "ilk/Parse/RobotModel.h"
#include "ilk/IR/Evaluator.h"

#include <algorithm>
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

unsigned RobotModel::getNumDofs() const {
  int N = 0;
  for (const ModelJoint &J : Joints)
    N = std::max(N, J.Coord + 1);
  return unsigned(N);
}

std::vector<int> RobotModel::getCoordJoints() const {
  std::vector<int> Out(getNumDofs(), -1);
  for (size_t I = 0; I < Joints.size(); ++I)
    if (Joints[I].Coord >= 0)
      Out[Joints[I].Coord] = int(I);
  return Out;
}

bool RobotModel::computeFrames(DiagEngine *Diags) {
  Frames.clear();
  bool Fr = Source == Format::KinDSL;
  auto Prefixed = [&](const std::string &N) { return "fr_" + N; };
  std::unordered_map<std::string, int> Taken;
  for (size_t L = 0; L < Links.size(); ++L) {
    ModelFrame F{ModelFrame::LinkFrame, Fr ? Prefixed(Links[L].Name)
                                          : Links[L].Name,
                 {}, int(L), -1, -1, Links[L].Loc};
    Taken[F.Name] = int(Frames.size());
    Frames.push_back(F);
  }
  for (size_t J = 0; J < Joints.size(); ++J) {
    std::string Base = Joints[J].Name;
    std::string Name = Fr ? Prefixed(Base) : Base;
    if (Taken.count(Name))
      Name = Fr ? Prefixed("j_" + Base) : "j_" + Base;
    ModelFrame F{ModelFrame::JointFrame, Name, {}, -1, int(J), -1,
                 Joints[J].Loc};
    Taken[F.Name] = int(Frames.size());
    Frames.push_back(F);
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
          E.attachNote(Frames[It->second].Loc) << "by this definition";
        }
        continue;
      }
      ModelFrame F{ModelFrame::User, UF.Name, {}, int(L), -1, int(U), UF.Loc};
      Taken[F.Name] = int(Frames.size());
      Frames.push_back(F);
    }
  // Alternative spellings: bare names for fr_ frames, fr_ names for bare
  // ones; an alias that is ambiguous or shadows a name is dropped.
  std::unordered_map<std::string, int> AliasCount;
  std::vector<std::pair<int, std::string>> Cands;
  for (size_t I = 0; I < Frames.size(); ++I) {
    const ModelFrame &F = Frames[I];
    if (F.K == ModelFrame::User)
      continue;
    std::string Bare = F.K == ModelFrame::LinkFrame ? Links[F.Link].Name
                                                    : Joints[F.Joint].Name;
    std::string Alt = Fr ? Bare : Prefixed(Bare);
    if (Alt != F.Name)
      Cands.push_back({int(I), Alt});
  }
  for (auto &[I, A] : Cands)
    ++AliasCount[A];
  for (auto &[I, A] : Cands)
    if (AliasCount[A] == 1 && !Taken.count(A))
      Frames[I].Aliases.push_back(A);
  return Ok;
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
