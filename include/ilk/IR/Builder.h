//===- Builder.h - Creating ops and rewriting function bodies ---*- C++ -*-===//
#ifndef ILK_IR_BUILDER_H
#define ILK_IR_BUILDER_H

#include "ilk/IR/IR.h"

#include "ilk/Support/PtrMap.h"

#include <unordered_map>

namespace ilk {

/// Creates an op with a result of type \p Ty (ignored for terminators).
std::unique_ptr<Op> makeOp(OpKind K, Type Ty, std::vector<Value *> Operands,
                           Location Loc);
/// A `const` of type f64.
std::unique_ptr<Op> makeConst(double V, Location Loc);
/// A `const` of any type from its literal list (see Type::numLiteralValues).
std::unique_ptr<Op> makeConst(Type Ty, std::vector<double> Nums, Location Loc);

/// If \p V is defined by a `const` of type f64, returns its value.
bool getConstF64(const Value *V, double &Out);
/// True if \p V is defined by a `const`.
bool isConstant(const Value *V);

/// Rewrites a function body in one forward sweep: the body is taken out,
/// each op is handed back with its operands already mapped through earlier
/// replacements, and the pass keeps it, replaces its result by another value
/// or inserts new ops. Dropped ops stay alive until finish(), so value
/// addresses are never reused during the sweep.
class BodyRewriter {
public:
  explicit BodyRewriter(Function &F);
  ~BodyRewriter() { finish(); }

  size_t size() const { return Old.size(); }
  /// Op \p I of the old body, not yet taken.
  const Op &peek(size_t I) const { return *Old[I]; }
  /// Keeps every op of the old body unchanged.
  void keepAll() {
    for (size_t I = 0; I < Old.size(); ++I)
      keep(take(I));
  }
  /// Takes op \p I out of the old body, operands remapped.
  std::unique_ptr<Op> take(size_t I);
  void keep(std::unique_ptr<Op> O);
  /// Drops \p O; later uses of its result see \p V instead.
  void replace(std::unique_ptr<Op> O, Value *V);
  /// Drops \p O whose result no later op refers to directly.
  void drop(std::unique_ptr<Op> O) {
    Dropped.push_back(std::move(O));
    Changed = true;
  }
  /// Appends a new op to the new body and returns its result.
  Value *insert(std::unique_ptr<Op> O);
  /// Installs the new body. Returns true if anything changed.
  bool finish();
  void markChanged() { Changed = true; }
  /// A stable order of values: arguments first, then ops as emitted.
  unsigned getOrder(const Value *V) const;

private:
  Function &F;
  std::vector<std::unique_ptr<Op>> Old, New, Dropped;
  PtrMap<Value, Value *> Repl;
  PtrMap<Value, unsigned> Order;
  bool Changed = false, Done = false;
};

} // namespace ilk

#endif // ILK_IR_BUILDER_H
