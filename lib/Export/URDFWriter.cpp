//===- URDFWriter.cpp - Robot models as URDF ------------------------------===//
//
// KinDSL -> URDF as robot-model-tools' exporter does it (reference report
// §6.2), without its arbitrary limits: the inertia moves to the centre of
// mass (parallel axes) with the products' signs flipped back, user frames
// become links attached by fixed joints named `<frame>_fixed` (a suffix _2,
// _3, ... where a name is taken), joint
// rotations are written as extrinsic roll-pitch-yaw. Joints are written in
// coordinate order, so reading the file back numbers them the same way.
//
//===----------------------------------------------------------------------===//
#include "ilk/Export/ModelExport.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/Escape.h"
#include "ilk/Support/Format.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

using namespace ilk;

/// A number as URDF text; round-off below 1e-15 prints as 0 so files stay
/// readable. Import bounds every value (RobotModel::checkValues), so what is
/// derived from them is finite.
static std::string num(double X) {
  ILK_ASSERT(std::isfinite(X), "exporting a non-finite number");
  return formatDouble(std::abs(X) < 1e-15 ? 0.0 : X);
}

static std::string three(const Eigen::Vector3d &V) {
  return num(V(0)) + " " + num(V(1)) + " " + num(V(2));
}

static std::string origin(const RigidPose &P) {
  return "<origin xyz=\"" + three(P.P) + "\" rpy=\"" + three(urdfRpyOf(P.R)) +
         "\"/>";
}

static void writeInertial(std::ostream &OS, const Link &L) {
  const InertiaSpec &I = L.Inertia;
  if (!I.Present)
    return;
  // URDF: about the centre of mass, in axes that are the link's here.
  LinkInertia LI = getLinkInertia(L);
  const Eigen::Matrix3d &Ic = LI.AboutCoM;
  RigidPose At;
  At.P = LI.CoM;
  auto N = num;
  OS << "    <inertial>\n      " << origin(At) << "\n      <mass value=\""
     << N(I.Mass) << "\"/>\n      <inertia ixx=\"" << N(Ic(0, 0)) << "\" ixy=\""
     << N(Ic(0, 1)) << "\" ixz=\"" << N(Ic(0, 2)) << "\" iyy=\"" << N(Ic(1, 1))
     << "\" iyz=\"" << N(Ic(1, 2)) << "\" izz=\"" << N(Ic(2, 2))
     << "\"/>\n    </inertial>\n";
}

std::string ilk::writeURDF(const RobotModel &M) {
  // User frames become links and fixed joints; their names must not clash
  // with the model's links and joints (URDF has one namespace for each).
  std::set<std::string> LinkNames, JointNames;
  for (const Link &L : M.Links)
    LinkNames.insert(L.Name);
  for (const ModelJoint &J : M.Joints)
    JointNames.insert(J.Name);
  auto Unique = [](std::set<std::string> &Taken, const std::string &Want) {
    std::string N = Want;
    for (unsigned K = 2; Taken.count(N); ++K)
      N = Want + "_" + std::to_string(K);
    Taken.insert(N);
    return N;
  };
  std::map<const UserFrame *, std::pair<std::string, std::string>> FrameNames;
  for (const Link &L : M.Links)
    for (const UserFrame &F : L.Frames) {
      std::string LN = Unique(LinkNames, F.Name);
      FrameNames[&F] = {LN, Unique(JointNames, LN + "_fixed")};
    }
  // A floating base: the world link and a floating joint to the base, the
  // form URDF readers (ILK's, Pinocchio's) take as a free flyer.
  std::string World, Free;
  if (M.FloatingBase) {
    World = Unique(LinkNames, M.WorldName);
    Free = Unique(JointNames, M.getFloatingJointName());
  }
  std::ostringstream OS;
  OS << "<?xml version=\"1.0\"?>\n<!-- Written by ILK from robot '"
     << xmlCommentText(M.Name) << "'. -->\n<robot name=\"" << xmlText(M.Name)
     << "\">\n";
  if (M.FloatingBase)
    OS << "  <link name=\"" << xmlText(World) << "\"/>\n  <joint name=\""
       << xmlText(Free) << "\" type=\"floating\">\n    <parent link=\""
       << xmlText(World) << "\"/>\n    <child link=\""
       << xmlText(M.Links[0].Name) << "\"/>\n  </joint>\n";
  for (const Link &L : M.Links) {
    OS << "  <link name=\"" << xmlText(L.Name) << "\"";
    if (!L.Inertia.Present) {
      OS << "/>\n";
    } else {
      OS << ">\n";
      writeInertial(OS, L);
      OS << "  </link>\n";
    }
    for (const UserFrame &F : L.Frames)
      OS << "  <link name=\"" << xmlText(FrameNames[&F].first) << "\"/>\n";
  }
  // Moving joints in coordinate order, then fixed and mimic ones.
  std::vector<int> Order;
  for (int J : M.getCoordJoints())
    if (J >= 0)
      Order.push_back(J);
  for (size_t J = 0; J < M.Joints.size(); ++J)
    if (std::find(Order.begin(), Order.end(), int(J)) == Order.end())
      Order.push_back(int(J));
  for (int JI : Order) {
    const ModelJoint &J = M.Joints[JI];
    const char *Type = "fixed";
    if (J.Kind == ModelJointKind::Prismatic)
      Type = "prismatic";
    else if (J.Kind == ModelJointKind::Revolute)
      Type = J.HasLimits ? "revolute" : "continuous";
    OS << "  <joint name=\"" << xmlText(J.Name) << "\" type=\"" << Type
       << "\">\n    <parent link=\"" << xmlText(M.Links[J.Parent].Name)
       << "\"/>\n    <child link=\"" << xmlText(M.Links[J.Child].Name)
       << "\"/>\n    " << origin(J.Origin) << "\n";
    if (J.Kind != ModelJointKind::Fixed)
      OS << "    <axis xyz=\"" << three(J.Axis) << "\"/>\n";
    if (J.Kind == ModelJointKind::Prismatic ||
        (J.Kind == ModelJointKind::Revolute && J.HasLimits)) {
      // urdfdom reads a prismatic joint without lower/upper as locked at 0
      // (lower = upper = 0), so an unlimited one gets ILK's widest range,
      // which ILK's reader takes back as "no limits".
      double Lo = J.HasLimits ? J.Lower : -MaxModelValue;
      double Hi = J.HasLimits ? J.Upper : MaxModelValue;
      OS << "    <limit lower=\"" << num(Lo) << "\" upper=\"" << num(Hi)
         << "\"";
      OS << " effort=\"" << num(J.Effort) << "\" velocity=\"" << num(J.Velocity)
         << "\"/>\n";
    }
    if (J.MimicOf >= 0)
      OS << "    <mimic joint=\"" << xmlText(M.Joints[J.MimicOf].Name)
         << "\" multiplier=\"" << num(J.MimicMultiplier) << "\" offset=\""
         << num(J.MimicOffset) << "\"/>\n";
    OS << "  </joint>\n";
  }
  for (const Link &L : M.Links)
    for (const UserFrame &F : L.Frames)
      OS << "  <joint name=\"" << xmlText(FrameNames[&F].second)
         << "\" type=\"fixed\">\n    <parent link=\"" << xmlText(L.Name)
         << "\"/>\n    <child link=\"" << xmlText(FrameNames[&F].first)
         << "\"/>\n    " << origin(F.Pose) << "\n  </joint>\n";
  OS << "</robot>\n";
  return OS.str();
}
