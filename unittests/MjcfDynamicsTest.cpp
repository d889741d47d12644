//===- MjcfDynamicsTest.cpp - ILK's dynamics of MJCF models vs MuJoCo -----===//
//
// The dynamics solvers lowered from the MJCF models of ../shared/data/mjcf
// (the ILK evaluator after -O2), fixed-base arms and floating quadrupeds,
// against MuJoCo 2.2.2 on the same file: ID against mj_rne (flg_acc = 1),
// the gravity and the bias against mj_rne without accelerations, M against
// mj_fullM of the mj_crb matrix less the joints' armature (MuJoCo adds
// rotor inertia to M; ILK's rigid-body dynamics has none, docs/Dynamics.md),
// FD(ID) against the state, and the centre of mass and its Jacobian
// against the world body's subtree_com and mj_jacSubtreeCom. 1000 random states
// within the joint ranges (floating: random base poses, twists and
// accelerations), relative to max(1, |MuJoCo|): 1e-12 (measured 4e-16
// to 3.6e-15) where the file gives diaginertia. MuJoCo's compiler diagonalizes
// a fullinertia (mju_eig3), which moves Panda's link 1 tensor by up to 4.6e-7
// kg m^2: ID and M then differ by up to 4e-8 (the gravity, which reads no
// tensor, by 4e-15), so Panda's tolerance is 1e-7.
//
//===----------------------------------------------------------------------===//
#include "MujocoLoad.h"
#include "ilk/Interp/Evaluator.h"
#include "ilk/Parse/Frontend.h"
#include "ilk/Passes/Pass.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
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
  std::string QText = "ID id { gravity: " + G.str() +
                      " }\nBias bias { gravity: " + G.str() +
                      " }\nGravity grav { gravity: " + G.str() +
                      " }\nMassMatrix mm { }\nFD fd { gravity: " + G.str() +
                      " }\nCoM com { }\n";
  auto Q = parseQueryDSL(SM, Diags, SM.addBuffer("query.dtdsl", QText));
  ASSERT_TRUE(Q) << Errs.str();
  SymbolTable Syms;
  auto M = lowerAndVerify(*Model, *Q, Syms, Diags);
  ASSERT_TRUE(M) << Errs.str();
  PassManager PM;
  PM.add("O2");
  ASSERT_TRUE(succeeded(PM.run(*M, Diags))) << Errs.str();
  Evaluator E(*M);
  auto Run = [&](unsigned Fn, const std::vector<RtValue> &Args) {
    return Eigen::VectorXd(E.evalFunction(*M->Functions[Fn], Args).at(0));
  };

  // A floating base: MuJoCo's free joint comes first, qpos [p; quat],
  // qvel [R v_b; w_b], qacc [p''; dw/dt], forces dual to qvel; ILK's base
  // arguments are the pose, [w_b; v_b] and [dw/dt; R^T p''], its forces
  // [moment; force] in base coordinates, first.
  const bool Floating = Model->FloatingBase;
  const int NB = Floating ? 6 : 0, N = MM->nv - NB, NQ = Floating ? 7 : 0;
  ASSERT_EQ(unsigned(N), M->getNumDofs());
  ASSERT_EQ(MM->nq, N + NQ);
  std::mt19937_64 Gen(5);
  std::uniform_real_distribution<double> U(0, 1);
  auto Within = [&](int I) {
    int J = MM->dof_jntid[NB + I];
    double Lo = MM->jnt_limited[J] ? MM->jnt_range[2 * J] : -3;
    double Hi = MM->jnt_limited[J] ? MM->jnt_range[2 * J + 1] : 3;
    return Lo + (Hi - Lo) * U(Gen);
  };
  double WId = 0, WBias = 0, WG = 0, WM = 0, WFd = 0, WCom = 0, WJcom = 0;
  std::vector<mjtNum> Jcom(static_cast<size_t>(3 * (N + NB)));
  const int NV = N + NB;
  std::vector<mjtNum> Res(static_cast<size_t>(NV)),
      Full(static_cast<size_t>(NV * NV));
  for (int S = 0; S < 1000; ++S) {
    Eigen::VectorXd Qv(N), Qd(N), Qdd(N), Zero = Eigen::VectorXd::Zero(N);
    for (int I = 0; I < N; ++I) {
      Qv(I) = Within(I);
      Qd(I) = 4 * U(Gen) - 2;
      Qdd(I) = 4 * U(Gen) - 2;
    }
    // The base: a random pose, body twist and acceleration.
    Eigen::Quaterniond Qb(U(Gen) - 0.5, U(Gen) - 0.5, U(Gen) - 0.5,
                          U(Gen) - 0.5);
    Qb.normalize();
    Eigen::Matrix3d Rb = Qb.toRotationMatrix();
    Eigen::Vector3d Pb(U(Gen), U(Gen), U(Gen));
    Eigen::Matrix4d Pose = Eigen::Matrix4d::Identity();
    Pose.topLeftCorner<3, 3>() = Rb;
    Pose.topRightCorner<3, 1>() = Pb;
    Eigen::VectorXd Tw(6), Ac(6), Tw0 = Eigen::VectorXd::Zero(6);
    for (int I = 0; I < 6; ++I) {
      Tw(I) = 2 * U(Gen) - 1;
      Ac(I) = 2 * U(Gen) - 1;
    }
    // T: ILK's base velocity (and acceleration) to MuJoCo's.
    Eigen::MatrixXd T = Eigen::MatrixXd::Identity(NV, NV);
    if (Floating) {
      T.topLeftCorner(6, 6).setZero();
      T.block(0, 3, 3, 3) = Rb;
      T.block(3, 0, 3, 3).setIdentity();
    }
    auto Rne = [&](const Eigen::VectorXd &Vel, const Eigen::VectorXd &BTw,
                   const Eigen::VectorXd *Acc, const Eigen::VectorXd *BAc) {
      Eigen::VectorXd V(NV), A(NV);
      V << BTw.head(NB), Vel;
      if (Floating) {
        D->qpos[0] = Pb(0), D->qpos[1] = Pb(1), D->qpos[2] = Pb(2);
        D->qpos[3] = Qb.w(), D->qpos[4] = Qb.x(), D->qpos[5] = Qb.y();
        D->qpos[6] = Qb.z();
      }
      Eigen::VectorXd Vm = T * V;
      for (int I = 0; I < N; ++I)
        D->qpos[NQ + I] = Qv(I);
      for (int I = 0; I < NV; ++I)
        D->qvel[I] = Vm(I);
      mj_forward(MM, D);
      if (Acc) {
        A << BAc->head(NB), *Acc;
        Eigen::VectorXd Am = T * A;
        for (int I = 0; I < NV; ++I)
          D->qacc[I] = Am(I);
      }
      mj_rne(MM, D, Acc ? 1 : 0, Res.data());
      // Forces dual to ILK's velocities: T^T f.
      return Eigen::VectorXd(T.transpose() *
                             Eigen::Map<Eigen::VectorXd>(Res.data(), NV));
    };
    std::vector<RtValue> IdArgs = {Qv, Qd, Qdd}, BiasArgs = {Qv, Qd},
                         GArgs = {Qv};
    if (Floating) {
      IdArgs.insert(IdArgs.end(), {Pose, Tw, Ac});
      BiasArgs.insert(BiasArgs.end(), {Pose, Tw});
      GArgs.push_back(Pose);
    }
    WId = std::max(WId, relErr(Run(0, IdArgs), Rne(Qd, Tw, &Qdd, &Ac)));
    WBias = std::max(WBias,
                     relErr(Run(1, BiasArgs), Rne(Qd, Tw, nullptr, nullptr)));
    WG = std::max(WG, relErr(Run(2, GArgs), Rne(Zero, Tw0, nullptr, nullptr)));
    mj_fullM(MM, Full.data(), D->qM);
    Eigen::MatrixXd Mm = Eigen::Map<Eigen::MatrixXd>(Full.data(), NV, NV);
    for (int I = 0; I < NV; ++I)
      Mm(I, I) -= MM->dof_armature[I];
    Eigen::MatrixXd Mi = T.transpose() * Mm * T;
    WM = std::max(WM, relErr(Run(3, {Qv}),
                             Eigen::Map<Eigen::VectorXd>(Mi.data(), NV * NV)));
    // The centre of mass: MuJoCo's world subtree, its Jacobian per qvel.
    std::vector<RtValue> ComArgs = {Qv};
    if (Floating)
      ComArgs.push_back(Pose);
    std::vector<RtValue> Com = E.evalFunction(*M->Functions[5], ComArgs);
    Rne(Qd, Tw, nullptr, nullptr); // MuJoCo's state at (q, base pose)
    mj_jacSubtreeCom(MM, D, Jcom.data(), 0);
    Eigen::Map<Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>> Jm(
        Jcom.data(), 3, NV);
    Eigen::MatrixXd Jref = Jm * T;
    Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> Jilk =
        Eigen::Map<Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>>(
            Com[1].data(), 3, NV);
    WCom = std::max(WCom, relErr(Eigen::VectorXd(Com[0]),
                                 Eigen::Map<Eigen::Vector3d>(D->subtree_com)));
    WJcom = std::max(WJcom, (Jilk - Jref).cwiseAbs().maxCoeff());
    // FD inverts ID (the base's acceleration included).
    std::vector<RtValue> FdArgs = {Qv, Qd, Run(0, IdArgs)};
    if (Floating)
      FdArgs.insert(FdArgs.end(), {Pose, Tw});
    Eigen::VectorXd Acc(NV);
    Acc << Ac.head(NB), Qdd;
    WFd = std::max(WFd, relErr(Run(4, FdArgs), Acc));
  }
  EXPECT_LE(WId, Tol);
  EXPECT_LE(WBias, Tol);
  EXPECT_LE(WG, Tol);
  EXPECT_LE(WM, Tol);
  EXPECT_LE(WFd, 1e-10); // FD(ID) against the state (measured 1.1e-13)
  EXPECT_LE(WCom, 1e-12);
  EXPECT_LE(WJcom, 1e-12);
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
TEST(MjcfDynamics, FloatingGo2AgreesWithMuJoCo) {
  compareWithMuJoCo("go2.xml", 1e-12);
}
TEST(MjcfDynamics, FloatingAnymalCAgreesWithMuJoCo) {
  compareWithMuJoCo("anymal_c.xml", 1e-12);
}
