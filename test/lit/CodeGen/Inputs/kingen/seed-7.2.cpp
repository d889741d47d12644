// The program of the seed's section 7.2 ("Using the code"), unchanged but
// for one qualification: `static ur5::mc_config constants;` (the seed's
// listing writes `mc_config` unqualified, which names nothing outside
// namespace ur5).
#include <iostream> 
#include <ilk/eigen/core-types.h> 
#include "ur5.h" 
 
static ur5::mc_config constants; 
 
int main(int argc, char** argv) 
{ 
    // define the variables for the outputs 
    kul::pose_t wrist3__wrt__base; 
    kul::pose_t wrist3__wrt__elbow; 
    ur5:: t_J_fr_wrist_3_fr_base J_wrist3__base; 
     
    // define and initialize the joint status vector 
    ur5::joint_state q; 
    q.setZero(); 
     
    // call the solver 
    ur5::fk1(constants, q, wrist3__wrt__base, wrist3__wrt__elbow, J_wrist3__base); 
     
    std::cout << wrist3__wrt__base  << std::endl; 
    std::cout << wrist3__wrt__elbow << std::endl; 
    std::cout << J_wrist3__base     << std::endl; 
    return 0; 
} 
