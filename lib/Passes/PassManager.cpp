//===- PassManager.cpp - Running and registering passes -------------------===//
#include "ilk/IR/Printer.h"
#include "ilk/IR/Verifier.h"
#include "ilk/Passes/Pass.h"
#include "ilk/Support/Format.h"

#include <cstring>
#include <ostream>

using namespace ilk;

Pass::~Pass() = default;

static std::unique_ptr<Pass> createPass(const std::string &Name) {
#define ILK_PASS(Flag, Factory, Description)                                   \
  if (Name == Flag)                                                            \
    return Factory();
#include "ilk/Passes/Passes.def"
  return nullptr;
}

static const char *findPipeline(const std::string &Name) {
#define ILK_PIPELINE(PName, Passes, Description)                               \
  if (Name == PName)                                                           \
    return Passes;
#include "ilk/Passes/Passes.def"
  return nullptr;
}

const std::vector<PassInfo> &ilk::getRegisteredPasses() {
  static const std::vector<PassInfo> Infos = {
#define ILK_PASS(Flag, Factory, Description) {Flag, Description, false},
#define ILK_PIPELINE(Name, Passes, Description) {Name, Description, true},
#include "ilk/Passes/Passes.def"
  };
  return Infos;
}

bool PassManager::add(const std::string &Name) {
  if (const char *Pipe = findPipeline(Name)) {
    std::vector<std::string> Parts = splitString(Pipe, ',');
    bool AllPasses = true;
    for (const std::string &P : Parts)
      AllPasses &= !findPipeline(P);
    if (!AllPasses) {
      for (const std::string &P : Parts)
        if (!add(P))
          return false;
      return true;
    }
    Step S;
    S.Repeat = true;
    for (const std::string &P : Parts)
      S.Passes.push_back(createPass(P));
    Steps.push_back(std::move(S));
    return true;
  }
  std::unique_ptr<Pass> P = createPass(Name);
  if (!P)
    return false;
  Step S;
  S.Passes.push_back(std::move(P));
  Steps.push_back(std::move(S));
  return true;
}

bool PassManager::addPipeline(const std::string &Text, std::string &Error) {
  for (const std::string &Name : splitString(Text, ',')) {
    if (Name.empty())
      continue;
    if (!add(Name)) {
      std::vector<std::string> All;
      for (const PassInfo &I : getRegisteredPasses())
        All.push_back(I.Flag);
      Error = "unknown pass '" + Name + "'";
      std::string Near = closestMatch(Name, All);
      if (!Near.empty())
        Error += "; did you mean '" + Near + "'?";
      return false;
    }
  }
  return true;
}

LogicalResult PassManager::run(Module &M, DiagEngine &Diags) {
  for (Step &S : Steps) {
    for (unsigned Round = 0; Round < (S.Repeat ? 8u : 1u); ++Round) {
      bool Changed = false;
      for (auto &P : S.Passes) {
        bool C = P->run(M, Diags);
        Changed |= C;
        if (PrintAfterAll) {
          *PrintAfterAll << "// -----// IR Dump After " << P->getName()
                         << (C ? "" : " (unchanged)") << " //----- //\n";
          printModule(M, Diags.getSourceMgr(), *PrintAfterAll, DumpOptions);
        }
        if (Diags.getNumErrors())
          return failure();
        if (VerifyEach && C && failed(verifyModule(M, Diags))) {
          Diags.error(M.Loc) << "pass '" << P->getName()
                             << "' produced invalid IR (this is a bug in ILK)";
          return failure();
        }
      }
      if (!Changed)
        break;
    }
  }
  return success();
}

OpStats ilk::computeStats(const Function &F) {
  OpStats S;
  for (const auto &O : F.Body) {
    switch (O->Kind) {
    case OpKind::Return:
      continue;
    case OpKind::Mul:
      ++S.Mul;
      break;
    case OpKind::Add:
    case OpKind::Sub:
      ++S.Add;
      break;
    case OpKind::Sin:
      ++S.Sin;
      break;
    case OpKind::Cos:
      ++S.Cos;
      break;
    default:
      if (!hasProp(O->Kind, Move) && !hasProp(O->Kind, ConstantLike))
        ++S.Other;
      break;
    }
    ++S.Ops;
  }
  return S;
}

std::string ilk::formatStats(const Module &M, const Function &F) {
  OpStats S = computeStats(F);
  return M.str(F.Name) + ": mul=" + std::to_string(S.Mul) +
         " add=" + std::to_string(S.Add) + " sin=" + std::to_string(S.Sin) +
         " cos=" + std::to_string(S.Cos) + " other=" + std::to_string(S.Other) +
         " ops=" + std::to_string(S.Ops);
}
