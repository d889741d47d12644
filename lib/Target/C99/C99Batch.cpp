//===- C99Batch.cpp - The C99 back end's batch entry points ---------------===//
//
// <robot>_batch.c: per solver `int <solver>_batch(count, arrays..., opts)`
// over the shared kernels and chunk loop (BatchKernel.h), with the
// per-configuration fallback through the single-configuration solver and
// OpenMP threads when the package is compiled with OpenMP. It is the one
// file of a C99 package outside MISRA C:2012 (docs/C99.md, "Batches"): its
// dispatch and vectorization are compiler extensions.
//
//===----------------------------------------------------------------------===//
#include "C99EmitterImpl.h"
#include "ilk/CodeGen/BatchKernel.h"

#include <sstream>

using namespace ilk;

std::string C99Model::batchSignature(const Solver &S) const {
  std::string Out = "int " + S.Name + "_batch(";
  if (S.HasIKPos)
    Out += "const ilk_ik_pos_cfg *cfg, ";
  Out += "size_t count";
  Out += batchEntryArrays(S.ArgNames, S.OutNames);
  if (S.HasIKPos)
    Out += ", ilk_ik_status *status";
  return Out + ", const ilk_batch_options *opts)";
}

/// The index of element e of configuration k in an array of \p E elements.
static std::string at(unsigned E) {
  std::string N = std::to_string(E) + "U";
  return "(aos != 0) ? ((k * " + N + ") + e) : ((e * s) + k)";
}

/// Writes the per-configuration fallback of \p S.
static void writeOne(const C99Model &E, const C99Model::Solver &S,
                     const BatchRange &R, std::ostream &OS) {
  const Function &F = *S.F;
  OS << "static void " << R.One << "(size_t k, size_t s, int aos, "
     << R.CtxParams << batchArrayParams(R) << ") {\n";
  for (size_t I = 0; I < F.Args.size(); ++I)
    OS << "  " << E.cType(F.Args[I]->Ty) << " a" << I << ";\n";
  for (size_t K = 0; K < F.Outputs.size(); ++K)
    OS << "  " << E.cType(F.Outputs[K].Ty) << " r" << K << ";\n";
  if (S.HasIKPos)
    OS << "  ilk_ik_pos_dbg dbg;\n";
  OS << "  size_t e;\n";
  auto Elem = [](const Type &T, const std::string &X) {
    return T.isF64() ? X : X + ".data[e]";
  };
  for (size_t I = 0; I < F.Args.size(); ++I) {
    const Type &T = F.Args[I]->Ty;
    OS << "  for (e = 0U; e < " << R.Ins[I] << "U; e++) {\n    "
       << Elem(T, "a" + std::to_string(I)) << " = in" << I << "["
       << at(R.Ins[I]) << "];\n  }\n";
    if (T.isPose())
      OS << "  a" << I << ".data[12] = 0.0;\n  a" << I
         << ".data[13] = 0.0;\n  a" << I << ".data[14] = 0.0;\n  a" << I
         << ".data[15] = 1.0;\n";
  }
  OS << "  " << (S.HasIKPos ? "(void)" : "") << S.Name << "(";
  std::string Args = S.HasIKPos ? "cfg" : "";
  for (size_t I = 0; I < F.Args.size(); ++I)
    Args += (Args.empty() ? "" : ", ") +
            std::string(F.Args[I]->Ty.isF64() ? "a" : "&a") + std::to_string(I);
  for (size_t K = 0; K < F.Outputs.size(); ++K)
    Args += (Args.empty() ? "&r" : ", &r") + std::to_string(K);
  if (S.HasIKPos)
    Args += ", &dbg";
  if (S.HasIKVel)
    Args += ", NULL";
  OS << Args << ");\n";
  for (size_t K = 0; K < F.Outputs.size(); ++K)
    OS << "  for (e = 0U; e < " << R.Outs[K] << "U; e++) {\n    out" << K << "["
       << at(R.Outs[K])
       << "] = " << Elem(F.Outputs[K].Ty, "r" + std::to_string(K))
       << ";\n  }\n";
  if (S.HasIKPos)
    OS << "  if (status != NULL) {\n    status[k] = dbg.status;\n  }\n";
  OS << "}\n";
}

/// Writes the entry point of \p S: the work in <solver>_batch_entry, whose
/// names are all fixed ones, and the public function passing its arguments
/// on (where only the user's names and the reserved ones are in scope).
static void writeEntry(const C99Model &E, const C99Model::Solver &S,
                       const BatchRange &R, std::ostream &OS) {
  const std::string Arrays = batchArrayArgs(R, ""),
                    Entry = S.Name + "_batch_entry";
  OS << "static int " << Entry
     << "(size_t count, const ilk_batch_options *opts, " << R.CtxParams
     << batchArrayParams(R) << ") {\n"
     << "  const size_t s = ((opts == NULL) || (opts->stride == 0U)) ? count "
        ": opts->stride;\n"
     << "  const int aos = ((opts != NULL) && (opts->layout == "
        "ILK_BATCH_AOS)) ? 1 : 0;\n"
     << "  if ((aos == 0) && (s < count)) {\n    return -1;\n  }\n"
     << "#if defined(_OPENMP)\n"
     << "  if ((opts != NULL) && (opts->threads > 1U) && (count > "
        "ILK_BATCH_CHUNK)) {\n"
     << "    const size_t nc = (count + (ILK_BATCH_CHUNK - 1U)) / "
        "ILK_BATCH_CHUNK;\n"
     // No more threads than chunks, and a thread count an int holds: a
     // negative one makes libgomp end the process.
     << "    const size_t want = ((size_t)opts->threads < nc) ? "
        "(size_t)opts->threads : nc;\n"
     << "    const int nt = (want < (size_t)INT_MAX) ? (int)want : INT_MAX;\n"
     << "    const long chunks = (long)nc;\n    long i;\n"
     // balancedBatch: position IK's chunks to whoever is free, forward
     // solvers one contiguous range per thread.
     << "#pragma omp parallel for num_threads(nt) schedule("
     << (balancedBatch(S) ? "dynamic" : "static") << ")\n"
     << "    for (i = 0; i < chunks; i++) {\n"
     << "      const size_t b = (size_t)i * ILK_BATCH_CHUNK;\n"
     << "      const size_t e = ((count - b) < ILK_BATCH_CHUNK) ? count : (b "
        "+ ILK_BATCH_CHUNK);\n"
     << "      " << R.Name << "(b, e, s, aos, " << R.CtxArgs << Arrays
     << ");\n    }\n"
     << "    return 0;\n  }\n#endif\n"
     << "  " << R.Name << "(0U, count, s, aos, " << R.CtxArgs << Arrays
     << ");\n  return 0;\n}\n\n";
  writeBatchForward(E.batchSignature(S), Entry, R, S.ArgNames, S.OutNames, OS);
}

std::string C99Model::batchSource(const std::string &Banner) const {
  std::ostringstream OS;
  OS << Banner << "#include \"" << Robot << ".h\"\n\n"
     << "#include \"ilk/ilk_sincos.h\"\n\n#include <limits.h>\n#include "
        "<math.h>\n\n"
     << BatchKernelMacros;
  static const BatchSyntax Syn = {"ilk_sincos_lane", "ilk_sincos_small_lane"};
  for (const Solver &S : Solvers) {
    if (!hasBatchEntry(S))
      continue;
    BatchRange Ctx;
    if (S.HasIKPos) {
      Ctx.CtxParams = "const ilk_ik_pos_cfg *cfg, ilk_ik_status *status, ";
      Ctx.CtxArgs = "cfg, status, ";
    }
    writeBatchSolver(
        S, S.Name, Opts.TrigMode, Ctx, Syn,
        [&](const BatchRange &R) { writeOne(*this, S, R, OS); },
        [&](const BatchRange &R) { writeEntry(*this, S, R, OS); }, OS);
  }
  return OS.str();
}
