//===- PackageBuild.h - ilkc --build: configure, build, test ----*- C++ -*-===//
//
// Builds a package ilkc has just installed into its directory and runs its
// tests, one phase at a time, each with its log and elapsed time. A failed
// phase keeps the evidence: the logs are copied out of the package (which
// the caller then rolls back) into a fresh directory under $TMPDIR that the
// message names.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_TOOLS_PACKAGEBUILD_H
#define ILK_TOOLS_PACKAGEBUILD_H

#include <string>
#include <vector>

namespace ilk {

struct PackageBuildOptions {
  std::string PackageDir;  ///< the installed package
  std::string PackageName; ///< its CMake project (<name>_BUILD_TESTS)
  std::string CMake = "cmake";
  std::vector<std::string> CMakeArgs;
  std::string RuntimeDir; ///< -Dilk-runtime_DIR, when not empty
  unsigned Jobs = 1;
  bool Tests = true;
};

struct PackageBuildResult {
  bool Ok = false;
  int Signal = 0;       ///< an interrupt that stopped it
  std::string Error;    ///< what failed
  std::string KeptLogs; ///< where the failed attempt's logs are, if kept
};

/// The core count, or CMAKE_BUILD_PARALLEL_LEVEL when it is a count.
unsigned defaultBuildJobs();

/// The default --runtime-dir: <prefix>/share/ilk/runtime/cmake next to the
/// running executable (<prefix>/bin), in an install tree and a build tree
/// alike; "" when there is none.
std::string defaultRuntimeDir();

PackageBuildResult buildPackage(const PackageBuildOptions &O);

} // namespace ilk

#endif // ILK_TOOLS_PACKAGEBUILD_H
