//===- EmbeddedFiles.cpp - Files built into the compiler ------------------===//
#include "ilk/CodeGen/EmbeddedFiles.h"

#include <cstring>

using namespace ilk;

const std::vector<EmbeddedFile> &ilk::getEmbeddedFiles(EmbeddedSet Set) {
  static const std::vector<EmbeddedFile> Templates = {
#include "Templates.inc"
  };
  static const std::vector<EmbeddedFile> C99Runtime = {
#include "C99Runtime.inc"
  };
  static const std::vector<EmbeddedFile> PythonRuntime = {
#include "PythonRuntime.inc"
  };
  static const std::vector<EmbeddedFile> OctaveRuntime = {
#include "OctaveRuntime.inc"
  };
  switch (Set) {
  case EmbeddedSet::Templates:
    return Templates;
  case EmbeddedSet::C99Runtime:
    return C99Runtime;
  case EmbeddedSet::PythonRuntime:
    return PythonRuntime;
  case EmbeddedSet::OctaveRuntime:
    return OctaveRuntime;
  }
  return Templates;
}

const char *ilk::findEmbeddedFile(EmbeddedSet Set, const char *Name) {
  for (const EmbeddedFile &F : getEmbeddedFiles(Set))
    if (std::strcmp(F.Name, Name) == 0)
      return F.Text;
  return nullptr;
}
