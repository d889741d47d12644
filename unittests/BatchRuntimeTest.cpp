//===- BatchRuntimeTest.cpp - The batch entry points' runtime -------------===//
//
// What generated batch code relies on: the one-lane sine and cosine equal
// the batch ones to the bit (so kernels equal single calls), in both
// runtimes; batch_run covers every configuration exactly once in chunk runs;
// batch_map and batch_pose read the documented layouts.
//
//===----------------------------------------------------------------------===//
#include <ilk/runtime/batch.h>
#include <ilk/runtime/rng.h>
#include <ilk/runtime/sincos.h>

extern "C" {
#include "../runtime/c99/ilk/ilk_sincos.h"
}

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <vector>

using namespace ilk;

namespace {
bool sameBits(double A, double B) { return std::memcmp(&A, &B, 8) == 0; }
} // namespace

// sincos_lane is sincos_batch one lane at a time, to the bit, and so is the
// C99 runtime's ilk_sincos_lane; both flag what the polynomial cannot take.
TEST(BatchRuntime, SinCosLaneIsTheBatchToTheBit) {
  Rng G(21);
  for (double Range : {0.5, 3.2, 100.0, 1e5})
    for (int I = 0; I < 20000; ++I) {
      double X[4], S[4], C[4];
      for (double &V : X)
        V = G.uniform(-Range, Range);
      sincos_batch(X, S, C);
      for (int K = 0; K < 4; ++K) {
        double Sl, Cl, Sc, Cc;
        EXPECT_EQ(sincos_lane(X[K], &Sl, &Cl), 0);
        EXPECT_EQ(ilk_sincos_lane(X[K], &Sc, &Cc), 0);
        ASSERT_TRUE(sameBits(Sl, S[K]) && sameBits(Cl, C[K])) << X[K];
        ASSERT_TRUE(sameBits(Sc, S[K]) && sameBits(Cc, C[K])) << X[K];
      }
    }
  double S, C;
  EXPECT_EQ(sincos_lane(0.0, &S, &C), 0);
  EXPECT_TRUE(sameBits(S, 0.0) && C == 1.0);
  double Z[1] = {-0.0}, Zs[1], Zc[1];
  sincos_batch(Z, Zs, Zc);
  EXPECT_EQ(sincos_lane(-0.0, &S, &C), 0);
  EXPECT_TRUE(sameBits(S, Zs[0]) && sameBits(C, Zc[0])); // signed zeros too
  for (double Bad : {1e5 * (1 + 1e-15), -2e5, double(NAN), double(INFINITY)}) {
    EXPECT_EQ(sincos_lane(Bad, &S, &C), 1) << Bad;
    EXPECT_EQ(ilk_sincos_lane(Bad, &S, &C), 1) << Bad;
  }
}

// Every configuration once, in runs of whole chunks, whatever the thread
// count.
TEST(BatchRuntime, BatchRunCoversEveryConfigurationOnce) {
  for (batch_schedule Schedule :
       {batch_schedule::contiguous, batch_schedule::balanced})
    for (std::size_t Count : {0, 1, 255, 256, 257, 1000, 5000})
      for (unsigned Threads : {0u, 1u, 2u, 3u, 8u}) {
        std::vector<std::atomic<int>> Seen(Count);
        std::atomic<int> Runs{0};
        batch_options O;
        O.threads = Threads;
        batch_run(
            Count, O,
            [&](std::size_t B, std::size_t E) {
              ++Runs;
              EXPECT_EQ(B % batch_chunk, 0u);
              EXPECT_LE(E, Count);
              for (std::size_t K = B; K < E; ++K)
                ++Seen[K];
            },
            Schedule);
        for (std::size_t K = 0; K < Count; ++K)
          ASSERT_EQ(Seen[K].load(), 1) << Count << " " << Threads << " " << K;
        const std::size_t Chunks = (Count + batch_chunk - 1) / batch_chunk;
        const std::size_t T = std::min<std::size_t>(Threads, Chunks);
        // One run on one thread. On several: contiguous, one range per
        // thread that has chunks (ceil(chunks / per-thread chunks));
        // balanced, one per chunk.
        std::size_t Want = 1;
        if (T > 1) {
          const std::size_t Per = (Chunks + T - 1) / T;
          Want = Schedule == batch_schedule::balanced
                     ? Chunks
                     : (Chunks + Per - 1) / Per;
        }
        EXPECT_EQ(std::size_t(Runs.load()), Want) << Count << " " << Threads;
      }
}

// Element (r, c) of a 6 x 3 value of configuration k at [(3r + c) * stride
// + k], or [18 k + 3r + c]; a pose's 12 elements are its top rows.
TEST(BatchRuntime, ViewsReadTheLayouts) {
  const std::size_t N = 5, Stride = 7;
  std::vector<double> Soa(18 * Stride), Aos(18 * N);
  for (std::size_t K = 0; K < N; ++K)
    for (std::size_t E = 0; E < 18; ++E)
      Soa[E * Stride + K] = Aos[K * 18 + E] = 100.0 * double(K) + double(E);
  batch_options S, A;
  S.stride = Stride;
  A.layout = batch_layout::aos;
  EXPECT_EQ(batch_stride(N, S), Stride);
  batch_options Bad;
  Bad.stride = N - 1;
  EXPECT_EQ(batch_stride(N, Bad), 0u);
  for (std::size_t K = 0; K < N; ++K) {
    Eigen::Matrix<double, 6, 3> Ms = batch_map<6, 3>(Soa.data(), K, N, S),
                                Ma = batch_map<6, 3>(Aos.data(), K, N, A);
    Eigen::Matrix<double, 6, 1> Vs = batch_map<6, 1>(Soa.data(), K, N, S);
    for (int R = 0; R < 6; ++R) {
      EXPECT_EQ(Vs(R), 100.0 * double(K) + R);
      for (int C = 0; C < 3; ++C) {
        EXPECT_EQ(Ms(R, C), 100.0 * double(K) + 3 * R + C);
        EXPECT_EQ(Ma(R, C), 100.0 * double(K) + 3 * R + C);
      }
    }
    pose_t T = batch_pose(Soa.data(), K, N, S);
    EXPECT_EQ(T(1, 3), 100.0 * double(K) + 7);
    EXPECT_EQ(T(3, 3), 1.0);
    EXPECT_EQ(T(3, 0), 0.0);
  }
}
