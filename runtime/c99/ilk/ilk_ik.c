/*===- ilk_ik.c - Velocity and position inverse kinematics in C99 --------===*
 *
 * Part of the ILK C99 runtime and ILK's one implementation of IK
 * (docs/IK.md), on arrays: matrices are row-major, a 6 x k
 * Jacobian is jac[k * r + c], small symmetric matrices (at most 6 x 6) live
 * in fixed arrays of 36 with the row stride of their size.
 *
 *===---------------------------------------------------------------------===*/
#ifndef ILK_IK_CXX_INLINE
#include "ilk_ik.h"
#include "ilk_dconv.h"

#include <math.h>
#include <stddef.h>

/* The linkage of the public functions and of the file's own. The C++
 * runtime's ik.h compiles this file as C++ inside a namespace with both
 * inline (ILK_IK_CXX_INLINE), so a C++ program needs no C source. */
#define ILK_IK_EXTERN
#define ILK_IK_STATIC static
#endif

#if defined(__GNUC__) && !defined(__clang__)
/* The loops run over at most 6 coordinates or 6 x 6 entries: GCC's
 * vectorizers' alias checks and remainder loops cost more than they save
 * (UR5 position IK about 12 % faster without, bench/IKBench.cpp). Pushed
 * and popped: ik.h compiles this file into C++ translation units. */
#pragma GCC push_options
#pragma GCC optimize("no-tree-vectorize")
#endif

#define ILK_PI 3.14159265358979323846
/* The damping at which a solve gives up and restarts: an initial
 * ls_damping at or above it could never take a step. */
#define ILK_IK_MAX_DAMPING 1e12

ILK_IK_EXTERN void ilk_ik_pos_cfg_init(ilk_ik_pos_cfg *cfg) {
  cfg->eps_pos_err_norm = 1e-6;
  cfg->eps_or_err_norm = 1e-6;
  cfg->max_iter = 500;
  cfg->ls_damping = 1e-3;
  cfg->max_step = 1.0;
  cfg->max_restarts = 50;
  cfg->stall_iter = 4;
  cfg->max_time = 0.0;
  cfg->clock = NULL;
  cfg->seed = 1U;
}

ILK_IK_EXTERN const char *ilk_ik_status_name(ilk_ik_status status) {
  const char *name;
  switch (status) {
  case ILK_IK_CONVERGED:
    name = "converged";
    break;
  case ILK_IK_ITERATION_BUDGET:
    name = "iteration budget";
    break;
  case ILK_IK_TIME_BUDGET:
    name = "time budget";
    break;
  case ILK_IK_SINGULAR:
    name = "singular";
    break;
  case ILK_IK_INVALID_INPUT:
    name = "invalid input";
    break;
  default:
    name = "?";
    break;
  }
  return name;
}

/* std::max and std::min, ties and all. Coverage: ilk_min returns its second
 * operand only when position IK's damping reaches its cap (dozens of
 * rejected steps in a row). */
ILK_IK_STATIC double ilk_max(double a, double b) { return (a < b) ? b : a; }
ILK_IK_STATIC double ilk_min(double a, double b) { return (b < a) ? b : a; }

ILK_IK_STATIC int ilk_all_finite(const double x[], int n) {
  int ok = 1;
  int i;
  for (i = 0; i < n; i++) {
    if (isfinite(x[i]) == 0) {
      ok = 0;
    }
  }
  return ok;
}

/* SplitMix64, the generator of the C++ runtime (rng.h). */
ILK_IK_STATIC uint64_t ilk_rng_next(uint64_t *state) {
  uint64_t z;
  *state = *state + 0x9E3779B97F4A7C15ULL;
  z = *state;
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

/* Uniform in [lo, hi). */
ILK_IK_STATIC double ilk_rng_uniform(uint64_t *state, double lo, double hi) {
  const uint64_t bits = ilk_rng_next(state) >> 11U;
  return lo + ((hi - lo) * ((double)bits / 9007199254740992.0));
}

/* The rotation vector (axis times angle in [0, pi]) of rotation r: through
 * its quaternion with w >= 0, computed as Eigen computes it from a matrix
 * (ilk_dconv_rot2quat). Coverage: runs for solvers with an orientation
 * part only, as ilk_orientation_error and ilk_is_rotation. */
ILK_IK_STATIC void ilk_rotation_vector(const double r[9], double out[3]) {
  double q[4]; /* w, x, y, z */
  double s;
  ilk_dconv_rot2quat(r, q);
  s = sqrt(((q[1] * q[1]) + (q[2] * q[2])) + (q[3] * q[3]));
  if (s < 1e-300) {
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = 0.0;
  } else {
    const double angle = 2.0 * atan2(s, q[0]);
    const double f = angle / s;
    out[0] = q[1] * f;
    out[1] = q[2] * f;
    out[2] = q[3] * f;
  }
}

/* log(r_des r_act^T), r_act the rotation block of pose t. Coverage: runs
 * for solvers with an orientation part only. */
ILK_IK_STATIC void ilk_orientation_error(const double r_des[9],
                                         const double t[16], double out[3]) {
  double m[9];
  int i;
  int j;
  for (i = 0; i < 3; i++) {
    for (j = 0; j < 3; j++) {
      m[(3 * i) + j] =
          ((r_des[3 * i] * t[4 * j]) + (r_des[(3 * i) + 1] * t[(4 * j) + 1])) +
          (r_des[(3 * i) + 2] * t[(4 * j) + 2]);
    }
  }
  ilk_rotation_vector(m, out);
}

ILK_IK_STATIC double ilk_norm3(const double v[3]) {
  return sqrt(((v[0] * v[0]) + (v[1] * v[1])) + (v[2] * v[2]));
}

/* Whether r is a rotation (orthonormal to 1e-6, determinant > 0).
 * Coverage: runs for solvers with an orientation part only. */
ILK_IK_STATIC int ilk_is_rotation(const double r[9]) {
  int ok = ilk_all_finite(r, 9);
  if (ok != 0) {
    double worst = 0.0;
    double det;
    int i;
    int j;
    for (i = 0; i < 3; i++) {
      for (j = 0; j < 3; j++) {
        const double d =
            ((r[i] * r[j]) + (r[3 + i] * r[3 + j])) + (r[6 + i] * r[6 + j]);
        worst = ilk_max(worst, fabs(d - ((i == j) ? 1.0 : 0.0)));
      }
    }
    det = ((r[0] * ((r[4] * r[8]) - (r[5] * r[7]))) -
           (r[1] * ((r[3] * r[8]) - (r[5] * r[6])))) +
          (r[2] * ((r[3] * r[7]) - (r[4] * r[6])));
    ok = 0;
    if ((worst < 1e-6) && (det > 0.0)) {
      ok = 1;
    }
  }
  return ok;
}

/* The task error [orientation; position] (or one half) into e (6, zero
 * beyond the rows), the matching rows of jac (6 x k) into a; returns the
 * number of rows. Coverage: the branches on the space take the sides the
 * package's solvers ask for (a pose, a position or an orientation). */
ILK_IK_STATIC int ilk_task_rows(ilk_ik_space space, const double t[16],
                                const double jac[], int k,
                                const double p_des[3], const double r_des[9],
                                double e[6], double a[], double *pos_err,
                                double *or_err) {
  int rows = 0;
  int i;
  int c;
  for (i = 0; i < (6 * k); i++) {
    a[i] = 0.0;
  }
  for (i = 0; i < 6; i++) {
    e[i] = 0.0;
  }
  *pos_err = 0.0;
  *or_err = 0.0;
  if (space != ILK_IK_SPACE_LINEAR) {
    double eo[3];
    ilk_orientation_error(r_des, t, eo);
    *or_err = ilk_norm3(eo);
    for (i = 0; i < 3; i++) {
      e[rows + i] = eo[i];
      for (c = 0; c < k; c++) {
        a[((rows + i) * k) + c] = jac[(i * k) + c];
      }
    }
    rows += 3;
  }
  if (space != ILK_IK_SPACE_ANGULAR) {
    double ep[3];
    for (i = 0; i < 3; i++) {
      ep[i] = p_des[i] - t[(4 * i) + 3];
    }
    *pos_err = ilk_norm3(ep);
    for (i = 0; i < 3; i++) {
      e[rows + i] = ep[i];
      for (c = 0; c < k; c++) {
        a[((rows + i) * k) + c] = jac[((3 + i) * k) + c];
      }
    }
    rows += 3;
  }
  return rows;
}

/* m (s x s, stride s) = A A^T when the rows x k matrix A (rows <= 6) is at
 * least as wide as tall, else A^T A (then k <= 6); returns 1 for A A^T.
 * Coverage: a package's solvers have one shape or both: fewer coordinates
 * than task rows (A^T A) or at least as many (A A^T). */
ILK_IK_STATIC int ilk_normal_matrix(const double a[], int rows, int k,
                                    double m[36], int *size) {
  int wide = 0;
  int i;
  int j;
  int l;
  if (k >= rows) {
    wide = 1;
  }
  if (wide != 0) {
    *size = rows;
    for (i = 0; i < rows; i++) {
      for (j = 0; j < rows; j++) {
        double sum = 0.0;
        for (l = 0; l < k; l++) {
          sum += a[(i * k) + l] * a[(j * k) + l];
        }
        m[(i * rows) + j] = sum;
      }
    }
  } else {
    *size = k;
    for (i = 0; i < k; i++) {
      for (j = 0; j < k; j++) {
        double sum = 0.0;
        for (l = 0; l < rows; l++) {
          sum += a[(l * k) + i] * a[(l * k) + j];
        }
        m[(i * k) + j] = sum;
      }
    }
  }
  return wide;
}

/* Cholesky factorization in place of the n x n matrix h (stride n): its
 * lower triangle becomes L, h = L L^T; 0 if h is not positive definite.
 * Coverage: the failure runs only for a matrix that is not positive
 * definite: velocity IK at an exactly singular configuration, position IK
 * with a Jacobian that is not finite (defensive: a finite configuration
 * has a finite Jacobian). */
ILK_IK_STATIC int ilk_cholesky_factor(double h[], int n) {
  int ok = 1;
  int j;
  int i;
  int l;
  for (j = 0; (j < n) && (ok != 0); j++) {
    double d = h[(j * n) + j];
    for (l = 0; l < j; l++) {
      d -= h[(j * n) + l] * h[(j * n) + l];
    }
    if ((!(d > 0.0)) || (isfinite(d) == 0)) {
      ok = 0;
    } else {
      d = sqrt(d);
      h[(j * n) + j] = d;
      for (i = j + 1; i < n; i++) {
        double s = h[(i * n) + j];
        for (l = 0; l < j; l++) {
          s -= h[(i * n) + l] * h[(j * n) + l];
        }
        h[(i * n) + j] = s / d;
      }
    }
  }
  return ok;
}

/* Solves L L^T x = b in place, L from ilk_cholesky_factor. */
ILK_IK_STATIC void ilk_cholesky_solve(const double lm[], int n, double b[]) {
  int i;
  int l;
  for (i = 0; i < n; i++) {
    double s = b[i];
    for (l = 0; l < i; l++) {
      s -= lm[(i * n) + l] * b[l];
    }
    b[i] = s / lm[(i * n) + i];
  }
  for (i = n - 1; i >= 0; i--) {
    double s = b[i];
    for (l = i + 1; l < n; l++) {
      s -= lm[(l * n) + i] * b[l];
    }
    b[i] = s / lm[(i * n) + i];
  }
}

/* Eigen-decomposition of the symmetric n x n matrix a (n <= 6, destroyed)
 * by cyclic Jacobi rotations: ev the eigenvalues ascending, the columns of
 * v (when not NULL) the eigenvectors. Coverage: the sweep bound (60) is
 * defensive, cyclic Jacobi converges quadratically in far fewer sweeps for
 * n <= 6; |theta| > 1e150 needs an off-diagonal entry 1e150 times smaller
 * than its diagonal difference (zero up to rounding). */
ILK_IK_STATIC void ilk_symmetric_eigen(double a[36], int n, double ev[6],
                                       double *v) {
  int sweep;
  int p;
  int q;
  int l;
  int i;
  int done = 0;
  if (v != NULL) {
    for (i = 0; i < (n * n); i++) {
      v[i] = 0.0;
    }
    for (i = 0; i < n; i++) {
      v[(i * n) + i] = 1.0;
    }
  }
  for (sweep = 0; (sweep < 60) && (done == 0); sweep++) {
    double off = 0.0;
    double diag = 0.0;
    for (p = 0; p < n; p++) {
      diag += a[(p * n) + p] * a[(p * n) + p];
      for (q = p + 1; q < n; q++) {
        off += a[(p * n) + q] * a[(p * n) + q];
      }
    }
    /* Off-diagonal norm below 1e-17 of the diagonal's. */
    if (!(off > (1e-34 * diag))) {
      done = 1;
    } else {
      for (p = 0; p < n; p++) {
        for (q = p + 1; q < n; q++) {
          const double apq = a[(p * n) + q];
          if (apq != 0.0) {
            const double theta =
                (a[(q * n) + q] - a[(p * n) + p]) / (2.0 * apq);
            /* Beyond 1e150, theta^2 would overflow (raising FE_OVERFLOW)
             * to give t = 0 in the C++ runtime: t = 0 directly. */
            double t = 0.0;
            if (fabs(theta) <= 1e150) {
              t = ((theta >= 0.0) ? 1.0 : -1.0) /
                  (fabs(theta) + sqrt((theta * theta) + 1.0));
            }
            const double c = 1.0 / sqrt((t * t) + 1.0);
            const double s = t * c;
            for (l = 0; l < n; l++) { /* columns p, q */
              const double akp = a[(l * n) + p];
              const double akq = a[(l * n) + q];
              a[(l * n) + p] = (c * akp) - (s * akq);
              a[(l * n) + q] = (s * akp) + (c * akq);
            }
            for (l = 0; l < n; l++) { /* rows p, q */
              const double apk = a[(p * n) + l];
              const double aqk = a[(q * n) + l];
              a[(p * n) + l] = (c * apk) - (s * aqk);
              a[(q * n) + l] = (s * apk) + (c * aqk);
            }
            a[(p * n) + q] = 0.0;
            a[(q * n) + p] = 0.0;
            if (v != NULL) {
              for (l = 0; l < n; l++) {
                const double vkp = v[(l * n) + p];
                const double vkq = v[(l * n) + q];
                v[(l * n) + p] = (c * vkp) - (s * vkq);
                v[(l * n) + q] = (s * vkp) + (c * vkq);
              }
            }
          }
        }
      }
    }
  }
  for (i = 0; i < n; i++) {
    ev[i] = a[(i * n) + i];
  }
  for (i = 0; i < n; i++) { /* selection sort, eigenvectors along */
    int m = i;
    for (l = i + 1; l < n; l++) {
      if (ev[l] < ev[m]) {
        m = l;
      }
    }
    if (m != i) {
      const double x = ev[i];
      ev[i] = ev[m];
      ev[m] = x;
      if (v != NULL) {
        for (l = 0; l < n; l++) {
          const double y = v[(l * n) + i];
          v[(l * n) + i] = v[(l * n) + m];
          v[(l * n) + m] = y;
        }
      }
    }
  }
}

/* Coverage: the branches on the space and on the shape (wide: at least as
 * many coordinates as task rows) follow the package's velocity IK solvers;
 * the damped path (a failed factorization, or a smallest singular value
 * below 1e-2) runs near singular configurations only, which random
 * configurations rarely reach; k = 0 is defensive (the generated solvers
 * pass at least one coordinate). */
ILK_IK_EXTERN void ilk_ik_vel_solve(const double jac[], int k,
                                    ilk_ik_space space, const double v[6],
                                    const int coords[], int n, double qd[],
                                    ilk_ik_vel_dbg *dbg) {
  const double eps = 1e-2;
  const double lambda_max = 5e-2;
  int r0 = 0;
  int rows = 3;
  int i;
  int c;
  int l;
  int finite = 1;
  if (space == ILK_IK_SPACE_LINEAR) {
    r0 = 3;
  }
  if (space == ILK_IK_SPACE_POSE) {
    rows = 6;
  }
  for (i = 0; i < n; i++) {
    qd[i] = 0.0;
  }
  if (dbg != NULL) {
    for (i = 0; i < 6; i++) {
      dbg->singular_values[i] = 0.0;
    }
    dbg->rank = 0;
    dbg->manipulability = 0.0;
    dbg->damping = 0.0;
  }
  for (i = r0; i < (r0 + rows); i++) {
    if ((isfinite(v[i]) == 0) || (ilk_all_finite(&jac[i * k], k) == 0)) {
      finite = 0;
    }
  }
  if ((k > 0) && (finite != 0)) {
    const double *a = &jac[r0 * k]; /* the task rows, rows x k */
    double m[36];
    double lm[36];
    double rhs[6];
    double y[6];
    double ev[6];
    double u[36];
    int s;
    int damped = 1;
    const int wide = ilk_normal_matrix(a, rows, k, m, &s);
    if (wide != 0) {
      for (i = 0; i < s; i++) {
        rhs[i] = v[r0 + i];
      }
    } else {
      for (i = 0; i < s; i++) {
        double sum = 0.0;
        for (l = 0; l < rows; l++) {
          sum += a[(l * k) + i] * v[r0 + l];
        }
        rhs[i] = sum;
      }
    }
    for (i = 0; i < (s * s); i++) {
      lm[i] = m[i];
    }
    if (ilk_cholesky_factor(lm, s) != 0) {
      /* The rows of M^-1 bound its largest eigenvalue 1 / s_min^2. */
      double bound = 0.0;
      for (i = 0; i < s; i++) {
        double e[6];
        double sum = 0.0;
        for (l = 0; l < s; l++) {
          e[l] = (l == i) ? 1.0 : 0.0;
        }
        ilk_cholesky_solve(lm, s, e);
        for (l = 0; l < s; l++) {
          sum += fabs(e[l]);
        }
        bound = ilk_max(bound, sum);
      }
      if ((isfinite(bound) != 0) && (((bound * eps) * eps) <= 1.0)) {
        for (i = 0; i < s; i++) {
          y[i] = rhs[i];
        }
        ilk_cholesky_solve(lm, s, y);
        damped = 0;
      }
    }
    if ((damped != 0) || (dbg != NULL)) {
      double work[36];
      for (i = 0; i < (s * s); i++) {
        work[i] = m[i];
      }
      ilk_symmetric_eigen(work, s, ev, (damped != 0) ? u : NULL);
      if (damped != 0) {
        double w[6];
        double utb[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        for (i = 0; i < s; i++) {
          const double s2 = ilk_max(ev[i], 0.0);
          double l2 = 0.0;
          if (s2 < (eps * eps)) {
            l2 = ((1.0 - (s2 / (eps * eps))) * lambda_max) * lambda_max;
          }
          w[i] = 1.0 / (s2 + l2);
        }
        for (i = 0; i < s; i++) {
          double sum = 0.0;
          for (l = 0; l < s; l++) {
            sum += u[(l * s) + i] * rhs[l];
          }
          utb[i] = w[i] * sum;
        }
        for (i = 0; i < s; i++) {
          double sum = 0.0;
          for (l = 0; l < s; l++) {
            sum += u[(i * s) + l] * utb[l];
          }
          y[i] = sum;
        }
      }
    }
    for (c = 0; c < k; c++) {
      double x;
      if (wide != 0) {
        x = 0.0;
        for (l = 0; l < rows; l++) {
          x += a[(l * k) + c] * y[l];
        }
      } else {
        x = y[c];
      }
      qd[coords[c]] = x;
    }
    if (dbg != NULL) {
      /* Eigenvalues ascending: singular values descending. */
      double manip = 1.0;
      double max_damping = 0.0;
      const double smax = sqrt(ilk_max(ev[s - 1], 0.0));
      for (i = 0; i < s; i++) {
        const double si = sqrt(ilk_max(ev[(s - 1) - i], 0.0));
        dbg->singular_values[i] = si;
        manip *= si;
        if (si > (1e-6 * smax)) {
          dbg->rank += 1;
        }
        if (si < eps) {
          max_damping = ilk_max(
              max_damping, sqrt(1.0 - ((si / eps) * (si / eps))) * lambda_max);
        }
      }
      dbg->manipulability = manip;
      dbg->damping = (damped != 0) ? max_damping : 0.0;
    }
  }
}

/* The state of one position IK solve. */
typedef struct {
  const ilk_ik_pos_problem *prob;
  const double *p_des;
  const double *r_des;
  double *q0;    /* the guess, finite and within the limits (n) */
  double *best;  /* (n) */
  double *trial; /* (n) */
  double *jac;   /* 6 x k, and the task rows a of the current iterate */
  double *a;
  double *jt; /* the same at the trial configuration */
  double *at;
  double *af;   /* the task rows without blocked coordinates */
  double *dq;   /* (k) */
  double *free; /* (k), 1 for a coordinate that may move */
  double *g;    /* (k) */
  double *h;    /* k x k */
} ilk_ik_pos_state;

ILK_IK_STATIC void ilk_clamp(const ilk_ik_pos_problem *prob, double x[]) {
  int c;
  for (c = 0; c < prob->k; c++) {
    const int i = prob->coords[c];
    x[i] = ilk_min(ilk_max(x[i], prob->lo[c]), prob->hi[c]);
  }
}

/* Evaluates the FK at x and the task rows. */
ILK_IK_STATIC int ilk_eval(const ilk_ik_pos_state *st, const double x[],
                           double t[16], double jac[], double e[6], double a[],
                           double *pos_err, double *or_err) {
  const ilk_ik_pos_problem *prob = st->prob;
  prob->fk(prob->ctx, x, t, jac);
  return ilk_task_rows(prob->space, t, jac, prob->k, st->p_des, st->r_des, e, a,
                       pos_err, or_err);
}

ILK_IK_STATIC double ilk_cost(const double e[6]) {
  double s = 0.0;
  int i;
  for (i = 0; i < 6; i++) {
    s += e[i] * e[i];
  }
  return 0.5 * s;
}

/* The Levenberg-Marquardt step (A^T A + lambda (diag + I)) dq = A^T e at
 * q, recomputed without the coordinates a bound blocks. Coverage: the
 * second pass and the blocked coordinates run only when a joint limit stops
 * a step (robots with position limits); a failed factorization or a step
 * that is not finite only for a Jacobian that is not finite (defensive). */
ILK_IK_STATIC void ilk_lm_step(const ilk_ik_pos_state *st, const double q[],
                               const double e[6], double lambda,
                               double max_step) {
  const ilk_ik_pos_problem *prob = st->prob;
  const int k = prob->k;
  int pass;
  int c;
  int d;
  int r;
  int blocked = 1;
  double big = 0.0;
  for (c = 0; c < k; c++) {
    st->dq[c] = 0.0;
    st->free[c] = 1.0;
  }
  for (pass = 0; (pass < 2) && (blocked != 0); pass++) {
    for (r = 0; r < 6; r++) {
      for (c = 0; c < k; c++) {
        st->af[(r * k) + c] = (st->free[c] == 0.0) ? 0.0 : st->a[(r * k) + c];
      }
    }
    for (c = 0; c < k; c++) {
      double sum = 0.0;
      for (d = 0; d < k; d++) {
        double hs = 0.0;
        for (r = 0; r < 6; r++) {
          hs += st->af[(r * k) + c] * st->af[(r * k) + d];
        }
        st->h[(c * k) + d] = hs;
      }
      for (r = 0; r < 6; r++) {
        sum += st->af[(r * k) + c] * e[r];
      }
      st->g[c] = sum;
    }
    for (c = 0; c < k; c++) {
      st->h[(c * k) + c] += lambda * (st->h[(c * k) + c] + 1e-6);
      st->dq[c] = st->g[c];
    }
    if (ilk_cholesky_factor(st->h, k) == 0) {
      for (c = 0; c < k; c++) {
        st->dq[c] = 0.0; /* rejected below; the damping grows */
      }
    } else {
      ilk_cholesky_solve(st->h, k, st->dq);
    }
    blocked = 0;
    for (c = 0; c < k; c++) {
      const double x = q[prob->coords[c]];
      if ((st->free[c] != 0.0) && (((x <= prob->lo[c]) && (st->dq[c] < 0.0)) ||
                                   ((x >= prob->hi[c]) && (st->dq[c] > 0.0)))) {
        st->free[c] = 0.0;
        blocked = 1;
      }
    }
  }
  if (ilk_all_finite(st->dq, k) == 0) {
    for (c = 0; c < k; c++) {
      st->dq[c] = 0.0;
    }
  }
  for (c = 0; c < k; c++) {
    big = ilk_max(big, fabs(st->dq[c]));
  }
  if (big > max_step) {
    for (c = 0; c < k; c++) {
      st->dq[c] = st->dq[c] * (max_step / big);
    }
  }
}

/* Whether the task has a position part, an orientation part. Coverage: as
 * the package's position IK solvers ask, one side or both. */
ILK_IK_STATIC int ilk_wants_pos(ilk_ik_space space) {
  int want = 0;
  if (space != ILK_IK_SPACE_ANGULAR) {
    want = 1;
  }
  return want;
}

/* Coverage: as ilk_wants_pos. */
ILK_IK_STATIC int ilk_wants_or(ilk_ik_space space) {
  int want = 0;
  if (space != ILK_IK_SPACE_LINEAR) {
    want = 1;
  }
  return want;
}

/* Coverage: a task without a position (or an orientation) part takes the
 * first operand of its test; a package has those its solvers ask for. */
ILK_IK_STATIC int ilk_converged(const ilk_ik_pos_cfg *cfg, int want_pos,
                                int want_or, double p, double o) {
  int yes = 0;
  if (((want_pos == 0) || (p <= cfg->eps_pos_err_norm)) &&
      ((want_or == 0) || (o <= cfg->eps_or_err_norm))) {
    yes = 1;
  }
  return yes;
}

ILK_IK_STATIC void ilk_copy(double dst[], const double src[], int n) {
  int i;
  for (i = 0; i < n; i++) {
    dst[i] = src[i];
  }
}

/* Coverage: the parts of the target a solver does not read are not tested
 * (the first operands of the last two tests, as the package's spaces ask);
 * lo > hi is defensive: the generated solvers pass the model's limits,
 * which ILK's verifier holds to lower <= upper. */
ILK_IK_STATIC int ilk_valid_input(const ilk_ik_pos_problem *prob,
                                  const double p_des[3], const double r_des[9],
                                  const double guess[],
                                  const ilk_ik_pos_cfg *cfg) {
  const int want_pos = ilk_wants_pos(prob->space);
  const int want_or = ilk_wants_or(prob->space);
  int valid = 0;
  int c;
  if ((ilk_all_finite(guess, prob->n) != 0) && (cfg->eps_pos_err_norm >= 0.0) &&
      (cfg->eps_or_err_norm >= 0.0) && (cfg->max_iter >= 0) &&
      (cfg->max_restarts >= 0) && (cfg->max_step > 0.0) &&
      (cfg->ls_damping >= 0.0) && (cfg->ls_damping < ILK_IK_MAX_DAMPING) &&
      (cfg->stall_iter > 0) && (cfg->max_time >= 0.0) &&
      ((cfg->max_time == 0.0) || (cfg->clock != NULL)) &&
      ((want_pos == 0) || (ilk_all_finite(p_des, 3) != 0)) &&
      ((want_or == 0) || (ilk_is_rotation(r_des) != 0))) {
    valid = 1;
  }
  for (c = 0; c < prob->k; c++) {
    if (prob->lo[c] > prob->hi[c]) {
      valid = 0;
    }
  }
  return valid;
}

ILK_IK_STATIC void ilk_finish(ilk_ik_pos_dbg *dbg, ilk_ik_status status,
                              const double t[16]) {
  int i;
  int j;
  dbg->status = status;
  for (i = 0; i < 3; i++) {
    dbg->actual_pos.data[i] = t[(4 * i) + 3];
    for (j = 0; j < 3; j++) {
      dbg->actual_or.data[(3 * i) + j] = t[(4 * i) + j];
    }
  }
}

/* The solve once the input is known to be valid; t holds the FK at q.
 * Coverage: a forward kinematics that is not finite at a trial or a restart
 * is defensive (finite joint values give a finite pose); the restart on
 * the damping's cap needs dozens of rejected steps in a row; finite limits
 * exist only for robots with position limits; the reported errors of a
 * side the task does not have are 0 by the space; the singular verdict
 * needs a best configuration where the task rows lose rank. */
ILK_IK_STATIC ilk_ik_status ilk_ik_pos_iterate(const ilk_ik_pos_state *st,
                                               const ilk_ik_pos_cfg *cfg,
                                               double q[], double t[16],
                                               double e[6], double pos_err0,
                                               double or_err0, double start,
                                               ilk_ik_pos_dbg *dbg) {
  const ilk_ik_pos_problem *prob = st->prob;
  const int n = prob->n;
  const int k = prob->k;
  const int want_pos = ilk_wants_pos(prob->space);
  const int want_or = ilk_wants_or(prob->space);
  double pos_err = pos_err0;
  double or_err = or_err0;
  double cost_q = ilk_cost(e);
  double best_cost = cost_q;
  double best_pos = pos_err;
  double best_or = or_err;
  double best_t[16];
  double tt[16];
  double et[6];
  double lambda = cfg->ls_damping;
  uint64_t rng = cfg->seed ^ 0x5DEECE66DULL;
  int stalled = 0;
  int running = 1;
  int c;
  ilk_ik_status stop = ILK_IK_ITERATION_BUDGET;
  ilk_copy(st->best, q, n);
  ilk_copy(best_t, t, 16);
  /* The iteration budget bounds the loop: every pass counts one. */
  while ((running != 0) &&
         (ilk_converged(cfg, want_pos, want_or, pos_err, or_err) == 0)) {
    if (dbg->iter_count >= cfg->max_iter) {
      running = 0;
    } else if ((cfg->max_time > 0.0) &&
               ((cfg->clock() - start) > cfg->max_time)) {
      stop = ILK_IK_TIME_BUDGET;
      running = 0;
    } else {
      double pt;
      double ot;
      double cost_t;
      dbg->iter_count += 1;
      ilk_lm_step(st, q, e, lambda, cfg->max_step);
      ilk_copy(st->trial, q, n);
      for (c = 0; c < k; c++) {
        st->trial[prob->coords[c]] += st->dq[c];
      }
      ilk_clamp(prob, st->trial);
      (void)ilk_eval(st, st->trial, tt, st->jt, et, st->at, &pt, &ot);
      cost_t = (ilk_all_finite(tt, 16) != 0) ? ilk_cost(et) : HUGE_VAL;
      if (cost_t < cost_q) {
        if (cost_t > (cost_q * (1.0 - 1e-3))) {
          stalled += 1;
        } else {
          stalled = 0;
        }
        ilk_copy(q, st->trial, n);
        ilk_copy(t, tt, 16);
        ilk_copy(st->jac, st->jt, 6 * k);
        ilk_copy(st->a, st->at, 6 * k);
        ilk_copy(e, et, 6);
        cost_q = cost_t;
        pos_err = pt;
        or_err = ot;
        lambda = ilk_max(lambda / 3.0, 1e-12);
        if (cost_q < best_cost) {
          ilk_copy(st->best, q, n);
          best_cost = cost_q;
          best_pos = pos_err;
          best_or = or_err;
          ilk_copy(best_t, t, 16);
        }
      } else {
        stalled += 1;
        lambda = ilk_min(lambda * 4.0, ILK_IK_MAX_DAMPING);
      }
      if (((stalled >= cfg->stall_iter) || (lambda >= ILK_IK_MAX_DAMPING)) &&
          (ilk_converged(cfg, want_pos, want_or, pos_err, or_err) == 0) &&
          (dbg->restarts < cfg->max_restarts)) {
        /* Restart from a seeded random configuration within the limits;
         * unbounded coordinates: one turn around the guess. */
        dbg->restarts += 1;
        for (c = 0; c < k; c++) {
          const double g = st->q0[prob->coords[c]];
          const double lo =
              (isfinite(prob->lo[c]) != 0) ? prob->lo[c] : (g - ILK_PI);
          const double hi =
              (isfinite(prob->hi[c]) != 0) ? prob->hi[c] : (g + ILK_PI);
          q[prob->coords[c]] = ilk_rng_uniform(&rng, lo, hi);
        }
        ilk_clamp(prob, q);
        (void)ilk_eval(st, q, t, st->jac, e, st->a, &pos_err, &or_err);
        cost_q = (ilk_all_finite(t, 16) != 0) ? ilk_cost(e) : HUGE_VAL;
        lambda = cfg->ls_damping;
        stalled = 0;
      }
    }
  }
  if (ilk_converged(cfg, want_pos, want_or, pos_err, or_err) != 0) {
    ilk_copy(st->best, q, n);
    best_pos = pos_err;
    best_or = or_err;
    ilk_copy(best_t, t, 16);
    stop = ILK_IK_CONVERGED;
  }
  ilk_copy(q, st->best, n);
  ilk_copy(t, best_t, 16);
  dbg->pos_error = (want_pos != 0) ? best_pos : 0.0;
  dbg->or_error = (want_or != 0) ? best_or : 0.0;
  if (stop == ILK_IK_ITERATION_BUDGET) {
    /* Singular: the task rows of the best configuration lose rank. */
    double m[36];
    double ev[6];
    int s;
    const int rows = ilk_eval(st, q, tt, st->jt, et, st->at, &pos_err, &or_err);
    (void)ilk_normal_matrix(st->at, rows, k, m, &s);
    ilk_symmetric_eigen(m, s, ev, NULL);
    if ((s > 0) && (ev[0] < (1e-12 * ev[s - 1]))) {
      stop = ILK_IK_SINGULAR;
    }
  }
  return stop;
}

/* Coverage: a work array smaller than the problem needs is defensive (the
 * generated solvers pass the size they need, C99Model::checkSizes), and so
 * is a forward kinematics that is not finite at a finite guess. */
ILK_IK_EXTERN ilk_ik_status ilk_ik_pos_solve(const ilk_ik_pos_problem *prob,
                                             const double p_des[3],
                                             const double r_des[9],
                                             const double guess[],
                                             const ilk_ik_pos_cfg *cfg,
                                             double q[], ilk_ik_pos_dbg *dbg) {
  const int n = prob->n;
  const int k = prob->k;
  ilk_ik_pos_state st;
  ilk_ik_status status = ILK_IK_INVALID_INPUT;
  /* The time budget starts here, as in the C++ runtime. */
  const double start =
      ((cfg->max_time > 0.0) && (cfg->clock != NULL)) ? cfg->clock() : 0.0;
  double t[16];
  double e[6];
  double pos_err = 0.0;
  double or_err = 0.0;
  int valid;
  int i;
  double *w = prob->work;
  st.prob = prob;
  st.p_des = p_des;
  st.r_des = r_des;
  st.q0 = &w[0];
  st.best = &w[n];
  st.trial = &w[2 * n];
  st.jac = &w[3 * n];
  st.a = &w[(3 * n) + (6 * k)];
  st.jt = &w[(3 * n) + (12 * k)];
  st.at = &w[(3 * n) + (18 * k)];
  st.af = &w[(3 * n) + (24 * k)];
  st.dq = &w[(3 * n) + (30 * k)];
  st.free = &w[(3 * n) + (31 * k)];
  st.g = &w[(3 * n) + (32 * k)];
  st.h = &w[(3 * n) + (33 * k)];
  dbg->iter_count = 0;
  dbg->restarts = 0;
  dbg->pos_error = 0.0;
  dbg->or_error = 0.0;
  for (i = 0; i < 16; i++) {
    t[i] = ((i % 5) == 0) ? 1.0 : 0.0;
  }
  /* q may be the guess itself: read what is needed of the guess first. */
  valid = ilk_valid_input(prob, p_des, r_des, guess, cfg);
  if (prob->work_size < (((3 * n) + (33 * k)) + (k * k))) {
    valid = 0;
    for (i = 0; i < n; i++) {
      q[i] = (isfinite(guess[i]) != 0) ? guess[i] : 0.0;
    }
    ilk_clamp(prob, q);
  } else {
    for (i = 0; i < n; i++) {
      q[i] = (isfinite(guess[i]) != 0) ? guess[i] : 0.0;
    }
    ilk_clamp(prob, q);
    ilk_copy(st.q0, q, n);
    (void)ilk_eval(&st, q, t, st.jac, e, st.a, &pos_err, &or_err);
    dbg->pos_error = pos_err;
    dbg->or_error = or_err;
    if ((valid != 0) && (ilk_all_finite(t, 16) != 0)) {
      status =
          ilk_ik_pos_iterate(&st, cfg, q, t, e, pos_err, or_err, start, dbg);
    }
  }
  ilk_finish(dbg, status, t);
  return status;
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC pop_options
#endif
