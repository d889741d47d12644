//===- Evaluator.h - Numeric semantics of ILK ops ---------------*- C++ -*-===//
//
// The reference implementation of every op: ilk-run evaluates functions with
// it and constant-fold uses it to compute folded constants, so the two can
// never disagree. Values are dense matrices in the layout of Type::rows() x
// Type::cols(): poses are 4x4 homogeneous matrices, twists and accelerations
// 6-vectors [angular; linear], Jacobians 6xN. The interpreter is its own
// library (ILKInterp), the only one of the compiler that includes the
// generated code's runtime: ik.* ops run the runtime's solvers.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_INTERP_EVALUATOR_H
#define ILK_INTERP_EVALUATOR_H

#include "ilk/IR/FrameGraph.h"
#include "ilk/IR/IR.h"

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace ilk {

using RtValue = Eigen::MatrixXd;

/// What one position-IK solve of an evaluation did (ilk-run reports it).
struct IKSolveReport {
  const Op *Solve = nullptr;
  bool Converged = false;
  std::string Status; ///< the runtime's name (ik_status_name)
  int Iterations = 0, Restarts = 0;
  double PosError = 0, RotError = 0; ///< m, rad (0 where not asked)
};

class Evaluator {
public:
  explicit Evaluator(const Module &M);

  /// Evaluates \p O on operand values (in operand order) of its operand
  /// types. Evaluation cannot fail: the module is verified (an op the
  /// verifier would reject is an internal error), and what no input can
  /// make finite is the caller's to check in the result.
  void evalOp(const Op &O, const std::vector<const RtValue *> &Operands,
              RtValue &Result) const;

  /// Evaluates a whole function on arguments of its argument types.
  std::vector<RtValue> evalFunction(const Function &F,
                                    const std::vector<RtValue> &Args) const;

  /// With \p Log set, every ik.pos* evaluation appends its report there.
  void setIKLog(std::vector<IKSolveReport> *Log) const { IKLog = Log; }
  /// The tolerances ik.pos* ops solve to (the runtime's defaults).
  static void getIKPosTolerances(double &Pos, double &Rot);

  /// The value of a `const` op's literal list for type \p T.
  static RtValue literalToValue(const Type &T, const std::vector<double> &Nums);
  /// The literal list a `const` of type \p T needs to produce \p V.
  static std::vector<double> valueToLiteral(const Type &T, const RtValue &V);

private:
  void evalIK(const Op &O, const std::vector<const RtValue *> &Operands,
              RtValue &Result) const;

  const Module &M;
  std::unique_ptr<FrameGraph> G;
  mutable std::vector<IKSolveReport> *IKLog = nullptr;
};

/// Evaluates one function repeatedly: operands are resolved to slots once,
/// and the values' storage is reused from call to call, so evaluating a large
/// function at many inputs does not allocate per op.
class FunctionEvaluator {
public:
  FunctionEvaluator(const Evaluator &E, const Function &F);
  /// Evaluates the function on arguments of its argument types.
  void run(const std::vector<RtValue> &Args, std::vector<RtValue> &Outputs);
  /// After a successful run: the value computed for \p V (an argument or an
  /// op result of the function), or null.
  const RtValue *valueOf(const Value *V) const;

private:
  const Evaluator &E;
  const Function &F;
  std::vector<std::vector<int>> OperandSlots; ///< per op; -1: undefined
  std::vector<RtValue> Slots;                 ///< arguments, then one per op
  std::vector<const Value *> SlotValue;       ///< the value of each slot
  std::vector<const RtValue *> In;
};

} // namespace ilk

#endif // ILK_INTERP_EVALUATOR_H
