// The original's test3 in C++: ROT -> kul_rotation (a copy), and
// Base_Quaternion -> kul_rotation, three hops (Base_Quaternion -> QUAT ->
// ROT -> kul_rotation) with typed temporaries, against Eigen::Quaternion.
#include "check.h"
#include "dataview-uniq.h"
#include <Eigen/Geometry>

#include "conv.inc"

int main() {
  for (int N = 0; N < 1000; ++N) {
    Eigen::Quaterniond Q(Eigen::Vector4d::Random()); // x y z w
    Q.normalize();
    asn1SccWrappers_Quaterniond BQ;
    BQ.im.nCount = 3;
    BQ.im.arr[0] = Q.x(), BQ.im.arr[1] = Q.y(), BQ.im.arr[2] = Q.z();
    BQ.re = Q.w();
    Eigen::Matrix3d R, E = Q.toRotationMatrix();
    conv_Base_Quaternion_to_kul_rotation(&BQ, &R);
    for (int I = 0; I < 9; ++I)
      EXPECT_NEAR(R(I / 3, I % 3), E(I / 3, I % 3), 1e-15);
    double Flat[9];
    for (int I = 0; I < 9; ++I)
      Flat[I] = E(I / 3, I % 3);
    conv_ROT_to_kul_rotation(Flat, &R);
    for (int I = 0; I < 9; ++I)
      EXPECT_EQ(R(I / 3, I % 3), E(I / 3, I % 3));
  }
  return report("test3 c++");
}
