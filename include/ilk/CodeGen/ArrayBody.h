//===- ArrayBody.h - Straight-line array code of a lowered function -*- C++
//-*-===//
//
// What the array back ends (Python: NumPy/PyTorch; Octave/MATLAB) share: a
// function lowered to scalars becomes a DAG of scalars over the batch, each
// an array with one element per configuration. Scalars used once are written
// inline into their user; the others become locals, released after their
// last use where the language can. Aggregates are resolved to their elements
// at generation time (structuralElements); only arguments are read and
// outputs assembled, which, with the operators, the function names and IK,
// is what a back end's subclass says (ArraySyntax and the hooks).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_CODEGEN_ARRAYBODY_H
#define ILK_CODEGEN_ARRAYBODY_H

#include "ilk/CodeGen/EmissionPlan.h"
#include "ilk/Support/PtrMap.h"

#include <ostream>
#include <string>
#include <vector>

namespace ilk {

/// The spelling of an array language.
struct ArraySyntax {
  const char *Indent;     ///< of a statement in a function body
  const char *End;        ///< after a statement
  const char *Mul, *Div;  ///< elementwise products and quotients
  const char *NotEqual;   ///< elementwise comparison
  const char *CallPrefix; ///< before a math function's name
  const char *Sin, *Cos, *Sqrt, *Acos, *Floor, *Atan2;
  const char *Where;       ///< select(cond, a, b)
  const char *Zero;        ///< the zeros of the batch (broadcasts scalars)
  const char *TempPrefix;  ///< of generated locals
  unsigned MaxInlineDepth; ///< deeper expressions become locals
  std::string (*Number)(double); ///< a double literal
};

class ArrayBodyWriter {
public:
  /// Writes the statements into \p OS; returns the output expressions.
  std::vector<std::string> run();

protected:
  /// A scalar of the lowered program over the batch: a constant, an
  /// element of an array (a leaf), or arithmetic on other scalars.
  struct Node {
    enum Kind { Const, Leaf, Neg, Binary, Call } K = Const;
    double C = 0;
    std::string Text; ///< Leaf: the expression; Binary: operator; Call: name
    std::vector<unsigned> Args;
    unsigned Uses = 0, Left = 0;
    unsigned Depth = 0; ///< of its expression, when written inline
    std::string Name;   ///< of its local, once written
  };
  /// A statement: text and, between it, references to scalars.
  struct Part {
    std::string Text;
    int Node = -1;
  };
  using Stmt = std::vector<Part>;
  /// A value: its scalars, or (an argument, an IK result) a whole array
  /// whose elements are read when first needed.
  struct Val {
    std::vector<unsigned> E;
    std::string Whole;
  };

  ArrayBodyWriter(const Module &M, const ModulePlan &Plan, const Function &F,
                  const std::vector<std::string> &ArgNames, std::ostream &OS,
                  const ArraySyntax &Syn)
      : M(M), Plan(Plan), F(F), ArgNames(ArgNames), OS(OS), Syn(Syn) {}
  virtual ~ArrayBodyWriter() = default;

  // The back end's part.
  /// Reads the elements of the whole array \p P (of \p V's type) into P.E,
  /// in the order of an ILK literal of the type.
  virtual void readWhole(const Value *V, Val &P) = 0;
  /// A local holding the array of type \p T of scalars \p E; \p Out is the
  /// output it is assembled for (-1: none).
  virtual std::string assemble(const std::vector<unsigned> &E, const Type &T,
                               int Out) = 0;
  virtual void ikOp(const Op &O) = 0;
  /// The statement releasing locals \p Names (empty: the language has
  /// none).
  virtual std::string release(const std::vector<std::string> &Names) = 0;

  // Shared.
  const std::vector<unsigned> &elems(const Value *V);
  /// A local holding the value as an array of the batch; when assembled
  /// here for output \p Out, written for it.
  std::string whole(const Value *V, int Out = -1);
  std::string fresh() { return Syn.TempPrefix + std::to_string(Next++); }
  unsigned node(Node N);
  unsigned constant(double V);
  unsigned leaf(const std::string &Text);
  /// The comparison `x < y` (a boolean array).
  unsigned less(unsigned X, unsigned Y);
  /// Appends statement `<Name> = <Parts>` (no name: the parts alone).
  void stmt(const std::string &Name, Stmt Parts);
  /// "a, b, ..." of scalars \p E, as parts.
  Stmt list(const std::vector<unsigned> &E, const char *Sep = ", ");
  bool isConst(unsigned N) const { return Nodes[N].K == Node::Const; }
  /// The target of ik op \p O as the runtimes take it: velocity IK a twist
  /// [angular; linear] (6 scalars, the half not asked for zero), position
  /// IK a position (3) and a row-major rotation (9), identity or zero
  /// where the space does not ask for them.
  struct IKTarget {
    std::vector<unsigned> Twist, Pos, Rot;
  };
  IKTarget ikTarget(const Op &O);
  /// The runtimes' name of ik op \p O's space, a string literal of both
  /// languages: 'linear', 'angular' or 'pose'.
  static const char *ikSpaceLiteral(const Op &O);
  std::string constText(double V) const;

  const Module &M;
  const ModulePlan &Plan;
  const Function &F;
  const std::vector<std::string> &ArgNames;
  std::ostream &OS;
  const ArraySyntax &Syn;
  PtrMap<Value, Val> Vals;
  std::vector<Node> Nodes;
  std::vector<Stmt> Stmts;

private:
  void op(const Op &O);
  std::string ref(unsigned N, std::vector<std::string> &Dead);
  std::string expr(unsigned N, std::vector<std::string> &Dead, unsigned &Depth);
  void emit(const std::string &Line, std::vector<std::string> &Dead);

  unsigned Next = 0;
};

} // namespace ilk

#endif // ILK_CODEGEN_ARRAYBODY_H
