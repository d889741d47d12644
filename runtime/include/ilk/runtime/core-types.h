//===- core-types.h - Types of generated kinematics code --------*- C++ -*-===//
//
// Part of the ILK runtime: the small, header-only library that code generated
// by ILK includes. It never includes compiler headers.
//
// Conventions: a pose is a 4x4 homogeneous matrix B_H_A (pose of A wrt B); a
// twist is a 6-vector [angular; linear]; a Jacobian is 6xN with rows
// [wx wy wz vx vy vz].
//
//===----------------------------------------------------------------------===//
#ifndef ILK_RUNTIME_CORE_TYPES_H
#define ILK_RUNTIME_CORE_TYPES_H

#include <Eigen/Core>

namespace ilk {

template <int R, int C> using Matrix = Eigen::Matrix<double, R, C>;

using pose_t = Matrix<4, 4>;
using rot_m_t = Matrix<3, 3>;
using vector3_t = Matrix<3, 1>;
using position_t = vector3_t;
using vector6_t = Matrix<6, 1>;
using twist_t = vector6_t;
using accel_t = vector6_t;
/// A force [moment; force] and a spatial inertia (twist to force).
using force_t = vector6_t;
using inertia_t = Matrix<6, 6>;
template <int N> using jacobian_t = Matrix<6, N>;
template <int N> using joint_state_t = Matrix<N, 1>;

/// Indices of the components of a twist.
enum Coords6D { AX = 0, AY = 1, AZ = 2, LX = 3, LY = 4, LZ = 5 };

template <typename D> inline auto rotation(Eigen::MatrixBase<D> &H) {
  return H.template topLeftCorner<3, 3>();
}
template <typename D> inline auto rotation(const Eigen::MatrixBase<D> &H) {
  return H.template topLeftCorner<3, 3>();
}
template <typename D> inline auto position(Eigen::MatrixBase<D> &H) {
  return H.template block<3, 1>(0, 3);
}
template <typename D> inline auto position(const Eigen::MatrixBase<D> &H) {
  return H.template block<3, 1>(0, 3);
}
template <typename D> inline auto angular(Eigen::MatrixBase<D> &V) {
  return V.template head<3>();
}
template <typename D> inline auto angular(const Eigen::MatrixBase<D> &V) {
  return V.template head<3>();
}
template <typename D> inline auto linear(Eigen::MatrixBase<D> &V) {
  return V.template tail<3>();
}
template <typename D> inline auto linear(const Eigen::MatrixBase<D> &V) {
  return V.template tail<3>();
}

/// Sets a pose from a rotation (row-major, 9 values) and a position.
inline void set_pose(pose_t &H, double r00, double r01, double r02, double px,
                     double r10, double r11, double r12, double py, double r20,
                     double r21, double r22, double pz) {
  H << r00, r01, r02, px, r10, r11, r12, py, r20, r21, r22, pz, 0, 0, 0, 1;
}

/// Sets a floating base's pose from its position and orientation quaternion
/// [x y z qw qx qy qz] (MuJoCo's free-joint qpos; Pinocchio orders the
/// quaternion x y z w). The quaternion is normalized; a zero one gives the
/// identity rotation.
inline void base_pose(pose_t &H, double x, double y, double z, double qw,
                      double qx, double qy, double qz) {
  double N = qw * qw + qx * qx + qy * qy + qz * qz;
  double S = N > 0 ? 2 / N : 0;
  set_pose(H, 1 - S * (qy * qy + qz * qz), S * (qx * qy - qw * qz),
           S * (qx * qz + qw * qy), x, S * (qx * qy + qw * qz),
           1 - S * (qx * qx + qz * qz), S * (qy * qz - qw * qx), y,
           S * (qx * qz - qw * qy), S * (qy * qz + qw * qx),
           1 - S * (qx * qx + qy * qy), z);
}

} // namespace ilk

#endif // ILK_RUNTIME_CORE_TYPES_H
