//===- Pass.h - Passes and the pass manager ---------------------*- C++ -*-===//
#ifndef ILK_PASSES_PASS_H
#define ILK_PASSES_PASS_H

#include "ilk/IR/IR.h"
#include "ilk/IR/Printer.h"
#include "ilk/Support/Diagnostics.h"

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace ilk {

class Pass {
public:
  virtual ~Pass();
  /// The command-line name (Passes.def).
  virtual const char *getName() const = 0;
  /// Runs over the module; returns true if the IR changed.
  virtual bool run(Module &M, DiagEngine &Diags) = 0;
};

#define ILK_PASS(Flag, Factory, Description) std::unique_ptr<Pass> Factory();
#include "ilk/Passes/Passes.def"

/// Runs passes in order, verifying the module after each one by default.
class PassManager {
public:
  /// Appends one pass by flag, or a named pipeline ("O2"). Returns false if
  /// the name is unknown.
  bool add(const std::string &Name);
  /// Parses "a,b,c". On failure sets \p Error.
  bool addPipeline(const std::string &Text, std::string &Error);

  void setVerifyEach(bool V) { VerifyEach = V; }
  /// Prints the module after each pass, with a header line, to \p OS.
  void setPrintAfterAll(std::ostream *OS, PrintOptions PO = {}) {
    PrintAfterAll = OS;
    DumpOptions = PO;
  }

  LogicalResult run(Module &M, DiagEngine &Diags);
  bool empty() const { return Steps.empty(); }

private:
  struct Step {
    std::vector<std::unique_ptr<Pass>> Passes;
    bool Repeat = false;
  };
  std::vector<Step> Steps;
  bool VerifyEach = true;
  std::ostream *PrintAfterAll = nullptr;
  PrintOptions DumpOptions;
};

struct PassInfo {
  const char *Flag;
  const char *Description;
  bool IsPipeline;
};
/// Every registered pass and pipeline, for --help and --list-passes.
const std::vector<PassInfo> &getRegisteredPasses();

/// Op counts of one function, for --stats (see docs/Passes.md).
struct OpStats {
  unsigned Mul = 0, Add = 0, Sin = 0, Cos = 0, Other = 0, Ops = 0;
};
OpStats computeStats(const Function &F);
/// `<function>: mul=N add=N sin=N cos=N other=N ops=N`
std::string formatStats(const Module &M, const Function &F);

} // namespace ilk

#endif // ILK_PASSES_PASS_H
