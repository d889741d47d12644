// Code written for the original tool chain reads the constant poses from
// mc_config and sets the IK settings of kul::ik_pos_cfg, dt included.
#include <ilk/eigen/core-types.h>
#include <ilk/eigen/ik.h>
#include "ur5.h"

#include <iostream>

int main() {
  ur5::mc_config mc;
  kul::pose_t P = mc.fr_shoulder_pan__fr_base;
  kul::ik_pos_cfg cfg;
  cfg.dt = 0.01;
  cfg.max_iter = 200;
  std::cout << P(2, 3) << " " << mc.fr_elbow__fr_upper_arm(0, 3) << " "
            << cfg.dt << "\n";
  return 0;
}
