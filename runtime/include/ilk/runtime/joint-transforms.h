//===- joint-transforms.h - Joint poses and compositions --------*- C++ -*-===//
//
// Part of the ILK runtime. A joint moves its successor frame relative to its
// joint frame by a rotation about, or a translation along, a unit axis given
// in the joint frame. "a_x_b" is the pose of the successor wrt the joint
// frame, "b_x_a" its inverse.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_RUNTIME_JOINT_TRANSFORMS_H
#define ILK_RUNTIME_JOINT_TRANSFORMS_H

#include "ilk/runtime/core-types.h"

#include <cmath>

namespace ilk {

// Every function is a template with nothing to deduce, called as a plain
// function: its Eigen expressions are instantiated only when a translation
// unit calls it. As plain inline functions they were instantiated in every
// file including this header (a quarter of the compile time of a generated
// package's source, most of which calls none of them).

/// Rotation by \p q about the unit axis (x, y, z) (Rodrigues' formula).
template <class = void>
inline void rot_axis(double x, double y, double z, double q, rot_m_t &R) {
  const double c = std::cos(q), s = std::sin(q), t = 1 - c;
  R << t * x * x + c, t * x * y - s * z, t * x * z + s * y, t * x * y + s * z,
      t * y * y + c, t * y * z - s * x, t * x * z - s * y, t * y * z + s * x,
      t * z * z + c;
}

/// Pose of the successor wrt the joint frame of a revolute joint.
template <class = void>
inline void revolute_a_x_b(double x, double y, double z, double q, pose_t &H) {
  H.setIdentity();
  rot_m_t R;
  rot_axis(x, y, z, q, R);
  rotation(H) = R;
}
/// Pose of the joint frame wrt the successor of a revolute joint.
template <class = void>
inline void revolute_b_x_a(double x, double y, double z, double q, pose_t &H) {
  revolute_a_x_b(x, y, z, -q, H);
}
/// Pose of the successor wrt the joint frame of a prismatic joint.
template <class = void>
inline void prismatic_a_x_b(double x, double y, double z, double q, pose_t &H) {
  H.setIdentity();
  H(0, 3) = x * q;
  H(1, 3) = y * q;
  H(2, 3) = z * q;
}
template <class = void>
inline void prismatic_b_x_a(double x, double y, double z, double q, pose_t &H) {
  prismatic_a_x_b(x, y, z, -q, H);
}

/// C_H_A = C_H_B * B_H_A for homogeneous matrices, skipping the constant row.
template <class = void>
inline void compose(const pose_t &a_wrt_b, const pose_t &b_wrt_c,
                    pose_t &a_wrt_c) {
  rotation(a_wrt_c) = rotation(b_wrt_c) * rotation(a_wrt_b);
  position(a_wrt_c) = rotation(b_wrt_c) * position(a_wrt_b) + position(b_wrt_c);
  a_wrt_c.row(3) << 0, 0, 0, 1;
}

/// The inverse of a rigid transform: [R^T, -R^T p].
template <class = void>
inline void inverse(const pose_t &a_wrt_b, pose_t &b_wrt_a) {
  rotation(b_wrt_a) = rotation(a_wrt_b).transpose();
  position(b_wrt_a) = -(rotation(b_wrt_a) * position(a_wrt_b));
  b_wrt_a.row(3) << 0, 0, 0, 1;
}

template <class = void>
inline void make_pose(const rot_m_t &R, const vector3_t &p, pose_t &H) {
  rotation(H) = R;
  position(H) = p;
  H.row(3) << 0, 0, 0, 1;
}

} // namespace ilk

#endif // ILK_RUNTIME_JOINT_TRANSFORMS_H
