//===- CSE.cpp - Common subexpression elimination -------------------------===//
//
// Straight-line code has a single block, so a forward sweep with a table of
// the pure ops seen so far is complete: an op equal to an earlier one (same
// kind, operands, attributes and result type; commutative operands in either
// order) is replaced by it. The table is keyed by value order numbers, never
// by pointers, so the result does not depend on the allocator.
//
//===----------------------------------------------------------------------===//
#include "ilk/IR/Builder.h"
#include "ilk/Passes/Pass.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

using namespace ilk;

namespace {
class CSE : public Pass {
public:
  const char *getName() const override { return "cse"; }
  bool run(Module &M, DiagEngine &Diags) override;
};
} // namespace

template <typename T> static void append(std::string &K, const T &V) {
  K.append(reinterpret_cast<const char *>(&V), sizeof(V));
}

static std::string keyOf(const BodyRewriter &R, const Op &O) {
  std::string K;
  append(K, uint8_t(O.Kind));
  const Type &T = O.getType();
  append(K, uint8_t(T.Kind));
  append(K, T.N);
  append(K, T.Target.Id);
  append(K, T.Ref.Id);
  append(K, T.Point.Id);
  append(K, T.Coord.Id);
  append(K, O.Sym.Id);
  std::vector<unsigned> Ids;
  for (const Value *V : O.Operands)
    Ids.push_back(R.getOrder(V));
  if (hasProp(O.Kind, Commutative))
    std::sort(Ids.begin(), Ids.end());
  append(K, uint32_t(Ids.size()));
  for (unsigned Id : Ids)
    append(K, Id);
  for (int64_t I : O.Ints)
    append(K, I);
  for (double D : O.Nums) {
    // Compare bit patterns: 0.0 and -0.0 are different constants.
    uint64_t Bits;
    std::memcpy(&Bits, &D, sizeof(D));
    append(K, Bits);
  }
  return K;
}

bool CSE::run(Module &M, DiagEngine &) {
  bool Changed = false;
  for (auto &F : M.Functions) {
    BodyRewriter R(*F);
    std::unordered_map<std::string, Value *> Seen;
    Seen.reserve(R.size());
    for (size_t I = 0; I < R.size(); ++I) {
      std::unique_ptr<Op> O = R.take(I);
      if (!hasProp(O->Kind, Pure)) {
        R.keep(std::move(O));
        continue;
      }
      std::string K = keyOf(R, *O);
      auto It = Seen.find(K);
      if (It != Seen.end()) {
        if (!It->second->Name)
          It->second->Name = O->Result.Name;
        R.replace(std::move(O), It->second);
        continue;
      }
      Seen.emplace(std::move(K), O->getResult());
      R.keep(std::move(O));
    }
    Changed |= R.finish();
  }
  return Changed;
}

std::unique_ptr<Pass> ilk::createCSEPass() { return std::make_unique<CSE>(); }
