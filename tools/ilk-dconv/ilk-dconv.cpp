//===- ilk-dconv.cpp - The ilk-dconv driver -------------------------------===//
//
// Thin: the body is ilk::dconvMain (lib/Tools).
//
//===----------------------------------------------------------------------===//
#include "ilk/Support/ToolMain.h"
#include "ilk/Tools/Drivers.h"

int main(int Argc, char **Argv) {
  return ilk::runTool("ilk-dconv", Argc, Argv, ilk::dconvMain);
}
