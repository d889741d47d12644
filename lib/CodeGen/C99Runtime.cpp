//===- C99Runtime.cpp - The C99 runtime a package carries -----------------===//
#include "ilk/CodeGen/C99Runtime.h"

using namespace ilk;

namespace {
struct Embedded {
  const char *Name;
  const char *Text;
};
const Embedded Table[] = {
#include "C99Runtime.inc"
};
} // namespace

std::vector<std::pair<std::string, std::string>>
ilk::getC99RuntimeFiles(bool WithIK) {
  std::vector<std::pair<std::string, std::string>> Files;
  for (const Embedded &E : Table) {
    std::string Name = std::string("ilk/") + E.Name;
    if (!WithIK && Name.rfind("ilk/ilk_ik.", 0) == 0)
      continue;
    Files.push_back({Name, E.Text});
  }
  return Files;
}
