//===- RuntimeTest.cpp - The runtime library, on its own ------------------===//
//
// Built without any compiler header or library: only Eigen and runtime/.
// Each function is checked against an independent formulation.
//
//===----------------------------------------------------------------------===//
#include <ilk/runtime/ctransforms.h>
#include <ilk/runtime/dataset.h>
#include <ilk/runtime/joint-transforms.h>
#include <ilk/runtime/lsq.h>
#include <ilk/runtime/rots.h>
#include <ilk/runtime/test-utils.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <random>

using namespace ilk;

namespace {
rot_m_t randomRotation(Rng &G) {
  Eigen::Quaterniond Q(G.uniform(-1, 1), G.uniform(-1, 1), G.uniform(-1, 1),
                       G.uniform(-1, 1));
  return Q.normalized().toRotationMatrix();
}
pose_t randomPose(Rng &G) {
  pose_t H = pose_t::Identity();
  rotation(H) = randomRotation(G);
  position(H) = vector3_t(G.uniform(-1, 1), G.uniform(-1, 1), G.uniform(-1, 1));
  return H;
}
Matrix<3, 3> skew(const vector3_t &V) {
  Matrix<3, 3> S;
  S << 0, -V.z(), V.y(), V.z(), 0, -V.x(), -V.y(), V.x(), 0;
  return S;
}
} // namespace

TEST(Runtime, BasePoseMatchesEigenQuaternions) {
  std::mt19937_64 G(3);
  std::uniform_real_distribution<double> U(-2, 2);
  for (int I = 0; I < 100; ++I) {
    double P[3] = {U(G), U(G), U(G)}, Q[4] = {U(G), U(G), U(G), U(G)};
    ilk::pose_t H;
    ilk::base_pose(H, P[0], P[1], P[2], Q[0], Q[1], Q[2], Q[3]);
    Eigen::Matrix3d Want = Eigen::Quaterniond(Q[0], Q[1], Q[2], Q[3])
                               .normalized()
                               .toRotationMatrix();
    EXPECT_LT((ilk::rotation(H) - Want).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_EQ(ilk::position(H), Eigen::Vector3d(P[0], P[1], P[2]));
    EXPECT_EQ(H.row(3), Eigen::RowVector4d(0, 0, 0, 1));
  }
  ilk::pose_t H;
  ilk::base_pose(H, 0, 0, 0, 0, 0, 0, 0);
  EXPECT_EQ(ilk::rotation(H), Eigen::Matrix3d::Identity());
}

TEST(Runtime, JointTransformsMatchAngleAxis) {
  Rng G(1);
  for (int I = 0; I < 100; ++I) {
    vector3_t A(G.uniform(-1, 1), G.uniform(-1, 1), G.uniform(-1, 1));
    A.normalize();
    double Q = G.uniform(-4, 4);
    pose_t H, Hi;
    revolute_a_x_b(A.x(), A.y(), A.z(), Q, H);
    revolute_b_x_a(A.x(), A.y(), A.z(), Q, Hi);
    EXPECT_LT((rotation(H) - Eigen::AngleAxisd(Q, A).toRotationMatrix()).norm(),
              1e-14);
    EXPECT_LT((H * Hi - pose_t::Identity()).norm(), 1e-14);
    prismatic_a_x_b(A.x(), A.y(), A.z(), Q, H);
    EXPECT_LT((position(H) - A * Q).norm(), 1e-15);
  }
}

TEST(Runtime, ComposeAndInverseMatchMatrixProducts) {
  Rng G(2);
  for (int I = 0; I < 100; ++I) {
    pose_t A = randomPose(G), B = randomPose(G), C, Inv;
    compose(A, B, C);
    EXPECT_LT((C - B * A).norm(), 1e-14);
    inverse(A, Inv);
    EXPECT_LT((Inv - A.inverse()).norm(), 1e-13);
  }
}

TEST(Runtime, TwistTransportIsThePlueckerTransform) {
  Rng G(3);
  for (int I = 0; I < 100; ++I) {
    pose_t T = randomPose(G);
    twist_t V = twist_t::Random(), Out;
    Matrix<6, 6> X = Matrix<6, 6>::Zero();
    X.topLeftCorner<3, 3>() = rotation(T);
    X.bottomRightCorner<3, 3>() = rotation(T);
    X.bottomLeftCorner<3, 3>() = skew(position(T)) * rotation(T);
    twist_transport(T, V, Out);
    EXPECT_LT((Out - X * V).norm(), 1e-14);
    motion_rotate(T, V, Out);
    EXPECT_LT((angular(Out) - rotation(T) * angular(V)).norm(), 1e-14);
  }
}

TEST(Runtime, AccelerationTransportMatchesRigidBodyKinematics) {
  // A body point at r from the origin: a_r = a_o + alpha x r + w x (w x r).
  Rng G(4);
  for (int I = 0; I < 100; ++I) {
    pose_t T = pose_t::Identity();
    position(T) =
        vector3_t(G.uniform(-1, 1), G.uniform(-1, 1), G.uniform(-1, 1));
    accel_t A = accel_t::Random(), Out;
    twist_t V = twist_t::Random();
    accel_transport(T, A, V, Out);
    vector3_t R = -position(T);
    vector3_t W = angular(V), Alpha = angular(A);
    vector3_t Want = linear(A) + Alpha.cross(R) + W.cross(W.cross(R));
    EXPECT_LT((linear(Out) - Want).norm(), 1e-14);
  }
}

TEST(Runtime, JacobianColumnsMatchTheirDefinition) {
  Rng G(5);
  pose_t J = randomPose(G), P = randomPose(G);
  vector3_t Axis(0, 0.6, 0.8);
  twist_t C;
  jcol_revolute(-2.0, Axis, J, P, C);
  vector3_t Z = -2.0 * (rotation(J) * Axis);
  EXPECT_LT((angular(C) - Z).norm(), 1e-14);
  EXPECT_LT((linear(C) - Z.cross(position(P) - position(J))).norm(), 1e-14);
  jcol_prismatic(1.0, Axis, J, C);
  EXPECT_LT(angular(C).norm(), 1e-15);
  EXPECT_LT((linear(C) - rotation(J) * Axis).norm(), 1e-14);
}

TEST(Runtime, LeastSquaresMatchThePseudoInverse) {
  Rng G(6);
  for (int I = 0; I < 50; ++I) {
    Matrix<6, 7> A;
    for (int K = 0; K < A.size(); ++K)
      A(K) = G.uniform(-1, 1);
    if (I % 2) // dependent columns
      A.col(6) = A.col(0) + A.col(1);
    Matrix<6, 1> B;
    for (int K = 0; K < 6; ++K)
      B(K) = G.uniform(-1, 1);
    Matrix<7, 1> X;
    least_squares(A, B, X);
    // A has full row rank: the minimum-norm solution is Q R^-T b from the
    // QR factorization A^T = Q R (fixed size: a dynamic-size decomposition
    // here cost a minute of sanitizer compile time).
    Eigen::HouseholderQR<Matrix<7, 6>> QR(A.transpose());
    Matrix<6, 6> R = QR.matrixQR().topRows<6>().triangularView<Eigen::Upper>();
    Matrix<7, 1> Y = Matrix<7, 1>::Zero();
    Y.head<6>() = R.transpose().triangularView<Eigen::Lower>().solve(B);
    Matrix<7, 1> Want = QR.householderQ() * Y;
    EXPECT_LT((X - Want).norm(), 1e-9);
    // Damped: the normal equations (A^T A + l^2 I) x = A^T b.
    double L = 0.1;
    damped_least_squares(A, B, L, X);
    Matrix<7, 7> N = A.transpose() * A + L * L * Matrix<7, 7>::Identity();
    EXPECT_LT((N * X - A.transpose() * B).norm(), 1e-10);
  }
  EXPECT_NEAR(singular_values(Matrix<2, 2>(Matrix<2, 2>::Identity() * 3))(0), 3,
              1e-15);
}

TEST(Runtime, OrientationErrorIsExactAtEveryAngle) {
  Rng G(7);
  for (double Angle : {0.0, 1e-9, 0.3, 2.0, M_PI - 1e-7, M_PI}) {
    for (int I = 0; I < 20; ++I) {
      vector3_t Axis(G.uniform(-1, 1), G.uniform(-1, 1), G.uniform(-1, 1));
      Axis.normalize();
      rot_m_t Act = randomRotation(G);
      rot_m_t Des = Eigen::AngleAxisd(Angle, Axis).toRotationMatrix() * Act;
      vector3_t E = orientation_error(Des, Act);
      EXPECT_NEAR(E.norm(), Angle, 1e-9);
      // Applying the error rotates the actual orientation onto the desired.
      rot_m_t Back =
          Eigen::AngleAxisd(E.norm(), E.norm() > 0 ? vector3_t(E.normalized())
                                                   : vector3_t::UnitX())
              .toRotationMatrix() *
          Act;
      EXPECT_LT((Back - Des).norm(), 1e-9) << "angle " << Angle;
    }
  }
}

TEST(Runtime, DatasetsReadBothEncodings) {
  std::string Bin = ILK_TEST_TMPDIR "/ds.bin", Txt = ILK_TEST_TMPDIR "/ds.txt",
              Csv = ILK_TEST_TMPDIR "/ds.csv", Bad = ILK_TEST_TMPDIR "/ds.bad";
  {
    std::ofstream B(Bin, std::ios::binary);
    for (int I = 0; I < 6; ++I) {
      float F = float(I) / 4;
      B.write(reinterpret_cast<const char *>(&F), sizeof(F));
    }
    std::ofstream T(Txt);
    T << "# comment\n0 0.25 0.5\n0.75 1 1.25\n";
    // The original's TextDataset also read comma-separated values.
    std::ofstream C(Csv);
    C << "# comment\n0, 0.25,0.5\n0.75 ,1,\t1.25,\n";
    std::ofstream X(Bad);
    X << "0,,0.25 0.5\n";
  }
  Dataset D;
  ASSERT_TRUE(D.load(Bin, false, 3)) << D.Error;
  EXPECT_EQ(D.size(), 2u);
  EXPECT_EQ(D.record(1)[2], 1.25);
  ASSERT_TRUE(D.load(Txt, true, 3)) << D.Error;
  EXPECT_EQ(D.record(1)[0], 0.75);
  ASSERT_TRUE(D.load(Csv, true, 3)) << D.Error;
  EXPECT_EQ(D.size(), 2u);
  EXPECT_EQ(D.record(0)[1], 0.25);
  EXPECT_EQ(D.record(1)[2], 1.25);
  EXPECT_FALSE(D.load(Bad, true, 3));
  EXPECT_NE(D.Error.find("line 1: an empty field"), std::string::npos)
      << D.Error;
  EXPECT_FALSE(D.load(Txt, true, 4));
  EXPECT_NE(D.Error.find("does not hold records of 4 values"),
            std::string::npos);
}

// A dataset of another query with a byte count that fits both record sizes
// is told apart by its rotations (issue 31: the original fk-dataset, one
// pose per record, read by a solver of two poses).
TEST(Runtime, DatasetOfOtherPoseCountIsRefused) {
  std::string Bin = ILK_TEST_TMPDIR "/ds-2poses.bin";
  {
    // 7 records of 2 joint values and 2 poses (26 values) = 13 records of
    // 2 joint values and 1 pose (14 values).
    std::ofstream B(Bin, std::ios::binary);
    auto Put = [&](double V) {
      float F = float(V);
      B.write(reinterpret_cast<const char *>(&F), sizeof(F));
    };
    for (int I = 0; I < 7; ++I) {
      Put(0.1 * I);
      Put(-0.2 * I);
      for (int P = 0; P < 2; ++P) {
        double A = 0.3 * I + P, C = std::cos(A), S = std::sin(A);
        Put(1 + I);
        Put(2 - P);
        Put(0.5);
        const double R[9] = {C, -S, 0, S, C, 0, 0, 0, 1};
        for (double X : R)
          Put(X);
      }
    }
  }
  Dataset D;
  ASSERT_TRUE(D.load(Bin, false, 2 + 24)) << D.Error;
  EXPECT_TRUE(D.checkPoses(2, 2, Bin)) << D.Error;
  ASSERT_TRUE(D.load(Bin, false, 2 + 12)) << D.Error;
  EXPECT_EQ(D.size(), 13u);
  EXPECT_FALSE(D.checkPoses(2, 1, Bin));
  EXPECT_NE(D.Error.find("record 2: the values where the rotation of pose 1 "
                         "belongs are no rotation matrix"),
            std::string::npos)
      << D.Error;
  EXPECT_NE(D.Error.find("it reads as records of 2 pose(s)"), std::string::npos)
      << D.Error;
}

#include <ilk/runtime/sincos.h>

namespace {
/// Distance in units in the last place.
double ulps(double A, double B) {
  if (A == B)
    return 0;
  double U = std::nextafter(std::fabs(B), INFINITY) - std::fabs(B);
  return std::fabs(A - B) / U;
}
} // namespace

// The batch sin/cos against glibc: 1 ulp up to |x| = 100 and 2 ulp up to
// 1e5 (what sincos.h documents); exact at quarter turns' neighbours and 0.
// 4 x 100000 angles per range (sincos.h was measured over 10^7): the test
// runs at -O0 under the sanitizers, where 250000 took 84 s, the longest test.
TEST(Runtime, SinCosBatchIsAccurate) {
  Rng G(8);
  for (double Range : {3.2, 100.0, 1e5}) {
    double Worst = 0;
    for (int I = 0; I < 100000; ++I) {
      double X[4], S[4], C[4];
      for (double &V : X)
        V = G.uniform(-Range, Range);
      sincos_batch(X, S, C);
      for (int K = 0; K < 4; ++K) {
        Worst = std::max(Worst, ulps(S[K], std::sin(X[K])));
        Worst = std::max(Worst, ulps(C[K], std::cos(X[K])));
      }
    }
    EXPECT_LE(Worst, Range <= 100 ? 1.0 : 2.0) << "range " << Range;
  }
  // Near the zeros of sin and cos the small results keep their precision.
  double X[4] = {0.0, M_PI / 2 + 1e-10, M_PI - 1e-12, -3 * M_PI / 2}, S[4],
         C[4];
  sincos_batch(X, S, C);
  EXPECT_EQ(S[0], 0.0);
  EXPECT_EQ(C[0], 1.0);
  for (int K = 1; K < 4; ++K) {
    EXPECT_LE(ulps(S[K], std::sin(X[K])), 1.0) << X[K];
    EXPECT_LE(ulps(C[K], std::cos(X[K])), 1.0) << X[K];
  }
  // An angle's result does not depend on its lane or on the batch size
  // (packets and the scalar tail compute the same operations).
  for (int I = 0; I < 1000; ++I) {
    double X7[7], S7[7], C7[7], X4[4], S4[4], C4[4];
    for (double &V : X7)
      V = G.uniform(-100, 100);
    sincos_batch(X7, S7, C7);
    for (int K = 0; K < 3; ++K)
      X4[K] = X7[4 + K];
    X4[3] = 0.5;
    sincos_batch(X4, S4, C4);
    for (int K = 0; K < 7; ++K) {
      EXPECT_LE(ulps(S7[K], std::sin(X7[K])), 1.0) << X7[K];
      EXPECT_LE(ulps(C7[K], std::cos(X7[K])), 1.0) << X7[K];
    }
    for (int K = 0; K < 3; ++K) {
      EXPECT_EQ(S7[4 + K], S4[K]);
      EXPECT_EQ(C7[4 + K], C4[K]);
    }
  }
  // Large and non-finite angles fall back to libm.
  double Y[2] = {1e9, NAN}, Sy[2], Cy[2];
  sincos_batch(Y, Sy, Cy);
  EXPECT_EQ(Sy[0], std::sin(1e9));
  EXPECT_TRUE(std::isnan(Cy[1]));
}

// The runtime's atan2 and acos (ilk_sincos.h, closed-form IK) against
// glibc: within 1 and 2 ulp on 200,000 arguments of every sign and of
// magnitudes 1e-4 to 1e4 (10^7 when measured), and C's conventions for zeros
// and infinities: the quadrant of signed zeros, atan2(inf, inf) = pi/4.
TEST(Runtime, Atan2AndAcosAreAccurate) {
  Rng G(9);
  double WorstAtan = 0, WorstAcos = 0;
  for (int I = 0; I < 200000; ++I) {
    double Y = G.uniform(-1, 1) * std::pow(10.0, G.uniform(-4, 4));
    double X = G.uniform(-1, 1) * std::pow(10.0, G.uniform(-4, 4));
    if (I % 7 == 0)
      Y = X * G.uniform(0.9, 1.1); // near the breakpoint at 1
    WorstAtan = std::max(WorstAtan, ulps(ilk_atan2(Y, X), std::atan2(Y, X)));
    double C = I % 5 == 0 ? 1 - G.uniform(0, 1e-6) : G.uniform(-1, 1);
    if (I % 3 == 0)
      C = -C;
    WorstAcos = std::max(WorstAcos, ulps(ilk_acos(C), std::acos(C)));
  }
  EXPECT_LE(WorstAtan, 1.0);
  EXPECT_LE(WorstAcos, 2.0);
  const double Inf = INFINITY;
  const double Cases[][2] = {
      {0.0, 0.0},  {-0.0, 0.0}, {0.0, -0.0},     {-0.0, -0.0},   {1.0, 0.0},
      {-1.0, 0.0}, {0.0, -1.0}, {-0.0, -1.0},    {Inf, Inf},     {Inf, -Inf},
      {1.0, Inf},  {1.0, -Inf}, {1e300, 1e-300}, {1e-300, 1e300}};
  for (const auto &P : Cases)
    EXPECT_LE(ulps(ilk_atan2(P[0], P[1]), std::atan2(P[0], P[1])), 1.0)
        << P[0] << ", " << P[1];
  EXPECT_EQ(ilk_acos(1.0), 0.0);
  EXPECT_EQ(ilk_acos(-1.0), std::acos(-1.0));
  EXPECT_TRUE(std::isnan(ilk_acos(1.5)));
  EXPECT_TRUE(std::isnan(ilk_atan2(NAN, 1.0)));
}

// The sine lane's quadrant, turned by products with cos(q pi/2) and
// sin(q pi/2) instead of selected, gives fdlibm's selection of +-sin r and
// +-cos r (the form before, here as the reference) to the bit: random angles,
// the neighbours of multiples of pi/2 and signed zeros.
TEST(Runtime, SineQuadrantIsTheSelection) {
  auto Bits = [](double V) {
    uint64_t B;
    std::memcpy(&B, &V, sizeof B);
    return B;
  };
  auto Check = [&](double X) {
    double Sinr, Cosr, S, C;
    const double Q = ilk_sincos_reduced(X, &Sinr, &Cosr);
    const double Ss = (Q == 1.0 || Q == 3.0) ? Cosr : Sinr;
    const double Cc = (Q == 1.0 || Q == 3.0) ? Sinr : Cosr;
    ilk_sincos_lane(X, &S, &C);
    return Bits(S) == Bits(Q >= 2.0 ? -Ss : Ss) &&
           Bits(C) == Bits(Q == 1.0 || Q == 2.0 ? -Cc : Cc);
  };
  Rng G(12);
  for (int I = 0; I < 200000; ++I) {
    const double X = G.uniform(-1, 1) * std::pow(10.0, G.uniform(-8, 5));
    ASSERT_TRUE(Check(X)) << X;
  }
  for (int K = -8; K <= 8; ++K) {
    const double X = K * (M_PI / 2);
    for (double V : {X, std::nextafter(X, -1e9), std::nextafter(X, 1e9)})
      EXPECT_TRUE(Check(V)) << V;
  }
  for (double X : {0.0, -0.0, 1e-300, -1e-300, 1e5, -1e5})
    EXPECT_TRUE(Check(X)) << X;
}

// The small forms (angles the joint limits bound to |x| <= 7: pi/2 in two
// parts, the quadrant from |k| <= 4) against glibc: 1 ulp, as the general
// lane, on random angles and the neighbours of multiples of pi/2, where r is
// smallest and the two reductions differ in the last bit. Outside the bound
// (and for NaN) the lane says so and the batch gives the general form's
// results.
TEST(Runtime, SmallSinCosIsAccurate) {
  double Worst = 0;
  auto Check = [&](double X) {
    double S, C;
    ASSERT_EQ(sincos_small_lane(X, &S, &C), 0) << X;
    Worst = std::max(Worst, ulps(S, std::sin(X)));
    Worst = std::max(Worst, ulps(C, std::cos(X)));
  };
  Rng G(13);
  for (int I = 0; I < 100000; ++I)
    Check(G.uniform(-ILK_SINCOS_SMALL, ILK_SINCOS_SMALL));
  for (int K = -4; K <= 4; ++K) {
    double Lo = K * (M_PI / 2), Hi = Lo;
    for (int I = 0; I < 2000; ++I) {
      Check(Lo = std::nextafter(Lo, -10.0));
      Check(Hi = std::nextafter(Hi, 10.0));
    }
  }
  for (double X : {0.0, -0.0, 1e-300, -1e-300, 7.0, -7.0})
    Check(X);
  EXPECT_LE(Worst, 1.0);
  double S, C;
  for (double X :
       {std::nextafter(7.0, 8.0), -7.5, 1e9, double(NAN), double(INFINITY)})
    EXPECT_EQ(sincos_small_lane(X, &S, &C), 1) << X;
  double X[3] = {0.5, 7.5, -2.0}, S3[3], C3[3], Sg[3], Cg[3];
  sincos_small_batch(X, S3, C3, 3);
  sincos_batch(X, Sg, Cg, 3);
  for (int K = 0; K < 3; ++K) {
    EXPECT_EQ(S3[K], Sg[K]) << X[K];
    EXPECT_EQ(C3[K], Cg[K]) << X[K];
  }
}

// The single-call atan2 and acos (tables) are the batch lane's (selections)
// to the bit, so that batches equal single calls: on random arguments, on
// every interval breakpoint and its neighbours, and on zeros, infinities and
// NaN in both half planes.
TEST(Runtime, SingleCallAtan2IsTheLane) {
  auto Bits = [](double V) {
    uint64_t B;
    std::memcpy(&B, &V, sizeof B);
    return B;
  };
  auto Same = [&](double Y, double X) {
    const double A = ilk_atan2(Y, X), L = ilk_atan2_lane(Y, X);
    return (std::isnan(A) && std::isnan(L)) || Bits(A) == Bits(L);
  };
  Rng G(11);
  for (int I = 0; I < 100000; ++I) {
    const double Y = G.uniform(-1, 1) * std::pow(10.0, G.uniform(-6, 6));
    const double X = G.uniform(-1, 1) * std::pow(10.0, G.uniform(-6, 6));
    ASSERT_TRUE(Same(Y, X)) << Y << ", " << X;
    const double C = G.uniform(-1, 1);
    ASSERT_EQ(Bits(ilk_acos(C)), Bits(ilk_acos_lane(C))) << C;
  }
  const double Inf = INFINITY;
  for (double T : {0.4375, 0.6875, 1.1875, 2.4375, 1.0, 4.0, 0.0, Inf})
    for (double V : {T, std::nextafter(T, 0.0), std::nextafter(T, Inf)})
      for (double Sy : {1.0, -1.0})
        for (double Sx : {1.0, -1.0}) {
          EXPECT_TRUE(Same(Sy * V, Sx)) << Sy * V << ", " << Sx;
          EXPECT_TRUE(Same(Sy, Sx * V)) << Sy << ", " << Sx * V;
        }
  for (double Y : {0.0, -0.0, 1.0, -1.0, Inf, -Inf, double(NAN)})
    for (double X : {0.0, -0.0, 1.0, -1.0, Inf, -Inf, double(NAN)})
      EXPECT_TRUE(Same(Y, X)) << Y << ", " << X;
}
