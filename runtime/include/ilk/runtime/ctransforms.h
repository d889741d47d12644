//===- ctransforms.h - Twists, accelerations, Jacobian columns --*- C++ -*-===//
//
// Part of the ILK runtime. The semantics of each function is that of the ILK
// op of the same name (docs/LangRef.md): twists and accelerations are 6D
// [angular; linear], the linear part being the (classical) velocity or
// acceleration of a point of the moving body.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_RUNTIME_CTRANSFORMS_H
#define ILK_RUNTIME_CTRANSFORMS_H

#include "ilk/runtime/core-types.h"
// ilk_lt and ilk_select (closed-form IK), written once for both C targets.
#include "../../../c99/ilk/ilk_transforms.h"

namespace ilk {

// Every function is a template with nothing to deduce, called as a plain
// function: its Eigen expressions are instantiated only when a translation
// unit calls it. As plain inline functions they were instantiated in every
// file including this header (a quarter of the compile time of a generated
// package's source, most of which calls none of them).

/// a x b, as Eigen's cross() computes it (the same products and
/// differences), without including <Eigen/Geometry> for it.
template <class = void>
inline vector3_t cross(const vector3_t &a, const vector3_t &b) {
  return vector3_t(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2),
                   a(0) * b(1) - a(1) * b(0));
}

/// twist.transport: the motion seen at the origin of D, in D's axes, given
/// D_H_C and the motion at C's origin in C's axes.
template <class = void>
inline void twist_transport(const pose_t &c_wrt_d, const twist_t &v,
                            twist_t &out) {
  const auto R = rotation(c_wrt_d);
  const vector3_t w = R * angular(v);
  linear(out) = R * linear(v) + cross(position(c_wrt_d), w);
  angular(out) = w;
}

/// twist.rotate / accel.rotate: change of coordinates only.
template <class = void>
inline void motion_rotate(const pose_t &c_wrt_d, const twist_t &v,
                          twist_t &out) {
  const auto R = rotation(c_wrt_d);
  const vector3_t a = R * angular(v), l = R * linear(v);
  angular(out) = a;
  linear(out) = l;
}

/// accel.transport: acceleration of the body point at D's origin, given the
/// acceleration \p a and the twist \p v at C's origin, in C's axes.
template <class = void>
inline void accel_transport(const pose_t &c_wrt_d, const accel_t &a,
                            const twist_t &v, accel_t &out) {
  const auto R = rotation(c_wrt_d);
  const vector3_t r = -position(c_wrt_d);
  const vector3_t alpha = R * angular(a), w = R * angular(v);
  linear(out) = R * linear(a) + cross(alpha, r) + cross(w, cross(w, r));
  angular(out) = alpha;
}

/// accel.add: acceleration of A wrt C from A wrt B (a1, v1) and B wrt C
/// (a2, v2), with the Coriolis term.
template <class = void>
inline void accel_add(const accel_t &a1, const accel_t &a2, const twist_t &v1,
                      const twist_t &v2, accel_t &out) {
  const vector3_t w1 = angular(v1), w2 = angular(v2);
  angular(out) = angular(a1) + angular(a2) + cross(w2, w1);
  linear(out) = linear(a1) + linear(a2) + 2.0 * cross(w2, linear(v1));
}

/// jac.col for a revolute joint: k * [z; z x (p - o)] with z = R_j * axis.
template <class = void>
inline void jcol_revolute(double k, const vector3_t &axis,
                          const pose_t &joint_wrt_c, const pose_t &point_wrt_c,
                          twist_t &col) {
  const vector3_t z = k * (rotation(joint_wrt_c) * axis);
  linear(col) = cross(z, position(point_wrt_c) - position(joint_wrt_c));
  angular(col) = z;
}

/// jac.col for a prismatic joint: k * [0; R_j * axis].
template <class = void>
inline void jcol_prismatic(double k, const vector3_t &axis,
                           const pose_t &joint_wrt_c, twist_t &col) {
  angular(col).setZero();
  linear(col) = k * (rotation(joint_wrt_c) * axis);
}

// Rigid-body dynamics: the C99 runtime's functions (ilk_transforms.h),
// called on copies in its layouts, so both targets run one arithmetic and
// agree to the last bit.
namespace detail {
/// The elements of fixed-size \p M into \p Out, row by row.
template <class M> inline void rowMajor(const M &m, double *Out) {
  using RowMajorM =
      Eigen::Matrix<double, M::RowsAtCompileTime, M::ColsAtCompileTime,
                    M::ColsAtCompileTime == 1 ? Eigen::ColMajor
                                              : Eigen::RowMajor>;
  Eigen::Map<RowMajorM> Dst(Out);
  Dst = m;
}
inline ilk_pose_t toC(const pose_t &h) {
  ilk_pose_t c;
  rowMajor(h, c.data);
  return c;
}
inline ilk_twist_t toC(const vector6_t &v) {
  ilk_twist_t c;
  rowMajor(v, c.data);
  return c;
}
inline ilk_inertia_t toC(const inertia_t &m) {
  ilk_inertia_t c;
  rowMajor(m, c.data);
  return c;
}
inline void fromC(const ilk_twist_t &c, vector6_t &v) {
  v = Eigen::Map<const vector6_t>(c.data);
}
} // namespace detail

/// inertia.apply: I v.
template <class = void>
inline void inertia_apply(const inertia_t &in, const twist_t &v, force_t &out) {
  const ilk_inertia_t i = detail::toC(in);
  const ilk_twist_t x = detail::toC(v);
  ilk_twist_t r;
  ilk_inertia_apply(&i, &x, &r);
  detail::fromC(r, out);
}

/// inertia.transport: X I X^T, X = [[R, [p]R], [0, R]] the force transform
/// of D_H_C, for an inertia at and in C.
template <class = void>
inline void inertia_transport(const pose_t &c_wrt_d, const inertia_t &in,
                              inertia_t &out) {
  const ilk_pose_t h = detail::toC(c_wrt_d);
  const ilk_inertia_t i = detail::toC(in);
  ilk_inertia_t r;
  ilk_inertia_transport(&h, &i, &r);
  for (int k = 0; k < 36; k++)
    out(k / 6, k % 6) = r.data[k];
}

/// force.inertial: I a^ + v x* (I v), a^ = [alpha; a - w x v] the spatial
/// acceleration of the classical one.
template <class = void>
inline void force_inertial(const inertia_t &in, const accel_t &a,
                           const twist_t &v, force_t &out) {
  const ilk_inertia_t i = detail::toC(in);
  const ilk_twist_t x = detail::toC(a), y = detail::toC(v);
  ilk_twist_t r;
  ilk_force_inertial(&i, &x, &y, &r);
  detail::fromC(r, out);
}

/// force.transport: the force about D's origin in D's axes, given D_H_C and
/// the force about C's origin in C's axes.
template <class = void>
inline void force_transport(const pose_t &c_wrt_d, const force_t &f,
                            force_t &out) {
  const ilk_pose_t h = detail::toC(c_wrt_d);
  const ilk_twist_t x = detail::toC(f);
  ilk_twist_t r;
  ilk_force_transport(&h, &x, &r);
  detail::fromC(r, out);
}

} // namespace ilk

#endif // ILK_RUNTIME_CTRANSFORMS_H
