/* C99 conversions among the DDR kinds of Inputs/accessors.dproto: a 2-D
 * array, a column-major float array reached through an {i,j} alias, ILK's
 * ilk_rot_t, and roll/pitch/yaw through rpy2rot/rot2rpy (two hops each),
 * against a matrix product written here: R = Rz(yaw) Ry(pitch) Rx(roll). */
#include "check.h"
#include "ilk/ilk_types.h"

/* The user's function of `conversion ilk_rot -> rot_transposed`. */
static void user_transpose(const ilk_rot_t *R, double T[9]) {
  int I;
  for (I = 0; I < 9; I++) {
    T[I] = R->data[3 * (I % 3) + I / 3];
  }
}

#include "conv.inc"

/* Not const: C99 cannot pass double[3][3] to const double[3][3]. */
static void mul(double A[3][3], double B[3][3], double C[3][3]) {
  int I, J, K;
  for (I = 0; I < 3; I++) {
    for (J = 0; J < 3; J++) {
      C[I][J] = 0.0;
      for (K = 0; K < 3; K++) {
        C[I][J] += A[I][K] * B[K][J];
      }
    }
  }
}

int main(void) {
  int N, I, J;
  for (N = 0; N < 1000; N++) {
    const double r = 3.0 * sin(0.7 * N), p = 1.5 * sin(1.3 * N + 0.2),
                 y = 3.0 * cos(0.3 * N);
    double Rx[3][3] = {{1, 0, 0}, {0, cos(r), -sin(r)}, {0, sin(r), cos(r)}};
    double Ry[3][3] = {{cos(p), 0, sin(p)}, {0, 1, 0}, {-sin(p), 0, cos(p)}};
    double Rz[3][3] = {{cos(y), -sin(y), 0}, {sin(y), cos(y), 0}, {0, 0, 1}};
    double T[3][3], R[3][3], R2[3][3], rpy[3], rpy2[3], Tr[9];
    float F[9];
    ilk_rot_t IR;
    mul(Ry, Rx, T);
    mul(Rz, T, R);
    rpy[0] = r;
    rpy[1] = p;
    rpy[2] = y;
    /* rpy_arr -> ilk_rot (rpy2rot) -> rot2d */
    conv_rpy_arr_to_rot2d(rpy, R2);
    for (I = 0; I < 3; I++) {
      for (J = 0; J < 3; J++) {
        EXPECT_NEAR(R2[I][J], R[I][J], 1e-15);
      }
    }
    /* rot2d -> ilk_rot -> rpy_arr (rot2rpy): angles in the principal
     * ranges (|roll|, |yaw| < pi, |pitch| < pi/2 here) come back. */
    conv_rot2d_to_rpy_arr(R, rpy2);
    for (I = 0; I < 3; I++) {
      EXPECT_NEAR(rpy2[I], rpy[I], 1e-12);
    }
    /* The {i,j} alias to column-major floats, then to ilk_rot_t. */
    conv_rot2d_to_rot_named_flat(R, F);
    for (I = 0; I < 3; I++) {
      for (J = 0; J < 3; J++) {
        EXPECT_EQ(F[3 * J + I], (float)R[I][J]);
      }
    }
    /* rot2d -> ilk_rot -> rot_transposed, through the user's function. */
    conv_rot2d_to_rot_transposed(R, Tr);
    for (I = 0; I < 3; I++) {
      for (J = 0; J < 3; J++) {
        EXPECT_EQ(Tr[3 * I + J], R[J][I]);
      }
    }
    conv_rot_named_flat_to_ilk_rot(F, &IR);
    for (I = 0; I < 9; I++) {
      EXPECT_EQ(IR.data[I], (double)F[3 * (I % 3) + I / 3]);
    }
  }
  return report("extras");
}
