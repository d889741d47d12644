//===- MujocoLoad.h - Shared models loaded into MuJoCo 2.2.2 ----*- C++ -*-===//
//
// The Menagerie files of ../shared/data/mjcf need their mesh assets, which
// the data folder does not hold (see its README.md): loadStripped gives
// MuJoCo the files with assets and mesh references removed, each geom a
// small sphere. That changes no pose, and no inertia of a body with an
// <inertial> under inertiafromgeom="auto".
//
//===----------------------------------------------------------------------===//
#ifndef ILK_UNITTESTS_MUJOCOLOAD_H
#define ILK_UNITTESTS_MUJOCOLOAD_H

#include <mujoco/mujoco.h>

#include <string>

namespace ilk {

/// The model at \p Path as MuJoCo loads it after stripping, through a
/// virtual file system: includes are resolved from the same folder. Null,
/// with \p Err set, on failure.
mjModel *loadStripped(const std::string &Path, std::string &Err);

} // namespace ilk

#endif // ILK_UNITTESTS_MUJOCOLOAD_H
