/*===- ilk_transforms.h - Joint poses, compositions, twists --------------===*
 *
 * Part of the ILK C99 runtime. Each function has the semantics of the ILK op
 * of the same name (docs/LangRef.md) and of the function of the same name
 * in the C++ runtime (runtime/include/ilk/runtime), with the same order of
 * operations, so that the C99 and the Eigen back end agree to the last bits.
 * Code generated without optimization calls them; optimized code is mostly
 * scalar arithmetic and calls few. Outputs may alias inputs: every result is
 * computed before it is stored.
 *
 *===---------------------------------------------------------------------===*/
#ifndef ILK_C99_TRANSFORMS_H
#define ILK_C99_TRANSFORMS_H

#include "ilk_types.h"

#include <math.h>

/* lt and select: branches without control flow (closed-form IK). As
 * functions rather than ?: in the solver's body, they keep static analysers
 * (cppcheck's MISRA addon) from following every combination of branches. */
static inline double ilk_lt(double a, double b) { return (a < b) ? 1.0 : 0.0; }

static inline double ilk_select(double c, double a, double b) {
  return (c != 0.0) ? a : b;
}

/* The homogeneous row of a pose. */
static inline void ilk_pose_last_row(ilk_pose_t *h) {
  h->data[12] = 0.0;
  h->data[13] = 0.0;
  h->data[14] = 0.0;
  h->data[15] = 1.0;
}

/* Rotation by q about the unit axis (x, y, z) into the rotation block of h
 * (Rodrigues' formula), zero translation. */
static inline void ilk_rot_axis(double x, double y, double z, double q,
                                ilk_pose_t *h) {
  const double c = cos(q);
  const double s = sin(q);
  const double t = 1.0 - c;
  h->data[0] = ((t * x) * x) + c;
  h->data[1] = ((t * x) * y) - (s * z);
  h->data[2] = ((t * x) * z) + (s * y);
  h->data[3] = 0.0;
  h->data[4] = ((t * x) * y) + (s * z);
  h->data[5] = ((t * y) * y) + c;
  h->data[6] = ((t * y) * z) - (s * x);
  h->data[7] = 0.0;
  h->data[8] = ((t * x) * z) - (s * y);
  h->data[9] = ((t * y) * z) + (s * x);
  h->data[10] = ((t * z) * z) + c;
  h->data[11] = 0.0;
  ilk_pose_last_row(h);
}

/* pose.joint of a revolute joint: the successor wrt the joint frame. */
static inline void ilk_revolute_a_x_b(double x, double y, double z, double q,
                                      ilk_pose_t *h) {
  ilk_rot_axis(x, y, z, q, h);
}

/* The joint frame wrt the successor of a revolute joint. */
static inline void ilk_revolute_b_x_a(double x, double y, double z, double q,
                                      ilk_pose_t *h) {
  ilk_rot_axis(x, y, z, -q, h);
}

/* pose.joint of a prismatic joint: the successor wrt the joint frame. */
static inline void ilk_prismatic_a_x_b(double x, double y, double z, double q,
                                       ilk_pose_t *h) {
  int i;
  for (i = 0; i < 16; i++) {
    h->data[i] = 0.0;
  }
  h->data[0] = 1.0;
  h->data[5] = 1.0;
  h->data[10] = 1.0;
  h->data[3] = x * q;
  h->data[7] = y * q;
  h->data[11] = z * q;
  h->data[15] = 1.0;
}

/* The joint frame wrt the successor of a prismatic joint. */
static inline void ilk_prismatic_b_x_a(double x, double y, double z, double q,
                                       ilk_pose_t *h) {
  ilk_prismatic_a_x_b(x, y, z, -q, h);
}

/* pose.compose: C_H_A = C_H_B * B_H_A, skipping the constant row. */
static inline void ilk_compose(const ilk_pose_t *a_wrt_b,
                               const ilk_pose_t *b_wrt_c, ilk_pose_t *a_wrt_c) {
  ilk_pose_t r;
  int i;
  int j;
  for (i = 0; i < 3; i++) {
    const double b0 = b_wrt_c->data[4 * i];
    const double b1 = b_wrt_c->data[(4 * i) + 1];
    const double b2 = b_wrt_c->data[(4 * i) + 2];
    for (j = 0; j < 4; j++) {
      double v = ((b0 * a_wrt_b->data[j]) + (b1 * a_wrt_b->data[4 + j])) +
                 (b2 * a_wrt_b->data[8 + j]);
      if (j == 3) {
        v = v + b_wrt_c->data[(4 * i) + 3];
      }
      r.data[(4 * i) + j] = v;
    }
  }
  ilk_pose_last_row(&r);
  *a_wrt_c = r;
}

/* pose.inverse of a rigid transform: [R^T, -R^T p]. */
static inline void ilk_inverse(const ilk_pose_t *a_wrt_b, ilk_pose_t *b_wrt_a) {
  ilk_pose_t r;
  int i;
  int j;
  for (i = 0; i < 3; i++) {
    for (j = 0; j < 3; j++) {
      r.data[(4 * i) + j] = a_wrt_b->data[(4 * j) + i];
    }
  }
  for (i = 0; i < 3; i++) {
    r.data[(4 * i) + 3] = -(((r.data[4 * i] * a_wrt_b->data[3]) +
                             (r.data[(4 * i) + 1] * a_wrt_b->data[7])) +
                            (r.data[(4 * i) + 2] * a_wrt_b->data[11]));
  }
  ilk_pose_last_row(&r);
  *b_wrt_a = r;
}

/* pose.make: a pose from a rotation and a position. */
static inline void ilk_make_pose(const ilk_rot_t *rot, const ilk_vec3_t *p,
                                 ilk_pose_t *h) {
  ilk_pose_t r;
  int i;
  for (i = 0; i < 3; i++) {
    r.data[4 * i] = rot->data[3 * i];
    r.data[(4 * i) + 1] = rot->data[(3 * i) + 1];
    r.data[(4 * i) + 2] = rot->data[(3 * i) + 2];
    r.data[(4 * i) + 3] = p->data[i];
  }
  ilk_pose_last_row(&r);
  *h = r;
}

/* y = R x for the rotation block of pose h. */
static inline void ilk_rotate3(const ilk_pose_t *h, const double x[3],
                               double y[3]) {
  int i;
  for (i = 0; i < 3; i++) {
    y[i] = ((h->data[4 * i] * x[0]) + (h->data[(4 * i) + 1] * x[1])) +
           (h->data[(4 * i) + 2] * x[2]);
  }
}

/* c = a x b. */
static inline void ilk_cross3(const double a[3], const double b[3],
                              double c[3]) {
  const double c0 = (a[1] * b[2]) - (a[2] * b[1]);
  const double c1 = (a[2] * b[0]) - (a[0] * b[2]);
  const double c2 = (a[0] * b[1]) - (a[1] * b[0]);
  c[0] = c0;
  c[1] = c1;
  c[2] = c2;
}

/* twist.transport: the motion at the origin of D, in D's axes, given D_H_C
 * and the motion at C's origin in C's axes. */
static inline void ilk_twist_transport(const ilk_pose_t *c_wrt_d,
                                       const ilk_twist_t *v, ilk_twist_t *out) {
  double w[3];
  double l[3];
  double p[3];
  double pw[3];
  int i;
  ilk_rotate3(c_wrt_d, &v->data[0], w);
  ilk_rotate3(c_wrt_d, &v->data[3], l);
  p[0] = c_wrt_d->data[3];
  p[1] = c_wrt_d->data[7];
  p[2] = c_wrt_d->data[11];
  ilk_cross3(p, w, pw);
  for (i = 0; i < 3; i++) {
    out->data[i] = w[i];
    out->data[3 + i] = l[i] + pw[i];
  }
}

/* twist.rotate and accel.rotate: a change of coordinates only. */
static inline void ilk_motion_rotate(const ilk_pose_t *c_wrt_d,
                                     const ilk_twist_t *v, ilk_twist_t *out) {
  double a[3];
  double l[3];
  int i;
  ilk_rotate3(c_wrt_d, &v->data[0], a);
  ilk_rotate3(c_wrt_d, &v->data[3], l);
  for (i = 0; i < 3; i++) {
    out->data[i] = a[i];
    out->data[3 + i] = l[i];
  }
}

/* accel.transport: the acceleration of the body point at D's origin, given
 * the acceleration a and the twist v at C's origin, in C's axes. */
static inline void ilk_accel_transport(const ilk_pose_t *c_wrt_d,
                                       const ilk_twist_t *a,
                                       const ilk_twist_t *v, ilk_twist_t *out) {
  double r[3];
  double alpha[3];
  double w[3];
  double la[3];
  double ar[3];
  double wr[3];
  double wwr[3];
  int i;
  r[0] = -c_wrt_d->data[3];
  r[1] = -c_wrt_d->data[7];
  r[2] = -c_wrt_d->data[11];
  ilk_rotate3(c_wrt_d, &a->data[0], alpha);
  ilk_rotate3(c_wrt_d, &v->data[0], w);
  ilk_rotate3(c_wrt_d, &a->data[3], la);
  ilk_cross3(alpha, r, ar);
  ilk_cross3(w, r, wr);
  ilk_cross3(w, wr, wwr);
  for (i = 0; i < 3; i++) {
    out->data[3 + i] = (la[i] + ar[i]) + wwr[i];
    out->data[i] = alpha[i];
  }
}

/* accel.add: the acceleration of A wrt C from A wrt B (a1, v1) and B wrt C
 * (a2, v2), with the Coriolis term. */
static inline void ilk_accel_add(const ilk_twist_t *a1, const ilk_twist_t *a2,
                                 const ilk_twist_t *v1, const ilk_twist_t *v2,
                                 ilk_twist_t *out) {
  double ww[3];
  double wl[3];
  int i;
  ilk_cross3(&v2->data[0], &v1->data[0], ww);
  ilk_cross3(&v2->data[0], &v1->data[3], wl);
  for (i = 0; i < 3; i++) {
    const double ang = (a1->data[i] + a2->data[i]) + ww[i];
    const double lin = (a1->data[3 + i] + a2->data[3 + i]) + (2.0 * wl[i]);
    out->data[i] = ang;
    out->data[3 + i] = lin;
  }
}

/* jac.col of a revolute joint about the unit axis (ax, ay, az) of the joint
 * frame: k [z; z x (p - o)], z = R_joint axis. */
static inline void ilk_jcol_revolute(double k, double ax, double ay, double az,
                                     const ilk_pose_t *joint_wrt_c,
                                     const ilk_pose_t *point_wrt_c,
                                     ilk_twist_t *col) {
  const double axis[3] = {ax, ay, az};
  double z[3];
  double d[3];
  double l[3];
  int i;
  ilk_rotate3(joint_wrt_c, axis, z);
  for (i = 0; i < 3; i++) {
    z[i] = k * z[i];
    d[i] = point_wrt_c->data[(4 * i) + 3] - joint_wrt_c->data[(4 * i) + 3];
  }
  ilk_cross3(z, d, l);
  for (i = 0; i < 3; i++) {
    col->data[i] = z[i];
    col->data[3 + i] = l[i];
  }
}

/* jac.col of a prismatic joint along (ax, ay, az): k [0; R_joint axis]. */
static inline void ilk_jcol_prismatic(double k, double ax, double ay, double az,
                                      const ilk_pose_t *joint_wrt_c,
                                      ilk_twist_t *col) {
  const double axis[3] = {ax, ay, az};
  double z[3];
  int i;
  ilk_rotate3(joint_wrt_c, axis, z);
  for (i = 0; i < 3; i++) {
    col->data[i] = 0.0;
    col->data[3 + i] = k * z[i];
  }
}

/* Rigid-body dynamics. A force is [moment about the point; force]; an
 * inertia maps a twist at the same point to a force. The C++ runtime calls
 * these functions too (ctransforms.h). */

/* inertia.apply: i v. */
static inline void ilk_inertia_apply(const ilk_inertia_t *in,
                                     const ilk_twist_t *v, ilk_twist_t *out) {
  double r[6];
  int i;
  int j;
  for (i = 0; i < 6; i++) {
    r[i] = in->data[6 * i] * v->data[0];
    for (j = 1; j < 6; j++) {
      r[i] = r[i] + (in->data[(6 * i) + j] * v->data[j]);
    }
  }
  for (i = 0; i < 6; i++) {
    out->data[i] = r[i];
  }
}

/* The force transform of D_H_C: [[R, [p]R], [0, R]], row-major. */
static inline void ilk_force_transform(const ilk_pose_t *c_wrt_d,
                                       double x[36]) {
  const double p[3] = {c_wrt_d->data[3], c_wrt_d->data[7], c_wrt_d->data[11]};
  int i;
  int j;
  for (i = 0; i < 36; i++) {
    x[i] = 0.0;
  }
  for (i = 0; i < 3; i++) {
    for (j = 0; j < 3; j++) {
      const double r = c_wrt_d->data[(4 * i) + j];
      const int a = (i + 1) % 3;
      const int b = (i + 2) % 3;
      /* ([p]R)(i, j) = p[a] R(b, j) - p[b] R(a, j). */
      x[(6 * i) + j] = r;
      x[(6 * (i + 3)) + j + 3] = r;
      x[(6 * i) + j + 3] = (p[a] * c_wrt_d->data[(4 * b) + j]) -
                           (p[b] * c_wrt_d->data[(4 * a) + j]);
    }
  }
}

/* inertia.transport: X i X^T with X the force transform of D_H_C, for an
 * inertia at and in C. */
static inline void ilk_inertia_transport(const ilk_pose_t *c_wrt_d,
                                         const ilk_inertia_t *in,
                                         ilk_inertia_t *out) {
  double x[36];
  double xi[36];
  int i;
  int j;
  int k;
  ilk_force_transform(c_wrt_d, x);
  for (i = 0; i < 6; i++) {
    for (j = 0; j < 6; j++) {
      xi[(6 * i) + j] = x[6 * i] * in->data[j];
      for (k = 1; k < 6; k++) {
        xi[(6 * i) + j] =
            xi[(6 * i) + j] + (x[(6 * i) + k] * in->data[(6 * k) + j]);
      }
    }
  }
  for (i = 0; i < 6; i++) {
    for (j = 0; j < 6; j++) {
      double e = xi[6 * i] * x[6 * j];
      for (k = 1; k < 6; k++) {
        e = e + (xi[(6 * i) + k] * x[(6 * j) + k]);
      }
      out->data[(6 * i) + j] = e;
    }
  }
}

/* force.inertial: i a^ + v x* (i v), with a^ = [alpha; a - w x v] the
 * spatial acceleration of the classical one. */
static inline void ilk_force_inertial(const ilk_inertia_t *in,
                                      const ilk_twist_t *a,
                                      const ilk_twist_t *v, ilk_twist_t *out) {
  ilk_twist_t sp;
  ilk_twist_t h;
  ilk_twist_t f;
  double wv[3];
  double wn[3];
  double vf[3];
  double wf[3];
  int i;
  ilk_cross3(&v->data[0], &v->data[3], wv);
  for (i = 0; i < 3; i++) {
    sp.data[i] = a->data[i];
    sp.data[3 + i] = a->data[3 + i] - wv[i];
  }
  ilk_inertia_apply(in, v, &h);
  ilk_inertia_apply(in, &sp, &f);
  ilk_cross3(&v->data[0], &h.data[0], wn);
  ilk_cross3(&v->data[3], &h.data[3], vf);
  ilk_cross3(&v->data[0], &h.data[3], wf);
  for (i = 0; i < 3; i++) {
    out->data[i] = f.data[i] + (wn[i] + vf[i]);
    out->data[3 + i] = f.data[3 + i] + wf[i];
  }
}

/* force.transport: the force about D's origin in D's axes, given D_H_C and
 * the force about C's origin in C's axes. */
static inline void ilk_force_transport(const ilk_pose_t *c_wrt_d,
                                       const ilk_twist_t *f, ilk_twist_t *out) {
  double n[3];
  double l[3];
  double p[3];
  double pl[3];
  int i;
  ilk_rotate3(c_wrt_d, &f->data[0], n);
  ilk_rotate3(c_wrt_d, &f->data[3], l);
  p[0] = c_wrt_d->data[3];
  p[1] = c_wrt_d->data[7];
  p[2] = c_wrt_d->data[11];
  ilk_cross3(p, l, pl);
  for (i = 0; i < 3; i++) {
    out->data[i] = n[i] + pl[i];
    out->data[3 + i] = l[i];
  }
}

#endif /* ILK_C99_TRANSFORMS_H */
