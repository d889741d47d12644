/*===- ilk_types.h - Types of generated C99 kinematics code --------------===*
 *
 * Part of the ILK C99 runtime, the files a C99 package of ILK carries with
 * it (docs/C99.md). Every type is a struct of one array of doubles, so that
 * values are copied by assignment and passed by pointer:
 *
 *  - ilk_pose_t: the 4x4 homogeneous matrix B_H_A of "A wrt B", row-major
 *    (data[4 * r + c]; the rotation is rows 0-2, columns 0-2, the position
 *    column 3, row 3 is 0 0 0 1);
 *  - ilk_rot_t: a 3x3 rotation matrix, row-major (data[3 * r + c]);
 *  - ilk_vec3_t: a 3-vector;
 *  - ilk_twist_t: a twist or an acceleration [wx wy wz vx vy vz], the
 *    angular part first, or a force [nx ny nz fx fy fz] (moment first);
 *  - ilk_inertia_t: a spatial inertia, the 6x6 matrix mapping a twist to a
 *    force, row-major (data[6 * r + c]); values inside solvers only.
 *
 * Jacobians and joint states are types of each package (<robot>.h): a 6 x N
 * Jacobian is row-major, rows [wx wy wz vx vy vz], data[N * r + c].
 *
 *===---------------------------------------------------------------------===*/
#ifndef ILK_C99_TYPES_H
#define ILK_C99_TYPES_H

typedef struct {
  double data[16];
} ilk_pose_t;

typedef struct {
  double data[9];
} ilk_rot_t;

typedef struct {
  double data[3];
} ilk_vec3_t;

typedef struct {
  double data[6];
} ilk_twist_t;

typedef struct {
  double data[36];
} ilk_inertia_t;

#endif /* ILK_C99_TYPES_H */
