//===- CFamilyEmitter.h - One printer for C and C++ bodies ------*- C++ -*-===//
//
// The Eigen and C99 back ends print function bodies of the emission plan the
// same way: one statement per op, values named after their ILK names, a
// value returned once computed straight into its output, large bodies in
// parts, position IK as a call of the runtime's solver. CFamilyEmitter owns
// that walk and every op case; a target supplies its syntax (a CSyntax row)
// and the few things its layout of aggregates decides (Eigen's typed
// matrices against C's structs of double arrays). Like MLIR's one emitter for
// C and C++, the differences are data, not a second printer.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_LIB_CODEGEN_CFAMILYEMITTER_H
#define ILK_LIB_CODEGEN_CFAMILYEMITTER_H

#include "ilk/CodeGen/CppNames.h"
#include "ilk/CodeGen/EmissionPlan.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/PtrMap.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace ilk {

struct IKInfo;

/// What a C-family target spells its own way in a function body.
struct CSyntax {
  const char *Math;       ///< prefix of the math library's calls
  const char *Runtime;    ///< prefix of the runtime's functions
  const char *Infinity;   ///< an infinite double (IK limits)
  const char *TableConst; ///< qualifiers of a constant table in a body
  const char *Arrow;      ///< selects a member of the parts' record
  const char *CommentOpen, *CommentClose;
  const char *AxisOpen, *AxisClose; ///< a joint axis as a runtime argument
  /// The runtime's types of the fixed-size values (twists, accelerations
  /// and forces share one).
  const char *Vec3, *Rot3, *Pose, *Motion, *Inertia;
  /// Aggregates are passed by pointer (C), not by reference (C++).
  bool ByPointer;
  /// Every compound expression is parenthesized (MISRA C:2012 rule 12.1).
  bool Parenthesize;
  /// One declarator per declaration.
  bool OneDeclaratorPerLine;
  /// The runtime's sincos_batch takes the count (C has no array templates).
  bool SinCosCount;
  /// The record is `typedef struct {...} T;` (C), not `struct T {...};`.
  bool TypedefRecord;
  /// An empty parameter list is `(void)` (C).
  bool VoidParams;
};

/// The name in \p Syn of a value of type \p T; jac and jstate types, whose
/// names depend on their size, come from \p Sized(T).
template <class SizedFn>
std::string cFamilyType(const CSyntax &Syn, const Type &T, SizedFn &&Sized) {
  switch (T.Kind) {
  case TypeKind::F64:
    return "double";
  case TypeKind::Vec3:
    return Syn.Vec3;
  case TypeKind::Rot3:
    return Syn.Rot3;
  case TypeKind::Pose:
    return Syn.Pose;
  case TypeKind::Twist:
  case TypeKind::Accel:
  case TypeKind::Force:
    return Syn.Motion;
  case TypeKind::Inertia:
    return Syn.Inertia;
  case TypeKind::Jac:
  case TypeKind::JState:
    return Sized(T);
  }
  ilk_unreachable("a type kind without a C-family type");
}

/// What both C-family targets know of a module: the emission plan and the
/// prefix of the names they print.
struct TargetModel {
  TargetModel(const Module &M, DiagEngine &D, const CodeGenOptions &O)
      : M(M), Diags(D), Opts(O), Plan(M), Dofs(Plan.getNumDofs()) {}
  bool anyIK() const { return Plan.anyIK(); }
  /// Reports a value of \p F or an IK work area larger than the target
  /// holds: \p Limit doubles per value; \p IKSize gives the doubles
  /// position IK over K coordinates needs. \p What names the limit in
  /// errors, \p IKWhat is the error of an IK op (with K and its size).
  LogicalResult checkSizes(const Function &F, size_t Limit, const char *What,
                           size_t (*IKSize)(size_t K, unsigned Dofs),
                           std::string (*IKWhat)(size_t K, size_t Size,
                                                 unsigned Dofs)) const;

  const Module &M;
  DiagEngine &Diags;
  const CodeGenOptions &Opts;
  ModulePlan Plan;
  unsigned Dofs;
  std::string Robot; ///< the namespace, or the prefix of every C name
};

/// A solver of the plan with its names in the target.
struct TargetSolver : SolverPlan {
  std::string Name;
  std::vector<std::string> ArgNames, OutNames;
  /// Per output: for a Jacobian, the array naming its columns' joints.
  std::vector<std::string> ColumnArrays;

  /// Names the arguments and outputs, avoiding the names \p Params holds.
  void nameParameters(const Module &M, NameScope Params);
  /// Names the column arrays, names of the scope \p Globals.
  void nameColumnArrays(const Module &M, NameScope &Globals);
};

/// How the code refers to a value.
struct CName {
  enum Kind {
    Scalar,   ///< a double expression (local, argument, literal, trig entry)
    Object,   ///< an aggregate object (local, constant, reference)
    Pointer,  ///< a pointer to an aggregate (argument, output)
    ScalarOut ///< a pointer to a double output
  } K = Scalar;
  std::string S;
};

/// Prints one function body of the emission plan.
class CFamilyEmitter {
public:
  virtual ~CFamilyEmitter() = default;
  /// Prints the function (its parts and record first, when split).
  void run();

protected:
  CFamilyEmitter(const TargetModel &T, const TargetSolver &S, std::ostream &OS,
                 BodyPlan B, const CSyntax &Syn, NameScope Scope,
                 const std::vector<std::string> &PartNames,
                 const std::string &RecordType);

  // What the target decides.
  virtual std::string typeName(const Type &T) const = 0;
  /// The declaration of the solver (without ';' or body).
  virtual std::string signature() const = 0;
  /// The parameter declaration of argument \p I, output \p K.
  virtual std::string argDecl(size_t I) const = 0;
  virtual std::string outDecl(size_t K) const = 0;
  /// How a body names constant pose \p I of the plan.
  virtual CName constantName(unsigned I) = 0;
  /// The parameter (declaration or argument) giving a part the constant
  /// poses; empty when they are not passed.
  virtual std::string constantsParam(bool Decl) const = 0;
  /// Statements at the start and end of the body (or of the solver calling
  /// its parts), and at the start of part \p P.
  virtual void prologue(bool Parts) = 0;
  virtual void epilogue() = 0;
  virtual void partPrologue(const BodySplit::Part &P) = 0;
  /// Element (\p R, \p C) of aggregate \p N of type \p T.
  virtual std::string element(const CName &N, const Type &T, unsigned R,
                              unsigned C) const = 0;
  /// Computes the result of \p O from all its elements, listed in the
  /// order of an ILK literal of its type.
  virtual void emitElements(const Op &O,
                            const std::vector<std::string> &Elems) = 0;
  /// twist.make, accel.make (operands stacked as rows), jac.make (as
  /// columns).
  virtual void emitStack(const Op &O) = 0;
  /// pose.rot, pose.pos, twist/accel.ang/lin, jac.get: the block of the
  /// operand of the result's shape at (\p Row, \p Col).
  virtual void emitSlice(const Op &O, unsigned Row, unsigned Col) = 0;
  /// twist.add, twist.sum, force.add (\p Neg false) and twist.neg.
  virtual void emitMotionArith(const Op &O, bool Neg) = 0;
  virtual void emitReturn(const Op &O) = 0;
  /// After the common prelude of ik op \p O (its result declared, the
  /// ik_coords table and, for position IK, the ik_lo, ik_hi tables): the
  /// call of the runtime's solver, closing the block.
  virtual void emitIKSolve(const Op &O, const IKInfo &Info) = 0;
  /// Writes piece \p P of output \p Out, of type \p OutTy.
  virtual void writePiece(const CName &Out, const Type &OutTy,
                          const OutputPiece &P) = 0;

  // What the targets share.
  const CName &name(const Value *V) { return Names[V]; }
  /// A double value.
  std::string scalar(const Value *V) {
    const CName &N = name(V);
    return N.K == CName::ScalarOut ? "(*" + N.S + ")" : N.S;
  }
  /// An aggregate value as the runtime's functions take it.
  std::string ref(const Value *V) {
    const CName &N = name(V);
    return !Syn.ByPointer || N.K == CName::Pointer ? N.S : "&" + N.S;
  }
  std::string num(double V) const { return cppDouble(V); }
  std::string paren(const std::string &X) const {
    return Syn.Parenthesize ? "(" + X + ")" : X;
  }
  /// Element \p I of value \p V, counting row by row.
  std::string elem(const Value *V, unsigned I) {
    return element(name(V), V->Ty, I / V->Ty.cols(), I % V->Ty.cols());
  }
  bool isDirect(const Op &O) const {
    return O.hasResult() && B.DirectOut.count(&O.Result);
  }
  /// Declares the result of \p O unless it is computed into its output.
  void decl(const Op &O);
  /// The result of \p O, a double or (C++) any value, is \p Expr.
  void assign(const Op &O, const std::string &Expr);
  /// The result of \p O is computed by runtime function \p Fn.
  void call(const Op &O, const std::string &Fn, const std::string &Args);
  /// The joint's rate s * q(c) and position s * q(c) + o of coordinate
  /// rates (positions) \p Q.
  std::string jointRate(const Joint &J, const Value *Q);
  std::string jointValue(const Joint &J, const Value *Q);
  std::string axis(const Joint &J) const;

  const TargetModel &T;
  const Module &M;
  const TargetSolver &S;
  const Function &F;
  std::ostream &OS;
  const BodyPlan B;
  const CSyntax &Syn;
  BodySplit Split;
  PtrMap<Value, CName> Names;
  std::string TrigX, TrigS, TrigC; ///< names of the batch's arrays
  std::string Record;              ///< the parts' record parameter

private:
  void emitOp(const Op &O);
  void emitIK(const Op &O);
  void emitTrigBatch();
  /// The statements [Begin, End) of the plan, each stored into the record
  /// when a later part reads it.
  void emitStatements(size_t Begin, size_t End);
  /// The body as parts (BodySplit), and the solver calling them.
  void emitParts();
  /// The parameters (\p Decl) or arguments of part \p P.
  std::vector<std::string> partParams(const BodySplit::Part &P, bool Decl);

  NameScope Scope;
  const std::vector<std::string> &PartNames;
  const std::string &RecordType;
};

} // namespace ilk

#endif // ILK_LIB_CODEGEN_CFAMILYEMITTER_H
