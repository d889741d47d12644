/* Prints the pose of fr_wrist_3 wrt fr_base at q = (0.1, ..., 0.6). */
#include "arm_c.h"
#include <stdio.h>

int main(void) {
  arm_c_joint_state q;
  ilk_pose_t H;
  int i, r;
  for (i = 0; i < 6; ++i)
    q.data[i] = 0.1 * (i + 1);
  arm_c_fk(&q, &H);
  for (r = 0; r < 3; ++r)
    printf("%.9f %.9f %.9f %.9f\n", H.data[4 * r], H.data[4 * r + 1],
           H.data[4 * r + 2], H.data[4 * r + 3]);
  return 0;
}
