//===- MjcfDynamicsTest.cpp - ILK's dynamics of MJCF models vs MuJoCo -----===//
//
// The dynamics solvers lowered from the fixed-base MJCF arms of
// ../shared/data/mjcf (the ILK evaluator after -O2) against MuJoCo 2.2.2 on
// the same file: ID against mj_rne (flg_acc = 1), the gravity and the bias
// against mj_rne without accelerations, M against mj_fullM of the mj_crb
// matrix less the joints' armature (MuJoCo adds rotor inertia to M; ILK's
// rigid-body dynamics has none, docs/Dynamics.md). 1000 random states within
// the joint ranges, relative to max(1, |MuJoCo|): 1e-12 (measured 8.5e-15)
// where the file gives diaginertia. MuJoCo's compiler diagonalizes a
// fullinertia (mju_eig3), which moves Panda's link 1 tensor by up to 4.6e-7
// kg m^2: ID and M then differ by 2.8e-8 (the gravity, which reads no
// tensor, by 3.7e-15), so Panda's tolerance is 1e-7.
//
//===----------------------------------------------------------------------===//
#include "MujocoLoad.h"
#include "ilk/Interp/Evaluator.h"
#include "ilk/Parse/Frontend.h"
#include "ilk/Passes/Pass.h"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

using namespace ilk;

namespace {

double relErr(const Eigen::VectorXd &A, const Eigen::VectorXd &Ref) {
  double Scale = std::max(1.0, Ref.cwiseAbs().maxCoeff());
  return (A - Ref).cwiseAbs().maxCoeff() / Scale;
}

void compareWithMuJoCo(const std::string &File, double Tol) {
  std::string Path = std::string(ILK_SHARED_DATA_DIR) + "/mjcf/" + File;
  if (!std::ifstream(Path).good())
    GTEST_SKIP() << Path << " not present";
  std::string Err;
  mjModel *MM = loadStripped(Path, Err);
  ASSERT_TRUE(MM) << Err;
  mjData *D = mj_makeData(MM);

  SourceMgr SM;
  DiagEngine Diags(SM);
  std::ostringstream Errs;
  Diags.setOutput(&Errs);
  ImportOptions Opts;
  Opts.ModelPath = Path;
  auto Model = loadRobotModel(Opts, SM, Diags);
  ASSERT_TRUE(Model) << Errs.str();
  std::ostringstream G;
  G.precision(17);
  G << "(" << MM->opt.gravity[0] << ", " << MM->opt.gravity[1] << ", "
    << MM->opt.gravity[2] << ")";
  std::string QText =
      "ID id { gravity: " + G.str() + " }\nBias bias { gravity: " + G.str() +
      " }\nGravity grav { gravity: " + G.str() + " }\nMassMatrix mm { }\n";
  auto Q = parseQueryDSL(SM, Diags, SM.addBuffer("query.dtdsl", QText));
  ASSERT_TRUE(Q) << Errs.str();
  SymbolTable Syms;
  auto M = lowerAndVerify(*Model, *Q, Syms, Diags);
  ASSERT_TRUE(M) << Errs.str();
  PassManager PM;
  PM.add("O2");
  ASSERT_TRUE(succeeded(PM.run(*M, Diags))) << Errs.str();
  Evaluator E(*M);
  auto Run = [&](unsigned Fn, const std::vector<Eigen::VectorXd> &Args) {
    std::vector<RtValue> In(Args.begin(), Args.end());
    return Eigen::VectorXd(E.evalFunction(*M->Functions[Fn], In).at(0));
  };

  const int N = MM->nv;
  ASSERT_EQ(unsigned(N), M->getNumDofs());
  ASSERT_EQ(MM->nq, N) << "fixed-base models only";
  std::mt19937_64 Gen(5);
  std::uniform_real_distribution<double> U(0, 1);
  auto Within = [&](int I) {
    int J = MM->dof_jntid[I];
    double Lo = MM->jnt_limited[J] ? MM->jnt_range[2 * J] : -3;
    double Hi = MM->jnt_limited[J] ? MM->jnt_range[2 * J + 1] : 3;
    return Lo + (Hi - Lo) * U(Gen);
  };
  double WId = 0, WBias = 0, WG = 0, WM = 0;
  std::vector<mjtNum> Res(static_cast<size_t>(N)),
      Full(static_cast<size_t>(N * N));
  for (int S = 0; S < 1000; ++S) {
    Eigen::VectorXd Qv(N), Qd(N), Qdd(N), Zero = Eigen::VectorXd::Zero(N);
    for (int I = 0; I < N; ++I) {
      Qv(I) = Within(I);
      Qd(I) = 4 * U(Gen) - 2;
      Qdd(I) = 4 * U(Gen) - 2;
    }
    auto Rne = [&](const Eigen::VectorXd &Vel, const Eigen::VectorXd *Acc) {
      for (int I = 0; I < N; ++I) {
        D->qpos[I] = Qv(I);
        D->qvel[I] = Vel(I);
      }
      mj_forward(MM, D);
      if (Acc)
        for (int I = 0; I < N; ++I)
          D->qacc[I] = (*Acc)(I);
      mj_rne(MM, D, Acc ? 1 : 0, Res.data());
      return Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(Res.data(), N));
    };
    WId = std::max(WId, relErr(Run(0, {Qv, Qd, Qdd}), Rne(Qd, &Qdd)));
    WBias = std::max(WBias, relErr(Run(1, {Qv, Qd}), Rne(Qd, nullptr)));
    WG = std::max(WG, relErr(Run(2, {Qv}), Rne(Zero, nullptr)));
    mj_fullM(MM, Full.data(), D->qM);
    Eigen::VectorXd Ref = Eigen::Map<Eigen::VectorXd>(Full.data(), N * N);
    for (int I = 0; I < N; ++I)
      Ref(I * N + I) -= MM->dof_armature[I];
    WM = std::max(WM, relErr(Run(3, {Qv}), Ref));
  }
  EXPECT_LE(WId, Tol);
  EXPECT_LE(WBias, Tol);
  EXPECT_LE(WG, Tol);
  EXPECT_LE(WM, Tol);
  mj_deleteData(D);
  mj_deleteModel(MM);
}

} // namespace

TEST(MjcfDynamics, PandaAgreesWithMuJoCo) {
  compareWithMuJoCo("panda_nohand.xml", 1e-7);
}
TEST(MjcfDynamics, UR5eAgreesWithMuJoCo) {
  compareWithMuJoCo("ur5e.xml", 1e-12);
}
TEST(MjcfDynamics, Iiwa14AgreesWithMuJoCo) {
  compareWithMuJoCo("iiwa14.xml", 1e-12);
}
