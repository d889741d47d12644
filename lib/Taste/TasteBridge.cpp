//===- TasteBridge.cpp - TASTE function blocks around generated solvers ---===//
//
// The block's files are written from one description of the requested
// solvers (their parameters in signature order, with the back end's names
// and types) and one dproto model of both sides: TASTE's ASN.1 types
// (asn_*) and the back end's solver types (sol_*). Every conversion between
// them is a statement list from the dconv generator; the bridge adds the
// run-time size checks dconv leaves to it (docs/DConv.md).
//
//===----------------------------------------------------------------------===//
#include "ilk/CodeGen/C99Runtime.h"
#include "ilk/CodeGen/CppNames.h"
#include "ilk/CodeGen/EmissionPlan.h"
#include "ilk/CodeGen/Templates.h"
#include "ilk/DConv/ASN1.h"
#include "ilk/DConv/Conversion.h"
#include "ilk/DConv/DProto.h"
#include "ilk/DConv/DataView.h"
#include "ilk/Support/CommandLine.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/Escape.h"
#include "ilk/Support/Format.h"
#include "ilk/Taste/Taste.h"

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>

using namespace ilk;

static std::string join(const std::vector<std::string> &V,
                        const std::string &Sep) {
  std::string S;
  for (size_t I = 0; I < V.size(); ++I)
    S += (I ? Sep : "") + V[I];
  return S;
}

namespace {

/// One argument or result of a solver as the bridge passes it.
struct Param {
  TypeKind K = TypeKind::F64;
  unsigned N = 0;        ///< joint-state size, Jacobian columns
  std::string Name;      ///< the solver's name of it
  std::string LocalType; ///< the solver-side type of the bridge's local
  bool Velocity = false; ///< a vec3 that is a velocity IK target
};

/// A solver of the package as the bridge and its test call it.
struct BSolver {
  const Function *F = nullptr;
  const SolverPlan *Plan = nullptr;
  std::string Fn;   ///< the ILK name, as config.yml lists it
  std::string Call; ///< ur5::fk1, ur5_fk1
  std::vector<Param> Ins, Outs;
  bool IKPos = false, IKVel = false;
};

/// One conversion of a parameter: between dprotos Sol and Asn, which is the
/// whole ASN.1 value (a pose's parts are dprotos of Base-Pose, so that its
/// fields are looked up in the project's type); Member names the part in
/// comments.
struct Part {
  std::string Sol, Asn, Member;
};

class TasteWriter {
public:
  TasteWriter(const Module &M, const Target &Tgt, const TasteConfig &C,
              SourceMgr &SM, DiagEngine &Diags, const CodeGenOptions &Opts,
              FileMap &Files)
      : M(M), Tgt(Tgt), C(C), SM(SM), Diags(Diags), Opts(Opts), Files(Files),
        Block(C.BlockName.Value) {
    Upper = Block;
    for (char &Ch : Upper)
      Ch = char(std::toupper((unsigned char)Ch));
  }
  LogicalResult run();
  void setProjectASN1(const std::vector<std::string> &F) { ProjectASN1 = F; }

private:
  LogicalResult describeSolvers();
  LogicalResult checkConfig();
  std::string banner(const char *Open, const char *Close = "") const;
  std::string path(const std::string &Name) const {
    return std::string(TasteDirName) + "/" + Name;
  }
  static std::string asnType(const Param &P);
  std::vector<Part> parts(const Param &P) const;
  /// The expression the dconv statements read or write on the solver side.
  std::string solExpr(const Param &P) const;
  std::string solDDR(const char *Kind, unsigned N = 0) const;
  std::string dprotoModel() const;
  std::string ilkTypesASN1() const;
  LogicalResult loadConversions();
  LogicalResult convert(const std::string &From, const std::string &To,
                        const std::string &Src, const std::string &Dst,
                        std::string &Out);
  /// The parameters of solver_<fn> of \p S, declared or as names.
  std::vector<std::string> params(const BSolver &S, bool Declared) const;
  std::string prototype(const BSolver &S) const;
  /// <block>_PI_<fn>: the parameters of solver_<fn> and OUT_status.
  std::string piPrototype(const BSolver &S) const;
  /// The call of solver \p S on locals named after its parameters with
  /// \p Prefix; assigns the C99 IK status to \p Status if given.
  std::string call(const BSolver &S, const std::string &Prefix,
                   const std::string &Status) const;
  /// The statics the bridge keeps (and its test mirrors): the Eigen model
  /// constants, each position IK's settings, and whether the block started.
  std::string mcName() const { return Block + "_mc"; }
  std::string cfgName(const BSolver &S) const {
    return Block + "_cfg_" + cppIdentifier(S.Fn);
  }
  /// The definitions of the statics and the body of the function setting
  /// them: defaults, then config.yml's model_constants.
  std::string staticsDecl() const;

  std::string initStatements() const;
  std::string bridgeHeader() const;
  LogicalResult bridgeSource(std::string &Out);
  std::string skeletonHeader() const;
  std::string skeletonSource() const;
  std::string cmake() const;
  std::string makefile() const;
  std::string userInitPre() const;
  std::string linkings() const;
  std::string test() const;
  std::string testInputs(const BSolver &S) const;
  std::string testCompare(const BSolver &S) const;
  std::string elem(const Param &P, const std::string &V, const std::string &I,
                   const std::string &J) const;

  const Module &M;
  const Target &Tgt;
  TastePackage Pkg; ///< what the target says of its package
  bool Cxx = false; ///< the bridge is C++ (Pkg.Lang)
  const TasteConfig &C;
  SourceMgr &SM;
  DiagEngine &Diags;
  const CodeGenOptions &Opts;
  FileMap &Files;
  std::string Block, Upper, Robot, Header, BridgeLib;
  std::vector<std::string> SolverSources; ///< package files, from taste/
  unsigned Dofs = 0, MaxJoints = 1;
  std::vector<BSolver> All;
  std::vector<const BSolver *> Chosen;
  std::vector<const TasteConfig::Field *> ChosenFields; ///< config entries
  std::set<unsigned> JointSizes, JacSizes;
  // The conversion model, loaded once.
  asn1::Schema Schema;
  dconv::Model Model;
  std::unique_ptr<dconv::Generator> Gen;
  std::string DProtoText, ILKTypesText;
  /// The TASTE types' layouts: which arrays are of variable size (have an
  /// nCount) in the data view the bridge is written for.
  struct {
    bool Vec = true, Quat = true, PosePos = true, PoseOri = true;
  } Counts;
  /// The project's ASN.1 files (--taste-asn1), replacing the stand-ins.
  std::vector<std::string> ProjectASN1;
  /// Whether the array at \p Fields of type \p Qualified has an nCount.
  bool hasCount(const std::string &Qualified,
                const std::vector<std::string> &Fields);
};

} // namespace

/// Text for an ASN.1 `--` comment, which the next `--` would end.
static std::string asnCommentText(std::string_view S) {
  std::string T = commentText(S), Out;
  for (char Ch : T) {
    if (Ch == '-' && !Out.empty() && Out.back() == '-')
      Out += ' ';
    Out += Ch;
  }
  return Out;
}

std::string TasteWriter::banner(const char *Open, const char *Close) const {
  const std::string O = Open, Name = M.str(M.Name);
  std::string B = O + " Generated by ILK " + getILKVersion() +
                  " for TASTE function block '" + Block + "' of robot '" +
                  (O == "/*"   ? cBlockCommentText(Name)
                   : O == "--" ? asnCommentText(Name)
                               : commentText(Name)) +
                  "' (" + Tgt.Name + " back end).";
  B += std::string(" Do not edit.") + Close + "\n";
  return B;
}

LogicalResult TasteWriter::describeSolvers() {
  // The target describes its package; the bridge only reads that.
  if (failed(Tgt.Taste(M, Diags, Opts, Pkg)))
    return failure();
  Cxx = Pkg.Lang == TasteLang::Cxx;
  Robot = Pkg.Robot;
  Dofs = Pkg.Dofs;
  for (const TasteSolver &S : Pkg.Solvers) {
    BSolver B;
    B.F = S.Plan.F;
    B.Plan = &S.Plan;
    B.Call = S.Call;
    for (size_t I = 0; I < S.ArgNames.size(); ++I)
      B.Ins.push_back({B.F->Args[I]->Ty.Kind, B.F->Args[I]->Ty.N, S.ArgNames[I],
                       S.ArgTypes[I], false});
    for (size_t K = 0; K < S.OutNames.size(); ++K)
      B.Outs.push_back({B.F->Outputs[K].Ty.Kind, B.F->Outputs[K].Ty.N,
                        S.OutNames[K], S.OutTypes[K], false});
    All.push_back(B);
  }
  for (const std::string &Src : Pkg.Sources)
    SolverSources.push_back("../" + Src);
  for (BSolver &B : All) {
    B.Fn = M.str(B.F->Name);
    B.IKPos = B.Plan->HasIKPos;
    B.IKVel = B.Plan->HasIKVel;
    // A velocity IK's target vector is a velocity, not a position.
    for (const auto &O : B.F->Body)
      if (isIKOp(O->Kind) && getIKSpace(O->Kind) != IKSpace::Pose && !B.IKPos)
        for (size_t I = 0; I < B.F->Args.size(); ++I)
          if (O->Operands.size() > 1 && O->Operands[1] == B.F->Args[I].get())
            B.Ins[I].Velocity = true;
  }
  Header = Robot + ".h";
  return success();
}

LogicalResult TasteWriter::checkConfig() {
  bool Ok = true;
  if (C.RobotName.Value != M.str(M.Name)) {
    Diags.error(C.RobotName.Loc)
        << "the config is for robot '" << C.RobotName.Value
        << "', but the model is '" << M.str(M.Name) << "'";
    Ok = false;
  }
  if (C.SolverFilename.Given && C.SolverFilename.Value != Robot) {
    Diags.error(C.SolverFilename.Loc)
        << "the package's solver header is '" << Header
        << "': solver_filename must be '" << Robot << "' (or be left out)";
    Ok = false;
  }
  std::vector<std::string> Names;
  for (const BSolver &B : All)
    Names.push_back(B.Fn);
  for (const TasteConfig::Field &F : C.Functions) {
    auto It = std::find_if(All.begin(), All.end(),
                           [&](const BSolver &B) { return B.Fn == F.Value; });
    if (It == All.end()) {
      auto D = Diags.error(F.Loc);
      D << "no solver '" << F.Value << "' in the package";
      std::string Near = closestMatch(F.Value, Names);
      if (!Near.empty())
        D << "; did you mean '" << Near << "'?";
      D << " (its solvers: " << join(Names, ", ") << ")";
      Ok = false;
      continue;
    }
    Chosen.push_back(&*It);
    ChosenFields.push_back(&F);
  }
  // The block's files and file-scope names must not shadow the package's.
  if (Block == Robot) {
    Diags.error(C.BlockName.Loc)
        << "block_name '" << Block << "' would write taste/" << Block
        << ".h, which hides the package's " << Header
        << " from the bridge; choose another name";
    Ok = false;
  }
  std::map<std::string, const TasteConfig::Field *> Seen;
  for (size_t I = 0; I < Chosen.size(); ++I) {
    std::string G = "solver_" + cppIdentifier(Chosen[I]->Fn);
    auto [It, New] = Seen.insert({G, ChosenFields[I]});
    if (!New) {
      Diags.error(ChosenFields[I]->Loc)
          << "solvers '" << It->second->Value << "' and '"
          << ChosenFields[I]->Value << "' would both be " << G;
      Ok = false;
    }
  }
  std::vector<std::pair<std::string, Location>> Globals = {
      {"load_model_constants", C.BlockName.Loc},
      {Block + "_startup", C.BlockName.Loc},
      {Block + "_initialized", C.BlockName.Loc},
      {Block + "_mc", C.BlockName.Loc}};
  for (size_t I = 0; I < Chosen.size(); ++I) {
    const std::string Fn = cppIdentifier(Chosen[I]->Fn);
    for (const std::string &G :
         {"solver_" + Fn, Block + "_PI_" + Fn, Block + "_cfg_" + Fn})
      Globals.push_back({G, ChosenFields[I]->Loc});
  }
  for (const auto &[G, Loc] : Globals)
    if (Pkg.Globals.count(G)) {
      Diags.error(Loc) << "the bridge's " << G
                       << " would clash with the package's " << Pkg.GlobalsAre
                       << " " << G;
      Ok = false;
    }
  if (!Ok)
    return failure();
  BridgeLib = C.BridgeLibraryName.Given ? C.BridgeLibraryName.Value
                                        : "lib" + Block + "bridge.a";
  for (const BSolver *B : Chosen)
    for (const std::vector<Param> *Ps : {&B->Ins, &B->Outs})
      for (const Param &P : *Ps) {
        if (P.K == TypeKind::JState)
          JointSizes.insert(P.N);
        if (P.K == TypeKind::Jac)
          JacSizes.insert(P.N);
        if (P.K == TypeKind::JState || P.K == TypeKind::Jac)
          MaxJoints = std::max(MaxJoints, P.N);
      }
  // The joint vectors of the IK test targets' forward solvers.
  MaxJoints = std::max(MaxJoints, Dofs);
  return success();
}

std::string TasteWriter::asnType(const Param &P) {
  switch (P.K) {
  case TypeKind::Force: // solvers take and return neither
  case TypeKind::Inertia:
    ilk_unreachable("a solver parameter that is a force or an inertia");
  case TypeKind::F64:
    return "asn1SccT_Double";
  case TypeKind::Vec3:
    return "asn1SccWrappers_Vector3d";
  case TypeKind::Rot3:
    return "asn1SccWrappers_Quaterniond";
  case TypeKind::Pose:
    return "asn1SccBase_Pose";
  case TypeKind::Twist:
    return "asn1SccILK_Twist";
  case TypeKind::Accel:
    return "asn1SccILK_Acceleration";
  case TypeKind::Jac:
    return "asn1SccILK_Jacobian";
  case TypeKind::JState:
    return "asn1SccILK_JointVector";
  }
  ilk_unreachable("covered type kinds");
}

/// The ASN.1 object the parameter pointer \p Ptr points to.
static std::string asnExpr(const std::string &Ptr) { return "*" + Ptr; }

std::vector<Part> TasteWriter::parts(const Param &P) const {
  std::string N = std::to_string(P.N);
  switch (P.K) {
  case TypeKind::Force: // solvers take and return neither
  case TypeKind::Inertia:
    ilk_unreachable("a solver parameter that is a force or an inertia");
  case TypeKind::F64:
    return {};
  case TypeKind::Vec3:
    return {P.Velocity ? Part{"sol_velocity", "asn_velocity", ""}
                       : Part{"sol_position", "asn_position", ""}};
  case TypeKind::Rot3:
    return {{"sol_rotation", "asn_orientation", ""}};
  case TypeKind::Pose:
    return {{"sol_pose_position", "asn_pose_position", ".position"},
            {"sol_pose_orientation", "asn_pose_orientation", ".orientation"}};
  case TypeKind::Twist:
    return {{"sol_twist", "asn_twist", ""}};
  case TypeKind::Accel:
    return {{"sol_acceleration", "asn_acceleration", ""}};
  case TypeKind::Jac:
    return {{"sol_jacobian_" + N, "asn_jacobian_" + N, ""}};
  case TypeKind::JState:
    return {{"sol_joints_" + N, "asn_joints_" + N, ""}};
  }
  ilk_unreachable("covered type kinds");
}

std::string TasteWriter::solExpr(const Param &P) const {
  // The C99 back end's joint states and Jacobians are structs of one
  // array, which the model describes as the array.
  if (!Cxx && (P.K == TypeKind::JState || P.K == TypeKind::Jac))
    return "l_" + P.Name + ".data";
  return "l_" + P.Name;
}

std::string TasteWriter::solDDR(const char *Kind, unsigned N) const {
  std::string K = Kind, Ns = std::to_string(N);
  if (Cxx) {
    if (K == "pose")
      return "Eigen{Matrix<4,4>}";
    if (K == "vec3")
      return "Eigen{Matrix<3,1>}";
    if (K == "rot")
      return "Eigen{Matrix<3,3>}";
    if (K == "twist")
      return "Eigen{Matrix<6,1>}";
    if (K == "joints")
      return "Eigen{Matrix<" + Ns + ",1>}";
    return "Eigen{Matrix<6," + Ns + ">}";
  }
  if (K == "joints")
    return "c99{double[" + Ns + "]}";
  if (K == "jacobian")
    return "c99{double[" + std::to_string(6 * N) + "]}";
  return "ilk{" + K + "}";
}

std::string TasteWriter::dprotoModel() const {
  std::ostringstream OS;
  auto Simple = [&](const std::string &Name, const char *Sem, const char *Coord,
                    const std::string &Alg, const std::string &DDR,
                    const std::string &Dr) {
    OS << "dproto " << Name << " :: geometry {\n  semantic = " << Sem
       << "\n  coord = " << Coord << "\n  algebraic = " << Alg
       << "\n  ddr = :: " << DDR << "\n  dr = { " << Dr << " }\n}\n";
  };
  auto Matrix = [](unsigned R, unsigned Cn, unsigned Row0 = 0) {
    std::string S;
    for (unsigned I = 0; I < R; ++I)
      for (unsigned J = 0; J < Cn; ++J)
        S += (S.empty() ? "" : ", ") +
             ("{" + std::to_string(Row0 + I) + "," + std::to_string(J) + "}") +
             " = {" + std::to_string(I) + "," + std::to_string(J) + "}";
    return S;
  };
  auto Vector = [](unsigned N, const std::string &Prefix = "") {
    std::string S;
    for (unsigned I = 0; I < N; ++I)
      S += (S.empty() ? "" : ", ") + Prefix + std::to_string(I) + " = " +
           std::to_string(I);
    return S;
  };
  OS << banner("//")
     << "// ILK's dproto model of the bridge (docs/TASTE.md): TASTE's ASN.1\n"
        "// types (asn_*, the ESROCOS Base-Types and ILK-Types.asn) and the\n"
        "// solvers' types (sol_*). ilk-dconv reads it:\n"
        "//   ilk-dconv --dproto ilk-taste.dproto --asn1 ILK-Types.asn "
     << (ProjectASN1.empty() ? "--asn1 dataview"
                             : "--asn1 <the project's ASN.1>")
     << " --list\n\n"
     << "algebraic ilk_position :: Scalar{x,y,z}\n"
        "algebraic ilk_rotation :: Matrix{3,3}\n"
        "algebraic ilk_quaternion :: Scalar{x,y,z,w}\n"
        "algebraic ilk_spatial :: Vector{6}\n";
  for (unsigned N : JointSizes)
    OS << "algebraic ilk_joints_" << N << " :: Vector{" << N << "}\n";
  for (unsigned N : JacSizes)
    OS << "algebraic ilk_jacobian_" << N << " :: Matrix{6," << N << "}\n";
  OS << "\n// TASTE's side.\n";
  // Fields by name, as the bridge's size checks write them (data.nCount):
  // a project type with other names is an error at these accessors.
  Simple("asn_position", "Position", "cartesian", "ilk_position",
         "ASN1{Base-Types.Wrappers-Vector3d}",
         "data.0 = x, data.1 = y, data.2 = z");
  Simple("asn_velocity", "Velocity", "cartesian", "ilk_position",
         "ASN1{Base-Types.Wrappers-Vector3d}",
         "data.0 = x, data.1 = y, data.2 = z");
  Simple("asn_orientation", "Orientation", "quaternion", "ilk_quaternion",
         "ASN1{Base-Types.Wrappers-Quaterniond}",
         "re = w, im.0 = x, im.1 = y, im.2 = z");
  // A pose's parts, as fields of the project's Base-Pose.
  Simple("asn_pose_position", "Position", "cartesian", "ilk_position",
         "ASN1{Base-Types.Base-Pose}",
         "position.data.0 = x, position.data.1 = y, position.data.2 = z");
  Simple("asn_pose_orientation", "Orientation", "quaternion", "ilk_quaternion",
         "ASN1{Base-Types.Base-Pose}",
         "orientation.re = w, orientation.im.0 = x, orientation.im.1 = y, "
         "orientation.im.2 = z");
  Simple("ilk_quaternion_tmp", "Orientation", "quaternion", "ilk_quaternion",
         "c99{double[4]}", "0 = w, 1 = x, 2 = y, 3 = z");
  std::string Spatial = "angular.0 = 0, angular.1 = 1, angular.2 = 2, "
                        "linear.0 = 3, linear.1 = 4, linear.2 = 5";
  Simple("asn_twist", "Twist", "spatial", "ilk_spatial",
         "ASN1{ILK-Types.ILK-Twist}", Spatial);
  Simple("asn_acceleration", "Acceleration", "spatial", "ilk_spatial",
         "ASN1{ILK-Types.ILK-Acceleration}", Spatial);
  for (unsigned N : JointSizes)
    Simple("asn_joints_" + std::to_string(N), "Joints", "joint",
           "ilk_joints_" + std::to_string(N), "ASN1{ILK-Types.ILK-JointVector}",
           Vector(N));
  for (unsigned N : JacSizes) {
    std::string Dr;
    for (unsigned I = 0; I < 6; ++I)
      for (unsigned J = 0; J < N; ++J)
        Dr += (Dr.empty() ? "" : ", ") + std::to_string(I) + "." +
              std::to_string(J) + " = {" + std::to_string(I) + "," +
              std::to_string(J) + "}";
    Simple("asn_jacobian_" + std::to_string(N), "Jacobian", "geometric",
           "ilk_jacobian_" + std::to_string(N), "ASN1{ILK-Types.ILK-Jacobian}",
           Dr);
  }
  OS << "\n// The solvers' side (" << (Cxx ? "Eigen" : "C99")
     << " back end).\n";
  Simple("sol_pose_position", "Position", "cartesian", "ilk_position",
         solDDR("pose"), "{0,3} = x, {1,3} = y, {2,3} = z");
  Simple("sol_pose_orientation", "Orientation", "rot_matrix", "ilk_rotation",
         solDDR("pose"), Matrix(3, 3));
  Simple("sol_position", "Position", "cartesian", "ilk_position",
         solDDR("vec3"), "0 = x, 1 = y, 2 = z");
  Simple("sol_velocity", "Velocity", "cartesian", "ilk_position",
         solDDR("vec3"), "0 = x, 1 = y, 2 = z");
  Simple("sol_rotation", "Orientation", "rot_matrix", "ilk_rotation",
         solDDR("rot"), Matrix(3, 3));
  Simple("sol_twist", "Twist", "spatial", "ilk_spatial", solDDR("twist"),
         Vector(6));
  Simple("sol_acceleration", "Acceleration", "spatial", "ilk_spatial",
         solDDR("twist"), Vector(6));
  for (unsigned N : JointSizes)
    Simple("sol_joints_" + std::to_string(N), "Joints", "joint",
           "ilk_joints_" + std::to_string(N), solDDR("joints", N), Vector(N));
  for (unsigned N : JacSizes)
    Simple("sol_jacobian_" + std::to_string(N), "Jacobian", "geometric",
           "ilk_jacobian_" + std::to_string(N), solDDR("jacobian", N),
           Matrix(6, N));
  OS << "\n// Rotation matrices and quaternions (Hamilton, w = re) through "
        "ILK's runtime.\n"
        "conversion sol_pose_orientation -> ilk_quaternion_tmp = rot2quat\n"
        "conversion ilk_quaternion_tmp -> sol_pose_orientation = quat2rot\n"
        "conversion sol_rotation -> ilk_quaternion_tmp = rot2quat\n"
        "conversion ilk_quaternion_tmp -> sol_rotation = quat2rot\n";
  return OS.str();
}

std::string TasteWriter::ilkTypesASN1() const {
  std::ostringstream OS;
  OS << banner("--")
     << "-- The ASN.1 types ILK's TASTE bridges add to the ESROCOS "
        "Base-Types\n"
        "-- (docs/TASTE.md). Add this file to the project's data view.\n"
        "ILK-Types DEFINITIONS ::=\nBEGIN\n\n"
        "IMPORTS T-Double FROM TASTE-ExtendedTypes\n"
        "        T-Int32, T-UInt32 FROM TASTE-BasicTypes;\n\n"
        "-- The most joint coordinates (and Jacobian columns) a value holds: "
        "the\n-- robot's "
     << Dofs
     << ". Raise it to share the module between robots.\n"
        "ilk-max-joints T-UInt32 ::= "
     << MaxJoints
     << "\n\n"
        "-- Joint positions, velocities or accelerations in the solvers'\n"
        "-- coordinate order; nCount must be the solver's count.\n"
        "ILK-JointVector ::= SEQUENCE (SIZE(1 .. ilk-max-joints)) OF "
        "T-Double\n\n"
        "-- A geometric Jacobian: six rows [wx wy wz vx vy vz], one column "
        "per\n-- coordinate.\n"
        "ILK-JacobianRow ::= SEQUENCE (SIZE(1 .. ilk-max-joints)) OF "
        "T-Double\n"
        "ILK-Jacobian ::= SEQUENCE (SIZE(6)) OF ILK-JacobianRow\n\n"
        "ILK-Vector3 ::= SEQUENCE (SIZE(3)) OF T-Double\n\n"
        "-- A spatial velocity or acceleration: angular, then linear part.\n"
        "ILK-Twist ::= SEQUENCE {\n    angular ILK-Vector3,\n"
        "    linear ILK-Vector3\n}\n"
        "ILK-Acceleration ::= SEQUENCE {\n    angular ILK-Vector3,\n"
        "    linear ILK-Vector3\n}\n\n"
        "-- What a position IK solve did: status 0 converged, 1 iteration "
        "budget,\n-- 2 time budget, 3 singular, 4 invalid input.\n"
        "ILK-IK-Debug ::= SEQUENCE {\n"
        "    status T-Int32,\n    iterations T-Int32,\n"
        "    restarts T-Int32,\n    position-error T-Double,\n"
        "    orientation-error T-Double\n}\n\nEND\n";
  return OS.str();
}

bool TasteWriter::hasCount(const std::string &Qualified,
                           const std::vector<std::string> &Fields) {
  // Reported at the ASN1 DDR of the model that names the type.
  // (Base-Pose, which no DDR names, at the first ASN1 DDR.)
  Location Use, First;
  for (const dconv::DProto &D : Model.getDProtos())
    if (const dconv::DDR *R = Model.getDDROf(D); R && R->MMID == "ASN1") {
      if (!First.File)
        First = R->IdLoc;
      if (R->Id == Qualified) {
        Use = R->IdLoc;
        break;
      }
    }
  if (!Use.File)
    Use = First;
  const asn1::Module *Mod = nullptr;
  const asn1::TypeAssignment *TA =
      Schema.findQualified(Qualified, Use, Diags, &Mod);
  if (!TA)
    return true; // reported; the conversions fail too
  std::shared_ptr<const asn1::Type> T =
      Schema.resolveAssignment(*Mod, *TA, Diags);
  for (const std::string &F : Fields) {
    if (!T)
      return true;
    auto It = std::find_if(T->Fields.begin(), T->Fields.end(),
                           [&](const asn1::Field &X) { return X.Name == F; });
    if (It == T->Fields.end())
      return true; // the conversions report it
    T = It->Ty;
  }
  if (!T || T->K != asn1::Type::SequenceOf)
    return true;
  auto Num = [](const std::optional<asn1::Bound> &B) {
    return B && B->Number ? *B->Number : 0.0;
  };
  return Num(T->SizeMin) != Num(T->SizeMax);
}

LogicalResult TasteWriter::loadConversions() {
  DProtoText = dprotoModel();
  ILKTypesText = ilkTypesASN1();
  const bool Own = ProjectASN1.empty();
  std::vector<std::pair<std::string, std::string>> Texts;
  if (Own) {
    Texts.push_back(
        {"dataview/TASTE-Types.asn",
         renderTemplate("taste/TASTE-Types.asn", {{"BANNER", banner("--")}})});
    Texts.push_back(
        {"dataview/Base-Types.asn",
         renderTemplate("taste/Base-Types.asn", {{"BANNER", banner("--")}})});
  }
  Texts.push_back({"ILK-Types.asn", ILKTypesText});
  uint32_t ILKTypesId = 0;
  for (const auto &[Name, Text] : Texts) {
    uint32_t Id = SM.addBuffer("<ilk " + path(Name) + ">", Text);
    if (Name == "ILK-Types.asn")
      ILKTypesId = Id;
    if (failed(Schema.parseFile(SM, Diags, Id)))
      ilk_unreachable("ILK's own ASN.1 modules parse");
    Files[path(Name)] = Text;
  }
  // The project's data view: TASTE's types and the Base-Types as the
  // project has them.
  bool Ok = true;
  for (const std::string &F : ProjectASN1) {
    std::string Err;
    auto File = SM.addFile(F, Err);
    if (!File) {
      Diags.error(Location()) << Err;
      return failure();
    }
    // A project that holds an earlier ILK-Types.asn (docs: add it to the
    // data view) gets this block's own instead.
    static const std::regex OwnModule("(^|\\n)\\s*ILK-Types\\s+DEFINITIONS");
    if (std::regex_search(*SM.getText(*File), OwnModule)) {
      Diags.note(Location{*File, 1, 1})
          << "not read: module ILK-Types is the block's own (taste/"
             "ILK-Types.asn)";
      continue;
    }
    Ok &= succeeded(Schema.parseFile(SM, Diags, *File));
  }
  if (!Ok)
    return failure();
  uint32_t Id = SM.addBuffer("<ilk taste/ilk-taste.dproto>", DProtoText);
  if (failed(Model.parseFile(SM, Diags, Id)) || failed(Model.check(Diags)) ||
      (Own && failed(Schema.check(Diags))))
    ilk_unreachable("ILK's own dproto model checks");
  unsigned Errors = Diags.getNumErrors();
  // Each type once: the first error stops (a type resolved twice would be
  // reported twice).
  for (auto [Flag, Type, Fields] :
       std::vector<std::tuple<bool *, const char *, std::vector<std::string>>>{
           {&Counts.Vec, "Base-Types.Wrappers-Vector3d", {"data"}},
           {&Counts.Quat, "Base-Types.Wrappers-Quaterniond", {"im"}},
           {&Counts.PosePos, "Base-Types.Base-Pose", {"position", "data"}},
           {&Counts.PoseOri, "Base-Types.Base-Pose", {"orientation", "im"}}}) {
    *Flag = hasCount(Type, Fields);
    if (Diags.getNumErrors() != Errors)
      return failure();
  }
  // ILK-Types imports these from the project: the statuses, iteration
  // counts and sizes the bridge writes into them are C integers.
  for (const char *Name :
       {"TASTE-BasicTypes.T-Int32", "TASTE-BasicTypes.T-UInt32"}) {
    std::string Short = std::string(Name).substr(17);
    size_t At = ILKTypesText.find(Short);
    Location Use = SM.getLocation(ILKTypesId, At == std::string::npos ? 0 : At);
    const asn1::Module *Mod = nullptr;
    const asn1::TypeAssignment *TA =
        Schema.findQualified(Name, Use, Diags, &Mod);
    std::shared_ptr<const asn1::Type> T =
        TA ? Schema.resolveAssignment(*Mod, *TA, Diags) : nullptr;
    if (!T)
      return failure();
    if (T->K != asn1::Type::Integer) {
      auto D = Diags.error(TA->Loc);
      D << "ASN.1 type '" << Short
        << "' is not an INTEGER: the TASTE bridge writes statuses, counts "
           "and sizes into it (ILK-Types.asn imports it)";
      D.attachNote(Use) << "imported here";
      return failure();
    }
  }
  Files[path("ilk-taste.dproto")] = DProtoText;
  Gen = std::make_unique<dconv::Generator>(
      Model, &Schema, Diags, Cxx ? dconv::Lang::Cxx : dconv::Lang::C99);
  std::string DataView;
  std::vector<std::string> Roots = {"Base-Types.Base-Pose",
                                    "Base-Types.Wrappers-Vector3d",
                                    "Base-Types.Wrappers-Quaterniond",
                                    "ILK-Types.ILK-JointVector",
                                    "ILK-Types.ILK-Jacobian",
                                    "ILK-Types.ILK-Twist",
                                    "ILK-Types.ILK-Acceleration",
                                    "ILK-Types.ILK-IK-Debug",
                                    "TASTE-BasicTypes.T-Int32"};
  if (failed(asn1::writeDataView(Schema, Roots, Diags, DataView))) {
    ILK_ASSERT(!Own, "ILK's own ASN.1 types have a data view");
    return failure();
  }
  Files[path("dataview/dataview-uniq.h")] = DataView;
  return success();
}

LogicalResult TasteWriter::convert(const std::string &From,
                                   const std::string &To,
                                   const std::string &Src,
                                   const std::string &Dst, std::string &Out) {
  dconv::ConvOptions CO;
  CO.L = Cxx ? dconv::Lang::Cxx : dconv::Lang::C99;
  CO.Statements = true;
  CO.SrcExpr = Src;
  CO.DstExpr = Dst;
  std::string Code;
  // With ILK's stand-ins every conversion has a path; a project's types
  // may lack a field (reported at the dproto model's accessor).
  if (failed(Gen->generate(From, To, CO, Code))) {
    ILK_ASSERT(!ProjectASN1.empty(), "every bridge conversion has a path");
    return failure();
  }
  std::istringstream In(Code);
  for (std::string Line; std::getline(In, Line);)
    Out += (Line.empty() ? "" : "    ") + Line + "\n";
  return success();
}

std::vector<std::string> TasteWriter::params(const BSolver &S,
                                             bool Declared) const {
  std::vector<std::string> Ps;
  for (const Param &In : S.Ins)
    Ps.push_back((Declared ? "const " + asnType(In) + " *" : "") + "IN_" +
                 In.Name);
  for (const Param &Out : S.Outs)
    Ps.push_back((Declared ? asnType(Out) + " *" : "") + "OUT_" + Out.Name);
  if (S.IKPos)
    Ps.push_back(Declared ? "asn1SccILK_IK_Debug *OUT_dbg" : "OUT_dbg");
  return Ps;
}

std::string TasteWriter::prototype(const BSolver &S) const {
  std::vector<std::string> Ps = params(S, true);
  return "int solver_" + cppIdentifier(S.Fn) + "(" +
         (Ps.empty() ? "void" : join(Ps, ", ")) + ")";
}

std::string TasteWriter::piPrototype(const BSolver &S) const {
  std::vector<std::string> Ps = params(S, true);
  Ps.push_back("asn1SccT_Int32 *OUT_status");
  return "void " + Block + "_PI_" + cppIdentifier(S.Fn) + "(" + join(Ps, ", ") +
         ")";
}

std::string TasteWriter::call(const BSolver &S, const std::string &Prefix,
                              const std::string &Status) const {
  std::vector<std::string> A;
  if (Cxx) {
    A.push_back(mcName());
    if (S.IKPos)
      A.push_back(cfgName(S));
    for (const Param &P : S.Ins)
      A.push_back(Prefix + P.Name);
    for (const Param &P : S.Outs)
      A.push_back(Prefix + P.Name);
    if (S.IKPos)
      A.push_back(Prefix + "dbg");
    if (S.IKVel)
      A.push_back("nullptr");
  } else {
    if (S.IKPos)
      A.push_back("&" + cfgName(S));
    for (const Param &P : S.Ins)
      A.push_back((P.K == TypeKind::F64 ? "" : "&") + Prefix + P.Name);
    for (const Param &P : S.Outs)
      A.push_back("&" + Prefix + P.Name);
    if (S.IKPos)
      A.push_back("&" + Prefix + "dbg");
    if (S.IKVel)
      A.push_back("NULL");
  }
  std::string Call = S.Call + "(" + join(A, ", ") + ")";
  if (!Cxx && S.IKPos)
    return (Status.empty() ? "(void)" : Status + " = ") + Call;
  return Call;
}

std::string TasteWriter::staticsDecl() const {
  std::string D;
  if (Cxx)
    D += "static " + Robot + "::mc_config " + mcName() + ";\n";
  for (const BSolver *S : Chosen)
    if (S->IKPos)
      D += std::string("static ") + Pkg.IKPosCfg + " " + cfgName(*S) + ";\n";
  return D;
}

std::string TasteWriter::initStatements() const {
  std::string D;
  if (!Cxx)
    for (const BSolver *S : Chosen)
      if (S->IKPos)
        D += "  ilk_ik_pos_cfg_init(&" + cfgName(*S) + ");\n";
  if (C.ModelConstants.Given && !C.ModelConstants.Value.empty()) {
    D += "  {\n    /* config.yml's model_constants */\n";
    std::istringstream In(C.ModelConstants.Value);
    for (std::string Line; std::getline(In, Line);)
      D += (Line.empty() ? "" : "    ") + Line + "\n";
    D += "  }\n";
  }
  return D;
}

std::string TasteWriter::bridgeHeader() const {
  std::ostringstream OS;
  std::string G = Upper + "_BRIDGE_H";
  OS << banner("/*", " */")
     << "/* The bridge between TASTE's ASN.1 types and the solvers of "
     << cBlockCommentText(Header)
     << " (docs/TASTE.md).\n"
        " * Every solver_<fn> returns "
     << Upper
     << "_BRIDGE_OK, an IK status (1 to 4, the\n"
        " * ILK status of a position IK that did not converge), "
     << Upper
     << "_BRIDGE_NOT_INITIALIZED\n"
        " * before load_model_constants(), or -k when its k-th input is "
        "invalid (a\n"
        " * run-time size, nCount, other than the solver's, or a quaternion "
        "that is\n"
        " * not a unit one); then no output is written. */\n"
     << "#ifndef " << G << "\n#define " << G << "\n\n"
     << "#include \"dataview-uniq.h\"\n\n"
     << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
     << "#define " << Upper << "_BRIDGE_OK 0\n"
     << "#define " << Upper << "_BRIDGE_IK_ITERATION_BUDGET 1\n"
     << "#define " << Upper << "_BRIDGE_IK_TIME_BUDGET 2\n"
     << "#define " << Upper << "_BRIDGE_IK_SINGULAR 3\n"
     << "#define " << Upper << "_BRIDGE_IK_INVALID_INPUT 4\n"
     << "#define " << Upper << "_BRIDGE_NOT_INITIALIZED 5\n\n"
     << "/* Sets up the model constants and IK settings, then runs "
        "config.yml's\n * model_constants. */\n"
     << "void load_model_constants(void);\n";
  for (const BSolver *S : Chosen) {
    OS << "\n/* " << cBlockCommentText(S->Fn) << ": ";
    std::vector<std::string> D;
    for (const Param &P : S->Outs)
      D.push_back(P.Name);
    OS << (S->IKPos || S->IKVel ? "inverse kinematics" : "forward kinematics")
       << (D.empty() ? "" : ", computes " + join(D, ", "))
       << (S->IKPos ? "; OUT_dbg may be NULL" : "") << ". */\n"
       << prototype(*S) << ";\n";
  }
  OS << "\n#ifdef __cplusplus\n}\n#endif\n\n#endif /* " << G << " */\n";
  return OS.str();
}

LogicalResult TasteWriter::bridgeSource(std::string &Out) {
  std::ostringstream OS;
  const char *Null = Cxx ? "nullptr" : "NULL";
  OS << banner(Cxx ? "//" : "/*", Cxx ? "" : " */");
  OS << (Cxx ? "// " : "/* ")
     << "Converts every input and output through statements generated from "
        "ilk-taste.dproto"
     << (Cxx ? "\n// " : "\n * ")
     << "by ILK's dconv (docs/DConv.md) and checks run-time sizes first."
     << (Cxx ? "\n" : " */\n") << "#include \"" << Block << "-bridge.h\"\n"
     << "#include \"" << Header << "\"\n"
     << "#include \"ilk/ilk_dconv.h\"\n";
  if (!Cxx)
    OS << "\n#include <stddef.h>\n";
  OS << "\n";
  OS << staticsDecl() << "static int " << Block
     << "_initialized = 0;\n\nvoid load_model_constants(void) {\n"
     << initStatements() << "  " << Block << "_initialized = 1;\n}\n";
  for (const BSolver *S : Chosen) {
    OS << "\n"
       << prototype(*S) << " {\n  int rc = " << Upper << "_BRIDGE_OK;\n  if ("
       << Block << "_initialized == 0) {\n    rc = " << Upper
       << "_BRIDGE_NOT_INITIALIZED;\n  }\n";
    for (size_t K = 0; K < S->Ins.size(); ++K) {
      const Param &P = S->Ins[K];
      std::string In = "IN_" + P.Name + "->", Quat;
      std::vector<std::string> Conds;
      // Only variable-size arrays have an nCount (docs/DConv.md).
      switch (P.K) {
      case TypeKind::JState:
        Conds.push_back("(" + In + "nCount != " + std::to_string(P.N) + ")");
        break;
      case TypeKind::Vec3:
        if (Counts.Vec)
          Conds.push_back("(" + In + "data.nCount != 3)");
        break;
      case TypeKind::Rot3:
        Quat = "IN_" + P.Name + "->";
        if (Counts.Quat)
          Conds.push_back("(" + In + "im.nCount != 3)");
        break;
      case TypeKind::Pose:
        Quat = "IN_" + P.Name + "->orientation.";
        if (Counts.PosePos)
          Conds.push_back("(" + In + "position.data.nCount != 3)");
        if (Counts.PoseOri)
          Conds.push_back("(" + In + "orientation.im.nCount != 3)");
        break;
      default:
        break;
      }
      if (Conds.empty() && Quat.empty())
        continue;
      std::string Cond = join(Conds, " || ");
      // A quaternion must also be a unit one (a zero one, TASTE's default
      // value, would pass as the identity).
      if (Quat.empty()) {
        OS << "  if ((rc == " << Upper << "_BRIDGE_OK) && " << Cond
           << ") {\n    rc = -" << (K + 1) << ";\n  }\n";
      } else {
        // Written out, not a helper: the project's quaternion type is
        // whatever its Base-Pose has. NaN fails the range test too.
        std::string N2;
        for (const char *F : {"re", "im.arr[0]", "im.arr[1]", "im.arr[2]"})
          N2 += std::string(N2.empty() ? "" : " + ") + "(" + Quat + F + " * " +
                Quat + F + ")";
        OS << "  if (rc == " << Upper
           << "_BRIDGE_OK) {\n    const double n2 = " << N2 << ";\n    if ("
           << Cond << (Cond.empty() ? "" : " || ")
           << "!((n2 >= (1.0 - 1e-6)) && (n2 <= (1.0 + 1e-6)))) {\n      rc = -"
           << (K + 1) << ";\n    }\n  }\n";
      }
    }
    OS << "  if (rc == " << Upper << "_BRIDGE_OK) {\n";
    for (const std::vector<Param> *Ps : {&S->Ins, &S->Outs})
      for (const Param &P : *Ps)
        OS << "    " << P.LocalType << " l_" << P.Name << ";\n";
    if (S->IKPos)
      OS << "    " << Pkg.IKPosDbg << " l_dbg;\n";
    if (!Cxx && S->IKPos)
      OS << "    ilk_ik_status st;\n";
    for (const Param &P : S->Ins) {
      if (P.K == TypeKind::F64) {
        OS << "    l_" << P.Name << " = *IN_" << P.Name << ";\n";
        continue;
      }
      for (const Part &Pt : parts(P)) {
        OS << "    /* IN_" << P.Name << Pt.Member << " */\n";
        std::string Code;
        if (failed(convert(Pt.Asn, Pt.Sol, asnExpr("IN_" + P.Name), solExpr(P),
                           Code)))
          return failure();
        OS << Code;
      }
      // The bottom row of a pose is no role of the model.
      if (P.K == TypeKind::Pose)
        for (int J = 0; J < 4; ++J)
          OS << "    l_" << P.Name
             << (Cxx ? "(3, " + std::to_string(J) + ")"
                     : ".data[" + std::to_string(12 + J) + "]")
             << " = " << (J == 3 ? "1.0" : "0.0") << ";\n";
    }
    OS << "    " << call(*S, "l_", !Cxx && S->IKPos ? "st" : "") << ";\n";
    if (S->IKPos)
      OS << (Cxx ? "    rc = static_cast<int>(l_dbg.status);\n"
                 : "    rc = (int)st;\n");
    for (const Param &P : S->Outs)
      for (const Part &Pt : parts(P)) {
        OS << "    /* OUT_" << P.Name << Pt.Member << " */\n";
        std::string Code;
        if (failed(convert(Pt.Sol, Pt.Asn, solExpr(P), asnExpr("OUT_" + P.Name),
                           Code)))
          return failure();
        OS << Code;
      }
    for (const Param &P : S->Outs)
      if (P.K == TypeKind::F64)
        OS << "    *OUT_" << P.Name << " = l_" << P.Name << ";\n";
    if (S->IKPos)
      OS << "    if (OUT_dbg != " << Null << ") {\n"
         << "      OUT_dbg->status = (asn1SccSint)rc;\n"
         << "      OUT_dbg->iterations = (asn1SccSint)l_dbg.iter_count;\n"
         << "      OUT_dbg->restarts = (asn1SccSint)l_dbg.restarts;\n"
         << "      OUT_dbg->position_error = l_dbg.pos_error;\n"
         << "      OUT_dbg->orientation_error = l_dbg.or_error;\n"
         << "    }\n";
    OS << "  }\n  return rc;\n}\n";
  }
  Out = OS.str();
  return success();
}

std::string TasteWriter::skeletonHeader() const {
  std::ostringstream OS;
  std::string G = Upper + "_H";
  OS << banner("/*", " */") << "/* The user code of TASTE function block "
     << Block
     << ", as TASTE's C skeletons name it:\n"
        " * one provided interface "
     << Block
     << "_PI_<fn> per solver, with the solver's\n"
        " * parameters and a last out parameter status (the bridge's return "
        "code). */\n"
     << "#ifndef " << G << "\n#define " << G << "\n\n"
     << "#include \"dataview-uniq.h\"\n\n"
     << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
     << "void " << Block << "_startup(void);\n";
  for (const BSolver *S : Chosen)
    OS << piPrototype(*S) << ";\n";
  OS << "\n#ifdef __cplusplus\n}\n#endif\n\n#endif /* " << G << " */\n";
  return OS.str();
}

std::string TasteWriter::skeletonSource() const {
  std::ostringstream OS;
  OS << banner("/*", " */") << "#include \"" << Block << ".h\"\n#include \""
     << Block << "-bridge.h\"\n\n"
     << "void " << Block << "_startup(void) {\n  load_model_constants();\n}\n";
  for (const BSolver *S : Chosen)
    OS << "\n"
       << piPrototype(*S) << " {\n"
       << "  *OUT_status = (asn1SccT_Int32)solver_" << cppIdentifier(S->Fn)
       << "(" << join(params(*S, false), ", ") << ");\n}\n";
  return OS.str();
}

std::string TasteWriter::cmake() const {
  std::string Lib = BridgeLib.substr(3, BridgeLib.size() - 5);
  return renderTemplate(
      Cxx ? "taste/eigen-CMakeLists.txt" : "taste/c99-CMakeLists.txt",
      {{"BANNER", banner("#")},
       {"BLOCK", Block},
       {"LIB", Lib},
       {"BRIDGE_SOURCE", Block + (Cxx ? "-bridge.cc" : "-bridge.c")},
       {"SOLVER_SOURCES", join(SolverSources, " ")},
       {"UPPER", Upper}});
}

std::string TasteWriter::makefile() const {
  return renderTemplate(
      Cxx ? "taste/eigen-Makefile" : "taste/c99-Makefile",
      {{"BANNER", banner("#")},
       {"BLOCK", Block},
       {"BRIDGE_LIB", BridgeLib},
       {"BRIDGE_SOURCE", Block + (Cxx ? "-bridge.cc" : "-bridge.c")},
       {"SOLVER_SOURCES", join(SolverSources, " ")}});
}

std::string TasteWriter::userInitPre() const {
  return renderTemplate("taste/user_init_pre.sh", {{"BANNER", banner("#")},
                                                   {"BLOCK", Block},
                                                   {"BRIDGE_LIB", BridgeLib},
                                                   {"UPPER", Upper}});
}

std::string TasteWriter::linkings() const {
  return banner("#") + "# The libraries function block " + Block +
         " links, relative to the TASTE\n# project holding the package as " +
         Block + "/ (user_init_pre.sh builds them).\n- " +
         yamlScalar(Block + "/" + TasteDirName + "/build/" + BridgeLib) + "\n" +
         (Cxx ? "" : "- m\n");
}

std::string TasteWriter::elem(const Param &P, const std::string &V,
                              const std::string &I,
                              const std::string &J) const {
  if (Cxx)
    return V + "(" + I + ", " + J + ")";
  switch (P.K) {
  case TypeKind::Pose:
    return V + ".data[4 * " + I + " + " + J + "]";
  case TypeKind::Rot3:
    return V + ".data[3 * " + I + " + " + J + "]";
  case TypeKind::Jac:
    return V + ".data[" + std::to_string(P.N) + " * " + I + " + " + J + "]";
  default:
    return V + ".data[" + I + "]";
  }
}

std::string TasteWriter::testInputs(const BSolver &S) const {
  std::ostringstream OS;
  // Random inputs: the same numbers for the bridge (ASN.1) and the direct
  // call; rotations from random unit quaternions through Eigen.
  for (const Param &P : S.Ins) {
    const std::string D = "d_" + P.Name, A = "a_" + P.Name;
    OS << "      " << P.LocalType << " " << D << ";\n      " << asnType(P)
       << " " << A << ";\n      std::memset(&" << A << ", 0, sizeof " << A
       << ");\n";
    switch (P.K) {
    case TypeKind::Force: // solvers take and return neither
    case TypeKind::Inertia:
      ilk_unreachable("a solver parameter that is a force or an inertia");
    case TypeKind::F64:
      OS << "      " << D << " = uniform(-1, 1);\n      " << A << " = " << D
         << ";\n";
      break;
    case TypeKind::JState:
      OS << "      " << A << ".nCount = " << P.N << ";\n"
         << "      for (int i = 0; i < " << P.N << "; ++i)\n        " << A
         << ".arr[i] = " << elem(P, D, "i", "0")
         << " = uniform(-3.14159, 3.14159);\n";
      break;
    case TypeKind::Vec3:
      OS << (Counts.Vec ? "      " + A + ".data.nCount = 3;\n" : "")
         << "      for (int i = 0; i < 3; ++i)\n        " << A
         << ".data.arr[i] = " << elem(P, D, "i", "0")
         << " = uniform(-0.6, 0.6);\n";
      break;
    case TypeKind::Twist:
    case TypeKind::Accel:
      OS << "      for (int i = 0; i < 6; ++i) {\n        "
         << elem(P, D, "i", "0") << " = uniform(-1, 1);\n        (i < 3 ? " << A
         << ".angular.arr[i] : " << A
         << ".linear.arr[i - 3]) = " << elem(P, D, "i", "0") << ";\n      }\n";
      break;
    case TypeKind::Rot3:
    case TypeKind::Pose: {
      std::string Q = P.K == TypeKind::Pose ? A + ".orientation" : A;
      OS << "      {\n        const Eigen::Quaterniond q = "
            "randomQuaternion();\n"
         << "        const Eigen::Matrix3d r = q.toRotationMatrix();\n"
         << "        " << Q << ".re = q.w();\n"
         << ((P.K == TypeKind::Pose ? Counts.PoseOri : Counts.Quat)
                 ? "        " + Q + ".im.nCount = 3;\n"
                 : "")
         << "        " << Q << ".im.arr[0] = q.x();\n        " << Q
         << ".im.arr[1] = q.y();\n        " << Q << ".im.arr[2] = q.z();\n"
         << "        for (int i = 0; i < 3; ++i)\n"
         << "          for (int j = 0; j < 3; ++j)\n            "
         << elem(P, D, "i", "j") << " = r(i, j);\n";
      if (P.K == TypeKind::Pose)
        OS << (Counts.PosePos ? "        " + A + ".position.data.nCount = 3;\n"
                              : "")
           << "        for (int i = 0; i < 3; ++i) {\n          " << A
           << ".position.data.arr[i] = " << elem(P, D, "i", "3")
           << " = uniform(-0.6, 0.6);\n          " << elem(P, D, "3", "i")
           << " = 0.0;\n        }\n        " << elem(P, D, "3", "3")
           << " = 1.0;\n";
      OS << "      }\n";
      break;
    }
    case TypeKind::Jac:
      ilk_unreachable("no solver takes a Jacobian");
    }
  }
  return OS.str();
}

std::string TasteWriter::testCompare(const BSolver &S) const {
  std::ostringstream OS;
  for (const Param &P : S.Outs) {
    const std::string D = "d_" + P.Name, A = "a_" + P.Name;
    const std::string What = cppStringLiteral(S.Fn + " " + P.Name);
    switch (P.K) {
    case TypeKind::Force: // solvers take and return neither
    case TypeKind::Inertia:
      ilk_unreachable("a solver parameter that is a force or an inertia");
    case TypeKind::F64:
      OS << "      check(" << What << ", " << A << ", " << D << ", Tol);\n";
      break;
    case TypeKind::JState:
      OS << "      checkCount(" << What << ", " << A << ".nCount, " << P.N
         << ");\n      for (int i = 0; i < " << P.N << "; ++i)\n        check("
         << What << ", " << A << ".arr[i], " << elem(P, D, "i", "0")
         << ", Tol);\n";
      break;
    case TypeKind::Vec3:
      if (Counts.Vec)
        OS << "      checkCount(" << What << ", " << A << ".data.nCount, 3);\n";
      OS << "      for (int i = 0; i < 3; ++i)\n        "
            "check("
         << What << ", " << A << ".data.arr[i], " << elem(P, D, "i", "0")
         << ", Tol);\n";
      break;
    case TypeKind::Twist:
    case TypeKind::Accel:
      OS << "      for (int i = 0; i < 6; ++i)\n        check(" << What
         << ", i < 3 ? " << A << ".angular.arr[i] : " << A
         << ".linear.arr[i - 3], " << elem(P, D, "i", "0") << ", Tol);\n";
      break;
    case TypeKind::Jac:
      OS << "      for (int i = 0; i < 6; ++i) {\n        checkCount(" << What
         << ", " << A << ".arr[i].nCount, " << P.N
         << ");\n        for (int j = 0; j < " << P.N
         << "; ++j)\n          check(" << What << ", " << A
         << ".arr[i].arr[j], " << elem(P, D, "i", "j") << ", Tol);\n      }\n";
      break;
    case TypeKind::Rot3:
    case TypeKind::Pose: {
      std::string Q = P.K == TypeKind::Pose ? A + ".orientation" : A;
      OS << "      {\n";
      if (P.K == TypeKind::Pose ? Counts.PoseOri : Counts.Quat)
        OS << "        checkCount(" << What << ", " << Q << ".im.nCount, 3);\n";
      OS << "        const Eigen::Quaterniond q(" << Q << ".re, " << Q
         << ".im.arr[0], " << Q << ".im.arr[1], " << Q << ".im.arr[2]);\n"
         << "        check(" << What << ", q.norm(), 1.0, Tol);\n"
         << "        checkTrue(" << What << ", q.w() >= 0);\n"
         << "        const Eigen::Matrix3d r = q.toRotationMatrix();\n"
         << "        for (int i = 0; i < 3; ++i)\n"
         << "          for (int j = 0; j < 3; ++j)\n"
         << "            check(" << What << ", r(i, j), "
         << elem(P, D, "i", "j") << ", Tol);\n";
      if (P.K == TypeKind::Pose && Counts.PosePos)
        OS << "        checkCount(" << What << ", " << A
           << ".position.data.nCount, 3);\n";
      if (P.K == TypeKind::Pose)
        OS << "        for (int i = 0; i < 3; ++i)\n          check(" << What
           << ", " << A << ".position.data.arr[i], " << elem(P, D, "i", "3")
           << ", Tol);\n";
      OS << "      }\n";
      break;
    }
    }
  }
  return OS.str();
}

std::string TasteWriter::test() const {
  std::ostringstream Calls;
  for (const BSolver *SP : Chosen) {
    const BSolver &S = *SP;
    const std::string Fn = cppIdentifier(S.Fn);
    Calls << "  // " << commentText(S.Fn) << "\n  {\n    int converged = 0;\n"
          << "    for (int n = 0; n < Samples; ++n) {\n"
          << testInputs(S);
    std::vector<std::string> BArgs;
    for (const Param &P : S.Ins)
      BArgs.push_back("&a_" + P.Name);
    for (const Param &P : S.Outs) {
      Calls << "      " << P.LocalType << " d_" << P.Name << ";\n      "
            << asnType(P) << " a_" << P.Name << ";\n      std::memset(&a_"
            << P.Name << ", 0x5a, sizeof a_" << P.Name << ");\n";
      BArgs.push_back("&a_" + P.Name);
    }
    if (S.IKPos) {
      Calls << "      " << Pkg.IKPosDbg
            << " d_dbg;\n      asn1SccILK_IK_Debug a_dbg;\n";
      BArgs.push_back("&a_dbg");
    }
    // The wrong run-time size of each sized input: -k, outputs untouched.
    for (size_t K = 0; K < S.Ins.size(); ++K) {
      const Param &P = S.Ins[K];
      std::string Count =
          P.K == TypeKind::JState                   ? ".nCount"
          : P.K == TypeKind::Vec3 && Counts.Vec     ? ".data.nCount"
          : P.K == TypeKind::Rot3 && Counts.Quat    ? ".im.nCount"
          : P.K == TypeKind::Pose && Counts.PosePos ? ".position.data.nCount"
          : P.K == TypeKind::Pose && Counts.PoseOri ? ".orientation.im.nCount"
                                                    : "";
      // A quaternion of zeros (TASTE's default value) is refused too.
      if (P.K == TypeKind::Rot3 || P.K == TypeKind::Pose) {
        std::string Q =
            "a_" + P.Name + (P.K == TypeKind::Pose ? ".orientation" : "");
        Calls << "      if (n == 1) {\n        const auto keep = " << Q
              << ";\n        " << Q
              << ".re = 0.0;\n        for (int i = 0; i < 3; ++i)\n          "
              << Q << ".im.arr[i] = 0.0;\n        checkCount(\"" << Fn
              << " unit quaternion check\", solver_" << Fn << "("
              << join(BArgs, ", ") << "), -" << (K + 1) << ");\n        " << Q
              << ".re = std::nan(\"\");\n        checkCount(\"" << Fn
              << " NaN quaternion check\", solver_" << Fn << "("
              << join(BArgs, ", ") << "), -" << (K + 1) << ");\n        " << Q
              << " = keep;\n      }\n";
      }
      if (Count.empty())
        continue;
      Calls << "      if (n == 0) {\n        a_" << P.Name << Count
            << " -= 1;\n";
      for (const Param &O : S.Outs)
        Calls << "        " << asnType(O) << " before_" << O.Name
              << ";\n        std::memcpy(&before_" << O.Name << ", &a_"
              << O.Name << ", sizeof before_" << O.Name << ");\n";
      Calls << "        checkCount(\"" << Fn << " size check\", solver_" << Fn
            << "(" << join(BArgs, ", ") << "), -" << (K + 1) << ");\n";
      for (const Param &O : S.Outs)
        Calls << "        checkTrue(\"" << Fn << " outputs untouched\", "
              << "std::memcmp(&before_" << O.Name << ", &a_" << O.Name
              << ", sizeof before_" << O.Name << ") == 0);\n";
      Calls << "        a_" << P.Name << Count << " += 1;\n      }\n";
    }
    Calls << "      noHeap(true);\n"
          << "      const int rc = solver_" << Fn << "(" << join(BArgs, ", ")
          << ");\n"
          << "      noHeap(false);\n";
    std::string Direct = call(S, "d_", S.IKPos ? "const ilk_ik_status st" : "");
    Calls << "      " << Direct << ";\n";
    if (S.IKPos) {
      Calls << "      const int want = static_cast<int>("
            << (Cxx ? "d_dbg.status" : "st") << ");\n"
            << "      checkCount(\"" << Fn << " status\", rc, want);\n"
            << "      checkCount(\"" << Fn
            << " iterations\", static_cast<int>(a_dbg.iterations), "
               "d_dbg.iter_count);\n"
            << "      checkCount(\"" << Fn
            << " dbg status\", static_cast<int>(a_dbg.status), want);\n"
            << "      converged += want == 0;\n";
    } else {
      Calls << "      checkCount(\"" << Fn << " status\", rc, 0);\n";
    }
    Calls << testCompare(S) << "    }\n";
    if (S.IKPos)
      Calls << "    std::printf(\"" << Fn
            << ": %d samples, %d converged\\n\", Samples, converged);\n";
    else
      Calls << "    std::printf(\"" << Fn << ": %d samples\\n\", Samples);\n";
    Calls << "    (void)converged;\n  }\n";
  }
  // The direct calls get what the bridge has: the same statics, set the
  // same way.
  std::ostringstream Pre;
  Pre << staticsDecl() << "\nstatic void initDirect() {\n"
      << initStatements() << "}\n";
  return renderTemplate("taste/bridge-test.cc", {{"BANNER", banner("//")},
                                                 {"BLOCK", Block},
                                                 {"ROBOT_HEADER", Header},
                                                 {"PRELUDE", Pre.str()},
                                                 {"CALLS", Calls.str()}});
}

LogicalResult TasteWriter::run() {
  if (failed(describeSolvers()) || failed(checkConfig()))
    return failure();
  if (failed(loadConversions()))
    return failure();
  std::string Bridge;
  if (failed(bridgeSource(Bridge)))
    return failure();
  if (Diags.getNumErrors())
    return failure();
  Files[path(Block + "-bridge.h")] = bridgeHeader();
  Files[path(Block + (Cxx ? "-bridge.cc" : "-bridge.c"))] = Bridge;
  Files[path(Block + ".h")] = skeletonHeader();
  Files[path(Block + ".c")] = skeletonSource();
  Files[path("CMakeLists.txt")] = cmake();
  Files[path("Makefile")] = makefile();
  Files[path("user_init_pre.sh")] = userInitPre();
  Files[path("linkings.yml")] = linkings();
  Files[path("test/" + Block + "-bridge-test.cc")] = test();
  // The conversions' helpers, where the package has no copy of them.
  if (!Pkg.CarriesC99Runtime)
    for (const auto &[Name, Text] : getC99RuntimeFiles(false))
      if (Name == "ilk/ilk_dconv.h")
        Files[path(Name)] = Text;
  return success();
}

LogicalResult ilk::emitTasteBlock(const Module &M, const Target &Tgt,
                                  const TasteConfig &C,
                                  const std::vector<std::string> &ProjectASN1,
                                  SourceMgr &SM, DiagEngine &Diags,
                                  const CodeGenOptions &Opts, FileMap &Files) {
  ILK_ASSERT(Tgt.Taste, "checked by the driver");
  TasteWriter W(M, Tgt, C, SM, Diags, Opts, Files);
  W.setProjectASN1(ProjectASN1);
  return W.run();
}
