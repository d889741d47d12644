//===- BatchKernel.cpp - SIMD kernels over many configurations ------------===//
//
// A kernel is the solver's scalar program inside one loop over the
// configurations of a batch, which the compiler vectorizes (ILK_BATCH_LOOP:
// `omp simd`, or the compiler's own loop pragma) for the ISA the runtime
// dispatch picked (ILK_BATCH_KERNEL: target_clones). Aggregates never exist
// in a kernel: every value is resolved to its elements, so make, get and
// projection ops cost nothing and the loop body is only the arithmetic of
// the single-configuration solver, in the same order, so each lane computes
// what a single call computes, to the bit.
//
//===----------------------------------------------------------------------===//
#include "ilk/CodeGen/BatchKernel.h"
#include "ilk/CodeGen/CppNames.h"
#include "ilk/IR/OpCases.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/PtrMap.h"

#include <cmath>
#include <ostream>
#include <vector>

using namespace ilk;

static const char *const BatchSuffixes[] = {
    "_batch", "_batch_one", "_batch_kernel", "_batch_range", "_batch_entry"};

std::string ilk::uniqueSolverName(NameScope &Scope, const std::string &Base) {
  for (;;) {
    std::string N = Scope.unique(Base);
    bool Free = true;
    for (const char *X : BatchSuffixes)
      Free &= !Scope.taken(N + X);
    if (!Free)
      continue; // N stays taken; the next candidate gets a suffix
    for (const char *X : BatchSuffixes)
      Scope.reserve(N + X);
    return N;
  }
}

bool ilk::hasBatchEntry(const SolverPlan &S) { return !S.F->Outputs.empty(); }

bool ilk::balancedBatch(const SolverPlan &S) { return S.HasIKPos; }

unsigned ilk::batchElements(const Type &T) {
  return T.isPose() ? 12 : T.rows() * T.cols();
}

bool ilk::canWriteBatchKernel(const BodyPlan &B) {
  if (B.ReadsConstants || B.LivePosIK || B.LiveVelIK ||
      B.Trig == TrigStrategy::Given)
    return false;
  // A kernel is one loop around the whole body, compiled for three
  // instruction sets: beyond this size its build time outgrows its gain.
  if (bodyElements(B) > MaxKernelElements)
    return false;
  for (const auto &O : B.S.F->Body) {
    if (!B.Live.count(O.get()))
      continue;
    OpKind K = O->Kind;
    bool BatchedTrig =
        (K == OpKind::Sin || K == OpKind::Cos) && B.TrigSlot.count(O.get());
    // The runtime's arctangents (when sines are the polynomial's too), and
    // sqrt and floor, which vectorize once errno is off (ILK_BATCH_OPTIMIZE).
    bool Lane = B.Trig != TrigStrategy::Libm &&
                (K == OpKind::Atan2 || K == OpKind::Acos || K == OpKind::Sqrt ||
                 K == OpKind::Floor);
    // Moves only rearrange elements; Arith ops vectorize.
    if (K != OpKind::Const && K != OpKind::Return && !hasProp(K, Move) &&
        !hasProp(K, Arith) && !BatchedTrig && !Lane)
      return false;
  }
  return true;
}

namespace {
class KernelWriter {
public:
  KernelWriter(const BodyPlan &B, const BatchSyntax &Syn, std::ostream &OS)
      : B(B), F(*B.S.F), Syn(Syn), OS(OS) {}
  void run(const std::string &Name);

private:
  using Elems = std::vector<std::string>;
  /// The elements of \p V in batch layout.
  const Elems &elems(const Value *V) { return Vals[V]; }
  /// A fresh local holding \p Expr.
  std::string local(const std::string &Expr) {
    std::string N = "x" + std::to_string(NextLocal++);
    OS << "    const double " << N << " = " << Expr << ";\n";
    return N;
  }
  void op(const Op &O);
  /// The names of the sine and cosine of the batch's slot \p Slot,
  /// computed at the first request.
  const std::string &trig(unsigned Slot, bool Sine);

  const BodyPlan &B;
  const Function &F;
  const BatchSyntax &Syn;
  std::ostream &OS;
  PtrMap<Value, Elems> Vals;
  std::vector<std::string> SlotSin, SlotCos;
  unsigned NextLocal = 0;
};
} // namespace

const std::string &KernelWriter::trig(unsigned Slot, bool Sine) {
  if (SlotSin[Slot].empty()) {
    std::string I = std::to_string(Slot);
    SlotSin[Slot] = "s" + I;
    SlotCos[Slot] = "c" + I;
    OS << "    double s" << I << ", c" << I << ";\n    big |= "
       << (Slot < B.TrigSmall ? Syn.SinCosSmallLane : Syn.SinCosLane) << "("
       << elems(B.TrigArgs[Slot])[0] << ", &s" << I << ", &c" << I << ");\n";
  }
  return Sine ? SlotSin[Slot] : SlotCos[Slot];
}

void KernelWriter::op(const Op &O) {
  auto A = [&](unsigned I) -> const std::string & {
    return elems(O.Operands[I])[0];
  };
  auto Set = [&](const std::string &Expr) { Vals[&O.Result] = {local(Expr)}; };
  Elems Moved;
  if (structuralElements<std::string>(
          O, [&](const Value *V) { return elems(V); }, Moved)) {
    Vals[&O.Result] = Moved;
    return;
  }
  switch (O.Kind) {
  case OpKind::Const: {
    Elems E;
    for (double V : O.Nums)
      E.push_back(std::signbit(V) ? "(" + cppDouble(V) + ")" : cppDouble(V));
    Vals[&O.Result] = E;
    return;
  }
  case OpKind::Add:
    return Set(A(0) + " + " + A(1));
  case OpKind::Sub:
    return Set(A(0) + " - " + A(1));
  case OpKind::Mul:
    return Set(A(0) + " * " + A(1));
  case OpKind::Div:
    return Set(A(0) + " / " + A(1));
  case OpKind::Neg:
    return Set("-" + A(0));
  case OpKind::Lt:
    return Set("((" + A(0) + " < " + A(1) + ") ? 1.0 : 0.0)");
  case OpKind::Select:
    return Set("((" + A(0) + " != 0.0) ? " + A(1) + " : " + A(2) + ")");
  case OpKind::Sin:
  case OpKind::Cos: // a slot of the batch (canWriteBatchKernel)
    Vals[&O.Result] = {trig(*B.TrigSlot.lookup(&O), O.Kind == OpKind::Sin)};
    return;
  case OpKind::Return:
    for (size_t K = 0; K < O.Operands.size(); ++K) {
      const Elems &E = elems(O.Operands[K]);
      for (size_t I = 0; I < E.size(); ++I)
        OS << "    out" << K << "[" << I << " * s + k] = " << E[I] << ";\n";
    }
    return;
  ILK_MOVE_OP_CASES:
    ilk_unreachable("a make or get op structuralElements did not take");
  case OpKind::Sqrt:
    return Set("sqrt(" + A(0) + ")");
  case OpKind::Floor:
    return Set("floor(" + A(0) + ")");
  case OpKind::Atan2:
    return Set("ilk_atan2_lane(" + A(0) + ", " + A(1) + ")");
  case OpKind::Acos:
    return Set("ilk_acos_lane(" + A(0) + ")");
  ILK_GEOMETRIC_OP_CASES:
  ILK_IK_OP_CASES:
    ilk_unreachable("an op canWriteBatchKernel refuses");
  }
}

void KernelWriter::run(const std::string &Name) {
  SlotSin.assign(B.TrigArgs.size(), "");
  SlotCos.assign(B.TrigArgs.size(), "");
  OS << "ILK_BATCH_KERNEL static int " << Name << "(size_t n, size_t s";
  for (size_t I = 0; I < F.Args.size(); ++I)
    OS << ", const double *ILK_RESTRICT in" << I;
  for (size_t K = 0; K < F.Outputs.size(); ++K)
    OS << ", double *ILK_RESTRICT out" << K;
  OS << ") {\n  int big = 0;\n  size_t k;\n";
  // Arguments the body does not read are still parameters (one signature
  // per solver); they cost nothing.
  for (size_t I = 0; I < F.Args.size(); ++I)
    if (!B.usesArg(I))
      OS << "  (void)in" << I << ";\n";
  OS << "  ILK_BATCH_LOOP\n  for (k = 0; k < n; ++k) {\n";
  for (size_t I = 0; I < F.Args.size(); ++I) {
    const Value *A = F.Args[I].get();
    Elems E;
    if (B.usesArg(I))
      for (unsigned El = 0; El < batchElements(A->Ty); ++El)
        E.push_back("in" + std::to_string(I) + "[" + std::to_string(El) +
                    " * s + k]");
    Vals[A] = E;
  }
  // As the single call: the ops the angles need (the plan's statements
  // before its TrigBatch), every sine and cosine, then the rest. The lanes
  // are independent of each other and of the body; interleaved with it, at
  // first use, they held its registers (UR5 pose batch 6.9 -> 6.1 ns per
  // configuration with them first).
  PtrSet<Op> Early;
  if (!B.TrigArgs.empty()) {
    for (const Statement &St : B.Statements) {
      if (St.K == Statement::TrigBatch)
        break;
      ILK_ASSERT(St.K == Statement::Compute, "the batch's arguments first");
      Early.insert(St.O);
      op(*St.O);
    }
    for (unsigned Slot = 0; Slot < B.TrigArgs.size(); ++Slot)
      trig(Slot, /*Sine=*/true);
  }
  for (const auto &O : F.Body)
    if (B.Live.count(O.get()) && !Early.count(O.get()))
      op(*O);
  OS << "  }\n  return big;\n}\n";
}

void ilk::writeBatchKernel(const BodyPlan &B, const std::string &Name,
                           const BatchSyntax &Syn, std::ostream &OS) {
  KernelWriter(B, Syn, OS).run(Name);
}

const char *const ilk::BatchKernelMacros =
    R"ILK(/* The batch kernels' portability (docs/CodeGen.md, "Batches"). On x86-64
 * with glibc every kernel is compiled for AVX-512, AVX2 and the baseline,
 * and the best the CPU has is chosen once, at load time (GCC and Clang
 * target_clones; define ILK_BATCH_NO_DISPATCH for the build's flags only).
 * Contraction into FMA is off so that every lane computes what the single
 * call does (GCC: here; Clang: in the lane function and the package's
 * -ffp-contract=off), unless the package was generated with
 * --fp-contract=fast (ILK_FP_CONTRACT_FAST); GCC's dynamic cost model
 * vectorizes at -O2 too. */
#if defined(__GNUC__) && !defined(__clang__) && defined(ILK_FP_CONTRACT_FAST)
#define ILK_BATCH_OPTIMIZE \
  optimize("fp-contract=fast", "vect-cost-model=dynamic")
#elif defined(__GNUC__) && !defined(__clang__)
#define ILK_BATCH_OPTIMIZE \
  optimize("fp-contract=off", "vect-cost-model=dynamic")
#else
#define ILK_BATCH_OPTIMIZE
#endif
/* With contraction (ilkc --fp-contract=fast) the AVX2 clone is x86-64-v3,
 * which has FMA. */
#if defined(ILK_FP_CONTRACT_FAST)
#define ILK_BATCH_AVX2 "arch=x86-64-v3"
#else
#define ILK_BATCH_AVX2 "avx2"
#endif
#if defined(__GNUC__) && defined(__x86_64__) && defined(__GLIBC__) && \
    !defined(ILK_BATCH_NO_DISPATCH)
#define ILK_BATCH_KERNEL                                               \
  __attribute__((target_clones("avx512f", ILK_BATCH_AVX2, "default"), \
                 ILK_BATCH_OPTIMIZE))
/* Without AVX2 (x86-64 before 2013) the kernels' 2-lane SSE2 code is
 * slower than the single solver per configuration, which is taken there. */
#define ILK_BATCH_WIDE() \
  (__builtin_cpu_supports("avx2") || __builtin_cpu_supports("avx512f"))
#elif defined(__GNUC__) && !defined(__clang__)
#define ILK_BATCH_KERNEL __attribute__((ILK_BATCH_OPTIMIZE))
#define ILK_BATCH_WIDE() 1
#else
#define ILK_BATCH_KERNEL
#define ILK_BATCH_WIDE() 1
#endif
/* The loop over the configurations is vectorized: omp simd where the
 * compiler takes it (-fopenmp-simd or -fopenmp), else its own pragma. */
#if defined(ILK_OPENMP_SIMD) || defined(_OPENMP)
#define ILK_BATCH_LOOP _Pragma("omp simd reduction(|:big)")
#elif defined(__clang__)
#define ILK_BATCH_LOOP _Pragma("clang loop vectorize(assume_safety)")
/* A kernel calling sqrt vectorizes with -fno-math-errno only (the package's
 * build files pass it); without, Clang runs it a lane at a time rather
 * than failing the build. */
#pragma clang diagnostic ignored "-Wpass-failed"
#elif defined(__GNUC__)
#define ILK_BATCH_LOOP _Pragma("GCC ivdep")
#else
#define ILK_BATCH_LOOP
#endif
#if defined(__GNUC__) || defined(__clang__)
#define ILK_RESTRICT __restrict__
#else
#define ILK_RESTRICT
#endif
/* Configurations per chunk (the unit of threads) and per stack tile of
 * the array-of-structures layout. */
#define ILK_BATCH_CHUNK 256U
#define ILK_BATCH_TILE 8U
)ILK";

std::string ilk::batchArrayParams(const BatchRange &R) {
  std::string Out;
  for (size_t I = 0; I < R.Ins.size(); ++I)
    Out += (Out.empty() ? "" : ", ") + std::string("const double *in") +
           std::to_string(I);
  for (size_t K = 0; K < R.Outs.size(); ++K)
    Out += (Out.empty() ? "" : ", ") + std::string("double *out") +
           std::to_string(K);
  return Out;
}

std::string ilk::batchArrayArgs(const BatchRange &R,
                                const std::string &Offset) {
  std::string Out;
  for (size_t I = 0; I < R.Ins.size(); ++I)
    Out += (Out.empty() ? "in" : ", in") + std::to_string(I) + Offset;
  for (size_t K = 0; K < R.Outs.size(); ++K)
    Out += (Out.empty() ? "out" : ", out") + std::to_string(K) + Offset;
  return Out;
}

/// Doubles of stack the tiles of a kernel's array-of-structures path may
/// take (32 KiB); larger solvers take one call per configuration.
static constexpr unsigned MaxTileDoubles = 4096;
static constexpr unsigned TileConfigs = 8; // ILK_BATCH_TILE

void ilk::writeBatchRange(const BatchRange &R, std::ostream &OS) {
  unsigned TileDoubles = 0;
  for (unsigned E : R.Ins)
    TileDoubles += E * TileConfigs;
  for (unsigned E : R.Outs)
    TileDoubles += E * TileConfigs;
  bool Tiles = !R.Kernel.empty() && TileDoubles <= MaxTileDoubles;
  for (unsigned E : R.Ins)
    Tiles &= E > 0; // no zero-length arrays
  for (unsigned E : R.Outs)
    Tiles &= E > 0;
  OS << "static void " << R.Name
     << "(size_t begin, size_t end, size_t s, int aos, " << R.CtxParams
     << batchArrayParams(R) << ") {\n  size_t c;\n  size_t k;\n";
  ILK_ASSERT(!R.Outs.empty(), "hasBatchEntry: solvers with outputs only");
  if (R.Kernel.empty())
    OS << "  (void)c;\n  for (k = begin; k < end; k++) {\n    " << R.One
       << "(k, s, aos, " << R.CtxArgs << batchArrayArgs(R, "")
       << ");\n  }\n}\n";
  if (R.Kernel.empty())
    return;
  OS << "  if (!ILK_BATCH_WIDE()) {\n    for (k = begin; k < end; k++) {\n     "
        " "
     << R.One << "(k, s, aos, " << R.CtxArgs << batchArrayArgs(R, "")
     << ");\n    }\n    return;\n  }\n"
     << "  for (c = begin; c < end; c += ILK_BATCH_CHUNK) {\n"
     << "    const size_t n = ((end - c) < ILK_BATCH_CHUNK) ? (end - c) : "
        "ILK_BATCH_CHUNK;\n"
     << "    if (aos == 0) {\n      if (" << R.Kernel << "(n, s, "
     << batchArrayArgs(R, " + c") << ") == 0) {\n        continue;\n      }\n"
     << "    }";
  if (Tiles) {
    OS << " else {\n      int big = 0;\n      size_t t;\n"
       << "      for (t = 0U; t < n; t += ILK_BATCH_TILE) {\n"
       << "        const size_t m = ((n - t) < ILK_BATCH_TILE) ? (n - t) : "
          "ILK_BATCH_TILE;\n";
    for (size_t I = 0; I < R.Ins.size(); ++I)
      OS << "        double ti" << I << "[" << R.Ins[I]
         << "U * ILK_BATCH_TILE];\n";
    for (size_t K = 0; K < R.Outs.size(); ++K)
      OS << "        double to" << K << "[" << R.Outs[K]
         << "U * ILK_BATCH_TILE];\n";
    OS << "        size_t i;\n        size_t e;\n"
       << "        for (i = 0U; i < m; i++) {\n";
    for (size_t I = 0; I < R.Ins.size(); ++I)
      OS << "          for (e = 0U; e < " << R.Ins[I] << "U; e++) {\n"
         << "            ti" << I << "[(e * ILK_BATCH_TILE) + i] = in" << I
         << "[((c + t + i) * " << R.Ins[I] << "U) + e];\n          }\n";
    OS << "        }\n        big |= " << R.Kernel << "(m, ILK_BATCH_TILE";
    for (size_t I = 0; I < R.Ins.size(); ++I)
      OS << ", ti" << I;
    for (size_t K = 0; K < R.Outs.size(); ++K)
      OS << ", to" << K;
    OS << ");\n        for (i = 0U; i < m; i++) {\n";
    for (size_t K = 0; K < R.Outs.size(); ++K)
      OS << "          for (e = 0U; e < " << R.Outs[K] << "U; e++) {\n"
         << "            out" << K << "[((c + t + i) * " << R.Outs[K]
         << "U) + e] = to" << K << "[(e * ILK_BATCH_TILE) + i];\n"
         << "          }\n";
    OS << "        }\n      }\n      if (big == 0) {\n        continue;\n"
       << "      }\n    }\n";
  } else {
    OS << "\n";
  }
  OS << "    for (k = c; k < (c + n); k++) {\n      " << R.One << "(k, s, aos, "
     << R.CtxArgs << batchArrayArgs(R, "") << ");\n    }\n  }\n}\n";
}

void ilk::writeBatchSolver(
    const SolverPlan &S, const std::string &Name, CodeGenOptions::Trig Mode,
    BatchRange R, const BatchSyntax &Syn,
    const std::function<void(const BatchRange &)> &WriteOne,
    const std::function<void(const BatchRange &)> &WriteEntry,
    std::ostream &OS) {
  BodyPlan B(S, Mode == CodeGenOptions::Trig::Batch ? TrigStrategy::Batch
                                                    : TrigStrategy::Libm);
  const bool Kernel = canWriteBatchKernel(B);
  R.Name = Name + "_batch_range";
  R.Kernel = Kernel ? Name + "_batch_kernel" : "";
  R.One = Name + "_batch_one";
  for (const auto &A : S.F->Args)
    R.Ins.push_back(batchElements(A->Ty));
  for (const FuncOutput &O : S.F->Outputs)
    R.Outs.push_back(batchElements(O.Ty));
  OS << "\n";
  WriteOne(R);
  if (Kernel) {
    OS << "\n";
    writeBatchKernel(B, R.Kernel, Syn, OS);
  }
  OS << "\n";
  writeBatchRange(R, OS);
  OS << "\n";
  WriteEntry(R);
}

std::string ilk::batchEntryArrays(const std::vector<std::string> &Args,
                                  const std::vector<std::string> &Outs) {
  std::string Out;
  for (const std::string &N : Args)
    Out += ", const double *" + N;
  for (const std::string &N : Outs)
    Out += ", double *" + N;
  return Out;
}

void ilk::writeBatchForward(const std::string &Signature,
                            const std::string &Entry, const BatchRange &R,
                            const std::vector<std::string> &Args,
                            const std::vector<std::string> &Outs,
                            std::ostream &OS) {
  OS << Signature << " {\n  return " << Entry << "(count, opts, " << R.CtxArgs;
  std::string Sep;
  for (const std::string &N : Args)
    OS << Sep << N, Sep = ", ";
  for (const std::string &N : Outs)
    OS << Sep << N, Sep = ", ";
  OS << ");\n}\n";
}
