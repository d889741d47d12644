//===- MjcfMujocoTest.cpp - Generated code for MJCF robots vs MuJoCo ------===//
//
// For every MJCF model (ours under examples/mjcf, the Menagerie ones of
// ../shared/data/mjcf; unittests/CMakeLists.txt lists them), ilkc generates
// a package at build time with the pose and Jacobian of every named body
// and site wrt the world (wrt the base body for a floating base). This test
// loads the same file in MuJoCo 2.2.2 (mesh geoms and assets stripped, see
// stripForMuJoCo) and, at 1000 random configurations within the joint
// ranges, compares the generated code with mj_kinematics (xpos, xmat,
// site_xpos, site_xmat) and with mj_jacBody / mj_jacSite: max error 1e-12.
//
// MuJoCo's Jacobians are world-aligned, about the body or site origin, with
// a column per degree of freedom; ILK's "A wrt B" Jacobian has rows
// [angular; linear] in B coordinates and a column per coordinate on the
// path. With a floating base, frames are compared twice: wrt the base (the
// free joint's columns left out, MuJoCo's world-aligned columns rotated into
// the base frame) and wrt the world, where the generated code takes the base
// pose (MuJoCo's free-joint qpos) and its Jacobian has the base's six columns
// first, per component of the base's body twist [w_b; v_b]. MuJoCo's free
// joint velocity is [v_w; w_b], v_w = R_b v_b: ILK's w_b columns are MuJoCo's
// last three free-joint columns and its v_b columns MuJoCo's first three
// times R_b.
//
//===----------------------------------------------------------------------===//
#include <mujoco/mujoco.h>
#include <tinyxml.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>

#include "MjcfRobots.inc"
#include "MujocoLoad.h"

namespace {

struct Reference {
  explicit Reference(const std::string &Path)
      : M(ilk::loadStripped(Path, Err)) {
    if (M)
      D = mj_makeData(M);
    Floating = M && M->njnt > 0 && M->jnt_type[0] == mjJNT_FREE;
  }
  ~Reference() {
    if (D)
      mj_deleteData(D);
    if (M)
      mj_deleteModel(M);
  }

  /// MuJoCo's non-free joints, which ILK numbers in the same order.
  std::vector<int> coordJoints() const {
    std::vector<int> Out;
    for (int J = 0; J < M->njnt; ++J)
      if (M->jnt_type[J] != mjJNT_FREE)
        Out.push_back(J);
    return Out;
  }

  /// Compares solver \p Fn (pose and Jacobian of frame \p Name wrt world or
  /// base) with MuJoCo.
  template <class Mc, class Js, class Jac>
  void check(void (*Fn)(const Mc &, const Js &, ilk::pose_t &, Jac &),
             const char *const *JointNames, unsigned Dofs, const char *Name) {
    compare<Js>(
        [Fn](const Js &Q, const ilk::pose_t &, ilk::pose_t &T,
             Eigen::MatrixXd &J) {
          const Mc C;
          Jac Jg;
          Fn(C, Q, T, Jg);
          J = Jg;
        },
        true, false, JointNames, Dofs, Name);
  }
  /// The same wrt the world with a floating base: the solver takes the
  /// base pose.
  template <class Mc, class Js, class Jac>
  void checkWorld(void (*Fn)(const Mc &, const Js &, const ilk::pose_t &,
                             ilk::pose_t &, Jac &),
                  const char *const *JointNames, unsigned Dofs,
                  const char *Name) {
    ASSERT_TRUE(Floating);
    compare<Js>(
        [Fn](const Js &Q, const ilk::pose_t &Base, ilk::pose_t &T,
             Eigen::MatrixXd &J) {
          const Mc C;
          Jac Jg;
          Fn(C, Q, Base, T, Jg);
          J = Jg;
        },
        true, true, JointNames, Dofs, Name);
  }
  /// The same for a frame fixed to the world or base: its pose only.
  template <class Mc, class Js>
  void checkPose(void (*Fn)(const Mc &, const Js &, ilk::pose_t &),
                 const char *const *JointNames, unsigned Dofs,
                 const char *Name) {
    compare<Js>(
        [Fn](const Js &Q, const ilk::pose_t &, ilk::pose_t &T,
             Eigen::MatrixXd &) {
          const Mc C;
          Fn(C, Q, T);
        },
        false, false, JointNames, Dofs, Name);
  }

  template <class Js, class Solver>
  void compare(Solver Call, bool WithJac, bool WrtWorld,
               const char *const *JointNames, unsigned Dofs, const char *Name) {
    SCOPED_TRACE(Name);
    int Body = mj_name2id(M, mjOBJ_BODY, Name);
    int Site = Body < 0 ? mj_name2id(M, mjOBJ_SITE, Name) : -1;
    ASSERT_TRUE(Body >= 0 || Site >= 0) << "MuJoCo has no body or site";
    std::vector<int> Coords = coordJoints();
    ASSERT_EQ(Coords.size(), Dofs);
    for (unsigned I = 0; I < Dofs; ++I) {
      const char *N = mj_id2name(M, mjOBJ_JOINT, Coords[I]);
      if (N) { // ILK names MuJoCo's unnamed joints
        ASSERT_STREQ(N, JointNames[I]) << "coordinate " << I;
      }
    }
    // The coordinates on the path from the world, ascending: ILK's columns.
    std::vector<unsigned> Cols;
    for (int B = Body >= 0 ? Body : M->site_bodyid[Site]; B > 0;
         B = M->body_parentid[B])
      for (int J = M->body_jntadr[B];
           J >= 0 && J < M->body_jntadr[B] + M->body_jntnum[B]; ++J)
        if (M->jnt_type[J] != mjJNT_FREE)
          Cols.push_back(unsigned(std::find(Coords.begin(), Coords.end(), J) -
                                  Coords.begin()));
    std::sort(Cols.begin(), Cols.end());
    ASSERT_EQ(WithJac, WrtWorld || !Cols.empty())
        << "FIXED in unittests/CMakeLists.txt";
    std::mt19937_64 G(2022);
    std::uniform_real_distribution<double> U(-1, 1);
    double WorstPose = 0, WorstJac = 0;
    std::vector<double> Jp(3 * M->nv), Jr(3 * M->nv);
    for (int S = 0; S < 1000; ++S) {
      Js Q;
      for (unsigned I = 0; I < Dofs; ++I) {
        int J = Coords[I];
        double Lo = -M_PI, Hi = M_PI;
        if (M->jnt_type[J] == mjJNT_SLIDE)
          Lo = -0.5, Hi = 0.5;
        if (M->jnt_limited[J])
          Lo = M->jnt_range[2 * J], Hi = M->jnt_range[2 * J + 1];
        Q(I) = Lo + (Hi - Lo) * (U(G) + 1) / 2;
        D->qpos[M->jnt_qposadr[J]] = Q(I);
      }
      if (Floating) {
        double *Free = D->qpos + M->jnt_qposadr[0];
        for (int K = 0; K < 7; ++K)
          Free[K] = U(G);
        mju_normalize4(Free + 3);
      }
      mj_kinematics(M, D);
      mj_comPos(M, D);
      // The base pose from the free joint's qpos [x y z qw qx qy qz].
      ilk::pose_t BasePose = ilk::pose_t::Identity();
      if (Floating) {
        const double *Free = D->qpos + M->jnt_qposadr[0];
        Eigen::Quaterniond Qb(Free[3], Free[4], Free[5], Free[6]);
        BasePose.block<3, 3>(0, 0) = Qb.toRotationMatrix();
        BasePose.block<3, 1>(0, 3) = Eigen::Vector3d(Free[0], Free[1], Free[2]);
      }
      ilk::pose_t T;
      Eigen::MatrixXd Jg;
      Call(Q, BasePose, T, Jg);
      const double *P =
          Body >= 0 ? D->xpos + 3 * Body : D->site_xpos + 3 * Site;
      const double *X =
          Body >= 0 ? D->xmat + 9 * Body : D->site_xmat + 9 * Site;
      if (Body >= 0)
        mj_jacBody(M, D, Jp.data(), Jr.data(), Body);
      else
        mj_jacSite(M, D, Jp.data(), Jr.data(), Site);
      // World to reference: the base body's pose for a floating base.
      Eigen::Matrix3d Rb = Eigen::Matrix3d::Identity();
      Eigen::Vector3d Pb = Eigen::Vector3d::Zero();
      if (Floating && !WrtWorld) {
        int Base = M->jnt_bodyid[0];
        for (int R = 0; R < 3; ++R) {
          Pb(R) = D->xpos[3 * Base + R];
          for (int C = 0; C < 3; ++C)
            Rb(R, C) = D->xmat[9 * Base + 3 * R + C];
        }
      }
      Eigen::Matrix3d Xw;
      for (int R = 0; R < 3; ++R)
        for (int C = 0; C < 3; ++C)
          Xw(R, C) = X[3 * R + C];
      Eigen::Matrix3d Xr = Rb.transpose() * Xw;
      Eigen::Vector3d Pr =
          Rb.transpose() * (Eigen::Vector3d(P[0], P[1], P[2]) - Pb);
      for (int R = 0; R < 3; ++R) {
        for (int C = 0; C < 3; ++C)
          WorstPose = std::max(WorstPose, std::abs(T(R, C) - Xr(R, C)));
        WorstPose = std::max(WorstPose, std::abs(T(R, 3) - Pr(R)));
      }
      if (!WithJac)
        continue;
      size_t First = WrtWorld ? 6 : 0;
      ASSERT_EQ(size_t(Jg.cols()), First + Cols.size());
      // MuJoCo's column Dof as [angular; linear] in reference axes.
      auto Column = [&](int Dof) {
        Eigen::Matrix<double, 6, 1> C;
        for (int R = 0; R < 3; ++R) {
          C(R) = Jr[size_t(R * M->nv + Dof)];
          C(R + 3) = Jp[size_t(R * M->nv + Dof)];
        }
        C.head<3>() = Rb.transpose() * C.head<3>();
        C.tail<3>() = Rb.transpose() * C.tail<3>();
        return C;
      };
      Eigen::MatrixXd Want(6, Eigen::Index(First + Cols.size()));
      if (WrtWorld) {
        int Free = M->jnt_dofadr[0];
        for (int K = 0; K < 3; ++K)
          Want.col(K) = Column(Free + 3 + K);
        Eigen::MatrixXd Lin(6, 3);
        for (int K = 0; K < 3; ++K)
          Lin.col(K) = Column(Free + K);
        Want.middleCols(3, 3) = Lin * BasePose.block<3, 3>(0, 0);
      }
      for (size_t K = 0; K < Cols.size(); ++K)
        Want.col(Eigen::Index(First + K)) =
            Column(M->jnt_dofadr[Coords[Cols[K]]]);
      WorstJac = std::max(WorstJac, (Jg - Want).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(WorstPose, 1e-12);
    EXPECT_LT(WorstJac, 1e-12);
  }

  std::string Err;
  mjModel *M = nullptr;
  mjData *D = nullptr;
  bool Floating = false;
};

} // namespace

#define ILK_MJCF_TEST(Name, Path, Frames)                                      \
  TEST(MjcfMujoco, Name) {                                                     \
    Reference R(Path);                                                         \
    ASSERT_TRUE(R.M) << R.Err;                                                 \
    Frames                                                                     \
  }
#define ILK_MJCF_FRAME(NS, Fn, A)                                              \
  R.check(&NS::Fn, NS::joint_names, NS::dofs_count, A);
#define ILK_MJCF_WORLD(NS, Fn, A)                                              \
  R.checkWorld(&NS::Fn, NS::joint_names, NS::dofs_count, A);
#define ILK_MJCF_POSE(NS, Fn, A)                                               \
  R.checkPose(&NS::Fn, NS::joint_names, NS::dofs_count, A);
#include "MjcfTests.inc"
