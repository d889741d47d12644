//===- BatchKernel.h - SIMD kernels over many configurations ----*- C++ -*-===//
//
// The batch entry points of both back ends (docs/CodeGen.md, "Batches"):
// the layout of a value over a batch, and the SIMD kernel of a forward
// solver, the single-configuration program with every scalar a lane of a
// loop over configurations. The kernel is the same C text for both back
// ends (it is valid C99 and C++); the back ends write the entry points
// around it in their own types.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_LIB_CODEGEN_BATCHKERNEL_H
#define ILK_LIB_CODEGEN_BATCHKERNEL_H

#include "ilk/CodeGen/EmissionPlan.h"

#include <functional>
#include <iosfwd>
#include <string>

namespace ilk {

class NameScope;
/// A solver name from \p Scope for \p Base whose batch functions' names
/// (<name>_batch, _batch_one, ...) are free too, and reserved with it: a
/// solver `fk_batch` next to `fk` gets another name.
std::string uniqueSolverName(NameScope &Scope, const std::string &Base);

/// Whether solver \p S has a batch entry point (it has outputs).
bool hasBatchEntry(const SolverPlan &S);

/// Whether threads share \p S's batch chunk by chunk, to whoever is free
/// (position IK, whose solves differ in length), rather than one contiguous
/// range each (forward solvers: threads never write next to each other).
bool balancedBatch(const SolverPlan &S);

/// The number of doubles a value of type \p T has in a batch: the values
/// an ILK literal of the type lists, in that order (row-major; a pose its
/// top three rows, 12).
unsigned batchElements(const Type &T);

/// How the kernel spells what differs between C99 and C++.
struct BatchSyntax {
  /// The runtime's one-lane sine and cosine: int f(double x, double *s,
  /// double *c), nonzero when x is outside the polynomial's range.
  const char *SinCosLane;
  /// Its form for angles the joint limits bound (BodyPlan::TrigSmall),
  /// nonzero beyond SmallTrigBound.
  const char *SinCosSmallLane;
};

/// Whether the live body of \p B is arithmetic on the elements of the
/// arguments that vectorizes (what lower-to-scalar leaves: + - * / and the
/// batch's sines and cosines): the kernel can be written. Bodies with
/// geometric ops, IK, constant poses or libm calls (sqrt, atan2, sines of
/// --trig libm) cannot, and bodies of more than MaxKernelElements elements
/// (bodyElements) are not written: a 25-joint chain's pose, Jacobian, twist
/// and acceleration (2,300 elements) compiles in 6.5 s for the three
/// instruction sets, 4,800 elements in 20 s; their batches take the single
/// solver per configuration (docs/CodeGen.md, "Large bodies").
constexpr size_t MaxKernelElements = 2500;
bool canWriteBatchKernel(const BodyPlan &B);

/// Writes `static int <Name>(size_t n, size_t s, const double *in0, ...,
/// double *out0, ...)`: configurations k < n of the arguments in batch
/// layout with element stride s (element e of configuration k at
/// [e * s + k]) in, the outputs in the same layout out. It returns nonzero
/// when some configuration had a sine or cosine argument outside the
/// polynomial's range; the caller computes those configurations again with
/// the single-configuration solver, which falls back to libm for them.
/// \p B must satisfy canWriteBatchKernel.
void writeBatchKernel(const BodyPlan &B, const std::string &Name,
                      const BatchSyntax &Syn, std::ostream &OS);

/// The C text of the macros kernels use (ILK_BATCH_KERNEL, ILK_BATCH_LOOP,
/// ILK_RESTRICT, ILK_BATCH_CHUNK, ILK_BATCH_TILE), written once into every
/// source file holding kernels.
extern const char *const BatchKernelMacros;

/// An array parameter of the batch functions: its element count.
using BatchArrays = std::vector<unsigned>;

/// The internal functions of one solver's batch entry point.
struct BatchRange {
  std::string Name;   ///< of the range function written
  std::string Kernel; ///< of its kernel; empty: none (one call per config)
  /// Of the back end's function computing configuration k of the batch
  /// with the single-configuration solver: One(k, s, aos, <Ctx>, arrays).
  std::string One;
  /// Leading parameters (and the arguments passing them on) the back end's
  /// functions take before the arrays, each followed by ", " (the Eigen
  /// back end's mc_config, the IK settings and statuses).
  std::string CtxParams, CtxArgs;
  BatchArrays Ins, Outs;
};

/// "const double *in0, ..., double *out0, ..." of \p R's arrays.
std::string batchArrayParams(const BatchRange &R);
/// "in0, ..., out0, ..." with each array offset by \p Offset (or not).
std::string batchArrayArgs(const BatchRange &R, const std::string &Offset);

/// Writes `static void <R.Name>(size_t begin, size_t end, size_t s, int aos,
/// <Ctx>, arrays)`: configurations [begin, end) in chunks of
/// ILK_BATCH_CHUNK through the kernel (array-of-structures layouts through
/// stack tiles of ILK_BATCH_TILE configurations, when those are small),
/// with chunks the kernel reports out of its range, or every
/// configuration when there is no kernel, through R.One.
void writeBatchRange(const BatchRange &R, std::ostream &OS);

/// Writes the batch functions of solver \p S, named after \p Name: the
/// back end's per-configuration fallback (\p WriteOne), the kernel when the
/// body allows one, the chunk loop and the back end's entry point
/// (\p WriteEntry). \p Ctx holds the back end's CtxParams and CtxArgs; the
/// names and arrays of the BatchRange passed on are filled in here.
void writeBatchSolver(const SolverPlan &S, const std::string &Name,
                      CodeGenOptions::Trig Mode, BatchRange Ctx,
                      const BatchSyntax &Syn,
                      const std::function<void(const BatchRange &)> &WriteOne,
                      const std::function<void(const BatchRange &)> &WriteEntry,
                      std::ostream &OS);

/// ", const double *<arg>, ..., double *<out>, ...": the arrays of the
/// public batch entry point of a solver with names \p Args and \p Outs.
std::string batchEntryArrays(const std::vector<std::string> &Args,
                             const std::vector<std::string> &Outs);

/// Writes the public batch entry point \p Signature, passing its arguments
/// on to \p Entry(count, opts, <R.CtxArgs>, <Args>, <Outs>), where only the
/// user's names and the reserved ones are in scope.
void writeBatchForward(const std::string &Signature, const std::string &Entry,
                       const BatchRange &R,
                       const std::vector<std::string> &Args,
                       const std::vector<std::string> &Outs, std::ostream &OS);

} // namespace ilk

#endif // ILK_LIB_CODEGEN_BATCHKERNEL_H
