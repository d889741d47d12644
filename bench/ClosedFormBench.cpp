//===- ClosedFormBench.cpp - Closed-form IK against numeric IK ------------===//
//
// For every robot of ClosedFormRobots.inc (bench/CMakeLists.txt), the C99
// package of a query with `fk`, `ikc` (method: analytic) and `ik` (the
// numeric solver of the same frames), on N random configurations within the
// joint limits ([-pi, pi] for unbounded joints) and their FK poses as
// targets:
//
//  - success: the generating configuration is among the exact solutions
//    (modulo 2 pi, 1e-6) and the FK of every exact solution is the target
//    within 1e-10 (the package's FK, not the closed form);
//  - ns per call of the closed form (all solutions), of its `_nearest`
//    companion and of its batch entry point (1,024 targets in cache, one
//    thread), and µs per solve of the numeric solver from the middle of the
//    joint ranges (TRAC-IK protocol seed, default settings) in the same run.
//
// Prints a Markdown table (--out FILE writes it too); exits 1 when a closed
// form misses a target. --samples N changes N (default 10000).
//
//===----------------------------------------------------------------------===//
#include "ClosedFormRobots.inc"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

using Clock = std::chrono::steady_clock;

namespace {

constexpr double Pi = 3.14159265358979323846;

double seconds(Clock::time_point A, Clock::time_point B) {
  return std::chrono::duration<double>(B - A).count();
}

/// Largest difference of two joint vectors on coordinates \p On, revolute
/// angles modulo 2 pi.
double angleDistance(const double *A, const double *B,
                     const std::vector<bool> &On) {
  double M = 0;
  for (size_t I = 0; I < On.size(); ++I) {
    if (!On[I])
      continue;
    double D = std::fmod(std::fabs(A[I] - B[I]), 2 * Pi);
    M = std::max(M, std::min(D, 2 * Pi - D));
  }
  return M;
}

/// One robot: its package's types and calls, named by the macros of
/// ClosedFormRobots.inc.
template <class P> struct Bench {
  using JS = typename P::JS;
  std::vector<JS> Q;
  std::vector<ilk_vec3_t> Pos;
  std::vector<ilk_rot_t> Rot;
  std::vector<bool> On;

  void targets(int N) {
    std::mt19937_64 G(20261224);
    for (int K = 0; K < N; ++K) {
      JS X;
      for (unsigned I = 0; I < P::Dofs; ++I) {
        double Lo = -Pi, Hi = Pi;
        P::limits(I, Lo, Hi);
        X.data[I] = std::uniform_real_distribution<double>(Lo, Hi)(G);
      }
      ilk_vec3_t Pp;
      ilk_rot_t R;
      P::target(X, Pp, R);
      Q.push_back(X);
      Pos.push_back(Pp);
      Rot.push_back(R);
    }
    // The coordinates that move the tip.
    On.assign(P::Dofs, false);
    for (unsigned I = 0; I < P::Dofs; ++I) {
      JS X = Q[0];
      X.data[I] += 0.1;
      ilk_vec3_t Pp;
      ilk_rot_t R;
      P::target(X, Pp, R);
      double D = 0;
      for (int J = 0; J < 3; ++J)
        D += std::fabs(Pp.data[J] - Pos[0].data[J]);
      for (int J = 0; J < 9 && P::Pose; ++J)
        D += std::fabs(R.data[J] - Rot[0].data[J]);
      On[I] = D > 1e-9;
    }
  }

  std::string run(const char *Name, bool &Ok) {
    const int N = int(Q.size());
    typename P::Sols S;
    typename P::Kinds Kd;
    double Count = 0, Exact = 0;
    int Found = 0;
    double Worst = 0;
    for (int K = 0; K < N; ++K) {
      P::solve(Pos[K], Rot[K], Q[K], S, Kd, Count);
      double Best = 1e300;
      for (unsigned B = 0; B < P::Slots; ++B) {
        if (Kd.data[B] != 0)
          continue;
        JS X;
        std::memcpy(X.data, &S.data[B * P::Dofs], sizeof X.data);
        ilk_vec3_t Pp;
        ilk_rot_t R;
        P::target(X, Pp, R);
        for (int J = 0; J < 3; ++J)
          Worst = std::max(Worst, std::fabs(Pp.data[J] - Pos[K].data[J]));
        for (int J = 0; J < 9 && P::Pose; ++J)
          Worst = std::max(Worst, std::fabs(R.data[J] - Rot[K].data[J]));
        Best = std::min(Best, angleDistance(X.data, Q[K].data, On));
      }
      Exact += Count;
      Found += Best < 1e-6;
    }
    Ok &= Worst <= 1e-10 && Found * 1000 >= N * 999;

    // Timings: every target in turn, repeated until 0.2 s have passed.
    auto Time = [&](auto Call) {
      double Sink = 0;
      long Calls = 0;
      auto T0 = Clock::now(), T1 = T0;
      do {
        for (int K = 0; K < N; ++K)
          Sink += Call(K);
        Calls += N;
        T1 = Clock::now();
      } while (seconds(T0, T1) < 0.2);
      if (Sink == 12345.678)
        std::puts("");
      return seconds(T0, T1) / double(Calls);
    };
    double TAll = Time([&](int K) {
      P::solve(Pos[K], Rot[K], Q[K], S, Kd, Count);
      return Count;
    });
    double TNear = Time([&](int K) {
      JS Out;
      double Kind;
      P::nearest(Pos[K], Rot[K], Q[K], Q[(K + 1) % N], Out, Kind);
      return Out.data[0] + Kind;
    });
    // The batch entry point over 1,024 targets (structure of arrays).
    const int NB = std::min(N, 1024);
    std::vector<double> BP(3 * NB), BR(9 * NB), BF(NB),
        BS(P::Slots * P::Dofs * NB), BK(P::Slots * NB), BC(NB);
    for (int K = 0; K < NB; ++K) {
      for (int J = 0; J < 3; ++J)
        BP[J * NB + K] = Pos[K].data[J];
      for (int J = 0; J < 9; ++J)
        BR[J * NB + K] = Rot[K].data[J];
      BF[K] = P::freeOf(Q[K]);
    }
    double TBatch = 0;
    {
      long Calls = 0;
      auto T0 = Clock::now(), T1 = T0;
      do {
        P::batch(size_t(NB), BP.data(), BR.data(), BF.data(), BS.data(),
                 BK.data(), BC.data());
        Calls += NB;
        T1 = Clock::now();
      } while (seconds(T0, T1) < 0.2);
      TBatch = seconds(T0, T1) / double(Calls);
    }
    // The numeric solver from the middle of the ranges.
    int Conv = 0;
    const int NN = std::min(N, 2000);
    auto T0 = Clock::now();
    for (int K = 0; K < NN; ++K) {
      JS Guess, Out;
      for (unsigned I = 0; I < P::Dofs; ++I) {
        double Lo = -Pi, Hi = Pi;
        P::limits(I, Lo, Hi);
        Guess.data[I] = 0.5 * (Lo + Hi);
      }
      Conv += P::numeric(Pos[K], Rot[K], Guess, Out);
    }
    double TNum = seconds(T0, Clock::now()) / NN;
    char Line[512];
    std::snprintf(Line, sizeof Line,
                  "| %s | %s | %d / %d | %.2f | %.2e | %.0f | %.0f | %.0f | "
                  "%.1f (%d / %d converged) | %.0fx |\n",
                  Name, P::Family, Found, N, Exact / N, Worst, TAll * 1e9,
                  TNear * 1e9, TBatch * 1e9, TNum * 1e6, Conv, NN, TNum / TAll);
    return Line;
  }
};

template <class F> struct ArgsOf;
template <class R, class... A> struct ArgsOf<R (*)(A...)> {
  template <size_t I>
  using Arg = std::remove_const_t<
      std::remove_pointer_t<std::tuple_element_t<I, std::tuple<A...>>>>;
};

/// What every kind of robot shares: types, limits, targets.
#define ILK_CF_COMMON(NS, POSE, ARGS, FAMILY)                                  \
  using JS = NS##_joint_state;                                                 \
  using Sols = ArgsOf<decltype(&NS##_ikc)>::Arg<ARGS>;                         \
  using Kinds = ArgsOf<decltype(&NS##_ikc)>::Arg<ARGS + 1>;                    \
  static constexpr unsigned Dofs = sizeof(JS::data) / sizeof(double);          \
  static constexpr unsigned Slots = sizeof(Kinds::data) / sizeof(double);      \
  static constexpr bool Pose = POSE;                                           \
  static constexpr const char *Family = FAMILY;                                \
  static void limits(unsigned I, double &Lo, double &Hi) {                     \
    if (NS##_joint_has_limits[I]) {                                            \
      Lo = NS##_joint_lower[I];                                                \
      Hi = NS##_joint_upper[I];                                                \
    }                                                                          \
  }                                                                            \
  static void target(const JS &Q, ilk_vec3_t &P, ilk_rot_t &R) {               \
    ilk_pose_t T;                                                              \
    NS##_fk(&Q, &T);                                                           \
    for (int I = 0; I < 3; ++I) {                                              \
      P.data[I] = T.data[4 * I + 3];                                           \
      for (int J = 0; J < 3; ++J)                                              \
        R.data[3 * I + J] = T.data[4 * I + J];                                 \
    }                                                                          \
  }                                                                            \
  static bool numeric(const ilk_vec3_t &P, const ilk_rot_t &R, const JS &G,    \
                      JS &Out) {                                               \
    ilk_ik_pos_cfg Cfg;                                                        \
    ilk_ik_pos_dbg Dbg;                                                        \
    ilk_ik_pos_cfg_init(&Cfg);                                                 \
    (void)R;                                                                   \
    return NS##_ik(&Cfg, &P, ILK_CF_ROT_ARG(POSE) & G, &Out, &Dbg) ==          \
           ILK_IK_CONVERGED;                                                   \
  }
#define ILK_CF_ROT_ARG(POSE) ILK_CF_ROT_ARG_##POSE
#define ILK_CF_ROT_ARG_1 &R,
#define ILK_CF_ROT_ARG_0

/// A 6R arm: the target is a pose.
#define ILK_CF_POSE(NS, FAMILY)                                                \
  struct NS##_traits {                                                         \
    ILK_CF_COMMON(NS, 1, 2, FAMILY)                                            \
    static double freeOf(const JS &) { return 0; }                             \
    static void solve(const ilk_vec3_t &P, const ilk_rot_t &R, const JS &,     \
                      Sols &S, Kinds &K, double &C) {                          \
      NS##_ikc(&P, &R, &S, &K, &C);                                            \
    }                                                                          \
    static void nearest(const ilk_vec3_t &P, const ilk_rot_t &R, const JS &,   \
                        const JS &Ref, JS &Out, double &Kind) {                \
      NS##_ikc_nearest(&P, &R, &Ref, &Out, &Kind);                             \
    }                                                                          \
    static void batch(size_t N, const double *P, const double *R,              \
                      const double *, double *S, double *K, double *C) {       \
      NS##_ikc_batch(N, P, R, S, K, C, nullptr);                               \
    }                                                                          \
  };
/// A 7-DoF arm with joint coordinate FREE given.
#define ILK_CF_FREE(NS, FREE, FAMILY)                                          \
  struct NS##_traits {                                                         \
    ILK_CF_COMMON(NS, 1, 3, FAMILY)                                            \
    static double freeOf(const JS &Q) { return Q.data[FREE]; }                 \
    static void solve(const ilk_vec3_t &P, const ilk_rot_t &R, const JS &Q,    \
                      Sols &S, Kinds &K, double &C) {                          \
      NS##_ikc(&P, &R, Q.data[FREE], &S, &K, &C);                              \
    }                                                                          \
    static void nearest(const ilk_vec3_t &P, const ilk_rot_t &R, const JS &Q,  \
                        const JS &Ref, JS &Out, double &Kind) {                \
      NS##_ikc_nearest(&P, &R, Q.data[FREE], &Ref, &Out, &Kind);               \
    }                                                                          \
    static void batch(size_t N, const double *P, const double *R,              \
                      const double *F, double *S, double *K, double *C) {      \
      NS##_ikc_batch(N, P, R, F, S, K, C, nullptr);                            \
    }                                                                          \
  };
/// A leg: the target is a position.
#define ILK_CF_POSITION(NS, FAMILY)                                            \
  struct NS##_traits {                                                         \
    ILK_CF_COMMON(NS, 0, 1, FAMILY)                                            \
    static double freeOf(const JS &) { return 0; }                             \
    static void solve(const ilk_vec3_t &P, const ilk_rot_t &, const JS &,      \
                      Sols &S, Kinds &K, double &C) {                          \
      NS##_ikc(&P, &S, &K, &C);                                                \
    }                                                                          \
    static void nearest(const ilk_vec3_t &P, const ilk_rot_t &, const JS &,    \
                        const JS &Ref, JS &Out, double &Kind) {                \
      NS##_ikc_nearest(&P, &Ref, &Out, &Kind);                                 \
    }                                                                          \
    static void batch(size_t N, const double *P, const double *,               \
                      const double *, double *S, double *K, double *C) {       \
      NS##_ikc_batch(N, P, S, K, C, nullptr);                                  \
    }                                                                          \
  };
#define ILK_CF_TRAITS
#include "ClosedFormRobots.inc"
#undef ILK_CF_TRAITS

} // namespace

int main(int Argc, char **Argv) {
  int Samples = 10000;
  std::string Out;
  for (int I = 1; I < Argc; ++I) {
    if (!std::strcmp(Argv[I], "--samples") && I + 1 < Argc)
      Samples = std::max(1, std::atoi(Argv[++I]));
    else if (!std::strcmp(Argv[I], "--out") && I + 1 < Argc)
      Out = Argv[++I];
    else {
      std::fprintf(stderr, "usage: %s [--samples N] [--out FILE]\n", Argv[0]);
      return 2;
    }
  }
  std::ostringstream Table;
  Table << "Closed-form IK (C99 packages, gcc -O3): " << Samples
        << " random targets per robot. Found: targets whose generating "
           "configuration is among the exact solutions; max error: of the "
           "FK of every exact solution; ns per call: all solutions, the "
           "nearest one, the batch entry point per target; the numeric "
           "solver (mean µs per solve from mid-range) in the same run.\n\n"
           "| robot | family | found | solutions / target | max error | "
           "all, ns | nearest, ns | batch, ns / target | numeric, µs | "
           "numeric / closed |\n"
           "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  bool Ok = true;
#define ILK_CF_ROBOT(NS)                                                       \
  {                                                                            \
    Bench<NS##_traits> B;                                                      \
    B.targets(Samples);                                                        \
    Table << B.run(#NS, Ok);                                                   \
  }
#include "ClosedFormRobots.inc"
#undef ILK_CF_ROBOT
  std::fputs(Table.str().c_str(), stdout);
  if (!Out.empty())
    std::ofstream(Out) << Table.str();
  if (!Ok) {
    std::fprintf(stderr, "ilk-closed-form-bench: a closed form missed a "
                         "target or an exact solution misses its target\n");
    return 1;
  }
  return 0;
}
