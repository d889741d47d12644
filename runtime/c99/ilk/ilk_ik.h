/*===- ilk_ik.h - Velocity and position inverse kinematics in C99 --------===*
 *
 * Part of the ILK C99 runtime: ILK's one implementation of velocity and
 * position IK (docs/IK.md). C99 packages call it; the C++ runtime's ik.h
 * wraps it for Eigen types (Eigen packages, the Python module, ILK's
 * evaluator). The sizes are arguments and the memory is the caller's: a
 * generated solver passes arrays of the exact sizes (no heap, no
 * variable-length arrays); every loop is bounded by these sizes or by the
 * iteration budget max_iter.
 *
 *===---------------------------------------------------------------------===*/
#ifndef ILK_C99_IK_H
#define ILK_C99_IK_H

#include "ilk_types.h"

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* What an IK solver is asked to reach. */
typedef enum {
  ILK_IK_SPACE_LINEAR = 0,
  ILK_IK_SPACE_ANGULAR = 1,
  ILK_IK_SPACE_POSE = 2
} ilk_ik_space;

typedef enum {
  ILK_IK_CONVERGED = 0,        /* within both tolerances */
  ILK_IK_ITERATION_BUDGET = 1, /* max_iter iterations (all restarts) used */
  ILK_IK_TIME_BUDGET = 2,      /* max_time elapsed */
  ILK_IK_SINGULAR = 3,         /* stopped at a singular configuration */
  ILK_IK_INVALID_INPUT = 4     /* NaN or infinite inputs, a target rotation
                                  that is not one, negative tolerances or
                                  budgets, a time budget without a clock,
                                  settings that could never converge
                                  (stall_iter < 1, ls_damping not below
                                  1e12) */
} ilk_ik_status;

/* Seconds from an arbitrary origin, for the time budget. */
typedef double (*ilk_clock_fn)(void);

/* Settings of position IK; ilk_ik_pos_cfg_init sets the defaults. */
typedef struct {
  double eps_pos_err_norm; /* position tolerance, m (1e-6) */
  double eps_or_err_norm;  /* orientation tolerance, rad (1e-6) */
  int max_iter;            /* iterations over all restarts (500) */
  double ls_damping;       /* initial Levenberg-Marquardt damping (1e-3) */
  double max_step;         /* largest change of a coordinate per step (1) */
  int max_restarts;        /* random restarts after stalls (50) */
  int stall_iter;          /* iterations without progress: a stall (4) */
  double max_time;         /* seconds, 0 = no time budget (0) */
  ilk_clock_fn clock;      /* read when max_time > 0 (NULL) */
  uint64_t seed;           /* restarts are drawn from this seed (1) */
} ilk_ik_pos_cfg;

/* The result of position IK. */
typedef struct {
  int iter_count;        /* iterations used, over all restarts */
  ilk_vec3_t actual_pos; /* position reached */
  ilk_rot_t actual_or;   /* orientation reached */
  ilk_ik_status status;
  int restarts;
  double pos_error; /* |p_desired - p_reached|, m (0 if not asked) */
  double or_error;  /* angle between the orientations, rad (0 if not asked) */
} ilk_ik_pos_dbg;

/* Diagnostics of velocity IK. */
typedef struct {
  double singular_values[6]; /* of the task rows, largest first */
  int rank;                  /* singular values above 1e-6 x the largest */
  double manipulability;     /* product of the singular values */
  double damping;            /* the largest lambda used (0: none) */
} ilk_ik_vel_dbg;

/* The forward kinematics position IK iterates on: at joint positions q
 * (n values), the pose (row-major 4x4) and the 6 x k Jacobian (row-major) of
 * the solver's coordinates. ctx is the problem's, passed through (a C++
 * caller's model constants and FK; NULL for a C99 package). */
typedef void (*ilk_ik_fk_fn)(const void *ctx, const double q[], double pose[16],
                             double jac[]);

/* The problem of one position IK solve. */
typedef struct {
  ilk_ik_fk_fn fk;
  const void *ctx; /* the first argument of fk */
  ilk_ik_space space;
  int n;             /* joint coordinates of q */
  int k;             /* coordinates solved for */
  const int *coords; /* their indices in q, k of them */
  const double *lo;  /* their limits (+-HUGE_VAL: none), k of them */
  const double *hi;
  double *work; /* work_size doubles, at least 3 n + 33 k + k^2 */
  int work_size;
} ilk_ik_pos_problem;

void ilk_ik_pos_cfg_init(ilk_ik_pos_cfg *cfg);

/* Joint velocities realizing the requested part of twist v (angular, linear
 * or both, [wx wy wz vx vy vz]), qd = J_sel^+ v_sel, damped near
 * singularities. jac is the 6 x k Jacobian (row-major) of coordinates coords
 * of qd (n values); the others get 0. dbg may be NULL. */
void ilk_ik_vel_solve(const double jac[], int k, ilk_ik_space space,
                      const double v[6], const int coords[], int n, double qd[],
                      ilk_ik_vel_dbg *dbg);

/* Joint positions reaching the target pose (p_des, r_des row-major; only
 * the requested part is read) from guess (n values) into q, which may be
 * the guess itself. Coordinates stay within their limits on every
 * iteration; those not solved for keep the guess's value. */
ilk_ik_status ilk_ik_pos_solve(const ilk_ik_pos_problem *prob,
                               const double p_des[3], const double r_des[9],
                               const double guess[], const ilk_ik_pos_cfg *cfg,
                               double q[], ilk_ik_pos_dbg *dbg);

/* The name of a status ("converged", "iteration budget", ...). */
const char *ilk_ik_status_name(ilk_ik_status status);

#ifdef __cplusplus
}
#endif

#endif /* ILK_C99_IK_H */
