//===- Targets.cpp - The registry of back ends ----------------------------===//
#include "ilk/Target/Targets.h"
#include "ilk/Target/C99Emitter.h"
#include "ilk/Target/EigenEmitter.h"
#include "ilk/Target/OctaveEmitter.h"
#include "ilk/Target/PythonEmitter.h"

using namespace ilk;

const std::vector<Target> &ilk::getTargets() {
  static const std::vector<Target> Table = {
#define ILK_TARGET(Name, Description, Emit, UsesRuntime, KinGen, Python,       \
                   Taste, ScalarIR)                                            \
  {#Name, Description, Emit, UsesRuntime, KinGen, Python, Taste, ScalarIR},
#include "ilk/Target/Targets.def"
  };
  return Table;
}

const Target *ilk::findTarget(const std::string &Name) {
  for (const Target &T : getTargets())
    if (Name == T.Name)
      return &T;
  return nullptr;
}

std::string ilk::listTargetNames() {
  std::string S;
  for (const Target &T : getTargets())
    S += (S.empty() ? "" : ", ") + std::string(T.Name);
  return S;
}

std::string ilk::listTargetNames(bool (*Has)(const Target &), const char *Sep) {
  std::string S;
  for (const Target &T : getTargets())
    if (Has(T))
      S += (S.empty() ? "" : Sep) + std::string(T.Name);
  return S;
}
