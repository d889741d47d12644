//===- InfoWriter.cpp - A robot model described for people ----------------===//
//
// ilkc --info and ilk-translate --info: what a newcomer needs before writing
// a query, as the original toolchain's model dump had it.
//
//===----------------------------------------------------------------------===//
#include "ilk/Export/ModelExport.h"
#include "ilk/Parse/Lowering.h"
#include "ilk/Support/Format.h"

#include <sstream>

using namespace ilk;

static const char *formatName(RobotModel::Format F) {
  switch (F) {
  case RobotModel::Format::KinDSL:
    return "KinDSL";
  case RobotModel::Format::URDF:
    return "URDF";
  case RobotModel::Format::MJCF:
    return "MJCF";
  }
  return "?";
}

static const char *kindName(ModelJointKind K) {
  switch (K) {
  case ModelJointKind::Revolute:
    return "revolute";
  case ModelJointKind::Prismatic:
    return "prismatic";
  case ModelJointKind::Fixed:
    return "fixed";
  }
  return "?";
}

/// The name a query uses for link \p L.
static std::string linkFrame(const RobotModel &M, int L) {
  for (const ModelFrame &F : M.Frames)
    if (F.K == ModelFrame::LinkFrame && F.Link == L)
      return F.Name;
  return M.Links[size_t(L)].Name;
}

std::string ilk::writeModelInfo(const RobotModel &M) {
  std::ostringstream OS;
  unsigned Fixed = 0, Mimic = 0;
  for (const ModelJoint &J : M.Joints) {
    Fixed += J.Kind == ModelJointKind::Fixed;
    Mimic += J.MimicOf >= 0;
  }
  OS << "robot " << M.Name << " (" << formatName(M.Source)
     << "): " << M.getNumDofs() << " coordinates, " << M.Links.size()
     << " links, " << M.Joints.size() << " joints (" << Fixed << " fixed, "
     << Mimic << " mimic)\n";
  if (M.FloatingBase)
    OS << "floating base: free joint " << M.getFloatingJointName() << " from "
       << M.WorldName << " to " << linkFrame(M, 0)
       << " (base pose and twist inputs; Jacobians wrt " << M.WorldName
       << " start with its 6 body-twist columns)\n";
  else
    OS << "fixed base: " << linkFrame(M, 0) << "\n";

  OS << "\njoints, in coordinate order (q[i]; '-': no coordinate):\n";
  std::vector<int> Order = M.getCoordJoints();
  for (size_t J = 0; J < M.Joints.size(); ++J)
    if (M.Joints[J].Coord < 0)
      Order.push_back(int(J));
  for (int I : Order) {
    const ModelJoint &J = M.Joints[size_t(I)];
    OS << "  " << (J.Coord >= 0 ? "q[" + std::to_string(J.Coord) + "]" : "-")
       << " " << J.Name << ": " << kindName(J.Kind) << ", "
       << linkFrame(M, J.Parent) << " -> " << linkFrame(M, J.Child);
    if (J.Kind != ModelJointKind::Fixed)
      OS << ", axis [" << formatDouble(J.Axis.x()) << ", "
         << formatDouble(J.Axis.y()) << ", " << formatDouble(J.Axis.z()) << "]";
    if (J.HasLimits)
      OS << ", limits [" << formatDouble(J.Lower) << ", "
         << formatDouble(J.Upper) << "]";
    else if (J.Kind != ModelJointKind::Fixed && J.MimicOf < 0)
      OS << ", no position limits";
    if (J.Velocity > 0)
      OS << ", velocity " << formatDouble(J.Velocity);
    if (J.Effort > 0)
      OS << ", effort " << formatDouble(J.Effort);
    if (J.MimicOf >= 0) {
      const ModelJoint &Of = M.Joints[size_t(J.MimicOf)];
      OS << ", mimics " << Of.Name << ": " << formatDouble(J.MimicMultiplier)
         << " * q[" << Of.Coord << "] + " << formatDouble(J.MimicOffset);
    }
    OS << "\n";
  }

  OS << "\nlinks (the frames a query names) and their user frames:\n";
  for (size_t L = 0; L < M.Links.size(); ++L) {
    const Link &Lk = M.Links[L];
    OS << "  " << linkFrame(M, int(L));
    if (L == 0)
      OS << " (root)";
    else if (Lk.ChildJoints.empty())
      OS << " (leaf)";
    for (const UserFrame &F : Lk.Frames)
      OS << (&F == &Lk.Frames.front() ? ": " : ", ") << F.Name;
    OS << "\n";
  }

  OS << "\nchains from the root to each leaf (their Jacobian's columns):\n";
  for (size_t L = 1; L < M.Links.size(); ++L) {
    if (!M.Links[L].ChildJoints.empty())
      continue;
    std::vector<const ModelJoint *> Path;
    for (int K = int(L); M.Links[size_t(K)].ParentJoint >= 0;
         K = M.Joints[size_t(M.Links[size_t(K)].ParentJoint)].Parent)
      Path.push_back(&M.Joints[size_t(M.Links[size_t(K)].ParentJoint)]);
    OS << "  " << linkFrame(M, 0) << " -> " << linkFrame(M, int(L)) << ":";
    unsigned N = 0;
    for (auto It = Path.rbegin(); It != Path.rend(); ++It) {
      const ModelJoint &J = **It;
      int C = J.MimicOf >= 0 ? M.Joints[size_t(J.MimicOf)].Coord : J.Coord;
      if (C < 0)
        continue;
      OS << (N++ ? ", " : " ") << "q[" << C << "] " << J.Name;
    }
    OS << (N ? "\n" : " no moving joint\n");
    if (N)
      OS << "    closed-form IK (method: analytic): "
         << describeClosedForm(M, linkFrame(M, int(L)), linkFrame(M, 0))
         << "\n";
  }
  return OS.str();
}
