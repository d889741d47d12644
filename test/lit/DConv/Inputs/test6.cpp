// The original's test6, the conversions of the ESROCOS types that the ILK
// compiler's TASTE glue needs: positions and rotation matrices between
// ASN.1 and Eigen (copies), quaternion <-> rotation through the declared
// quat2rot/rot2quat, and the poses role by role, both ways.
#include "check.h"
#include "dataview-uniq.h"
#include <Eigen/Geometry>

#ifdef WITH_MATRIX3D
#include "conv-matrix.inc"
#else
typedef struct {
  asn1SccWrappers_Vector3d position;
  asn1SccQuaterniond orientation;
} Base_Pose;
struct kul_pose {
  Eigen::Matrix<double, 3, 1> position;
  Eigen::Matrix<double, 3, 3> orientation;
};
#include "conv-quat.inc"
#endif

int main() {
  for (int N = 0; N < 1000; ++N) {
#ifdef WITH_MATRIX3D
    asn1SccWrappers_Vector3d BP = {}, BP2 = {};
    Eigen::Matrix<double, 3, 1> KP = Eigen::Vector3d::Random();
    conv_kul_position_to_Base_Position(&KP, &BP);
    EXPECT_EQ(BP.data.nCount, 3);
    for (int I = 0; I < 3; ++I)
      EXPECT_EQ(BP.data.arr[I], KP(I));
    BP.data.arr[1] += 1;
    conv_Base_Position_to_kul_position(&BP, &KP);
    EXPECT_EQ(KP(1), BP.data.arr[1]);
    asn1SccWrappers_Matrix3d BR = {};
    Eigen::Matrix3d KR = Eigen::Matrix3d::Random(), KR2;
    conv_kul_rotation_to_Base_Rotation(&KR, &BR);
    EXPECT_EQ(BR.data.nCount, 9);
    for (int I = 0; I < 9; ++I)
      EXPECT_EQ(BR.data.arr[I], KR(I / 3, I % 3)); // row-major
    conv_Base_Rotation_to_kul_rotation(&BR, &KR2);
    for (int I = 0; I < 9; ++I)
      EXPECT_EQ(KR2(I / 3, I % 3), KR(I / 3, I % 3));
    (void)BP2;
#else
    Eigen::Quaterniond Q(Eigen::Vector4d::Random());
    Q.normalize();
    if (Q.w() < 0)
      Q.coeffs() = -Q.coeffs();
    Base_Pose P = {}, P2 = {};
    P.position.data.nCount = 3;
    for (int I = 0; I < 3; ++I)
      P.position.data.arr[I] = 0.1 * N + I;
    P.orientation.im.nCount = 3;
    P.orientation.im.arr[0] = Q.x(), P.orientation.im.arr[1] = Q.y();
    P.orientation.im.arr[2] = Q.z(), P.orientation.re = Q.w();
    kul_pose K;
    conv_Base_Pose_to_kul_pose(&P, &K);
    Eigen::Matrix3d E = Q.toRotationMatrix();
    for (int I = 0; I < 9; ++I)
      EXPECT_NEAR(K.orientation(I / 3, I % 3), E(I / 3, I % 3), 1e-15);
    for (int I = 0; I < 3; ++I)
      EXPECT_EQ(K.position(I), P.position.data.arr[I]);
    conv_kul_pose_to_Base_Pose(&K, &P2);
    EXPECT_EQ(P2.orientation.im.nCount, 3);
    EXPECT_EQ(P2.position.data.nCount, 3);
    EXPECT_NEAR(P2.orientation.re, Q.w(), 1e-15);
    for (int I = 0; I < 3; ++I) {
      EXPECT_NEAR(P2.orientation.im.arr[I], P.orientation.im.arr[I], 1e-15);
      EXPECT_EQ(P2.position.data.arr[I], P.position.data.arr[I]);
    }
#endif
  }
  return report("test6");
}
