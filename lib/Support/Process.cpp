//===- Process.cpp - Running other programs -------------------------------===//
#include "ilk/Support/Process.h"
#include "ilk/Support/Signals.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace ilk;

sys::ProgramResult sys::runProgram(const std::vector<std::string> &Args,
                                   const std::string &LogFile) {
  ProgramResult R;
  if (Args.empty()) {
    R.Error = "no program given";
    return R;
  }
  std::vector<char *> Argv;
  for (const std::string &A : Args)
    Argv.push_back(const_cast<char *>(A.c_str()));
  Argv.push_back(nullptr);
  int Log = -1;
  if (!LogFile.empty()) {
    Log =
        ::open(LogFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (Log < 0) {
      R.Error = "cannot write '" + LogFile + "': " + std::strerror(errno);
      return R;
    }
  }
  // A pipe closed by a successful exec tells the parent whether it worked.
  int Status[2];
  if (::pipe2(Status, O_CLOEXEC) != 0) {
    R.Error = std::string("cannot create a pipe: ") + std::strerror(errno);
    if (Log >= 0)
      ::close(Log);
    return R;
  }
  DeferSignals Defer;
  pid_t Pid = ::fork();
  if (Pid < 0) {
    R.Error = std::string("cannot start a process: ") + std::strerror(errno);
    ::close(Status[0]);
    ::close(Status[1]);
    if (Log >= 0)
      ::close(Log);
    return R;
  }
  if (Pid == 0) {
    ::setpgid(0, 0);
    // The parent's handlers must not run in the child.
    for (int Sig : {SIGINT, SIGTERM, SIGHUP})
      ::signal(Sig, SIG_DFL);
    if (Log >= 0) {
      ::dup2(Log, 1);
      ::dup2(Log, 2);
    }
    ::execvp(Argv[0], Argv.data());
    int E = errno;
    (void)!::write(Status[1], &E, sizeof E);
    ::_exit(127);
  }
  ::setpgid(Pid, Pid); // also here: no race with the child's own call
  setChildProcessGroup(Pid);
  if (interrupted())
    ::kill(-Pid, SIGTERM);
  ::close(Status[1]);
  if (Log >= 0)
    ::close(Log);
  int ExecErr = 0;
  ssize_t N;
  do
    N = ::read(Status[0], &ExecErr, sizeof ExecErr);
  while (N < 0 && errno == EINTR);
  ::close(Status[0]);
  int WS = 0;
  pid_t W;
  do
    W = ::waitpid(Pid, &WS, 0);
  while (W < 0 && errno == EINTR);
  setChildProcessGroup(0);
  if (N == sizeof ExecErr) {
    R.Error = "cannot run '" + Args[0] + "': " + std::strerror(ExecErr);
    return R;
  }
  R.Started = true;
  if (W == Pid && WIFEXITED(WS))
    R.ExitCode = WEXITSTATUS(WS);
  else if (W == Pid && WIFSIGNALED(WS))
    R.Signal = WTERMSIG(WS);
  return R;
}

std::string sys::executablePath() {
  char Buf[4096];
  ssize_t N = ::readlink("/proc/self/exe", Buf, sizeof(Buf) - 1);
  if (N <= 0 || size_t(N) >= sizeof(Buf) - 1)
    return "";
  return std::string(Buf, size_t(N));
}

std::string sys::formatCommandLine(const std::vector<std::string> &Args) {
  std::string Out;
  for (const std::string &A : Args) {
    if (!Out.empty())
      Out += ' ';
    bool Plain = !A.empty();
    for (char C : A)
      Plain &= (C >= 'a' && C <= 'z') || (C >= 'A' && C <= 'Z') ||
               (C >= '0' && C <= '9') || std::strchr("-_./=:+,@%", C);
    if (Plain) {
      Out += A;
      continue;
    }
    Out += '\'';
    for (char C : A)
      Out += C == '\'' ? std::string("'\\''") : std::string(1, C);
    Out += '\'';
  }
  return Out;
}
