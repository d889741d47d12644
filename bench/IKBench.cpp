//===- IKBench.cpp - Generated IK vs Orocos KDL, TRAC-IK protocol ---------===//
//
// For every robot of IKRobots.inc (bench/CMakeLists.txt):
//
//  - Position IK, the TRAC-IK protocol: N random configurations uniform
//    within the joint limits ([-pi, pi] for unbounded joints), their FK
//    poses as targets, every solve seeded at the middle of the joint ranges,
//    1e-5 tolerance on the full pose, 5 ms budget per solve. ILK's generated
//    solver and KDL's ChainIkSolverPos_NR_JL (with ChainIkSolverVel_pinv,
//    restarted from random configurations within the limits until the
//    budget is spent, as TRAC-IK's benchmark runs it) solve the same
//    targets. A solve succeeds when the solver says so, the solution is
//    within the limits and KDL's own FK of it is within 1e-5 m and 1e-5 rad
//    of the target (checked here, independently of either solver). Success
//    rate and mean / median / p99 time per solve are printed as a Markdown
//    table (--ik-out FILE writes it too).
//  - Velocity IK: ns per call of the generated `ikvel` and of KDL's
//    ChainIkSolverVel_pinv on the same configurations and twists (Google
//    Benchmark; their agreement is checked before timing).
//
// --ik-samples N changes N (default 10000).
//
//===----------------------------------------------------------------------===//
#include "IKRobots.inc"
#include "KdlModel.h"
#include "ilk/Parse/Frontend.h"

#include <Eigen/SVD>
#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>

using namespace ilk;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double Tol = 1e-5;    // m and rad
constexpr double Budget = 5e-3; // s per solve
constexpr double Pi = 3.14159265358979323846;

struct Robot {
  std::string Name;
  RobotModel Model;
  KdlChain Kdl;
  std::vector<double> Lo, Hi; ///< per coordinate
  std::vector<bool> Bounded;
  std::vector<Eigen::VectorXd> Q; ///< sample configurations
  std::vector<KDL::Frame> Targets;
  std::vector<KDL::Twist> Twists;
  bool Ok = true;
};

std::unique_ptr<Robot> loadRobot(const char *Name, const char *Model,
                                 const char *Limits, const char *Base,
                                 const char *Tip, int Samples) {
  auto R = std::make_unique<Robot>();
  R->Name = Name;
  SourceMgr SM;
  DiagEngine Diags(SM);
  ImportOptions Opts;
  Opts.ModelPath = Model;
  Opts.JointLimitsPath = Limits;
  auto M = loadRobotModel(Opts, SM, Diags);
  std::string Err;
  if (!M || !buildKdlChain(*M, Base, Tip, R->Kdl, Err)) {
    std::fprintf(stderr, "ilk-ik-bench: %s: %s\n", Name, Err.c_str());
    R->Ok = false;
    return R;
  }
  R->Model = *M;
  std::vector<int> Coords = M->getCoordJoints();
  for (int J : Coords) {
    const ModelJoint &MJ = M->Joints[J];
    R->Bounded.push_back(MJ.HasLimits);
    R->Lo.push_back(MJ.HasLimits ? MJ.Lower : -Pi);
    R->Hi.push_back(MJ.HasLimits ? MJ.Upper : Pi);
  }
  std::mt19937_64 G(2026);
  KDL::ChainFkSolverPos_recursive Fk(R->Kdl.Chain);
  for (int S = 0; S < Samples; ++S) {
    Eigen::VectorXd Q(Coords.size());
    for (size_t I = 0; I < Coords.size(); ++I)
      Q(Eigen::Index(I)) =
          std::uniform_real_distribution<double>(R->Lo[I], R->Hi[I])(G);
    R->Q.push_back(Q);
    KDL::JntArray KQ;
    R->Kdl.toKdl(Q, KQ);
    KDL::Frame F;
    Fk.JntToCart(KQ, F);
    R->Targets.push_back(F);
    std::uniform_real_distribution<double> U(-1, 1);
    R->Twists.emplace_back(KDL::Vector(U(G), U(G), U(G)),
                           KDL::Vector(U(G), U(G), U(G)));
  }
  return R;
}

struct Stats {
  int Success = 0, Total = 0;
  std::vector<double> Us; ///< time per solve, microseconds
};

/// The target reached within Tol by the chain at \p KQ, within limits?
bool check(const Robot &R, const KDL::JntArray &KQ, const KDL::Frame &Target) {
  for (unsigned I = 0; I < KQ.rows(); ++I) {
    const KdlChain::Map &Mp = R.Kdl.Joints[I];
    double Q = (KQ(I) - Mp.Offset) / Mp.Scale;
    if (R.Bounded[Mp.Coord] &&
        (Q < R.Lo[Mp.Coord] - 1e-12 || Q > R.Hi[Mp.Coord] + 1e-12))
      return false;
  }
  KDL::ChainFkSolverPos_recursive Fk(R.Kdl.Chain);
  KDL::Frame F;
  Fk.JntToCart(KQ, F);
  KDL::Twist D = KDL::diff(F, Target);
  return D.vel.Norm() <= Tol && D.rot.Norm() <= Tol;
}

double percentile(std::vector<double> V, double P) {
  if (V.empty())
    return 0;
  std::sort(V.begin(), V.end());
  size_t I = size_t(std::ceil(P * double(V.size()))) - 1;
  return V[std::min(I, V.size() - 1)];
}

/// KDL, as TRAC-IK's benchmark runs it: NR_JL from the seed, then from
/// random configurations within the limits until the budget is spent.
Stats runKdl(const Robot &R) {
  const KDL::Chain &C = R.Kdl.Chain;
  unsigned NJ = C.getNrOfJoints();
  KDL::JntArray Lo(NJ), Hi(NJ), Seed(NJ), Out(NJ), Q(NJ);
  for (unsigned I = 0; I < NJ; ++I) {
    const KdlChain::Map &Mp = R.Kdl.Joints[I];
    double A = Mp.Scale * R.Lo[Mp.Coord] + Mp.Offset,
           B = Mp.Scale * R.Hi[Mp.Coord] + Mp.Offset;
    if (!R.Bounded[Mp.Coord])
      A = -1e9, B = 1e9; // KDL has no "unbounded"
    Lo(I) = std::min(A, B);
    Hi(I) = std::max(A, B);
    double MidA = Mp.Scale * R.Lo[Mp.Coord] + Mp.Offset,
           MidB = Mp.Scale * R.Hi[Mp.Coord] + Mp.Offset;
    Seed(I) = R.Bounded[Mp.Coord] ? 0.5 * (MidA + MidB) : 0.0;
  }
  KDL::ChainFkSolverPos_recursive Fk(C);
  KDL::ChainIkSolverVel_pinv Vel(C);
  KDL::ChainIkSolverPos_NR_JL Ik(C, Lo, Hi, Fk, Vel, 100, Tol);
  std::mt19937_64 G(7);
  Stats S;
  for (size_t T = 0; T < R.Targets.size(); ++T) {
    auto Start = Clock::now();
    Q = Seed;
    bool Ok = false;
    double El = 0;
    do {
      if (Ik.CartToJnt(Q, R.Targets[T], Out) >= 0) {
        Ok = true;
        break;
      }
      for (unsigned I = 0; I < NJ; ++I) {
        const KdlChain::Map &Mp = R.Kdl.Joints[I];
        double A = Mp.Scale * R.Lo[Mp.Coord] + Mp.Offset,
               B = Mp.Scale * R.Hi[Mp.Coord] + Mp.Offset;
        Q(I) = std::uniform_real_distribution<double>(std::min(A, B),
                                                      std::max(A, B))(G);
      }
      El = std::chrono::duration<double>(Clock::now() - Start).count();
    } while (El < Budget);
    El = std::chrono::duration<double>(Clock::now() - Start).count();
    S.Us.push_back(El * 1e6);
    ++S.Total;
    S.Success += Ok && check(R, Out, R.Targets[T]);
  }
  return S;
}

/// The generated solver of namespace NS.
template <class Api> Stats runIlk(const Robot &R) {
  typename Api::mc Mc;
  typename Api::js Seed, Q;
  for (int I = 0; I < int(Seed.size()); ++I)
    Seed(I) = R.Bounded[I] ? 0.5 * (R.Lo[I] + R.Hi[I]) : 0.0;
  ilk::ik_pos_cfg Cfg;
  Cfg.eps_pos_err_norm = Tol;
  Cfg.eps_or_err_norm = Tol;
  Cfg.max_iter = 1 << 30; // the time budget ends the solve
  Cfg.max_restarts = 1 << 30;
  Cfg.max_time = Budget;
  Stats S;
  for (size_t T = 0; T < R.Targets.size(); ++T) {
    const KDL::Frame &F = R.Targets[T];
    ilk::vector3_t P(F.p.x(), F.p.y(), F.p.z());
    ilk::rot_m_t Rot;
    for (int I = 0; I < 3; ++I)
      for (int J = 0; J < 3; ++J)
        Rot(I, J) = F.M(I, J);
    ilk::ik_pos_dbg Dbg;
    auto Start = Clock::now();
    Api::ik(Mc, Cfg, P, Rot, Seed, Q, Dbg);
    double El = std::chrono::duration<double>(Clock::now() - Start).count();
    S.Us.push_back(El * 1e6);
    ++S.Total;
    KDL::JntArray KQ;
    R.Kdl.toKdl(Eigen::VectorXd(Q), KQ);
    S.Success += Dbg.status == ilk::ik_status::converged && check(R, KQ, F);
  }
  return S;
}

std::string row(std::string Robot, const char *Who, const Stats &S) {
  if (Robot.size() > 3 && Robot.compare(Robot.size() - 3, 3, "_ik") == 0)
    Robot.resize(Robot.size() - 3); // the namespace names the robot
  double Mean = 0;
  for (double U : S.Us)
    Mean += U;
  Mean /= std::max<size_t>(1, S.Us.size());
  char Buf[256];
  std::snprintf(Buf, sizeof Buf,
                "| %s | %s | %d / %d | %.2f %% | %.1f | %.1f | %.1f |\n",
                Robot.c_str(), Who, S.Success, S.Total,
                100.0 * S.Success / std::max(1, S.Total), Mean,
                percentile(S.Us, 0.5), percentile(S.Us, 0.99));
  return Buf;
}

/// The generated functions of one namespace, in a form templates can use.
template <class Mc, class Js, class Tw>
Tw twistOf(void (*)(const Mc &, const Js &, const Tw &, Js &,
                    ilk::ik_vel_dbg *));

#define ILK_IK_ROBOT(NS, Model, Limits, Base, Tip)                             \
  struct NS##_api {                                                            \
    using mc = NS::mc_config;                                                  \
    using js = NS::joint_state;                                                \
    static void ik(const mc &M, const ilk::ik_pos_cfg &C,                      \
                   const ilk::vector3_t &P, const ilk::rot_m_t &R,             \
                   const js &G, js &Q, ilk::ik_pos_dbg &D) {                   \
      NS::ik(M, C, P, R, G, Q, D);                                             \
    }                                                                          \
    static void ikvel(const mc &M, const js &Q, const ilk::twist_t &V,         \
                      js &Qd) {                                                \
      NS::ikvel(M, Q, V, Qd);                                                  \
    }                                                                          \
    static void ikBatch(const mc &M, const ilk::ik_pos_cfg &C, size_t N,       \
                        const double *P, const double *R, const double *G,     \
                        double *Q, ilk::ik_status *St,                         \
                        const ilk::batch_options &O) {                         \
      NS::ik_batch(M, C, N, P, R, G, Q, St, O);                                \
    }                                                                          \
  };                                                                           \
  /* The C99 package of the same query: the C IK core on the C99 FK. */        \
  struct NS##_c99api {                                                         \
    struct mc {};                                                              \
    using js = NS::joint_state;                                                \
    static void ik(const mc &, const ilk::ik_pos_cfg &C,                       \
                   const ilk::vector3_t &P, const ilk::rot_m_t &R,             \
                   const js &G, js &Q, ilk::ik_pos_dbg &D) {                   \
      ilk_ik_pos_cfg Cc = ilk::to_c(C);                                        \
      ilk_vec3_t Pc;                                                           \
      ilk_rot_t Rc;                                                            \
      NS##_c99_joint_state Gc, Qc;                                             \
      for (int I = 0; I < 3; ++I)                                              \
        Pc.data[I] = P(I);                                                     \
      for (int I = 0; I < 9; ++I)                                              \
        Rc.data[I] = R(I / 3, I % 3);                                          \
      for (int I = 0; I < int(G.size()); ++I)                                  \
        Gc.data[I] = G(I);                                                     \
      ilk_ik_pos_dbg Dc;                                                       \
      NS##_c99_ik(&Cc, &Pc, &Rc, &Gc, &Qc, &Dc);                               \
      for (int I = 0; I < int(Q.size()); ++I)                                  \
        Q(I) = Qc.data[I];                                                     \
      D = ilk::from_c(Dc);                                                     \
    }                                                                          \
  };
#include "IKRobots.inc"
#undef ILK_IK_ROBOT

std::vector<std::unique_ptr<Robot>> Robots;

template <class Api> void benchIlkVel(benchmark::State &St, const Robot *R) {
  typename Api::mc Mc;
  std::vector<typename Api::js> Qs(R->Q.size());
  std::vector<ilk::twist_t> Vs(R->Q.size());
  for (size_t I = 0; I < Qs.size(); ++I) {
    Qs[I] = R->Q[I];
    const KDL::Twist &T = R->Twists[I];
    Vs[I] << T.rot.x(), T.rot.y(), T.rot.z(), T.vel.x(), T.vel.y(), T.vel.z();
  }
  typename Api::js Qd;
  size_t I = 0;
  for (auto _ : St) {
    Api::ikvel(Mc, Qs[I], Vs[I], Qd);
    benchmark::DoNotOptimize(Qd.data());
    benchmark::ClobberMemory();
    I = I + 1 == Qs.size() ? 0 : I + 1;
  }
}

void benchKdlVel(benchmark::State &St, const Robot *R) {
  KDL::ChainIkSolverVel_pinv Vel(R->Kdl.Chain);
  std::vector<KDL::JntArray> Qs(R->Q.size());
  for (size_t I = 0; I < Qs.size(); ++I)
    R->Kdl.toKdl(R->Q[I], Qs[I]);
  KDL::JntArray Qd(R->Kdl.Chain.getNrOfJoints());
  size_t I = 0;
  for (auto _ : St) {
    Vel.CartToJnt(Qs[I], R->Twists[I], Qd);
    benchmark::DoNotOptimize(Qd.data.data());
    benchmark::ClobberMemory();
    I = I + 1 == Qs.size() ? 0 : I + 1;
  }
}

/// Largest difference of the joint velocities from KDL's (both are the
/// least-squares solution away from singularities).
template <class Api> double velAgreement(const Robot &R) {
  typename Api::mc Mc;
  KDL::ChainIkSolverVel_pinv Vel(R.Kdl.Chain);
  double Worst = 0;
  for (size_t I = 0; I < std::min<size_t>(R.Q.size(), 1000); ++I) {
    typename Api::js Q, Qd;
    Q = R.Q[I];
    const KDL::Twist &T = R.Twists[I];
    ilk::twist_t V;
    V << T.rot.x(), T.rot.y(), T.rot.z(), T.vel.x(), T.vel.y(), T.vel.z();
    Api::ikvel(Mc, Q, V, Qd);
    KDL::JntArray KQ, KQd(R.Kdl.Chain.getNrOfJoints());
    R.Kdl.toKdl(R.Q[I], KQ);
    Vel.CartToJnt(KQ, T, KQd);
    // Compare away from singularities only: there the two damp differently.
    KDL::ChainJntToJacSolver JS(R.Kdl.Chain);
    KDL::Jacobian J(R.Kdl.Chain.getNrOfJoints());
    JS.JntToJac(KQ, J);
    Eigen::JacobiSVD<Eigen::MatrixXd> Svd(J.data);
    if (Svd.singularValues().minCoeff() < 0.05)
      continue;
    for (unsigned K = 0; K < KQd.rows(); ++K)
      Worst = std::max(Worst, std::abs(KQd(K) - Qd(R.Kdl.Joints[K].Coord)));
  }
  return Worst;
}

/// Batched position IK on the protocol's targets: solves per second on
/// \p Threads threads (the protocol's settings, time budget included), and
/// whether the batch equals single solves to the bit (checked with an
/// iteration budget instead, which makes solves deterministic).
template <class Api> std::string runIlkBatch(const Robot &R, bool &Ok) {
  typename Api::mc Mc;
  const size_t N = R.Targets.size();
  typename Api::js Seed;
  const size_t D = size_t(Seed.size());
  for (int I = 0; I < int(D); ++I)
    Seed(I) = R.Bounded[I] ? 0.5 * (R.Lo[I] + R.Hi[I]) : 0.0;
  std::vector<double> P(3 * N), Rot(9 * N), G(D * N), Q(D * N);
  std::vector<ilk::ik_status> St(N);
  for (size_t T = 0; T < N; ++T) {
    const KDL::Frame &F = R.Targets[T];
    for (size_t I = 0; I < 3; ++I)
      P[I * N + T] = F.p(int(I));
    for (size_t I = 0; I < 9; ++I)
      Rot[I * N + T] = F.M(int(I / 3), int(I % 3));
    for (size_t I = 0; I < D; ++I)
      G[I * N + T] = Seed(int(I));
  }
  ilk::ik_pos_cfg Cfg;
  Cfg.eps_pos_err_norm = Tol;
  Cfg.eps_or_err_norm = Tol;
  Cfg.max_iter = 1 << 30;
  Cfg.max_restarts = 1 << 30;
  Cfg.max_time = Budget;
  // The single solve of target T, read from the batch's arrays (with the
  // settings Cfg has at the call).
  auto solveOne = [&](size_t T, typename Api::js &Out, ilk::ik_pos_dbg &Dbg) {
    ilk::vector3_t Pt;
    ilk::rot_m_t Rt;
    for (int I = 0; I < 9; ++I)
      Rt(I / 3, I % 3) = Rot[size_t(I) * N + T];
    for (int I = 0; I < 3; ++I)
      Pt(I) = P[size_t(I) * N + T];
    Api::ik(Mc, Cfg, Pt, Rt, Seed, Out, Dbg);
  };
  double PerSec[3] = {0, 0, 0};
  for (unsigned Th = 1; Th <= 2; ++Th) {
    ilk::batch_options O;
    O.threads = Th;
    auto Start = Clock::now();
    Api::ikBatch(Mc, Cfg, N, P.data(), Rot.data(), G.data(), Q.data(),
                 St.data(), O);
    PerSec[Th] =
        double(N) / std::chrono::duration<double>(Clock::now() - Start).count();
  }
  // Single solves, one thread, for the same count.
  {
    auto Start = Clock::now();
    for (size_t T = 0; T < N; ++T) {
      typename Api::js Out;
      ilk::ik_pos_dbg Dbg;
      solveOne(T, Out, Dbg);
    }
    PerSec[0] =
        double(N) / std::chrono::duration<double>(Clock::now() - Start).count();
  }
  // Identity with single solves, on two threads.
  Cfg.max_iter = 200;
  Cfg.max_restarts = 20;
  Cfg.max_time = 0;
  ilk::batch_options O;
  O.threads = 2;
  Api::ikBatch(Mc, Cfg, N, P.data(), Rot.data(), G.data(), Q.data(), St.data(),
               O);
  size_t Same = 0;
  for (size_t T = 0; T < N; ++T) {
    typename Api::js Out;
    ilk::ik_pos_dbg Dbg;
    solveOne(T, Out, Dbg);
    bool Eq = Dbg.status == St[T];
    for (size_t I = 0; I < D; ++I)
      Eq &= Out(int(I)) == Q[I * N + T];
    Same += Eq;
  }
  Ok &= Same == N;
  std::string Name = R.Name;
  if (Name.size() > 3 && Name.compare(Name.size() - 3, 3, "_ik") == 0)
    Name.resize(Name.size() - 3);
  char Buf[256];
  std::snprintf(Buf, sizeof Buf,
                "| %s | %.0f | %.0f | %.0f | %.2f× | %zu / %zu |\n",
                Name.c_str(), PerSec[0], PerSec[1], PerSec[2],
                PerSec[2] / PerSec[1], Same, N);
  return Buf;
}

} // namespace

int main(int Argc, char **Argv) {
  int Samples = 10000;
  std::string Out;
  std::vector<char *> Rest = {Argv[0]};
  for (int I = 1; I < Argc; ++I) {
    if (!std::strcmp(Argv[I], "--ik-samples") && I + 1 < Argc)
      Samples = std::max(1, std::atoi(Argv[++I]));
    else if (!std::strcmp(Argv[I], "--ik-out") && I + 1 < Argc)
      Out = Argv[++I];
    else
      Rest.push_back(Argv[I]);
  }
  int RC = int(Rest.size());
  benchmark::Initialize(&RC, Rest.data());
  if (benchmark::ReportUnrecognizedArguments(RC, Rest.data()))
    return 1;
  std::ostringstream Table;
  Table << "Position IK, TRAC-IK protocol: " << Samples
        << " random targets per robot, seed at mid-range, 1e-5 m / 1e-5 rad, "
           "5 ms budget. Times in microseconds per solve.\n\n"
           "| robot | solver | solved | success | mean | median | p99 |\n"
           "|---|---|---:|---:|---:|---:|---:|\n";
  std::ostringstream Batch;
  Batch << "\nBatched position IK (`ik_batch`) on the same targets and "
           "settings: solves per second.\n\n"
           "| robot | single solves, 1 thread | batch, 1 thread | batch, 2 "
           "threads | 2 threads speed-up | batch = single (bits, status) "
           "|\n|---|---:|---:|---:|---:|---:|\n";
  bool Ok = true;
#define ILK_IK_ROBOT(NS, Model, Limits, Base, Tip)                             \
  {                                                                            \
    Robots.push_back(loadRobot(#NS, Model, Limits, Base, Tip, Samples));       \
    Robot *R = Robots.back().get();                                            \
    Ok &= R->Ok;                                                               \
    if (R->Ok) {                                                               \
      double Agree = velAgreement<NS##_api>(*R);                               \
      std::fprintf(stderr, "%s ikvel vs KDL pinv: %.3g rad/s\n", #NS, Agree);  \
      Ok &= Agree <= 1e-9;                                                     \
      Table << row(#NS, "ILK", runIlk<NS##_api>(*R));                          \
      Table << row(#NS, "ILK C99", runIlk<NS##_c99api>(*R));                   \
      Table << row(#NS, "KDL NR_JL", runKdl(*R));                              \
      Batch << runIlkBatch<NS##_api>(*R, Ok);                                  \
      benchmark::RegisterBenchmark(#NS "/ikvel/kdl", benchKdlVel, R);          \
      benchmark::RegisterBenchmark(#NS "/ikvel/ilk", benchIlkVel<NS##_api>,    \
                                   R);                                         \
    }                                                                          \
  }
#include "IKRobots.inc"
#undef ILK_IK_ROBOT
  Table << Batch.str();
  std::fputs(Table.str().c_str(), stdout);
  std::fflush(stdout);
  if (!Out.empty())
    std::ofstream(Out) << Table.str();
  if (!Ok) {
    std::fprintf(stderr, "ilk-ik-bench: a robot failed to load, ikvel "
                         "disagrees with KDL or ik_batch with single solves\n");
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
