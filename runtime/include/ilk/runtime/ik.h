//===- ik.h - Velocity and position inverse kinematics ----------*- C++ -*-===//
//
// Part of the ILK runtime; docs/IK.md describes the algorithms. They are
// written once, in C: the C99 runtime's ilk_ik.c, which C99 packages carry.
// This header compiles that file as C++ inline functions in namespace
// ilk::core (no C source to build, one copy per program, no clash with a
// C99 package's C symbols) and gives it Eigen-typed entry points, which
// generated C++ solvers, the Python module and ILK's evaluator (ilk-run,
// dynamic sizes) call with their own forward kinematics. The entry points
// copy Eigen values into the core's arrays and back; with fixed sizes
// nothing is allocated.
//
//  - ik_vel_solve: least squares on the requested rows of the Jacobian;
//    singular directions are damped one by one, the damping fading in below
//    a singular-value threshold (Maciejewski & Klein's rule applied per
//    singular value); well-conditioned cases skip the decomposition.
//  - ik_pos_solve: Levenberg-Marquardt with adaptive damping, orientation
//    error as a rotation vector (exact at 180 degrees), per-iteration step
//    limits, joint limits enforced on every iterate (projection with an
//    active set), deterministic random restarts when progress stalls, an
//    iteration budget and an optional time budget.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_RUNTIME_IK_H
#define ILK_RUNTIME_IK_H

#include "ilk/runtime/core-types.h"

// The C core by its place in the runtime (runtime/c99 in the source tree,
// share/ilk/runtime/c99 installed next to share/ilk/runtime/include).
#include "../../../c99/ilk/ilk_dconv.h"
#include "../../../c99/ilk/ilk_ik.h"

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace ilk {
namespace core {
#define ILK_IK_CXX_INLINE
#define ILK_IK_EXTERN inline
#define ILK_IK_STATIC inline
#include "../../../c99/ilk/ilk_ik.c"
#undef ILK_IK_STATIC
#undef ILK_IK_EXTERN
#undef ILK_IK_CXX_INLINE
#undef ILK_IK_MAX_DAMPING
#undef ILK_PI
} // namespace core
} // namespace ilk

namespace ilk {

/// What an IK solver is asked to reach.
enum class ik_space { linear, angular, pose };

enum class ik_status {
  converged,        ///< within both tolerances
  iteration_budget, ///< max_iter iterations (over all restarts) used up
  time_budget,      ///< max_time elapsed
  singular,         ///< stopped at a singular configuration of the task
  invalid_input     ///< NaN or infinite inputs, a target rotation that is
                    ///< not one, negative tolerances or budgets, settings
                    ///< that could never converge (stall_iter < 1,
                    ///< ls_damping not below 1e12)
};

inline const char *ik_status_name(ik_status S) {
  switch (S) {
  case ik_status::converged:
    return "converged";
  case ik_status::iteration_budget:
    return "iteration budget";
  case ik_status::time_budget:
    return "time budget";
  case ik_status::singular:
    return "singular";
  case ik_status::invalid_input:
    return "invalid input";
  }
  return "?";
}

/// Settings of ik_pos_solve. The first four fields keep the names of the
/// original tool chain's kul::ik_pos_cfg.
struct ik_pos_cfg {
  double eps_pos_err_norm = 1e-6; ///< position tolerance, m
  double eps_or_err_norm = 1e-6;  ///< orientation tolerance, rad
  int max_iter = 500;             ///< iterations over all restarts together
  double ls_damping = 1e-3;       ///< initial Levenberg-Marquardt damping
  double max_step = 1.0;  ///< largest change of a coordinate per iteration
  int max_restarts = 50;  ///< random restarts after stalls
  int stall_iter = 4;     ///< iterations without progress that make a stall
  double max_time = 0;    ///< seconds, 0 = no time budget (when it is
                          ///< hit, the result depends on the machine)
  std::uint64_t seed = 1; ///< restarts are drawn from this seed
  /// The original's time step (kul::ik_pos_cfg::dt), kept so that code
  /// written for it compiles. It had no effect there (q += J⁺ e dt with the
  /// error divided by dt) and has none here.
  double dt = 0.004;
};

/// Result of ik_pos_solve (kul::ik_pos_dbg's fields first).
struct ik_pos_dbg {
  int iter_count = 0; ///< iterations used, over all restarts
  vector3_t actual_pos = vector3_t::Zero(); ///< position reached
  rot_m_t actual_or = rot_m_t::Identity();  ///< orientation reached
  ik_status status = ik_status::invalid_input;
  int restarts = 0;
  double pos_error = 0; ///< |p_desired - p_reached|, m (0 if not asked)
  double or_error = 0; ///< angle between the orientations, rad (0 if not asked)
};

/// Diagnostics of ik_vel_solve.
struct ik_vel_dbg {
  vector6_t singular_values =
      vector6_t::Zero();     ///< of the task rows, largest first
  int rank = 0;              ///< singular values above 1e-6 x the largest
  double manipulability = 0; ///< product of the singular values
  double damping = 0;        ///< the largest lambda used (0: none)
};

namespace detail {

/// Seconds of the steady clock: the core's clock for max_time.
inline double steadySeconds() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

inline ::ilk_ik_space toC(ik_space S) {
  return S == ik_space::linear    ? ILK_IK_SPACE_LINEAR
         : S == ik_space::angular ? ILK_IK_SPACE_ANGULAR
                                  : ILK_IK_SPACE_POSE;
}

inline ik_status fromC(::ilk_ik_status S) {
  switch (S) {
  case ILK_IK_CONVERGED:
    return ik_status::converged;
  case ILK_IK_ITERATION_BUDGET:
    return ik_status::iteration_budget;
  case ILK_IK_TIME_BUDGET:
    return ik_status::time_budget;
  case ILK_IK_SINGULAR:
    return ik_status::singular;
  case ILK_IK_INVALID_INPUT:
    break;
  }
  return ik_status::invalid_input;
}

/// The doubles the core needs: on the stack for fixed sizes, on the heap for
/// dynamic ones (the evaluator).
template <int N, int K, bool Fixed = (N > 0 && K > 0)> struct Scratch {
  double Work[3 * N + 33 * K + K * K];
  double Jac[6 * K];
  double Q[N];
  Scratch(int, int) {}
  static int workSize() { return 3 * N + 33 * K + K * K; }
};
template <int N, int K> struct Scratch<N, K, false> {
  std::vector<double> WorkV, JacV, QV;
  double *Work, *Jac, *Q;
  int Size;
  Scratch(int Nn, int Kk)
      : WorkV(std::size_t(3 * Nn + 33 * Kk + Kk * Kk) + 1),
        JacV(std::size_t(6 * Kk) + 1), QV(std::size_t(Nn) + 1),
        Work(WorkV.data()), Jac(JacV.data()), Q(QV.data()),
        Size(3 * Nn + 33 * Kk + Kk * Kk) {}
  int workSize() const { return Size; }
};

/// The core's FK callback over functor \p FkFn (the problem's ctx): q (n
/// values) in, the pose (row-major 4x4) and the 6 x k Jacobian (row-major)
/// out.
template <int N, int K, class FkFn> struct FkBridge {
  FkFn &Fk;
  int Nq, Kc;
  static void call(const void *Ctx, const double Q[], double Pose[16],
                   double Jac[]) {
    const FkBridge &B = *static_cast<const FkBridge *>(Ctx);
    using RowPose = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
    using RowJac =
        Eigen::Matrix<double, 6, K, K == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
    const Matrix<N, 1> Qv = Eigen::Map<const Matrix<N, 1>>(Q, B.Nq);
    pose_t T;
    Matrix<6, K> J(6, B.Kc);
    B.Fk(Qv, T, J);
    Eigen::Map<RowPose>{Pose} = T;
    Eigen::Map<RowJac>{Jac, 6, B.Kc} = J;
  }
};

} // namespace detail

/// \p Cfg in the C core's terms (a C99 package's ilk_ik_pos_cfg), the
/// steady clock reading the time budget.
inline ::ilk_ik_pos_cfg to_c(const ik_pos_cfg &Cfg) {
  ::ilk_ik_pos_cfg C;
  core::ilk_ik_pos_cfg_init(&C);
  C.eps_pos_err_norm = Cfg.eps_pos_err_norm;
  C.eps_or_err_norm = Cfg.eps_or_err_norm;
  C.max_iter = Cfg.max_iter;
  C.ls_damping = Cfg.ls_damping;
  C.max_step = Cfg.max_step;
  C.max_restarts = Cfg.max_restarts;
  C.stall_iter = Cfg.stall_iter;
  C.max_time = Cfg.max_time;
  C.clock = &detail::steadySeconds;
  C.seed = Cfg.seed;
  return C;
}

/// The C core's result (a C99 package's ilk_ik_pos_dbg) in C++ terms.
inline ik_pos_dbg from_c(const ::ilk_ik_pos_dbg &D) {
  ik_pos_dbg Dbg;
  Dbg.iter_count = D.iter_count;
  for (int I = 0; I < 3; ++I) {
    Dbg.actual_pos(I) = D.actual_pos.data[I];
    for (int J = 0; J < 3; ++J)
      Dbg.actual_or(I, J) = D.actual_or.data[3 * I + J];
  }
  Dbg.status = detail::fromC(D.status);
  Dbg.restarts = D.restarts;
  Dbg.pos_error = D.pos_error;
  Dbg.or_error = D.or_error;
  return Dbg;
}

/// Joint velocities that realize the requested part of a twist: qd = J_sel^+
/// v_sel, damped near singularities (docs/IK.md). \p J is the 6 x K
/// geometric Jacobian ([angular; linear]) of the coordinates \p Coords; \p V
/// holds the desired [angular; linear] velocity (only the requested half is
/// read). The result has zeros for coordinates not in \p Coords.
template <int N, int K>
void ik_vel_solve(const Matrix<6, K> &J, ik_space Space, const vector6_t &V,
                  const int *Coords, Matrix<N, 1> &Qd,
                  ik_vel_dbg *Dbg = nullptr) {
  const int Cols = int(J.cols()), Nq = int(Qd.size());
  detail::Scratch<N, K> S(Nq, Cols);
  for (int R = 0; R < 6; ++R)
    for (int C = 0; C < Cols; ++C)
      S.Jac[Cols * R + C] = J(R, C);
  double Vv[6];
  for (int I = 0; I < 6; ++I)
    Vv[I] = V(I);
  ::ilk_ik_vel_dbg D;
  core::ilk_ik_vel_solve(S.Jac, Cols, detail::toC(Space), Vv, Coords, Nq, S.Q,
                         Dbg ? &D : nullptr);
  for (int I = 0; I < Nq; ++I)
    Qd(I) = S.Q[I];
  if (Dbg) {
    for (int I = 0; I < 6; ++I)
      Dbg->singular_values(I) = D.singular_values[I];
    Dbg->rank = D.rank;
    Dbg->manipulability = D.manipulability;
    Dbg->damping = D.damping;
  }
}

/// Joint positions that reach a pose (or its position, or its orientation)
/// of the target frame relative to the reference frame. \p Fk(q, T, J)
/// computes the pose T and the 6 x K Jacobian J (of coordinates \p Coords,
/// in reference coordinates, at the target's origin) at q. Coordinates stay
/// within [Lo, Hi] on every iteration (use +-infinity for none); the guess is
/// first clamped into them. Coordinates not in Coords keep the guess's value.
template <int N, int K, class FkFn>
void ik_pos_solve(FkFn &&Fk, ik_space Space, const vector3_t &PDes,
                  const rot_m_t &RDes, const Matrix<N, 1> &Guess,
                  const int *Coords, const double *Lo, const double *Hi,
                  int Cols, const ik_pos_cfg &Cfg, Matrix<N, 1> &Q,
                  ik_pos_dbg &Dbg) {
  using Fn = typename std::remove_reference<FkFn>::type;
  const int Nq = int(Guess.size());
  detail::Scratch<N, K> S(Nq, Cols);
  const detail::FkBridge<N, K, Fn> B{Fk, Nq, Cols};
  ::ilk_ik_pos_problem P;
  P.fk = &detail::FkBridge<N, K, Fn>::call;
  P.ctx = &B;
  P.space = detail::toC(Space);
  P.n = Nq;
  P.k = Cols;
  P.coords = Coords;
  P.lo = Lo;
  P.hi = Hi;
  P.work = S.Work;
  P.work_size = S.workSize();
  const ::ilk_ik_pos_cfg C = to_c(Cfg);
  double Pd[3], Rd[9];
  for (int I = 0; I < 3; ++I) {
    Pd[I] = PDes(I);
    for (int J = 0; J < 3; ++J)
      Rd[3 * I + J] = RDes(I, J);
  }
  for (int I = 0; I < Nq; ++I)
    S.Q[I] = Guess(I);
  ::ilk_ik_pos_dbg D;
  core::ilk_ik_pos_solve(&P, Pd, Rd, S.Q, &C, S.Q, &D);
  Q.resize(Nq);
  for (int I = 0; I < Nq; ++I)
    Q(I) = S.Q[I];
  Dbg = from_c(D);
}

/// The same with fixed-size arrays of the coordinates and their limits.
template <int N, int K, class FkFn>
void ik_pos_solve(FkFn &&Fk, ik_space Space, const vector3_t &PDes,
                  const rot_m_t &RDes, const Matrix<N, 1> &Guess,
                  const int (&Coords)[K], const double (&Lo)[K],
                  const double (&Hi)[K], const ik_pos_cfg &Cfg, Matrix<N, 1> &Q,
                  ik_pos_dbg &Dbg) {
  ik_pos_solve<N, K>(Fk, Space, PDes, RDes, Guess, Coords, Lo, Hi, K, Cfg, Q,
                     Dbg);
}

} // namespace ilk

#endif // ILK_RUNTIME_IK_H
