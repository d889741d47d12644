//===- python_kernel_timer.cpp - The C++ batch kernels, for python_bench --===//
//
// Times <robot>::pose_batch and pose_jac_batch of the package ROBOT_HEADER
// (namespace ROBOT_NS) in C++, on structure-of-arrays inputs allocated once:
// the reference the Python bindings are measured against
// (bench/python_bench.py). Prints "<op> <count> <ns per configuration>".
//
//===----------------------------------------------------------------------===//
#include ROBOT_HEADER

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace R = ROBOT_NS;

template <class Fn> static double nsPerConfig(std::size_t N, Fn &&Run) {
  using Clock = std::chrono::steady_clock;
  double Best = 1e300;
  for (int Rep = 0; Rep < 5; ++Rep) {
    std::size_t Calls = 0;
    auto T0 = Clock::now();
    double S;
    do {
      Run();
      ++Calls;
      S = std::chrono::duration<double>(Clock::now() - T0).count();
    } while (S < 0.1);
    Best = std::min(Best, S / double(Calls) / double(N) * 1e9);
  }
  return Best;
}

int main(int Argc, char **Argv) {
  const R::mc_config MC;
  const std::size_t Dofs = R::joint_state::RowsAtCompileTime;
  std::mt19937_64 Gen(1);
  std::uniform_real_distribution<double> U(-3.0, 3.0);
  for (int I = 1; I < Argc; ++I) {
    const std::size_t N = std::strtoul(Argv[I], nullptr, 10);
    std::vector<double> Q(Dofs * N), T(12 * N), J(6 * Dofs * N);
    for (double &X : Q)
      X = U(Gen);
    std::printf("pose %zu %.2f\n", N, nsPerConfig(N, [&] {
                  R::pose_batch(MC, N, Q.data(), T.data());
                }));
    std::printf("pose_jac %zu %.2f\n", N, nsPerConfig(N, [&] {
                  R::pose_jac_batch(MC, N, Q.data(), T.data(), J.data());
                }));
  }
  return 0;
}
