/* Checks a closed-form IK solver of a generated C99 package against the
 * package's own forward kinematics (printed from the FK ops, not from the
 * closed form) and its numeric solver. The query must define
 *   fk:  pose of the tip wrt the base;
 *   ikc: the closed form (method: analytic), ikc_nearest;
 *   ikn: numeric IK of the same frames and vect.
 * Compile with -DROBOT=<name> -DROBOT_HEADER='"<name>.h"' -DPOSITION_ONLY=0|1
 * -DFREE_COORD=<coordinate or -1> -DSOLS_T=<type> -DKINDS_T=<type>.
 *
 * 1. Correctness: at TARGETS random configurations within the limits, the
 *    FK of every exact solution equals the target (position <= 1e-10 m,
 *    rotation entries <= 1e-10), the generating configuration is among
 *    them (modulo 2 pi, 1e-6; 1e-4 at no more than 0.1 % of the targets,
 *    near singularities), num_solutions counts the exact slots, and
 *    _nearest from a perturbed configuration returns an exact solution
 *    within the limits no farther from it than the generating one (squared
 *    distances, 1e-8).
 * 2. Completeness: at COMPLETE targets, numeric IK from STARTS random
 *    guesses finds no solution (converged to 1e-11) that is not among the
 *    closed form's (modulo 2 pi, 1e-6): the package's own solver, or with a
 *    free joint (which it would move) the test's Levenberg-Marquardt.
 * 3. Degenerate targets (singular configurations, out of reach): every
 *    output finite; out of reach gives no exact solution.
 * Prints counts and the largest errors; exits 1 on a failed check. */
#include ROBOT_HEADER

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846
#define CAT2(a, b) a##_##b
#define CAT(a, b) CAT2(a, b)
#define FN(x) CAT(ROBOT, x)

#ifndef TARGETS
#define TARGETS 10000
#endif
#ifndef COMPLETE
#define COMPLETE 1000
#endif
#ifndef STARTS
#define STARTS 200
#endif

/* The free coordinate, or 0 (not read) without one. */
#define FC (FREE_COORD < 0 ? 0 : FREE_COORD)
#define N ((int)(sizeof(((FN(joint_state) *)0)->data) / sizeof(double)))
#define K ((int)(sizeof(kinds.data) / sizeof(double)))

static uint64_t rng = 88172645463325252ull;
static double uniform(double lo, double hi) {
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return lo + (hi - lo) * ((double)(rng >> 11) / 9007199254740992.0);
}

/* Whether coordinate i has limits, and its range. */
#ifdef NO_LIMITS
#define HAS_LIMITS(i) 0
#define LOWER(i) 0.0
#define UPPER(i) 0.0
#else
#define HAS_LIMITS(i) FN(joint_has_limits)[i]
#define LOWER(i) FN(joint_lower)[i]
#define UPPER(i) FN(joint_upper)[i]
#endif

/* The coordinates that move the tip (found from the FK): solutions are
 * compared on these. */
static int on_chain[64];

static void random_q(FN(joint_state) * q) {
  int i;
  for (i = 0; i < N; i++) {
    double lo = -PI, hi = PI;
    if (HAS_LIMITS(i)) {
      lo = LOWER(i);
      hi = UPPER(i);
    }
    q->data[i] = uniform(lo, hi);
  }
}

static void target_of(const FN(joint_state) * q, ilk_vec3_t *p, ilk_rot_t *r) {
  ilk_pose_t t;
  int i;
  FN(fk)(q, &t);
  for (i = 0; i < 3; i++) {
    p->data[i] = t.data[4 * i + 3];
    r->data[3 * i] = t.data[4 * i];
    r->data[3 * i + 1] = t.data[4 * i + 1];
    r->data[3 * i + 2] = t.data[4 * i + 2];
  }
}

/* Largest position and rotation-entry differences of two targets. */
static void target_error(const ilk_vec3_t *p1, const ilk_rot_t *r1,
                         const ilk_vec3_t *p2, const ilk_rot_t *r2, double *ep,
                         double *er) {
  int i;
  *ep = 0;
  *er = 0;
  for (i = 0; i < 3; i++)
    *ep = fmax(*ep, fabs(p1->data[i] - p2->data[i]));
  for (i = 0; i < 9; i++)
    *er = fmax(*er, fabs(r1->data[i] - r2->data[i]));
  if (POSITION_ONLY)
    *er = 0;
}

/* Largest difference of two joint states, revolute angles modulo 2 pi. */
static double angle_distance(const double *a, const double *b) {
  double m = 0;
  int i;
  for (i = 0; i < N; i++) {
    double d = fmod(fabs(a[i] - b[i]), 2 * PI);
    if (!on_chain[i])
      continue;
    m = fmax(m, fmin(d, 2 * PI - d));
  }
  return m;
}

#if FREE_COORD >= 0
/* The task error [rotation; position] of q against the target. */
static void task_error(const FN(joint_state) * q, const ilk_vec3_t *p,
                       const ilk_rot_t *r, double e[6]) {
  ilk_vec3_t p2;
  ilk_rot_t r2;
  double m[9];
  int i, j, k;
  target_of(q, &p2, &r2);
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++) {
      m[3 * i + j] = 0;
      for (k = 0; k < 3; k++)
        m[3 * i + j] += r->data[3 * i + k] * r2.data[3 * j + k];
    }
  e[0] = POSITION_ONLY ? 0 : 0.5 * (m[7] - m[5]);
  e[1] = POSITION_ONLY ? 0 : 0.5 * (m[2] - m[6]);
  e[2] = POSITION_ONLY ? 0 : 0.5 * (m[3] - m[1]);
  for (i = 0; i < 3; i++)
    e[3 + i] = p->data[i] - p2.data[i];
}

/* Levenberg-Marquardt of the test's own, with a finite-difference
 * Jacobian, over the chain's coordinates but the free one (ILK's numeric
 * solver moves every coordinate). 1 when it converges to 1e-11. */
static int own_newton(const ilk_vec3_t *p, const ilk_rot_t *r,
                      FN(joint_state) * q) {
  int it, i, j, c, n = 0, col[64];
  double lambda = 1e-3;
  for (i = 0; i < N; i++)
    if (on_chain[i] && i != FREE_COORD)
      col[n++] = i;
  for (it = 0; it < 100; it++) {
    double e[6], jac[6][64], a[64][65], en = 0;
    task_error(q, p, r, e);
    for (i = 0; i < 6; i++)
      en += e[i] * e[i];
    if (sqrt(en) < 1e-11) {
      /* The error vector also vanishes at half a turn off. */
      ilk_vec3_t p2;
      ilk_rot_t r2;
      double ep, er;
      target_of(q, &p2, &r2);
      target_error(p, r, &p2, &r2, &ep, &er);
      return ep < 1e-9 && er < 1e-9;
    }
    for (c = 0; c < n; c++) {
      FN(joint_state) q2 = *q;
      double e2[6];
      q2.data[col[c]] += 1e-7;
      task_error(&q2, p, r, e2);
      for (i = 0; i < 6; i++)
        jac[i][c] = (e[i] - e2[i]) / 1e-7;
    }
    for (i = 0; i < n; i++) {
      for (j = 0; j < n; j++) {
        a[i][j] = 0;
        for (c = 0; c < 6; c++)
          a[i][j] += jac[c][i] * jac[c][j];
      }
      a[i][i] += lambda;
      a[i][n] = 0;
      for (c = 0; c < 6; c++)
        a[i][n] += jac[c][i] * e[c];
    }
    for (i = 0; i < n; i++) { /* Gaussian elimination, partial pivoting */
      int piv = i;
      for (j = i + 1; j < n; j++)
        if (fabs(a[j][i]) > fabs(a[piv][i]))
          piv = j;
      for (c = 0; c <= n; c++) {
        double t = a[i][c];
        a[i][c] = a[piv][c];
        a[piv][c] = t;
      }
      for (j = i + 1; j < n; j++) {
        double f = a[j][i] / a[i][i];
        for (c = i; c <= n; c++)
          a[j][c] -= f * a[i][c];
      }
    }
    for (i = n - 1; i >= 0; i--) {
      for (c = i + 1; c < n; c++)
        a[i][n] -= a[i][c] * a[c][n];
      a[i][n] /= a[i][i];
    }
    {
      FN(joint_state) q2 = *q;
      double e2[6], en2 = 0;
      for (i = 0; i < n; i++) {
        double v = q2.data[col[i]] + a[i][n];
        if (HAS_LIMITS(col[i]))
          v = fmin(fmax(v, LOWER(col[i])), UPPER(col[i]));
        q2.data[col[i]] = v;
      }
      task_error(&q2, p, r, e2);
      for (i = 0; i < 6; i++)
        en2 += e2[i] * e2[i];
      if (en2 < en) {
        *q = q2;
        lambda = fmax(lambda / 3, 1e-12);
      } else {
        lambda *= 4;
      }
    }
  }
  return 0;
}
#endif

static SOLS_T sols;
static KINDS_T kinds;

static void solve(const ilk_vec3_t *p, const ilk_rot_t *r, double freeq,
                  double *count) {
#if POSITION_ONLY
  (void)r;
  (void)freeq;
  FN(ikc)(p, &sols, &kinds, count);
#elif FREE_COORD >= 0
  FN(ikc)(p, r, freeq, &sols, &kinds, count);
#else
  (void)freeq;
  FN(ikc)(p, r, &sols, &kinds, count);
#endif
}

static void nearest(const ilk_vec3_t *p, const ilk_rot_t *r, double freeq,
                    const FN(joint_state) * ref, FN(joint_state) * out,
                    double *kind) {
#if POSITION_ONLY
  (void)r;
  (void)freeq;
  FN(ikc_nearest)(p, ref, out, kind);
#elif FREE_COORD >= 0
  FN(ikc_nearest)(p, r, freeq, ref, out, kind);
#else
  (void)freeq;
  FN(ikc_nearest)(p, r, ref, out, kind);
#endif
}

static int finite_outputs(double count) {
  int i;
  for (i = 0; i < K * N; i++)
    if (!isfinite(sols.data[i]))
      return 0;
  for (i = 0; i < K; i++)
    if (!(kinds.data[i] == 0 || kinds.data[i] == 1 || kinds.data[i] == 2))
      return 0;
  return isfinite(count);
}

/* Interpreter agreement (check-closed-form.py): "--targets n" prints n
 * reachable targets (position, row-major rotation, free coordinate);
 * "--at <13 numbers>" prints the solver's outputs at one. */
static int agreement_mode(int argc, char **argv) {
  int i, k;
  if (argc == 3 && strcmp(argv[1], "--targets") == 0) {
    int n = atoi(argv[2]);
    for (i = 0; i < n; i++) {
      FN(joint_state) q;
      ilk_vec3_t p;
      ilk_rot_t r;
      random_q(&q);
      target_of(&q, &p, &r);
      for (k = 0; k < 3; k++)
        printf("%.17g ", p.data[k]);
      for (k = 0; k < 9; k++)
        printf("%.17g ", r.data[k]);
      printf("%.17g\n", FREE_COORD >= 0 ? q.data[FC] : 0.0);
    }
    return 1;
  }
  if (argc == 15 && strcmp(argv[1], "--at") == 0) {
    ilk_vec3_t p;
    ilk_rot_t r;
    double count;
    for (k = 0; k < 3; k++)
      p.data[k] = atof(argv[2 + k]);
    for (k = 0; k < 9; k++)
      r.data[k] = atof(argv[5 + k]);
    solve(&p, &r, atof(argv[14]), &count);
    for (k = 0; k < K * N; k++)
      printf("%.17g\n", sols.data[k]);
    for (k = 0; k < K; k++)
      printf("%.17g\n", kinds.data[k]);
    printf("%.17g\n", count);
    return 1;
  }
  return 0;
}

int main(int argc, char **argv) {
  int t, k, fails = 0, found = 0, exact_total = 0, missed = 0;
  int numeric_found = 0, illcond = 0;
  double max_ep = 0, max_er = 0, max_gen = 0, max_near = 0;
  {
    FN(joint_state) q0, q1;
    ilk_vec3_t p0, p1;
    ilk_rot_t r0, r1;
    double ep, er;
    random_q(&q0);
    target_of(&q0, &p0, &r0);
    for (k = 0; k < N; k++) {
      q1 = q0;
      q1.data[k] += 0.1;
      target_of(&q1, &p1, &r1);
      target_error(&p0, &r0, &p1, &r1, &ep, &er);
      on_chain[k] = ep + er > 1e-9;
    }
  }
  if (agreement_mode(argc, argv))
    return 0;
  for (t = 0; t < TARGETS; t++) {
    FN(joint_state) q, ref, near;
    ilk_vec3_t p;
    ilk_rot_t r;
    double count, best = 1e300, kind;
    int exact = 0;
    random_q(&q);
    target_of(&q, &p, &r);
    solve(&p, &r, FREE_COORD >= 0 ? q.data[FC] : 0, &count);
    if (!finite_outputs(count)) {
      printf("FAIL target %d: a non-finite output\n", t);
      fails++;
      continue;
    }
    for (k = 0; k < K; k++) {
      ilk_vec3_t p2;
      ilk_rot_t r2;
      double ep, er;
      if (kinds.data[k] != 0)
        continue;
      exact++;
      target_of((const FN(joint_state) *)&sols.data[k * N], &p2, &r2);
      target_error(&p, &r, &p2, &r2, &ep, &er);
      max_ep = fmax(max_ep, ep);
      max_er = fmax(max_er, er);
      best = fmin(best, angle_distance(&sols.data[k * N], q.data));
    }
    exact_total += exact;
    if (exact != (int)count) {
      printf("FAIL target %d: num_solutions %g, %d exact slots\n", t, count,
             exact);
      fails++;
    }
    if (best < 1e-6)
      found++;
    else if (best < 1e-4)
      illcond++; /* near a singularity: the FK check above still holds */
    else if (t - found - illcond < 3) {
      printf("target %d: generating configuration not an exact solution:", t);
      for (k = 0; k < N; k++)
        if (on_chain[k])
          printf(" %.17g", q.data[k]);
      printf("; kinds");
      for (k = 0; k < K; k++)
        printf(" %g", kinds.data[k]);
      printf("\n");
    }
    max_gen = fmax(max_gen, best < 1e300 ? best : 0);
    for (k = 0; k < N; k++)
      ref.data[k] = q.data[k] + uniform(-1e-3, 1e-3);
    if (FREE_COORD >= 0)
      ref.data[FC] = q.data[FC];
    nearest(&p, &r, FREE_COORD >= 0 ? q.data[FC] : 0, &ref, &near, &kind);
    /* No farther from ref than the generating configuration (a candidate),
     * within the limits, and a solution. */
    if (kind == 0) {
      ilk_vec3_t p2;
      ilk_rot_t r2;
      double ep, er, dn = 0, dq = 0;
      for (k = 0; k < N; k++) {
        if (!on_chain[k])
          continue;
        dn += (near.data[k] - ref.data[k]) * (near.data[k] - ref.data[k]);
        dq += (q.data[k] - ref.data[k]) * (q.data[k] - ref.data[k]);
        if (HAS_LIMITS(k) &&
            (near.data[k] < LOWER(k) - 1e-9 || near.data[k] > UPPER(k) + 1e-9))
          dn = 1e300;
      }
      target_of(&near, &p2, &r2);
      target_error(&p, &r, &p2, &r2, &ep, &er);
      max_near = fmax(max_near, fmax(fmax(ep, er), dn - dq));
    } else {
      max_near = 1e300;
    }
  }
  printf("correct: %d targets, %d with the generating configuration, %d "
         "within 1e-4 (ill-conditioned), %.2f exact solutions a target\n",
         TARGETS, found, illcond, (double)exact_total / TARGETS);
  printf("correct: max position error %.1e, rotation %.1e, generating %.1e, "
         "nearest %.1e\n",
         max_ep, max_er, max_gen, max_near);
  if (found + illcond != TARGETS || illcond * 1000 > TARGETS ||
      max_ep > 1e-10 || max_er > 1e-10 || max_near > 1e-8)
    fails++;

  /* Completeness. */
  for (t = 0; t < COMPLETE; t++) {
    FN(joint_state) q, guess, out;
    ilk_vec3_t p;
    ilk_rot_t r;
    ilk_ik_pos_cfg cfg;
    ilk_ik_pos_dbg dbg;
    double count;
    int s;
    random_q(&q);
    target_of(&q, &p, &r);
    solve(&p, &r, FREE_COORD >= 0 ? q.data[FC] : 0, &count);
    ilk_ik_pos_cfg_init(&cfg);
    cfg.eps_pos_err_norm = 1e-11;
    cfg.eps_or_err_norm = 1e-11;
    cfg.max_restarts = 0;
    cfg.max_iter = 100;
    for (s = 0; s < STARTS; s++) {
      random_q(&guess);
      if (FREE_COORD >= 0)
        guess.data[FC] = q.data[FC];
#if FREE_COORD >= 0
      (void)cfg;
      (void)dbg;
      out = guess;
      if (!own_newton(&p, &r, &out))
        continue;
#elif POSITION_ONLY
      if (FN(ikn)(&cfg, &p, &guess, &out, &dbg) != ILK_IK_CONVERGED)
        continue;
#else
      if (FN(ikn)(&cfg, &p, &r, &guess, &out, &dbg) != ILK_IK_CONVERGED)
        continue;
#endif
      numeric_found++;
      {
        double best = 1e300;
        for (k = 0; k < K; k++)
          if (kinds.data[k] == 0)
            best = fmin(best, angle_distance(&sols.data[k * N], out.data));
        if (best > 1e-6) {
          if (missed < 5)
            printf("FAIL target %d: numeric solution %d not found (%.1e)\n", t,
                   s, best);
          missed++;
        }
      }
    }
  }
  printf("complete: %d targets, %d numeric solutions from %d starts each, %d "
         "not in the closed form's\n",
         COMPLETE, numeric_found, STARTS, missed);
  if (missed)
    fails++;

  /* Degenerate targets. */
  {
    FN(joint_state) q;
    ilk_vec3_t p;
    ilk_rot_t r;
    double count;
    int i, bad = 0, exact_out = 0;
    for (t = 0; t < 200; t++) {
      random_q(&q);
      /* Joint angles 0 or pi (singular for most arms) ... */
      for (i = 0; i < N; i++)
        if (t % 2 == 0 || i % 2 == 1)
          q.data[i] = (t % 3 == 0) ? 0.0 : PI / 2 * (t % 4);
      for (i = 0; i < N; i++)
        if (HAS_LIMITS(i) && (q.data[i] < LOWER(i) || q.data[i] > UPPER(i)))
          q.data[i] = 0.5 * (LOWER(i) + UPPER(i));
      target_of(&q, &p, &r);
      solve(&p, &r, FREE_COORD >= 0 ? q.data[FC] : 0, &count);
      bad += !finite_outputs(count);
      /* ... and ten times out of reach. */
      for (i = 0; i < 3; i++)
        p.data[i] = 10 * p.data[i] + (i == 0 ? 10 : 0);
      solve(&p, &r, FREE_COORD >= 0 ? q.data[FC] : 0, &count);
      bad += !finite_outputs(count);
      exact_out += count != 0;
    }
    printf("degenerate: 200 singular and 200 unreachable targets, %d with a "
           "non-finite output, %d unreachable with an exact solution\n",
           bad, exact_out);
    if (bad || exact_out)
      fails++;
  }
  printf("%s\n", fails ? "FAILED" : "PASSED");
  return fails ? 1 : 0;
}
