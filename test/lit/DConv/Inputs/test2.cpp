// The original's test2 (direct and composite conversions, both ways), and
// with -DTEST1 its test1 (the same dprotos without the aliases):
// values written into the source through its own fields, converted by the
// generated code, read back from the destination's fields and compared
// with what the dproto model says each field holds. Copies are exact.
#include "check.h"
#include "dataview-uniq.h"
#include <Eigen/Core>

// The composites' C types: a composite's type is its name (docs/DConv.md).
typedef asn1SccBase_Pose Base_Pose;
struct kul_pose2 {
  Eigen::Matrix<double, 3, 1> position;
  Eigen::Matrix<double, 4, 1> orientation;
};
struct SuperPose {
  Base_Pose bar, foo;
};
struct kul_superpose {
  kul_pose2 o1, o2;
};

#include "conv.inc"

static void fillBasePose(Base_Pose &P, double S) {
  P.position.data.nCount = 3;
  P.orientation.im.nCount = 3;
  for (int I = 0; I < 3; ++I) {
    P.position.data.arr[I] = S + I;       // x y z
    P.orientation.im.arr[I] = S + 10 + I; // x y z
  }
  P.orientation.re = S + 20; // w
}

static void expectKulPose2(const kul_pose2 &K, double S) {
  for (int I = 0; I < 3; ++I)
    EXPECT_EQ(K.position(I, 0), S + I);
  for (int I = 0; I < 3; ++I)
    EXPECT_EQ(K.orientation(I), S + 10 + I); // kul_quaternion: 0=x 1=y 2=z
  EXPECT_EQ(K.orientation(3), S + 20);       // 3=w
}

static void expectBasePose(const Base_Pose &P, double S) {
  EXPECT_EQ(P.position.data.nCount, 3);
  EXPECT_EQ(P.orientation.im.nCount, 3);
  for (int I = 0; I < 3; ++I) {
    EXPECT_EQ(P.position.data.arr[I], S + I);
    EXPECT_EQ(P.orientation.im.arr[I], S + 10 + I);
  }
  EXPECT_EQ(P.orientation.re, S + 20);
}

int main() {
  // Same coord, same algebraic, different DDR: ASN.1 <-> Eigen.
  asn1SccWrappers_Vector3d BP = {}, BP2 = {};
  BP.data.nCount = 3;
  BP.data.arr[0] = 0.25, BP.data.arr[1] = -1.5, BP.data.arr[2] = 3e-7;
  Eigen::Matrix<double, 3, 1> KP, KP2;
  conv_Base_Position_to_kul_position(&BP, &KP);
  EXPECT_EQ(KP(0, 0), 0.25);
  EXPECT_EQ(KP(1, 0), -1.5);
  EXPECT_EQ(KP(2, 0), 3e-7);
  conv_kul_position_to_Base_Position(&KP, &BP2);
  EXPECT_EQ(BP2.data.nCount, 3); // the variable-size array's count is set
  for (int I = 0; I < 3; ++I)
    EXPECT_EQ(BP2.data.arr[I], BP.data.arr[I]);

#ifndef TEST1
  // Same coord, algebraics paired by an alias (position3_named <->
  // position3: x=0 y=1 z=2), both directions.
  conv_kul_position_to_kul_position2(&KP, &KP2);
  for (int I = 0; I < 3; ++I)
    EXPECT_EQ(KP2(I, 0), KP(I, 0));
  Eigen::Matrix<double, 3, 1> KP3;
  KP2 << 7, 8, 9;
  conv_kul_position2_to_kul_position(&KP2, &KP3);
  EXPECT_EQ(KP3(0, 0), 7);
  EXPECT_EQ(KP3(2, 0), 9);
  conv_Base_Position_to_kul_position2(&BP, &KP2);
  EXPECT_EQ(KP2(1, 0), -1.5);
#endif

  // Quaternions: ASN.1 {re=w, im.0=x, ...} <-> Eigen {0=x, ..., 3=w}, and
  // through the alias quat_named <-> quat (x=0 y=1 z=2 w=3).
  asn1SccWrappers_Quaterniond BQ = {}, BQ2 = {};
  BQ.im.nCount = 3;
  BQ.im.arr[0] = 0.1, BQ.im.arr[1] = 0.2, BQ.im.arr[2] = 0.3, BQ.re = 0.9;
  Eigen::Vector4d KQ, KQ2;
  conv_Base_Quaternion_to_kul_quaternion(&BQ, &KQ);
  EXPECT_EQ(KQ(0), 0.1);
  EXPECT_EQ(KQ(1), 0.2);
  EXPECT_EQ(KQ(2), 0.3);
  EXPECT_EQ(KQ(3), 0.9);
#ifndef TEST1
  conv_kul_quaternion_to_kul_quaternion2(&KQ, &KQ2);
  EXPECT_EQ(KQ2(3), 0.9);
  conv_kul_quaternion2_to_Base_Quaternion(&KQ2, &BQ2);
#else
  conv_kul_quaternion_to_Base_Quaternion(&KQ, &BQ2);
#endif
  EXPECT_EQ(BQ2.im.nCount, 3);
  EXPECT_EQ(BQ2.im.arr[1], 0.2);
  EXPECT_EQ(BQ2.re, 0.9);
  // Eigen <-> C array (QUAT: 0=x 1=y 2=z 3=w).
  double Q[4];
  conv_kul_quaternion_to_QUAT(&KQ, Q);
  EXPECT_EQ(Q[0], 0.1);
  EXPECT_EQ(Q[3], 0.9);
  Q[1] = -0.5;
  conv_QUAT_to_kul_quaternion(Q, &KQ2);
  EXPECT_EQ(KQ2(1), -0.5);

  // Rotation matrices: Eigen 3x3 <-> row-major double[9].
  Eigen::Matrix3d KR, KR2;
  for (int I = 0; I < 9; ++I)
    KR(I / 3, I % 3) = 0.5 * I - 1;
  double R[9];
  conv_kul_rotation_to_ROT(&KR, R);
  for (int I = 0; I < 9; ++I)
    EXPECT_EQ(R[I], 0.5 * I - 1);
  R[5] = 42;
  conv_ROT_to_kul_rotation(R, &KR2);
  EXPECT_EQ(KR2(1, 2), 42);
  EXPECT_EQ(KR2(2, 0), 2);

  // Composites role by role, both ways, and composites of composites.
  Base_Pose P = {}, P2 = {};
  fillBasePose(P, 1.0);
  kul_pose2 K;
  conv_Base_Pose_to_kul_pose2(&P, &K);
  expectKulPose2(K, 1.0);
  conv_kul_pose2_to_Base_Pose(&K, &P2);
  expectBasePose(P2, 1.0);
  SuperPose SP = {}, SP2 = {};
  fillBasePose(SP.bar, 100.0); // Obj1
  fillBasePose(SP.foo, 200.0); // Obj2
  kul_superpose KS;
  conv_SuperPose_to_kul_superpose(&SP, &KS);
  expectKulPose2(KS.o1, 100.0);
  expectKulPose2(KS.o2, 200.0);
  conv_kul_superpose_to_SuperPose(&KS, &SP2);
  expectBasePose(SP2.bar, 100.0);
  expectBasePose(SP2.foo, 200.0);
#ifdef TEST1
  return report("test1");
#else
  return report("test2");
#endif
}
