// Prints the pose of fr_wrist_3 wrt fr_base at q = (0.1, ..., 0.6).
#include "arm.h"
#include <cstdio>

int main() {
  arm::mc_config mc;
  arm::joint_state q;
  for (int i = 0; i < q.size(); ++i)
    q(i) = 0.1 * (i + 1);
  ilk::pose_t H;
  arm::fk(mc, q, H);
  for (int r = 0; r < 3; ++r)
    std::printf("%.9f %.9f %.9f %.9f\n", H(r, 0), H(r, 1), H(r, 2), H(r, 3));
  return 0;
}
