//===- ilkc.cpp - The ilkc driver -----------------------------------------===//
//
// Thin: the body is ilk::compileMain (lib/Tools), so tests and other drivers
// reuse it.
//
//===----------------------------------------------------------------------===//
#include "ilk/Support/ToolMain.h"
#include "ilk/Tools/Drivers.h"

int main(int Argc, char **Argv) {
  return ilk::runTool("ilkc", Argc, Argv, ilk::compileMain);
}
