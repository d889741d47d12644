//===- Process.h - Running other programs -----------------------*- C++ -*-===//
//
// ilkc --build runs cmake and ctest. They are started directly (no shell, so
// no quoting of user paths), in their own process group so that an
// interrupt stops the whole build (Signals.h), optionally with their output
// going to a log file.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_SUPPORT_PROCESS_H
#define ILK_SUPPORT_PROCESS_H

#include <string>
#include <vector>

namespace ilk::sys {

struct ProgramResult {
  bool Started = false; ///< false: could not be run (Error says why)
  int ExitCode = -1;    ///< when it exited
  int Signal = 0;       ///< when a signal ended it
  std::string Error;
  bool succeeded() const { return Started && Signal == 0 && ExitCode == 0; }
};

/// Runs \p Args (Args[0] looked up in PATH) and waits for it. With a
/// non-empty \p LogFile its standard output and error go there.
ProgramResult runProgram(const std::vector<std::string> &Args,
                         const std::string &LogFile = "");

/// The absolute path of the running program (/proc/self/exe), or "" when
/// the system does not say.
std::string executablePath();

/// \p Args as a shell would need them typed, for messages.
std::string formatCommandLine(const std::vector<std::string> &Args);

} // namespace ilk::sys

#endif // ILK_SUPPORT_PROCESS_H
