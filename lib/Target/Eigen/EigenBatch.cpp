//===- EigenBatch.cpp - The Eigen back end's batch entry points -----------===//
//
// <robot>_batch.cpp: per solver `int <solver>_batch(mc, count, arrays...,
// opts)` over the shared kernels and chunk loop (BatchKernel.h), with the
// per-configuration fallback through the single-configuration solver, on
// the threads of ilk::batch_run (ilk/runtime/batch.h).
//
//===----------------------------------------------------------------------===//
#include "EigenEmitterImpl.h"
#include "ilk/CodeGen/BatchKernel.h"

#include <sstream>

using namespace ilk;

std::string EigenModel::batchSignature(const Solver &S, bool Definition) const {
  std::string Out = "int " + S.Name + "_batch(const mc_config &mc, ";
  if (S.HasIKPos)
    Out += "const ilk::ik_pos_cfg &cfg, ";
  Out += "std::size_t count";
  Out += batchEntryArrays(S.ArgNames, S.OutNames);
  if (S.HasIKPos)
    Out += ", ilk::ik_status *status";
  return Out + ", const ilk::batch_options &opts" +
         (Definition ? ")" : " = ilk::batch_options())");
}

/// Writes the per-configuration fallback of \p S.
static void writeOne(const EigenModel &E, const EigenModel::Solver &S,
                     const BatchRange &R, std::ostream &OS) {
  const Function &F = *S.F;
  OS << "static void " << R.One << "(size_t k, size_t s, int aos, "
     << R.CtxParams << batchArrayParams(R) << ") {\n";
  auto At = [](unsigned N) {
    return "[aos != 0 ? k * " + std::to_string(N) + " + e : e * s + k]";
  };
  // Element e of a value of type T: (e / cols, e % cols) of its matrix.
  auto Elem = [](const Type &T, const std::string &X) {
    if (T.isF64())
      return X;
    unsigned C = T.cols();
    return X + "(e / " + std::to_string(C) + ", e % " + std::to_string(C) + ")";
  };
  for (size_t I = 0; I < F.Args.size(); ++I) {
    const Type &T = F.Args[I]->Ty;
    std::string A = "a" + std::to_string(I);
    OS << "  " << E.cppType(T) << " " << A << ";\n  for (size_t e = 0; e < "
       << R.Ins[I] << "; ++e)\n    " << Elem(T, A) << " = in" << I
       << At(R.Ins[I]) << ";\n";
    if (T.isPose())
      OS << "  " << A << ".row(3) << 0.0, 0.0, 0.0, 1.0;\n";
  }
  for (size_t K = 0; K < F.Outputs.size(); ++K)
    OS << "  " << S.OutTypes[K] << " r" << K << ";\n";
  if (S.HasIKPos)
    OS << "  ilk::ik_pos_dbg dbg;\n";
  // Qualified: a solver may share its name with a local here.
  OS << "  ::" << E.Robot << "::" << S.Name << "(mc"
     << (S.HasIKPos ? ", cfg" : "");
  for (size_t I = 0; I < F.Args.size(); ++I)
    OS << ", a" << I;
  for (size_t K = 0; K < F.Outputs.size(); ++K)
    OS << ", r" << K;
  OS << (S.HasIKPos ? ", dbg" : "") << (S.HasIKVel ? ", nullptr" : "")
     << ");\n";
  for (size_t K = 0; K < F.Outputs.size(); ++K)
    OS << "  for (size_t e = 0; e < " << R.Outs[K] << "; ++e)\n    out" << K
       << At(R.Outs[K]) << " = "
       << Elem(F.Outputs[K].Ty, "r" + std::to_string(K)) << ";\n";
  if (S.HasIKPos)
    OS << "  if (status)\n    status[k] = dbg.status;\n";
  OS << "}\n";
}

/// Writes the entry point of \p S: the work in <solver>_batch_entry, whose
/// names are all fixed ones, and the public function passing its arguments
/// on (where only the user's names and the reserved ones are in scope).
static void writeEntry(const EigenModel &E, const EigenModel::Solver &S,
                       const BatchRange &R, std::ostream &OS) {
  const std::string Arrays = batchArrayArgs(R, ""),
                    Entry = S.Name + "_batch_entry";
  OS << "static int " << Entry
     << "(std::size_t count, const ilk::batch_options &opts, " << R.CtxParams
     << batchArrayParams(R) << ") {\n"
     << "  const bool aos = opts.layout == ilk::batch_layout::aos;\n"
     << "  const std::size_t s = ilk::batch_stride(count, opts);\n"
     << "  if (!aos && s == 0 && count > 0)\n    return -1;\n"
     << "  ilk::batch_run(count, opts, [&](std::size_t b, std::size_t e) {\n"
     << "    " << R.Name << "(b, e, s, aos ? 1 : 0, " << R.CtxArgs << Arrays
     << ");\n  }" << (balancedBatch(S) ? ", ilk::batch_schedule::balanced" : "")
     << ");\n  return 0;\n}\n\n";
  writeBatchForward(E.batchSignature(S, true), Entry, R, S.ArgNames, S.OutNames,
                    OS);
}

bool EigenModel::hasBatch() const {
  return Opts.Api != CodeGenOptions::API::KinGen;
}

std::string EigenModel::batchSource(const std::string &Banner) const {
  std::ostringstream OS;
  OS << Banner << "#include \"" << Robot << ".h\"\n\n"
     << "#include <ilk/runtime/sincos.h>\n\n#include <cmath>\n"
     << "#include <stddef.h>\n\n"
     << BatchKernelMacros << "\nnamespace " << Robot << " {\n";
  static const BatchSyntax Syn = {"ilk::sincos_lane", "ilk::sincos_small_lane"};
  for (const Solver &S : Solvers) {
    if (!hasBatchEntry(S))
      continue;
    BatchRange Ctx;
    Ctx.CtxParams = "const mc_config &mc, ";
    Ctx.CtxArgs = "mc, ";
    if (S.HasIKPos) {
      Ctx.CtxParams += "const ilk::ik_pos_cfg &cfg, ilk::ik_status *status, ";
      Ctx.CtxArgs += "cfg, status, ";
    }
    writeBatchSolver(
        S, S.Name, Opts.TrigMode, Ctx, Syn,
        [&](const BatchRange &R) { writeOne(*this, S, R, OS); },
        [&](const BatchRange &R) { writeEntry(*this, S, R, OS); }, OS);
  }
  OS << "\n} // namespace " << Robot << "\n";
  return OS.str();
}
