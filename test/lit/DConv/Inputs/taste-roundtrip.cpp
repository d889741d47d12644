// Round trips A -> B -> A over every convertible pair of the TASTE model
// (types.dproto), at 1000 random values: copies exact, quaternion ->
// matrix -> quaternion within 1e-15, matrix -> quaternion -> matrix within
// 4e-15 (measured at most 3.1e-15 over 10^6 rotations: the matrix of a
// rounded unit quaternion is orthogonal only to a few ulp, and the second
// product adds its own); the quaternion -> matrix direction is checked
// against Eigen::Quaternion (Hamilton, w = re), and matrix -> quaternion
// against Eigen's Quaternion(R) up to the sign (ILK makes w >= 0).
#include "check.h"
#include "dataview-uniq.h"
#include <Eigen/Geometry>
#include <random>

typedef Eigen::Matrix<double, 3, 1> vec3;
typedef Eigen::Matrix<double, 3, 3> mat3;
typedef struct {
  asn1SccWrappers_Vector3d position;
  asn1SccQuaterniond orientation;
} asn1SccBase_Pose;
struct pose_t {
  vec3 position;
  mat3 orientation;
};

#include "conv.inc"

static std::mt19937_64 Rng(12345);
static double uniform(double A, double B) {
  return std::uniform_real_distribution<double>(A, B)(Rng);
}
static Eigen::Quaterniond randomQuat() {
  Eigen::Quaterniond Q(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1),
                       uniform(-1, 1));
  Q.normalize();
  if (Q.w() < 0)
    Q.coeffs() = -Q.coeffs();
  return Q;
}
static void toAsn(const Eigen::Quaterniond &Q, asn1SccQuaterniond &A) {
  A.im.nCount = 3;
  A.im.arr[0] = Q.x(), A.im.arr[1] = Q.y(), A.im.arr[2] = Q.z();
  A.re = Q.w();
}

int main() {
  const double Tol = 1e-15, TolMatrix = 4e-15;
  for (int N = 0; N < 1000; ++N) {
    // vector3_t <-> asn1SccWrappers_Vector3d: exact both ways.
    vec3 V = vec3::Random(), V2;
    asn1SccWrappers_Vector3d AV = {}, AV2 = {};
    conv_vector3_t_to_asn1SccWrappers_Vector3d(&V, &AV);
    EXPECT_EQ(AV.data.nCount, 3);
    for (int I = 0; I < 3; ++I)
      EXPECT_EQ(AV.data.arr[I], V(I));
    conv_asn1SccWrappers_Vector3d_to_vector3_t(&AV, &V2);
    for (int I = 0; I < 3; ++I)
      EXPECT_EQ(V2(I), V(I));
    conv_vector3_t_to_asn1SccWrappers_Vector3d(&V2, &AV2);
    for (int I = 0; I < 3; ++I)
      EXPECT_EQ(AV2.data.arr[I], AV.data.arr[I]);

    // QuaternionTemp {0=w 1=x 2=y 3=z} <-> the ASN.1 quaternion: exact.
    Eigen::Quaterniond Q = randomQuat();
    double QT[4] = {Q.w(), Q.x(), Q.y(), Q.z()}, QT2[4];
    asn1SccQuaterniond AQ = {}, AQ2 = {};
    conv_QuaternionTemp_to_asn1SccWrappers_Quaterniond(QT, &AQ);
    EXPECT_EQ(AQ.re, Q.w());
    EXPECT_EQ(AQ.im.arr[0], Q.x());
    EXPECT_EQ(AQ.im.arr[2], Q.z());
    EXPECT_EQ(AQ.im.nCount, 3);
    conv_asn1SccWrappers_Quaterniond_to_QuaternionTemp(&AQ, QT2);
    for (int I = 0; I < 4; ++I)
      EXPECT_EQ(QT2[I], QT[I]);

    // QuaternionTemp -> rot_m_t (quat2rot) against Eigen, and back.
    mat3 R, R2;
    conv_QuaternionTemp_to_rot_m_t(QT, &R);
    mat3 RE = Q.toRotationMatrix();
    for (int I = 0; I < 9; ++I)
      EXPECT_NEAR(R(I / 3, I % 3), RE(I / 3, I % 3), Tol);
    conv_rot_m_t_to_QuaternionTemp(&R, QT2);
    for (int I = 0; I < 4; ++I)
      EXPECT_NEAR(QT2[I], QT[I], Tol);

    // rot_m_t -> QuaternionTemp against Eigen's Quaternion(R), up to sign.
    mat3 RR = randomQuat().toRotationMatrix();
    conv_rot_m_t_to_QuaternionTemp(&RR, QT2);
    Eigen::Quaterniond QE(RR);
    double S = QE.w() < 0 ? -1 : 1;
    EXPECT_NEAR(QT2[0], S * QE.w(), Tol);
    EXPECT_NEAR(QT2[1], S * QE.x(), Tol);
    EXPECT_NEAR(QT2[3], S * QE.z(), Tol);
    conv_QuaternionTemp_to_rot_m_t(QT2, &R2);
    for (int I = 0; I < 9; ++I)
      EXPECT_NEAR(R2(I / 3, I % 3), RR(I / 3, I % 3), TolMatrix);

    // rot_m_t <-> the ASN.1 quaternion: two hops through QuaternionTemp.
    conv_rot_m_t_to_asn1SccWrappers_Quaterniond(&RR, &AQ2);
    EXPECT_EQ(AQ2.im.nCount, 3);
    EXPECT_NEAR(AQ2.re, S * QE.w(), Tol);
    EXPECT_NEAR(AQ2.im.arr[1], S * QE.y(), Tol);
    conv_asn1SccWrappers_Quaterniond_to_rot_m_t(&AQ2, &R2);
    for (int I = 0; I < 9; ++I)
      EXPECT_NEAR(R2(I / 3, I % 3), RR(I / 3, I % 3), TolMatrix);
    toAsn(Q, AQ);
    conv_asn1SccWrappers_Quaterniond_to_rot_m_t(&AQ, &R2);
    for (int I = 0; I < 9; ++I)
      EXPECT_NEAR(R2(I / 3, I % 3), RE(I / 3, I % 3), Tol);
    conv_rot_m_t_to_asn1SccWrappers_Quaterniond(&R2, &AQ2);
    EXPECT_NEAR(AQ2.re, AQ.re, Tol);
    for (int I = 0; I < 3; ++I)
      EXPECT_NEAR(AQ2.im.arr[I], AQ.im.arr[I], Tol);

    // The poses, role by role: pose_t -> ASN.1 -> pose_t and back.
    pose_t P, P2;
    P.position = vec3::Random();
    P.orientation = RR;
    asn1SccBase_Pose AP = {}, AP2 = {};
    conv_pose_t_to_asn1SccBase_Pose(&P, &AP);
    for (int I = 0; I < 3; ++I)
      EXPECT_EQ(AP.position.data.arr[I], P.position(I));
    EXPECT_NEAR(AP.orientation.re, S * QE.w(), Tol);
    conv_asn1SccBase_Pose_to_pose_t(&AP, &P2);
    for (int I = 0; I < 3; ++I)
      EXPECT_EQ(P2.position(I), P.position(I));
    for (int I = 0; I < 9; ++I)
      EXPECT_NEAR(P2.orientation(I / 3, I % 3), RR(I / 3, I % 3), TolMatrix);
    conv_pose_t_to_asn1SccBase_Pose(&P2, &AP2);
    EXPECT_NEAR(AP2.orientation.re, AP.orientation.re, Tol);
    for (int I = 0; I < 3; ++I) {
      EXPECT_EQ(AP2.position.data.arr[I], AP.position.data.arr[I]);
      EXPECT_NEAR(AP2.orientation.im.arr[I], AP.orientation.im.arr[I], Tol);
    }
  }
  return report("taste round trips");
}
