//===- DCE.cpp - Dead code elimination ------------------------------------===//
//
// One backward sweep: an op is live if it has side effects (the terminator)
// or a live op uses its result.
//
//===----------------------------------------------------------------------===//
#include "ilk/Passes/Pass.h"

#include "ilk/Support/PtrMap.h"

using namespace ilk;

namespace {
class DCE : public Pass {
public:
  const char *getName() const override { return "dce"; }
  bool run(Module &M, DiagEngine &Diags) override;
};
} // namespace

bool DCE::run(Module &M, DiagEngine &) {
  bool Changed = false;
  for (auto &F : M.Functions) {
    PtrSet<Value> Live;
    std::vector<bool> Keep(F->Body.size(), false);
    for (size_t I = F->Body.size(); I-- > 0;) {
      const Op &O = *F->Body[I];
      if (hasProp(O.Kind, Pure) && !Live.count(&O.Result))
        continue;
      Keep[I] = true;
      for (const Value *V : O.Operands)
        Live.insert(V);
    }
    std::vector<std::unique_ptr<Op>> Body;
    for (size_t I = 0; I < F->Body.size(); ++I)
      if (Keep[I])
        Body.push_back(std::move(F->Body[I]));
    // Every user of a dead op is dead too, so nothing kept refers to the
    // ops deleted here.
    if (Body.size() != F->Body.size())
      Changed = true;
    F->Body = std::move(Body);
  }
  return Changed;
}

std::unique_ptr<Pass> ilk::createDCEPass() { return std::make_unique<DCE>(); }
