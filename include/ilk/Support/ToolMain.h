//===- ToolMain.h - What every tool's main() does ---------------*- C++ -*-===//
//
// runTool wraps a tool's real main: it names the tool for diagnostics
// without a location, turns running out of memory into a one-line error
// (exit 1) instead of an abort, and checks at the end that everything
// written to standard output got there (`ilk-run ... > /dev/full` fails).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_SUPPORT_TOOLMAIN_H
#define ILK_SUPPORT_TOOLMAIN_H

#include <string>

namespace ilk {

int runTool(const char *Name, int Argc, char **Argv,
            int (*Main)(int Argc, char **Argv));

/// Prints "<tool>: error: <Msg>" (or note) to stderr, the tool being the
/// one runTool runs; toolError returns 1, the exit code of a failed tool.
int toolError(const std::string &Msg);
void toolNote(const std::string &Msg);

} // namespace ilk

#endif // ILK_SUPPORT_TOOLMAIN_H
