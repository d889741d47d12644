//===- IR.h - ILK modules, functions, operations and values -----*- C++ -*-===//
//
// Ownership: a Module owns its Functions; a Function owns its argument Values
// and its Ops, kept in program order (straight-line code, one block); an Op
// owns its result Value. Operands are plain pointers to Values defined
// earlier. Passes rewrite a function in one forward sweep with a value
// replacement map, so no use lists are kept.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_IR_IR_H
#define ILK_IR_IR_H

#include "ilk/IR/Symbol.h"
#include "ilk/IR/Type.h"
#include "ilk/Support/SourceMgr.h"

#include <memory>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace ilk {

enum class OpKind : uint8_t {
#define ILK_OP(Enum, Mnemonic, Signature, Operands, Result, Props) Enum,
#include "ilk/IR/Ops.def"
};

enum OpProp : unsigned {
  Pure = 1u << 0,
  Commutative = 1u << 1,
  ConstantLike = 1u << 2,
  Move = 1u << 3,
  Geometric = 1u << 4,
  Terminator = 1u << 5,
  Iterative = 1u << 6, ///< an ik.* op: a solver loop around a forward function
  Builds = 1u << 7,    ///< a Move op that builds an aggregate from its parts
  Arith = 1u << 8,     ///< f64 arithmetic every vectorizer takes (no libm)
};

struct OpInfo {
  const char *Mnemonic;
  const char *Signature;
  const char *Operands; ///< kind letters of the value operands (Ops.def)
  char Result;          ///< kind letter of the result
  unsigned Props;
};

/// The type kind an Ops.def kind letter stands for ('j' and 'q' are both
/// JState); none for '.' and '-'.
std::optional<TypeKind> getKindOfLetter(char Letter);

const OpInfo &getOpInfo(OpKind K);
std::optional<OpKind> lookupOpKind(std::string_view Mnemonic);
unsigned getNumOpKinds();
inline bool hasProp(OpKind K, OpProp P) { return getOpInfo(K).Props & P; }

class Op;

/// An SSA value: a function argument or the result of an op.
class Value {
public:
  Type Ty;
  Op *Def = nullptr; ///< defining op, null for arguments
  int ArgNo = -1;    ///< argument index, -1 for op results
  Symbol Name;       ///< optional name hint kept for printing
};

class Op {
public:
  explicit Op(OpKind K, Location Loc = {}) : Kind(K), Loc(Loc) {
    Result.Def = this;
  }
  Op(const Op &) = delete;
  Op &operator=(const Op &) = delete;

  OpKind Kind;
  Location Loc;
  std::vector<Value *> Operands;
  Symbol Sym;                ///< `s` argument (joint)
  std::vector<int64_t> Ints; ///< `i` arguments
  std::vector<double> Nums;  ///< `n` argument
  Value Result;              ///< unused for terminators

  bool hasResult() const { return !hasProp(Kind, Terminator); }
  Value *getResult() { return &Result; }
  const Type &getType() const { return Result.Ty; }
  const char *getName() const { return getOpInfo(Kind).Mnemonic; }

  /// The meaning of the integer arguments (the verifier checks their
  /// ranges): the component of jstate.get, vec3.get and jac.get (a column),
  /// the row and column of rot3.get, the polarity (+1/-1) of jac.col.
  unsigned getIndex() const;
  unsigned getRow() const;
  unsigned getColumn() const;
  int getPolarity() const;
};

struct FuncOutput {
  Symbol Name;
  Type Ty;
  Location Loc;
};

class Function {
public:
  Symbol Name;
  Location Loc;
  std::vector<std::unique_ptr<Value>> Args;
  std::vector<FuncOutput> Outputs;
  std::vector<std::unique_ptr<Op>> Body; ///< ends with `return`

  Value *addArg(Symbol Name, Type Ty);
  /// The trailing return op, or null if the body does not end with one.
  Op *getReturn() const;
  /// Appends an op and returns it.
  Op *append(std::unique_ptr<Op> O);
  /// Finds an argument by name.
  Value *getArg(std::string_view Name, const SymbolTable &Syms) const;
};

/// A free joint is a floating base: any rigid motion of its successor
/// relative to its joint frame (the world). It has no joint coordinate; its
/// pose, twist and acceleration are function arguments, and a Jacobian across
/// it has six columns for it before the coordinates' (LangRef section 3).
enum class JointKind : uint8_t { Revolute, Prismatic, Free };

struct Joint {
  Symbol Name;
  JointKind Kind = JointKind::Revolute;
  bool isFree() const { return Kind == JointKind::Free; }
  uint32_t Coord = 0; ///< index in the joint-state vector
  double Scale = 1.0; ///< q_joint = Scale * q[Coord] + Offset
  double Offset = 0.0;
  double Axis[3] = {0, 0, 1}; ///< unit axis in the joint frame
  bool HasLimits = false;
  double Lower = 0.0, Upper = 0.0;
  /// The largest speed and effort the model gives (URDF <limit velocity
  /// effort>); 0: none given. Kept for the generated code's constants.
  double MaxVelocity = 0.0, MaxEffort = 0.0;
  Location Loc;
};

struct Frame {
  Symbol Name;
  int Parent = -1; ///< index of the parent frame, -1 for a root
  int Joint = -1;  ///< joint moving this frame relative to its parent, or -1
  Location Loc;
};

class Module {
public:
  explicit Module(SymbolTable &Syms) : Syms(&Syms) {}

  SymbolTable &getSymbols() const { return *Syms; }
  const std::string &str(Symbol S) const { return Syms->str(S); }

  Symbol Name;
  Location Loc;
  std::vector<Frame> Frames;
  std::vector<Joint> Joints;
  std::vector<std::unique_ptr<Function>> Functions;

  int findFrame(Symbol S) const;
  int findJoint(Symbol S) const;
  /// The joint op \p O (pose.joint, jac.col, ...) of a verified module names.
  const Joint &getJointOf(const Op &O) const;
  Function *findFunction(Symbol S) const;
  /// Number of joint coordinates: one more than the largest coordinate
  /// (cached with the name index).
  uint32_t getNumDofs() const;
  /// Rebuilds the name lookup tables (and the coordinate count) after
  /// Frames/Joints were edited.
  void reindex();

private:
  SymbolTable *Syms;
  mutable std::unordered_map<Symbol, int> FrameIndex, JointIndex;
  mutable size_t IndexedFrames = ~size_t(0), IndexedJoints = ~size_t(0);
  mutable uint32_t NumDofs = 0;
  void ensureIndex() const;
};

} // namespace ilk

#endif // ILK_IR_IR_H
