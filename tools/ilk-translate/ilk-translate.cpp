//===- ilk-translate.cpp - The ilk-translate driver -----------------------===//
//
// Thin: the body is ilk::translateMain (lib/Tools), so tests and other drivers
// reuse it.
//
//===----------------------------------------------------------------------===//
#include "ilk/Support/ToolMain.h"
#include "ilk/Tools/Drivers.h"

int main(int Argc, char **Argv) {
  return ilk::runTool("ilk-translate", Argc, Argv, ilk::translateMain);
}
