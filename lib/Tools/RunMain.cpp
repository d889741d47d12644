//===- RunMain.cpp - The body of ilk-run ----------------------------------===//
//
// The numeric oracle of the project: evaluates a function with the reference
// semantics of every op (lib/IR/Evaluator.cpp) and prints each output in full
// double precision, one matrix row per line. With --check-pipeline it instead
// compares every function before and after a pass pipeline at random inputs.
//
//===----------------------------------------------------------------------===//
#include "ilk/IR/IK.h"
#include "ilk/IR/Parser.h"
#include "ilk/IR/Printer.h"
#include "ilk/IR/Verifier.h"
#include "ilk/Interp/Evaluator.h"
#include "ilk/Passes/Pass.h"
#include "ilk/Support/CommandLine.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/Format.h"
#include "ilk/Support/OutputFile.h"
#include "ilk/Support/ToolMain.h"
#include "ilk/Tools/Drivers.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <ilk/runtime/core-types.h>
#include <ilk/runtime/dataset.h>
#include <ilk/runtime/rng.h>
#include <iostream>
#include <map>
#include <sstream>

using namespace ilk;

namespace {
struct Options {
  std::vector<std::string> Inputs, Args;
  std::string Function, Q, Qd, Qdd, Passes, CheckPipeline,
      Samples = "20", Seed = "1", Tolerance = "1e-12", Dataset,
      MaxPosError = "1e-6", MaxRotError = "1e-6";
  bool O2 = false, Split = false, AllowUnconverged = false;
};

} // namespace

static RtValue randomValue(const Type &T, Rng &R) {
  RtValue V(T.rows(), T.cols());
  switch (T.Kind) {
  case TypeKind::JState:
    for (unsigned I = 0; I < T.N; ++I)
      V(I, 0) = R.uniform(-M_PI, M_PI);
    return V;
  case TypeKind::Rot3:
  case TypeKind::Pose: {
    Eigen::Quaterniond Q(R.uniform(-1, 1), R.uniform(-1, 1), R.uniform(-1, 1),
                         R.uniform(-1, 1));
    if (Q.norm() < 1e-3)
      Q = Eigen::Quaterniond::Identity();
    Q.normalize();
    if (T.Kind == TypeKind::Rot3)
      return Q.toRotationMatrix();
    V.setIdentity();
    V.topLeftCorner<3, 3>() = Q.toRotationMatrix();
    for (int I = 0; I < 3; ++I)
      V(I, 3) = R.uniform(-1, 1);
    return V;
  }
  default:
    for (unsigned I = 0; I < V.size(); ++I)
      V(I) = R.uniform(-2, 2);
    return V;
  }
}

static bool parseValues(const std::string &Text, const Type &T, RtValue &Out,
                        std::string &Err) {
  std::vector<double> Nums;
  for (const std::string &S : splitString(Text, ',')) {
    auto V = parseDouble(S);
    if (!V) {
      Err = "'" + S + "' is not a number";
      return false;
    }
    Nums.push_back(*V);
  }
  if (T.isPose() && Nums.size() == 7) {
    // A base pose as position and quaternion: x, y, z, qw, qx, qy, qz.
    if (!(Eigen::Vector4d(Nums[3], Nums[4], Nums[5], Nums[6]).norm() > 1e-9)) {
      Err = "needs a non-zero quaternion (x,y,z,qw,qx,qy,qz)";
      return false;
    }
    ilk::pose_t H;
    ilk::base_pose(H, Nums[0], Nums[1], Nums[2], Nums[3], Nums[4], Nums[5],
                   Nums[6]);
    Out = H;
    return true;
  }
  if (Nums.size() != T.numLiteralValues()) {
    Err = "needs " + std::to_string(T.numLiteralValues()) + " values" +
          (T.isPose() ? " (or 7: x,y,z,qw,qx,qy,qz)" : "") + ", not " +
          std::to_string(Nums.size());
    return false;
  }
  Out = Evaluator::literalToValue(T, Nums);
  return true;
}

static void printValue(std::ostream &OS, const RtValue &V) {
  for (int R = 0; R < V.rows(); ++R) {
    OS << " ";
    for (int C = 0; C < V.cols(); ++C)
      OS << ' ' << formatNumber(V(R, C));
    OS << '\n';
  }
}

/// The ik.pos* op whose result is output \p K of \p F, or null.
static const Op *positionIKOutput(const Function &F, size_t K) {
  for (const auto &O : F.Body)
    if (O->Kind == OpKind::Return) {
      const Value *V = K < O->Operands.size() ? O->Operands[K] : nullptr;
      return V && V->Def && isIKOp(V->Def->Kind) && isPositionIK(V->Def->Kind)
                 ? V->Def
                 : nullptr;
    }
  return nullptr;
}

/// Whether the solution of ik.pos* op \p O in the last run of \p FE reaches
/// the op's target: the pose its forward function gives there, against the
/// target, within the tolerances the op solves to.
static bool reachesTarget(const Module &M, const Evaluator &E,
                          const FunctionEvaluator &FE, const Op &O) {
  FrameGraph G(M);
  const RtValue *Sol = FE.valueOf(&O.Result);
  const RtValue *Target = FE.valueOf(O.Operands[1]);
  ILK_ASSERT(Sol && Target, "an ik op the last run did not evaluate");
  IKInfo Info = getVerifiedIKInfo(M, G, O);
  FunctionEvaluator FK(E, *Info.FK);
  std::vector<RtValue> Out;
  FK.run({*Sol}, Out);
  const RtValue &T = Out[Info.PoseOut];
  double TolP, TolR;
  Evaluator::getIKPosTolerances(TolP, TolR);
  IKSpace Space = getIKSpace(O.Kind);
  bool Ok = true;
  if (Space != IKSpace::Angular) {
    Eigen::Vector3d Want = Space == IKSpace::Pose
                               ? Eigen::Vector3d(Target->block<3, 1>(0, 3))
                               : Eigen::Vector3d(Target->col(0).head<3>());
    Ok &= (T.block<3, 1>(0, 3) - Want).norm() <= TolP * (1 + 1e-9);
  }
  if (Space != IKSpace::Linear) {
    Eigen::Matrix3d D =
        Target->topLeftCorner<3, 3>().transpose() * T.topLeftCorner<3, 3>();
    Eigen::Vector3d W(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1));
    Ok &= std::atan2(W.norm() / 2, (D.trace() - 1) / 2) <= TolR * (1 + 1e-9);
  }
  return Ok;
}

/// Makes the target of ik.pos* op \p O reachable: where it comes straight
/// from arguments (a pose, or the pose.make of a rotation and a position),
/// they become the forward pose of random joint positions within the limits.
static void makeReachable(const Module &M, const Evaluator &E,
                          const Function &F, const Op &O,
                          std::vector<RtValue> &In, Rng &R) {
  FrameGraph G(M);
  IKInfo Info = getVerifiedIKInfo(M, G, O);
  std::vector<double> Lo, Hi;
  getCoordLimits(M, Info.Coords, Lo, Hi);
  RtValue Q = RtValue::Zero(M.getNumDofs(), 1);
  for (size_t C = 0; C < Info.Coords.size(); ++C)
    Q(Info.Coords[C]) = std::isfinite(Lo[C]) && std::isfinite(Hi[C])
                            ? R.uniform(Lo[C], Hi[C])
                            : R.uniform(-M_PI, M_PI);
  FunctionEvaluator FK(E, *Info.FK);
  std::vector<RtValue> Out;
  FK.run({Q}, Out);
  const RtValue &T = Out[Info.PoseOut];
  auto ArgIndex = [&](const Value *V) {
    for (size_t I = 0; I < F.Args.size(); ++I)
      if (F.Args[I].get() == V)
        return int(I);
    return -1;
  };
  auto Assign = [&](const Value *V) {
    int I = ArgIndex(V);
    if (I < 0)
      return;
    if (V->Ty.isPose())
      In[I] = T;
    else if (V->Ty.Kind == TypeKind::Rot3)
      In[I] = T.topLeftCorner<3, 3>();
    else if (V->Ty.Kind == TypeKind::Vec3)
      In[I] = T.block<3, 1>(0, 3);
  };
  const Value *Target = O.Operands[1];
  if (Target->Def && Target->Def->Kind == OpKind::PoseMake)
    for (const Value *V : Target->Def->Operands)
      Assign(V);
  else
    Assign(Target);
}

/// Evaluates every function of \p Before and \p After (the same module before
/// and after a pipeline) at random inputs; reports the worst relative error.
/// Outputs that are position-IK solutions are compared by what they achieve,
/// not by their bits: a different arithmetic order (optimized forward
/// kinematics) can lead the solver to another, equally valid, solution. They
/// must reach their target before the pipeline exactly when they do after;
/// their targets are made reachable where they are arguments.
static bool comparePipeline(const Module &Before, const Module &After,
                            unsigned Samples, uint64_t Seed, double Tol,
                            DiagEngine &Diags) {
  Evaluator EB(Before), EA(After);
  bool Ok = true;
  for (size_t FI = 0; FI < Before.Functions.size(); ++FI) {
    const Function &FB = *Before.Functions[FI];
    const Function &FA = *After.Functions[FI];
    FunctionEvaluator RB(EB, FB), RA(EA, FA);
    std::vector<const Op *> IKB, IKA;
    bool AnyIK = false;
    for (size_t K = 0; K < FB.Outputs.size(); ++K) {
      IKB.push_back(positionIKOutput(FB, K));
      IKA.push_back(positionIKOutput(FA, K));
      AnyIK |= IKB.back() && IKA.back();
    }
    Rng R(Seed + FI);
    double Worst = 0;
    unsigned Reached = 0, Solves = 0;
    for (unsigned S = 0; S < Samples; ++S) {
      std::vector<RtValue> In;
      for (const auto &A : FB.Args)
        In.push_back(randomValue(A->Ty, R));
      for (const Op *O : IKB)
        if (O)
          makeReachable(Before, EB, FB, *O, In, R);
      std::vector<RtValue> OB, OA;
      RB.run(In, OB);
      RA.run(In, OA);
      for (size_t K = 0; K < OB.size(); ++K) {
        if (IKB[K] && IKA[K]) {
          bool RBk = reachesTarget(Before, EB, RB, *IKB[K]);
          bool RAk = reachesTarget(After, EA, RA, *IKA[K]);
          ++Solves;
          Reached += RBk && RAk;
          if (RBk != RAk) {
            Diags.error(FB.Loc)
                << "function @" << Before.str(FB.Name) << " changed by the "
                << "pipeline: the IK solution '"
                << Before.str(FB.Outputs[K].Name) << "' reaches its target "
                << (RBk ? "before" : "after") << " the pipeline but not "
                << (RBk ? "after" : "before") << " it (sample " << S << ")";
            Ok = false;
          }
          continue;
        }
        for (int I = 0; I < OB[K].size(); ++I) {
          double A = OB[K](I), B = OA[K](I);
          // Equal values (infinities included) and two NaNs agree.
          double Rel = (A == B || (std::isnan(A) && std::isnan(B)))
                           ? 0.0
                           : std::fabs(A - B) /
                                 std::max({1.0, std::fabs(A), std::fabs(B)});
          if (!(Rel <= Worst))
            Worst = std::isnan(Rel) ? INFINITY : Rel;
        }
      }
    }
    std::cout << Before.str(FB.Name) << ": max relative difference "
              << formatNumber(Worst) << " over " << Samples << " samples";
    if (AnyIK)
      std::cout << "; IK solutions reaching their target before and after: "
                << Reached << " of " << Solves;
    std::cout << "\n";
    if (!(Worst <= Tol)) {
      Diags.error(FB.Loc) << "function @" << Before.str(FB.Name)
                          << " changed by the pipeline: relative difference "
                          << Worst << " exceeds " << Tol;
      Ok = false;
    }
  }
  return Ok;
}

/// Compares the pose outputs of \p F with a float32 dataset; prints the
/// average and largest errors.
static int compareDataset(const Module &M, const Function &F,
                          const std::string &Path, double MaxPos,
                          double MaxRot) {
  if (F.Args.size() != 1 || !F.Args[0]->Ty.isJState()) {
    return toolError("--dataset needs a function of q only");
  }
  unsigned Dofs = F.Args[0]->Ty.N, Poses = 0;
  for (const FuncOutput &O : F.Outputs)
    Poses += O.Ty.isPose();
  if (Poses == 0)
    return toolError("--dataset compares poses, and @" + M.str(F.Name) +
                     " has no pose output");
  // The generated <solver>-cmp tests read datasets with the same code.
  ilk::Dataset D;
  if (!D.load(Path, false, Dofs + 12 * Poses) ||
      !D.checkPoses(Dofs, Poses, Path))
    return toolError(D.Error);
  Evaluator E(M);
  FunctionEvaluator FE(E, F);
  size_t N = D.size();
  double SumP = 0, SumR = 0, WorstP = 0, WorstR = 0;
  size_t Bad = 0, FirstBad = 0;
  // A NaN error is the worst there is: it sticks and it fails.
  auto Worse = [](double E, double &Worst) {
    if (std::isnan(E) || (!std::isnan(Worst) && E > Worst))
      Worst = E;
  };
  for (size_t I = 0; I < N; ++I) {
    const double *Rec = D.record(I);
    auto At = [&](size_t K) { return Rec[K]; };
    RtValue Q(Dofs, 1);
    for (unsigned K = 0; K < Dofs; ++K)
      Q(K) = At(K);
    std::vector<RtValue> Out;
    FE.run({Q}, Out);
    size_t K = Dofs;
    bool EntryBad = false;
    for (size_t O = 0; O < Out.size(); ++O) {
      if (!F.Outputs[O].Ty.isPose())
        continue;
      Eigen::Vector3d P(At(K), At(K + 1), At(K + 2));
      Eigen::Matrix3d R;
      for (int J = 0; J < 9; ++J)
        R(J / 3, J % 3) = At(K + 3 + J);
      K += 12;
      double Ep = (Out[O].block<3, 1>(0, 3) - P).norm();
      // The angle of the rotation between expected and computed.
      Eigen::Matrix3d D = R.transpose() * Out[O].topLeftCorner<3, 3>();
      Eigen::Vector3d W(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0),
                        D(1, 0) - D(0, 1));
      double Er = std::atan2(W.norm() / 2, (D.trace() - 1) / 2);
      if (!Q.allFinite() || !R.allFinite() || !P.allFinite())
        Ep = Er = NAN;
      SumP += Ep;
      SumR += Er;
      Worse(Ep, WorstP);
      Worse(Er, WorstR);
      EntryBad |= !(Ep <= MaxPos && Er <= MaxRot);
    }
    if (EntryBad && Bad++ == 0)
      FirstBad = I;
  }
  size_t Cmp = N * Poses;
  std::cout << "entries: " << N << "\nposition error: average "
            << formatNumber(SumP / Cmp) << " max " << formatNumber(WorstP)
            << " m\norientation error: average " << formatNumber(SumR / Cmp)
            << " max " << formatNumber(WorstR) << " rad\n";
  if (Bad) {
    std::ostringstream Msg;
    Msg << Bad << " of " << N
        << " dataset entries are off by more than the allowed " << MaxPos
        << " m / " << MaxRot << " rad or are not finite (the first is entry "
        << FirstBad << ")";
    return toolError(Msg.str());
  }
  return 0;
}

int ilk::runMain(int Argc, char **Argv) {
  Options Opt;
  ArgParser P("ilk-run", "Evaluate an ILK function and print its outputs");
  P.addExample("ilk-run robot.ilk --function fk --q 0.1,0.2,0.3",
               "Evaluate fk at a configuration");
  P.addExample("ilk-run robot.ilk --check-pipeline O2",
               "Compare every function before and after -O2 at random inputs");
  P.setDoc("LangRef.md");
  P.addPositional(Opt.Inputs, "<module.ilk>", "Input file, '-' for stdin", 1);
  P.addOption("--function", Opt.Function, "<name>",
              "Function to evaluate (optional if the module has one)");
  P.addOption("--q", Opt.Q, "<v1,v2,...>", "Joint positions (argument %q)");
  P.addOption("--qd", Opt.Qd, "<v1,v2,...>", "Joint velocities (argument %qd)");
  P.addOption("--qdd", Opt.Qdd, "<v1,v2,...>",
              "Joint accelerations (argument %qdd)");
  P.addList("--arg", Opt.Args, "<name=v1,v2,...>",
            "Value of any other argument (poses list their top three rows)");
  P.addOption("--passes", Opt.Passes, "<a,b,...>",
              "Run these passes before evaluating");
  P.addFlag("-O2", Opt.O2, "Run the optimizing pipeline before evaluating");
  P.addOption("--check-pipeline", Opt.CheckPipeline, "<passes>",
              "Compare every function before and after these passes (e.g. "
              "O2) at random inputs instead of evaluating");
  P.addOption("--samples", Opt.Samples, "<n>",
              "Random samples for --check-pipeline (default 20)");
  P.addOption("--seed", Opt.Seed, "<n>", "Random seed (default 1)");
  P.addOption("--tolerance", Opt.Tolerance, "<x>",
              "Allowed relative difference for --check-pipeline (default "
              "1e-12, relative to max(1, |value|))");
  P.addOption("--dataset", Opt.Dataset, "<file>",
              "Compare the function's pose outputs with a dataset of float32 "
              "records (q, then position and row-major rotation of each "
              "pose output), the original tools' binary format");
  P.addOption("--max-position-error", Opt.MaxPosError, "<m>",
              "Largest position error allowed by --dataset (default 1e-6)");
  P.addOption("--max-orientation-error", Opt.MaxRotError, "<rad>",
              "Largest orientation error allowed by --dataset (default 1e-6)");
  P.addFlag("--allow-unconverged", Opt.AllowUnconverged,
            "Exit with 0 also when a position-IK solve did not converge "
            "(its status is printed either way)");
  P.addFlag("--split-input-file", Opt.Split,
            "Treat '// -----' chunks as separate modules (with "
            "--check-pipeline)");
  if (int RC = P.parse(Argc, Argv, std::cout, std::cerr))
    return RC < 0 ? 0 : RC;

  std::string Input = Opt.Inputs.empty() ? "-" : Opt.Inputs[0];
  SourceMgr SM;
  DiagEngine Diags(SM);
  std::string Err;
  auto File = SM.addFile(Input, Err);
  if (!File)
    return toolError(Err);
  const std::string &Text = *SM.getText(*File);
  auto Chunks = Opt.Split
                    ? splitInputChunks(Text)
                    : std::vector<std::pair<size_t, size_t>>{{0, Text.size()}};
  SymbolTable Syms;

  if (!Opt.CheckPipeline.empty()) {
    auto Samples = parseInt(Opt.Samples);
    auto Seed = parseInt(Opt.Seed);
    auto Tol = parseDouble(Opt.Tolerance);
    if (!Samples || *Samples <= 0 || *Samples > 100000000)
      return toolError("--samples needs a count from 1 to 100000000, not '" +
                       Opt.Samples + "'");
    if (!Seed)
      return toolError("--seed needs an integer, not '" + Opt.Seed + "'");
    if (!Tol || *Tol < 0)
      return toolError("--tolerance needs a number >= 0, not '" +
                       Opt.Tolerance + "'");
    bool Ok = true;
    for (auto [B, E] : Chunks) {
      auto Before = parseModule(SM, Diags, Syms, *File, B, E);
      auto After = parseModule(SM, Diags, Syms, *File, B, E);
      if (!Before || !After || failed(verifyModule(*Before, Diags)))
        return 1;
      PassManager PM;
      if (!PM.addPipeline(Opt.CheckPipeline, Err))
        return toolError(Err);
      if (failed(PM.run(*After, Diags)))
        return 1;
      Ok &= comparePipeline(*Before, *After, unsigned(*Samples),
                            uint64_t(*Seed), *Tol, Diags);
    }
    return Ok ? 0 : 1;
  }

  if (Chunks.size() != 1)
    return toolError("--split-input-file is only for --check-pipeline");
  auto M = parseModule(SM, Diags, Syms, *File);
  if (!M || failed(verifyModule(*M, Diags)))
    return 1;
  PassManager PM;
  if (Opt.O2)
    PM.add("O2");
  if (!Opt.Passes.empty() && !PM.addPipeline(Opt.Passes, Err))
    return toolError(Err);
  if (failed(PM.run(*M, Diags)))
    return 1;

  const Function *F = nullptr;
  if (Opt.Function.empty()) {
    if (M->Functions.size() != 1)
      return toolError("the module has " + std::to_string(M->Functions.size()) +
                       " functions; choose one with --function");
    F = M->Functions[0].get();
  } else {
    F = M->findFunction(Syms.lookup(Opt.Function));
    if (!F) {
      std::vector<std::string> Names;
      for (const auto &G : M->Functions)
        Names.push_back(M->str(G->Name));
      std::string Msg = "no function '" + Opt.Function + "' in the module";
      std::string Near = closestMatch(Opt.Function, Names);
      if (!Near.empty())
        Msg += "; did you mean '" + Near + "'?";
      Msg += " (its functions: ";
      for (size_t I = 0; I < Names.size(); ++I)
        Msg += (I ? ", " : "") + Names[I];
      return toolError(Msg + ")");
    }
  }

  if (!Opt.Dataset.empty()) {
    auto MP = parseDouble(Opt.MaxPosError), MR = parseDouble(Opt.MaxRotError);
    if (!MP || !MR || *MP < 0 || *MR < 0)
      return toolError("--max-position-error and --max-orientation-error need "
                       "numbers >= 0");
    return compareDataset(*M, *F, Opt.Dataset, *MP, *MR);
  }

  std::map<std::string, std::string> Given;
  if (!Opt.Q.empty())
    Given["q"] = Opt.Q;
  if (!Opt.Qd.empty())
    Given["qd"] = Opt.Qd;
  if (!Opt.Qdd.empty())
    Given["qdd"] = Opt.Qdd;
  for (const std::string &A : Opt.Args) {
    size_t Eq = A.find('=');
    if (Eq == std::string::npos)
      return toolError("--arg needs name=values, not '" + A + "'");
    Given[A.substr(0, Eq)] = A.substr(Eq + 1);
  }
  std::vector<RtValue> In;
  for (const auto &A : F->Args) {
    const std::string &Name = M->str(A->Name);
    auto It = Given.find(Name);
    if (It == Given.end()) {
      bool Std = Name == "q" || Name == "qd" || Name == "qdd";
      return toolError("function @" + M->str(F->Name) + " needs argument %" +
                       Name + " (" + typeToString(A->Ty, Syms) +
                       "); pass it with " +
                       (Std ? "--" + Name : "--arg " + Name + "=..."));
    }
    RtValue V;
    if (!parseValues(It->second, A->Ty, V, Err))
      return toolError("argument %" + Name + " " + Err);
    In.push_back(V);
    Given.erase(It);
  }
  if (!Given.empty())
    return toolError("function @" + M->str(F->Name) + " has no argument %" +
                     Given.begin()->first);
  Evaluator E(*M);
  std::vector<IKSolveReport> IKLog;
  E.setIKLog(&IKLog);
  std::vector<RtValue> Out = E.evalFunction(*F, In);
  for (size_t I = 0; I < Out.size(); ++I) {
    std::cout << M->str(F->Outputs[I].Name) << ": "
              << typeToString(F->Outputs[I].Ty, Syms) << "\n";
    printValue(std::cout, Out[I]);
  }
  // Each position-IK solve's outcome, as the generated code's dbg reports
  // it; a solve that did not converge fails the run unless allowed.
  bool AllConverged = true;
  for (const IKSolveReport &R : IKLog) {
    std::cout << "ik: " << R.Status << " after " << R.Iterations
              << " iterations (" << R.Restarts << " restarts); position error "
              << formatDouble(R.PosError) << " m, orientation error "
              << formatDouble(R.RotError) << " rad\n";
    AllConverged &= R.Converged;
  }
  if (!AllConverged && !Opt.AllowUnconverged) {
    return toolError("the position IK of @" + M->str(F->Name) +
                     " did not converge (see the status above; "
                     "--allow-unconverged accepts it)");
  }
  return 0;
}
