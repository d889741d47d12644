//===- IRTest.cpp - IR building, verification and op semantics ------------===//
//
// The semantics of the geometric ops are checked against independent
// sources: Eigen's AngleAxis for joint poses, central finite differences
// of poses for Jacobian columns, twists and accelerations, and the
// Newton-Euler equations about the centre of mass, power and kinetic energy
// for the dynamics ops.
//
//===----------------------------------------------------------------------===//
#include "TestUtils.h"
#include "ilk/IR/Builder.h"
#include "ilk/IR/OpCases.h"
#include "ilk/IR/Printer.h"
#include "ilk/IR/Range.h"
#include "ilk/IR/Verifier.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace ilk;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// A chain with an arbitrary-axis revolute joint, a prismatic joint, a mimic
// joint (coordinate 0 again, scaled and offset), and a side branch.
const char *Chain = R"(module @chain {
  joint @j1 revolute coord 0 axis [0.48, 0.6, 0.64]
  joint @j2 prismatic coord 1 axis [0, 0.6, -0.8]
  joint @j3 revolute coord 0 scale -1.5 offset 0.3 axis [1, 0, 0]
  joint @j4 revolute coord 2 axis [0, 0, 1]
  frame @base
  frame @fj1 : @base
  frame @l1 : @fj1 via @j1
  frame @fj2 : @l1
  frame @l2 : @fj2 via @j2
  frame @fj3 : @l2
  frame @l3 : @fj3 via @j3
  frame @tool : @l3
  frame @fj4 : @l1
  frame @side : @fj4 via @j4

  func @kin(%q: jstate<3>, %qd: jstate<3>, %qdd: jstate<3>) -> (T: pose<@tool wrt @base>, J: jac<2, @tool wrt @base>, Tr: pose<@base wrt @tool>, Jr: jac<2, @base wrt @tool>, L2: pose<@l2 wrt @base>, v: twist<@l2 wrt @base>, a: accel<@l2 wrt @base>, S: pose<@side wrt @tool>, Js: jac<3, @side wrt @tool in @base>) {
    %C1 = const [0, -1, 0, 0.1, 1, 0, 0, 0.2, 0, 0, 1, 0.5] : pose<@fj1 wrt @base>
    %J1 = pose.joint @j1, %q : pose<@l1 wrt @fj1>
    %C2 = const [0, 0, 1, 1, 0, 1, 0, 0, -1, 0, 0, 0.3] : pose<@fj2 wrt @l1>
    %J2 = pose.joint @j2, %q : pose<@l2 wrt @fj2>
    %J2i = pose.joint @j2, %q : pose<@fj2 wrt @l2>
    %C3 = const [1, 0, 0, 0.25, 0, 0.8, -0.6, 0, 0, 0.6, 0.8, -0.1] : pose<@fj3 wrt @l2>
    %J3 = pose.joint @j3, %q : pose<@l3 wrt @fj3>
    %C4 = const [1, 0, 0, 0, 0, 1, 0, 0.2, 0, 0, 1, 0.1] : pose<@tool wrt @l3>
    %C5 = const [0.8, 0, 0.6, -0.4, 0, 1, 0, 0.3, -0.6, 0, 0.8, 0.2] : pose<@fj4 wrt @l1>
    %J4 = pose.joint @j4, %q : pose<@side wrt @fj4>
    %l1_base = pose.compose %J1, %C1 : pose<@l1 wrt @base>
    %fj2_base = pose.compose %C2, %l1_base : pose<@fj2 wrt @base>
    %l2_base = pose.compose %J2, %fj2_base : pose<@l2 wrt @base>
    %fj3_base = pose.compose %C3, %l2_base : pose<@fj3 wrt @base>
    %l3_base = pose.compose %J3, %fj3_base : pose<@l3 wrt @base>
    %T = pose.compose %C4, %l3_base : pose<@tool wrt @base>
    %Tinv = pose.inverse %T : pose<@base wrt @tool>
    %col1 = jac.col @j1, 1, %C1, %T : twist<@tool wrt @base>
    %col2 = jac.col @j2, 1, %fj2_base, %T : twist<@tool wrt @base>
    %col3 = jac.col @j3, 1, %fj3_base, %T : twist<@tool wrt @base>
    %col13 = twist.sum %col1, %col3 : twist<@tool wrt @base>
    %J = jac.make %col13, %col2 : jac<2, @tool wrt @base>
    %fj1_tool = pose.compose %C1, %Tinv : pose<@fj1 wrt @tool>
    %fj2_tool = pose.compose %fj2_base, %Tinv : pose<@fj2 wrt @tool>
    %fj3_tool = pose.compose %fj3_base, %Tinv : pose<@fj3 wrt @tool>
    %r1 = jac.col @j1, -1, %fj1_tool, %Tinv : twist<@base wrt @tool>
    %r2 = jac.col @j2, -1, %fj2_tool, %Tinv : twist<@base wrt @tool>
    %r3 = jac.col @j3, -1, %fj3_tool, %Tinv : twist<@base wrt @tool>
    %r13 = twist.sum %r1, %r3 : twist<@base wrt @tool>
    %Jr = jac.make %r13, %r2 : jac<2, @base wrt @tool>
    %v1 = twist.joint @j1, %qd : twist<@l1 wrt @fj1 at @l1 in @l1>
    %l1_fj2 = pose.inverse %C2 : pose<@l1 wrt @fj2>
    %v1t = twist.transport %l1_fj2, %v1 : twist<@fj2 wrt @base at @fj2 in @fj2>
    %v1tt = twist.transport %J2i, %v1t : twist<@fj2 wrt @base at @l2 in @l2>
    %vj2 = twist.joint @j2, %qd : twist<@l2 wrt @fj2 at @l2 in @l2>
    %v2 = twist.add %vj2, %v1tt : twist<@l2 wrt @base at @l2 in @l2>
    %v = twist.rotate %l2_base, %v2 : twist<@l2 wrt @base>
    %a1 = accel.joint @j1, %qdd : accel<@l1 wrt @fj1 at @l1 in @l1>
    %a1t = accel.transport %l1_fj2, %a1, %v1 : accel<@fj2 wrt @base at @fj2 in @fj2>
    %a1tt = accel.transport %J2i, %a1t, %v1t : accel<@fj2 wrt @base at @l2 in @l2>
    %aj2 = accel.joint @j2, %qdd : accel<@l2 wrt @fj2 at @l2 in @l2>
    %a2 = accel.add %aj2, %a1tt, %vj2, %v1tt : accel<@l2 wrt @base at @l2 in @l2>
    %a = accel.rotate %l2_base, %a2 : accel<@l2 wrt @base>
    %side_l1 = pose.compose %J4, %C5 : pose<@side wrt @l1>
    %side_base = pose.compose %side_l1, %l1_base : pose<@side wrt @base>
    %S = pose.compose %side_base, %Tinv : pose<@side wrt @tool>
    %fj4_base = pose.compose %C5, %l1_base : pose<@fj4 wrt @base>
    %s2 = jac.col @j2, -1, %fj2_base, %side_base : twist<@side wrt @tool at @side in @base>
    %s3 = jac.col @j3, -1, %fj3_base, %side_base : twist<@side wrt @tool at @side in @base>
    %s4 = jac.col @j4, 1, %fj4_base, %side_base : twist<@side wrt @tool at @side in @base>
    %Js = jac.make %s3, %s2, %s4 : jac<3, @side wrt @tool in @base>
    return %T, %J, %Tinv, %Jr, %l2_base, %v, %a, %S, %Js
  }
})";

Vector3d vee(const Matrix3d &W) {
  return Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
}

struct Kin {
  std::unique_ptr<TestModule> T;
  const Function *F = nullptr;
  Kin() {
    T = parseIR(Chain);
    if (T->M)
      F = T->M->Functions[0].get();
  }
  std::vector<RtValue>
  at(const Eigen::VectorXd &Q,
     const Eigen::VectorXd &Qd = Eigen::VectorXd::Zero(3),
     const Eigen::VectorXd &Qdd = Eigen::VectorXd::Zero(3)) {
    return evaluate(*T->M, *F, {Q, Qd, Qdd});
  }
};

/// d/dt of pose H(q + t dq) at t = 0 as a twist [omega; pdot] in the
/// reference frame of H.
Eigen::Matrix<double, 6, 1> poseRate(Kin &K, unsigned Out,
                                     const Eigen::VectorXd &Q,
                                     const Eigen::VectorXd &Dq) {
  const double H = 1e-6;
  RtValue P = K.at(Q + H * Dq)[Out], M = K.at(Q - H * Dq)[Out],
          C = K.at(Q)[Out];
  Matrix3d Rd = (P.topLeftCorner<3, 3>() - M.topLeftCorner<3, 3>()) / (2 * H);
  Matrix3d R = C.topLeftCorner<3, 3>();
  Eigen::Matrix<double, 6, 1> Tw;
  Tw << vee(Rd * R.transpose()),
      (P.block<3, 1>(0, 3) - M.block<3, 1>(0, 3)) / (2 * H);
  return Tw;
}

} // namespace

TEST(IR, ChainVerifies) {
  Kin K;
  ASSERT_TRUE(K.T->M) << K.T->Errors;
}

TEST(Semantics, JointPoseMatchesAngleAxis) {
  Kin K;
  ASSERT_TRUE(K.T->M) << K.T->Errors;
  Evaluator E(*K.T->M);
  const Function &F = *K.F;
  // %J1 (revolute about a skew axis) and %J3 (mimic: -1.5 q0 + 0.3 about x).
  Eigen::VectorXd Q(3);
  Q << 0.7, -0.2, 1.1;
  std::vector<const RtValue *> In;
  RtValue QV = Q;
  In.push_back(&QV);
  for (const auto &O : F.Body) {
    if (O->Kind != OpKind::PoseJoint)
      continue;
    RtValue R;
    E.evalOp(*O, In, R);
    const Joint &J = K.T->M->Joints[K.T->M->findJoint(O->Sym)];
    Vector3d A(J.Axis[0], J.Axis[1], J.Axis[2]);
    double Qj = J.Scale * Q(J.Coord) + J.Offset;
    Eigen::Matrix4d Want = Eigen::Matrix4d::Identity();
    if (J.Kind == JointKind::Revolute)
      Want.topLeftCorner<3, 3>() = Eigen::AngleAxisd(Qj, A).toRotationMatrix();
    else
      Want.block<3, 1>(0, 3) = A * Qj;
    bool Inverse = K.T->M->str(O->getType().Target).rfind("fj", 0) == 0;
    if (Inverse)
      Want = Eigen::Matrix4d(Want.inverse());
    EXPECT_LT((R - Want).cwiseAbs().maxCoeff(), 1e-14) << K.T->M->str(O->Sym);
  }
}

TEST(Semantics, JacobiansMatchFiniteDifferences) {
  Kin K;
  ASSERT_TRUE(K.T->M) << K.T->Errors;
  std::mt19937_64 G(3);
  std::uniform_real_distribution<double> U(-2, 2);
  for (int S = 0; S < 20; ++S) {
    Eigen::VectorXd Q(3);
    Q << U(G), U(G), U(G);
    auto Out = K.at(Q);
    // Outputs: 0 T, 1 J, 2 Tr, 3 Jr, 7 S (side wrt tool), 8 Js (in base).
    struct Case {
      unsigned Pose, Jac;
      std::vector<unsigned> Coords;
    } Cases[] = {{0, 1, {0, 1}}, {2, 3, {0, 1}}};
    for (const Case &C : Cases)
      for (unsigned Col = 0; Col < C.Coords.size(); ++Col) {
        Eigen::VectorXd Dq = Eigen::VectorXd::Zero(3);
        Dq(C.Coords[Col]) = 1;
        auto Fd = poseRate(K, C.Pose, Q, Dq);
        EXPECT_LT((Out[C.Jac].col(Col) - Fd).cwiseAbs().maxCoeff(), 1e-7)
            << "jac output " << C.Jac << " column " << Col;
      }
    // Js: side wrt tool, in base coordinates: rotate the FD twist (in tool
    // coordinates) into base with base_R_tool.
    Matrix3d BaseRTool = Out[0].topLeftCorner<3, 3>();
    for (unsigned Col = 0; Col < 3; ++Col) {
      Eigen::VectorXd Dq = Eigen::VectorXd::Zero(3);
      Dq(Col) = 1;
      auto Fd = poseRate(K, 7, Q, Dq);
      Eigen::Matrix<double, 6, 1> InBase;
      InBase << BaseRTool * Fd.head<3>(), BaseRTool * Fd.tail<3>();
      EXPECT_LT((Out[8].col(Col) - InBase).cwiseAbs().maxCoeff(), 1e-7)
          << "side column " << Col;
    }
  }
}

TEST(Semantics, TwistAndAccelerationMatchFiniteDifferences) {
  Kin K;
  ASSERT_TRUE(K.T->M) << K.T->Errors;
  std::mt19937_64 G(5);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  for (int S = 0; S < 20; ++S) {
    Eigen::VectorXd Q(3), Qd(3), Qdd(3);
    Q << U(G), U(G), U(G);
    Qd << U(G), U(G), U(G);
    Qdd << U(G), U(G), U(G);
    auto Out = K.at(Q, Qd, Qdd);
    // Twist of l2 wrt base (output 5) is d/dt pose(l2 wrt base).
    auto Fd = poseRate(K, 4, Q, Qd);
    EXPECT_LT((Out[5] - Fd).cwiseAbs().maxCoeff(), 1e-7);
    // Acceleration: derivative of the twist along q(t) = q + qd t + qdd t^2/2.
    const double H = 1e-5;
    auto Tw = [&](double T) {
      Eigen::VectorXd Qt = Q + Qd * T + Qdd * (T * T / 2);
      Eigen::VectorXd Qdt = Qd + Qdd * T;
      return Eigen::Matrix<double, 6, 1>(K.at(Qt, Qdt)[5]);
    };
    Eigen::Matrix<double, 6, 1> Acc = (Tw(H) - Tw(-H)) / (2 * H);
    EXPECT_LT((Out[6] - Acc).cwiseAbs().maxCoeff(), 1e-6);
  }
}

// One body (m 2.5, centre of mass c, inertia Ic about it) moved by @j.
const char *Body = R"(module @body {
  joint @j revolute coord 0 axis [0, 0.6, 0.8]
  frame @w
  frame @b : @w
  frame @c : @b via @j
  func @f(%T: pose<@c wrt @b>, %v: twist<@c wrt @w in @c>, %a: accel<@c wrt @w in @c>) -> (n: vec3, f: vec3, nt: vec3, ft: vec3, tau: f64, pn: vec3, pf: vec3, qn: vec3, qf: vec3) {
    %I = const [2.5, 0.25, -0.5, 0.75, 0.45, 0.07, -0.11, 0.67, 0.13, 0.39] : inertia<@c>
    %F = force.inertial %I, %a, %v : force<@c>
    %n = force.ang %F : vec3
    %f = force.lin %F : vec3
    %Ft = force.transport %T, %F : force<@b>
    %nt = force.ang %Ft : vec3
    %ft = force.lin %Ft : vec3
    %tau = force.joint @j, %F : f64
    %It = inertia.transport %T, %I : inertia<@c at @b in @b>
    %vt = twist.transport %T, %v : twist<@c wrt @w at @b in @b>
    %P = inertia.apply %It, %vt : force<@b>
    %pn = force.ang %P : vec3
    %pf = force.lin %P : vec3
    %H = inertia.apply %I, %v : force<@c>
    %Q = force.transport %T, %H : force<@b>
    %qn = force.ang %Q : vec3
    %qf = force.lin %Q : vec3
    return %n, %f, %nt, %ft, %tau, %pn, %pf, %qn, %qf
  }
})";

TEST(Semantics, DynamicsOpsMatchNewtonEuler) {
  auto T = parseIR(Body);
  ASSERT_TRUE(T->M) << T->Errors;
  const Function &F = *T->M->Functions[0];
  // The literal's body about c's origin, and about its centre of mass.
  const double M = 2.5;
  Vector3d C = Vector3d(0.25, -0.5, 0.75) / M;
  Matrix3d Io;
  Io << 0.45, 0.07, -0.11, 0.07, 0.67, 0.13, -0.11, 0.13, 0.39;
  Matrix3d Ic =
      Io - M * (C.squaredNorm() * Matrix3d::Identity() - C * C.transpose());
  std::mt19937_64 G(11);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  auto R3 = [&] { return Vector3d(U(G), U(G), U(G)); };
  for (int S = 0; S < 20; ++S) {
    Eigen::Matrix4d H = Eigen::Matrix4d::Identity();
    H.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(U(G) * 2, R3().normalized()).toRotationMatrix();
    H.block<3, 1>(0, 3) = R3();
    Vector3d W = R3(), V = R3(), Al = R3(), A = R3();
    Eigen::Matrix<double, 6, 1> Tw, Ac;
    Tw << W, V;
    Ac << Al, A;
    auto Out = evaluate(*T->M, F, {H, Tw, Ac});
    // Newton-Euler about the centre of mass, whose (classical) acceleration
    // is a + alpha x c + w x (w x c); the moment moved to c's origin.
    Vector3d Acom = A + Al.cross(C) + W.cross(W.cross(C));
    Vector3d Fn = M * Acom;
    Vector3d Nn = Ic * Al + W.cross(Ic * W) + C.cross(Fn);
    EXPECT_LT((Vector3d(Out[1]) - Fn).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((Vector3d(Out[0]) - Nn).cwiseAbs().maxCoeff(), 1e-12);
    // A force does the same work on a motion wherever both are taken.
    Eigen::Matrix<double, 6, 1> Fc, Ft, Vt;
    Fc << Out[0], Out[1];
    Ft << Out[2], Out[3];
    Matrix3d R = H.topLeftCorner<3, 3>();
    Vector3d P = H.block<3, 1>(0, 3);
    Vt << R * W, R * V + P.cross(R * W);
    EXPECT_NEAR(Ft.dot(Vt), Fc.dot(Tw), 1e-12 * (1 + std::abs(Fc.dot(Tw))));
    EXPECT_NEAR(Out[4](0, 0), Vector3d(0, 0.6, 0.8).dot(Vector3d(Out[0])),
                1e-14);
    // Momentum moved with the inertia is the momentum moved, and kinetic
    // energy does not depend on where it is computed.
    Eigen::Matrix<double, 6, 1> Pm, Qm;
    Pm << Out[5], Out[6];
    Qm << Out[7], Out[8];
    EXPECT_LT((Pm - Qm).cwiseAbs().maxCoeff(), 1e-12);
    double E = M * V.squaredNorm() + 2 * V.dot(W.cross(M * C)) + W.dot(Io * W);
    EXPECT_NEAR(Pm.dot(Vt), E, 1e-12 * (1 + E));
  }
}

TEST(Verifier, RejectsCompositionOfMismatchedFrames) {
  auto T = parseIR(R"(module @m {
  frame @a
  frame @b : @a
  frame @c : @a
  func @f(%x: pose<@b wrt @a>, %y: pose<@c wrt @a>) -> (r: pose<@b wrt @a>) {
    %z = pose.compose %x, %y : pose<@b wrt @a>
    return %z
  }
})");
  EXPECT_FALSE(T->M);
  EXPECT_NE(T->Errors.find("reference frame @a of the first is not the target "
                           "frame @c of the second"),
            std::string::npos)
      << T->Errors;
  EXPECT_NE(T->Errors.find("test.ilk:6:5:"), std::string::npos) << T->Errors;
}

TEST(Builder, OpsBuiltInMemoryVerifyAndPrint) {
  SourceMgr SM;
  DiagEngine D(SM);
  SymbolTable Syms;
  Module M(Syms);
  M.Name = Syms.intern("built");
  M.Frames.push_back({Syms.intern("a"), -1, -1, {}});
  M.Frames.push_back({Syms.intern("b"), 0, -1, {}});
  M.reindex();
  auto F = std::make_unique<Function>();
  F->Name = Syms.intern("f");
  Value *X = F->addArg(Syms.intern("x"), Type::f64());
  Value *C = F->append(makeConst(2.0, {}))->getResult();
  Value *S =
      F->append(makeOp(OpKind::Mul, Type::f64(), {X, C}, {}))->getResult();
  Type PT = Type::pose(Syms.intern("b"), Syms.intern("a"));
  Value *P = F->append(makeConst(PT, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 3}, {}))
                 ->getResult();
  F->Outputs.push_back({Syms.intern("s"), Type::f64(), {}});
  F->Outputs.push_back({Syms.intern("p"), PT, {}});
  F->append(makeOp(OpKind::Return, Type(), {S, P}, {}));
  M.Functions.push_back(std::move(F));
  EXPECT_TRUE(succeeded(verifyModule(M, D)));
  std::string Text = printModuleToString(M, SM);
  EXPECT_NE(Text.find("%1 = mul %x, %0 : f64"), std::string::npos) << Text;
  auto Back = parseIR(Text);
  ASSERT_TRUE(Back->M) << Back->Errors;
  EXPECT_EQ(printIR(*Back), Text);

  // A use before its definition is reported.
  auto &Body = M.Functions[0]->Body;
  std::swap(Body[0], Body[1]);
  std::ostringstream Errs;
  D.setOutput(&Errs);
  EXPECT_TRUE(failed(verifyModule(M, D)));
  EXPECT_NE(Errs.str().find("is not defined before its use"),
            std::string::npos);
}

// Every op of the table is documented and round-trips: an op added to
// Ops.def without a LangRef entry or a roundtrip.ilk case fails here.
TEST(Ops, EveryMnemonicIsDocumentedAndRoundTripped) {
  auto Read = [](const std::string &Rel) {
    std::ifstream In(std::string(ILK_SOURCE_DIR) + "/" + Rel);
    EXPECT_TRUE(In.good()) << Rel;
    std::stringstream SS;
    SS << In.rdbuf();
    return SS.str();
  };
  const std::string LangRef = Read("docs/LangRef.md");
  const std::string RoundTrip = Read("test/lit/IR/roundtrip.ilk");
  // A mnemonic appears as `mnemonic` in the docs and as an op in the test
  // (followed by a space or a newline: "const" must not match "const.x").
  auto InText = [](const std::string &Text, const std::string &M) {
    for (size_t P = Text.find(M); P != std::string::npos;
         P = Text.find(M, P + 1)) {
      bool Start = P == 0 || !(std::isalnum((unsigned char)Text[P - 1]) ||
                               Text[P - 1] == '.' || Text[P - 1] == '_');
      size_t E = P + M.size();
      bool End = E == Text.size() || Text[E] == ' ' || Text[E] == '\n' ||
                 Text[E] == '`';
      if (Start && End)
        return true;
    }
    return false;
  };
  unsigned N = 0;
#define ILK_OP(Enum, Mnemonic, Signature, Operands, Result, Props)             \
  ++N;                                                                         \
  EXPECT_TRUE(InText(LangRef, Mnemonic))                                       \
      << "'" << Mnemonic << "' is not described in docs/LangRef.md";           \
  EXPECT_TRUE(InText(RoundTrip, Mnemonic))                                     \
      << "'" << Mnemonic << "' has no case in test/lit/IR/roundtrip.ilk";
#include "ilk/IR/Ops.def"
  EXPECT_GT(N, 30u);
}

// The typing columns of Ops.def agree with the signature: one kind letter per
// value operand ('v'), one for all of them when variadic ('V'), and only
// letters the verifier knows.
TEST(Ops, TypingColumnsMatchTheSignature) {
  for (unsigned K = 0; K < getNumOpKinds(); ++K) {
    const OpInfo &Info = getOpInfo(OpKind(K));
    std::string Sig = Info.Signature, Ops = Info.Operands;
    size_t Values = std::count(Sig.begin(), Sig.end(), 'v');
    bool Variadic = Sig.find('V') != std::string::npos;
    EXPECT_EQ(Ops.size(), Variadic ? 1 : Values) << Info.Mnemonic;
    for (char L : Ops)
      EXPECT_TRUE(getKindOfLetter(L) || (L == '.' && Variadic))
          << Info.Mnemonic << ": operand letter '" << L << "'";
    bool Terminator = Info.Props & OpProp::Terminator;
    EXPECT_TRUE(getKindOfLetter(Info.Result) ||
                Info.Result == (Terminator ? '-' : '.'))
        << Info.Mnemonic << ": result letter '" << Info.Result << "'";
  }
}

// The classifying properties replace hand-kept op lists (issue 32): each is
// consistent with the op's typing, so a new op that gets one wrong fails
// here rather than in a back end.
/// Which group of OpCases.h lists \p K: 'M' move, 'G' geometric, 'I' IK,
/// '-' none.
static char caseGroup(OpKind K) {
  switch (K) {
  ILK_MOVE_OP_CASES:
    return 'M';
  ILK_GEOMETRIC_OP_CASES:
    return 'G';
  ILK_IK_OP_CASES:
    return 'I';
  default:
    return '-';
  }
}

// The case groups of exhaustive switches list exactly the ops of their
// property: an op added to Ops.def with one is missing nowhere.
TEST(Ops, CaseGroupsMatchTheProperties) {
  for (unsigned K = 0; K < getNumOpKinds(); ++K) {
    const OpKind Op = OpKind(K);
    const char G = caseGroup(Op);
    const char *Name = getOpInfo(Op).Mnemonic;
    EXPECT_EQ(G == 'M', hasProp(Op, OpProp::Move)) << Name;
    EXPECT_EQ(G == 'G', hasProp(Op, OpProp::Geometric)) << Name;
    EXPECT_EQ(G == 'I', hasProp(Op, OpProp::Iterative)) << Name;
  }
}

TEST(Ops, ClassifyingPropertiesMatchTheTyping) {
  for (unsigned K = 0; K < getNumOpKinds(); ++K) {
    const OpInfo &Info = getOpInfo(OpKind(K));
    std::string Ops = Info.Operands, Sig = Info.Signature;
    bool Variadic = Sig.find('V') != std::string::npos;
    auto Has = [&](OpProp P) { return (Info.Props & P) != 0; };
    if (Has(OpProp::Builds)) {
      // Builds an aggregate from parts: a Move with an aggregate result.
      EXPECT_TRUE(Has(OpProp::Move)) << Info.Mnemonic;
      EXPECT_NE(Info.Result, 'f') << Info.Mnemonic;
    } else if (Has(OpProp::Move)) {
      // Takes an aggregate apart: one aggregate operand.
      EXPECT_FALSE(Variadic) << Info.Mnemonic;
      EXPECT_EQ(Ops.size(), 1u) << Info.Mnemonic;
      EXPECT_NE(Ops[0], 'f') << Info.Mnemonic;
    }
    if (Has(OpProp::Arith)) {
      EXPECT_EQ(Info.Result, 'f') << Info.Mnemonic;
      EXPECT_EQ(Ops.find_first_not_of('f'), std::string::npos) << Info.Mnemonic;
      EXPECT_FALSE(Has(OpProp::Move) || Has(OpProp::Geometric))
          << Info.Mnemonic;
    }
    // Every op but the terminator is pure; no op is both a move and
    // geometry, or geometry and an IK loop.
    EXPECT_EQ(Has(OpProp::Pure), !Has(OpProp::Terminator)) << Info.Mnemonic;
    EXPECT_FALSE(Has(OpProp::Move) && Has(OpProp::Geometric)) << Info.Mnemonic;
    EXPECT_FALSE(Has(OpProp::Geometric) && Has(OpProp::Iterative))
        << Info.Mnemonic;
  }
}

// What the joint limits bound (getValueRange, which picks the runtime's small
// sines and cosines): a coordinate through its joint's scale and offset, the
// intersection of two joints' limits on one coordinate, sums, differences
// and products; a coordinate without limits, a product with an unbounded
// factor, another argument than the positions and a division are unbounded.
TEST(IR, ValueRangesFollowTheLimits) {
  auto T = parseIR(
      "module @r {\n"
      "  joint @a revolute coord 0 scale 2 offset 1 axis [0, 0, 1] "
      "limits [-3, 5]\n"
      "  joint @b revolute coord 1 axis [0, 0, 1] limits [-1, 4]\n"
      "  joint @m revolute coord 1 scale -1 axis [0, 0, 1] limits [-2, 3]\n"
      "  joint @c revolute coord 2 axis [0, 0, 1]\n"
      "  frame @f0\n  frame @f1 : @f0 via @a\n  frame @f2 : @f1 via @b\n"
      "  frame @f3 : @f2 via @m\n  frame @f4 : @f3 via @c\n"
      "  func @f(%q: jstate<3>, %v: jstate<3>) -> (r: f64) {\n"
      "    %a = jstate.get %q, 0 : f64\n"
      "    %b = jstate.get %q, 1 : f64\n"
      "    %c = jstate.get %q, 2 : f64\n"
      "    %v0 = jstate.get %v, 0 : f64\n"
      "    %k = const -0.5 : f64\n"
      "    %sum = add %a, %b : f64\n"
      "    %diff = sub %a, %b : f64\n"
      "    %prod = mul %k, %diff : f64\n"
      "    %neg = neg %a : f64\n"
      "    %cb = mul %c, %k : f64\n"
      "    %quo = div %a, %b : f64\n"
      "    return %a\n  }\n}\n");
  ASSERT_TRUE(T->M) << T->Errors;
  const Function &F = *T->M->Functions[0];
  auto R = [&](const char *Name) {
    for (const auto &O : F.Body)
      if (O->hasResult() && O->Result.Name && T->M->str(O->Result.Name) == Name)
        return getValueRange(*T->M, O->Result);
    ADD_FAILURE() << Name;
    return Range();
  };
  auto Is = [](Range X, double Lo, double Hi) {
    return X.Lo == Lo && X.Hi == Hi;
  };
  EXPECT_TRUE(Is(R("a"), -2, 2)); // 2 q + 1 in [-3, 5]
  EXPECT_TRUE(Is(R("b"), -1, 2)); // [-1, 4] and -q in [-2, 3]
  EXPECT_TRUE(Is(R("sum"), -3, 4));
  EXPECT_TRUE(Is(R("diff"), -4, 3));
  EXPECT_TRUE(Is(R("prod"), -1.5, 2));
  EXPECT_TRUE(Is(R("neg"), -2, 2));
  EXPECT_TRUE(R("prod").within(2) && !R("sum").within(3.5));
  for (const char *U : {"c", "cb", "v0", "quo"})
    EXPECT_TRUE(Is(R(U), -INFINITY, INFINITY)) << U;
}
