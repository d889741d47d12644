//===- test-utils.h - Helpers for generated tests ---------------*- C++ -*-===//
//
// Part of the ILK runtime: deterministic random joint states, pose errors,
// timing statistics.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_RUNTIME_TEST_UTILS_H
#define ILK_RUNTIME_TEST_UTILS_H

#include "ilk/runtime/core-types.h"
#include "ilk/runtime/rng.h"
#include "ilk/runtime/rots.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace ilk {

/// Position and orientation distance between two poses.
inline void pose_error(const pose_t &A, const pose_t &B, double &Pos,
                       double &Rot) {
  Pos = (position(A) - position(B)).norm();
  Rot = orientation_distance(rot_m_t(rotation(A)), rot_m_t(rotation(B)));
}

/// Running mean, standard deviation and maximum. A NaN sample makes the
/// maximum (and the mean) NaN for good, so that no check passes on it.
struct Stats {
  double Sum = 0, SumSq = 0, Max = 0;
  size_t N = 0;
  void add(double X) {
    Sum += X;
    SumSq += X * X;
    if (N == 0 || std::isnan(X) || (!std::isnan(Max) && X > Max))
      Max = X;
    ++N;
  }
  double mean() const { return N ? Sum / N : 0; }
  double stddev() const {
    if (N < 2)
      return 0;
    double M = mean();
    return std::sqrt(std::max(0.0, (SumSq - N * M * M) / (N - 1)));
  }
};

/// Reads a tolerance given on a command line: a finite number >= 0 and
/// nothing else. False for "nan", "-1", "1e999", "0.1x".
inline bool parse_tolerance(const char *Text, double &Out) {
  char *End = nullptr;
  double V = std::strtod(Text, &End);
  if (End == Text || *End != '\0' || !std::isfinite(V) || V < 0)
    return false;
  Out = V;
  return true;
}

/// Folds the bits of \p N doubles into an FNV-1a digest \p H (start with
/// digest_init): equal digests mean bit-identical results, which is how
/// builds with different flags are compared.
constexpr uint64_t digest_init = 14695981039346656037ull;
inline uint64_t digest(uint64_t H, const double *V, size_t N) {
  for (size_t I = 0; I < N; ++I) {
    uint64_t Bits;
    std::memcpy(&Bits, &V[I], sizeof Bits);
    for (int B = 0; B < 8; ++B) {
      H ^= (Bits >> (8 * B)) & 0xFF;
      H *= 1099511628211ull;
    }
  }
  return H;
}

inline double now_ns() {
  return double(std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::steady_clock::now().time_since_epoch())
                    .count());
}

} // namespace ilk

#endif // ILK_RUNTIME_TEST_UTILS_H
