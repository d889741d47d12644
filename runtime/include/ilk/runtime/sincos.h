//===- sincos.h - Sines and cosines of many angles at once ------*- C++ -*-===//
//
// Part of the ILK runtime. Generated code evaluates the sines and cosines of
// all joint angles with one call. The method is written once, in the C99
// runtime's ilk_sincos.h (which C99 packages carry): branch-free arithmetic
// that compilers vectorize for the target they compile for, no CPU dispatch
// and no dependency. These are its C++ names.
//
// Method: Cody-Waite reduction x = k pi/2 + r with pi/2 split in three parts
// (exact products k * P1 for |k| < 2^20), then fdlibm's minimax polynomials
// of degree 13 (sin) and 14 (cos) on |r| <= pi/4, and the quadrant k mod 4.
// Measured against glibc over 10^7 random angles (unittests/RuntimeTest.cpp):
// at most 1 ulp apart on |x| <= 100, at most 2 ulp for |x| <= 1e5. Beyond 1e5,
// or for non-finite inputs, the batch falls back to std::sin and std::cos.
// Angles the joint limits bound to |x| <= 7 take the _small forms: pi/2 in
// two parts and the quadrant without k mod 4 (58 operations, not 62).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_RUNTIME_SINCOS_H
#define ILK_RUNTIME_SINCOS_H

// The C runtime by its place (runtime/c99 in the source tree,
// share/ilk/runtime/c99 installed next to share/ilk/runtime/include).
#include "../../../c99/ilk/ilk_sincos.h"

namespace ilk {

/// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < N.
inline void sincos_batch(const double *X, double *S, double *C, int N) {
  ::ilk_sincos_batch(X, S, C, N);
}

/// The same over arrays of N angles.
template <int N>
inline void sincos_batch(const double (&Xs)[N], double (&Ss)[N],
                         double (&Cs)[N]) {
  ::ilk_sincos_batch(Xs, Ss, Cs, N);
}

/// sincos_batch for angles the joint limits bound to |X| <= ILK_SINCOS_SMALL
/// (7): a shorter reduction, the same accuracy; the general one for all N
/// if an angle is outside after all.
inline void sincos_small_batch(const double *X, double *S, double *C, int N) {
  ::ilk_sincos_small_batch(X, S, C, N);
}

#if defined(__GNUC__)
#define ILK_SINCOS_LANE_INLINE __attribute__((always_inline)) inline
#else
#define ILK_SINCOS_LANE_INLINE inline
#endif

/// One lane of sincos_batch, the same operations (so the same results to
/// the bit) on a scalar: *S = sin(X), *C = cos(X) for |X| <= 1e5; returns 1
/// when X is outside that range (or NaN), where the results are not
/// meaningful. The batch kernels (docs/CodeGen.md, "Batches") call it in
/// their vectorized loops, always inlined.
ILK_SINCOS_LANE_INLINE int sincos_lane(double X, double *S, double *C) {
  return ::ilk_sincos_lane(X, S, C);
}

/// One lane of sincos_small_batch: returns 1 when |X| > ILK_SINCOS_SMALL (or
/// NaN), where the results are not meaningful.
ILK_SINCOS_LANE_INLINE int sincos_small_lane(double X, double *S, double *C) {
  return ::ilk_sincos_small_lane(X, S, C);
}

} // namespace ilk

#endif // ILK_RUNTIME_SINCOS_H
