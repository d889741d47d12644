//===- FloatingBaseTest.cpp - Floating-base kinematics vs finite differences
//===//
//
// Frames wrt the world of floating-base robots (solo12 and TALOS from URDF
// with --floating-base, the KinDSL quadruped of examples/), lowered and
// optimized at -O2 as ilkc does, against finite differences of their own
// poses:
//  - Jacobian columns: central differences of the pose wrt each component
//    of the base's body twist (the base quaternion multiplied on the right
//    by exp of a rotation about a base axis, or the position moved along
//    one) and wrt each joint coordinate;
//  - twists and accelerations: differences of the pose along a trajectory
//    of base and joints whose velocity and acceleration are the inputs.
// All within 1e-6 at 20 random base poses and configurations. Outputs
// between robot frames must not depend on the base: after -O2 no value they
// are computed from is a base argument.
//
//===----------------------------------------------------------------------===//
#include "TestUtils.h"
#include "ilk/IR/FrameGraph.h"
#include "ilk/Interp/Evaluator.h"
#include "ilk/Parse/Frontend.h"
#include "ilk/Parse/Lowering.h"
#include "ilk/Passes/Pass.h"

#include <Eigen/Geometry>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <set>
#include <sstream>

using namespace ilk;

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

struct Robot {
  SourceMgr SM;
  DiagEngine Diags{SM};
  std::ostringstream Errs;
  SymbolTable Syms;
  std::unique_ptr<Module> M;
  Robot() { Diags.setOutput(&Errs); }
  const Function &fn(const std::string &Name) const {
    const Function *F = M->findFunction(M->getSymbols().intern(Name));
    EXPECT_TRUE(F) << Name;
    return *F;
  }
};

/// Imports \p Path (with --floating-base when \p AddFloating) with a query
/// asking, per frame F, for solvers pF (pose and Jacobian wrt the world),
/// mF (pose, twist and acceleration wrt the world) and bF (the pose wrt the
/// world and wrt the base); then -O2.
std::unique_ptr<Robot> load(const std::string &Path, bool AddFloating,
                            const std::string &RobotName,
                            const std::string &BaseFrame,
                            const std::vector<std::string> &Frames) {
  auto R = std::make_unique<Robot>();
  ImportOptions Opts;
  Opts.ModelPath = Path;
  Opts.FloatingBase = AddFloating;
  auto Model = loadRobotModel(Opts, R->SM, R->Diags);
  EXPECT_TRUE(Model) << R->Errs.str();
  if (!Model)
    return nullptr;
  std::string Q = "Robot \"" + RobotName + "\"\n";
  for (size_t I = 0; I < Frames.size(); ++I) {
    std::string F = "\"" + Frames[I] + "\"", N = std::to_string(I);
    Q += "FK p" + N + " {\n  pose : " + F + " wrt world\n  Jacobian : " + F +
         " wrt world\n}\n";
    Q += "FK m" + N + " {\n  pose : " + F + " wrt world\n  velocity : " + F +
         " wrt world\n  acceleration : " + F + " wrt world\n}\n";
    Q += "FK b" + N + " {\n  pose : " + F + " wrt world\n  pose : " + F +
         " wrt \"" + BaseFrame + "\"\n}\n";
  }
  auto Query = parseQueryDSL(R->SM, R->Diags, R->SM.addBuffer("q.dtdsl", Q));
  EXPECT_TRUE(Query) << R->Errs.str();
  if (!Query)
    return nullptr;
  R->M = lowerAndVerify(*Model, *Query, R->Syms, R->Diags);
  EXPECT_TRUE(R->M) << R->Errs.str();
  if (!R->M)
    return nullptr;
  PassManager PM;
  EXPECT_TRUE(PM.add("O2"));
  EXPECT_TRUE(succeeded(PM.run(*R->M, R->Diags))) << R->Errs.str();
  return R;
}

/// Base pose from [x y z qw qx qy qz], the quaternion normalized.
RtValue basePose(const Eigen::Vector3d &P, const Eigen::Quaterniond &Q) {
  RtValue T = RtValue::Identity(4, 4);
  T.block<3, 3>(0, 0) = Q.normalized().toRotationMatrix();
  T.block<3, 1>(0, 3) = P;
  return T;
}

Eigen::Matrix3d expSO3(const Eigen::Vector3d &W) {
  double N = W.norm();
  if (N == 0)
    return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(N, W / N).toRotationMatrix();
}

Eigen::Vector3d vee(const Eigen::Matrix3d &S) {
  return Eigen::Vector3d(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0),
                         S(1, 0) - S(0, 1)) /
         2;
}

/// The twist [w; v] (world axes, at the frame's origin) of a pose curve,
/// by central differences with step \p H.
template <class Curve> Vec6 twistOf(const Curve &T, double H) {
  RtValue A = T(H), B = T(-H), C = T(0.0);
  Eigen::Matrix3d Rd = (A.block<3, 3>(0, 0) - B.block<3, 3>(0, 0)) / (2 * H);
  Vec6 V;
  V.head<3>() = vee(Rd * C.block<3, 3>(0, 0).transpose());
  V.tail<3>() = (A.block<3, 1>(0, 3) - B.block<3, 1>(0, 3)) / (2 * H);
  return V;
}

struct Case {
  std::string Name, Path;
  bool AddFloating;
  std::string Robot, Base;
  std::vector<std::string> Frames;
};

class FloatingBase : public ::testing::TestWithParam<Case> {};

TEST_P(FloatingBase, MatchesFiniteDifferences) {
  const Case &C = GetParam();
  if (C.Path.find("shared/data") != std::string::npos &&
      !std::ifstream(C.Path).good())
    GTEST_SKIP() << C.Path << " is not there";
  auto R = load(C.Path, C.AddFloating, C.Robot, C.Base, C.Frames);
  ASSERT_TRUE(R);
  const Module &M = *R->M;
  const unsigned Dofs = M.getNumDofs();
  FrameGraph G(M);
  Evaluator E(M);
  std::mt19937_64 Rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  auto RandVec = [&](int N) {
    Eigen::VectorXd V(N);
    for (int I = 0; I < N; ++I)
      V(I) = U(Rng);
    return V;
  };
  double WorstJ = 0, WorstV = 0, WorstA = 0;
  for (size_t FI = 0; FI < C.Frames.size(); ++FI) {
    SCOPED_TRACE(C.Frames[FI]);
    std::string N = std::to_string(FI);
    const Function &P = R->fn("p" + N), &Mo = R->fn("m" + N),
                   &B = R->fn("b" + N);
    ASSERT_EQ(P.Args.size(), 2u);  // q, base_pose
    ASSERT_EQ(Mo.Args.size(), 6u); // q, qd, qdd, base pose, twist, accel
    int Target = M.findFrame(M.getSymbols().intern(C.Frames[FI]));
    int World = M.findFrame(M.getSymbols().intern("world"));
    ASSERT_GE(Target, 0);
    std::vector<uint32_t> Coords = G.getPathCoords(M, Target, World);
    FunctionEvaluator FP(E, P), FM(E, Mo), FB(E, B);
    auto Pose = [&](const Eigen::VectorXd &Q, const RtValue &Tb) {
      std::vector<RtValue> Out;
      FB.run({Q, Tb}, Out);
      return Out[0];
    };
    for (int S = 0; S < 20; ++S) {
      Eigen::VectorXd Q = RandVec(int(Dofs));
      Eigen::Vector3d Pb = RandVec(3);
      Eigen::Vector4d Qv = RandVec(4);
      Eigen::Quaterniond Qb(Qv(0), Qv(1), Qv(2), Qv(3));
      Qb.normalize();
      RtValue Tb = basePose(Pb, Qb);
      std::vector<RtValue> Out;
      FP.run({Q, Tb}, Out);
      const RtValue &J = Out[1];
      ASSERT_EQ(J.cols(), Eigen::Index(6 + Coords.size()));
      // Base columns: the quaternion times exp of a half-angle rotation
      // about a base axis, or the position along a base axis.
      const double H = 1e-6;
      for (int K = 0; K < 6; ++K) {
        auto Curve = [&](double T) {
          Eigen::Vector3d Axis = Eigen::Vector3d::Unit(K % 3);
          if (K < 3)
            return Pose(Q, basePose(Pb, Qb * Eigen::Quaterniond(
                                                 Eigen::AngleAxisd(T, Axis))));
          return Pose(Q, basePose(Pb + T * (Qb * Axis), Qb));
        };
        WorstJ = std::max(WorstJ,
                          (J.col(K) - twistOf(Curve, H)).cwiseAbs().maxCoeff());
      }
      for (size_t K = 0; K < Coords.size(); ++K) {
        auto Curve = [&](double T) {
          Eigen::VectorXd Qt = Q;
          Qt(Coords[K]) += T;
          return Pose(Qt, Tb);
        };
        WorstJ =
            std::max(WorstJ, (J.col(Eigen::Index(6 + K)) - twistOf(Curve, H))
                                 .cwiseAbs()
                                 .maxCoeff());
      }
      // Twist and acceleration along T_b(t) = T_b [exp(t w + t^2 dw / 2),
      // t v + t^2 a / 2], q(t) = q + t qd + t^2 qdd / 2, whose base body
      // twist at 0 is [w; v] and base acceleration [dw; a].
      Eigen::VectorXd Qd = RandVec(int(Dofs)), Qdd = RandVec(int(Dofs));
      Vec6 Vb = RandVec(6), Ab = RandVec(6);
      auto Traj = [&](double T) {
        RtValue Step = RtValue::Identity(4, 4);
        Step.block<3, 3>(0, 0) =
            expSO3(T * Vb.head<3>() + T * T / 2 * Ab.head<3>());
        Step.block<3, 1>(0, 3) = T * Vb.tail<3>() + T * T / 2 * Ab.tail<3>();
        RtValue TbT = Tb * Step;
        return Pose(Q + T * Qd + T * T / 2 * Qdd, TbT);
      };
      std::vector<RtValue> MOut;
      FM.run({Q, Qd, Qdd, Tb, RtValue(Vb), RtValue(Ab)}, MOut);
      WorstV = std::max(WorstV,
                        (MOut[1] - twistOf(Traj, 1e-6)).cwiseAbs().maxCoeff());
      // [alpha; a]: the derivative of the angular velocity and the second
      // derivative of the origin, both in world axes.
      const double Ha = 1e-4;
      auto Shifted = [&](double T0) {
        return [&, T0](double T) { return Traj(T0 + T); };
      };
      Vec6 Want;
      Want.head<3>() = (twistOf(Shifted(Ha), Ha).head<3>() -
                        twistOf(Shifted(-Ha), Ha).head<3>()) /
                       (2 * Ha);
      Want.tail<3>() =
          (Traj(Ha).block<3, 1>(0, 3) - 2 * Traj(0).block<3, 1>(0, 3) +
           Traj(-Ha).block<3, 1>(0, 3)) /
          (Ha * Ha);
      WorstA = std::max(WorstA, (MOut[2] - Want).cwiseAbs().maxCoeff());
    }
    // Robot-frame outputs never see the base: after -O2 nothing output #1
    // of bN is computed from reaches a base argument.
    const Op *Ret = B.getReturn();
    std::vector<const Value *> Work = {Ret->Operands[1]};
    std::set<const Value *> Seen;
    while (!Work.empty()) {
      const Value *V = Work.back();
      Work.pop_back();
      if (!Seen.insert(V).second)
        continue;
      if (V->ArgNo >= 0)
        EXPECT_EQ(V->ArgNo, 0) << "depends on argument %" << M.str(V->Name);
      else
        for (const Value *O : V->Def->Operands)
          Work.push_back(O);
    }
  }
  EXPECT_LT(WorstJ, 1e-6);
  EXPECT_LT(WorstV, 1e-6);
  EXPECT_LT(WorstA, 1e-6);
  // Values an error here would be measured against.
  std::ostringstream Worst;
  Worst << std::scientific << "jacobian " << WorstJ << ", twist " << WorstV
        << ", acceleration " << WorstA;
  RecordProperty("worst_errors", Worst.str());
}

INSTANTIATE_TEST_SUITE_P(
    Robots, FloatingBase,
    ::testing::Values(Case{"quadruped",
                           source("examples/quadruped/quadruped.kindsl"),
                           false,
                           "quadruped",
                           "fr_trunk",
                           {"lf_foot", "rh_foot", "imu"}},
                      Case{"solo12",
                           shared("robots/solo12.urdf"),
                           true,
                           "solo",
                           "base_link",
                           {"FL_FOOT", "HR_FOOT"}},
                      Case{"talos",
                           shared("robots/talos_reduced.urdf"),
                           true,
                           "talos",
                           "base_link",
                           {"leg_left_6_link", "gripper_left_fingertip_1_link",
                            "rgbd_optical_frame"}}),
    [](const auto &I) { return I.param.Name; });

} // namespace
