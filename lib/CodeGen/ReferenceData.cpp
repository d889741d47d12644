//===- ReferenceData.cpp - Reference poses for generated tests ------------===//
#include "ilk/CodeGen/ReferenceData.h"
#include "ilk/Interp/Evaluator.h"
#include "ilk/Support/Format.h"

#include <Eigen/Geometry>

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

std::vector<ReferenceCase> ilk::referenceCases(const Module &M,
                                               const Function &F, unsigned N) {
  Evaluator Ev(M);
  FunctionEvaluator FE(Ev, F);
  std::mt19937_64 G(20261224);
  auto Uni = [&](double Lo, double Hi) {
    return Lo + (Hi - Lo) * double(G() >> 11) * 0x1.0p-53;
  };
  auto Rotation = [&] {
    Eigen::Vector3d W(Uni(-1, 1), Uni(-1, 1), Uni(-1, 1));
    const double A = Uni(-3, 3);
    return Eigen::Matrix3d(Eigen::AngleAxisd(
        A, W.norm() > 1e-9 ? W.normalized() : Eigen::Vector3d::UnitZ()));
  };
  std::vector<ReferenceCase> Cases;
  for (unsigned C = 0; C < N; ++C) {
    std::vector<RtValue> In;
    for (const auto &A : F.Args) {
      const Type &T = A->Ty;
      RtValue V(T.rows(), T.cols());
      if (T.isPose()) {
        V.setIdentity();
        V.topLeftCorner<3, 3>() = Rotation();
        for (int I = 0; I < 3; ++I)
          V(I, 3) = Uni(-1, 1);
      } else if (T.Kind == TypeKind::Rot3) {
        V = Rotation();
      } else {
        const double R = T.isJState() ? 3 : 1;
        for (Eigen::Index I = 0; I < V.size(); ++I)
          V(I / V.cols(), I % V.cols()) = Uni(-R, R);
      }
      In.push_back(V);
    }
    std::vector<RtValue> Out;
    FE.run(In, Out);
    auto Flat = [](const RtValue &V) {
      std::vector<double> X;
      for (Eigen::Index R = 0; R < V.rows(); ++R)
        for (Eigen::Index K = 0; K < V.cols(); ++K)
          X.push_back(V(R, K));
      return X;
    };
    ReferenceCase RC;
    for (const RtValue &V : In)
      RC.In.push_back(Flat(V));
    for (const RtValue &V : Out)
      RC.Out.push_back(Flat(V));
    Cases.push_back(std::move(RC));
  }
  return Cases;
}
