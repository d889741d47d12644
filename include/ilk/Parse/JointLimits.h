//===- JointLimits.h - Joint limits from a YAML file ------------*- C++ -*-===//
//
// KinDSL has no joint limits; robot-model-tools keeps them beside the model:
//
//   robot: ur5            # optional; must match the model's name
//   limits:
//     shoulder_pan: { lower_pos: -3.14, upper_pos: 3.14, velocity: 3.15 }
//
// Each entry names a moving joint of the model and gives finite position
// limits (both or neither; a joint without them is unbounded, like a URDF
// continuous joint), and optionally velocity and effort limits (>= 0).
// Entries override what the model itself says (URDF limits).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_PARSE_JOINTLIMITS_H
#define ILK_PARSE_JOINTLIMITS_H

#include "ilk/Parse/RobotModel.h"
#include "ilk/Support/SourceMgr.h"

#include <string>

namespace ilk {

/// Reads joint-limits file \p Path and applies it to \p Model. Reports every
/// problem located in the file and returns false if there was one.
bool applyJointLimits(const std::string &Path, RobotModel &Model, SourceMgr &SM,
                      DiagEngine &Diags);

} // namespace ilk

#endif // ILK_PARSE_JOINTLIMITS_H
