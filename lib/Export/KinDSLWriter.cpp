//===- KinDSLWriter.cpp - Robot models as KinDSL --------------------------===//
//
// URDF -> KinDSL in the manner of urdf2kindsl --prune-fixed-joints
// --to-frames --lump-inertia (reference report §6.1), with one choice made
// differently: a KinDSL joint moves about its frame's Z axis, so the URDF
// joint frame is rotated by the smallest rotation S taking Z onto the joint
// axis, which keeps the KinDSL frames as close to the URDF ones as possible.
// The child link's KinDSL frame then differs from its URDF frame by S^T;
// that URDF frame stays available as user frame `urdf_<link>`.
//
// A fixed joint disappears: its child link becomes a user frame of the
// nearest link that moves (named after the link), its user frames and
// children move up with it, and its inertia is lumped into that link.
//
//===----------------------------------------------------------------------===//
#include "ilk/Export/ModelExport.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/Format.h"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

using namespace ilk;

namespace {

RigidPose compose(const RigidPose &A, const RigidPose &B) {
  RigidPose C;
  C.R = A.R * B.R;
  C.P = A.R * B.P + A.P;
  return C;
}

/// The smallest rotation taking Z onto unit vector \p A.
Eigen::Matrix3d alignZ(const Eigen::Vector3d &A) {
  Eigen::Vector3d Z = Eigen::Vector3d::UnitZ();
  double C = Z.dot(A);
  if (C > 1 - 1e-15)
    return Eigen::Matrix3d::Identity();
  if (C < -1 + 1e-15)
    return Eigen::Vector3d(1, -1, -1).asDiagonal(); // Rx(pi), exactly
  Eigen::Vector3d Axis = Z.cross(A).normalized();
  return Eigen::AngleAxisd(std::acos(std::clamp(C, -1.0, 1.0)), Axis)
      .toRotationMatrix();
}

/// A body's mass, centre of mass and inertia about it, in some frame.
struct Body {
  double Mass = 0;
  Eigen::Vector3d CoM = Eigen::Vector3d::Zero();
  Eigen::Matrix3d Icom = Eigen::Matrix3d::Zero();
};

Eigen::Matrix3d shift(double M, const Eigen::Vector3d &C) {
  return M *
         (C.squaredNorm() * Eigen::Matrix3d::Identity() - C * C.transpose());
}

/// The inertia of link \p L in its own frame.
Body bodyOf(const Link &L) {
  LinkInertia LI = getLinkInertia(L);
  return {LI.Mass, LI.CoM, LI.AboutCoM};
}

/// \p B, given in a frame whose pose is \p X, in the outer frame.
Body moved(const Body &B, const RigidPose &X) {
  Body O;
  O.Mass = B.Mass;
  O.CoM = X.R * B.CoM + X.P;
  O.Icom = X.R * B.Icom * X.R.transpose();
  return O;
}

Body lumped(const std::vector<Body> &Bs) {
  Body Sum;
  for (const Body &B : Bs) {
    Sum.Mass += B.Mass;
    Sum.CoM += B.Mass * B.CoM;
  }
  if (Sum.Mass > 0)
    Sum.CoM /= Sum.Mass;
  for (const Body &B : Bs)
    Sum.Icom += B.Icom + shift(B.Mass, B.CoM - Sum.CoM);
  return Sum;
}

/// A number as KinDSL text. Import bounds every value
/// (RobotModel::checkValues), so what is derived from them is finite.
std::string num(double X) {
  ILK_ASSERT(std::isfinite(X), "exporting a non-finite number");
  if (std::abs(X) < 1e-15)
    return "0.0";
  std::string S = formatDouble(X);
  if (S.find_first_of(".e") == std::string::npos)
    S += ".0";
  return S;
}

std::string angle(double X) {
  const double Pi = M_PI;
  struct Named {
    double V;
    const char *Text;
  } Names[] = {{Pi, "PI"},           {-Pi, "-PI"},       {Pi / 2, "PI/2.0"},
               {-Pi / 2, "-PI/2.0"}, {Pi / 4, "PI/4.0"}, {-Pi / 4, "-PI/4.0"}};
  for (const Named &N : Names)
    if (std::abs(X - N.V) < 1e-12)
      return N.Text;
  return num(X);
}

class KinDSLWriter {
public:
  KinDSLWriter(const RobotModel &M, DiagEngine &Diags, std::string *Limits)
      : M(M), Diags(Diags), Limits(Limits) {}
  std::string run();

private:
  /// A KinDSL identifier for \p Name, unique in the file.
  std::string ident(const std::string &Name);
  void frameBlock(std::ostream &OS, const std::string &Name, const RigidPose &P,
                  const char *Ind);

  /// The joints' limits in the format of --joint-limits, or null.
  std::string limitsYAML();

  const RobotModel &M;
  DiagEngine &Diags;
  std::string *Limits;
  std::map<std::string, std::string> Idents;
  std::set<std::string> Used = {"fr", "PI"};
};

} // namespace

std::string KinDSLWriter::ident(const std::string &Name) {
  auto It = Idents.find(Name);
  if (It != Idents.end())
    return It->second;
  std::string Out;
  for (char C : Name) {
    if (C == '-')
      Out += "__"; // as urdf2kindsl does
    else
      Out += isIdentifierChar(C) ? C : '_';
  }
  if (Out.empty() || !isIdentifierStart(Out[0]))
    Out = "_" + Out;
  std::string Base = Out;
  for (unsigned N = 2; Used.count(Out); ++N)
    Out = Base + "_" + std::to_string(N);
  Used.insert(Out);
  Idents[Name] = Out;
  return Out;
}

void KinDSLWriter::frameBlock(std::ostream &OS, const std::string &Name,
                              const RigidPose &P, const char *Ind) {
  Eigen::Vector3d A = kinDSLAnglesOf(P.R);
  OS << Ind << Name << " {\n"
     << Ind << "    translation = (" << num(P.P(0)) << ", " << num(P.P(1))
     << ", " << num(P.P(2)) << ")\n"
     << Ind << "    rotation    = (" << angle(A(0)) << ", " << angle(A(1))
     << ", " << angle(A(2)) << ")\n"
     << Ind << "}\n";
}

std::string KinDSLWriter::run() {
  size_t NL = M.Links.size();
  // Owner: the link whose body a link is rigidly part of; ToOwner: the pose
  // of the link's (source) frame in the owner's KinDSL frame.
  std::vector<int> Owner(NL, 0);
  std::vector<RigidPose> ToOwner(NL);
  std::vector<RigidPose> JointFrame(M.Joints.size());
  std::vector<int> Order; // links depth-first
  std::vector<int> Stack = {0};
  while (!Stack.empty()) {
    int L = Stack.back();
    Stack.pop_back();
    Order.push_back(L);
    const auto &Kids = M.Links[L].ChildJoints;
    for (auto It = Kids.rbegin(); It != Kids.rend(); ++It) {
      const ModelJoint &J = M.Joints[*It];
      RigidPose InOwner = compose(ToOwner[L], J.Origin);
      if (J.Kind == ModelJointKind::Fixed) {
        Owner[J.Child] = Owner[L];
        ToOwner[J.Child] = InOwner;
      } else {
        Eigen::Matrix3d S = alignZ(J.Axis.normalized());
        JointFrame[*It].R = InOwner.R * S;
        JointFrame[*It].P = InOwner.P;
        Owner[J.Child] = J.Child;
        ToOwner[J.Child].R = S.transpose();
        if (J.MimicOf >= 0)
          Diags.warning(J.Loc)
              << "KinDSL has no mimic joints: joint '" << J.Name
              << "' becomes an independent coordinate (it follows '"
              << M.Joints[J.MimicOf].Name << "' in the source model)";
      }
      Stack.push_back(J.Child);
    }
  }
  // Kept links in depth-first order get the ids.
  std::vector<int> Kept;
  for (int L : Order)
    if (Owner[L] == L)
      Kept.push_back(L);
  if (Kept.size() < 2) {
    // KinDSL needs a link and a joint besides the base.
    Diags.error(M.Loc) << "robot '" << M.Name
                       << "' has no moving joints: KinDSL cannot describe it "
                          "(a KinDSL robot has at least one link and one "
                          "joint besides its base)";
    return "";
  }
  for (int L : Kept)
    ident(M.Links[L].Name);
  for (const ModelJoint &J : M.Joints)
    if (J.Kind != ModelJointKind::Fixed)
      ident(J.Name);
  if (Limits) {
    *Limits = limitsYAML();
  } else {
    for (const ModelJoint &J : M.Joints)
      if (J.Kind != ModelJointKind::Fixed &&
          (J.HasLimits || J.Velocity != 0 || J.Effort != 0)) {
        Diags.warning(J.Loc)
            << "KinDSL has no joint limits: those of joint '" << J.Name
            << "' (and any others) are dropped; --emit-limits FILE writes "
               "them for --joint-limits";
        break;
      }
  }
  // User frames of each kept link, and the bodies lumped into it.
  std::map<int, std::vector<std::pair<std::string, RigidPose>>> Frames;
  std::map<int, std::vector<Body>> Bodies;
  for (int L : Order) {
    int O = Owner[L];
    const Link &Lk = M.Links[L];
    if (O != L)
      Frames[O].push_back({ident(Lk.Name), ToOwner[L]});
    else if (!ToOwner[L].R.isIdentity(1e-15))
      Frames[O].push_back({ident("urdf_" + Lk.Name), ToOwner[L]});
    for (const UserFrame &F : Lk.Frames)
      Frames[O].push_back({ident(F.Name), compose(ToOwner[L], F.Pose)});
    if (Lk.Inertia.Present)
      Bodies[O].push_back(moved(bodyOf(Lk), ToOwner[L]));
  }

  std::ostringstream OS;
  OS << "// Written by ILK from robot '" << M.Name << "'"
     << (M.Source == RobotModel::Format::URDF   ? " (URDF)"
         : M.Source == RobotModel::Format::MJCF ? " (MJCF)"
                                                : "")
     << ".\n"
     << "Robot " << ident(M.Name) << "\n{\n";
  for (size_t K = 0; K < Kept.size(); ++K) {
    int L = Kept[K];
    if (K == 0)
      OS << "RobotBase " << ident(M.Links[L].Name)
         << (M.FloatingBase ? " floating" : "") << " {\n";
    else
      OS << "link " << ident(M.Links[L].Name) << " {\n    id = " << K << "\n";
    if (Bodies.count(L)) {
      Body B = lumped(Bodies[L]);
      Eigen::Matrix3d I = B.Icom + shift(B.Mass, B.CoM);
      OS << "    inertia_properties {\n        mass = " << num(B.Mass)
         << "\n        CoM = (" << num(B.CoM(0)) << ", " << num(B.CoM(1))
         << ", " << num(B.CoM(2)) << ")\n        Ix = " << num(I(0, 0))
         << "  Iy = " << num(I(1, 1)) << "  Iz = " << num(I(2, 2))
         << "  Ixy = " << num(-I(0, 1)) << "  Ixz = " << num(-I(0, 2))
         << "  Iyz = " << num(-I(1, 2)) << "\n    }\n";
    }
    OS << "    children {\n";
    // Moving joints below this link's body, through pruned links too.
    for (int X : Order)
      if (Owner[X] == L)
        for (int JI : M.Links[X].ChildJoints)
          if (M.Joints[JI].Kind != ModelJointKind::Fixed)
            OS << "        " << ident(M.Links[M.Joints[JI].Child].Name)
               << " via " << ident(M.Joints[JI].Name) << "\n";
    OS << "    }\n";
    if (Frames.count(L)) {
      OS << "    frames {\n";
      for (const auto &[Name, P] : Frames[L])
        frameBlock(OS, Name, P, "        ");
      OS << "    }\n";
    }
    OS << "}\n\n";
  }
  for (int L : Kept) {
    if (L == 0)
      continue;
    int JI = M.Links[L].ParentJoint;
    const ModelJoint &J = M.Joints[JI];
    OS << (J.Kind == ModelJointKind::Prismatic ? "p_joint " : "r_joint ")
       << ident(J.Name) << " {\n    ref_frame {\n";
    Eigen::Vector3d A = kinDSLAnglesOf(JointFrame[JI].R);
    const Eigen::Vector3d &T = JointFrame[JI].P;
    OS << "        translation = (" << num(T(0)) << ", " << num(T(1)) << ", "
       << num(T(2)) << ")\n        rotation    = (" << angle(A(0)) << ", "
       << angle(A(1)) << ", " << angle(A(2)) << ")\n    }\n}\n\n";
  }
  OS << "}\n";
  return OS.str();
}

std::string KinDSLWriter::limitsYAML() {
  std::ostringstream OS;
  OS << "# Joint limits of robot '" << M.Name
     << "', written by ILK beside its KinDSL model (--joint-limits format).\n"
     << "robot: " << ident(M.Name) << "\nlimits:";
  bool Any = false;
  // Mimic joints too: they are coordinates of the KinDSL model.
  for (const ModelJoint &J : M.Joints) {
    if (J.Kind == ModelJointKind::Fixed ||
        (!J.HasLimits && J.Velocity == 0 && J.Effort == 0))
      continue;
    OS << "\n  " << ident(J.Name) << ": {";
    const char *Sep = " ";
    if (J.HasLimits) {
      OS << " lower_pos: " << num(J.Lower) << ", upper_pos: " << num(J.Upper);
      Sep = ", ";
    }
    if (J.Velocity != 0) {
      OS << Sep << "velocity: " << num(J.Velocity);
      Sep = ", ";
    }
    if (J.Effort != 0)
      OS << Sep << "effort: " << num(J.Effort);
    OS << " }";
    Any = true;
  }
  OS << (Any ? "\n" : " {}\n");
  return OS.str();
}

std::string ilk::writeKinDSL(const RobotModel &M, DiagEngine &Diags,
                             std::string *Limits) {
  return KinDSLWriter(M, Diags, Limits).run();
}
