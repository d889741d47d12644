//===- C99Runtime.cpp - The C99 runtime a package carries -----------------===//
#include "ilk/CodeGen/C99Runtime.h"
#include "ilk/CodeGen/EmbeddedFiles.h"

using namespace ilk;

std::vector<std::pair<std::string, std::string>>
ilk::getC99RuntimeFiles(bool WithIK) {
  std::vector<std::pair<std::string, std::string>> Files;
  for (const EmbeddedFile &E : getEmbeddedFiles(EmbeddedSet::C99Runtime)) {
    std::string Name = std::string("ilk/") + E.Name;
    if (!WithIK && Name.rfind("ilk/ilk_ik.", 0) == 0)
      continue;
    Files.push_back({Name, E.Text});
  }
  return Files;
}
