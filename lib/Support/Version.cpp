//===- Version.cpp - The version and the commit of this ILK ---------------===//
//
// The commit comes from a header the build rewrites only when it changes
// (cmake/VCSRevision.cmake), so this is the one file a new commit rebuilds.
// Generated code carries the version only: identical inputs give identical
// bytes whatever commit built the compiler.
//
//===----------------------------------------------------------------------===//
#include "ilk/Support/CommandLine.h"
#include "ilk/VCSRevision.h"

const char *ilk::getILKVersion() { return "0.1.0"; }

const char *ilk::getILKRevision() { return ILK_REVISION; }
