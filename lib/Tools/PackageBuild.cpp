//===- PackageBuild.cpp - ilkc --build: configure, build, test ------------===//
#include "PackageBuild.h"
#include "ilk/Support/Process.h"
#include "ilk/Support/Signals.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>
#include <unistd.h>

using namespace ilk;
namespace fs = std::filesystem;

unsigned ilk::defaultBuildJobs() {
  if (const char *E = std::getenv("CMAKE_BUILD_PARALLEL_LEVEL")) {
    char *End = nullptr;
    long N = std::strtol(E, &End, 10);
    if (End != E && *End == '\0' && N > 0 && N <= 4096)
      return unsigned(N);
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

std::string ilk::defaultRuntimeDir() {
  std::string Exe = sys::executablePath();
  if (Exe.empty())
    return "";
  std::error_code EC;
  fs::path Dir = fs::path(Exe).parent_path().parent_path() / "share" / "ilk" /
                 "runtime" / "cmake";
  if (fs::exists(Dir / "ilk-runtimeConfig.cmake", EC))
    return Dir.string();
  return "";
}

static std::string seconds(double S) {
  char B[32];
  std::snprintf(B, sizeof(B), "%.1f s", S);
  return B;
}

/// The last \p N lines of \p Path.
static std::string tailOf(const std::string &Path, size_t N) {
  std::ifstream In(Path);
  std::deque<std::string> Lines;
  std::string L;
  size_t Total = 0;
  while (std::getline(In, L)) {
    Lines.push_back(L);
    ++Total;
    if (Lines.size() > N)
      Lines.pop_front();
  }
  std::string S;
  if (Total > N)
    S = "[... " + std::to_string(Total - N) + " earlier lines in the log]\n";
  for (const std::string &X : Lines)
    S += X + "\n";
  return S;
}

/// Copies the logs of a failed attempt to a new directory under $TMPDIR;
/// "" when none could be made.
static std::string keepLogs(const std::string &BuildDir,
                            const std::vector<std::string> &Logs) {
  const char *T = std::getenv("TMPDIR");
  std::string Templ =
      std::string(T && *T ? T : "/tmp") + "/ilkc-failed-build-XXXXXX";
  std::vector<char> Buf(Templ.begin(), Templ.end());
  Buf.push_back('\0');
  if (!::mkdtemp(Buf.data()))
    return "";
  fs::path Keep(Buf.data());
  std::error_code EC;
  std::vector<fs::path> From;
  for (const std::string &L : Logs)
    From.push_back(L);
  for (const char *F :
       {"CMakeFiles/CMakeError.log", "CMakeFiles/CMakeOutput.log",
        "CMakeFiles/CMakeConfigureLog.yaml", "Testing/Temporary/LastTest.log",
        "CMakeCache.txt"})
    From.push_back(fs::path(BuildDir) / F);
  for (const fs::path &P : From)
    if (fs::is_regular_file(P, EC))
      fs::copy_file(P, Keep / P.filename(), fs::copy_options::skip_existing,
                    EC);
  return Keep.string();
}

PackageBuildResult ilk::buildPackage(const PackageBuildOptions &O) {
  PackageBuildResult Res;
  std::string BuildDir = (fs::path(O.PackageDir) / "build").string();
  std::string CTest = "ctest";
  size_t Slash = O.CMake.rfind('/');
  if (Slash != std::string::npos)
    CTest = O.CMake.substr(0, Slash + 1) + "ctest";
  std::vector<std::string> Cfg = {O.CMake,      "-S",
                                  O.PackageDir, "-B",
                                  BuildDir,     "-DCMAKE_BUILD_TYPE=Release"};
  Cfg.push_back("-D" + O.PackageName +
                "_BUILD_TESTS=" + (O.Tests ? "ON" : "OFF"));
  if (!O.RuntimeDir.empty())
    Cfg.push_back("-Dilk-runtime_DIR=" + O.RuntimeDir);
  Cfg.insert(Cfg.end(), O.CMakeArgs.begin(), O.CMakeArgs.end());
  struct Phase {
    std::vector<std::string> Args;
    std::string Log, What, Done;
  };
  std::vector<Phase> Phases = {
      {Cfg, BuildDir + "-configure.log", "configuring the package",
       "configured"},
      {{O.CMake, "--build", BuildDir, "-j", std::to_string(O.Jobs)},
       BuildDir + "/ilkc-build.log",
       "building the package",
       "built"}};
  if (O.Tests)
    Phases.push_back({{CTest, "--test-dir", BuildDir, "--output-on-failure",
                       "-j", std::to_string(O.Jobs)},
                      BuildDir + "/ilkc-test.log",
                      "running the package's tests",
                      "tested"});
  std::vector<std::string> Logs;
  for (const Phase &P : Phases) {
    std::cout << "ilkc: " << sys::formatCommandLine(P.Args) << " > " << P.Log
              << std::endl;
    auto T0 = std::chrono::steady_clock::now();
    // The build directory exists once configuring started; the configure
    // log sits beside it, inside the package.
    std::error_code EC;
    fs::create_directories(BuildDir, EC);
    sys::ProgramResult R = sys::runProgram(P.Args, P.Log);
    double Secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - T0)
            .count();
    Logs.push_back(P.Log);
    if ((Res.Signal = sys::interrupted()))
      return Res;
    if (R.succeeded()) {
      std::cout << "ilkc: " << P.Done << " in " << seconds(Secs) << "\n";
      if (&P == &Phases.back() && O.Tests)
        std::cout << tailOf(P.Log, 3);
      continue;
    }
    std::cout << tailOf(P.Log, 80) << std::flush;
    if (!R.Started)
      Res.Error = P.What + " failed: " + R.Error;
    else
      Res.Error = P.What + " failed after " + seconds(Secs) + " (" +
                  (R.Signal ? "killed by signal " + std::to_string(R.Signal)
                            : "exit code " + std::to_string(R.ExitCode)) +
                  ")";
    Res.KeptLogs = keepLogs(BuildDir, Logs);
    return Res;
  }
  Res.Ok = true;
  return Res;
}
