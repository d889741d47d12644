//===- ilk-run.cpp - The ilk-run driver -----------------------------------===//
//
// Thin: the body is ilk::runMain (lib/Tools), so tests and other drivers reuse
// it.
//
//===----------------------------------------------------------------------===//
#include "ilk/Support/ToolMain.h"
#include "ilk/Tools/Drivers.h"

int main(int Argc, char **Argv) {
  return ilk::runTool("ilk-run", Argc, Argv, ilk::runMain);
}
