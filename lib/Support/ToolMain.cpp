//===- ToolMain.cpp - What every tool's main() does -----------------------===//
#include "ilk/Support/ToolMain.h"
#include "ilk/Support/Diagnostics.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>

using namespace ilk;

int ilk::runTool(const char *Name, int Argc, char **Argv,
                 int (*Main)(int, char **)) {
  DiagEngine::setToolName(Name);
  int RC;
  try {
    RC = Main(Argc, Argv);
  } catch (const std::bad_alloc &) {
    std::cerr << Name << ": error: out of memory\n";
    return 1;
  }
  errno = 0;
  std::cout.flush();
  bool Bad = !std::cout;
  if (std::fflush(stdout) != 0 || std::ferror(stdout))
    Bad = true;
  if (Bad) {
    std::cerr << Name << ": error: cannot write to standard output"
              << (errno ? std::string(": ") + std::strerror(errno) : "")
              << "\n";
    return RC ? RC : 1;
  }
  return RC;
}

int ilk::toolError(const std::string &Msg) {
  std::cerr << DiagEngine::getToolName() << ": error: " << Msg << "\n";
  return 1;
}

void ilk::toolNote(const std::string &Msg) {
  std::cerr << DiagEngine::getToolName() << ": note: " << Msg << "\n";
}
