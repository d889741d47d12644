//===- Signals.h - Cleaning up when interrupted -----------------*- C++ -*-===//
//
// SIGINT, SIGTERM and SIGHUP must not leave half-written outputs behind.
// Two mechanisms, both installed on first use:
//  - temporary files registered with removeFileOnSignal are unlinked by the
//    handler itself (unlink is async-signal-safe), which then re-raises the
//    signal with its default action, so the exit status says what happened;
//  - inside a DeferSignals scope the handler only records the signal and
//    stops the registered child process group; the code in the scope polls
//    interrupted() at safe points, undoes its work and calls
//    exitForSignal(). Directory transactions (PackageDirectory.h) use this:
//    restoring a directory tree is not something a signal handler can do.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_SUPPORT_SIGNALS_H
#define ILK_SUPPORT_SIGNALS_H

#include <signal.h>
#include <string>
#include <sys/types.h>

namespace ilk::sys {

/// Unlinks \p Path if the process is interrupted before
/// dontRemoveFileOnSignal(Path). At most 16 files at a time.
void removeFileOnSignal(const std::string &Path);
void dontRemoveFileOnSignal(const std::string &Path);

/// While alive, interrupting signals are recorded instead of ending the
/// process. Scopes nest.
class DeferSignals {
public:
  DeferSignals();
  ~DeferSignals();
  DeferSignals(const DeferSignals &) = delete;
  DeferSignals &operator=(const DeferSignals &) = delete;
};

/// The signal received inside a DeferSignals scope, or 0.
int interrupted();

/// The child process group the handler stops (SIGTERM) when a signal
/// arrives in a deferred scope; 0 for none.
void setChildProcessGroup(pid_t Group);

/// Ends the process as if \p Sig had not been caught (default action).
[[noreturn]] void exitForSignal(int Sig);

/// Blocks the interrupting signals for the lifetime of the object, so that
/// a short sequence of renames is not split by one. Pending signals are
/// delivered when it ends.
class BlockSignals {
public:
  BlockSignals();
  ~BlockSignals();
  BlockSignals(const BlockSignals &) = delete;
  BlockSignals &operator=(const BlockSignals &) = delete;

private:
  sigset_t Saved;
};

} // namespace ilk::sys

#endif // ILK_SUPPORT_SIGNALS_H
