//===- MjcfOrientationTest.cpp - MJCF orientations vs MuJoCo, at random ---===//
//
// A differential test of how ILK reads MJCF frames: random models (chains
// and branches of bodies with hinge and slide joints and sites) whose
// orientations use every kind (quat, axisangle, xyaxes, zaxis, euler), come
// from the element or from a default class (class, childclass), with both
// angle units and random eulerseq, and whose vectors are often near MuJoCo's
// thresholds (lengths around 1e-7, axes 1e-8 off z or -z). Each model is
// loaded by ILK (parseMJCF) and by MuJoCo 2.2.2 (mj_loadXML from memory):
// both must accept it or both refuse it, and when accepted every body frame
// (xpos, xmat), site frame (site_xpos, site_xmat), joint anchor and joint
// axis (xanchor, xaxis) at qpos = 0 must agree within 1e-12.
//
//===----------------------------------------------------------------------===//
#include "ilk/Parse/MJCF.h"
#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/SourceMgr.h"

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <sstream>

using namespace ilk;

namespace {

class ModelGen {
public:
  explicit ModelGen(uint64_t Seed) : R(Seed) {}

  std::string generate() {
    Degrees = coin(0.5);
    std::ostringstream OS;
    OS.precision(17);
    OS << "<mujoco model=\"m\">\n  <compiler angle=\""
       << (Degrees ? "degree" : "radian") << "\"";
    if (coin(0.5)) {
      std::string Seq;
      for (int I = 0; I < 3; ++I)
        Seq += "xyzXYZ"[pick(6)];
      OS << " eulerseq=\"" << Seq << "\"";
    }
    // Classes: a joint axis and a site orientation each, in a top-level
    // default that is sometimes named (then a nested class may be "main").
    Names = {"c0", "c1"};
    bool Named = coin(0.5);
    if (Named && coin(0.5))
      Names[1] = "main";
    OS << "/>\n  <default" << (Named ? " class=\"top\"" : "") << ">\n";
    if (Named)
      Names.push_back("top");
    for (int C = 0; C < 2; ++C)
      OS << "    <default class=\"" << Names[size_t(C)]
         << "\">\n      <joint axis=\"" << vec3() << "\"/>\n      <site "
         << orientation() << "/>\n"
         << "    </default>\n";
    OS << "  </default>\n  <worldbody>\n";
    int Bodies = 1 + pick(5);
    body(OS, 2, Bodies);
    OS << "  </worldbody>\n</mujoco>\n";
    return OS.str();
  }

private:
  std::mt19937_64 R;
  bool Degrees = false;
  int NextBody = 0, NextSite = 0, NextJoint = 0;
  std::vector<std::string> Names; ///< the classes elements may name

  const std::string &someClass() {
    return Names[size_t(pick(int(Names.size())))];
  }

  bool coin(double P) { return std::uniform_real_distribution<>(0, 1)(R) < P; }
  int pick(int N) { return std::uniform_int_distribution<>(0, N - 1)(R); }
  double gauss() { return std::normal_distribution<>(0, 1)(R); }

  /// A component: usually ordinary, often tiny around 1e-7, sometimes 0.
  double component() {
    static const double Tiny[] = {0,    1e-8,    -1e-8,  5e-8, 9e-8,
                                  1e-7, -1.1e-7, 1.5e-7, 2e-7, 1e-12};
    switch (pick(4)) {
    case 0:
      return Tiny[pick(10)];
    case 1:
      return double(pick(3)) - 1; // -1, 0, 1
    default:
      return gauss();
    }
  }

  std::string vec(int N, bool NearAxis = false) {
    std::ostringstream OS;
    OS.precision(17);
    int Axis = pick(3);
    double Sign = coin(0.5) ? 1 : -1;
    for (int I = 0; I < N; ++I) {
      double V = component();
      if (NearAxis && I < 3)
        V = I == Axis ? Sign * (coin(0.5) ? 1 : 3)
                      : (coin(0.5) ? 0 : (coin(0.5) ? 1e-8 : -2e-7));
      OS << (I ? " " : "") << V;
    }
    return OS.str();
  }
  std::string vec3() { return vec(3, coin(0.4)); }
  double angle() {
    return Degrees ? std::uniform_real_distribution<>(-360, 360)(R)
                   : std::uniform_real_distribution<>(-7, 7)(R);
  }

  std::string orientation() {
    std::ostringstream OS;
    OS.precision(17);
    switch (pick(6)) {
    case 0: { // quat: ILK refuses a zero one, MuJoCo takes the identity
      double Q[4];
      do
        for (double &X : Q)
          X = component();
      while (std::fabs(Q[0]) + std::fabs(Q[1]) + std::fabs(Q[2]) +
                 std::fabs(Q[3]) <
             1e-6);
      OS << "quat=\"" << Q[0] << " " << Q[1] << " " << Q[2] << " " << Q[3]
         << "\"";
      break;
    }
    case 1:
      OS << "axisangle=\"" << vec3() << " " << angle() << "\"";
      break;
    case 2:
      OS << "xyaxes=\"" << vec3() << " " << (coin(0.3) ? vec(3, true) : vec3())
         << "\"";
      break;
    case 3:
      OS << "zaxis=\"" << vec3() << "\"";
      break;
    case 4:
      OS << "euler=\"" << angle() << " " << angle() << " " << angle() << "\"";
      break;
    default:
      break; // none
    }
    return OS.str();
  }

  std::string pos() {
    std::ostringstream OS;
    OS.precision(17);
    OS << gauss() << " " << gauss() << " " << gauss();
    return OS.str();
  }

  void body(std::ostringstream &OS, int Indent, int &Left) {
    std::string In(size_t(Indent) * 2, ' ');
    --Left;
    OS << In << "<body name=\"b" << NextBody++ << "\" pos=\"" << pos() << "\" "
       << orientation();
    if (coin(0.3))
      OS << " childclass=\"" << someClass() << "\"";
    OS << ">\n";
    int Joints = pick(3); // 0 welds the body
    for (int J = 0; J < Joints; ++J) {
      OS << In << "  <joint name=\"j" << NextJoint++ << "\" type=\""
         << (coin(0.7) ? "hinge" : "slide") << "\"";
      if (coin(0.5))
        OS << " pos=\"" << pos() << "\"";
      if (coin(0.3))
        OS << " class=\"" << someClass() << "\"";
      else if (coin(0.8))
        OS << " axis=\"" << vec3() << "\"";
      OS << "/>\n";
    }
    OS << In << "  <geom size=\"0.1\"/>\n";
    for (int S = pick(3); S > 0; --S) {
      OS << In << "  <site name=\"s" << NextSite++ << "\" pos=\"" << pos()
         << "\"";
      if (coin(0.3))
        OS << " class=\"" << someClass() << "\"";
      else
        OS << " " << orientation();
      OS << "/>\n";
    }
    while (Left > 0 && coin(0.6))
      body(OS, Indent + 1, Left);
    OS << In << "</body>\n";
    if (Indent == 2)
      while (Left > 0)
        body(OS, Indent, Left);
  }
};

struct MuJoCo {
  mjModel *M = nullptr;
  mjData *D = nullptr;
  std::string Err;
  explicit MuJoCo(const std::string &Text) {
    auto VFS = std::make_unique<mjVFS>();
    mj_defaultVFS(VFS.get());
    if (mj_makeEmptyFileVFS(VFS.get(), "m.xml", int(Text.size())) != 0) {
      Err = "VFS";
      return;
    }
    std::memcpy(VFS->filedata[mj_findFileVFS(VFS.get(), "m.xml")], Text.data(),
                Text.size());
    char Buf[1000] = "";
    M = mj_loadXML("m.xml", VFS.get(), Buf, sizeof Buf);
    mj_deleteVFS(VFS.get());
    Err = Buf;
    if (!M)
      return;
    D = mj_makeData(M);
    mj_kinematics(M, D);
  }
  ~MuJoCo() {
    if (D)
      mj_deleteData(D);
    if (M)
      mj_deleteModel(M);
  }
};

using Mat4 = Eigen::Matrix4d;

Mat4 toMat(const RigidPose &P) {
  Mat4 T = Mat4::Identity();
  T.topLeftCorner<3, 3>() = P.R;
  T.topRightCorner<3, 1>() = P.P;
  return T;
}

/// Every link's pose in the world at q = 0.
std::vector<Mat4> linkPoses(const RobotModel &Model) {
  std::vector<Mat4> T(Model.Links.size(), Mat4::Identity());
  std::vector<int> Order = {0};
  for (size_t I = 0; I < Order.size(); ++I)
    for (int J : Model.Links[size_t(Order[I])].ChildJoints) {
      const ModelJoint &MJ = Model.Joints[size_t(J)];
      T[size_t(MJ.Child)] = T[size_t(MJ.Parent)] * toMat(MJ.Origin);
      Order.push_back(MJ.Child);
    }
  return T;
}

double diff(const Mat4 &T, const double *Pos, const double *Mat) {
  double E = 0;
  for (int I = 0; I < 3; ++I) {
    E = std::max(E, std::fabs(T(I, 3) - Pos[I]));
    for (int J = 0; J < 3; ++J)
      E = std::max(E, std::fabs(T(I, J) - Mat[3 * I + J]));
  }
  return E;
}

TEST(MjcfOrientation, RandomModelsAgreeWithMuJoCo) {
  // ILK_MJCF_MODELS=N runs a longer campaign.
  const char *Env = std::getenv("ILK_MJCF_MODELS");
  const int Models = Env ? std::atoi(Env) : 1000;
  constexpr double Tol = 1e-12;
  int Accepted = 0, Refused = 0;
  for (int K = 0; K < Models; ++K) {
    std::string Text = ModelGen(uint64_t(K) * 7919 + 1).generate();
    SCOPED_TRACE("model " + std::to_string(K) + ":\n" + Text);
    MuJoCo Ref(Text);
    SourceMgr SM;
    DiagEngine Diags(SM);
    std::string Errors;
    Diags.setHandler([&](const Diagnostic &D) { Errors += D.Message + "\n"; });
    uint32_t File = SM.addBuffer("m.xml", Text);
    // MuJoCo 2.2.2's rules: its vectors near unit length are divided too.
    MJCFOptions Rules;
    Rules.Compat = MJCFOptions::Rules::MuJoCo22;
    std::optional<RobotModel> Model =
        parseMJCF(SM, Diags, File, 0, std::string::npos, Rules);
    ASSERT_EQ(bool(Ref.M), bool(Model))
        << "MuJoCo: " << Ref.Err << "\nILK: " << Errors;
    if (!Model) {
      ++Refused;
      continue;
    }
    ++Accepted;
    std::vector<Mat4> T = linkPoses(*Model);
    for (int B = 1; B < Ref.M->nbody; ++B) {
      const char *Name = mj_id2name(Ref.M, mjOBJ_BODY, B);
      int L = Model->findLink(Name);
      ASSERT_GE(L, 0) << Name;
      EXPECT_LE(diff(T[size_t(L)], Ref.D->xpos + 3 * B, Ref.D->xmat + 9 * B),
                Tol)
          << "body " << Name;
    }
    int Sites = 0;
    for (size_t L = 0; L < Model->Links.size(); ++L)
      for (const UserFrame &F : Model->Links[L].Frames) {
        int S = mj_name2id(Ref.M, mjOBJ_SITE, F.Name.c_str());
        ASSERT_GE(S, 0) << F.Name;
        ++Sites;
        EXPECT_LE(diff(T[L] * toMat(F.Pose), Ref.D->site_xpos + 3 * S,
                       Ref.D->site_xmat + 9 * S),
                  Tol)
            << "site " << F.Name;
      }
    EXPECT_EQ(Sites, Ref.M->nsite);
    for (int J = 0; J < Ref.M->njnt; ++J) {
      const char *Name = mj_id2name(Ref.M, mjOBJ_JOINT, J);
      int MJ = Model->findJoint(Name);
      ASSERT_GE(MJ, 0) << Name;
      const ModelJoint &Jt = Model->Joints[size_t(MJ)];
      Mat4 F = T[size_t(Jt.Parent)] * toMat(Jt.Origin);
      Eigen::Vector3d Axis = F.topLeftCorner<3, 3>() * Jt.Axis;
      for (int I = 0; I < 3; ++I) {
        EXPECT_NEAR(Axis[I], Ref.D->xaxis[3 * J + I], Tol) << "joint " << Name;
        // A slide's anchor does not move it: ILK need not put its frame there.
        if (Ref.M->jnt_type[J] == mjJNT_HINGE) {
          EXPECT_NEAR(F(I, 3), Ref.D->xanchor[3 * J + I], Tol)
              << "joint " << Name;
        }
      }
    }
    if (HasFatalFailure() || HasFailure())
      return;
  }
  // Both outcomes must be well represented for the test to mean anything.
  EXPECT_GT(Accepted, Models / 3);
  EXPECT_GT(Refused, Models / 20);
  std::printf("MJCF orientations: %d models agree with MuJoCo (%d accepted, "
              "%d refused by both)\n",
              Models, Accepted, Refused);
}

} // namespace
