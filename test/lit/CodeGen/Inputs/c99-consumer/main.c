/* A user of the installed C99 package of the UR5 (c99-package-ur5.test). */
#include <stdio.h>
#include <ur5.h>

int main(void) {
  ur5_joint_state q = {{0.0, 0.0, 0.0, 0.0, 0.0, 0.0}};
  ilk_pose_t T;
  ur5_fk2(&q, &T);
  printf("%s of %u joints, forearm at z = %.6f\n", ur5_joint_names[0],
         ur5_dofs_count, T.data[11]);
  return 0;
}
