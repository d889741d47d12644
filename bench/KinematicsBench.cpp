//===- KinematicsBench.cpp - Generated code vs Orocos KDL -----------------===//
//
// For every robot of BenchRobots.inc (bench/CMakeLists.txt): FK pose and FK
// pose + Jacobian of the tip wrt the base, by the code ILK generates at -O0
// and -O2 (Eigen C++), by the C99 back end's code (-O2), and by KDL
// (ChainFkSolverPos_recursive, ChainJntToJacSolver) on the chain built from the
// same model, cycling over the same 1000 precomputed random configurations.
// Cold calls: the same single calls in passes of 1,024 calls interleaved
// with the other contenders' passes, and one call per control cycle between
// other work, each beside its hot figure measured the same way.
// Before timing, every contender is checked against KDL on all configurations;
// the largest differences go into the output's context ("agreement/...") and
// the run fails above 1e-12.
//
//===----------------------------------------------------------------------===//
#include "BenchRobots.inc"
#include "KdlModel.h"
#include "ilk/Parse/Frontend.h"

#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <sstream>
#include <thread>
#include <tuple>
#include <type_traits>
#include <vector>

using namespace ilk;

namespace {

constexpr double Tolerance = 1e-12;
constexpr int NumConfigs = 1000;

/// What the benchmarks of one robot share.
struct RobotData {
  std::string Name;
  KdlChain Kdl;
  std::vector<Eigen::VectorXd> Q;
  std::vector<KDL::JntArray> KdlQ;
  bool Ok = true;
};

/// Loads the model, builds the KDL chain and draws the configurations
/// (uniform within joint limits, else in [-pi, pi]).
std::unique_ptr<RobotData> loadRobot(const char *Name, const char *Model,
                                     const char *Base, const char *Tip) {
  auto R = std::make_unique<RobotData>();
  R->Name = Name;
  SourceMgr SM;
  DiagEngine Diags(SM);
  ImportOptions Opts;
  Opts.ModelPath = Model;
  auto M = loadRobotModel(Opts, SM, Diags);
  std::string Err;
  if (!M || !buildKdlChain(*M, Base, Tip, R->Kdl, Err)) {
    std::fprintf(stderr, "ilk-bench: %s: %s\n", Name, Err.c_str());
    R->Ok = false;
    return R;
  }
  std::mt19937_64 G(2026);
  std::vector<int> Coords = M->getCoordJoints();
  for (int S = 0; S < NumConfigs; ++S) {
    Eigen::VectorXd Q(Coords.size());
    for (size_t I = 0; I < Coords.size(); ++I) {
      const ModelJoint &J = M->Joints[Coords[I]];
      double Lo = J.HasLimits ? J.Lower : -M_PI,
             Hi = J.HasLimits ? J.Upper : M_PI;
      Q(Eigen::Index(I)) = std::uniform_real_distribution<double>(Lo, Hi)(G);
    }
    R->Q.push_back(Q);
    R->KdlQ.emplace_back();
    R->Kdl.toKdl(Q, R->KdlQ.back());
  }
  return R;
}

/// The Jacobian type of a generated `pose_jac` (its columns are the
/// coordinates on the chain, not all of the robot's).
template <class Mc, class Js, class J>
J jacobianOf(void (*)(const Mc &, const Js &, ilk::pose_t &, J &));

/// The generated functions of one namespace, in a form templates can use.
#define ILK_BENCH_VARIANT(NS)                                                  \
  struct NS##_api {                                                            \
    using mc = NS::mc_config;                                                  \
    using js = NS::joint_state;                                                \
    using jac = decltype(jacobianOf(&NS::pose_jac));                           \
    static void pose(const mc &M, const js &Q, ilk::pose_t &T) {               \
      NS::pose(M, Q, T);                                                       \
    }                                                                          \
    static void poseJac(const mc &M, const js &Q, ilk::pose_t &T, jac &J) {    \
      NS::pose_jac(M, Q, T, J);                                                \
    }                                                                          \
    static void poseBatch(const mc &M, size_t N, const double *Q, double *T,   \
                          const ilk::batch_options &O) {                       \
      NS::pose_batch(M, N, Q, T, O);                                           \
    }                                                                          \
    static void poseJacBatch(const mc &M, size_t N, const double *Q,           \
                             double *T, double *J,                             \
                             const ilk::batch_options &O) {                    \
      NS::pose_jac_batch(M, N, Q, T, J, O);                                    \
    }                                                                          \
  };

/// The Jacobian type of a generated C99 `<ns>_pose_jac`.
template <class Js, class J>
J c99JacobianOf(void (*)(const Js *, ilk_pose_t *, J *));

/// The variants of the full build, not of the smoke one (void there): the
/// --fp-contract=fast package (_fma) and the -O2 package with the general
/// sines and cosines only (_gen, ILK_SINCOS_NO_SMALL).
#if ILK_BENCH_VARIANTS
#define ILK_BENCH_EXTRA_VARIANT(NS) ILK_BENCH_VARIANT(NS)
#define ILK_BENCH_EXTRA_API(NS) NS##_api
#else
#define ILK_BENCH_EXTRA_VARIANT(NS)
#define ILK_BENCH_EXTRA_API(NS) void
#endif

/// The C99 batch options of the C++ ones.
inline ilk_batch_options c99Options(const ilk::batch_options &O) {
  ilk_batch_options C;
  C.layout = O.layout == ilk::batch_layout::aos ? ILK_BATCH_AOS : ILK_BATCH_SOA;
  C.stride = O.stride;
  C.threads = O.threads;
  return C;
}

/// The C99 package's functions in the same form.
#define ILK_BENCH_C99(NS)                                                      \
  struct NS##_api {                                                            \
    using js = NS##_joint_state;                                               \
    using jac = decltype(c99JacobianOf(&NS##_pose_jac));                       \
    static constexpr unsigned Cols = sizeof(jac) / sizeof(double) / 6;         \
    static void pose(const js &Q, ilk_pose_t &T) { NS##_pose(&Q, &T); }        \
    static void poseJac(const js &Q, ilk_pose_t &T, jac &J) {                  \
      NS##_pose_jac(&Q, &T, &J);                                               \
    }                                                                          \
    static void poseBatch(size_t N, const double *Q, double *T,                \
                          const ilk::batch_options &O) {                       \
      const ilk_batch_options C = c99Options(O);                               \
      NS##_pose_batch(N, Q, T, &C);                                            \
    }                                                                          \
    static void poseJacBatch(size_t N, const double *Q, double *T, double *J,  \
                             const ilk::batch_options &O) {                    \
      const ilk_batch_options C = c99Options(O);                               \
      NS##_pose_jac_batch(N, Q, T, J, &C);                                     \
    }                                                                          \
  };

template <class Api>
std::vector<typename Api::js> toC99JointStates(const RobotData &R) {
  std::vector<typename Api::js> Out(R.Q.size());
  for (size_t I = 0; I < R.Q.size(); ++I)
    for (Eigen::Index C = 0; C < R.Q[I].size(); ++C)
      Out[I].data[C] = R.Q[I](C);
  return Out;
}

template <class Api>
std::vector<typename Api::js> toJointStates(const RobotData &R) {
  std::vector<typename Api::js> Out(R.Q.size());
  for (size_t I = 0; I < R.Q.size(); ++I)
    Out[I] = R.Q[I];
  return Out;
}

/// Largest differences of the variant's pose and Jacobian from KDL's.
template <class Api> void checkAgainstKdl(RobotData &R, const char *Level) {
  KDL::ChainFkSolverPos_recursive Fk(R.Kdl.Chain);
  KDL::ChainJntToJacSolver JacS(R.Kdl.Chain);
  typename Api::mc Mc;
  auto Qs = toJointStates<Api>(R);
  double Pose = 0, Jac = 0;
  for (size_t I = 0; I < Qs.size(); ++I) {
    ilk::pose_t T, T2;
    typename Api::jac J;
    Api::pose(Mc, Qs[I], T);
    Api::poseJac(Mc, Qs[I], T2, J);
    KDL::Frame F;
    KDL::Jacobian KJ(R.KdlQ[I].rows());
    Fk.JntToCart(R.KdlQ[I], F);
    JacS.JntToJac(R.KdlQ[I], KJ);
    Eigen::Matrix4d Want = toMatrix(F);
    Pose = std::max({Pose, (T - Want).cwiseAbs().maxCoeff(),
                     (T2 - Want).cwiseAbs().maxCoeff()});
    Jac = std::max(
        Jac, (Eigen::MatrixXd(J) - R.Kdl.fromKdl(KJ)).cwiseAbs().maxCoeff());
  }
  char Buf[64];
  std::snprintf(Buf, sizeof Buf, "%.3g %.3g", Pose, Jac);
  benchmark::AddCustomContext("agreement/" + R.Name + "/ilk-" + Level, Buf);
  std::fprintf(stderr, "%s ilk-%s vs KDL: pose %.3g, Jacobian %.3g\n",
               R.Name.c_str(), Level, Pose, Jac);
  if (!(Pose <= Tolerance && Jac <= Tolerance))
    R.Ok = false;
}

/// The same for the C99 package (row-major poses and Jacobians).
template <class Api> void checkC99AgainstKdl(RobotData &R) {
  KDL::ChainFkSolverPos_recursive Fk(R.Kdl.Chain);
  KDL::ChainJntToJacSolver JacS(R.Kdl.Chain);
  auto Qs = toC99JointStates<Api>(R);
  using RowMajor =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  double Pose = 0, Jac = 0;
  for (size_t I = 0; I < Qs.size(); ++I) {
    ilk_pose_t T, T2;
    typename Api::jac J;
    Api::pose(Qs[I], T);
    Api::poseJac(Qs[I], T2, J);
    KDL::Frame F;
    KDL::Jacobian KJ(R.KdlQ[I].rows());
    Fk.JntToCart(R.KdlQ[I], F);
    JacS.JntToJac(R.KdlQ[I], KJ);
    Eigen::Matrix4d Want = toMatrix(F);
    Pose = std::max(
        {Pose,
         (Eigen::Map<RowMajor>(T.data, 4, 4) - Want).cwiseAbs().maxCoeff(),
         (Eigen::Map<RowMajor>(T2.data, 4, 4) - Want).cwiseAbs().maxCoeff()});
    Jac = std::max(
        Jac, (Eigen::Map<RowMajor>(J.data, 6, Api::Cols) - R.Kdl.fromKdl(KJ))
                 .cwiseAbs()
                 .maxCoeff());
  }
  char Buf[64];
  std::snprintf(Buf, sizeof Buf, "%.3g %.3g", Pose, Jac);
  benchmark::AddCustomContext("agreement/" + R.Name + "/ilk-c99", Buf);
  std::fprintf(stderr, "%s ilk-c99 vs KDL: pose %.3g, Jacobian %.3g\n",
               R.Name.c_str(), Pose, Jac);
  if (!(Pose <= Tolerance && Jac <= Tolerance))
    R.Ok = false;
}

template <class Api>
void benchC99Pose(benchmark::State &St, const RobotData *R) {
  auto Qs = toC99JointStates<Api>(*R);
  ilk_pose_t T;
  size_t I = 0;
  for (auto _ : St) {
    Api::pose(Qs[I], T);
    benchmark::DoNotOptimize(T.data);
    benchmark::ClobberMemory();
    I = I + 1 == Qs.size() ? 0 : I + 1;
  }
}

template <class Api>
void benchC99PoseJac(benchmark::State &St, const RobotData *R) {
  auto Qs = toC99JointStates<Api>(*R);
  ilk_pose_t T;
  typename Api::jac J;
  size_t I = 0;
  for (auto _ : St) {
    Api::poseJac(Qs[I], T, J);
    benchmark::DoNotOptimize(T.data);
    benchmark::DoNotOptimize(J.data);
    benchmark::ClobberMemory();
    I = I + 1 == Qs.size() ? 0 : I + 1;
  }
}

template <class Api>
void benchIlkPose(benchmark::State &St, const RobotData *R) {
  typename Api::mc Mc;
  auto Qs = toJointStates<Api>(*R);
  ilk::pose_t T;
  size_t I = 0;
  for (auto _ : St) {
    Api::pose(Mc, Qs[I], T);
    benchmark::DoNotOptimize(T.data());
    benchmark::ClobberMemory();
    I = I + 1 == Qs.size() ? 0 : I + 1;
  }
}

template <class Api>
void benchIlkPoseJac(benchmark::State &St, const RobotData *R) {
  typename Api::mc Mc;
  auto Qs = toJointStates<Api>(*R);
  ilk::pose_t T;
  typename Api::jac J;
  size_t I = 0;
  for (auto _ : St) {
    Api::poseJac(Mc, Qs[I], T, J);
    benchmark::DoNotOptimize(T.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    I = I + 1 == Qs.size() ? 0 : I + 1;
  }
}

/// One batch call over N configurations (the robot's, repeated) per
/// iteration, on Threads threads (the entry point's own), or split by hand
/// into two halves, each a one-thread call on its own std::thread (Split:
/// what the machine gives two threads, to tell a busy machine from a weak
/// scheduler); report.py divides by N. C99: the C package's entry points
/// (OpenMP threads).
template <class Api, bool Jac, bool C99>
void benchIlkBatch(benchmark::State &St, const RobotData *R, size_t N,
                   unsigned Threads, bool Split) {
  const size_t D = R->Q.front().size();
  size_t Cols;
  if constexpr (C99)
    Cols = Api::Cols;
  else
    Cols = size_t(Api::jac::ColsAtCompileTime);
  // A stride off the powers of two, as docs/CodeGen.md advises (1,024
  // configurations at stride 1,024 alias in the L1 cache).
  const size_t S = N + 8;
  std::vector<double> Q(D * S), T(12 * S), J(Jac ? 6 * Cols * S : 0);
  for (size_t K = 0; K < N; ++K)
    for (size_t E = 0; E < D; ++E)
      Q[E * S + K] = R->Q[K % R->Q.size()](Eigen::Index(E));
  auto Run = [&](size_t Off, size_t Count, unsigned Th) {
    ilk::batch_options O;
    O.threads = Th;
    O.stride = S;
    double *JOff = Jac ? J.data() + Off : nullptr;
    if constexpr (C99) {
      if (Jac)
        Api::poseJacBatch(Count, Q.data() + Off, T.data() + Off, JOff, O);
      else
        Api::poseBatch(Count, Q.data() + Off, T.data() + Off, O);
    } else {
      static const typename Api::mc Mc;
      if (Jac)
        Api::poseJacBatch(Mc, Count, Q.data() + Off, T.data() + Off, JOff, O);
      else
        Api::poseBatch(Mc, Count, Q.data() + Off, T.data() + Off, O);
    }
  };
  for (auto _ : St) {
    if (Split) {
      std::thread Other([&] { Run(N / 2, N - N / 2, 1); });
      Run(0, N / 2, 1);
      Other.join();
    } else {
      Run(0, N, Threads);
    }
    benchmark::DoNotOptimize(T.data());
    benchmark::ClobberMemory();
  }
  St.counters["configs"] = double(N);
}

/// The largest difference between batch and single results.
template <class Api> double batchAgreement(const RobotData &R) {
  typename Api::mc Mc;
  const size_t N = R.Q.size(), D = R.Q.front().size();
  const size_t Cols = size_t(Api::jac::ColsAtCompileTime);
  std::vector<double> Q(D * N), T(12 * N), J(6 * Cols * N);
  for (size_t K = 0; K < N; ++K)
    for (size_t E = 0; E < D; ++E)
      Q[E * N + K] = R.Q[K](Eigen::Index(E));
  Api::poseJacBatch(Mc, N, Q.data(), T.data(), J.data(), {});
  double Worst = 0;
  for (size_t K = 0; K < N; ++K) {
    ilk::pose_t P;
    typename Api::jac Jk;
    typename Api::js Qk = R.Q[K];
    Api::poseJac(Mc, Qk, P, Jk);
    for (size_t E = 0; E < 12; ++E)
      Worst = std::max(Worst, std::abs(P(E / 4, E % 4) - T[E * N + K]));
    for (size_t E = 0; E < 6 * Cols; ++E)
      Worst = std::max(Worst, std::abs(Jk(E / Cols, E % Cols) - J[E * N + K]));
  }
  return Worst;
}

void benchKdlPose(benchmark::State &St, const RobotData *R) {
  KDL::ChainFkSolverPos_recursive Fk(R->Kdl.Chain);
  KDL::Frame F;
  size_t I = 0;
  for (auto _ : St) {
    Fk.JntToCart(R->KdlQ[I], F);
    benchmark::DoNotOptimize(F);
    benchmark::ClobberMemory();
    I = I + 1 == R->KdlQ.size() ? 0 : I + 1;
  }
}

void benchKdlPoseJac(benchmark::State &St, const RobotData *R) {
  KDL::ChainFkSolverPos_recursive Fk(R->Kdl.Chain);
  KDL::ChainJntToJacSolver JacS(R->Kdl.Chain);
  KDL::Frame F;
  KDL::Jacobian J(R->Kdl.Chain.getNrOfJoints());
  size_t I = 0;
  for (auto _ : St) {
    Fk.JntToCart(R->KdlQ[I], F);
    JacS.JntToJac(R->KdlQ[I], J);
    benchmark::DoNotOptimize(F);
    benchmark::DoNotOptimize(J.data.data());
    benchmark::ClobberMemory();
    I = I + 1 == R->KdlQ.size() ? 0 : I + 1;
  }
}

/// Calls per pass of the interleaved benchmarks.
constexpr int PassCalls = 1024;

/// The contenders of the interleaved benchmarks.
enum class Who { Kdl, IlkO2, IlkC99 };
constexpr Who Contenders[] = {Who::Kdl, Who::IlkO2, Who::IlkC99};

/// The data the rest of a control cycle writes: more than any L1 and half
/// of a 1 MiB L2.
constexpr size_t CycleSweepBytes = 512 * 1024;

/// How the calls of benchPasses meet other work.
enum class Mode {
  Hot,         ///< passes of calls back to back
  Interleaved, ///< each pass followed by a pass of every other contender
  CycleHot,    ///< calls timed one by one, back to back
  Cycle,       ///< one call per cycle, then the other work of the cycle
};

/// Cold calls, as in a controller, where kinematics runs once per cycle
/// between other work: each iteration is PassCalls calls of \p Measured
/// over the robot's configurations (report.py divides by PassCalls), timed
/// as one pass, and in Interleaved mode followed by an untimed pass of each
/// other contender (the protocol). The Cycle modes time each call
/// by itself (the clock's own cost, measured before, subtracted): in Cycle
/// mode each call is followed by the rest of a control cycle, a call of
/// each other contender and a write over CycleSweepBytes, which takes the
/// caches, the predictors and the TLB in between.
template <class O2, class C99, bool Jac>
void benchPasses(benchmark::State &St, const RobotData *R, Who Measured,
                 Mode M) {
  using Clock = std::chrono::steady_clock;
  KDL::ChainFkSolverPos_recursive Fk(R->Kdl.Chain);
  KDL::ChainJntToJacSolver JacS(R->Kdl.Chain);
  KDL::Frame F;
  KDL::Jacobian KJ(R->Kdl.Chain.getNrOfJoints());
  typename O2::mc Mc;
  auto Qs = toJointStates<O2>(*R);
  ilk::pose_t T;
  typename O2::jac J;
  auto Cs = toC99JointStates<C99>(*R);
  ilk_pose_t CT;
  typename C99::jac CJ;
  std::vector<double> Sweep(CycleSweepBytes / sizeof(double));
  size_t Next[3] = {0, 0, 0};
  const size_t N = Qs.size();
  auto Call = [&](Who W) {
    size_t &I = Next[int(W)];
    switch (W) {
    case Who::Kdl:
      Fk.JntToCart(R->KdlQ[I], F);
      if constexpr (Jac)
        JacS.JntToJac(R->KdlQ[I], KJ);
      benchmark::DoNotOptimize(F);
      benchmark::DoNotOptimize(KJ.data.data());
      break;
    case Who::IlkO2:
      if constexpr (Jac)
        O2::poseJac(Mc, Qs[I], T, J);
      else
        O2::pose(Mc, Qs[I], T);
      benchmark::DoNotOptimize(T.data());
      benchmark::DoNotOptimize(J.data());
      break;
    case Who::IlkC99:
      if constexpr (Jac)
        C99::poseJac(Cs[I], CT, CJ);
      else
        C99::pose(Cs[I], CT);
      benchmark::DoNotOptimize(CT.data);
      benchmark::DoNotOptimize(CJ.data);
      break;
    }
    benchmark::ClobberMemory();
    I = I + 1 == N ? 0 : I + 1;
  };
  // The clock's cost: the least of many empty timed regions.
  double ClockCost = 1;
  for (int K = 0; K < 1000; ++K) {
    const auto A = Clock::now();
    benchmark::ClobberMemory();
    const auto B = Clock::now();
    ClockCost =
        std::min(ClockCost, std::chrono::duration<double>(B - A).count());
  }
  for (auto _ : St) {
    double Time = 0;
    if (M == Mode::Hot || M == Mode::Interleaved) {
      const auto Start = Clock::now();
      for (int C = 0; C < PassCalls; ++C)
        Call(Measured);
      Time = std::chrono::duration<double>(Clock::now() - Start).count();
      if (M == Mode::Interleaved)
        for (Who W : Contenders)
          if (W != Measured)
            for (int C = 0; C < PassCalls; ++C)
              Call(W);
    } else {
      for (int C = 0; C < PassCalls; ++C) {
        const auto Start = Clock::now();
        Call(Measured);
        Time += std::chrono::duration<double>(Clock::now() - Start).count() -
                ClockCost;
        if (M == Mode::Cycle) {
          for (Who W : Contenders)
            if (W != Measured)
              Call(W);
          for (double &X : Sweep)
            X += 1.0;
          benchmark::DoNotOptimize(Sweep.data());
        }
      }
    }
    St.SetIterationTime(std::max(Time, 1e-12));
  }
}

std::vector<std::unique_ptr<RobotData>> Robots;

/// The largest difference between the batches of two builds (contraction
/// on and off), relative to max(1, |value|).
template <class A, class B> double buildAgreement(const RobotData &R) {
  typename A::mc Ma;
  typename B::mc Mb;
  const size_t N = R.Q.size(), D = R.Q.front().size();
  const size_t Cols = size_t(A::jac::ColsAtCompileTime);
  std::vector<double> Q(D * N), Ta(12 * N), Ja(6 * Cols * N), Tb(12 * N),
      Jb(6 * Cols * N);
  for (size_t K = 0; K < N; ++K)
    for (size_t E = 0; E < D; ++E)
      Q[E * N + K] = R.Q[K](Eigen::Index(E));
  A::poseJacBatch(Ma, N, Q.data(), Ta.data(), Ja.data(), {});
  B::poseJacBatch(Mb, N, Q.data(), Tb.data(), Jb.data(), {});
  double Worst = 0;
  for (size_t I = 0; I < Ta.size(); ++I)
    Worst = std::max(Worst,
                     std::abs(Ta[I] - Tb[I]) / std::max(1.0, std::abs(Tb[I])));
  for (size_t I = 0; I < Ja.size(); ++I)
    Worst = std::max(Worst,
                     std::abs(Ja[I] - Jb[I]) / std::max(1.0, std::abs(Jb[I])));
  return Worst;
}

template <class O0, class O2, class C99, class Fma, class Gen>
void registerRobot(const char *Name, const char *Model, const char *Base,
                   const char *Tip) {
  Robots.push_back(loadRobot(Name, Model, Base, Tip));
  RobotData *R = Robots.back().get();
  if (!R->Ok)
    return;
  checkAgainstKdl<O0>(*R, "O0");
  checkAgainstKdl<O2>(*R, "O2");
  checkC99AgainstKdl<C99>(*R);
  std::string N = Name;
  benchmark::RegisterBenchmark((N + "/fk/kdl").c_str(), benchKdlPose, R);
  benchmark::RegisterBenchmark((N + "/fk/ilk-O0").c_str(), benchIlkPose<O0>, R);
  benchmark::RegisterBenchmark((N + "/fk/ilk-O2").c_str(), benchIlkPose<O2>, R);
  benchmark::RegisterBenchmark((N + "/fk/ilk-c99").c_str(), benchC99Pose<C99>,
                               R);
  benchmark::RegisterBenchmark((N + "/fk+jac/kdl").c_str(), benchKdlPoseJac, R);
  benchmark::RegisterBenchmark((N + "/fk+jac/ilk-O0").c_str(),
                               benchIlkPoseJac<O0>, R);
  benchmark::RegisterBenchmark((N + "/fk+jac/ilk-O2").c_str(),
                               benchIlkPoseJac<O2>, R);
  benchmark::RegisterBenchmark((N + "/fk+jac/ilk-c99").c_str(),
                               benchC99PoseJac<C99>, R);
  // Hot and cold (interleaved) passes of single calls.
  const char *WhoName[] = {"kdl", "ilk-O2", "ilk-c99"};
  for (Who W : Contenders)
    for (auto [Tag, M] : {std::pair<const char *, Mode>{"-hot", Mode::Hot},
                          {"-cold", Mode::Interleaved},
                          {"-cyclehot", Mode::CycleHot},
                          {"-cycle", Mode::Cycle}}) {
      const std::string Name = WhoName[int(W)] + std::string(Tag);
      // Fixed iterations: with manual time, a minimum time would count
      // only the timed calls and run the untimed work for minutes.
      const int Iterations = M == Mode::Cycle ? 50 : 500;
      benchmark::RegisterBenchmark((N + "/fk/" + Name).c_str(),
                                   benchPasses<O2, C99, false>, R, W, M)
          ->UseManualTime()
          ->Iterations(Iterations);
      benchmark::RegisterBenchmark((N + "/fk+jac/" + Name).c_str(),
                                   benchPasses<O2, C99, true>, R, W, M)
          ->UseManualTime()
          ->Iterations(Iterations);
    }
  // Batches: in cache (1024 configurations) on one thread, streaming (10^6)
  // on one and two.
  const double Agree = batchAgreement<O2>(*R);
  char Buf[32];
  std::snprintf(Buf, sizeof Buf, "%.3g", Agree);
  benchmark::AddCustomContext("batch-agreement/" + N, Buf);
  if (Agree > 1e-15) {
    std::fprintf(stderr,
                 "ilk-bench: %s batch differs from single calls by %g\n", Name,
                 Agree);
    R->Ok = false;
  }
  // Contraction (--fp-contract=fast): within 2e-15 of the default build.
  if constexpr (!std::is_void_v<Fma>) {
    const double FmaAgree = buildAgreement<Fma, O2>(*R);
    std::snprintf(Buf, sizeof Buf, "%.3g", FmaAgree);
    benchmark::AddCustomContext("fma-agreement/" + N, Buf);
    if (!(FmaAgree <= 2e-15)) {
      std::fprintf(
          stderr,
          "ilk-bench: %s contracted batch differs by %g (bound 2e-15)\n", Name,
          FmaAgree);
      R->Ok = false;
    }
    for (auto [Tag, Count] : {std::pair<const char *, size_t>{"batch1k", 1024},
                              {"batch1M", 1000000}}) {
      benchmark::RegisterBenchmark((N + "/fk/fma-" + Tag).c_str(),
                                   benchIlkBatch<Fma, false, false>, R, Count,
                                   1, false);
      benchmark::RegisterBenchmark((N + "/fk+jac/fma-" + Tag).c_str(),
                                   benchIlkBatch<Fma, true, false>, R, Count, 1,
                                   false);
    }
  }
  // The general sines and cosines where the joint limits bound the angles:
  // single calls and the batch in cache, within 1e-15 of the small forms.
  if constexpr (!std::is_void_v<Gen>) {
    const double GenAgree = buildAgreement<Gen, O2>(*R);
    std::snprintf(Buf, sizeof Buf, "%.3g", GenAgree);
    benchmark::AddCustomContext("gen-agreement/" + N, Buf);
    if (!(GenAgree <= 1e-15)) {
      std::fprintf(stderr,
                   "ilk-bench: %s general sines differ by %g (bound 1e-15)\n",
                   Name, GenAgree);
      R->Ok = false;
    }
    benchmark::RegisterBenchmark((N + "/fk/gen-O2").c_str(), benchIlkPose<Gen>,
                                 R);
    benchmark::RegisterBenchmark((N + "/fk+jac/gen-O2").c_str(),
                                 benchIlkPoseJac<Gen>, R);
    benchmark::RegisterBenchmark((N + "/fk/gen-batch1k").c_str(),
                                 benchIlkBatch<Gen, false, false>, R, 1024, 1,
                                 false);
    benchmark::RegisterBenchmark((N + "/fk+jac/gen-batch1k").c_str(),
                                 benchIlkBatch<Gen, true, false>, R, 1024, 1,
                                 false);
  }
  for (auto [Tag, Count, Threads, Split] :
       {std::tuple<const char *, size_t, unsigned, bool>{"batch1k", 1024, 1,
                                                         false},
        {"batch1M", 1000000, 1, false},
        {"batch1M-2t", 1000000, 2, false},
        {"batch1M-split", 1000000, 2, true}}) {
    benchmark::RegisterBenchmark((N + "/fk/ilk-" + Tag).c_str(),
                                 benchIlkBatch<O2, false, false>, R, Count,
                                 Threads, Split);
    benchmark::RegisterBenchmark((N + "/fk+jac/ilk-" + Tag).c_str(),
                                 benchIlkBatch<O2, true, false>, R, Count,
                                 Threads, Split);
    benchmark::RegisterBenchmark((N + "/fk/c99-" + Tag).c_str(),
                                 benchIlkBatch<C99, false, true>, R, Count,
                                 Threads, Split);
    benchmark::RegisterBenchmark((N + "/fk+jac/c99-" + Tag).c_str(),
                                 benchIlkBatch<C99, true, true>, R, Count,
                                 Threads, Split);
  }
}

#define ILK_BENCH_ROBOT(Name, Model, Base, Tip)                                \
  ILK_BENCH_VARIANT(Name##_O0)                                                 \
  ILK_BENCH_VARIANT(Name##_O2)                                                 \
  ILK_BENCH_EXTRA_VARIANT(Name##_fma)                                          \
  ILK_BENCH_EXTRA_VARIANT(Name##_gen)                                          \
  ILK_BENCH_C99(Name##_c99)
#include "BenchRobots.inc"
#undef ILK_BENCH_ROBOT

} // namespace

int main(int Argc, char **Argv) {
  benchmark::Initialize(&Argc, Argv);
  if (benchmark::ReportUnrecognizedArguments(Argc, Argv))
    return 1;
#define ILK_BENCH_ROBOT(Name, Model, Base, Tip)                                \
  registerRobot<Name##_O0_api, Name##_O2_api, Name##_c99_api,                  \
                ILK_BENCH_EXTRA_API(Name##_fma),                               \
                ILK_BENCH_EXTRA_API(Name##_gen)>(#Name, Model, Base, Tip);
#include "BenchRobots.inc"
#undef ILK_BENCH_ROBOT
  bool Ok = true;
  for (const auto &R : Robots)
    Ok &= R->Ok;
  if (!Ok) {
    std::fprintf(stderr,
                 "ilk-bench: results disagree with KDL beyond %g or "
                 "a robot failed to load\n",
                 Tolerance);
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
