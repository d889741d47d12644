//===- UrdfKdlTest.cpp - Generated code for URDF robots vs Orocos KDL -----===//
//
// For every URDF of ../shared/data (unittests/CMakeLists.txt lists them with
// their frame pairs: base to tip, tip to base, across branches, between
// mimic-coupled fingers), ilkc generates a package at build time; this test
// calls its solvers (pose and Jacobian of A wrt B) at 1000 random
// configurations within the joint limits and compares them with KDL on the
// tree built from urdfdom's reading of the same file (test/support/KdlUrdf.h),
// mimic couplings applied to KDL's joint vector: max error < 1e-9.
//
//===----------------------------------------------------------------------===//
#include "KdlUrdf.h"

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <urdf_parser/urdf_parser.h>

#include <gtest/gtest.h>
#include <map>
#include <random>

#include "UrdfRobots.inc"

namespace {

/// One URDF read by urdfdom, as KDL sees it.
struct Reference {
  explicit Reference(const std::string &Path) {
    U = urdf::parseURDFFile(Path);
    Ok = U && ilk::buildKdlTree(*U, Tree, Err);
    if (!U)
      Err = "urdfdom cannot read " + Path;
  }

  /// Compares solver \p Fn (pose and Jacobian of \p A wrt \p B) with KDL.
  template <class Mc, class Js, class Jac>
  void check(void (*Fn)(const Mc &, const Js &, ilk::pose_t &, Jac &),
             const char *const *JointNames, unsigned Dofs, const char *A,
             const char *B) {
    SCOPED_TRACE(std::string(A) + " wrt " + B);
    KDL::Chain Chain;
    ASSERT_TRUE(Tree.getChain(B, A, Chain));
    std::map<std::string, unsigned> CoordOf;
    for (unsigned I = 0; I < Dofs; ++I)
      CoordOf[JointNames[I]] = I;
    // Each KDL joint of the chain: the ILK coordinate it follows, and the
    // mimic coupling urdfdom reports.
    struct Map {
      unsigned Coord;
      double Mult, Off;
    };
    std::vector<Map> Maps;
    std::vector<unsigned> Cols;
    for (const KDL::Segment &S : Chain.segments) {
      if (S.getJoint().getType() == KDL::Joint::Fixed)
        continue;
      urdf::JointConstSharedPtr J = U->getJoint(S.getJoint().getName());
      ASSERT_TRUE(J) << S.getJoint().getName();
      Map M{0, 1.0, 0.0};
      std::string Master = J->name;
      if (J->mimic) {
        Master = J->mimic->joint_name;
        M.Mult = J->mimic->multiplier;
        M.Off = J->mimic->offset;
      }
      ASSERT_TRUE(CoordOf.count(Master)) << Master;
      M.Coord = CoordOf[Master];
      Maps.push_back(M);
      Cols.push_back(M.Coord);
    }
    std::sort(Cols.begin(), Cols.end());
    Cols.erase(std::unique(Cols.begin(), Cols.end()), Cols.end());

    KDL::ChainFkSolverPos_recursive Fk(Chain);
    KDL::ChainJntToJacSolver JacS(Chain);
    const Mc Consts;
    std::mt19937_64 G(99);
    double WorstPose = 0, WorstJac = 0;
    for (int S = 0; S < 1000; ++S) {
      Js Q;
      for (unsigned I = 0; I < Dofs; ++I) {
        urdf::JointConstSharedPtr J = U->getJoint(JointNames[I]);
        double Lo = -M_PI, Hi = M_PI;
        if (J->type != urdf::Joint::CONTINUOUS && J->limits &&
            J->limits->lower < J->limits->upper)
          Lo = J->limits->lower, Hi = J->limits->upper;
        Q(I) = std::uniform_real_distribution<double>(Lo, Hi)(G);
      }
      ilk::pose_t T;
      Jac Jg;
      Fn(Consts, Q, T, Jg);
      KDL::JntArray Kq(unsigned(Maps.size()));
      for (size_t K = 0; K < Maps.size(); ++K)
        Kq(unsigned(K)) = Maps[K].Mult * Q(Maps[K].Coord) + Maps[K].Off;
      KDL::Frame F;
      ASSERT_GE(Fk.JntToCart(Kq, F), 0);
      KDL::Jacobian KJ(Kq.rows());
      ASSERT_GE(JacS.JntToJac(Kq, KJ), 0);
      for (int R = 0; R < 3; ++R) {
        for (int C = 0; C < 3; ++C)
          WorstPose = std::max(WorstPose, std::abs(T(R, C) - F.M(R, C)));
        WorstPose = std::max(WorstPose, std::abs(T(R, 3) - F.p(R)));
      }
      // KDL rows are [linear; angular], one column per chain joint.
      Eigen::MatrixXd Want =
          Eigen::MatrixXd::Zero(6, Eigen::Index(Cols.size()));
      for (size_t K = 0; K < Maps.size(); ++K) {
        auto Col = std::lower_bound(Cols.begin(), Cols.end(), Maps[K].Coord) -
                   Cols.begin();
        for (int R = 0; R < 6; ++R)
          Want((R + 3) % 6, Col) += Maps[K].Mult * KJ(unsigned(R), unsigned(K));
      }
      ASSERT_EQ(Jg.cols(), Want.cols());
      WorstJac = std::max(WorstJac,
                          (Eigen::MatrixXd(Jg) - Want).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(WorstPose, 1e-9);
    EXPECT_LT(WorstJac, 1e-9);
  }

  urdf::ModelInterfaceSharedPtr U;
  KDL::Tree Tree;
  bool Ok = false;
  std::string Err;
};

} // namespace

#define ILK_URDF_TEST(Name, Path, Pairs)                                       \
  TEST(UrdfKdl, Name) {                                                        \
    Reference R(Path);                                                         \
    ASSERT_TRUE(R.Ok) << R.Err;                                                \
    Pairs                                                                      \
  }
#define ILK_URDF_PAIR(NS, Fn, A, B)                                            \
  R.check(&NS::Fn, NS::joint_names, NS::dofs_count, A, B);
#include "UrdfTests.inc"
