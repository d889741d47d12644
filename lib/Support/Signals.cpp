//===- Signals.cpp - Cleaning up when interrupted -------------------------===//
#include "ilk/Support/Signals.h"

#include <atomic>
#include <cstring>
#include <unistd.h>

using namespace ilk;

namespace {
constexpr int Interrupting[] = {SIGINT, SIGTERM, SIGHUP};
constexpr unsigned MaxFiles = 16;
constexpr size_t MaxPath = 4096;

// Everything the handler reads is preallocated: it may not allocate.
char Files[MaxFiles][MaxPath];
std::atomic<bool> FileUsed[MaxFiles];
std::atomic<int> DeferDepth{0};
volatile sig_atomic_t Pending = 0;
std::atomic<pid_t> ChildGroup{0};
std::atomic<bool> Installed{false};

extern "C" void onSignal(int Sig) {
  if (DeferDepth.load() > 0) {
    if (!Pending)
      Pending = Sig;
    pid_t G = ChildGroup.load();
    if (G > 0)
      ::kill(-G, SIGTERM);
    return;
  }
  for (unsigned I = 0; I < MaxFiles; ++I)
    if (FileUsed[I].load())
      ::unlink(Files[I]);
  sys::exitForSignal(Sig);
}

void install() {
  bool Expected = false;
  if (!Installed.compare_exchange_strong(Expected, true))
    return;
  for (int Sig : Interrupting) {
    struct sigaction Old;
    if (sigaction(Sig, nullptr, &Old) == 0 && Old.sa_handler == SIG_IGN)
      continue; // started with the signal ignored (nohup): keep it so
    struct sigaction SA;
    std::memset(&SA, 0, sizeof SA);
    SA.sa_handler = onSignal;
    sigemptyset(&SA.sa_mask);
    SA.sa_flags = SA_RESTART;
    sigaction(Sig, &SA, nullptr);
  }
}
} // namespace

void sys::removeFileOnSignal(const std::string &Path) {
  install();
  if (Path.size() >= MaxPath)
    return;
  for (unsigned I = 0; I < MaxFiles; ++I)
    if (!FileUsed[I].load()) {
      std::memcpy(Files[I], Path.c_str(), Path.size() + 1);
      FileUsed[I].store(true);
      return;
    }
}

void sys::dontRemoveFileOnSignal(const std::string &Path) {
  for (unsigned I = 0; I < MaxFiles; ++I)
    if (FileUsed[I].load() && Path == Files[I])
      FileUsed[I].store(false);
}

sys::DeferSignals::DeferSignals() {
  install();
  ++DeferDepth;
}

sys::DeferSignals::~DeferSignals() {
  if (--DeferDepth == 0 && Pending)
    exitForSignal(Pending);
}

int sys::interrupted() { return Pending; }

void sys::setChildProcessGroup(pid_t Group) { ChildGroup.store(Group); }

void sys::exitForSignal(int Sig) {
  struct sigaction SA;
  std::memset(&SA, 0, sizeof SA);
  SA.sa_handler = SIG_DFL;
  sigemptyset(&SA.sa_mask);
  sigaction(Sig, &SA, nullptr);
  sigset_t Set;
  sigemptyset(&Set);
  sigaddset(&Set, Sig);
  sigprocmask(SIG_UNBLOCK, &Set, nullptr);
  ::raise(Sig);
  ::_exit(128 + Sig); // not reached for the signals handled here
}

sys::BlockSignals::BlockSignals() {
  install();
  sigset_t Set;
  sigemptyset(&Set);
  for (int Sig : Interrupting)
    sigaddset(&Set, Sig);
  sigprocmask(SIG_BLOCK, &Set, &Saved);
}

sys::BlockSignals::~BlockSignals() {
  sigprocmask(SIG_SETMASK, &Saved, nullptr);
}
