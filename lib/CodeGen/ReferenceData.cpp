//===- ReferenceData.cpp - Reference poses for generated tests ------------===//
#include "ilk/CodeGen/ReferenceData.h"
#include "ilk/Interp/Evaluator.h"
#include "ilk/Support/Format.h"

#include <random>
#include <sstream>

using namespace ilk;

std::string ilk::writeReferencePoses(const Module &M, const Function &F,
                                     const std::string &Solver) {
  const unsigned Dofs = M.getNumDofs();
  Evaluator Ev(M);
  FunctionEvaluator FE(Ev, F);
  std::mt19937_64 G(20260101);
  std::ostringstream OS;
  OS << "# Reference poses of " << Solver
     << " computed by ILK's evaluator: per line the joint positions, then\n"
     << "# per pose output its position and row-major rotation.\n";
  for (int R = 0; R < 20; ++R) {
    std::vector<RtValue> In;
    RtValue Q(Dofs, 1);
    for (unsigned I = 0; I < Dofs; ++I)
      Q(I) = double(int64_t(G() % 2000001) - 1000000) * 3e-6;
    In.push_back(Q);
    for (size_t I = 1; I < F.Args.size(); ++I)
      In.push_back(RtValue::Zero(Dofs, 1));
    std::vector<RtValue> Out;
    FE.run(In, Out);
    std::string Line;
    for (unsigned I = 0; I < Dofs; ++I)
      Line += formatNumber(Q(I)) + " ";
    for (size_t K = 0; K < Out.size(); ++K) {
      if (!F.Outputs[K].Ty.isPose())
        continue;
      for (int I = 0; I < 3; ++I)
        Line += formatNumber(Out[K](I, 3)) + " ";
      for (int I = 0; I < 9; ++I)
        Line += formatNumber(Out[K](I / 3, I % 3)) + " ";
    }
    Line.pop_back();
    OS << Line << "\n";
  }
  return OS.str();
}
