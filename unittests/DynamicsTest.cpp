//===- DynamicsTest.cpp - ILK's dynamics vs KDL and closed forms ----------===//
//
// The dynamics solvers (ID, Gravity, Bias, MassMatrix, FD) of a lowered
// module, evaluated by the ILK evaluator after -O2, against:
//  - Orocos KDL's TreeIdSolver_RNE on the tree kdl_parser would build from
//    urdfdom (test/support/KdlUrdf.h: nothing of ILK's importer), for every
//    shared URDF robot: tau, the gravity and the bias; the mass matrix
//    column by column as ID(q, 0, e_i) - ID(q, 0, 0) without gravity. Mimic
//    joints are KDL joints driven by their leader's coordinate, whose
//    torques are summed into it times the multiplier;
//  - identities: FD(q, qd, ID(q, qd, qdd)) = qdd, M symmetric positive
//    definite, M qdd + bias = ID;
//  - the power balance d/dt (qd^T M qd / 2) = qd^T (tau - g) along a
//    trajectory (finite differences of the energy);
//  - the textbook closed form of a planar two-link arm and a hand-worked
//    KinDSL inertia with products of inertia (their sign convention).
// Tolerances: 1e-12 relative to max(1, |reference|) (FD 1e-10), at 100
// random states.
//
//===----------------------------------------------------------------------===//
#include "KdlUrdf.h"
#include "TestUtils.h"
#include "ilk/Interp/Evaluator.h"
#include "ilk/Parse/Frontend.h"
#include "ilk/Parse/KinDSL.h"
#include "ilk/Passes/Pass.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>

using namespace ilk;

namespace {

const char *DynQuery = "ID id { }\nGravity grav { }\nBias bias { }\n"
                       "MassMatrix mm { }\nFD fd { }\n";

struct Lowered {
  SourceMgr SM;
  DiagEngine Diags{SM};
  std::ostringstream Errs;
  std::optional<RobotModel> Model;
  SymbolTable Syms;
  std::unique_ptr<Module> M;
  std::unique_ptr<Evaluator> E;

  /// Loads \p Path (or parses KinDSL \p Text when not empty) and lowers
  /// \p Query at -O2.
  bool load(const std::string &Path, const std::string &Query,
            const std::string &Text = "") {
    Diags.setOutput(&Errs);
    if (Text.empty()) {
      ImportOptions Opts;
      Opts.ModelPath = Path;
      Model = loadRobotModel(Opts, SM, Diags);
    } else {
      Model = parseKinDSL(SM, Diags, SM.addBuffer("model.kindsl", Text), {});
    }
    if (!Model)
      return false;
    uint32_t QF = SM.addBuffer("query.dtdsl", Query);
    auto Q = parseQueryDSL(SM, Diags, QF);
    if (!Q)
      return false;
    M = lowerAndVerify(*Model, *Q, Syms, Diags);
    if (!M)
      return false;
    PassManager PM;
    PM.add("O2");
    if (failed(PM.run(*M, Diags)))
      return false;
    E = std::make_unique<Evaluator>(*M);
    return true;
  }

  Eigen::VectorXd run(const std::string &Fn,
                      const std::vector<Eigen::VectorXd> &Args) {
    for (const auto &F : M->Functions)
      if (M->str(F->Name) == Fn) {
        std::vector<RtValue> In(Args.begin(), Args.end());
        std::vector<RtValue> Out = E->evalFunction(*F, In);
        return Out.at(0);
      }
    ADD_FAILURE() << "no function " << Fn;
    return {};
  }
};

double relErr(const Eigen::VectorXd &A, const Eigen::VectorXd &Ref) {
  double Scale = std::max(1.0, Ref.cwiseAbs().maxCoeff());
  return (A - Ref).cwiseAbs().maxCoeff() / Scale;
}

void compareUrdf(const std::string &File) {
  std::string Path = shared("robots/" + File);
  SCOPED_TRACE(Path);
  Lowered L;
  ASSERT_TRUE(L.load(Path, DynQuery)) << L.Errs.str();
  KdlTreeDynamics K;
  std::string Err;
  ASSERT_TRUE(K.load(Path, *L.Model, Err)) << Err;
  unsigned N = L.M->getNumDofs();
  std::mt19937_64 G(11);
  std::uniform_real_distribution<double> U(-2, 2);
  auto Rand = [&] {
    Eigen::VectorXd V(N);
    for (unsigned I = 0; I < N; ++I)
      V(I) = U(G);
    return V;
  };
  Eigen::VectorXd Zero = Eigen::VectorXd::Zero(N);
  double WId = 0, WG = 0, WB = 0, WM = 0, WFd = 0, WSplit = 0;
  for (int S = 0; S < 100; ++S) {
    Eigen::VectorXd Q = Rand(), Qd = Rand(), Qdd = Rand();
    Eigen::VectorXd Tau = L.run("id", {Q, Qd, Qdd});
    WId = std::max(WId, relErr(Tau, K.id(Q, Qd, Qdd, 9.81)));
    WG = std::max(WG, relErr(L.run("grav", {Q}), K.id(Q, Zero, Zero, 9.81)));
    Eigen::VectorXd Bias = L.run("bias", {Q, Qd});
    WB = std::max(WB, relErr(Bias, K.id(Q, Qd, Zero, 9.81)));
    Eigen::VectorXd Mv = L.run("mm", {Q});
    Eigen::MatrixXd M = Eigen::Map<Eigen::MatrixXd>(Mv.data(), N, N);
    Eigen::VectorXd Base = K.id(Q, Zero, Zero, 0);
    for (unsigned I = 0; I < N; ++I) {
      Eigen::VectorXd E = Zero;
      E(I) = 1;
      WM = std::max(WM, relErr(M.col(I), K.id(Q, Zero, E, 0) - Base));
    }
    EXPECT_EQ((M - M.transpose()).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
    WSplit = std::max(WSplit, relErr(M * Qdd + Bias, Tau));
    WFd = std::max(WFd, relErr(L.run("fd", {Q, Qd, Tau}), Qdd));
  }
  // Measured: 5e-17 to 2.5e-15 for ID, gravity, bias and M.
  EXPECT_LE(WId, 1e-12);
  EXPECT_LE(WG, 1e-12);
  EXPECT_LE(WB, 1e-12);
  EXPECT_LE(WM, 1e-12);
  EXPECT_LE(WSplit, 1e-12);
  // M is ill-conditioned for light distal links: qdd back from tau loses
  // digits (measured 2e-14 to 1.4e-13).
  EXPECT_LE(WFd, 1e-10);
}

bool haveShared() {
  return std::ifstream(shared("robots/ur5_robot.urdf")).good();
}

} // namespace

#define ILK_DYN_URDF(Test, File)                                               \
  TEST(Dynamics, Test) {                                                       \
    if (!haveShared())                                                         \
      GTEST_SKIP() << "../shared/data not present";                            \
    compareUrdf(File);                                                         \
  }
ILK_DYN_URDF(UR5AgreesWithKdl, "ur5_robot.urdf")
ILK_DYN_URDF(PandaWithMimicFingerAgreesWithKdl, "panda.urdf")
ILK_DYN_URDF(Iiwa14AgreesWithKdl, "iiwa14_no_collision.urdf")
ILK_DYN_URDF(KinovaAgreesWithKdl, "kinova.urdf")
ILK_DYN_URDF(DoublePendulumAgreesWithKdl, "double_pendulum_continuous.urdf")
ILK_DYN_URDF(Solo12TreeAgreesWithKdl, "solo12.urdf")
ILK_DYN_URDF(BaxterTreeAgreesWithKdl, "baxter.urdf")
ILK_DYN_URDF(TalosTreeAgreesWithKdl, "talos_reduced.urdf")

namespace {
/// A planar two-link arm in the x-y plane (joints about z), links along x
/// with centres of mass at lc1, lc2, gravity along -y.
const char *TwoLink = R"(Robot planar {
RobotBase base {
  children { l1 via j1 }
}
link l1 {
  id = 1
  inertia_properties {
    mass = 2.0  CoM = (0.3, 0.0, 0.0)
    Ix = 0.01  Iy = 0.2  Iz = 0.25  Ixy = 0.0  Ixz = 0.0  Iyz = 0.0
  }
  children { l2 via j2 }
}
link l2 {
  id = 2
  inertia_properties {
    mass = 1.5  CoM = (0.25, 0.0, 0.0)
    Ix = 0.01  Iy = 0.1  Iz = 0.12  Ixy = 0.0  Ixz = 0.0  Iyz = 0.0
  }
}
r_joint j1 { ref_frame { translation = (0, 0, 0)  rotation = (0, 0, 0) } }
r_joint j2 { ref_frame { translation = (0.7, 0, 0)  rotation = (0, 0, 0) } }
}
)";
} // namespace

TEST(Dynamics, PlanarTwoLinkMatchesTheTextbook) {
  Lowered L;
  ASSERT_TRUE(L.load("", "ID id { gravity: (0, -9.81, 0) }\n", TwoLink))
      << L.Errs.str();
  // KinDSL moments are about the link origin: the moment about the centre
  // of mass is Iz - m lc^2.
  const double M1 = 2, M2 = 1.5, L1 = 0.7, C1 = 0.3, C2 = 0.25, G = 9.81;
  const double I1 = 0.25 - M1 * C1 * C1, I2 = 0.12 - M2 * C2 * C2;
  std::mt19937_64 Gen(3);
  std::uniform_real_distribution<double> U(-2, 2);
  double Worst = 0;
  for (int S = 0; S < 100; ++S) {
    Eigen::VectorXd Q(2), Qd(2), Qdd(2);
    for (int I = 0; I < 2; ++I)
      Q(I) = U(Gen), Qd(I) = U(Gen), Qdd(I) = U(Gen);
    double Cq2 = std::cos(Q(1)), H = M2 * L1 * C2 * std::sin(Q(1));
    double M11 =
        I1 + I2 + M1 * C1 * C1 + M2 * (L1 * L1 + C2 * C2 + 2 * L1 * C2 * Cq2);
    double M12 = I2 + M2 * (C2 * C2 + L1 * C2 * Cq2), M22 = I2 + M2 * C2 * C2;
    double G1 = (M1 * C1 + M2 * L1) * G * std::cos(Q(0)) +
                M2 * C2 * G * std::cos(Q(0) + Q(1));
    double G2 = M2 * C2 * G * std::cos(Q(0) + Q(1));
    Eigen::VectorXd Ref(2);
    Ref(0) = M11 * Qdd(0) + M12 * Qdd(1) -
             H * (2 * Qd(0) * Qd(1) + Qd(1) * Qd(1)) + G1;
    Ref(1) = M12 * Qdd(0) + M22 * Qdd(1) + H * Qd(0) * Qd(0) + G2;
    Worst = std::max(Worst, relErr(L.run("id", {Q, Qd, Qdd}), Ref));
  }
  EXPECT_LE(Worst, 1e-12);
}

TEST(Dynamics, KinDSLProductsOfInertiaHaveTheOppositeSign) {
  // Joint 2's frame is turned a quarter about x: at q = 0, joint 1's axis is
  // y in link 2's frame and joint 2's is z, so M12 = y^T I z = I_yz of the
  // tensor = -Iyz of KinDSL, M22 = Iz, M11 = Iy + l1's Iz.
  std::string Model = R"(Robot prod {
RobotBase base { children { l1 via j1 } }
link l1 {
  id = 1
  inertia_properties {
    mass = 1.0  CoM = (0, 0, 0)  Ix = 0.5  Iy = 0.5  Iz = 0.5
    Ixy = 0.0  Ixz = 0.0  Iyz = 0.0
  }
  children { l2 via j2 }
}
link l2 {
  id = 2
  inertia_properties {
    mass = 1.0  CoM = (0, 0, 0)  Ix = 2.0  Iy = 3.0  Iz = 4.0
    Ixy = 0.5  Ixz = 0.25  Iyz = 0.1
  }
}
r_joint j1 { ref_frame { translation = (0, 0, 0)  rotation = (0, 0, 0) } }
r_joint j2 { ref_frame { translation = (0, 0, 0)  rotation = (PI/2.0, 0, 0) } }
}
)";
  Lowered L;
  ASSERT_TRUE(L.load("", "MassMatrix mm { }\n", Model)) << L.Errs.str();
  Eigen::VectorXd M = L.run("mm", {Eigen::VectorXd::Zero(2)});
  EXPECT_NEAR(M(0), 3.5, 1e-15);
  EXPECT_NEAR(M(1), -0.1, 1e-15);
  EXPECT_NEAR(M(2), -0.1, 1e-15);
  EXPECT_NEAR(M(3), 4.0, 1e-15);
}

TEST(Dynamics, PowerBalanceAlongATrajectory) {
  // Along q(t) = a sin(w t + p), d/dt (qd^T M qd / 2) = qd^T (tau - g): the
  // kinetic energy changes by the power of the non-gravity forces (C's
  // skew symmetry). Central differences of the energy, step 1e-5 s.
  if (!haveShared())
    GTEST_SKIP() << "../shared/data not present";
  for (const char *File : {"ur5_robot.urdf", "panda.urdf"}) {
    SCOPED_TRACE(File);
    Lowered L;
    ASSERT_TRUE(L.load(shared(std::string("robots/") + File), DynQuery))
        << L.Errs.str();
    unsigned N = L.M->getNumDofs();
    std::mt19937_64 G(17);
    std::uniform_real_distribution<double> U(0.2, 1.5);
    Eigen::VectorXd A(N), W(N), P(N);
    for (unsigned I = 0; I < N; ++I)
      A(I) = U(G), W(I) = 2 * U(G), P(I) = 3 * U(G);
    auto Q = [&](double T) {
      return Eigen::VectorXd(
          A.cwiseProduct((W * T + P).array().sin().matrix()));
    };
    auto Qd = [&](double T) {
      return Eigen::VectorXd(
          A.cwiseProduct(W).cwiseProduct((W * T + P).array().cos().matrix()));
    };
    auto Qdd = [&](double T) {
      return Eigen::VectorXd(-W.cwiseProduct(W).cwiseProduct(Q(T)));
    };
    auto Energy = [&](double T) {
      Eigen::VectorXd Mv = L.run("mm", {Q(T)});
      Eigen::Map<Eigen::MatrixXd> M(Mv.data(), N, N);
      return 0.5 * Qd(T).dot(M * Qd(T));
    };
    const double H = 1e-5;
    double Worst = 0;
    for (double T = 0; T < 1; T += 0.05) {
      double Rate = (Energy(T + H) - Energy(T - H)) / (2 * H);
      double Power =
          Qd(T).dot(L.run("id", {Q(T), Qd(T), Qdd(T)}) - L.run("grav", {Q(T)}));
      Worst = std::max(Worst, std::fabs(Rate - Power) /
                                  std::max(1.0, std::fabs(Power)));
    }
    // Central differences: O(H^2) truncation, O(eps / H) rounding
    // (measured 2e-10 UR5, 1e-9 Panda).
    EXPECT_LE(Worst, 1e-7);
  }
}
