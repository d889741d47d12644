//===- rng.h - A deterministic random generator -----------------*- C++ -*-===//
//
// Part of the ILK runtime. IK restarts and generated tests draw from it, so
// their results are the same on every platform and standard library.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_RUNTIME_RNG_H
#define ILK_RUNTIME_RNG_H

#include <cstdint>

namespace ilk {

/// SplitMix64: tiny, fast, and the same sequence everywhere.
class Rng {
public:
  explicit Rng(std::uint64_t Seed) : State(Seed) {}
  std::uint64_t next() {
    std::uint64_t Z = (State += 0x9E3779B97F4A7C15ull);
    Z = (Z ^ (Z >> 30)) * 0xBF58476D1CE4E5B9ull;
    Z = (Z ^ (Z >> 27)) * 0x94D049BB133111EBull;
    return Z ^ (Z >> 31);
  }
  /// Uniform in [Lo, Hi).
  double uniform(double Lo, double Hi) {
    return Lo + (Hi - Lo) * (double(next() >> 11) / 9007199254740992.0);
  }

private:
  std::uint64_t State;
};

} // namespace ilk

#endif // ILK_RUNTIME_RNG_H
