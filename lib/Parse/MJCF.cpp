//===- MJCF.cpp - Reading MuJoCo MJCF robot models ------------------------===//
//
// Three steps. The XML of the model and of every <include>d file is read
// (TinyXML, checked like URDF) into one element tree with includes spliced
// in, each element keeping its file, line and column. Then the <compiler>
// options and the <default> classes are read, and the <worldbody> tree is
// walked into body records whose numbers mean what MuJoCo 2.2.2 makes of
// them (angles in the compiler's unit, orientations as rotation matrices,
// joint limits after autolimits). Last the records become a robot model: a
// body's joints become a chain of joints (MuJoCo applies them one after the
// other, each about its anchor in the body frame), so that the body's link
// frame is MuJoCo's body frame.
//
//===----------------------------------------------------------------------===//
#include "ilk/Parse/MJCF.h"
#include "XMLFile.h"
#include "ilk/IR/Geometry.h"
#include "ilk/IR/Symbol.h"
#include "ilk/Parse/RobotModelBuilder.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/Format.h"
#include "ilk/Support/PackageDirectory.h"

#include <Eigen/Geometry>

#include <cmath>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <unordered_map>

using namespace ilk;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

/// An element of the model with <include>s expanded.
struct XElem {
  std::string Tag;
  std::vector<std::pair<std::string, std::string>> Attrs;
  std::vector<const XElem *> Kids;
  Location Loc;

  const std::string *attr(const std::string &N) const {
    for (const auto &[K, V] : Attrs)
      if (K == N)
        return &V;
    return nullptr;
  }
};

using AttrMap = std::map<std::string, std::string>;

/// A <default> class: the attributes it gives each kind of element.
struct DefaultClass {
  std::map<std::string, AttrMap> ByTag;
  Location Loc;
};

enum class JointType { Hinge, Slide, Ball, Free };

struct JointRec {
  std::string Name; ///< empty: unnamed
  JointType Type = JointType::Hinge;
  Vector3d Pos = Vector3d::Zero();
  Vector3d Axis = Vector3d::UnitZ();
  bool Limited = false;
  double Lower = 0, Upper = 0;
  Location Loc;
};

struct BodyRec {
  std::string Name;
  int Parent = -1; ///< body index; -1 for the world
  RigidPose Pose;  ///< relative to the parent body
  std::vector<JointRec> Joints;
  std::vector<UserFrame> Sites;
  Location Loc;
  InertiaSpec Inertia; ///< from <inertial>, in the body frame
  bool HasGeoms = false;
  Location FirstGeom;
};

class MJCFReader {
public:
  MJCFReader(SourceMgr &SM, DiagEngine &Diags, const MJCFOptions &Opts)
      : SM(SM), Diags(Diags), Opts(Opts) {}
  std::optional<RobotModel> run(uint32_t File, size_t Begin, size_t End);

private:
  InFlightDiag error(const XElem &E) {
    Ok = false;
    return Diags.error(E.Loc);
  }
  /// Reports, at \p L, a name that cannot be a frame or joint symbol.
  bool checkName(Location L, const char *What, const std::string &N) {
    if (isValidSymbolName(N))
      return true;
    Ok = false;
    Diags.error(L) << What << " name '" << N
                   << "' must be non-empty printable ASCII without '\"' and "
                      "'\\'";
    return false;
  }
  /// checkName, and that no other element of the kind has the name (MuJoCo
  /// keeps one name space per kind); then \p Taken has it.
  bool claimName(std::unordered_map<std::string, Location> &Taken,
                 const XElem &E, const char *What, const std::string &N) {
    if (!checkName(E.Loc, What, N))
      return false;
    auto [It, New] = Taken.emplace(N, E.Loc);
    if (!New) {
      auto D = error(E);
      D << "duplicate " << What << " name '" << N << "'";
      D.attachNote(It->second) << "first defined here";
    }
    return New;
  }
  /// Reads a file (the main one, or an included one, whose root element
  /// MuJoCo ignores) into the element tree; \p Depth is the nesting of the
  /// <include> that reads it.
  const XElem *load(uint32_t File, size_t Begin, size_t End,
                    unsigned IncludeDepth, unsigned Depth, bool Main);
  /// Converts \p E and its children, splicing in <include>d files.
  void convert(const TiXmlElement *E, const XMLChunk &C, XElem &Out,
               unsigned IncludeDepth, unsigned Depth);
  void include(const TiXmlElement *E, const XMLChunk &C, XElem &Parent,
               unsigned IncludeDepth, unsigned Depth);

  /// \p N numbers from attribute text \p Text of \p E.
  bool numbers(const XElem &E, const char *A, const std::string &Text,
               unsigned N, double *Out);
  /// Attribute \p A of \p E, else of its default class \p Cls.
  const std::string *get(const XElem &E, const DefaultClass *Cls,
                         const char *A) const;
  bool getNumbers(const XElem &E, const DefaultClass *Cls, const char *A,
                  unsigned N, double *Out);
  std::optional<bool> getBool(const XElem &E, const DefaultClass *Cls,
                              const char *A, const char *Extra = nullptr);
  /// The class an element uses: its own 'class', else \p Inherited.
  const DefaultClass *classOf(const XElem &E, const DefaultClass *Inherited);
  const DefaultClass *findClass(const XElem &E, const std::string &Name);
  /// pos and orientation of a body or site.
  RigidPose frame(const XElem &E, const DefaultClass *Cls);
  bool orientation(const XElem &E, const std::string &A,
                   const std::string &Text, Matrix3d &R);

  void readCompiler(const XElem &E);
  /// A <default>: nested in class \p Parent, or at the top level (null).
  void readDefault(const XElem &E, const DefaultClass *Parent);
  /// A <body> in body \p Parent, placed in \p Outer: the pose of the
  /// enclosing <frame>s in the parent's frame (identity without one).
  void readBody(const XElem &E, int Parent, const DefaultClass *Cls,
                const RigidPose &Outer);
  /// The children of body \p Index (0: the world) or of a <frame> in it.
  void readChildren(const XElem &E, size_t Index, const DefaultClass *Cls,
                    const RigidPose &Outer);
  void readJoint(const XElem &E, const DefaultClass *Cls, BodyRec &B);
  void readSite(const XElem &E, const DefaultClass *Cls, BodyRec &B,
                const RigidPose &Outer);
  void readInertial(const XElem &E, BodyRec &B);
  std::optional<RobotModel> build();

  SourceMgr &SM;
  DiagEngine &Diags;
  const MJCFOptions Opts;
  bool Ok = true;
  std::deque<XElem> Pool;
  std::string BaseDir;
  std::set<std::string> Included;
  std::string ModelName;

  bool Degrees = true; ///< <compiler angle="degree">, MuJoCo's default
  std::string EulerSeq = "xyz";
  /// <compiler autolimits>: current MuJoCo's default is true, 2.2.2's false.
  bool AutoLimits = Opts.Compat == MJCFOptions::Rules::Current;
  /// <compiler inertiafromgeom>: "auto" (geoms only without <inertial>),
  /// "true" or "false".
  std::string InertiaFromGeom = "auto";
  const bool KeepNearUnit = Opts.Compat == MJCFOptions::Rules::Current;
  /// MuJoCo's class 0, which elements without a class use: every top-level
  /// <default> adds to it and names it (its 'class', else "main"), the last
  /// name standing; the nested classes by name.
  DefaultClass Top;
  std::string TopName = "main";
  std::map<std::string, DefaultClass> Classes;

  std::vector<BodyRec> Bodies; ///< Bodies[0] is the world
  std::unordered_map<std::string, size_t> BodyIndex;
  std::unordered_map<std::string, Location> JointNames, SiteNames;
};

} // namespace

/// MuJoCo's include files are found relative to the main file's folder.
static std::string directoryOf(const std::string &Path) {
  size_t Slash = Path.rfind('/');
  return Slash == std::string::npos ? "" : Path.substr(0, Slash + 1);
}

static std::string stemOf(const std::string &Path) {
  std::string Base = Path.substr(Path.rfind('/') + 1);
  size_t Dot = Base.rfind('.');
  return Dot == std::string::npos || Dot == 0 ? Base : Base.substr(0, Dot);
}

const XElem *MJCFReader::load(uint32_t File, size_t Begin, size_t End,
                              unsigned IncludeDepth, unsigned Depth,
                              bool Main) {
  TiXmlDocument Doc;
  XMLChunk Chunk;
  if (!parseXMLChecked(SM, Diags, File, Begin, End, MaxMJCFDepth,
                       "every body nests in its parent, but no robot has "
                       "that many links in a chain",
                       Doc, Chunk)) {
    Ok = false;
    return nullptr;
  }
  const TiXmlElement *Root = Doc.RootElement();
  if (!Root || (Main && std::string(Root->Value()) != "mujoco")) {
    Ok = false;
    Diags.error(Chunk.loc(Root))
        << (Main ? "an MJCF file has one <mujoco> element at the top"
                 : "an included file needs a root element (<mujoco> or "
                   "<mujocoinclude>)")
        << (Root ? std::string(", not <") + Root->Value() + ">" : "");
    return nullptr;
  }
  XElem &Out = Pool.emplace_back();
  convert(Root, Chunk, Out, IncludeDepth, Depth);
  return &Out;
}

void MJCFReader::convert(const TiXmlElement *E, const XMLChunk &C, XElem &Out,
                         unsigned IncludeDepth, unsigned Depth) {
  Out.Tag = E->Value();
  Out.Loc = C.loc(E);
  // Each file is checked for depth, but included files add up: this bounds
  // the recursion here and in every walk of the tree.
  if (Depth > MaxMJCFDepth) {
    Ok = false;
    Diags.error(Out.Loc) << "elements nest more than " << unsigned(MaxMJCFDepth)
                         << " levels deep here, counting included files";
    return;
  }
  for (const TiXmlAttribute *A = E->FirstAttribute(); A; A = A->Next())
    Out.Attrs.emplace_back(A->Name(), A->Value());
  for (const TiXmlElement *K = E->FirstChildElement(); K;
       K = K->NextSiblingElement()) {
    if (std::string(K->Value()) == "include") {
      include(K, C, Out, IncludeDepth, Depth + 1);
      continue;
    }
    XElem &Kid = Pool.emplace_back();
    convert(K, C, Kid, IncludeDepth, Depth + 1);
    Out.Kids.push_back(&Kid);
  }
}

void MJCFReader::include(const TiXmlElement *E, const XMLChunk &C,
                         XElem &Parent, unsigned IncludeDepth, unsigned Depth) {
  const char *F = E->Attribute("file");
  Location L = C.loc(E);
  if (!F || !*F) {
    Ok = false;
    Diags.error(L) << "<include> needs attribute 'file'";
    return;
  }
  if (E->FirstChild()) {
    Ok = false;
    Diags.error(L) << "<include> cannot have children";
    return;
  }
  std::string Path = F[0] == '/' ? std::string(F) : BaseDir + F;
  if (!Included.insert(Path).second) {
    Ok = false;
    Diags.error(L) << "file '" << Path
                   << "' is included twice (MuJoCo includes a file once)";
    return;
  }
  // Nesting is bounded by the include-once rule; this bounds the recursion.
  if (IncludeDepth >= 64) {
    Ok = false;
    Diags.error(L) << "<include>s nest more than 64 files deep";
    return;
  }
  // A model's files are in its folder: an include must not read the rest of
  // the machine (/etc/passwd, ../../secret) unless asked to.
  if (!Opts.AllowIncludeOutside &&
      !isPathWithin(Path, BaseDir.empty() ? "." : BaseDir)) {
    Ok = false;
    Diags.error(L) << "cannot include '" << F
                   << "': it is outside the model's folder '"
                   << (BaseDir.empty() ? "." : BaseDir)
                   << "' (--allow-include-outside reads it)";
    return;
  }
  // A model is made of files: not of devices or pipes (/dev/zero).
  std::error_code EC;
  if (std::filesystem::exists(Path, EC) &&
      !std::filesystem::is_regular_file(Path, EC)) {
    Ok = false;
    Diags.error(L) << "cannot include '" << F << "': not a regular file";
    return;
  }
  std::string Err;
  std::optional<uint32_t> File = SM.addFile(Path, Err);
  if (!File) {
    Ok = false;
    Diags.error(L) << "cannot include '" << F << "': " << Err;
    return;
  }
  // Its errors quote its lines: only when it is XML at all, so that
  // including a file of another kind shows none of its content.
  const std::string &Text = *SM.getText(*File);
  size_t First = Text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  First = Text.find_first_not_of(" \t\r\n", First);
  if (First == std::string::npos || Text[First] != '<') {
    Ok = false;
    Diags.error(L) << "cannot include '" << F
                   << "': it is not an XML file (it does not start with '<')";
    return;
  }
  const XElem *Root =
      load(*File, 0, std::string::npos, IncludeDepth + 1, Depth, false);
  if (!Root)
    return;
  // The included root's children take the <include>'s place.
  Parent.Kids.insert(Parent.Kids.end(), Root->Kids.begin(), Root->Kids.end());
}

bool MJCFReader::numbers(const XElem &E, const char *A, const std::string &Text,
                         unsigned N, double *Out) {
  std::string Why;
  if (!parseXMLNumbers(Text, N, Out, Why)) {
    error(E) << "attribute '" << A << "' of <" << E.Tag << ">" << Why;
    return false;
  }
  return true;
}

const std::string *MJCFReader::get(const XElem &E, const DefaultClass *Cls,
                                   const char *A) const {
  if (const std::string *V = E.attr(A))
    return V;
  if (!Cls)
    return nullptr;
  auto T = Cls->ByTag.find(E.Tag);
  if (T == Cls->ByTag.end())
    return nullptr;
  auto V = T->second.find(A);
  return V == T->second.end() ? nullptr : &V->second;
}

bool MJCFReader::getNumbers(const XElem &E, const DefaultClass *Cls,
                            const char *A, unsigned N, double *Out) {
  const std::string *V = get(E, Cls, A);
  return !V || numbers(E, A, *V, N, Out);
}

std::optional<bool> MJCFReader::getBool(const XElem &E, const DefaultClass *Cls,
                                        const char *A, const char *Extra) {
  const std::string *V = get(E, Cls, A);
  if (!V || (Extra && *V == Extra))
    return std::nullopt;
  if (*V == "true")
    return true;
  if (*V == "false")
    return false;
  error(E) << "attribute '" << A << "' of <" << E.Tag << "> is '" << *V
           << "'; expected 'true' or 'false'"
           << (Extra ? std::string(" or '") + Extra + "'" : "");
  return std::nullopt;
}

const DefaultClass *MJCFReader::findClass(const XElem &E,
                                          const std::string &Name) {
  if (Name == TopName)
    return &Top;
  auto It = Classes.find(Name);
  if (It != Classes.end())
    return &It->second;
  auto D = error(E);
  D << "unknown default class '" << Name << "'";
  std::vector<std::string> Known = {TopName};
  for (const auto &[N, C] : Classes)
    Known.push_back(N);
  std::string Near = closestMatch(Name, Known);
  if (!Near.empty())
    D << "; did you mean '" << Near << "'?";
  return nullptr;
}

const DefaultClass *MJCFReader::classOf(const XElem &E,
                                        const DefaultClass *Inherited) {
  const std::string *C = E.attr("class");
  return C ? findClass(E, *C) : Inherited;
}

/// Rounds rotation-matrix entries within a few ulps of 0 and +-1 to those
/// values, so that quaternions such as "1 1 0 0" give exact zeros (which
/// constant folding removes), as URDF and KinDSL angles of pi/2 do.
static void snap(Matrix3d &R) {
  for (int I = 0; I < 9; ++I) {
    double &X = R.data()[I];
    if (std::fabs(X) < 1e-15)
      X = 0;
    else if (std::fabs(std::fabs(X) - 1) < 1e-15)
      X = X > 0 ? 1 : -1;
  }
}

static Matrix3d rotAbout(int Axis, double A) {
  double C = exactCos(A), S = exactSin(A);
  Matrix3d R = Matrix3d::Identity();
  int I = (Axis + 1) % 3, J = (Axis + 2) % 3;
  R(I, I) = C;
  R(I, J) = -S;
  R(J, I) = S;
  R(J, J) = C;
  return R;
}

/// Rodrigues' formula about a unit axis.
static Matrix3d axisAngle(const Vector3d &U, double A) {
  double C = exactCos(A), S = exactSin(A);
  Matrix3d K;
  K << 0, -U.z(), U.y(), U.z(), 0, -U.x(), -U.y(), U.x(), 0;
  return Matrix3d::Identity() + S * K + (1 - C) * K * K;
}

/// MuJoCo's mjEPS. Its mjuu_normvec compares the *squared* norm with it, so
/// a vector shorter than 1e-7 counts as zero.
constexpr double MjEPS = 1e-14;

/// mjuu_normvec: scales \p V to unit length; false, \p V untouched, when
/// it counts as zero. Current MuJoCo keeps a vector within mjEPS of unit
/// length as given (\p KeepNearUnit); 2.2.2 divides it too, and the
/// differential test (unittests/MjcfOrientationTest.cpp) tells the two
/// apart. A vector whose squared norm overflows (components over 1e154) is
/// scaled by its largest component first, where MuJoCo would divide it by
/// infinity.
static bool normvec(Vector3d &V, bool KeepNearUnit) {
  double N2 = V[0] * V[0] + V[1] * V[1] + V[2] * V[2];
  if (N2 < MjEPS)
    return false;
  if (std::isinf(N2)) {
    V /= V.cwiseAbs().maxCoeff();
    V.normalize();
    return true;
  }
  double N = std::sqrt(N2);
  if (!KeepNearUnit || std::fabs(N - 1) > MjEPS)
    V /= N;
  return true;
}

/// MuJoCo's smallest quaternion (mju_normalize4's mjMINVAL): below it a
/// quaternion becomes the identity, which ILK reports as an error instead.
constexpr double MinQuatNorm = 1e-15;

/// mjuu_frame2quat: the unit quaternion of the frame with axes \p X, \p Y,
/// \p Z (columns), from its largest component.
static Eigen::Quaterniond frameQuaternion(const Vector3d &X, const Vector3d &Y,
                                          const Vector3d &Z) {
  const Vector3d *M[3] = {&X, &Y, &Z}; // M[c][r]
  auto At = [&](int C, int R) { return (*M[C])[R]; };
  double Q[4];
  if (At(0, 0) + At(1, 1) + At(2, 2) > 0) {
    Q[0] = 0.5 * std::sqrt(1 + At(0, 0) + At(1, 1) + At(2, 2));
    Q[1] = 0.25 * (At(1, 2) - At(2, 1)) / Q[0];
    Q[2] = 0.25 * (At(2, 0) - At(0, 2)) / Q[0];
    Q[3] = 0.25 * (At(0, 1) - At(1, 0)) / Q[0];
  } else if (At(0, 0) > At(1, 1) && At(0, 0) > At(2, 2)) {
    Q[1] = 0.5 * std::sqrt(1 + At(0, 0) - At(1, 1) - At(2, 2));
    Q[0] = 0.25 * (At(1, 2) - At(2, 1)) / Q[1];
    Q[2] = 0.25 * (At(1, 0) + At(0, 1)) / Q[1];
    Q[3] = 0.25 * (At(2, 0) + At(0, 2)) / Q[1];
  } else if (At(1, 1) > At(2, 2)) {
    Q[2] = 0.5 * std::sqrt(1 - At(0, 0) + At(1, 1) - At(2, 2));
    Q[0] = 0.25 * (At(2, 0) - At(0, 2)) / Q[2];
    Q[1] = 0.25 * (At(1, 0) + At(0, 1)) / Q[2];
    Q[3] = 0.25 * (At(2, 1) + At(1, 2)) / Q[2];
  } else {
    Q[3] = 0.5 * std::sqrt(1 - At(0, 0) - At(1, 1) + At(2, 2));
    Q[0] = 0.25 * (At(0, 1) - At(1, 0)) / Q[3];
    Q[1] = 0.25 * (At(2, 0) + At(0, 2)) / Q[3];
    Q[2] = 0.25 * (At(2, 1) + At(1, 2)) / Q[3];
  }
  Eigen::Quaterniond U(Q[0], Q[1], Q[2], Q[3]);
  U.normalize();
  return U;
}

bool MJCFReader::orientation(const XElem &E, const std::string &A,
                             const std::string &Text, Matrix3d &R) {
  const double Unit = Degrees ? M_PI / 180 : 1;
  double V[6];
  if (A == "quat") {
    if (!numbers(E, "quat", Text, 4, V))
      return false;
    double Big = std::max(
        {std::fabs(V[0]), std::fabs(V[1]), std::fabs(V[2]), std::fabs(V[3])});
    if (Big * 2 < MinQuatNorm) {
      error(E) << "attribute 'quat' of <" << E.Tag << "> is zero";
      return false;
    }
    // MuJoCo normalizes quaternions (w x y z).
    Eigen::Quaterniond Q(V[0] / Big, V[1] / Big, V[2] / Big, V[3] / Big);
    Q.normalize();
    R = Q.toRotationMatrix();
  } else if (A == "axisangle") {
    if (!numbers(E, "axisangle", Text, 4, V))
      return false;
    Vector3d U(V[0], V[1], V[2]);
    if (!normvec(U, KeepNearUnit)) {
      error(E) << "attribute 'axisangle' of <" << E.Tag
               << "> has an axis shorter than 1e-7 (MuJoCo: \"axisangle too "
                  "small\")";
      return false;
    }
    R = axisAngle(U, V[3] * Unit);
  } else if (A == "euler") {
    if (!numbers(E, "euler", Text, 3, V))
      return false;
    // Lower case: about the rotated axes (intrinsic, multiplied on the
    // right); upper case: about the fixed axes (extrinsic, on the left).
    R = Matrix3d::Identity();
    for (int I = 0; I < 3; ++I) {
      char C = EulerSeq[I];
      bool Intrinsic = C >= 'a';
      Matrix3d Ri = rotAbout((Intrinsic ? C - 'x' : C - 'X'), V[I] * Unit);
      R = Intrinsic ? Matrix3d(R * Ri) : Matrix3d(Ri * R);
    }
  } else if (A == "xyaxes") {
    if (!numbers(E, "xyaxes", Text, 6, V))
      return false;
    Vector3d X(V[0], V[1], V[2]), Y(V[3], V[4], V[5]);
    // MuJoCo makes y orthogonal to x; what is left must not vanish.
    const char *Bad = nullptr;
    if (!normvec(X, KeepNearUnit)) {
      Bad = "its x axis is shorter than 1e-7 (MuJoCo: \"xaxis too small\")";
    } else {
      Y -= X * X.dot(Y);
      if (!normvec(Y, KeepNearUnit))
        Bad = "its y axis orthogonal to x is shorter than 1e-7 (MuJoCo: "
              "\"yaxis too small\")";
    }
    if (Bad) {
      error(E) << "attribute 'xyaxes' of <" << E.Tag
               << "> is degenerate: " << Bad;
      return false;
    }
    // As MuJoCo: z = x cross y made unit, then the frame through a unit
    // quaternion (mjuu_frame2quat). When y was nearly along x, the rounding
    // of its remainder leaves it off orthogonal by up to 1e-16 / |remainder|
    // (1e-9 at 1e-7); the quaternion spreads that error as MuJoCo does,
    // where the columns taken as they are would differ from MuJoCo's frame.
    Vector3d Z = X.cross(Y);
    if (!normvec(Z, KeepNearUnit)) {
      error(E) << "attribute 'xyaxes' of <" << E.Tag
               << "> is degenerate: cross(xaxis, yaxis) is shorter than 1e-7";
      return false;
    }
    R = frameQuaternion(X, Y, Z).toRotationMatrix();
  } else {
    if (!numbers(E, "zaxis", Text, 3, V))
      return false;
    Vector3d Z(V[0], V[1], V[2]);
    if (!normvec(Z, KeepNearUnit)) {
      error(E) << "attribute 'zaxis' of <" << E.Tag
               << "> is shorter than 1e-7 (MuJoCo: \"zaxis too small\")";
      return false;
    }
    // mjuu_z2quat: the shortest rotation taking (0, 0, 1) to Z, about x
    // when Z is (anti)parallel to it, which is when z x Z counts as zero.
    Vector3d Axis = Vector3d::UnitZ().cross(Z);
    double S = 0;
    if (normvec(Axis, KeepNearUnit))
      S = std::sqrt(Z.x() * Z.x() + Z.y() * Z.y());
    else
      Axis = Vector3d::UnitX();
    R = axisAngle(Axis, std::atan2(S, Z.z()));
  }
  snap(R);
  return true;
}

RigidPose MJCFReader::frame(const XElem &E, const DefaultClass *Cls) {
  RigidPose P;
  double Pos[3] = {0, 0, 0};
  if (getNumbers(E, Cls, "pos", 3, Pos))
    P.P = Vector3d(Pos[0], Pos[1], Pos[2]);
  static const char *const Kinds[] = {"quat", "axisangle", "xyaxes", "zaxis",
                                      "euler"};
  const char *Own = nullptr;
  for (const char *K : Kinds) {
    if (!E.attr(K))
      continue;
    if (Own) {
      error(E) << "<" << E.Tag << "> has both '" << Own << "' and '" << K
               << "'; give one orientation";
      return P;
    }
    Own = K;
  }
  // Each attribute comes from the element, else from its class. MuJoCo then
  // applies them in the order above, so the last one given wins (a class's
  // 'euler' overrides an element's 'quat'), but each is computed and
  // checked: a degenerate one is an error even when another overrides it.
  for (const char *K : Kinds)
    if (const std::string *Text = get(E, Cls, K))
      if (!orientation(E, K, *Text, P.R))
        break;
  return P;
}

void MJCFReader::readCompiler(const XElem &E) {
  if (const std::string *A = E.attr("angle")) {
    if (*A == "degree" || *A == "radian")
      Degrees = *A == "degree";
    else
      error(E) << "<compiler angle=\"" << *A
               << "\">: expected 'degree' or 'radian'";
  }
  if (const std::string *S = E.attr("eulerseq")) {
    bool Good = S->size() == 3;
    for (char C : *S)
      Good = Good && std::string("xyzXYZ").find(C) != std::string::npos;
    if (Good)
      EulerSeq = *S;
    else
      error(E) << "<compiler eulerseq=\"" << *S
               << "\">: expected three of the letters x, y, z, X, Y, Z";
  }
  if (std::optional<bool> B = getBool(E, nullptr, "autolimits"))
    AutoLimits = *B;
  if (const std::string *G = E.attr("inertiafromgeom")) {
    if (*G == "auto" || *G == "true" || *G == "false")
      InertiaFromGeom = *G;
    else
      error(E) << "<compiler inertiafromgeom=\"" << *G
               << "\">: expected 'auto', 'true' or 'false'";
  }
  if (const std::string *C = E.attr("coordinate"); C && *C != "local")
    error(E) << "<compiler coordinate=\"" << *C
             << "\">: ILK reads local coordinates only (MuJoCo's default)";
}

void MJCFReader::readDefault(const XElem &E, const DefaultClass *Parent) {
  const std::string *C = E.attr("class");
  if (Parent && !C) {
    error(E) << "a nested <default> needs a 'class'";
    return;
  }
  std::string Name = C ? *C : "main";
  // One name per class, the top-level one's included.
  const Location *First = nullptr;
  if (auto It = Classes.find(Name); It != Classes.end())
    First = &It->second.Loc;
  else if (Parent && Name == TopName)
    First = &Top.Loc;
  if (First) {
    auto D = error(E);
    D << "default class '" << Name << "' is defined twice";
    D.attachNote(*First) << "first defined here";
    return;
  }
  // A nested class starts as a copy of its parent; a top-level <default>
  // adds to class 0 and renames it.
  DefaultClass Cls = Parent ? *Parent : Top;
  Cls.Loc = E.Loc;
  // Only what ILK reads of joints and sites: a class copies its parent's,
  // so keeping every attribute of every element would grow with the square
  // of the nesting.
  static const std::set<std::string> Read = {
      "type", "pos",   "axis",      "range",  "limited", "ref",
      "quat", "euler", "axisangle", "xyaxes", "zaxis",   "fromto"};
  for (const XElem *K : E.Kids)
    if (K->Tag == "joint" || K->Tag == "site")
      for (const auto &[A, V] : K->Attrs)
        if (Read.count(A))
          Cls.ByTag[K->Tag][A] = V;
  const DefaultClass *Self;
  if (Parent) {
    Self = &(Classes[Name] = std::move(Cls));
  } else {
    Top = std::move(Cls);
    TopName = Name;
    Self = &Top;
  }
  // Children inherit everything of this class, whatever the order.
  for (const XElem *K : E.Kids)
    if (K->Tag == "default")
      readDefault(*K, Self);
}

void MJCFReader::readJoint(const XElem &E, const DefaultClass *Cls,
                           BodyRec &B) {
  JointRec J;
  J.Loc = E.Loc;
  if (const std::string *N = E.attr("name"))
    J.Name = *N;
  std::string Shown = !J.Name.empty()  ? "'" + J.Name + "'"
                      : B.Name.empty() ? std::string("of an unnamed body")
                                       : "of body '" + B.Name + "'";
  if (E.Tag == "freejoint") {
    J.Type = JointType::Free;
  } else {
    const std::string *T = get(E, Cls, "type");
    std::string Type = T ? *T : "hinge";
    if (Type == "hinge")
      J.Type = JointType::Hinge;
    else if (Type == "slide")
      J.Type = JointType::Slide;
    else if (Type == "ball")
      J.Type = JointType::Ball;
    else if (Type == "free")
      J.Type = JointType::Free;
    else {
      error(E) << "joint " << Shown << " has type '" << Type
               << "'; expected hinge, slide, ball or free";
      return;
    }
  }
  if (J.Type == JointType::Ball) {
    error(E) << "joint " << Shown
             << " is a ball joint: ILK has no ball joints yet (model it as "
                "three hinges with orthogonal axes)";
    return;
  }
  if (!J.Name.empty() && !claimName(JointNames, E, "joint", J.Name))
    return;
  if (J.Type != JointType::Free) {
    double V[3] = {0, 0, 0};
    if (getNumbers(E, Cls, "pos", 3, V))
      J.Pos = Vector3d(V[0], V[1], V[2]);
    double A[3] = {0, 0, 1};
    if (getNumbers(E, Cls, "axis", 3, A)) {
      J.Axis = Vector3d(A[0], A[1], A[2]);
      if (!normvec(J.Axis, KeepNearUnit)) {
        error(E) << "joint " << Shown
                 << " has an axis shorter than 1e-7 (MuJoCo: \"axis too "
                    "small\")";
        return;
      }
    }
    double Ref = 0;
    if (getNumbers(E, Cls, "ref", 1, &Ref) && Ref != 0) {
      error(E) << "joint " << Shown << " has ref=\"" << *get(E, Cls, "ref")
               << "\": ILK's joint positions are MuJoCo's qpos, so a "
                  "non-zero reference position is not supported";
      return;
    }
    const std::string *Range = get(E, Cls, "range");
    double Rg[2] = {0, 0};
    if (Range && !numbers(E, "range", *Range, 2, Rg))
      return;
    unsigned Errors = Diags.getNumErrors();
    std::optional<bool> Limited = getBool(E, Cls, "limited", "auto");
    if (Diags.getNumErrors() != Errors)
      return;
    // MuJoCo 2.2.2: a range of 0 0 is no range, and 'auto' is no 'limited'.
    const bool HasRange = Rg[0] != 0 || Rg[1] != 0;
    if (Limited)
      J.Limited = *Limited;
    else if (AutoLimits)
      J.Limited = HasRange;
    else if (HasRange) {
      error(E) << "joint " << Shown
               << " has 'range' but not 'limited'; set <compiler "
                  "autolimits=\"true\"> or give 'limited' (MuJoCo 2.2.2, "
                  "whose rules --mjcf-compat 2.2 applies, requires one of "
                  "them)";
      return;
    }
    if (J.Limited) {
      double Unit = J.Type == JointType::Hinge && Degrees ? M_PI / 180 : 1;
      J.Lower = Rg[0] * Unit;
      J.Upper = Rg[1] * Unit;
      if (J.Lower >= J.Upper) {
        error(E) << "joint " << Shown << " is limited to the range "
                 << formatDouble(Rg[0]) << " " << formatDouble(Rg[1])
                 << "; MuJoCo needs the lower limit below the upper";
        return;
      }
    }
  }
  B.Joints.push_back(J);
}

/// \p Outer then \p Inner.
static RigidPose compose(const RigidPose &Outer, const RigidPose &Inner) {
  RigidPose P;
  P.R = Outer.R * Inner.R;
  P.P = Outer.P + Outer.R * Inner.P;
  return P;
}

void MJCFReader::readInertial(const XElem &E, BodyRec &B) {
  if (B.Inertia.Present) {
    error(E) << "a body has at most one <inertial>";
    return;
  }
  // <inertial> takes no class (MuJoCo's defaults have none).
  RigidPose P = frame(E, nullptr);
  double Mass = 0, D[6] = {0, 0, 0, 0, 0, 0};
  const std::string *M = E.attr("mass");
  if (!M) {
    error(E) << "<inertial> needs 'mass'";
    return;
  }
  if (!numbers(E, "mass", *M, 1, &Mass))
    return;
  const std::string *Diag = E.attr("diaginertia"),
                    *Full = E.attr("fullinertia");
  if (Diag && Full) {
    error(E) << "<inertial> has both 'diaginertia' and 'fullinertia'";
    return;
  }
  if (!Diag && !Full) {
    error(E) << "<inertial> needs 'diaginertia' or 'fullinertia'";
    return;
  }
  if (Diag ? !numbers(E, "diaginertia", *Diag, 3, D)
           : !numbers(E, "fullinertia", *Full, 6, D))
    return;
  // fullinertia is M(1,1), M(2,2), M(3,3), M(1,2), M(1,3), M(2,3).
  Eigen::Matrix3d Ic;
  Ic << D[0], D[3], D[4], D[3], D[1], D[5], D[4], D[5], D[2];
  B.Inertia = inertiaFromCoMFrame(Mass, P, Ic, E.Loc);
}

void MJCFReader::readSite(const XElem &E, const DefaultClass *Cls, BodyRec &B,
                          const RigidPose &Outer) {
  if (get(E, Cls, "fromto")) {
    error(E) << "site " << (E.attr("name") ? "'" + *E.attr("name") + "' " : "")
             << "has 'fromto' (its own or its class's): ILK does not place "
                "sites from 'fromto'; give 'pos' and an orientation";
    return;
  }
  UserFrame F;
  F.Pose = compose(Outer, frame(E, Cls));
  F.Loc = E.Loc;
  const std::string *N = E.attr("name");
  if (!N)
    return; // an unnamed site cannot be queried
  if (!claimName(SiteNames, E, "site", *N))
    return;
  F.Name = *N;
  B.Sites.push_back(F);
}

void MJCFReader::readBody(const XElem &E, int Parent, const DefaultClass *Cls,
                          const RigidPose &Outer) {
  // Every check that can fail comes before the body is recorded. Unnamed
  // bodies are named in build(), after every user name is known.
  size_t Index = Bodies.size();
  BodyRec B;
  B.Parent = Parent;
  B.Loc = E.Loc;
  if (const std::string *N = E.attr("name")) {
    if (!checkName(E.Loc, "body", *N))
      return;
    auto It = BodyIndex.find(*N);
    if (It != BodyIndex.end()) {
      auto D = error(E);
      D << "duplicate body name '" << *N << "'";
      D.attachNote(Bodies[It->second].Loc)
          << (It->second == 0 ? "the world body is named 'world'"
                              : "first defined here");
      return;
    }
    B.Name = *N;
  }
  if (const std::string *C = E.attr("childclass")) {
    Cls = findClass(E, *C);
    if (!Cls)
      return;
  }
  B.Pose = compose(Outer, frame(E, nullptr)); // bodies have no defaults
  if (!B.Name.empty())
    BodyIndex.emplace(B.Name, Index);
  Bodies.push_back(B);
  readChildren(E, Index, Cls, RigidPose());
}

void MJCFReader::readChildren(const XElem &E, size_t Index,
                              const DefaultClass *Cls, const RigidPose &Outer) {
  const bool InFrame = E.Tag == "frame";
  for (const XElem *K : E.Kids) {
    const std::string &T = K->Tag;
    if (T == "joint" || T == "freejoint") {
      if (Index == 0 && !InFrame)
        error(*K) << "the world body cannot have joints";
      else if (InFrame)
        // A joint moves its body about an anchor in the body frame; ILK
        // does not move one by a <frame>'s offset.
        error(*K) << "<" << T
                  << "> inside a <frame>: ILK reads bodies, sites and "
                     "frames there; give the joint in its body";
      else if (T == "freejoint")
        readJoint(*K, nullptr, Bodies[Index]);
      else if (const DefaultClass *KC = classOf(*K, Cls))
        readJoint(*K, KC, Bodies[Index]);
    } else if (T == "site") {
      if (const DefaultClass *KC = classOf(*K, Cls))
        readSite(*K, KC, Bodies[Index], Outer);
    } else if (T == "inertial") {
      if (InFrame)
        error(*K) << "<inertial> inside a <frame>: give it in its body";
      else if (Index != 0)
        readInertial(*K, Bodies[Index]);
    } else if (T == "geom") {
      if (!Bodies[Index].HasGeoms)
        Bodies[Index].FirstGeom = K->Loc;
      Bodies[Index].HasGeoms = true;
    } else if (T == "body") {
      readBody(*K, int(Index), Cls, Outer);
    } else if (T == "frame" && Opts.Compat == MJCFOptions::Rules::Current) {
      // MuJoCo 3's <frame>: its pos and orientation place its children in
      // the enclosing body, and its childclass is theirs.
      const DefaultClass *FC = Cls;
      if (const std::string *C = K->attr("childclass"))
        if (!(FC = findClass(*K, *C)))
          continue;
      readChildren(*K, Index, FC, compose(Outer, frame(*K, nullptr)));
    } else if (T == "frame") {
      error(*K) << "<frame> is not MJCF of MuJoCo 2.2.2, whose rules "
                   "--mjcf-compat 2.2 applies; place its bodies directly";
    } else if (T == "replicate" || T == "attach") {
      error(*K) << "<" << T
                << "> (MuJoCo 3) is not read by ILK; write out the bodies "
                   "it makes";
    } else if (T == "composite") {
      error(*K) << "<composite> makes bodies and joints that ILK does not "
                   "generate; write them out";
    }
  }
}

/// \p N, or N_2, N_3, ... whichever \p Taken does not have yet; taken then.
static std::string uniqueName(std::set<std::string> &Taken,
                              const std::string &N) {
  std::string U = N;
  for (int K = 2; Taken.count(U); ++K)
    U = N + "_" + std::to_string(K);
  Taken.insert(U);
  return U;
}

std::optional<RobotModel> MJCFReader::build() {
  std::set<std::string> LinkNames;
  for (const BodyRec &Bd : Bodies)
    LinkNames.insert(Bd.Name);
  // Unnamed bodies: body<id>, MuJoCo's body number, unless a name has it.
  for (size_t I = 1; I < Bodies.size(); ++I)
    if (Bodies[I].Name.empty())
      Bodies[I].Name = uniqueName(LinkNames, "body" + std::to_string(I));
  // The floating base: a top-level body with a free joint, its only joint.
  int Free = -1;
  for (size_t I = 1; I < Bodies.size(); ++I)
    for (const JointRec &J : Bodies[I].Joints) {
      if (J.Type != JointType::Free)
        continue;
      if (Bodies[I].Parent != 0) {
        Ok = false;
        Diags.error(J.Loc) << "body '" << Bodies[I].Name
                           << "' has a free joint but is not a child of the "
                              "world (MuJoCo allows free joints only there)";
      } else if (Bodies[I].Joints.size() > 1) {
        Ok = false;
        Diags.error(J.Loc) << "body '" << Bodies[I].Name
                           << "' has a free joint and other joints; the free "
                              "joint must be its body's only joint";
      } else if (Free >= 0) {
        Ok = false;
        auto D = Diags.error(J.Loc);
        D << "bodies '" << Bodies[Free].Name << "' and '" << Bodies[I].Name
          << "' both have free joints; ILK models one floating base";
        D.attachNote(Bodies[Free].Loc) << "the first floating base";
      } else {
        Free = int(I);
      }
    }
  if (!Ok)
    return std::nullopt;
  if (Free >= 0) {
    for (size_t I = 1; I < Bodies.size(); ++I)
      if (Bodies[I].Parent == 0 && int(I) != Free) {
        auto D = Diags.error(Bodies[I].Loc);
        D << "body '" << Bodies[I].Name
          << "' is a child of the world beside the floating base '"
          << Bodies[Free].Name
          << "'; ILK computes one floating robot (make it a child of the "
             "floating base)";
        return std::nullopt;
      }
    if (!Bodies[0].Sites.empty())
      Diags.warning(Bodies[0].Sites[0].Loc)
          << "sites of the world body are ignored beside a floating base: "
             "ILK's world frame holds no other frames";
  }
  int Root = Free >= 0 ? Free : 0;
  RobotModelBuilder B(Diags, RobotModel::Format::MJCF, ModelName,
                      Bodies[Root].Loc);
  if (Free >= 0) {
    const JointRec &FJ = Bodies[Free].Joints[0];
    B.model().FloatingBase = true;
    B.model().FloatingJointName = FJ.Name;
    B.model().FloatingLoc = FJ.Loc;
  }
  std::set<std::string> JointTaken;
  for (const auto &[N, L] : JointNames)
    JointTaken.insert(N);
  auto AddLink = [&](const std::string &Name, Location Loc,
                     std::vector<UserFrame> Sites,
                     const BodyRec *Of = nullptr) {
    Link L;
    L.Name = Name;
    L.Id = int(B.model().Links.size());
    L.Loc = Loc;
    L.Frames = std::move(Sites);
    if (Of) {
      // MuJoCo's rule: geoms give the inertia without an <inertial>
      // ("auto"), or always ("true").
      L.Inertia = Of->Inertia;
      bool Geoms = Of->HasGeoms && InertiaFromGeom != "false" &&
                   (InertiaFromGeom == "true" || !Of->Inertia.Present);
      if (Geoms) {
        L.Inertia.FromGeoms = true;
        L.Inertia.Loc = Of->Inertia.Present ? Of->Inertia.Loc : Of->FirstGeom;
      }
    }
    return B.addLink(L);
  };
  std::vector<int> LinkOf(Bodies.size(), -1);
  LinkOf[Root] =
      AddLink(Bodies[Root].Name, Bodies[Root].Loc, Bodies[Root].Sites,
              Root == 0 ? nullptr : &Bodies[Root]);
  for (size_t I = 1; I < Bodies.size(); ++I) {
    if (int(I) == Root)
      continue;
    const BodyRec &Bd = Bodies[I];
    int Body = AddLink(Bd.Name, Bd.Loc, Bd.Sites, &Bd);
    LinkOf[I] = Body;
    int Prev = LinkOf[Bd.Parent];
    RigidPose Offset = Bd.Pose;
    auto Connect = [&](ModelJoint J, int Child) {
      int JI = B.addJoint(J);
      bool Done = B.connect(JI, Prev, Child, Bd.Loc, J.Loc);
      ILK_ASSERT(Done, "an MJCF body tree that is not a tree");
      (void)Done;
      Prev = Child;
    };
    // MuJoCo moves the body by each joint in turn, a hinge about its anchor
    // `pos` in the body frame: body = offset * T(p) R(q) T(-p) * ...; a
    // slide's anchor does not change the motion.
    size_t K = 0, Count = Bd.Joints.size();
    for (const JointRec &JR : Bd.Joints) {
      ModelJoint J;
      J.Name = JR.Name;
      if (J.Name.empty())
        J.Name = uniqueName(
            JointTaken, Bd.Name + "_joint" +
                            (Count > 1 ? std::to_string(K) : std::string()));
      J.Kind = JR.Type == JointType::Hinge ? ModelJointKind::Revolute
                                           : ModelJointKind::Prismatic;
      J.Loc = JR.Loc;
      J.Axis = JR.Axis;
      J.HasLimits = JR.Limited;
      J.Lower = JR.Lower;
      J.Upper = JR.Upper;
      Vector3d Anchor = JR.Type == JointType::Hinge ? JR.Pos : Vector3d::Zero();
      J.Origin = Offset;
      J.Origin.P += Offset.R * Anchor;
      bool Last = ++K == Count;
      int Child = Last && Anchor.isZero(0)
                      ? Body
                      : AddLink(uniqueName(LinkNames, Bd.Name + "/" + J.Name),
                                JR.Loc, {});
      Connect(J, Child);
      Offset = RigidPose();
      Offset.P = -Anchor;
    }
    if (Prev != Body) {
      ModelJoint J;
      J.Name = uniqueName(JointTaken, Bd.Name + "_weld");
      J.Kind = ModelJointKind::Fixed;
      J.Loc = Bd.Loc;
      J.Origin = Offset;
      Connect(J, Body);
    }
  }
  if (!B.checkTree())
    return std::nullopt;
  return B.finish(RobotModelBuilder::Numbering::InJointOrder);
}

std::optional<RobotModel> MJCFReader::run(uint32_t File, size_t Begin,
                                          size_t End) {
  const std::string &Path = SM.getFileName(File);
  BaseDir = Path == "<stdin>" ? "" : directoryOf(Path);
  Included.insert(Path); // including the main file is a repetition too
  const XElem *Root = load(File, Begin, End, 0, 0, true);
  if (!Root)
    return std::nullopt;
  const std::string *Model = Root->attr("model");
  ModelName = Model ? *Model : stemOf(Path == "<stdin>" ? "mujoco" : Path);
  if (!checkName(Root->Loc, "model", ModelName))
    return std::nullopt;
  // MuJoCo reads the compiler options and the defaults before the bodies,
  // wherever they are in the file.
  for (const XElem *K : Root->Kids)
    if (K->Tag == "compiler")
      readCompiler(*K);
  Top.Loc = Root->Loc;
  for (const XElem *K : Root->Kids)
    if (K->Tag == "default")
      readDefault(*K, nullptr);
  if (!Ok)
    return std::nullopt;
  BodyRec World;
  World.Name = "world";
  World.Loc = Root->Loc;
  Bodies.push_back(World);
  BodyIndex.emplace("world", 0);
  const DefaultClass *Main = &Top;
  bool Seen = false;
  for (const XElem *W : Root->Kids) {
    if (W->Tag != "worldbody")
      continue;
    if (!Seen)
      Bodies[0].Loc = W->Loc;
    Seen = true;
    readChildren(*W, 0, Main, RigidPose());
  }
  if (!Ok)
    return std::nullopt;
  if (Bodies.size() == 1) {
    Diags.error(Root->Loc) << "model '" << ModelName
                           << "' has no bodies in a <worldbody>";
    return std::nullopt;
  }
  return build();
}

bool ilk::parseMJCFCompat(const std::string &Text, MJCFOptions &O,
                          std::string &Err) {
  if (Text == "2.2")
    O.Compat = MJCFOptions::Rules::MuJoCo22;
  else if (Text.empty() || Text == "current" || Text == "3")
    O.Compat = MJCFOptions::Rules::Current;
  else {
    Err = "--mjcf-compat takes 2.2 or current, not '" + Text + "'";
    return false;
  }
  return true;
}

std::optional<RobotModel> ilk::parseMJCF(SourceMgr &SM, DiagEngine &Diags,
                                         uint32_t File, size_t Begin,
                                         size_t End, const MJCFOptions &Opts) {
  return MJCFReader(SM, Diags, Opts).run(File, Begin, End);
}
