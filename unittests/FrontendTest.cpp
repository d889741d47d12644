//===- FrontendTest.cpp - Lowered kinematics vs finite differences --------===//
//
// For real models (UR5, Fancy, CMM from ../shared/data) and the branched
// example, the Jacobians, twists and accelerations the front end generates
// must match central finite differences of the poses it generates, for
// direct, reversed and cross-branch frame pairs in various coordinate frames,
// at 100 random configurations each (tolerance 1e-6).
//
//===----------------------------------------------------------------------===//
#include "TestUtils.h"
#include "ilk/IR/Printer.h"
#include "ilk/IR/Verifier.h"
#include "ilk/Interp/Evaluator.h"
#include "ilk/Parse/KinDSL.h"
#include "ilk/Parse/Lowering.h"
#include "ilk/Parse/RobotModelBuilder.h"
#include "ilk/Passes/Pass.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace ilk;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;

namespace {

struct Triple {
  const char *A, *B, *C;
};

struct Loaded {
  SourceMgr SM;
  DiagEngine Diags{SM};
  SymbolTable Syms;
  std::unique_ptr<Module> M;
  std::string Errors;
};

/// Imports \p ModelPath with a query asking, for every triple, the poses
/// A wrt B and B wrt C, the Jacobian, twist and acceleration of A wrt B in
/// C, and the twist of A wrt B in B.
std::unique_ptr<Loaded> load(const std::string &ModelPath,
                             const std::vector<Triple> &Ts) {
  auto L = std::make_unique<Loaded>();
  std::ostringstream Errs;
  L->Diags.setOutput(&Errs);
  std::string Err;
  auto File = L->SM.addFile(ModelPath, Err);
  if (!File) {
    L->Errors = Err;
    return L;
  }
  auto Model = parseKinDSL(L->SM, L->Diags, *File, ParamSet());
  if (!Model) {
    L->Errors = Errs.str();
    return L;
  }
  std::ostringstream Q;
  Q << "Robot " << Model->Name << "\n";
  for (size_t I = 0; I < Ts.size(); ++I) {
    const Triple &T = Ts[I];
    Q << "FK s" << I << " {\n"
      << "  pose : " << T.A << " wrt " << T.B << "\n"
      << "  pose : " << T.B << " wrt " << T.C << "\n"
      << "  Jacobian : " << T.A << " wrt " << T.B << " in " << T.C << "\n"
      << "  velocity : " << T.A << " wrt " << T.B << " in " << T.C << "\n"
      << "  acceleration : " << T.A << " wrt " << T.B << " in " << T.C << "\n";
    if (std::string(T.B) != T.C)
      Q << "  velocity : " << T.A << " wrt " << T.B << "\n";
    Q << "}\n";
  }
  uint32_t QF = L->SM.addBuffer("query.dtdsl", Q.str());
  auto Query = parseQueryDSL(L->SM, L->Diags, QF);
  if (Query)
    L->M = lowerToILK(*Model, *Query, L->Syms, L->Diags);
  if (L->M && failed(verifyModule(*L->M, L->Diags)))
    L->M.reset();
  L->Errors = Errs.str();
  return L;
}

Vector3d vee(const Matrix3d &W) {
  return Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
}

void checkModel(const std::string &Path, const std::vector<Triple> &Ts,
                bool Optimize) {
  auto L = load(Path, Ts);
  ASSERT_TRUE(L->M) << L->Errors;
  if (Optimize) {
    PassManager PM;
    PM.add("O2");
    ASSERT_TRUE(succeeded(PM.run(*L->M, L->Diags)));
  }
  Evaluator E(*L->M);
  std::mt19937_64 G(11);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  unsigned N = L->M->getNumDofs();
  for (size_t FI = 0; FI < Ts.size(); ++FI) {
    const Function &F = *L->M->Functions[FI];
    auto Eval = [&](const Eigen::VectorXd &Q, const Eigen::VectorXd &Qd,
                    const Eigen::VectorXd &Qdd) {
      std::vector<RtValue> Args{Q, Qd, Qdd};
      Args.resize(F.Args.size()); // functions take q [, qd [, qdd]]
      return E.evalFunction(F, Args);
    };
    double Worst = 0;
    for (int S = 0; S < 100; ++S) {
      Eigen::VectorXd Q(N), Qd(N), Qdd(N);
      for (unsigned I = 0; I < N; ++I)
        Q(I) = U(G), Qd(I) = U(G), Qdd(I) = U(G);
      auto Out = Eval(Q, Qd, Qdd);
      bool SameBC = std::string(Ts[FI].B) == Ts[FI].C;
      ASSERT_EQ(Out.size(), SameBC ? 5u : 6u);
      Matrix3d CRB = Out[1].topLeftCorner<3, 3>(); // rotation of B wrt C
      auto InC = [&](const Vec6 &V) {
        Vec6 R;
        R << CRB * V.head<3>(), CRB * V.tail<3>();
        return R;
      };
      // d/dt pose(A wrt B) along Dq, as [omega; pdot] in B coordinates.
      auto Rate = [&](const Eigen::VectorXd &Dq) {
        const double H = 1e-6;
        Eigen::VectorXd Z = Eigen::VectorXd::Zero(N);
        RtValue P = Eval(Q + H * Dq, Z, Z)[0], M = Eval(Q - H * Dq, Z, Z)[0];
        Matrix3d Rd =
            (P.topLeftCorner<3, 3>() - M.topLeftCorner<3, 3>()) / (2 * H);
        Vec6 T;
        T << vee(Rd * Out[0].topLeftCorner<3, 3>().transpose()),
            (P.block<3, 1>(0, 3) - M.block<3, 1>(0, 3)) / (2 * H);
        return T;
      };
      // Jacobian columns: one per coordinate moving A wrt B.
      const RtValue &J = Out[2];
      Vec6 Jqd = Vec6::Zero();
      unsigned Col = 0;
      for (unsigned K = 0; K < N; ++K) {
        Eigen::VectorXd Dq = Eigen::VectorXd::Zero(N);
        Dq(K) = 1;
        Vec6 Fd = Rate(Dq);
        if (Fd.norm() < 1e-12 && (Col >= J.cols() || J.col(Col).norm() > 1e-9))
          continue; // coordinate K does not move A wrt B
        ASSERT_LT(Col, J.cols());
        Worst = std::max(Worst, (J.col(Col) - InC(Fd)).cwiseAbs().maxCoeff());
        Jqd += J.col(Col) * Qd(K);
        ++Col;
      }
      EXPECT_EQ(Col, J.cols());
      // The twist is d/dt of the pose, and J * qd.
      Vec6 V = Out[3];
      Worst = std::max(Worst, (V - InC(Rate(Qd))).cwiseAbs().maxCoeff());
      Worst = std::max(Worst, (V - Jqd).cwiseAbs().maxCoeff());
      // The acceleration is the derivative (in B) of the twist in B along
      // q(t) = q + qd t + qdd t^2 / 2, expressed in C.
      const double H = 1e-5;
      auto TwB = [&](double T) {
        return Vec6(Eval(Q + Qd * T + Qdd * (T * T / 2), Qd + Qdd * T,
                         Qdd)[SameBC ? 3 : 5]);
      };
      Vec6 Acc = InC((TwB(H) - TwB(-H)) / (2 * H));
      Worst = std::max(Worst, (Vec6(Out[4]) - Acc).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(Worst, 1e-6) << Path << " " << Ts[FI].A << " wrt " << Ts[FI].B
                           << " in " << Ts[FI].C;
  }
}

bool haveShared() {
  return std::ifstream(shared("kin-gen/models/ur5/ur5-kul.kindsl")).good();
}

const std::vector<Triple> UR5 = {
    {"fr_wrist_3", "fr_base", "fr_base"},
    {"fr_base", "fr_wrist_3", "fr_wrist_3"},   // reversed
    {"fr_wrist_3", "fr_elbow", "fr_shoulder"}, // joint frame reference
    {"fr_wrist_1", "fr_upper_arm", "fr_wrist_3"},
    {"wrist_2", "shoulder", "base"}}; // bare names
const std::vector<Triple> Fancy = {{"ee", "fr_base0", "fr_base0"},
                                   {"fr_base0", "ee", "fr_link3"},
                                   {"fr_link4", "fr_jB", "ee"}};
const std::vector<Triple> CMM = {{"fr_HROLink", "fr_Wall", "fr_Wall"},
                                 {"fr_Wall", "fr_HROLink", "fr_Body0"},
                                 {"fr_CROLink", "fr_Lift", "fr_HROLink"}};
const std::vector<Triple> Branched = {
    {"l_tool", "r_tool", "camera"}, // across the two arms
    {"r_tool", "l_tool", "r_tool"},
    {"camera", "l_tool", "fr_base"},
    {"fr_l_fore", "mount", "fr_r_upper"},
    {"l_tool", "fr_base", "fr_base"}};

} // namespace

TEST(Frontend, UR5MatchesFiniteDifferences) {
  if (!haveShared())
    GTEST_SKIP() << "../shared/data not available";
  checkModel(shared("kin-gen/models/ur5/ur5-kul.kindsl"), UR5, false);
  checkModel(shared("kin-gen/models/ur5/ur5-kul.kindsl"), UR5, true);
}

TEST(Frontend, FancyMatchesFiniteDifferences) {
  if (!haveShared())
    GTEST_SKIP() << "../shared/data not available";
  checkModel(shared("robcogen/fancy.kindsl"), Fancy, false);
  checkModel(shared("robcogen/fancy.kindsl"), Fancy, true);
}

TEST(Frontend, CMMMatchesFiniteDifferences) {
  if (!haveShared())
    GTEST_SKIP() << "../shared/data not available";
  checkModel(shared("kin-gen/models/cmm/robot.kindsl"), CMM, false);
  checkModel(shared("kin-gen/models/cmm/robot.kindsl"), CMM, true);
}

TEST(Frontend, BranchedRobotMatchesFiniteDifferences) {
  std::string P =
      std::string(ILK_SOURCE_DIR) + "/examples/branched/branched.kindsl";
  checkModel(P, Branched, false);
  checkModel(P, Branched, true);
}

namespace {
Link namedLink(const char *N) {
  Link L;
  L.Name = N;
  return L;
}
ModelJoint namedJoint(const char *N, ModelJointKind K) {
  ModelJoint J;
  J.Name = N;
  J.Kind = K;
  return J;
}
/// A builder of robot "r" whose diagnostics go to Errs.
struct BuilderTest : ::testing::Test {
  SourceMgr SM;
  DiagEngine Diags{SM};
  std::ostringstream Errs;
  void SetUp() override { Diags.setOutput(&Errs); }
  RobotModelBuilder make(RobotModel::Format F) {
    return RobotModelBuilder(Diags, F, "r", Location());
  }
};
} // namespace

// The builder numbers coordinates, wires the tree and names frames for
// every front end; the errors it owns are reported, not built around.
TEST_F(BuilderTest, NumbersMovingJointsInOrder) {
  RobotModelBuilder B = make(RobotModel::Format::URDF);
  int Base = B.addLink(namedLink("base")), A = B.addLink(namedLink("a")),
      C = B.addLink(namedLink("c")), D = B.addLink(namedLink("d"));
  int J1 = B.addJoint(namedJoint("j1", ModelJointKind::Revolute));
  int J2 = B.addJoint(namedJoint("j2", ModelJointKind::Fixed));
  ModelJoint Mimic = namedJoint("j3", ModelJointKind::Prismatic);
  Mimic.MimicOf = J1;
  int J3 = B.addJoint(Mimic);
  ASSERT_TRUE(B.connect(J1, Base, A, {}, {}));
  ASSERT_TRUE(B.connect(J2, A, C, {}, {}));
  ASSERT_TRUE(B.connect(J3, A, D, {}, {}));
  ASSERT_TRUE(B.checkTree());
  std::optional<RobotModel> M =
      B.finish(RobotModelBuilder::Numbering::InJointOrder);
  ASSERT_TRUE(M);
  EXPECT_EQ(M->getNumDofs(), 1u);
  EXPECT_EQ(M->Joints[J1].Coord, 0);
  EXPECT_EQ(M->Joints[J2].Coord, -1);
  EXPECT_EQ(M->Joints[J3].Coord, -1);
  EXPECT_EQ(M->Links[A].ParentJoint, J1);
  EXPECT_EQ(M->Links[A].ChildJoints, (std::vector<int>{J2, J3}));
  EXPECT_GE(M->findFrame("d"), 0);
}

TEST_F(BuilderTest, ReportsSecondParentsAndCycles) {
  RobotModelBuilder B = make(RobotModel::Format::KinDSL);
  int Base = B.addLink(namedLink("base")), A = B.addLink(namedLink("a")),
      C = B.addLink(namedLink("c"));
  int J1 = B.addJoint(namedJoint("j1", ModelJointKind::Revolute));
  int J2 = B.addJoint(namedJoint("j2", ModelJointKind::Revolute));
  int J3 = B.addJoint(namedJoint("j3", ModelJointKind::Revolute));
  EXPECT_FALSE(B.connect(J1, Base, Base, {}, {})); // the root as a child
  EXPECT_TRUE(B.connect(J1, A, C, {}, {}));
  EXPECT_TRUE(B.connect(J2, C, A, {}, {}));     // a and c: a cycle
  EXPECT_FALSE(B.connect(J3, Base, A, {}, {})); // a second parent
  EXPECT_FALSE(B.checkTree());
  EXPECT_FALSE(B.finish(RobotModelBuilder::Numbering::ByLinkId));
  EXPECT_NE(Errs.str().find("cannot be the child"), std::string::npos);
  EXPECT_NE(Errs.str().find("has two parents"), std::string::npos);
}

TEST_F(BuilderTest, ReportsLinksTheRootDoesNotReach) {
  RobotModelBuilder B = make(RobotModel::Format::KinDSL);
  int Base = B.addLink(namedLink("base")), A = B.addLink(namedLink("a")),
      C = B.addLink(namedLink("c")), D = B.addLink(namedLink("d"));
  int J1 = B.addJoint(namedJoint("j1", ModelJointKind::Revolute));
  int J2 = B.addJoint(namedJoint("j2", ModelJointKind::Revolute));
  int J3 = B.addJoint(namedJoint("j3", ModelJointKind::Revolute));
  ASSERT_TRUE(B.connect(J1, Base, A, {}, {}));
  ASSERT_TRUE(B.connect(J2, C, D, {}, {})); // c hangs in the air
  (void)J3;                                 // and j3 connects nothing
  EXPECT_FALSE(B.checkTree());
  EXPECT_NE(Errs.str().find("link 'c' is not connected to the base"),
            std::string::npos);
  EXPECT_NE(Errs.str().find("joint 'j3' connects no links"), std::string::npos);
}
