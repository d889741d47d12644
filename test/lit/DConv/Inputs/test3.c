/* The original's test3 in C99: Base_Quaternion (ASN.1) -> ROT (double[9])
 * is indirect, through QUAT (double[4], x y z w) and the declared
 * conversion QUAT -> ROT = quat2rot. The expected matrix is the textbook
 * Hamilton one for unit quaternions, written independently of ILK's. */
#include "check.h"
#include "dataview-uniq.h"

#include "conv.inc"

static void expectRot(const double R[9], double w, double x, double y,
                      double z) {
  const double E[9] = {w * w + x * x - y * y - z * z, 2 * (x * y - w * z),
                       2 * (x * z + w * y),           2 * (x * y + w * z),
                       w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
                       2 * (x * z - w * y),           2 * (y * z + w * x),
                       w * w - x * x - y * y + z * z};
  int I;
  for (I = 0; I < 9; I++) {
    EXPECT_NEAR(R[I], E[I], 1e-15);
  }
}

int main(void) {
  int N;
  for (N = 0; N < 1000; N++) {
    /* A deterministic spread of unit quaternions. */
    double w = cos(0.001 * N), s = sin(0.001 * N);
    double x = s * cos(0.37 * N), y = s * sin(0.37 * N) * cos(0.11 * N);
    double z = s * sin(0.37 * N) * sin(0.11 * N);
    double Q[4], R[9];
    asn1SccWrappers_Quaterniond BQ;
    BQ.im.nCount = 3;
    BQ.im.arr[0] = x;
    BQ.im.arr[1] = y;
    BQ.im.arr[2] = z;
    BQ.re = w;
    conv_Base_Quaternion_to_ROT(&BQ, R);
    expectRot(R, w, x, y, z);
    Q[0] = x;
    Q[1] = y;
    Q[2] = z;
    Q[3] = w;
    conv_QUAT_to_ROT(Q, R);
    expectRot(R, w, x, y, z);
  }
  return report("test3 c99");
}
