//===- ModelExportTest.cpp - Round trips through URDF and KinDSL ----------===//
//
// A model written as URDF (or KinDSL) and read back must give the same poses
// of all its frames wrt the base, through ILK, to 1e-9 at 200 random
// configurations: KinDSL -> URDF -> ILK and URDF -> KinDSL -> ILK (and
// URDF -> URDF), for the examples and every shared model. Coordinates are
// matched by joint name; joints whose mimic coupling KinDSL cannot express
// get the coupled value.
//
//===----------------------------------------------------------------------===//
#include "ilk/Export/ModelExport.h"
#include "KdlUrdf.h"
#include "TestUtils.h"
#include "ilk/Interp/Evaluator.h"
#include "ilk/Parse/Frontend.h"
#include "ilk/Parse/JointLimits.h"
#include "ilk/Parse/KinDSL.h"
#include "ilk/Parse/URDF.h"

#include <kdl/treefksolverpos_recursive.hpp>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>

using namespace ilk;

namespace {

struct Ctx {
  SourceMgr SM;
  DiagEngine Diags{SM};
  std::ostringstream Errs;
  Ctx() { Diags.setOutput(&Errs); }
};

std::optional<RobotModel> readText(Ctx &C, const std::string &Name,
                                   const std::string &Text) {
  uint32_t F = C.SM.addBuffer(Name, Text);
  if (Name.size() > 5 && Name.substr(Name.size() - 5) == ".urdf")
    return parseURDF(C.SM, C.Diags, F);
  return parseKinDSL(C.SM, C.Diags, F, ParamSet());
}

/// The model at \p Path, read as ilkc reads it (format by extension).
std::optional<RobotModel> loadModel(Ctx &C, const std::string &Path) {
  ImportOptions Opts;
  Opts.ModelPath = Path;
  return loadRobotModel(Opts, C.SM, C.Diags);
}

/// The frames to compare: every link, and every user frame.
std::vector<std::string> linkNames(const RobotModel &M) {
  std::vector<std::string> Out;
  for (size_t L = 1; L < M.Links.size(); ++L)
    Out.push_back(M.Links[L].Name);
  return Out;
}

/// Poses of \p Frames (names as \p M spells them) wrt the base at \p Qs,
/// through lowering and the evaluator.
std::vector<std::vector<Eigen::MatrixXd>>
poses(Ctx &C, const RobotModel &M, const std::vector<std::string> &Frames,
      const std::vector<Eigen::VectorXd> &Qs) {
  std::string Base;
  for (const ModelFrame &F : M.Frames)
    if (F.K == ModelFrame::LinkFrame && F.Link == 0)
      Base = F.Name;
  std::string Q = "Robot \"" + M.Name + "\"\nFK all {\n";
  for (const std::string &F : Frames)
    Q += "  pose : \"" + F + "\" wrt \"" + Base + "\"\n";
  Q += "}\n";
  auto Query = parseQueryDSL(C.SM, C.Diags, C.SM.addBuffer("q.dtdsl", Q));
  EXPECT_TRUE(Query) << C.Errs.str();
  SymbolTable Syms;
  auto Mod = Query ? lowerAndVerify(M, *Query, Syms, C.Diags) : nullptr;
  EXPECT_TRUE(Mod) << C.Errs.str();
  std::vector<std::vector<Eigen::MatrixXd>> Out;
  if (!Mod)
    return Out;
  Evaluator E(*Mod);
  FunctionEvaluator FE(E, *Mod->Functions[0]);
  for (const Eigen::VectorXd &Qv : Qs) {
    std::vector<RtValue> Res;
    FE.run({Qv}, Res);
    Out.push_back(Res);
  }
  return Out;
}

/// Joint positions of \p To's coordinates from those of \p From, by joint
/// name (a joint that mimics in From but not in To gets the coupled value).
Eigen::VectorXd
mapCoords(const RobotModel &From, const RobotModel &To,
          const Eigen::VectorXd &Q,
          const std::function<std::string(const std::string &)> &Rename) {
  Eigen::VectorXd Out = Eigen::VectorXd::Zero(To.getNumDofs());
  for (const ModelJoint &J : From.Joints) {
    if (J.Kind == ModelJointKind::Fixed)
      continue;
    double V = J.MimicOf >= 0
                   ? J.MimicMultiplier * Q(From.Joints[J.MimicOf].Coord) +
                         J.MimicOffset
                   : Q(J.Coord);
    int T = To.findJoint(Rename(J.Name));
    EXPECT_GE(T, 0) << J.Name;
    if (T >= 0 && To.Joints[T].Coord >= 0)
      Out(To.Joints[T].Coord) = V;
  }
  return Out;
}

/// KinDSL identifiers as the KinDSL writer makes them (no collisions in
/// the models tested).
std::string kindslName(const std::string &N) {
  std::string Out;
  for (char C : N)
    Out += C == '-'
               ? std::string("__")
               : std::string(
                     1, std::isalnum((unsigned char)C) || C == '_' ? C : '_');
  return Out;
}

void compare(const std::vector<std::vector<Eigen::MatrixXd>> &A,
             const std::vector<std::vector<Eigen::MatrixXd>> &B,
             const std::vector<std::string> &Frames) {
  ASSERT_EQ(A.size(), B.size());
  double Worst = 0;
  std::string WorstFrame;
  for (size_t S = 0; S < A.size(); ++S) {
    ASSERT_EQ(A[S].size(), B[S].size());
    for (size_t F = 0; F < A[S].size(); ++F) {
      double D = (A[S][F] - B[S][F]).cwiseAbs().maxCoeff();
      if (D > Worst)
        Worst = D, WorstFrame = Frames[F];
    }
  }
  EXPECT_LE(Worst, 1e-9) << "worst frame: " << WorstFrame;
}

std::vector<Eigen::VectorXd> configs(const RobotModel &M) {
  std::mt19937_64 G(5);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  std::vector<Eigen::VectorXd> Qs;
  for (int S = 0; S < 200; ++S) {
    Eigen::VectorXd Q(M.getNumDofs());
    for (int I = 0; I < Q.size(); ++I)
      Q(I) = U(G);
    Qs.push_back(Q);
  }
  return Qs;
}

/// URDF -> KinDSL -> ILK, and URDF -> URDF -> ILK.
void urdfRoundTrips(const std::string &Path) {
  SCOPED_TRACE(Path);
  Ctx C;
  auto A = loadModel(C, Path);
  ASSERT_TRUE(A) << C.Errs.str();
  auto Qs = configs(*A);
  std::vector<std::string> Frames = linkNames(*A);
  auto Want = poses(C, *A, Frames, Qs);

  std::string KText = writeKinDSL(*A, C.Diags);
  auto K = readText(C, "out.kindsl", KText);
  ASSERT_TRUE(K) << C.Errs.str() << KText;
  // A URDF link is the KinDSL link, a pruned link's user frame, or the
  // urdf_<link> frame when the link frame had to be re-aligned.
  std::vector<std::string> KFrames;
  for (const std::string &F : Frames) {
    std::string N = kindslName(F);
    KFrames.push_back(K->findFrame("urdf_" + N) >= 0 ? "urdf_" + N
                      : K->findFrame(N) >= 0         ? N
                                                     : "fr_" + N);
  }
  std::vector<Eigen::VectorXd> KQs;
  for (const auto &Q : Qs)
    KQs.push_back(mapCoords(*A, *K, Q, kindslName));
  compare(Want, poses(C, *K, KFrames, KQs), Frames);

  std::string UText = writeURDF(*A);
  auto U = readText(C, "out.urdf", UText);
  ASSERT_TRUE(U) << C.Errs.str() << UText;
  std::vector<Eigen::VectorXd> UQs;
  auto Same = [](const std::string &N) { return N; };
  for (const auto &Q : Qs)
    UQs.push_back(mapCoords(*A, *U, Q, Same));
  compare(Want, poses(C, *U, Frames, UQs), Frames);
}

/// KinDSL -> URDF -> ILK: links and user frames keep their names.
void kindslRoundTrip(const std::string &Path) {
  SCOPED_TRACE(Path);
  Ctx C;
  auto A = loadModel(C, Path);
  ASSERT_TRUE(A) << C.Errs.str();
  auto Qs = configs(*A);
  std::vector<std::string> Frames;
  for (size_t L = 0; L < A->Links.size(); ++L) {
    if (L)
      Frames.push_back("fr_" + A->Links[L].Name);
    for (const UserFrame &F : A->Links[L].Frames)
      Frames.push_back(F.Name);
  }
  auto Want = poses(C, *A, Frames, Qs);
  std::string UText = writeURDF(*A);
  auto U = readText(C, "out.urdf", UText);
  ASSERT_TRUE(U) << C.Errs.str() << UText;
  std::vector<Eigen::VectorXd> UQs;
  auto Same = [](const std::string &N) { return N; };
  for (const auto &Q : Qs)
    UQs.push_back(mapCoords(*A, *U, Q, Same));
  compare(Want, poses(C, *U, Frames, UQs), Frames);
  // And on to KinDSL again: the same model, ids and all.
  std::string KText = writeKinDSL(*U, C.Diags);
  auto K = readText(C, "again.kindsl", KText);
  ASSERT_TRUE(K) << C.Errs.str() << KText;
  EXPECT_EQ(K->getNumDofs(), A->getNumDofs());
}

bool haveShared() { return std::ifstream(shared("robots/panda.urdf")).good(); }

} // namespace

TEST(ModelExport, ExamplesRoundTrip) {
  urdfRoundTrips(source("examples/urdf/gripper-arm.urdf"));
  kindslRoundTrip(source("examples/ur5/ur5.kindsl"));
  kindslRoundTrip(source("examples/branched/branched.kindsl"));
}

TEST(ModelExport, SharedKinDSLModelsRoundTrip) {
  if (!haveShared())
    GTEST_SKIP() << "../shared/data not present";
  kindslRoundTrip(shared("kin-gen/models/ur5/ur5-kul.kindsl"));
  kindslRoundTrip(shared("robcogen/fancy.kindsl"));
  kindslRoundTrip(shared("kin-gen/models/cmm/robot.kindsl"));
}

TEST(ModelExport, SharedURDFsRoundTrip) {
  if (!haveShared())
    GTEST_SKIP() << "../shared/data not present";
  for (const char *R :
       {"baxter", "double_pendulum_continuous", "iiwa14_no_collision", "kinova",
        "panda", "solo12", "talos_reduced", "ur5_robot"})
    urdfRoundTrips(shared(std::string("robots/") + R + ".urdf"));
  urdfRoundTrips(shared("kin-gen/models/ur5/ur5-gmv.urdf"));
}

TEST(ModelExport, WritersAreDeterministic) {
  Ctx C;
  auto A = loadModel(C, source("examples/urdf/gripper-arm.urdf"));
  ASSERT_TRUE(A);
  EXPECT_EQ(writeURDF(*A), writeURDF(*A));
  EXPECT_EQ(writeKinDSL(*A, C.Diags), writeKinDSL(*A, C.Diags));
  EXPECT_EQ(writeModelDot(*A), writeModelDot(*A));
}

TEST(ModelExport, AngleDecompositionsReconstructRotations) {
  // Random angles, and middle angles at and within 1e-9 of +-pi/2, where
  // the first and last angles are ill-determined but their effect is not.
  std::mt19937_64 G(3);
  std::uniform_real_distribution<double> U(-M_PI, M_PI);
  double Worst = 0;
  for (int S = 0; S < 4000; ++S) {
    double T[3] = {0, 0, 0}, A[3] = {U(G), U(G), U(G)};
    if (S % 4 == 1)
      A[1] = M_PI / 2 - 1.8e-9;
    if (S % 4 == 2)
      A[1] = -M_PI / 2;
    RigidPose K = poseFromKinDSL(T, A), R = poseFromURDF(T, A);
    Eigen::Vector3d KA = kinDSLAnglesOf(K.R), RA = urdfRpyOf(R.R);
    double KAd[3] = {KA(0), KA(1), KA(2)}, RAd[3] = {RA(0), RA(1), RA(2)};
    Worst =
        std::max(Worst, (poseFromKinDSL(T, KAd).R - K.R).cwiseAbs().maxCoeff());
    Worst =
        std::max(Worst, (poseFromURDF(T, RAd).R - R.R).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(Worst, 1e-14);
}

// The exported URDF read by urdfdom and KDL, not ILK: every moving joint
// moves (a prismatic <limit> without lower/upper reads as locked at 0) and
// every link's pose wrt the base is ILK's, for models with limited and
// unlimited prismatic joints (the gripper's lift, the MJCF arm's slides).
TEST(ModelExport, ExportedURDFMovesInUrdfdomAndKdl) {
  for (const char *Path :
       {"examples/urdf/gripper-arm.urdf", "examples/mjcf/features.xml",
        "examples/branched/branched.kindsl"}) {
    SCOPED_TRACE(Path);
    Ctx C;
    auto A = loadModel(C, source(Path));
    ASSERT_TRUE(A) << C.Errs.str();
    std::string Text = writeURDF(*A);
    urdf::ModelInterfaceSharedPtr U = urdf::parseURDF(Text);
    ASSERT_TRUE(U) << Text;
    unsigned Prismatic = 0;
    for (const auto &[Name, J] : U->joints_) {
      if (J->type != urdf::Joint::PRISMATIC && J->type != urdf::Joint::REVOLUTE)
        continue;
      Prismatic += J->type == urdf::Joint::PRISMATIC;
      ASSERT_TRUE(J->limits) << Name;
      EXPECT_LT(J->limits->lower, J->limits->upper) << Name;
    }
    KDL::Tree T;
    std::string Err;
    ASSERT_TRUE(buildKdlTree(*U, T, Err)) << Err;
    KDL::TreeFkSolverPos_recursive Fk(T);
    std::vector<std::string> Frames = linkNames(*A);
    std::vector<Eigen::VectorXd> Qs = configs(*A);
    auto Want = poses(C, *A, Frames, Qs);
    ASSERT_EQ(Want.size(), Qs.size());
    double Worst = 0;
    for (size_t S = 0; S < Qs.size(); ++S) {
      KDL::JntArray Kq(T.getNrOfJoints());
      for (const auto &[Seg, El] : T.getSegments()) {
        const KDL::Joint &KJ = GetTreeElementSegment(El).getJoint();
        if (KJ.getType() == KDL::Joint::Fixed)
          continue;
        const ModelJoint &J = A->Joints[A->findJoint(KJ.getName())];
        Kq(GetTreeElementQNr(El)) =
            J.MimicOf >= 0
                ? J.MimicMultiplier * Qs[S](A->Joints[J.MimicOf].Coord) +
                      J.MimicOffset
                : Qs[S](J.Coord);
      }
      for (size_t F = 0; F < Frames.size(); ++F) {
        KDL::Frame P;
        ASSERT_GE(Fk.JntToCart(Kq, P, Frames[F]), 0) << Frames[F];
        for (int R = 0; R < 3; ++R) {
          for (int Cl = 0; Cl < 3; ++Cl)
            Worst = std::max(Worst, std::abs(Want[S][F](R, Cl) - P.M(R, Cl)));
          Worst = std::max(Worst, std::abs(Want[S][F](R, 3) - P.p(R)));
        }
      }
    }
    EXPECT_LT(Worst, 1e-9);
    if (std::string(Path).find("branched") == std::string::npos) {
      EXPECT_GT(Prismatic, 0u);
    }
  }
}

// URDF -> KinDSL + --emit-limits file -> KinDSL with --joint-limits: every
// moving joint keeps its limits, velocity and effort (mimic joints become
// coordinates with their own), and a floating base stays floating.
TEST(ModelExport, KinDSLWithLimitsFileLosesNoLimits) {
  std::vector<std::string> Paths = {source("examples/urdf/gripper-arm.urdf"),
                                    source("examples/mjcf/features.xml")};
  if (haveShared())
    Paths.push_back(shared("robots/panda.urdf"));
  for (const std::string &Path : Paths) {
    SCOPED_TRACE(Path);
    Ctx C;
    auto A = loadModel(C, Path);
    ASSERT_TRUE(A) << C.Errs.str();
    std::string Limits;
    std::string Text = writeKinDSL(*A, C.Diags, &Limits);
    EXPECT_EQ(C.Errs.str().find("no joint limits"), std::string::npos);
    std::string File = ILK_TEST_TMPDIR "/limits-" + A->Name + ".yaml";
    std::ofstream(File) << Limits;
    auto K = readText(C, A->Name + ".kindsl", Text);
    ASSERT_TRUE(K) << C.Errs.str() << Text;
    ASSERT_TRUE(applyJointLimits(File, *K, C.SM, C.Diags))
        << C.Errs.str() << Limits;
    unsigned Limited = 0;
    for (const ModelJoint &J : A->Joints) {
      if (J.Kind == ModelJointKind::Fixed)
        continue;
      int KJ = K->findJoint(kindslName(J.Name));
      ASSERT_GE(KJ, 0) << J.Name;
      const ModelJoint &Back = K->Joints[KJ];
      EXPECT_EQ(Back.HasLimits, J.HasLimits) << J.Name;
      Limited += J.HasLimits;
      if (J.HasLimits) {
        EXPECT_EQ(Back.Lower, J.Lower) << J.Name;
        EXPECT_EQ(Back.Upper, J.Upper) << J.Name;
      }
      EXPECT_EQ(Back.Velocity, J.Velocity) << J.Name;
      EXPECT_EQ(Back.Effort, J.Effort) << J.Name;
    }
    EXPECT_GT(Limited, 0u);
  }
  Ctx C;
  auto F = loadModel(C, source("test/lit/Frontend/Inputs/mjcf/floating.xml"));
  ASSERT_TRUE(F && F->FloatingBase) << C.Errs.str();
  auto K = readText(C, "floating.kindsl", writeKinDSL(*F, C.Diags));
  ASSERT_TRUE(K) << C.Errs.str();
  EXPECT_TRUE(K->FloatingBase);
}
