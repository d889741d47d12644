//===- ilk-opt.cpp - The ilk-opt driver -----------------------------------===//
//
// Thin: the body is ilk::optMain (lib/Tools), so tests and other drivers reuse
// it.
//
//===----------------------------------------------------------------------===//
#include "ilk/Support/ToolMain.h"
#include "ilk/Tools/Drivers.h"

int main(int Argc, char **Argv) {
  return ilk::runTool("ilk-opt", Argc, Argv, ilk::optMain);
}
