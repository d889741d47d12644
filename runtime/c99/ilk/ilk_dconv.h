/*===- ilk_dconv.h - Standard conversions between orientation forms ------===*
 *
 * Part of the ILK C99 runtime (valid C99 and C++): the functions that
 * ilk-dconv calls for a dproto `conversion A -> B = quat2rot` (and rot2quat,
 * rpy2rot, rot2rpy). ilk-dconv fills their arrays from any DDR, so they work
 * on one canonical layout (docs/DConv.md):
 *
 *  - a quaternion is q[4] = {w, x, y, z}, Hamilton convention (w = the real
 *    part; i j k = -1), for unit quaternions: R = the rotation matrix that
 *    Eigen::Quaternion::toRotationMatrix() gives, computed the same way;
 *  - a rotation matrix is R[9], row-major (R[3 * r + c]);
 *  - roll, pitch, yaw is rpy[3]: R = Rz(yaw) Ry(pitch) Rx(roll), the URDF
 *    convention; rot2rpy returns pitch in [-pi/2, pi/2] and, at pitch = +-pi/2
 *    (gimbal lock), yaw = 0.
 *
 * rot2quat follows Eigen's Quaternion(const Matrix3&) (Shepperd's method)
 * and then makes w >= 0, so that quat2rot(rot2quat(R)) = R and
 * rot2quat(quat2rot(q)) = q for unit q with w >= 0.
 *
 *===---------------------------------------------------------------------===*/
#ifndef ILK_C99_DCONV_H
#define ILK_C99_DCONV_H

#include <math.h>

static inline void ilk_dconv_quat2rot(const double q[4], double R[9]) {
  const double w = q[0];
  const double x = q[1];
  const double y = q[2];
  const double z = q[3];
  const double tx = 2.0 * x;
  const double ty = 2.0 * y;
  const double tz = 2.0 * z;
  const double twx = tx * w;
  const double twy = ty * w;
  const double twz = tz * w;
  const double txx = tx * x;
  const double txy = ty * x;
  const double txz = tz * x;
  const double tyy = ty * y;
  const double tyz = tz * y;
  const double tzz = tz * z;
  R[0] = 1.0 - (tyy + tzz);
  R[1] = txy - twz;
  R[2] = txz + twy;
  R[3] = txy + twz;
  R[4] = 1.0 - (txx + tzz);
  R[5] = tyz - twx;
  R[6] = txz - twy;
  R[7] = tyz + twx;
  R[8] = 1.0 - (txx + tyy);
}

static inline void ilk_dconv_rot2quat(const double R[9], double q[4]) {
  const double trace = (R[0] + R[4]) + R[8];
  double t;
  int k;
  if (trace > 0.0) {
    t = sqrt(trace + 1.0);
    q[0] = 0.5 * t;
    t = 0.5 / t;
    q[1] = (R[7] - R[5]) * t;
    q[2] = (R[2] - R[6]) * t;
    q[3] = (R[3] - R[1]) * t;
  } else {
    int i = 0;
    int j;
    if (R[4] > R[0]) {
      i = 1;
    }
    if (R[8] > R[(3 * i) + i]) {
      i = 2;
    }
    j = (i + 1) % 3;
    k = (j + 1) % 3;
    t = sqrt(((R[(3 * i) + i] - R[(3 * j) + j]) - R[(3 * k) + k]) + 1.0);
    q[1 + i] = 0.5 * t;
    t = 0.5 / t;
    q[0] = (R[(3 * k) + j] - R[(3 * j) + k]) * t;
    q[1 + j] = (R[(3 * j) + i] + R[(3 * i) + j]) * t;
    q[1 + k] = (R[(3 * k) + i] + R[(3 * i) + k]) * t;
  }
  if (q[0] < 0.0) {
    for (k = 0; k < 4; k++) {
      q[k] = -q[k];
    }
  }
}

static inline void ilk_dconv_rpy2rot(const double rpy[3], double R[9]) {
  const double sr = sin(rpy[0]);
  const double cr = cos(rpy[0]);
  const double sp = sin(rpy[1]);
  const double cp = cos(rpy[1]);
  const double sy = sin(rpy[2]);
  const double cy = cos(rpy[2]);
  R[0] = cy * cp;
  R[1] = ((cy * sp) * sr) - (sy * cr);
  R[2] = ((cy * sp) * cr) + (sy * sr);
  R[3] = sy * cp;
  R[4] = ((sy * sp) * sr) + (cy * cr);
  R[5] = ((sy * sp) * cr) - (cy * sr);
  R[6] = -sp;
  R[7] = cp * sr;
  R[8] = cp * cr;
}

static inline void ilk_dconv_rot2rpy(const double R[9], double rpy[3]) {
  const double c = sqrt((R[0] * R[0]) + (R[3] * R[3]));
  rpy[1] = atan2(-R[6], c);
  if (c > 1e-12) {
    rpy[0] = atan2(R[7], R[8]);
    rpy[2] = atan2(R[3], R[0]);
  } else {
    /* Gimbal lock: only roll -+ yaw is defined; take yaw = 0. */
    rpy[0] = atan2(-R[5], R[4]);
    rpy[2] = 0.0;
  }
}

#endif /* ILK_C99_DCONV_H */
