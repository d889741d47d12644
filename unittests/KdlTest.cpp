//===- KdlTest.cpp - ILK kinematics vs Orocos KDL -------------------------===//
//
// Poses and geometric Jacobians of the tip link wrt the base, computed by the
// ILK evaluator from the lowered module (at -O0 and -O2), must agree with
// KDL's ChainFkSolverPos_recursive and ChainJntToJacSolver on the chain
// built from the same model (test/support/KdlModel.h) to 1e-12, at 1000
// random configurations per robot.
//
//===----------------------------------------------------------------------===//
#include "KdlModel.h"
#include "TestUtils.h"
#include "ilk/Interp/Evaluator.h"
#include "ilk/Parse/Frontend.h"
#include "ilk/Passes/Pass.h"

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace ilk;

namespace {

/// Compares ILK and KDL on the chain \p Base -> \p Tip of the model at
/// \p Path; frames are named as the model's format names link frames.
void compareWithKdl(const std::string &Path, const std::string &Base,
                    const std::string &Tip, bool Optimize) {
  SCOPED_TRACE(Path + (Optimize ? " at -O2" : " at -O0"));
  SourceMgr SM;
  DiagEngine Diags(SM);
  std::ostringstream Errs;
  Diags.setOutput(&Errs);
  ImportOptions Opts;
  Opts.ModelPath = Path;
  auto Model = loadRobotModel(Opts, SM, Diags);
  ASSERT_TRUE(Model) << Errs.str();
  std::string Pre = Model->Source == RobotModel::Format::KinDSL ? "fr_" : "";
  std::string A = Pre + Tip, B = Pre + Base;
  std::string QText = "Robot " + Model->Name + "\nFK fk {\n  pose : " + A +
                      " wrt " + B + "\n  Jacobian : " + A + " wrt " + B +
                      "\n}\n";
  uint32_t QF = SM.addBuffer("query.dtdsl", QText);
  auto Q = parseQueryDSL(SM, Diags, QF);
  ASSERT_TRUE(Q) << Errs.str();
  SymbolTable Syms;
  auto M = lowerAndVerify(*Model, *Q, Syms, Diags);
  ASSERT_TRUE(M) << Errs.str();
  if (Optimize) {
    PassManager PM;
    PM.add("O2");
    ASSERT_TRUE(succeeded(PM.run(*M, Diags))) << Errs.str();
  }

  KdlChain K;
  std::string Err;
  ASSERT_TRUE(buildKdlChain(*Model, Base, Tip, K, Err)) << Err;
  KDL::ChainFkSolverPos_recursive Fk(K.Chain);
  KDL::ChainJntToJacSolver JacSolver(K.Chain);

  Evaluator E(*M);
  unsigned N = M->getNumDofs();
  std::mt19937_64 G(7);
  std::uniform_real_distribution<double> U(-3.2, 3.2);
  double WorstPose = 0, WorstJac = 0;
  for (int S = 0; S < 1000; ++S) {
    Eigen::VectorXd Qv(N);
    for (unsigned I = 0; I < N; ++I)
      Qv(I) = U(G);
    std::vector<RtValue> Out = E.evalFunction(*M->Functions[0], {Qv});
    KDL::JntArray Kq;
    K.toKdl(Qv, Kq);
    KDL::Frame F;
    ASSERT_GE(Fk.JntToCart(Kq, F), 0);
    KDL::Jacobian J(Kq.rows());
    ASSERT_GE(JacSolver.JntToJac(Kq, J), 0);
    WorstPose =
        std::max(WorstPose, (Out[0] - toMatrix(F)).cwiseAbs().maxCoeff());
    WorstJac =
        std::max(WorstJac, (Out[1] - K.fromKdl(J)).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(WorstPose, 1e-12);
  EXPECT_LE(WorstJac, 1e-12);
}

void compareBoth(const std::string &Path, const std::string &Base,
                 const std::string &Tip) {
  compareWithKdl(Path, Base, Tip, false);
  compareWithKdl(Path, Base, Tip, true);
}

bool haveShared() {
  return std::ifstream(shared("kin-gen/models/ur5/ur5-kul.kindsl")).good();
}

} // namespace

TEST(Kdl, SeedUR5Agrees) {
  compareBoth(source("examples/ur5/ur5.kindsl"), "base", "wrist_3");
}

TEST(Kdl, BranchedExampleAgreesOnBothArms) {
  compareBoth(source("examples/branched/branched.kindsl"), "base", "l_fore");
  compareBoth(source("examples/branched/branched.kindsl"), "torso", "r_fore");
}

TEST(Kdl, SharedKinDSLModelsAgree) {
  if (!haveShared())
    GTEST_SKIP() << "../shared/data not present";
  compareBoth(shared("kin-gen/models/ur5/ur5-kul.kindsl"), "base", "wrist_3");
  compareBoth(shared("robcogen/fancy.kindsl"), "base0", "link5");
  compareBoth(shared("kin-gen/models/cmm/robot.kindsl"), "Wall", "HROLink");
}
