//===- TestUtils.h - Helpers shared by the unit tests -----------*- C++ -*-===//
#ifndef ILK_UNITTESTS_TESTUTILS_H
#define ILK_UNITTESTS_TESTUTILS_H

#include "ilk/IR/IR.h"
#include "ilk/Interp/Evaluator.h"
#include "ilk/Support/Diagnostics.h"

#include <memory>
#include <random>
#include <string>

namespace ilk {

/// Owns everything a parsed module refers to.
struct TestModule {
  SourceMgr SM;
  DiagEngine Diags{SM};
  SymbolTable Syms;
  std::unique_ptr<Module> M;
  uint32_t File = 0;
  std::string Errors; ///< printed diagnostics
};

/// Parses and verifies \p Text; on failure M is null and Errors says why.
std::unique_ptr<TestModule> parseIR(const std::string &Text,
                                    bool Verify = true);

/// Prints the module of \p T.
std::string printIR(TestModule &T);

/// A random but valid module: a random frame tree with revolute, prismatic
/// and mimic joints on random unit axes, and functions computing poses,
/// Jacobians, twists, accelerations and scalar expressions of random frame
/// pairs.
std::string randomModuleText(uint64_t Seed);

/// Evaluates function \p F of \p M at \p Args.
std::vector<RtValue> evaluate(const Module &M, const Function &F,
                              const std::vector<RtValue> &Args);

/// Random inputs for the arguments of \p F.
std::vector<RtValue> randomArgs(const Function &F, std::mt19937_64 &G);

double maxRelDiff(const std::vector<RtValue> &A, const std::vector<RtValue> &B);

/// Paths of third-party data (../shared/data) and of repository files.
inline std::string shared(const std::string &P) {
  return std::string(ILK_SHARED_DATA_DIR) + "/" + P;
}
inline std::string source(const std::string &P) {
  return std::string(ILK_SOURCE_DIR) + "/" + P;
}

} // namespace ilk

#endif // ILK_UNITTESTS_TESTUTILS_H
