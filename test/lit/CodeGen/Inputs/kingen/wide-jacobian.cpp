// --api kingen Jacobians (namespace kg) are 6 x dofs, 6 x (6 + dofs) across
// the floating base: the plain package's columns (namespace pl) at their
// coordinates, after the base's six, and zero elsewhere. Prints the largest
// difference and the number of non-zero entries off the path. The packages'
// sources are included: one translation unit compiles in a third of the time.
#include "kg/kg.cpp"
#include "pl/pl.cpp"

#include <cmath>
#include <cstdio>

int main() {
  kg::joint_state q;
  for (unsigned I = 0; I < kg::dofs_count; ++I)
    q(I) = 0.1 * I - 0.5;
  kul::pose_t base;
  kul::base_pose(base, 0.1, 0.2, 0.3, 0.9, 0.1, -0.2, 0.3);
  kul::pose_t T1, T2;
  kg::t_J_rh_foot_fr_trunk Wb;
  pl::t_J_rh_foot_fr_trunk Nb;
  kg::body(kg::mc_config(), q, T1, Wb);
  pl::body(pl::mc_config(), q, T2, Nb);
  kg::t_J_rh_foot_world Ww;
  pl::t_J_rh_foot_world Nw;
  kg::world(kg::mc_config(), q, base, Ww);
  pl::world(pl::mc_config(), q, base, Nw);
  // The right hind leg drives coordinates 9, 10 and 11.
  double Worst = 0;
  int OffPath = 0;
  for (int C = 0; C < 12; ++C)
    for (int R = 0; R < 6; ++R) {
      double Want = C >= 9 ? Nb(R, C - 9) : 0.0;
      Worst = std::fmax(Worst, std::fabs(Wb(R, C) - Want));
      OffPath += C < 9 && Wb(R, C) != 0.0;
    }
  for (int C = 0; C < 18; ++C)
    for (int R = 0; R < 6; ++R) {
      double Want = C < 6 ? Nw(R, C) : C >= 15 ? Nw(R, C - 9) : 0.0;
      Worst = std::fmax(Worst, std::fabs(Ww(R, C) - Want));
      OffPath += C >= 6 && C < 15 && Ww(R, C) != 0.0;
    }
  std::printf("columns %d %d, worst %g, off-path non-zeros %d\n",
              int(Wb.cols()), int(Ww.cols()), Worst, OffPath);
  return Worst == 0.0 && OffPath == 0 ? 0 : 1;
}
