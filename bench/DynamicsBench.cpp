//===- DynamicsBench.cpp - Generated dynamics against KDL and MuJoCo ------===//
//
// For every robot of DynamicsRobots.inc (bench/CMakeLists.txt), the C99
// package (-O2) of bench/robots/dynamics.dtdsl (ID, Gravity, Bias,
// MassMatrix, FD) against the references that read the same file, in one
// binary, on the same 1000 random states:
//
//  - KDL on serial models (the chain from the root to the one leaf, built
//    from ILK's model with the links' inertias, test/support/KdlModel.h):
//    ChainIdSolver_RNE (ID), ChainDynParam (gravity, mass matrix),
//    ChainFdSolver_RNE (FD);
//  - KDL's TreeIdSolver_RNE on URDF trees (test/support/KdlUrdf.h): ID and
//    gravity;
//  - MuJoCo 2.2.2 on MJCF models (test/support/MujocoLoad.h): what mj_rne
//    needs and mj_rne (ID, gravity), mj_crb and mj_fullM (mass matrix),
//    mj_crb, mj_factorM, mj_rne and mj_solveM (FD, the smooth dynamics of
//    mj_forward without constraints).
//
// Every pair is first checked to agree (1e-6 relative: MuJoCo diagonalizes
// a fullinertia to ~1e-7; unittests check tighter); then ns per call, the
// ratio, and ILK's op count (ilk-opt -O2 --stats). Prints a Markdown table
// (--out FILE writes it too); exits 1 on disagreement. --samples N: states;
// --check-only: agreement without timing (the test suite's smoke run).
//
//===----------------------------------------------------------------------===//
#include "DynamicsRobots.inc"
#include "KdlModel.h"
#include "KdlUrdf.h"
#include "MujocoLoad.h"
#include "ilk/Parse/Frontend.h"

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace ilk;
using Clock = std::chrono::steady_clock;

namespace {

int Samples = 1000;
bool CheckOnly = false;
bool Failed = false;
std::ostringstream Table;
volatile double Sink = 0;

/// ns per call of \p F over \p N states (repeated for at least 0.2 s).
template <class Fn> double timeNs(int N, Fn &&F) {
  for (int I = 0; I < N; ++I)
    F(I);
  long Calls = 0;
  auto T0 = Clock::now();
  double S = 0;
  do {
    for (int I = 0; I < N; ++I)
      F(I);
    Calls += N;
    S = std::chrono::duration<double>(Clock::now() - T0).count();
  } while (S < 0.2);
  return 1e9 * S / double(Calls);
}

double relErr(const Eigen::VectorXd &A, const Eigen::VectorXd &Ref) {
  double Scale = std::max(1.0, Ref.cwiseAbs().maxCoeff());
  return (A - Ref).cwiseAbs().maxCoeff() / Scale;
}

/// Op counts per function from `ilk-opt -O2 --stats` (lines "fn: ...
/// ops=N").
std::map<std::string, long> readStats(const char *Path) {
  std::map<std::string, long> Out;
  std::ifstream In(Path);
  std::string Line;
  while (std::getline(In, Line)) {
    size_t C = Line.find(':'), O = Line.find("ops=");
    if (C != std::string::npos && O != std::string::npos)
      Out[Line.substr(0, C)] = std::atol(Line.c_str() + O + 4);
  }
  return Out;
}

void row(const char *Robot, const char *Ref, const char *Op, long Ops,
         double Ilk, double Other, double Diff) {
  char Buf[256];
  if (CheckOnly)
    std::snprintf(Buf, sizeof Buf,
                  "| %s | %s | %s | %ld | - | - | - | %.2g |\n", Robot, Ref, Op,
                  Ops, Diff);
  else
    std::snprintf(Buf, sizeof Buf,
                  "| %s | %s | %s | %ld | %.1f | %.1f | %.1f× | %.2g |\n",
                  Robot, Ref, Op, Ops, Ilk, Other, Other / Ilk, Diff);
  Table << Buf;
  std::fputs(Buf, stdout);
  std::fflush(stdout);
  if (!(Diff <= 1e-6)) {
    std::fprintf(stderr, "ilk-dynamics-bench: %s %s disagrees with %s: %g\n",
                 Robot, Op, Ref, Diff);
    Failed = true;
  }
}

std::optional<RobotModel> load(const char *Path) {
  SourceMgr SM;
  DiagEngine Diags(SM);
  ImportOptions Opts;
  Opts.ModelPath = Path;
  return loadRobotModel(Opts, SM, Diags);
}

/// Random states: q within the joint limits ([-pi, pi] else), qd, qdd and
/// tau in [-2, 2].
struct States {
  std::vector<Eigen::VectorXd> Q, Qd, Qdd;
  States(const RobotModel &M, int N) {
    std::mt19937_64 G(2026);
    std::uniform_real_distribution<double> U(-2, 2);
    std::vector<int> Coords = M.getCoordJoints();
    for (int S = 0; S < N; ++S) {
      Eigen::VectorXd X(Coords.size()), V(Coords.size()), A(Coords.size());
      for (size_t I = 0; I < Coords.size(); ++I) {
        const ModelJoint &J = M.Joints[size_t(Coords[I])];
        double Lo = J.HasLimits ? J.Lower : -M_PI,
               Hi = J.HasLimits ? J.Upper : M_PI;
        X(Eigen::Index(I)) = std::uniform_real_distribution<double>(Lo, Hi)(G);
        V(Eigen::Index(I)) = U(G);
        A(Eigen::Index(I)) = U(G);
      }
      Q.push_back(X);
      Qd.push_back(V);
      Qdd.push_back(A);
    }
  }
};

template <class T> void put(T &Dst, const Eigen::VectorXd &V) {
  for (Eigen::Index I = 0; I < V.size(); ++I)
    Dst.data[I] = V(I);
}
template <class T> Eigen::VectorXd get(const T &Src, int N) {
  Eigen::VectorXd V(N);
  for (int I = 0; I < N; ++I)
    V(I) = Src.data[I];
  return V;
}

/// The generated functions of a fixed-base package.
template <class JS, class MM> struct Fixed {
  void (*Id)(const JS *, const JS *, const JS *, JS *);
  void (*Grav)(const JS *, JS *);
  void (*Bias)(const JS *, const JS *, JS *);
  void (*Mm)(const JS *, MM *);
  void (*Fd)(const JS *, const JS *, const JS *, JS *);
};

template <class JS, class MM>
Fixed<JS, MM> fixed(void (*Id)(const JS *, const JS *, const JS *, JS *),
                    void (*Grav)(const JS *, JS *),
                    void (*Bias)(const JS *, const JS *, JS *),
                    void (*Mm)(const JS *, MM *),
                    void (*Fd)(const JS *, const JS *, const JS *, JS *)) {
  return {Id, Grav, Bias, Mm, Fd};
}

/// Each state as the package's structs.
template <class JS> struct Packed { std::vector<JS> Q, Qd, Qdd, Tau; };

template <class JS, class MM>
Packed<JS> pack(const States &St, const Fixed<JS, MM> &P) {
  Packed<JS> Out;
  for (size_t S = 0; S < St.Q.size(); ++S) {
    JS A, B, C, T;
    put(A, St.Q[S]);
    put(B, St.Qd[S]);
    put(C, St.Qdd[S]);
    P.Id(&A, &B, &C, &T);
    Out.Q.push_back(A);
    Out.Qd.push_back(B);
    Out.Qdd.push_back(C);
    Out.Tau.push_back(T);
  }
  return Out;
}

template <class JS, class MM>
void runKdl(const char *Name, const char *Model, const char *Stats,
            const Fixed<JS, MM> &P) {
  auto M = load(Model);
  if (!M) {
    std::fprintf(stderr, "ilk-dynamics-bench: cannot load %s\n", Model);
    Failed = true;
    return;
  }
  // The chain from the root to the one leaf (the model is serial).
  int Leaf = 0;
  while (!M->Links[size_t(Leaf)].ChildJoints.empty())
    Leaf = M->Joints[size_t(M->Links[size_t(Leaf)].ChildJoints[0])].Child;
  KdlChain K;
  std::string Err;
  if (!buildKdlChain(*M, M->Links[0].Name, M->Links[size_t(Leaf)].Name, K,
                     Err)) {
    std::fprintf(stderr, "ilk-dynamics-bench: %s: %s\n", Name, Err.c_str());
    Failed = true;
    return;
  }
  const int N = int(M->getNumDofs());
  const unsigned KN = K.Chain.getNrOfJoints();
  States St(*M, Samples);
  Packed<JS> Pk = pack(St, P);
  const size_t NS = static_cast<size_t>(Samples);
  std::vector<KDL::JntArray> Kq(NS), Kqd(NS), Kqdd(NS), Ktau(NS);
  for (int S = 0; S < Samples; ++S) {
    K.toKdl(St.Q[size_t(S)], Kq[size_t(S)]);
    K.toKdl(St.Qd[size_t(S)], Kqd[size_t(S)]);
    K.toKdl(St.Qdd[size_t(S)], Kqdd[size_t(S)]);
    Ktau[size_t(S)].resize(KN);
    for (unsigned I = 0; I < KN; ++I)
      Ktau[size_t(S)](I) = Pk.Tau[size_t(S)].data[I];
  }
  KDL::Vector G(0, 0, -9.81);
  KDL::ChainIdSolver_RNE Id(K.Chain, G);
  KDL::ChainDynParam Dyn(K.Chain, G);
  KDL::ChainFdSolver_RNE Fd(K.Chain, G);
  KDL::Wrenches Ext(K.Chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray Out(KN);
  KDL::JntSpaceInertiaMatrix H(KN);
  auto Ops = readStats(Stats);
  double DId = 0, DG = 0, DM = 0, DFd = 0;
  for (int S = 0; S < Samples; ++S) {
    size_t U = size_t(S);
    JS R;
    MM Mm;
    P.Id(&Pk.Q[U], &Pk.Qd[U], &Pk.Qdd[U], &R);
    Id.CartToJnt(Kq[U], Kqd[U], Kqdd[U], Ext, Out);
    DId = std::max(DId, relErr(get(R, N), Out.data));
    P.Grav(&Pk.Q[U], &R);
    Dyn.JntToGravity(Kq[U], Out);
    DG = std::max(DG, relErr(get(R, N), Out.data));
    P.Mm(&Pk.Q[U], &Mm);
    Dyn.JntToMass(Kq[U], H);
    DM =
        std::max(DM, relErr(get(Mm, N * N),
                            Eigen::Map<Eigen::VectorXd>(H.data.data(), N * N)));
    P.Fd(&Pk.Q[U], &Pk.Qd[U], &Pk.Tau[U], &R);
    Fd.CartToJnt(Kq[U], Kqd[U], Ktau[U], Ext, Out);
    DFd = std::max(DFd, relErr(get(R, N), Out.data));
  }
  double T[8] = {0};
  if (!CheckOnly) {
    JS R;
    MM Mm;
    T[0] = timeNs(Samples, [&](int S) {
      P.Id(&Pk.Q[size_t(S)], &Pk.Qd[size_t(S)], &Pk.Qdd[size_t(S)], &R);
      Sink = Sink + R.data[0];
    });
    T[1] = timeNs(Samples, [&](int S) {
      Id.CartToJnt(Kq[size_t(S)], Kqd[size_t(S)], Kqdd[size_t(S)], Ext, Out);
      Sink = Sink + Out(0);
    });
    T[2] = timeNs(Samples, [&](int S) {
      P.Grav(&Pk.Q[size_t(S)], &R);
      Sink = Sink + R.data[0];
    });
    T[3] = timeNs(Samples, [&](int S) {
      Dyn.JntToGravity(Kq[size_t(S)], Out);
      Sink = Sink + Out(0);
    });
    T[4] = timeNs(Samples, [&](int S) {
      P.Mm(&Pk.Q[size_t(S)], &Mm);
      Sink = Sink + Mm.data[0];
    });
    T[5] = timeNs(Samples, [&](int S) {
      Dyn.JntToMass(Kq[size_t(S)], H);
      Sink = Sink + H(0, 0);
    });
    T[6] = timeNs(Samples, [&](int S) {
      P.Fd(&Pk.Q[size_t(S)], &Pk.Qd[size_t(S)], &Pk.Tau[size_t(S)], &R);
      Sink = Sink + R.data[0];
    });
    T[7] = timeNs(Samples, [&](int S) {
      Fd.CartToJnt(Kq[size_t(S)], Kqd[size_t(S)], Ktau[size_t(S)], Ext, Out);
      Sink = Sink + Out(0);
    });
  }
  row(Name, "KDL", "ID", Ops["id"], T[0], T[1], DId);
  row(Name, "KDL", "gravity", Ops["grav"], T[2], T[3], DG);
  row(Name, "KDL", "mass matrix", Ops["mm"], T[4], T[5], DM);
  row(Name, "KDL", "FD", Ops["fd"], T[6], T[7], DFd);
}

template <class JS, class MM>
void runKdlTree(const char *Name, const char *Model, const char *Stats,
                const Fixed<JS, MM> &P) {
  auto M = load(Model);
  KdlTreeDynamics K;
  std::string Err;
  if (!M || !K.load(Model, *M, Err)) {
    std::fprintf(stderr, "ilk-dynamics-bench: %s: %s\n", Name, Err.c_str());
    Failed = true;
    return;
  }
  const int N = int(M->getNumDofs());
  States St(*M, Samples);
  Packed<JS> Pk = pack(St, P);
  Eigen::VectorXd Zero = Eigen::VectorXd::Zero(N);
  auto Ops = readStats(Stats);
  double DId = 0, DG = 0;
  for (int S = 0; S < Samples; ++S) {
    size_t U = size_t(S);
    JS R;
    P.Id(&Pk.Q[U], &Pk.Qd[U], &Pk.Qdd[U], &R);
    DId = std::max(DId,
                   relErr(get(R, N), K.id(St.Q[U], St.Qd[U], St.Qdd[U], 9.81)));
    P.Grav(&Pk.Q[U], &R);
    DG = std::max(DG, relErr(get(R, N), K.id(St.Q[U], Zero, Zero, 9.81)));
  }
  double T[4] = {0};
  if (!CheckOnly) {
    JS R;
    T[0] = timeNs(Samples, [&](int S) {
      P.Id(&Pk.Q[size_t(S)], &Pk.Qd[size_t(S)], &Pk.Qdd[size_t(S)], &R);
      Sink = Sink + R.data[0];
    });
    Eigen::VectorXd Ko(N);
    T[1] = timeNs(Samples, [&](int S) {
      K.id(St.Q[size_t(S)], St.Qd[size_t(S)], St.Qdd[size_t(S)], Ko);
      Sink = Sink + Ko(0);
    });
    T[2] = timeNs(Samples, [&](int S) {
      P.Grav(&Pk.Q[size_t(S)], &R);
      Sink = Sink + R.data[0];
    });
    T[3] = timeNs(Samples, [&](int S) {
      K.id(St.Q[size_t(S)], Zero, Zero, Ko);
      Sink = Sink + Ko(0);
    });
  }
  row(Name, "KDL tree", "ID", Ops["id"], T[0], T[1], DId);
  row(Name, "KDL tree", "gravity", Ops["grav"], T[2], T[3], DG);
}

/// MuJoCo's smooth dynamics on its data at qpos, qvel (and qacc).
struct MjRef {
  mjModel *M = nullptr;
  mjData *D = nullptr;
  std::vector<mjtNum> Res, Full;
  explicit MjRef(const char *Path) {
    std::string Err;
    M = loadStripped(Path, Err);
    if (!M) {
      std::fprintf(stderr, "ilk-dynamics-bench: %s\n", Err.c_str());
      return;
    }
    D = mj_makeData(M);
    Res.resize(size_t(M->nv));
    Full.resize(size_t(M->nv * M->nv));
  }
  ~MjRef() {
    if (D)
      mj_deleteData(D);
    if (M)
      mj_deleteModel(M);
  }
  void set(const mjtNum *Qpos, const mjtNum *Qvel) {
    std::memcpy(D->qpos, Qpos, sizeof(mjtNum) * size_t(M->nq));
    std::memcpy(D->qvel, Qvel, sizeof(mjtNum) * size_t(M->nv));
  }
  /// What mj_rne reads, then mj_rne.
  const mjtNum *rne(const mjtNum *Qacc) {
    mj_kinematics(M, D);
    mj_comPos(M, D);
    mj_comVel(M, D);
    if (Qacc)
      std::memcpy(D->qacc, Qacc, sizeof(mjtNum) * size_t(M->nv));
    mj_rne(M, D, Qacc ? 1 : 0, Res.data());
    return Res.data();
  }
  const mjtNum *mass() {
    mj_kinematics(M, D);
    mj_comPos(M, D);
    mj_crb(M, D);
    mj_fullM(M, Full.data(), D->qM);
    return Full.data();
  }
  /// qacc = M^-1 (tau - bias) with MuJoCo's sparse factorization.
  const mjtNum *forward(const mjtNum *Tau) {
    mj_kinematics(M, D);
    mj_comPos(M, D);
    mj_crb(M, D);
    mj_factorM(M, D);
    mj_comVel(M, D);
    mj_rne(M, D, 0, Res.data());
    for (int I = 0; I < M->nv; ++I)
      Res[size_t(I)] = Tau[I] - Res[size_t(I)];
    mj_solveM(M, D, D->qacc, Res.data(), 1);
    return D->qacc;
  }
};

/// MuJoCo's M has the joints' armature on its diagonal; ILK's has none.
void addArmature(const mjModel *M, Eigen::VectorXd &Mm) {
  for (int I = 0; I < M->nv; ++I)
    Mm(I * M->nv + I) += M->dof_armature[I];
}

template <class JS, class MM>
void runMujoco(const char *Name, const char *Model, const char *Stats,
               const Fixed<JS, MM> &P) {
  auto M = load(Model);
  MjRef R(Model);
  if (!M || !R.M) {
    Failed = true;
    return;
  }
  const int N = int(M->getNumDofs());
  States St(*M, Samples);
  Packed<JS> Pk = pack(St, P);
  auto Ops = readStats(Stats);
  // MuJoCo's FD with armature would differ: give it tau = ID + armature
  // qdd, which is ILK's ID of the same qdd with rotor inertia.
  std::vector<Eigen::VectorXd> TauMj;
  double DId = 0, DG = 0, DM = 0, DFd = 0;
  Eigen::VectorXd Zero = Eigen::VectorXd::Zero(N);
  for (int S = 0; S < Samples; ++S) {
    size_t U = size_t(S);
    JS Out;
    MM Mm;
    P.Id(&Pk.Q[U], &Pk.Qd[U], &Pk.Qdd[U], &Out);
    R.set(St.Q[U].data(), St.Qd[U].data());
    DId = std::max(DId, relErr(get(Out, N), Eigen::Map<const Eigen::VectorXd>(
                                                R.rne(St.Qdd[U].data()), N)));
    P.Grav(&Pk.Q[U], &Out);
    R.set(St.Q[U].data(), Zero.data());
    DG = std::max(DG, relErr(get(Out, N), Eigen::Map<const Eigen::VectorXd>(
                                              R.rne(nullptr), N)));
    P.Mm(&Pk.Q[U], &Mm);
    Eigen::VectorXd Mi = get(Mm, N * N);
    addArmature(R.M, Mi);
    DM = std::max(
        DM, relErr(Mi, Eigen::Map<const Eigen::VectorXd>(R.mass(), N * N)));
    Eigen::VectorXd T = get(Pk.Tau[U], N);
    for (int I = 0; I < N; ++I)
      T(I) += R.M->dof_armature[I] * St.Qdd[U](I);
    TauMj.push_back(T);
    R.set(St.Q[U].data(), St.Qd[U].data());
    DFd = std::max(
        DFd, relErr(Eigen::Map<const Eigen::VectorXd>(R.forward(T.data()), N),
                    St.Qdd[U]));
  }
  // ILK's FD is checked against the state it came from.
  for (int S = 0; S < Samples; ++S) {
    JS Out;
    P.Fd(&Pk.Q[size_t(S)], &Pk.Qd[size_t(S)], &Pk.Tau[size_t(S)], &Out);
    DFd = std::max(DFd, relErr(get(Out, N), St.Qdd[size_t(S)]));
  }
  double T[8] = {0};
  if (!CheckOnly) {
    JS Out;
    MM Mm;
    T[0] = timeNs(Samples, [&](int S) {
      P.Id(&Pk.Q[size_t(S)], &Pk.Qd[size_t(S)], &Pk.Qdd[size_t(S)], &Out);
      Sink = Sink + Out.data[0];
    });
    T[1] = timeNs(Samples, [&](int S) {
      R.set(St.Q[size_t(S)].data(), St.Qd[size_t(S)].data());
      Sink = Sink + R.rne(St.Qdd[size_t(S)].data())[0];
    });
    T[2] = timeNs(Samples, [&](int S) {
      P.Grav(&Pk.Q[size_t(S)], &Out);
      Sink = Sink + Out.data[0];
    });
    T[3] = timeNs(Samples, [&](int S) {
      R.set(St.Q[size_t(S)].data(), Zero.data());
      Sink = Sink + R.rne(nullptr)[0];
    });
    T[4] = timeNs(Samples, [&](int S) {
      P.Mm(&Pk.Q[size_t(S)], &Mm);
      Sink = Sink + Mm.data[0];
    });
    T[5] = timeNs(Samples, [&](int S) {
      R.set(St.Q[size_t(S)].data(), St.Qd[size_t(S)].data());
      Sink = Sink + R.mass()[0];
    });
    T[6] = timeNs(Samples, [&](int S) {
      P.Fd(&Pk.Q[size_t(S)], &Pk.Qd[size_t(S)], &Pk.Tau[size_t(S)], &Out);
      Sink = Sink + Out.data[0];
    });
    T[7] = timeNs(Samples, [&](int S) {
      R.set(St.Q[size_t(S)].data(), St.Qd[size_t(S)].data());
      Sink = Sink + R.forward(TauMj[size_t(S)].data())[0];
    });
  }
  row(Name, "MuJoCo", "ID", Ops["id"], T[0], T[1], DId);
  row(Name, "MuJoCo", "gravity", Ops["grav"], T[2], T[3], DG);
  row(Name, "MuJoCo", "mass matrix", Ops["mm"], T[4], T[5], DM);
  row(Name, "MuJoCo", "FD", Ops["fd"], T[6], T[7], DFd);
}

} // namespace

int main(int Argc, char **Argv) {
  std::string OutPath;
  for (int I = 1; I < Argc; ++I) {
    if (!std::strcmp(Argv[I], "--samples") && I + 1 < Argc)
      Samples = std::max(1, std::atoi(Argv[++I]));
    else if (!std::strcmp(Argv[I], "--out") && I + 1 < Argc)
      OutPath = Argv[++I];
    else if (!std::strcmp(Argv[I], "--check-only"))
      CheckOnly = true;
    else {
      std::fprintf(stderr,
                   "usage: ilk-dynamics-bench [--samples N] [--check-only] "
                   "[--out FILE]\n");
      return 2;
    }
  }
  const char *Head = "| robot | reference | operation | ILK ops | ILK ns | "
                     "reference ns | reference/ILK | max rel. diff |\n"
                     "|---|---|---|---|---|---|---|---|\n";
  Table << Head;
  std::fputs(Head, stdout);
#define ILK_DYN_FIXED(NS) fixed(NS##_id, NS##_grav, NS##_bias, NS##_mm, NS##_fd)
#define ILK_DYN_KDL(NS, MODEL, STATS)                                          \
  runKdl(#NS, MODEL, STATS, ILK_DYN_FIXED(NS));
#define ILK_DYN_KDL_TREE(NS, MODEL, STATS)                                     \
  runKdlTree(#NS, MODEL, STATS, ILK_DYN_FIXED(NS));
#define ILK_DYN_MUJOCO(NS, MODEL, STATS)                                       \
  runMujoco(#NS, MODEL, STATS, ILK_DYN_FIXED(NS));
#include "DynamicsRobots.inc"
  if (!OutPath.empty())
    std::ofstream(OutPath) << Table.str();
  return Failed ? 1 : 0;
}
