//===- EmissionPlan.h - What every back end prints --------------*- C++ -*-===//
//
// The target-neutral decisions of code generation, made once: per module the
// solvers and what they take, the joint of each coordinate, the distinct
// constant poses, the facts of every ik.* op and the IK solvers' forms; per
// function body the live ops, the values computed straight into an output,
// the make ops written element by element into one, the statement order and
// the batch of sines and cosines evaluated together. A back end (Targets.def)
// names things in its language and prints the plan; it decides none of this.
//
// The module must have passed the verifier.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_CODEGEN_EMISSIONPLAN_H
#define ILK_CODEGEN_EMISSIONPLAN_H

#include "ilk/CodeGen/CodeGenOptions.h"
#include "ilk/IR/FrameGraph.h"
#include "ilk/IR/IK.h"
#include "ilk/IR/IR.h"
#include "ilk/Support/PtrMap.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ilk {

/// A solver whose body is one ik.* op (and the pose.make feeding it)
/// returning its result: generated tests call it with targets of its FK.
struct IKForm {
  const Op *IK = nullptr;
  IKInfo Info;
  /// Per argument of the solver: 'g' guess or current q, 'p' position,
  /// 'r' rotation, 'T' pose, 'v' vec3 velocity, 'V' twist.
  std::string Roles;
};

/// The bound of the runtime's small sines and cosines, ILK_SINCOS_SMALL of
/// ilk_sincos.h (a unit test checks they agree): angles the joint limits
/// keep within +-SmallTrigBound take them.
constexpr double SmallTrigBound = 7.0;

/// What a back end needs to know of one function before printing it.
struct SolverPlan {
  const Function *F = nullptr;
  bool AllJState = true; ///< inputs are joint states only (q, qd, qdd)
  bool HasPose = false;  ///< some output is a pose
  /// Every sine and cosine is of a plain coordinate of the first input: an
  /// overload taking them precomputed can be emitted.
  bool TrigGiven = false;
  /// Operands of sin/cos that the joint limits bound to |x| <=
  /// SmallTrigBound (getValueRange): the runtime's small forms take them.
  PtrSet<Value> SmallTrig;
  bool HasIKPos = false; ///< has ik.pos ops (solver settings, diagnostics)
  bool HasIKVel = false; ///< has ik.vel ops
  bool HasIKForm = false;
  IKForm Form; ///< when HasIKForm
};

/// A distinct constant pose of the module (equal literals share one).
struct ConstantPose {
  Symbol Target, Ref;
  std::vector<double> Nums; ///< the literal: top three rows of the pose
};

/// The module-level plan.
class ModulePlan {
public:
  explicit ModulePlan(const Module &M);

  const Module &getModule() const { return M; }
  const FrameGraph &getFrameGraph() const { return G; }
  unsigned getNumDofs() const { return Dofs; }
  /// The joint named after coordinate \p C: the one that is the coordinate
  /// itself (scale 1, offset 0) if any, else the first one it moves.
  const Joint &getCoordJoint(unsigned C) const;

  const std::vector<SolverPlan> &solvers() const { return Solvers; }
  /// The plan of function \p F (one of the module's).
  const SolverPlan &solverOf(const Function *F) const;
  /// Index of \p F among the module's functions.
  size_t indexOf(const Function *F) const;
  bool anyIK() const;

  const std::vector<ConstantPose> &constants() const { return Constants; }
  /// The index in constants() of pose-typed const op \p O.
  unsigned constantOf(const Op &O) const;
  /// The facts of ik.* op \p O (its forward function, coordinates...).
  const IKInfo &ikInfo(const Op &O) const;

  /// What each column of a Jacobian of type \p T is, in order: the joint
  /// named after its coordinate (getCoordJoint), after the floating base's
  /// six body-twist components "<free joint>:wx" ... ":vz" when the path
  /// crosses it.
  std::vector<std::string> jacobianColumns(const Type &T) const;

  /// The joint op \p O (pose.joint, jac.col, twist.joint...) refers to.
  const Joint &joint(const Op &O) const;
  /// Whether joint op \p O is its joint's motion (successor wrt joint frame)
  /// rather than the inverse one.
  bool isForward(const Op &O) const;

private:
  bool matchIKForm(const Function &F, IKForm &Out) const;

  const Module &M;
  FrameGraph G;
  unsigned Dofs = 0;
  std::vector<int> CoordJoint;
  std::vector<SolverPlan> Solvers;
  std::vector<ConstantPose> Constants;
  std::map<const Op *, unsigned> ConstantIndex;
  std::map<const Op *, IKInfo> IK;
};

/// How sines and cosines of a function body are computed.
enum class TrigStrategy {
  Libm,  ///< one call each
  Batch, ///< the arguments independent of other sin/cos all at once
  Given, ///< read from the caller's sin_q/cos_q (SolverPlan::TrigGiven)
};

/// One statement of a body, in order.
struct Statement {
  enum Kind {
    Compute,     ///< op O, into a local or straight into its output
    TrigBatch,   ///< the batched sines and cosines (BodyPlan::TrigArgs)
    WriteOutput, ///< make-op tree topped by O written element-wise into it
  } K;
  const Op *O = nullptr;
};

/// The plan of one function body for one trig strategy.
struct BodyPlan {
  /// Outputs K with \p Copied[K] are not computed in place (a back end
  /// writes them in another shape).
  BodyPlan(const SolverPlan &S, TrigStrategy Trig,
           const std::vector<bool> &Copied = {});

  const SolverPlan &S;
  TrigStrategy Trig;
  PtrSet<Op> Live;              ///< ops whose result or effect is needed
  PtrMap<Value, unsigned> Uses; ///< uses by live ops
  PtrMap<Value, int> DirectOut; ///< value computed into output slot K
  PtrSet<Op> Inlined;           ///< make ops written element-wise
  /// Arguments of the batch: the first TrigSmall of them in
  /// SolverPlan::SmallTrig, computed by the runtime's small form.
  std::vector<const Value *> TrigArgs;
  unsigned TrigSmall = 0;
  PtrMap<Op, unsigned> TrigSlot; ///< batched sin/cos op -> index in TrigArgs
  std::vector<Statement> Statements;
  /// The body reads the constant poses (or calls a function that does).
  bool ReadsConstants = false;
  /// Some live op is position IK, velocity IK (the solver's settings and
  /// diagnostics are read; ILK without dce may hold dead ones).
  bool LivePosIK = false, LiveVelIK = false;

  /// Whether sin/cos op \p O reads a precomputed value (given or batched)
  /// instead of being computed by a statement.
  bool isPrecomputedTrig(const Op &O) const;
  /// Whether argument \p I is read.
  bool usesArg(size_t I) const { return Uses.count(S.F->Args[I].get()) > 0; }
};

/// A piece of an output a WriteOutput statement writes: value Src placed
/// with its element (0, 0) at (Row, Col) of the output, or, when Src is
/// null, a pose's bottom row (0 0 0 1) at Row.
struct OutputPiece {
  const Value *Src = nullptr;
  unsigned Row = 0, Col = 0;
};

/// The pieces the WriteOutput of make-op tree \p Top writes, in order: the
/// leaves of the tree of ops BodyPlan::Inlined holds (an operand of a
/// rot3.make, vec3.make or jstate.make is a leaf of its own).
std::vector<OutputPiece> outputPieces(const BodyPlan &B, const Op &Top);

/// A body printed as several functions (docs/CodeGen.md, "Large bodies").
/// C compilers take time superlinear in the size of one function (register
/// allocation over one huge block: the pose, Jacobian, twist and
/// acceleration of a 200-joint chain took 11 s as one C function, 45 s at
/// 400 joints; a 25-joint chain's, 2,300 elements, 0.4 s), so a forward
/// body of more elements than CodeGenOptions::MaxFunctionElements (4000) is
/// printed as parts of about half as many, static functions the solver
/// calls in order. A value a part computes and a later part reads goes into
/// a record the solver keeps on its stack (the batched sines and cosines
/// too) as soon as it is computed; later parts read it there. The results
/// are the same to the bit.
struct BodySplit {
  struct Part {
    size_t Begin = 0, End = 0;    ///< statements [Begin, End) of the body
    std::vector<bool> Args, Outs; ///< the arguments and outputs it touches
    bool Record = false;          ///< reads or writes the record
    bool WritesRecord = false;    ///< writes it
    /// Reads the sines, the cosines given to it (TrigStrategy::Given).
    bool GivenSin = false, GivenCos = false;
    std::vector<const Op *> Constants; ///< constant poses it reads
  };
  /// Empty: the body is one function.
  std::vector<Part> Parts;
  /// The pieces of outputs written right after the statement computing
  /// them (by statement index: the output, the piece), and those that stay
  /// with their WriteOutput (by its index), so that values are not kept
  /// until the end of the body for its outputs.
  std::map<size_t, std::vector<std::pair<const Op *, OutputPiece>>> Early;
  std::map<size_t, std::vector<OutputPiece>> Late;
  /// Values a part computes and a later one reads, in the order of the body.
  std::vector<const Value *> Crossing;
  /// The part that computes each crossing value.
  PtrMap<Value, unsigned> DefPart;
  /// The record holds the batch's sines and cosines.
  bool RecordTrig = false;

  bool isSplit() const { return !Parts.empty(); }
  /// Whether part \p P reads \p V from the record.
  bool readsRecord(const Value *V, unsigned P) const {
    const unsigned *D = DefPart.lookup(V);
    return D && *D < P;
  }
  /// Whether \p V is stored into the record where it is computed.
  bool stored(const Value *V) const { return DefPart.count(V); }
};

/// The parts of \p B: empty unless it is a forward body (no IK) of more
/// than \p MaxElements elements (0: never).
BodySplit splitBody(const BodyPlan &B, size_t MaxElements);

/// The size of body \p B for BodySplit: the elements its statements write.
size_t bodyElements(const BodyPlan &B);

/// The speed and effort limits of the coordinates, comma-separated C
/// literals (0.0: none given), in \p Vel and \p Eff; false when the model
/// gives none at all.
bool speedAndEffort(const ModulePlan &P, std::string &Vel, std::string &Eff);

/// For back ends that resolve every value to its elements (the batch
/// kernels, the Python code): whether \p O only rearranges elements (a
/// make, get or projection op), and then its result's elements in \p Out,
/// in the order an ILK literal of its type lists them (a pose its top three
/// rows), from those of its operands, which \p Elems(const Value *) gives.
/// Operands are read in order, each once.
template <class T, class ElemsFn>
bool structuralElements(const Op &O, ElemsFn &&Elems, std::vector<T> &Out) {
  Out.clear();
  auto Part = [&](unsigned Begin, unsigned N) {
    std::vector<T> Src = Elems(O.Operands[0]);
    Out.assign(Src.begin() + Begin, Src.begin() + Begin + N);
  };
  switch (O.Kind) {
  case OpKind::JStateGet:
  case OpKind::Vec3Get:
    Part(O.getIndex(), 1);
    return true;
  case OpKind::Rot3Get:
    Part(O.getRow() * 3 + O.getColumn(), 1);
    return true;
  case OpKind::TwistAng:
  case OpKind::AccelAng:
    Part(0, 3);
    return true;
  case OpKind::TwistLin:
  case OpKind::AccelLin:
    Part(3, 3);
    return true;
  case OpKind::PoseRot:
  case OpKind::PosePos: {
    std::vector<T> P = Elems(O.Operands[0]);
    for (unsigned R = 0; R < 3; ++R)
      if (O.Kind == OpKind::PosePos)
        Out.push_back(P[R * 4 + 3]);
      else
        for (unsigned C = 0; C < 3; ++C)
          Out.push_back(P[R * 4 + C]);
    return true;
  }
  case OpKind::JacGet: {
    std::vector<T> J = Elems(O.Operands[0]);
    unsigned N = O.Operands[0]->Ty.N;
    for (unsigned R = 0; R < 6; ++R)
      Out.push_back(J[R * N + O.getIndex()]);
    return true;
  }
  case OpKind::PoseMake: {
    std::vector<T> Rot = Elems(O.Operands[0]), Pos = Elems(O.Operands[1]);
    for (unsigned R = 0; R < 3; ++R) {
      for (unsigned C = 0; C < 3; ++C)
        Out.push_back(Rot[R * 3 + C]);
      Out.push_back(Pos[R]);
    }
    return true;
  }
  case OpKind::JacMake: {
    std::vector<std::vector<T>> Cols;
    for (const Value *Col : O.Operands)
      Cols.push_back(Elems(Col));
    for (unsigned R = 0; R < 6; ++R)
      for (const std::vector<T> &Col : Cols)
        Out.push_back(Col[R]);
    return true;
  }
  case OpKind::Vec3Make:
  case OpKind::Rot3Make:
  case OpKind::JStateMake:
  case OpKind::TwistMake:
  case OpKind::AccelMake:
    for (const Value *V : O.Operands) {
      std::vector<T> E = Elems(V);
      Out.insert(Out.end(), E.begin(), E.end());
    }
    return true;
  default:
    return false;
  }
}

/// How a back end spells the layout of aggregates in the descriptions of
/// describeValue.
struct LayoutWords {
  const char *Pose;   ///< after "pose", e.g. "" or " (4x4, row-major)"
  const char *Motion; ///< after "twist"/"acceleration": " [angular; linear]"
  /// After "Jacobian (6xN": e.g. ")" or ", row-major, rows [...])"
  const char *JacobianEnd;
};

/// A one-line description of what a value of type \p T is ("pose of tool
/// wrt base", "Jacobian (6x2) of tool wrt base, in base coordinates"), for
/// the comments and metadata of generated code.
std::string describeValue(const Module &M, const FrameGraph &G, const Type &T,
                          const LayoutWords &L);

/// Whether argument \p Arg of a forward solver is a floating base's pose,
/// twist or acceleration (the only such arguments the front ends make).
bool isBaseInput(const Value &Arg);

/// What the result of an IK solver of form \p F is ("joint positions
/// within the limits reaching the pose of tool wrt base (docs/IK.md)").
std::string describeIKResult(const Module &M, const IKForm &F);

/// Records the constant poses of \p M in \p O.KinGenConstants (--api
/// kingen keeps them as mc_config members through optimization).
void keepConstantPoses(const Module &M, CodeGenOptions &O);

} // namespace ilk

#endif // ILK_CODEGEN_EMISSIONPLAN_H
