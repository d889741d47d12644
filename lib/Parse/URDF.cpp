//===- URDF.cpp - Reading URDF robot models -------------------------------===//
//
// Two passes over the file. First ILK walks the XML (TinyXML, urdfdom's own
// XML library, which knows line and column of every element) and checks
// everything a kinematics model depends on, so errors are located: names,
// joint types, links of joints, the tree shape, numbers, axes, mimic chains.
// Then urdfdom parses the file; its model gives types, limits, mimic
// couplings and inertia. Origins and axes are read from the XML text with
// ILK's own number parser, so that `rpy` angles of +-pi/2 give exact 0 and
// +-1 (urdfdom keeps rotations as quaternions).
//
//===----------------------------------------------------------------------===//
#include "ilk/Parse/URDF.h"
#include "XMLFile.h"
#include "ilk/IR/Symbol.h"
#include "ilk/Parse/RobotModelBuilder.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/Format.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <unordered_map>

using namespace ilk;

namespace {

/// Collects urdfdom's messages instead of letting it print them.
class CapturedLog : public console_bridge::OutputHandler {
public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string &Text, console_bridge::LogLevel Level,
           const char *, int) override {
    if (Level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      Errors.push_back(Text);
  }
  std::vector<std::string> Errors;
};

struct XmlJoint {
  std::string Name, Type, Parent, Child, Mimic;
  const TiXmlElement *Elem = nullptr, *ParentElem = nullptr,
                     *ChildElem = nullptr, *AxisElem = nullptr,
                     *MimicElem = nullptr;
  double Xyz[3] = {0, 0, 0}, Rpy[3] = {0, 0, 0};
  double Axis[3] = {1, 0, 0}; ///< URDF's default
  /// <limit> has lower or upper: without both, urdfdom reads 0 and 0, which
  /// ILK takes as "no position limits" rather than a locked joint.
  bool PositionLimits = false;
};

class URDFReader {
public:
  URDFReader(SourceMgr &SM, DiagEngine &Diags, uint32_t File, size_t Begin,
             size_t End)
      : SM(SM), Diags(Diags), File(File), Begin(Begin), End(End) {}
  std::optional<RobotModel> run();
  bool checkNoXacro(const TiXmlElement *Root);

private:
  /// TinyXML counts from the start of the chunk.
  Location loc(int Row, int Col) const {
    return Location{File, uint32_t(std::max(1, Row)) + FirstLine - 1,
                    uint32_t(std::max(1, Col))};
  }
  Location loc(const TiXmlBase *N) const {
    return N ? loc(N->Row(), N->Column()) : loc(1, 1);
  }
  InFlightDiag error(const TiXmlBase *N) {
    Ok = false;
    return Diags.error(loc(N));
  }
  /// Attribute \p A of \p E: required names must be valid symbols.
  bool name(const TiXmlElement *E, const char *What, std::string &Out);
  /// Reads \p N numbers from attribute \p A of \p E into \p Out (left alone
  /// when the attribute is absent and not \p Required).
  bool numbers(const TiXmlElement *E, const char *A, unsigned N, double *Out,
               bool Required = false);
  void readLink(const TiXmlElement *E);
  void readJoint(const TiXmlElement *E);
  bool checkTree();
  bool build(const urdf::ModelInterface &U, RobotModel &M);

  SourceMgr &SM;
  DiagEngine &Diags;
  uint32_t File;
  size_t Begin, End;
  uint32_t FirstLine = 1;
  bool Ok = true;
  const TiXmlElement *Robot = nullptr;
  std::string RobotName;
  std::vector<std::string> LinkNames;
  std::unordered_map<std::string, const TiXmlElement *> Links;
  std::vector<XmlJoint> Joints; ///< document order
  std::unordered_map<std::string, size_t> JointIndex;
  std::unordered_map<std::string, size_t> ParentJointOf; ///< link -> joint
  std::string Root;
  /// A floating joint from the root link, taken out of Joints: the root is
  /// then the world and the joint's child the floating base.
  std::optional<XmlJoint> FloatingJoint;
  std::vector<const TiXmlElement *> FixedMimics; ///< <mimic> of fixed joints
};

} // namespace

bool URDFReader::name(const TiXmlElement *E, const char *What,
                      std::string &Out) {
  const char *N = E->Attribute("name");
  if (!N) {
    error(E) << What << " has no 'name' attribute";
    return false;
  }
  Out = N;
  if (!isValidSymbolName(Out)) {
    error(E) << What << " name '" << Out
             << "' must be non-empty printable ASCII without '\"' and '\\'";
    return false;
  }
  return true;
}

bool URDFReader::numbers(const TiXmlElement *E, const char *A, unsigned N,
                         double *Out, bool Required) {
  const char *Text = E->Attribute(A);
  if (!Text) {
    if (Required)
      error(E) << "<" << E->Value() << "> needs attribute '" << A << "'";
    return !Required;
  }
  std::string Why;
  if (!parseXMLNumbers(Text, N, Out, Why)) {
    error(E) << "attribute '" << A << "' of <" << E->Value() << ">" << Why;
    return false;
  }
  return true;
}

void URDFReader::readLink(const TiXmlElement *E) {
  std::string N;
  if (!name(E, "<link>", N))
    return;
  auto [It, New] = Links.emplace(N, E);
  if (!New) {
    auto D = error(E);
    D << "duplicate link name '" << N << "'";
    D.attachNote(loc(It->second)) << "first defined here";
    return;
  }
  LinkNames.push_back(N);
  if (const TiXmlElement *In = E->FirstChildElement("inertial")) {
    double Tmp[3];
    if (const TiXmlElement *O = In->FirstChildElement("origin")) {
      numbers(O, "xyz", 3, Tmp);
      numbers(O, "rpy", 3, Tmp);
    }
    if (const TiXmlElement *Ms = In->FirstChildElement("mass"))
      numbers(Ms, "value", 1, Tmp, true);
    if (const TiXmlElement *I = In->FirstChildElement("inertia"))
      for (const char *A : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"})
        numbers(I, A, 1, Tmp, true);
  }
}

void URDFReader::readJoint(const TiXmlElement *E) {
  XmlJoint J;
  J.Elem = E;
  if (!name(E, "<joint>", J.Name))
    return;
  auto [It, New] = JointIndex.emplace(J.Name, Joints.size());
  if (!New) {
    auto D = error(E);
    D << "duplicate joint name '" << J.Name << "'";
    D.attachNote(loc(Joints[It->second].Elem)) << "first defined here";
    return;
  }
  const char *T = E->Attribute("type");
  J.Type = T ? T : "";
  if (J.Type == "planar") {
    error(E) << "joint '" << J.Name << "' is planar: ILK models revolute, "
             << "prismatic, fixed and (from the root link) floating joints";
  } else if (J.Type != "revolute" && J.Type != "continuous" &&
             J.Type != "prismatic" && J.Type != "fixed" &&
             J.Type != "floating") {
    auto D = error(E);
    D << "joint '" << J.Name << "' has "
      << (T ? "unknown type '" + J.Type + "'" : std::string("no 'type'"))
      << "; expected revolute, continuous, prismatic, fixed or floating";
  }
  auto Link = [&](const char *Tag, std::string &Out, const TiXmlElement *&El) {
    El = E->FirstChildElement(Tag);
    const char *L = El ? El->Attribute("link") : nullptr;
    if (!L) {
      error(El ? El : E) << "joint '" << J.Name << "' has no <" << Tag
                         << " link=\"...\"/>";
      return;
    }
    Out = L;
  };
  Link("parent", J.Parent, J.ParentElem);
  Link("child", J.Child, J.ChildElem);
  if (const TiXmlElement *O = E->FirstChildElement("origin")) {
    numbers(O, "xyz", 3, J.Xyz);
    numbers(O, "rpy", 3, J.Rpy);
  }
  if ((J.AxisElem = E->FirstChildElement("axis")) &&
      numbers(J.AxisElem, "xyz", 3, J.Axis) && J.Type != "fixed") {
    // Scaled by the largest component first, so that neither 1e200 nor
    // 1e-160 components overflow or underflow the norm.
    double Big = std::max(
        {std::fabs(J.Axis[0]), std::fabs(J.Axis[1]), std::fabs(J.Axis[2])});
    if (Big == 0) {
      error(J.AxisElem) << "joint '" << J.Name << "' has a zero axis";
    } else {
      for (double &A : J.Axis)
        A /= Big;
      double N = std::sqrt(J.Axis[0] * J.Axis[0] + J.Axis[1] * J.Axis[1] +
                           J.Axis[2] * J.Axis[2]);
      for (double &A : J.Axis)
        A /= N;
    }
  }
  const TiXmlElement *Lim = E->FirstChildElement("limit");
  double Tmp[2];
  if (Lim) {
    J.PositionLimits = Lim->Attribute("lower") || Lim->Attribute("upper");
    numbers(Lim, "lower", 1, Tmp);
    numbers(Lim, "upper", 1, Tmp + 1);
    numbers(Lim, "effort", 1, Tmp);
    numbers(Lim, "velocity", 1, Tmp);
  } else if (J.Type == "revolute" || J.Type == "prismatic") {
    error(E) << J.Type << " joint '" << J.Name
             << "' needs <limit effort=\"...\" velocity=\"...\"/> (URDF "
                "requires it; a revolute joint without limits is 'continuous')";
  }
  if ((J.MimicElem = E->FirstChildElement("mimic"))) {
    const char *Of = J.MimicElem->Attribute("joint");
    if (J.Type == "fixed")
      FixedMimics.push_back(J.MimicElem);
    else if (!Of)
      error(J.MimicElem) << "<mimic> of joint '" << J.Name
                         << "' needs attribute 'joint'";
    else
      J.Mimic = Of;
    numbers(J.MimicElem, "multiplier", 1, Tmp);
    numbers(J.MimicElem, "offset", 1, Tmp);
  }
  Joints.push_back(J);
}

bool URDFReader::checkTree() {
  bool Good = true;
  auto Bad = [&](const TiXmlBase *N) {
    Good = false;
    return error(N);
  };
  for (size_t I = 0; I < Joints.size(); ++I) {
    const XmlJoint &J = Joints[I];
    bool Known = true;
    for (auto [Name, El] : {std::pair{&J.Parent, J.ParentElem},
                            std::pair{&J.Child, J.ChildElem}}) {
      if (Name->empty() || Links.count(*Name))
        continue;
      Known = false;
      auto D = Bad(El);
      D << "joint '" << J.Name << "' names unknown link '" << *Name << "'";
      std::string Near = closestMatch(*Name, LinkNames);
      if (!Near.empty())
        D << "; did you mean '" << Near << "'?";
    }
    if (!Known || J.Parent.empty() || J.Child.empty())
      continue;
    if (J.Parent == J.Child) {
      Bad(J.ChildElem) << "joint '" << J.Name << "' connects link '" << J.Child
                       << "' to itself";
      continue;
    }
    auto [It, New] = ParentJointOf.emplace(J.Child, I);
    if (!New) {
      auto D = Bad(J.ChildElem);
      D << "link '" << J.Child << "' is the child of two joints, '"
        << Joints[It->second].Name << "' and '" << J.Name << "'";
      D.attachNote(loc(Joints[It->second].ChildElem)) << "first parent here";
    }
  }
  if (!Good)
    return false;
  std::vector<std::string> Roots;
  for (const std::string &L : LinkNames)
    if (!ParentJointOf.count(L))
      Roots.push_back(L);
  if (Roots.empty()) {
    Bad(Robot) << "no root link: every link is the child of a joint, so the "
                  "joints form a cycle";
    return false;
  }
  if (Roots.size() > 1) {
    auto D = Bad(Links[Roots[1]]);
    D << "robot '" << RobotName << "' has more than one root link: '"
      << Roots[0] << "' and '" << Roots[1] << "'"
      << (Roots.size() > 2 ? " and others" : "")
      << " have no parent joint; connect them with joints";
    D.attachNote(loc(Links[Roots[0]])) << "the first root";
    return false;
  }
  Root = Roots[0];
  // With one root and one parent per link, links that the root does not
  // reach lie on a cycle.
  for (const std::string &L : LinkNames) {
    std::string X = L;
    size_t Steps = 0;
    while (X != Root && Steps++ <= LinkNames.size())
      X = Joints[ParentJointOf[X]].Parent;
    if (X != Root) {
      const XmlJoint &J = Joints[ParentJointOf[L]];
      Bad(J.Elem) << "joint '" << J.Name << "' is on a cycle of links (link '"
                  << L << "' does not descend from the root '" << Root << "')";
      return false;
    }
  }
  // A floating joint is the floating base: the only joint of the root link,
  // which is then the world frame.
  int Floating = -1;
  for (size_t I = 0; I < Joints.size(); ++I) {
    const XmlJoint &J = Joints[I];
    if (J.Type != "floating")
      continue;
    if (Floating >= 0) {
      auto D = Bad(J.Elem);
      D << "joint '" << J.Name << "' is a second floating joint; ILK models "
        << "one floating base";
      D.attachNote(loc(Joints[size_t(Floating)].Elem)) << "the first one";
      return false;
    }
    if (J.Parent != Root) {
      Bad(J.Elem) << "floating joint '" << J.Name << "' hangs from link '"
                  << J.Parent << "'; a floating base hangs from the root link "
                  << "(the world, here '" << Root << "')";
      return false;
    }
    // ILK's base pose is the base's pose in the world; an origin would
    // offset it (Pinocchio: world_H_base = origin * M(q)).
    for (int K = 0; K < 3; ++K)
      if (J.Xyz[K] != 0 || J.Rpy[K] != 0) {
        Bad(J.Elem->FirstChildElement("origin"))
            << "floating joint '" << J.Name << "' has a non-zero <origin>; "
            << "ILK's base pose is the pose of '" << J.Child
            << "' in the world, so the floating joint's origin must be zero";
        return false;
      }
    Floating = int(I);
  }
  if (Floating >= 0) {
    for (const XmlJoint &J : Joints)
      if (J.Parent == Root && &J != &Joints[size_t(Floating)]) {
        auto D = Bad(J.Elem);
        D << "joint '" << J.Name << "' attaches link '" << J.Child
          << "' to the world '" << Root << "' beside the floating joint '"
          << Joints[size_t(Floating)].Name << "'; ILK computes one floating "
          << "robot (attach it to the floating base '"
          << Joints[size_t(Floating)].Child << "')";
        return false;
      }
    for (const XmlJoint &J : Joints)
      if (J.Mimic == Joints[size_t(Floating)].Name) {
        Bad(J.MimicElem) << "joint '" << J.Name << "' mimics the floating "
                         << "joint '" << J.Mimic << "'";
        return false;
      }
    FloatingJoint = Joints[size_t(Floating)];
    Joints.erase(Joints.begin() + Floating);
    JointIndex.clear();
    for (size_t I = 0; I < Joints.size(); ++I)
      JointIndex[Joints[I].Name] = I;
  }
  // Mimic joints: the master exists, moves, and the chain ends.
  for (const XmlJoint &J : Joints) {
    if (J.Mimic.empty())
      continue;
    auto It = JointIndex.find(J.Mimic);
    if (It == JointIndex.end()) {
      Bad(J.MimicElem) << "joint '" << J.Name << "' mimics unknown joint '"
                       << J.Mimic << "'";
      continue;
    }
    if (Joints[It->second].Type == "fixed") {
      Bad(J.MimicElem) << "joint '" << J.Name << "' mimics '" << J.Mimic
                       << "', which is fixed";
      continue;
    }
    std::string X = J.Mimic;
    size_t Steps = 0;
    while (!Joints[JointIndex[X]].Mimic.empty() && Steps++ <= Joints.size())
      X = Joints[JointIndex[X]].Mimic;
    if (Steps > Joints.size())
      Bad(J.MimicElem) << "joint '" << J.Name
                       << "' is on a cycle of mimic joints";
  }
  return Good;
}

/// Inertia of a URDF link in KinDSL's convention.
static InertiaSpec inertiaOf(const urdf::Inertial &In, const RigidPose &Frame,
                             Location L) {
  Eigen::Matrix3d Ic;
  Ic << In.ixx, In.ixy, In.ixz, In.ixy, In.iyy, In.iyz, In.ixz, In.iyz, In.izz;
  return inertiaFromCoMFrame(In.mass, Frame, Ic, L);
}

bool URDFReader::build(const urdf::ModelInterface &U, RobotModel &Out) {
  // validate() checked the tree by name: one root, one parent per link, no
  // cycle; the builder numbers, checks the values and names the frames.
  RobotModelBuilder B(Diags, RobotModel::Format::URDF, RobotName, loc(Robot));
  RobotModel &M = B.model();
  // Links depth-first from the root, children in document order.
  std::unordered_map<std::string, std::vector<size_t>> Kids;
  for (size_t I = 0; I < Joints.size(); ++I)
    Kids[Joints[I].Parent].push_back(I);
  std::unordered_map<std::string, int> LinkIndex;
  std::string Base = Root;
  if (FloatingJoint) {
    const XmlJoint &FJ = *FloatingJoint;
    M.FloatingBase = true;
    M.WorldName = Root;
    M.FloatingJointName = FJ.Name;
    M.FloatingLoc = loc(FJ.Elem);
    Base = FJ.Child;
  }
  std::vector<std::string> Stack = {Base};
  while (!Stack.empty()) {
    std::string L = Stack.back();
    Stack.pop_back();
    Link Lk;
    Lk.Name = L;
    Lk.Id = int(M.Links.size());
    Lk.Loc = loc(Links[L]);
    urdf::LinkConstSharedPtr UL = U.getLink(L);
    if (UL && UL->inertial) {
      const TiXmlElement *O = Links[L]->FirstChildElement("inertial");
      O = O ? O->FirstChildElement("origin") : nullptr;
      double Xyz[3] = {0, 0, 0}, Rpy[3] = {0, 0, 0};
      if (O) {
        numbers(O, "xyz", 3, Xyz);
        numbers(O, "rpy", 3, Rpy);
      }
      const TiXmlElement *In = Links[L]->FirstChildElement("inertial");
      const TiXmlElement *Mass = In ? In->FirstChildElement("mass") : nullptr;
      Lk.Inertia = inertiaOf(*UL->inertial, poseFromURDF(Xyz, Rpy),
                             In ? loc(In) : Lk.Loc);
      if (Mass)
        Lk.Inertia.MassLoc = loc(Mass);
    }
    LinkIndex[L] = B.addLink(Lk);
    const auto &Ks = Kids[L];
    for (auto It = Ks.rbegin(); It != Ks.rend(); ++It)
      Stack.push_back(Joints[*It].Child);
  }
  // Joints in document order.
  for (const XmlJoint &XJ : Joints) {
    urdf::JointConstSharedPtr UJ = U.getJoint(XJ.Name);
    if (!UJ) {
      error(XJ.Elem) << "urdfdom did not read joint '" << XJ.Name << "'";
      return false;
    }
    ModelJoint J;
    J.Name = XJ.Name;
    J.Loc = loc(XJ.Elem);
    J.Origin = poseFromURDF(XJ.Xyz, XJ.Rpy);
    J.Axis = Eigen::Vector3d(XJ.Axis[0], XJ.Axis[1], XJ.Axis[2]);
    switch (UJ->type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      J.Kind = ModelJointKind::Revolute;
      break;
    case urdf::Joint::PRISMATIC:
      J.Kind = ModelJointKind::Prismatic;
      break;
    default:
      J.Kind = ModelJointKind::Fixed;
      break;
    }
    if (UJ->limits) {
      J.Velocity = UJ->limits->velocity;
      J.Effort = UJ->limits->effort;
    }
    if (UJ->limits && XJ.PositionLimits &&
        UJ->type != urdf::Joint::CONTINUOUS &&
        J.Kind != ModelJointKind::Fixed) {
      J.HasLimits = true;
      J.Lower = UJ->limits->lower;
      J.Upper = UJ->limits->upper;
      // What --emit-urdf writes for a prismatic joint without limits.
      if (J.Lower == -MaxModelValue && J.Upper == MaxModelValue)
        J.HasLimits = false;
      if (J.Lower > J.Upper) {
        error(XJ.Elem->FirstChildElement("limit"))
            << "joint '" << XJ.Name << "' has lower limit " << J.Lower
            << " above its upper limit " << J.Upper;
        return false;
      }
    }
    B.addJoint(J);
  }
  // Mimic couplings, resolved to an independent master:
  // q = m1 (m2 q0 + o2) + o1.
  for (size_t I = 0; I < Joints.size(); ++I) {
    if (Joints[I].Mimic.empty())
      continue;
    double Mult = 1, Off = 0;
    size_t X = I;
    while (!Joints[X].Mimic.empty()) {
      urdf::JointConstSharedPtr UJ = U.getJoint(Joints[X].Name);
      double Mi = UJ->mimic ? UJ->mimic->multiplier : 1.0;
      double Oi = UJ->mimic ? UJ->mimic->offset : 0.0;
      // Off_total(x) = Mult * (Mi * q + Oi) + Off
      Off = Mult * Oi + Off;
      Mult = Mult * Mi;
      X = JointIndex.at(Joints[X].Mimic);
    }
    if (!std::isfinite(Mult) || Mult == 0 || !std::isfinite(Off)) {
      error(Joints[I].MimicElem)
          << "joint '" << Joints[I].Name << "' mimics '" << Joints[X].Name
          << "' with multiplier " << Mult << " and offset " << Off
          << ": the multiplier must be finite and non-zero, the offset finite";
      return false;
    }
    M.Joints[I].MimicOf = int(X);
    M.Joints[I].MimicMultiplier = Mult;
    M.Joints[I].MimicOffset = Off;
  }
  for (size_t I = 0; I < Joints.size(); ++I) {
    bool Connected = B.connect(int(I), LinkIndex.at(Joints[I].Parent),
                               LinkIndex.at(Joints[I].Child),
                               loc(Joints[I].ChildElem), loc(Joints[I].Elem));
    ILK_ASSERT(Connected, "validate() let a malformed tree through");
    (void)Connected;
  }
  // Coordinates for the independent moving joints, depth first.
  std::optional<RobotModel> Built =
      B.finish(RobotModelBuilder::Numbering::DepthFirst);
  if (!Built)
    return false;
  Out = std::move(*Built);
  return true;
}

/// A xacro file (ROS's XML macros) is not a URDF until xacro expanded it:
/// say so at its first macro element or substitution, not with a puzzling
/// error about a missing link.
bool URDFReader::checkNoXacro(const TiXmlElement *Root) {
  std::vector<const TiXmlElement *> Stack = {Root};
  while (!Stack.empty()) {
    const TiXmlElement *E = Stack.back();
    Stack.pop_back();
    std::string Tag = E->Value(), What;
    if (Tag.rfind("xacro:", 0) == 0)
      What = "element <" + Tag + ">";
    for (const TiXmlAttribute *A = E->FirstAttribute(); A && What.empty();
         A = A->Next()) {
      std::string V = A->Value();
      if (V.find("${") != std::string::npos ||
          V.find("$(") != std::string::npos)
        What = std::string("substitution in attribute '") + A->Name() + "'";
    }
    if (!What.empty()) {
      Diags.error(loc(E))
          << "this is a xacro file (its " << What
          << "), not a URDF yet: expand it first with ROS's xacro ('xacro "
             "robot.urdf.xacro > robot.urdf'); ILK does not expand xacro";
      return false;
    }
    std::vector<const TiXmlElement *> Kids;
    for (const TiXmlElement *K = E->FirstChildElement(); K;
         K = K->NextSiblingElement())
      Kids.push_back(K);
    Stack.insert(Stack.end(), Kids.rbegin(), Kids.rend());
  }
  return true;
}

std::optional<RobotModel> URDFReader::run() {
  TiXmlDocument Doc;
  XMLChunk Chunk;
  if (!parseXMLChecked(SM, Diags, File, Begin, End, MaxURDFDepth,
                       "URDF files nest a few levels (robot, link, visual, "
                       "geometry, ...)",
                       Doc, Chunk))
    return std::nullopt;
  FirstLine = Chunk.FirstLine;
  Robot = Doc.RootElement();
  if (!Robot || std::string(Robot->Value()) != "robot") {
    Diags.error(loc(Robot)) << "a URDF file has one <robot> element at the top";
    return std::nullopt;
  }
  if (!name(Robot, "<robot>", RobotName))
    return std::nullopt;
  if (!checkNoXacro(Robot))
    return std::nullopt;
  for (const TiXmlElement *E = Robot->FirstChildElement(); E;
       E = E->NextSiblingElement()) {
    std::string Tag = E->Value();
    if (Tag == "link")
      readLink(E);
    else if (Tag == "joint")
      readJoint(E);
  }
  if (!FixedMimics.empty()) {
    auto W = Diags.warning(loc(FixedMimics[0]));
    W << "<mimic> of a fixed joint is ignored";
    if (FixedMimics.size() > 1)
      W << " (" << FixedMimics.size() << " fixed joints have one)";
  }
  if (Ok && LinkNames.empty()) {
    error(Robot) << "robot '" << RobotName << "' has no links";
    return std::nullopt;
  }
  if (!Ok || !checkTree())
    return std::nullopt;

  urdf::ModelInterfaceSharedPtr U;
  std::vector<std::string> Errors;
  {
    CapturedLog Log;
    try {
      U = urdf::parseURDF(Chunk.Text);
    } catch (const std::exception &E) {
      Log.Errors.push_back(E.what());
    }
    Errors = Log.Errors;
  }
  if (!U) {
    auto D = Diags.error(loc(Robot));
    D << "urdfdom rejected the model";
    for (const std::string &E : Errors)
      D << ": " << E;
    return std::nullopt;
  }
  RobotModel M;
  if (!build(*U, M) || !Ok)
    return std::nullopt;
  return M;
}

std::optional<RobotModel> ilk::parseURDF(SourceMgr &SM, DiagEngine &Diags,
                                         uint32_t File, size_t Begin,
                                         size_t End) {
  return URDFReader(SM, Diags, File, Begin, End).run();
}
