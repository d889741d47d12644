//===- sincos.h - Sines and cosines of many angles at once ------*- C++ -*-===//
//
// Part of the ILK runtime. Generated code evaluates the sines and cosines of
// all joint angles with one call, in branch-free Eigen array code that Eigen
// vectorizes for whatever target it is compiled for (2 lanes with the x86-64
// baseline SSE2, 4 with AVX, NEON on ARM): no CPU dispatch and no dependency
// beyond Eigen.
//
// Method: Cody-Waite reduction x = k pi/2 + r with pi/2 split in three parts
// (exact products k * P1 for |k| < 2^20), then fdlibm's minimax polynomials
// of degree 13 (sin) and 14 (cos) on |r| <= pi/4, and the quadrant k mod 4.
// Measured against glibc over 10^7 random angles (unittests/RuntimeTest.cpp):
// at most 1 ulp apart on |x| <= 100, at most 2 ulp for |x| <= 1e5. Beyond 1e5,
// or for non-finite inputs, the batch falls back to std::sin and std::cos.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_RUNTIME_SINCOS_H
#define ILK_RUNTIME_SINCOS_H

#include <Eigen/Core>
#include <cmath>

namespace ilk {

namespace detail {
// pi/2 = P1 + P2 + P3; P1 and P2 have 33 significant bits.
constexpr double PiOver2Hi = 1.57079632673412561417e+00;
constexpr double PiOver2Mid = 6.07710050630396597660e-11;
constexpr double PiOver2Lo = 2.02226624879595063154e-21;
constexpr double TwoOverPi = 6.36619772367581382433e-01;
// 2^52 + 2^51: adding and subtracting it rounds to the nearest integer.
constexpr double RoundMagic = 6755399441055744.0;
} // namespace detail

/// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < N, all lanes at once: every
/// step is an Eigen array operation, which Eigen vectorizes explicitly.
template <int N>
inline void sincos_batch(const double (&Xs)[N], double (&Ss)[N],
                         double (&Cs)[N]) {
  using A = Eigen::Array<double, N, 1>;
  using namespace detail;
  const Eigen::Map<const A> X(Xs);
  Eigen::Map<A> S(Ss), C(Cs);
  if (!(X.abs().maxCoeff() <= 1e5)) {
    for (int I = 0; I < N; ++I) {
      Ss[I] = std::sin(Xs[I]);
      Cs[I] = std::cos(Xs[I]);
    }
    return;
  }
  const A K = (X * TwoOverPi + RoundMagic) - RoundMagic;
  const A R = ((X - K * PiOver2Hi) - K * PiOver2Mid) - K * PiOver2Lo;
  const A R2 = R * R;
  // fdlibm's kernels (__kernel_sin, __kernel_cos): minimax polynomials on
  // |r| <= pi/4 with errors below 2^-58; cos computes 1 - r^2/2 exactly
  // enough by recovering the rounding error of w = 1 - r^2/2.
  A Sn = R2 * 1.58969099521155010221e-10 - 2.50507602534068634195e-08;
  Sn = Sn * R2 + 2.75573137070700676789e-06;
  Sn = Sn * R2 - 1.98412698298579493134e-04;
  Sn = Sn * R2 + 8.33333333332248946124e-03;
  Sn = Sn * R2 - 1.66666666666666324348e-01;
  const A SinR = R + R * R2 * Sn;
  A Co = R2 * -1.13596475577881948265e-11 + 2.08757232129817482790e-09;
  Co = Co * R2 - 2.75573143513906633035e-07;
  Co = Co * R2 + 2.48015872894767294178e-05;
  Co = Co * R2 - 1.38888888888741095749e-03;
  Co = Co * R2 + 4.16666666666666019037e-02;
  const A Hz = 0.5 * R2;
  const A W = 1.0 - Hz;
  const A CosR = W + (((1.0 - W) - Hz) + R2 * R2 * Co);
  // The quadrant k mod 4, in doubles: floor(k/4) = round(k/4 - 3/8).
  const A Q = K - 4.0 * (((K * 0.25 - 0.375) + RoundMagic) - RoundMagic);
  // Selects rather than blends, and exact signs, keep tiny results exact.
  const auto Odd = (Q == 1.0) || (Q == 3.0);
  const A SignS = (Q >= 2.0).select(A::Constant(-1.0), A::Constant(1.0));
  const A SignC =
      (Q == 1.0 || Q == 2.0).select(A::Constant(-1.0), A::Constant(1.0));
  S = SignS * Odd.select(CosR, SinR);
  C = SignC * Odd.select(SinR, CosR);
}

#if defined(__GNUC__)
#define ILK_SINCOS_LANE_INLINE __attribute__((always_inline)) inline
#else
#define ILK_SINCOS_LANE_INLINE inline
#endif

/// One lane of sincos_batch, the same operations in the same order (so the
/// same results to the bit) on a scalar: *S = sin(X), *C = cos(X) for
/// |X| <= 1e5; returns 1 when X is outside that range (or NaN), where the
/// results are not meaningful. The batch kernels (docs/CodeGen.md,
/// "Batches") call it in their vectorized loops, always inlined.
ILK_SINCOS_LANE_INLINE int sincos_lane(double X, double *S, double *C) {
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif
  using namespace detail;
  const double K = (X * TwoOverPi + RoundMagic) - RoundMagic;
  const double R = ((X - K * PiOver2Hi) - K * PiOver2Mid) - K * PiOver2Lo;
  const double R2 = R * R;
  double Sn = R2 * 1.58969099521155010221e-10 - 2.50507602534068634195e-08;
  Sn = Sn * R2 + 2.75573137070700676789e-06;
  Sn = Sn * R2 - 1.98412698298579493134e-04;
  Sn = Sn * R2 + 8.33333333332248946124e-03;
  Sn = Sn * R2 - 1.66666666666666324348e-01;
  const double SinR = R + R * R2 * Sn;
  double Co = R2 * -1.13596475577881948265e-11 + 2.08757232129817482790e-09;
  Co = Co * R2 - 2.75573143513906633035e-07;
  Co = Co * R2 + 2.48015872894767294178e-05;
  Co = Co * R2 - 1.38888888888741095749e-03;
  Co = Co * R2 + 4.16666666666666019037e-02;
  const double Hz = 0.5 * R2;
  const double W = 1.0 - Hz;
  const double CosR = W + (((1.0 - W) - Hz) + R2 * R2 * Co);
  const double Q = K - 4.0 * (((K * 0.25 - 0.375) + RoundMagic) - RoundMagic);
  // Negation rather than the batch's multiplication by -1: the same bits
  // (for the finite values of the range), one operation fewer per lane.
  const bool Odd = (Q == 1.0) || (Q == 3.0);
  const double SS = Odd ? CosR : SinR, CC = Odd ? SinR : CosR;
  *S = Q >= 2.0 ? -SS : SS;
  *C = (Q == 1.0 || Q == 2.0) ? -CC : CC;
  return std::fabs(X) <= 1e5 ? 0 : 1;
}

} // namespace ilk

#endif // ILK_RUNTIME_SINCOS_H
