/*===- ilk_sincos.h - Sines and cosines of many angles at once -----------===*
 *
 * Part of the ILK C99 runtime: the C form of the C++ runtime's sincos_batch
 * (runtime/include/ilk/runtime/sincos.h), the same method and constants and
 * so the same results to the bit. Cody-Waite reduction x = k pi/2 + r with
 * pi/2 in three parts, fdlibm's minimax polynomials of degree 13 (sin) and
 * 14 (cos) on |r| <= pi/4, then the quadrant k mod 4; at most 1 ulp from
 * glibc on |x| <= 100, 2 ulp on |x| <= 1e5. Beyond 1e5, or for non-finite
 * input, the whole batch falls back to sin() and cos().
 *
 * Vectorization: the loop body is branch-free arithmetic with selections
 * that compilers turn into vector blends, so GCC (-O2 from GCC 12, -O3
 * before) and Clang vectorize the loop for the target's vector width
 * without intrinsics (SSE2 on x86-64, NEON on AArch64); on a target without
 * vectors it is the same arithmetic one lane at a time.
 *
 *===---------------------------------------------------------------------===*/
#ifndef ILK_C99_SINCOS_H
#define ILK_C99_SINCOS_H

#include <math.h>

#if defined(__GNUC__)
#define ILK_SINCOS_INLINE __attribute__((always_inline)) static inline
#else
#define ILK_SINCOS_INLINE static inline
#endif

/* *s = sin(x), *c = cos(x) by the polynomial, for |x| <= 1e5; returns 1
 * when x is outside that range (or NaN), where the results are not
 * meaningful. One lane of ilk_sincos_batch, which the batch kernels call in
 * their vectorized loops (always inlined there). */
ILK_SINCOS_INLINE int ilk_sincos_lane(double x, double *s, double *c) {
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif
  /* pi/2 = P1 + P2 + P3, P1 and P2 with 33 significant bits. */
  const double p1 = 1.57079632673412561417e+00;
  const double p2 = 6.07710050630396597660e-11;
  const double p3 = 2.02226624879595063154e-21;
  const double two_over_pi = 6.36619772367581382433e-01;
  /* 2^52 + 2^51: adding and subtracting it rounds to the nearest integer. */
  const double round_magic = 6755399441055744.0;
  const double k = ((x * two_over_pi) + round_magic) - round_magic;
  const double r = ((x - (k * p1)) - (k * p2)) - (k * p3);
  const double r2 = r * r;
  double sn = (r2 * 1.58969099521155010221e-10) - 2.50507602534068634195e-08;
  double co = (r2 * -1.13596475577881948265e-11) + 2.08757232129817482790e-09;
  double sinr;
  double cosr;
  double hz;
  double w;
  double q;
  double ss;
  double cc;
  sn = (sn * r2) + 2.75573137070700676789e-06;
  sn = (sn * r2) - 1.98412698298579493134e-04;
  sn = (sn * r2) + 8.33333333332248946124e-03;
  sn = (sn * r2) - 1.66666666666666324348e-01;
  sinr = r + ((r * r2) * sn);
  co = (co * r2) - 2.75573143513906633035e-07;
  co = (co * r2) + 2.48015872894767294178e-05;
  co = (co * r2) - 1.38888888888741095749e-03;
  co = (co * r2) + 4.16666666666666019037e-02;
  hz = 0.5 * r2;
  w = 1.0 - hz;
  cosr = w + (((1.0 - w) - hz) + ((r2 * r2) * co));
  /* The quadrant k mod 4: floor(k / 4) = round(k / 4 - 3 / 8). */
  q = k - (4.0 * ((((k * 0.25) - 0.375) + round_magic) - round_magic));
  ss = ((q == 1.0) || (q == 3.0)) ? cosr : sinr;
  cc = ((q == 1.0) || (q == 3.0)) ? sinr : cosr;
  *s = (q >= 2.0) ? -ss : ss;
  *c = ((q == 1.0) || (q == 2.0)) ? -cc : cc;
  /* NaN compares false: !(|x| <= 1e5) catches it. */
  return (fabs(x) <= 1e5) ? 0 : 1;
}

/* s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n. */
static inline void ilk_sincos_batch(const double x[], double s[], double c[],
                                    int n) {
  double big = 0.0;
  int i;
  for (i = 0; i < n; i++) {
    const double a = fabs(x[i]);
    /* NaN compares false: !(a <= 1e5) catches it. */
    big = (a <= 1e5) ? big : 1.0;
  }
  if (big != 0.0) {
    for (i = 0; i < n; i++) {
      s[i] = sin(x[i]);
      c[i] = cos(x[i]);
    }
  } else {
    for (i = 0; i < n; i++) {
      (void)ilk_sincos_lane(x[i], &s[i], &c[i]);
    }
  }
}

#endif /* ILK_C99_SINCOS_H */
