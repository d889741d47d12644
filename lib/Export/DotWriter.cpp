//===- DotWriter.cpp - Kinematic trees and dataflow as Graphviz DOT -------===//
//
// Render with `dot -Tsvg robot.dot -o robot.svg` (Debian package graphviz).
//
//===----------------------------------------------------------------------===//
#include "ilk/Export/ModelExport.h"
#include "ilk/IR/Printer.h"
#include "ilk/Support/Escape.h"
#include "ilk/Support/Format.h"

#include <sstream>
#include <unordered_map>

using namespace ilk;

static std::string vec(const Eigen::Vector3d &V) {
  auto N = [](double X) { return formatNumber(std::abs(X) < 1e-15 ? 0.0 : X); };
  return "(" + N(V(0)) + ", " + N(V(1)) + ", " + N(V(2)) + ")";
}

std::string ilk::writeModelDot(const RobotModel &M) {
  std::ostringstream OS;
  OS << "// The kinematic tree of robot '" << M.Name
     << "'. Render: dot -Tsvg file.dot -o file.svg\n"
     << "digraph " << dotString(M.Name) << " {\n"
     << "  rankdir=TB;\n  node [fontname=\"Helvetica\", fontsize=11];\n"
     << "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (size_t L = 0; L < M.Links.size(); ++L) {
    OS << "  L" << L << " [shape=box, style=" << (L == 0 ? "\"bold\"" : "solid")
       << ", label=" << dotString(M.Links[L].Name) << "];\n";
    for (size_t U = 0; U < M.Links[L].Frames.size(); ++U) {
      const UserFrame &F = M.Links[L].Frames[U];
      OS << "  F" << L << "_" << U
         << " [shape=ellipse, style=dashed, label=" << dotString(F.Name)
         << "];\n  L" << L << " -> F" << L << "_" << U
         << " [style=dashed, arrowhead=none];\n";
    }
  }
  for (const ModelJoint &J : M.Joints) {
    std::string Label = J.Name + "\n";
    switch (J.Kind) {
    case ModelJointKind::Revolute:
      Label += std::string(J.HasLimits ? "revolute" : "revolute (no limits)");
      break;
    case ModelJointKind::Prismatic:
      Label += "prismatic";
      break;
    case ModelJointKind::Fixed:
      Label += "fixed";
      break;
    }
    if (J.Kind != ModelJointKind::Fixed)
      Label += " axis " + vec(J.Axis);
    if (J.Coord >= 0)
      Label += "\nq[" + std::to_string(J.Coord) + "]";
    if (J.MimicOf >= 0)
      Label += "\n= " + formatNumber(J.MimicMultiplier) + " q[" +
               std::to_string(M.Joints[J.MimicOf].Coord) + "] + " +
               formatNumber(J.MimicOffset);
    OS << "  L" << J.Parent << " -> L" << J.Child
       << " [label=" << dotString(Label)
       << (J.Kind == ModelJointKind::Fixed ? ", style=bold, color=gray40" : "")
       << "];\n";
  }
  OS << "}\n";
  return OS.str();
}

std::string ilk::writeFunctionDot(const Module &Mod, const Function &F) {
  std::ostringstream OS;
  const SymbolTable &Syms = Mod.getSymbols();
  OS << "// The dataflow of function " << formatSymbol(Mod.str(F.Name))
     << ". Render: dot -Tsvg file.dot -o file.svg\n"
     << "digraph " << dotString(Mod.str(F.Name)) << " {\n"
     << "  rankdir=TB;\n  node [fontname=\"Helvetica\", fontsize=10];\n";
  std::unordered_map<const Value *, std::string> Id;
  for (size_t I = 0; I < F.Args.size(); ++I) {
    const Value &A = *F.Args[I];
    Id[&A] = "a" + std::to_string(I);
    OS << "  a" << I << " [shape=invhouse, label="
       << dotString("%" + Mod.str(A.Name) + " : " + typeToString(A.Ty, Syms))
       << "];\n";
  }
  for (size_t I = 0; I < F.Body.size(); ++I) {
    const Op &O = *F.Body[I];
    std::string N = "o" + std::to_string(I);
    std::string Label;
    if (O.Kind == OpKind::Return) {
      Label = "return";
      for (size_t K = 0; K < F.Outputs.size(); ++K)
        Label += "\n" + Mod.str(F.Outputs[K].Name);
    } else {
      Label = O.Result.Name ? "%" + Mod.str(O.Result.Name) + " = " : "";
      Label += O.getName();
      if (O.Sym)
        Label += " " + formatSymbol(Mod.str(O.Sym));
      for (int64_t X : O.Ints)
        Label += " " + std::to_string(X);
      if (O.Kind == OpKind::Const && O.Nums.size() == 1)
        Label += " " + formatNumber(O.Nums[0]);
      Label += "\n" + typeToString(O.getType(), Syms);
    }
    OS << "  " << N << " [shape="
       << (O.Kind == OpKind::Return  ? "house"
           : O.Kind == OpKind::Const ? "plaintext"
                                     : "box")
       << ", label=" << dotString(Label) << "];\n";
    for (size_t K = 0; K < O.Operands.size(); ++K) {
      auto It = Id.find(O.Operands[K]);
      if (It != Id.end())
        OS << "  " << It->second << " -> " << N
           << (O.Operands.size() > 1
                   ? " [taillabel=" + dotString(std::to_string(K)) + "]"
                   : "")
           << ";\n";
    }
    if (O.hasResult())
      Id[&O.Result] = N;
  }
  OS << "}\n";
  return OS.str();
}
