/*===- ilk_sincos.h - Sines and cosines of many angles at once -----------===*
 *
 * Part of the ILK C99 runtime: the C form of the C++ runtime's sincos_batch
 * (runtime/include/ilk/runtime/sincos.h), the same method and constants and
 * so the same results to the bit. Cody-Waite reduction x = k pi/2 + r with
 * pi/2 in three parts, fdlibm's minimax polynomials of degree 13 (sin) and
 * 14 (cos) on |r| <= pi/4, then the quadrant k mod 4; at most 1 ulp from
 * glibc on |x| <= 100, 2 ulp on |x| <= 1e5. Beyond 1e5, or for non-finite
 * input, the whole batch falls back to sin() and cos(). Angles the joint
 * limits bound to |x| <= ILK_SINCOS_SMALL take a shorter reduction (the
 * _small forms), with the general one where an angle is outside after all.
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

/* fdlibm's polynomials: *sinr = sin(r), *cosr = cos(r) for |r| <= pi/4 (a
 * little beyond is fine), shared by both reductions. */
ILK_SINCOS_INLINE void ilk_sincos_poly(double r, double *sinr, double *cosr) {
#if defined(__clang__) && !defined(ILK_FP_CONTRACT_FAST)
#pragma STDC FP_CONTRACT OFF
#endif
  const double r2 = r * r;
  double sn = (r2 * 1.58969099521155010221e-10) - 2.50507602534068634195e-08;
  double co = (r2 * -1.13596475577881948265e-11) + 2.08757232129817482790e-09;
  double hz;
  double w;
  sn = (sn * r2) + 2.75573137070700676789e-06;
  sn = (sn * r2) - 1.98412698298579493134e-04;
  sn = (sn * r2) + 8.33333333332248946124e-03;
  sn = (sn * r2) - 1.66666666666666324348e-01;
  *sinr = r + ((r * r2) * sn);
  co = (co * r2) - 2.75573143513906633035e-07;
  co = (co * r2) + 2.48015872894767294178e-05;
  co = (co * r2) - 1.38888888888741095749e-03;
  co = (co * r2) + 4.16666666666666019037e-02;
  hz = 0.5 * r2;
  w = 1.0 - hz;
  *cosr = w + (((1.0 - w) - hz) + ((r2 * r2) * co));
}

/* The nearest integer to t (ties to even), for |t| < 2^51: adding and
 * subtracting 2^52 + 2^51 rounds it away. */
ILK_SINCOS_INLINE double ilk_sincos_nearest(double t) {
  const double round_magic = 6755399441055744.0;
  return (t + round_magic) - round_magic;
}

/* k of x = k pi/2 + r, |r| <= pi/4 (a little beyond where x 2/pi rounds):
 * the nearest integer to x 2/pi, shared by both reductions. */
ILK_SINCOS_INLINE double ilk_sincos_quarter_turns(double x) {
#if defined(__clang__) && !defined(ILK_FP_CONTRACT_FAST)
#pragma STDC FP_CONTRACT OFF
#endif
  return ilk_sincos_nearest(x * 6.36619772367581382433e-01);
}

/* The polynomials on the reduced argument: *sinr = sin(r), *cosr = cos(r)
 * for x = k pi/2 + r; returns k mod 4, exactly 0, 1, 2 or 3 for
 * |x| <= 1e5. */
ILK_SINCOS_INLINE double ilk_sincos_reduced(double x, double *sinr,
                                            double *cosr) {
#if defined(__clang__) && !defined(ILK_FP_CONTRACT_FAST)
#pragma STDC FP_CONTRACT OFF
#endif
  /* pi/2 = P1 + P2 + P3, P1 and P2 with 33 significant bits. */
  const double p1 = 1.57079632673412561417e+00;
  const double p2 = 6.07710050630396597660e-11;
  const double p3 = 2.02226624879595063154e-21;
  const double k = ilk_sincos_quarter_turns(x);
  ilk_sincos_poly(((x - (k * p1)) - (k * p2)) - (k * p3), sinr, cosr);
  /* The quadrant k mod 4: floor(k / 4) = round(k / 4 - 3 / 8). */
  return k - (4.0 * ilk_sincos_nearest((k * 0.25) - 0.375));
}

/* *s = sin(x), *c = cos(x) by the polynomial, for |x| <= 1e5; returns 1
 * when x is outside that range (or NaN), where the results are not
 * meaningful. One lane of ilk_sincos_batch, which the batch kernels call in
 * their vectorized loops (always inlined there).
 *
 * The quadrant q = k mod 4 turns (sin r, cos r) by q pi/2 with the exact
 * cos(q pi/2) = |q - 2| - 1 and sin(q pi/2) = 1 - |q - 1|: products with 0
 * and +-1 and sums with a zero, which give fdlibm's selection of +-sin r or
 * +-cos r to the bit (cos r > 0.7 is never zero, sin r is zero only at
 * x = +-0, where the polynomial gives +0). Arithmetic rather than
 * selections, because scalar code compiles selections to branches that
 * random angles mispredict, the more so when other work between calls has
 * taken the predictors (UR5 pose at -O2, cold: 2x the hot call). */
ILK_SINCOS_INLINE int ilk_sincos_lane(double x, double *s, double *c) {
  double sinr;
  double cosr;
  const double q = ilk_sincos_reduced(x, &sinr, &cosr);
  const double cq = fabs(q - 2.0) - 1.0;
  const double sq = 1.0 - fabs(q - 1.0);
  /* -sin(q pi/2), +0 where sq is: s is sin r - (+0) at q = 0. */
  const double nsq = fabs(q - 1.0) - 1.0;
  *s = (sinr * cq) - (cosr * nsq);
  *c = (cosr * cq) - (sinr * sq);
  /* NaN compares false: !(|x| <= 1e5) catches it. */
  return (fabs(x) <= 1e5) ? 0 : 1;
}

/* The bound of the _small forms, |x| <= ILK_SINCOS_SMALL: 7 > 2 pi, so that
 * joints turning +-360 degrees take them, and x = k pi/2 + r has
 * |k| <= 4. Defining ILK_SINCOS_NO_SMALL makes them the general forms, to
 * measure what they gain (bench/) or to rule them out. */
#define ILK_SINCOS_SMALL 7.0

/* ilk_sincos_lane for |x| <= ILK_SINCOS_SMALL (returns 1 outside, or for
 * NaN, where the results are not meaningful), with fewer operations (58
 * against 62, 24 products against 26) for the angles the joint limits
 * bound (docs/CodeGen.md, "Sines and cosines"): pi/2 in two parts, because
 * P1, the double nearest pi/2, has 50 significant bits, so that k P1 is
 * exact for |k| <= 8 and x - k P1 exact (Sterbenz), and the quadrant from
 * |k| <= 4 directly, cos(k pi/2) = ||k| - 2| - 1 and
 * sin(k pi/2) = sign(x) (|||k| - 1| - 2| - 1), without k mod 4. The same
 * polynomials, as accurate as the general lane (<= 1 ulp from glibc; the
 * last bit differs from its next to multiples of pi/2, where r is
 * smallest); fdlibm's selection of +-sin r or +-cos r with exact products,
 * as there. */
#if defined(ILK_SINCOS_NO_SMALL)
ILK_SINCOS_INLINE int ilk_sincos_small_lane(double x, double *s, double *c) {
  return ilk_sincos_lane(x, s, c);
}
#else
ILK_SINCOS_INLINE int ilk_sincos_small_lane(double x, double *s, double *c) {
#if defined(__clang__) && !defined(ILK_FP_CONTRACT_FAST)
#pragma STDC FP_CONTRACT OFF
#endif
  const double p1 = 1.57079632679489655800e+00;
  const double p2 = 6.12323399573676603587e-17;
  const double k = ilk_sincos_quarter_turns(x);
  double sinr;
  double cosr;
  double a;
  double cq;
  double sq;
  ilk_sincos_poly((x - (k * p1)) - (k * p2), &sinr, &cosr);
  a = fabs(k);
  cq = fabs(a - 2.0) - 1.0;
  /* sin(k pi/2) = sign(k) sin(|k| pi/2), and k has x's sign. */
  sq = (fabs(fabs(a - 1.0) - 2.0) - 1.0) * copysign(1.0, x);
  *s = (sinr * cq) + (cosr * sq);
  *c = (cosr * cq) - (sinr * sq);
  return (fabs(x) <= ILK_SINCOS_SMALL) ? 0 : 1;
}
#endif

/* Whether some |x[i]|, i < n, exceeds bound (or is NaN): the batches' test,
 * in a loop of its own, so that it and the lanes' loop both vectorize. */
static inline int ilk_sincos_beyond(const double x[], int n, double bound) {
  double big = 0.0;
  int i;
  for (i = 0; i < n; i++) {
    /* NaN compares false: !(|x| <= bound) catches it. */
    big = (fabs(x[i]) <= bound) ? big : 1.0;
  }
  return (big != 0.0) ? 1 : 0;
}

/* s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n. */
static inline void ilk_sincos_batch(const double x[], double s[], double c[],
                                    int n) {
  int i;
  if (ilk_sincos_beyond(x, n, 1e5) != 0) {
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

/* ilk_sincos_batch for angles the joint limits bound to
 * |x| <= ILK_SINCOS_SMALL, by ilk_sincos_small_lane; if one is outside
 * after all, all of them by ilk_sincos_batch. */
static inline void ilk_sincos_small_batch(const double x[], double s[],
                                          double c[], int n) {
  int i;
  if (ilk_sincos_beyond(x, n, ILK_SINCOS_SMALL) != 0) {
    ilk_sincos_batch(x, s, c, n);
  } else {
    for (i = 0; i < n; i++) {
      (void)ilk_sincos_small_lane(x[i], &s[i], &c[i]);
    }
  }
}

/* fdlibm's atan breakpoints: t = |y / x| in [0, 7/16), [7/16, 11/16),
 * [11/16, 19/16), [19/16, 39/16) or [39/16, inf] is interval 0 to 4, whose
 * centre's atan is ilk_atan_hi + ilk_atan_lo; pi in two parts for the other
 * half plane (index 1; index 0 is the identity). Both forms of ilk_atan2
 * read them, the lane at constant indices, which compilers fold. */
static const double ilk_atan_hi[5] = {
    0.0, 4.63647609000806093515e-01, 7.85398163397448278999e-01,
    9.82793723247329054082e-01, 1.57079632679489655800e+00};
static const double ilk_atan_lo[5] = {
    0.0, 2.26987774529616870924e-17, 3.06161699786838301793e-17,
    1.39033110312309984516e-17, 6.12323399573676603587e-17};
static const double ilk_atan_pi[2] = {0.0, 3.14159265358979311600e+00};
static const double ilk_atan_pi_lo[2] = {0.0, 1.22464679914735317720e-16};

/* atan(t) = hi + atan(r) - lo's correction: fdlibm's odd polynomial on the
 * reduced argument r of t's interval, whose atan of the centre is hi + lo
 * (both 0 below 7/16). Shared by both forms of ilk_atan2. */
ILK_SINCOS_INLINE double ilk_atan_reduced(double r, double hi, double lo) {
#if defined(__clang__) && !defined(ILK_FP_CONTRACT_FAST)
#pragma STDC FP_CONTRACT OFF
#endif
  const double z = r * r;
  const double w = z * z;
  double s1 = (w * 1.62858201153657823623e-02) + 4.97687799461593236017e-02;
  double s2 = (w * -3.65315727442169155270e-02) - 5.83357013379057348645e-02;
  s1 = (s1 * w) + 6.66107313738753120669e-02;
  s1 = (s1 * w) + 9.09088713343650656196e-02;
  s1 = (s1 * w) + 1.42857142725034663711e-01;
  s1 = z * ((s1 * w) + 3.33333333333329318027e-01);
  s2 = (s2 * w) - 7.69187620504482999495e-02;
  s2 = (s2 * w) - 1.11111104054623557880e-01;
  s2 = w * ((s2 * w) - 1.99999999998764832476e-01);
  /* hi = lo = 0 below 7/16: then this is r - r (s1 + s2) to the bit. */
  return hi - (((r * (s1 + s2)) - lo) - r);
}

/* |y| / |x|, with 0 / 0 = 0, y / 0 = inf and inf / inf = 1 as atan2 wants
 * them, dividing by no zero (no floating-point exception); the division is
 * outside the selections, which then stay branch-free. */
ILK_SINCOS_INLINE double ilk_atan2_ratio(double y, double x) {
  const double ax = fabs(x);
  const double ay = fabs(y);
  const double q = ay / ((ax == 0.0) ? 1.0 : ax);
  return (ay == 0.0)
             ? 0.0
             : ((ay == ax) ? 1.0 : ((ax == 0.0) ? (double)INFINITY : q));
}

/* atan2(y, x) without branches, for the closed-form IK (docs/IK.md): the
 * reduction and odd minimax polynomial of fdlibm's atan (breakpoints 7/16,
 * 11/16, 19/16, 39/16, each with atan of its centre in two parts), chosen
 * by selections instead of branches, then the quadrant of (x, y) with
 * fdlibm's atan2 conventions for zeros of either sign. At most 2 ulp from
 * glibc (RuntimeTest.cpp); NaN in, NaN out. Vectorizes like
 * ilk_sincos_lane: the batch kernels inline it in their loops. */
ILK_SINCOS_INLINE double ilk_atan2_lane(double y, double x) {
#if defined(__clang__) && !defined(ILK_FP_CONTRACT_FAST)
#pragma STDC FP_CONTRACT OFF
#endif
  const double t = ilk_atan2_ratio(y, x);
  /* The interval of t, each breakpoint overriding the one below: two-way
   * selections that vectorizers turn into blends (a chain of nested ones
   * GCC turns back into branches). */
  /* The reduced argument's numerator and denominator on each interval. */
  const double n0 = (2.0 * t) - 1.0;
  const double d0 = 2.0 + t;
  const double n1 = t - 1.0;
  const double d1 = t + 1.0;
  const double n2 = t - 1.5;
  const double d2 = 1.0 + (1.5 * t);
  double num = t;
  double den = 1.0;
  double hi = 0.0;
  double lo = 0.0;
  num = (t >= 0.4375) ? n0 : num;
  den = (t >= 0.4375) ? d0 : den;
  hi = (t >= 0.4375) ? ilk_atan_hi[1] : hi;
  lo = (t >= 0.4375) ? ilk_atan_lo[1] : lo;
  num = (t >= 0.6875) ? n1 : num;
  den = (t >= 0.6875) ? d1 : den;
  hi = (t >= 0.6875) ? ilk_atan_hi[2] : hi;
  lo = (t >= 0.6875) ? ilk_atan_lo[2] : lo;
  num = (t >= 1.1875) ? n2 : num;
  den = (t >= 1.1875) ? d2 : den;
  hi = (t >= 1.1875) ? ilk_atan_hi[3] : hi;
  lo = (t >= 1.1875) ? ilk_atan_lo[3] : lo;
  num = (t >= 2.4375) ? -1.0 : num;
  den = (t >= 2.4375) ? t : den;
  hi = (t >= 2.4375) ? ilk_atan_hi[4] : hi;
  lo = (t >= 2.4375) ? ilk_atan_lo[4] : lo;
  double a = ilk_atan_reduced(num / den, hi, lo);
  /* x < 0 (or -0): the other half plane; then y's sign. */
  a = (copysign(1.0, x) < 0.0) ? (ilk_atan_pi[1] - (a - ilk_atan_pi_lo[1])) : a;
  return copysign(a, y);
}

/* acos(x) = atan2(sqrt((1 - x)(1 + x)), x): NaN outside [-1, 1], as C's. */
ILK_SINCOS_INLINE double ilk_acos_lane(double x) {
  return ilk_atan2_lane(sqrt((1.0 - x) * (1.0 + x)), x);
}

/* The single-call forms, which the compiler may leave as calls: the lane's
 * arithmetic to the bit, but the interval and the half plane are indices
 * into tables, not selections, which scalar code compiles to branches that
 * random arguments mispredict (closed-form IK of the UR5: 783 -> 600 ns).
 * Per interval, num = a t + b and den = c t + d give the lane's values
 * exactly (1 t + 0 is t, 0 t + 1 is 1), with t at most 4 in num so that
 * the last interval's 0 t is 0 for t = inf; the other half plane is
 * pi + (-1) (a - pi_lo), which is pi - (a - pi_lo). */
static inline double ilk_atan2(double y, double x) {
#if defined(__clang__) && !defined(ILK_FP_CONTRACT_FAST)
#pragma STDC FP_CONTRACT OFF
#endif
  static const double num_a[5] = {1.0, 2.0, 1.0, 1.0, 0.0};
  static const double num_b[5] = {0.0, -1.0, -1.0, -1.5, -1.0};
  static const double den_c[5] = {0.0, 1.0, 1.0, 1.5, 1.0};
  static const double den_d[5] = {1.0, 2.0, 1.0, 1.0, 0.0};
  static const double half_sign[2] = {1.0, -1.0};
  const double t = ilk_atan2_ratio(y, x);
  const double tn = (t < 4.0) ? t : 4.0;
  int i = 0;
  int h = 0;
  double a;
  /* Sums, not initializers: cppcheck reads `int i = c ? 1 : 0` as a
   * composite expression widened (MISRA 10.6). */
  i += (t >= 0.4375) ? 1 : 0;
  i += (t >= 0.6875) ? 1 : 0;
  i += (t >= 1.1875) ? 1 : 0;
  i += (t >= 2.4375) ? 1 : 0;
  a = ilk_atan_reduced(((num_a[i] * tn) + num_b[i]) /
                           ((den_c[i] * t) + den_d[i]),
                       ilk_atan_hi[i], ilk_atan_lo[i]);
  h += (copysign(1.0, x) < 0.0) ? 1 : 0;
  a = ilk_atan_pi[h] + (half_sign[h] * (a - ilk_atan_pi_lo[h]));
  return copysign(a, y);
}
static inline double ilk_acos(double x) {
  return ilk_atan2(sqrt((1.0 - x) * (1.0 + x)), x);
}

#endif /* ILK_C99_SINCOS_H */
