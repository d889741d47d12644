//===- batch.h - Many configurations at once --------------------*- C++ -*-===//
//
// Part of the ILK runtime: the options of the generated <solver>_batch
// entry points, the threads they run on, and views of one configuration's
// outputs as the usual Eigen types (docs/CodeGen.md, "Batches").
//
// Layout: every argument and output is an array of doubles over the batch,
// one entry per element of its type in the order an ILK literal lists them
// (row-major; a pose its top three rows, 12; a Jacobian 6 x N). In the
// structure-of-arrays layout (the default) element e of configuration k is
// at [e * stride + k]; in the array-of-structures layout at [k * E + e],
// E the type's element count.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_RUNTIME_BATCH_H
#define ILK_RUNTIME_BATCH_H

#include "core-types.h"

#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace ilk {

enum class batch_layout {
  soa, ///< element e of configuration k at [e * stride + k]
  aos, ///< at [k * E + e], E the element count of the array's type
};

struct batch_options {
  /// Threads to share the batch between (each takes the next chunk of 256
  /// configurations): results do not depend on it. 0 or 1: the calling
  /// thread only, which allocates nothing.
  unsigned threads = 1;
  batch_layout layout = batch_layout::soa;
  /// The structure-of-arrays element stride, >= count; 0: count.
  std::size_t stride = 0;
};

/// Configurations per chunk: the unit threads share.
constexpr std::size_t batch_chunk = 256;

/// The element stride of a structure-of-arrays batch of \p Count, or 0 when
/// the options are invalid (a stride below the count).
inline std::size_t batch_stride(std::size_t Count, const batch_options &O) {
  if (O.stride == 0)
    return Count;
  return O.stride >= Count ? O.stride : 0;
}

/// How batch_run shares a batch between threads. Contiguous: each thread
/// one contiguous range of whole chunks, so that threads never write next
/// to each other (forward solvers, whose configurations all cost the same:
/// alternating chunks made two threads share cache lines and pages at every
/// chunk boundary of every output array, and stream no faster than one).
/// Balanced: each thread claims the next chunk until none is left, for
/// solves of very different lengths (IK).
enum class batch_schedule { contiguous, balanced };

/// Runs Body(begin, end) over [0, Count) on up to O.threads threads (the
/// calling thread one of them), shared as \p Schedule says; every
/// configuration is computed the same whoever computes it. A thread that
/// cannot be started leaves its work to the calling thread (with exceptions
/// on; without, starting one aborts as std::thread does). Body must not
/// throw.
template <class Fn>
void batch_run(std::size_t Count, const batch_options &O, const Fn &Body,
               batch_schedule Schedule = batch_schedule::contiguous) {
  const std::size_t Chunks = (Count + batch_chunk - 1) / batch_chunk;
  std::size_t T = O.threads > 1 ? O.threads : 1;
  if (T > Chunks)
    T = Chunks;
  if (T <= 1) {
    Body(std::size_t(0), Count);
    return;
  }
  // Contiguous: thread I takes chunks [I * Per, (I + 1) * Per).
  const std::size_t Per = (Chunks + T - 1) / T;
  std::atomic<std::size_t> Next{0};
  auto Range = [&](std::size_t First, std::size_t Last) {
    const std::size_t B = First * batch_chunk, E = Last * batch_chunk;
    if (B < Count)
      Body(B, E < Count ? E : Count);
  };
  auto Work = [&](std::size_t I) {
    if (Schedule == batch_schedule::contiguous) {
      Range(I * Per, (I + 1) * Per);
      return;
    }
    for (std::size_t C = Next++; C < Chunks; C = Next++)
      Range(C, C + 1);
  };
  std::vector<std::thread> Pool;
  Pool.reserve(T - 1);
  std::size_t Started = 1;
  for (std::size_t I = 1; I < T; ++I) {
#if defined(__cpp_exceptions)
    try {
      Pool.emplace_back(Work, I);
    } catch (...) {
      break; // the calling thread takes the rest
    }
#else
    Pool.emplace_back(Work, I);
#endif
    ++Started;
  }
  Work(0);
  if (Schedule == batch_schedule::contiguous && Started < T)
    Range(Started * Per, Chunks);
  for (std::thread &Th : Pool)
    Th.join();
}

/// A view of the R x C value of configuration \p K in output (or input)
/// array \p A of a batch of \p Count: element (r, c) is A's element
/// r * C + c. Jacobians, twists, joint states, vectors and rotations are
/// used as they are: `ilk::batch_map<6, 6>(J, k, n)`.
template <int R, int C>
Eigen::Map<const Eigen::Matrix<double, R, C,
                               (C == 1 ? Eigen::ColMajor : Eigen::RowMajor)>,
           0, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>
batch_map(const double *A, std::size_t K, std::size_t Count,
          const batch_options &O = {}) {
  const bool Aos = O.layout == batch_layout::aos;
  const std::size_t S = Aos ? 1 : batch_stride(Count, O);
  const std::size_t Cfg = Aos ? std::size_t(R) * C : 1;
  // Row-major: the outer stride is between rows; a column vector's between
  // (its one) columns.
  const Eigen::Index Outer = Eigen::Index(C == 1 ? R * S : C * S);
  using M = Eigen::Map<
      const Eigen::Matrix<double, R, C,
                          (C == 1 ? Eigen::ColMajor : Eigen::RowMajor)>,
      0, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>;
  return M(A + K * Cfg, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>(
                            Outer, Eigen::Index(S)));
}

/// The pose of configuration \p K in pose array \p A (12 elements: the top
/// three rows) as a 4 x 4 homogeneous matrix.
inline pose_t batch_pose(const double *A, std::size_t K, std::size_t Count,
                         const batch_options &O = {}) {
  pose_t T;
  T.topRows<3>() = batch_map<3, 4>(A, K, Count, O);
  T.row(3) << 0.0, 0.0, 0.0, 1.0;
  return T;
}

} // namespace ilk

#endif // ILK_RUNTIME_BATCH_H
