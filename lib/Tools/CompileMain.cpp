//===- CompileMain.cpp - The body of ilkc ---------------------------------===//
//
//   ilkc MODEL QUERY -o DIR [-O0|-O2] [--target NAME] [--emit-ilk FILE]
//   [--build] [--taste CONFIG.yml]
//
// Imports, optimizes (-O2 by default) and emits the package of a back end
// (Targets.def; Eigen C++ by default) in one process; --build then configures
// and builds it in DIR/build and runs its generated tests (PackageBuild.h);
// --taste adds the TASTE function block of a config.yml in DIR/taste
// (docs/TASTE.md). One CompileJob per run, a member function per job.
//
//===----------------------------------------------------------------------===//
#include "ilk/CodeGen/EmissionPlan.h"
#include "ilk/DConv/ASN1.h"
#include "ilk/IR/Printer.h"
#include "ilk/IR/Verifier.h"
#include "ilk/Parse/Frontend.h"
#include "ilk/Passes/Pass.h"
#include "ilk/Support/CommandLine.h"
#include "ilk/Support/Format.h"
#include "ilk/Support/OutputFile.h"
#include "ilk/Support/PackageDirectory.h"
#include "ilk/Support/Process.h"
#include "ilk/Support/ToolMain.h"
#include "ilk/Target/Targets.h"
#include "ilk/Taste/Taste.h"
#include "ilk/Tools/Drivers.h"

#include "ModelInfo.h"
#include "PackageBuild.h"
#include "TargetIR.h"

#include <filesystem>
#include <fstream>
#include <iostream>

using namespace ilk;

namespace {

/// One run of ilkc, a member function per job: read the options, check
/// them together, import and optimize, emit, then write (and build) the
/// package. Each job returns Continue, or the exit code to stop with.
class CompileJob {
public:
  static constexpr int Continue = -1;
  int parseOptions(int Argc, char **Argv);
  int validate();
  int importAndOptimize();
  int emit();
  int writeAndBuild();

private:
  std::vector<std::string> Pos, Params, CMakeArgs, TasteASN1;
  std::string Out, EmitILK, ParamFile, JointLimits, RuntimeDir, TasteFile,
      Trig = "batch", FPContract = "off", Namespace, Api = "ilk",
      CMake = "cmake", MaxSize, Frames, MJCFCompat, Wrt,
      TargetName = getTargets().front().Name;
  bool O0 = false, O2 = false, Build = false, FloatingBase = false,
       Python = false, IncludeOutside = false, Info = false, NoTests = false;
  std::string Jobs;
  unsigned BuildJobs = 1;
  const Target *Tgt = nullptr;
  CodeGenOptions EO;
  std::vector<std::string> TasteASN1Files;
  SourceMgr SM;
  DiagEngine Diags{SM};
  TasteConfig Taste;
  ImportOptions Opts;
  SymbolTable Syms;
  std::unique_ptr<Module> M;
  FileMap Files;
  std::string PkgName;
  /// What --emit-ilk writes: the optimized module, before the target's row
  /// prepares it (a ScalarIR target lowers it in place).
  std::string ILKText;
};

} // namespace

int CompileJob::parseOptions(int Argc, char **Argv) {
  ArgParser P("ilkc", "Compile a robot model and a query into a package (C++ "
                      "on Eigen, C99, or Python array code)");
  P.addExample("ilkc robot.urdf -o out/robot",
               "The default package (C++ on Eigen): the pose of every link and "
               "the Jacobian of every leaf wrt the root");
  P.addExample(
      "ilkc robot.urdf query.dtdsl --target c99 -o out/robot-c --build",
      "A C99 package of the query's solvers, built and tested");
  P.addExample("ilkc --info robot.urdf",
               "The model's joints, coordinates, limits and chains");
  P.setDoc("GettingStarted.md");
  P.addPositional(Pos, "<model> [<query>]",
                  "A robot model (KinDSL; .urdf; .xml: MJCF or URDF), and a "
                  "query (.dtdsl or YAML); without a "
                  "query, the pose of every link and the Jacobian of every "
                  "leaf wrt the root (--frames, --wrt)",
                  2);
  P.addOption("-o,--output", Out, "<dir>", "The package directory to write");
  P.addFlag("--info", Info,
            "Describe the model (coordinates, joints, limits, links, chains "
            "to each leaf) instead of compiling it; no -o");
  P.addFlag("-O0", O0, "Do not optimize");
  P.addFlag("-O2", O2, "Optimize (default)");
  P.addOption("--target", TargetName, "<name>",
              "The back end: " + listTargetNames() +
                  " (default: " + TargetName + ")");
  P.addOption("--trig", Trig, "<libm|batch>", TrigOptionHelp);
  P.addOption("--fp-contract", FPContract, "<off|fast>", FPContractOptionHelp);
  P.addOption("--max-function-size", MaxSize, "<n>", MaxFunctionSizeHelp);
  P.addOption("--namespace", Namespace, "<name>", NamespaceOptionHelp);
  P.addOption("--api", Api, "<ilk|kingen>", APIOptionHelp);
  P.addOption("--emit-ilk", EmitILK, "<file>",
              "Also write the ILK the package is generated from");
  P.addList("--param", Params, "<name=value>", "Value of a model parameter");
  P.addOption("--params", ParamFile, "<file>",
              "YAML or JSON file of parameter values");
  P.addOption("--joint-limits", JointLimits, "<file>",
              "YAML joint limits (robot-model-tools format) applied to the "
              "model's joints, overriding its own; IK solvers respect them");
  P.addFlag("--floating-base", FloatingBase, FloatingBaseOptionHelp);
  P.addOption("--frames", Frames, "<a,b,...>", FramesOptionHelp);
  P.addOption("--wrt", Wrt, "<frame>", WrtOptionHelp);
  P.addFlag("--allow-include-outside", IncludeOutside, AllowIncludeOutsideHelp);
  P.addOption("--mjcf-compat", MJCFCompat, "<2.2|current>", MJCFCompatHelp);
  P.addOption("--taste", TasteFile, "<config.yml>",
              "Also write the TASTE function block of this config (the "
              "seed's format) into <dir>/taste (docs/TASTE.md)");
  P.addList("--taste-asn1", TasteASN1, "<file.asn|dir>",
            "With --taste: the project's ASN.1 files (TASTE's types, the "
            "ESROCOS Base-Types), whose layout the bridge is written for "
            "instead of ILK's stand-ins; a directory stands for its .asn "
            "files but ILK-Types.asn; repeatable");
  P.addFlag("--python", Python,
            "With --target eigen: also a pybind11 Python module of the "
            "package, <robot>_cpp (python/module.cpp; docs/Python.md)");
  P.addFlag("--build", Build,
            "Configure and build the package in <dir>/build and run its "
            "tests; a failed build's logs are kept and named "
            "(docs/CodeGen.md, \"Building\")");
  P.addOption("-j,--jobs", Jobs, "<n>",
              "With --build: parallel jobs for building and testing "
              "(default: CMAKE_BUILD_PARALLEL_LEVEL, else the core count)");
  P.addFlag("--no-tests", NoTests,
            "With --build: build the libraries only, not the generated tests");
  P.addList("--cmake-arg", CMakeArgs, "<arg>",
            "Extra argument for configuring the package (with --build)");
  P.addOption("--cmake", CMake, "<program>",
              "The cmake used by --build (default: cmake on PATH); ctest "
              "is taken from the same directory");
  P.addOption("--runtime-dir", RuntimeDir, "<dir>",
              "Directory of ilk-runtimeConfig.cmake (default: "
              "<prefix>/share/ilk/runtime/cmake of this ilkc, <prefix>/bin)");
  if (int RC = P.parse(Argc, Argv, std::cout, std::cerr))
    return RC < 0 ? 0 : RC;
  return Continue;
}

/// The options against each other and the target's row, before any input
/// is read (--info answers here).
int CompileJob::validate() {
  BuildJobs = defaultBuildJobs();
  if (!Jobs.empty()) {
    auto N = parseInt(Jobs);
    if (!N || *N < 1 || *N > 4096)
      return toolError("-j takes a count of jobs from 1 to 4096, not '" + Jobs +
                       "'");
    BuildJobs = unsigned(*N);
  }
  if ((!Jobs.empty() || NoTests) && !Build)
    return toolError(std::string(NoTests ? "--no-tests" : "-j") +
                     " goes with --build");
  if (Pos.empty())
    return toolError("no robot model given (see --help)");
  // The import options every job uses; the query is set by the import.
  Opts.ModelPath = Pos[0];
  Opts.JointLimitsPath = JointLimits;
  Opts.FloatingBase = FloatingBase;
  Opts.MJCF.AllowIncludeOutside = IncludeOutside;
  std::string CompatErr;
  if (!parseMJCFCompat(MJCFCompat, Opts.MJCF, CompatErr))
    return toolError(CompatErr);
  if (Info) {
    if (Pos.size() > 1 || !Out.empty())
      return toolError("--info describes a model: it takes no query and no -o");
    return printModelInfo(Opts, Params, ParamFile);
  }
  if (Out.empty())
    return toolError("no output directory: give -o DIR");
  if (Out == "-")
    return toolError(
        "a package is a directory and cannot go to standard output: "
        "give -o DIR");
  // The package directory is replaced as a whole: no input may live in it,
  // and --emit-ilk must not land in it or on an input.
  std::vector<std::string> Inputs = Pos;
  for (const std::string *F : {&JointLimits, &ParamFile, &TasteFile})
    if (!F->empty())
      Inputs.push_back(*F);
  Inputs.insert(Inputs.end(), TasteASN1.begin(), TasteASN1.end());
  for (const std::string &In : Inputs)
    if (In != "-" && isPathWithin(In, Out))
      return toolError("input '" + In + "' is inside the output directory '" +
                       Out + "', which ilkc replaces");
  if (!EmitILK.empty() && EmitILK != "-") {
    if (isPathWithin(EmitILK, Out))
      return toolError("--emit-ilk '" + EmitILK +
                       "' is inside the output directory '" + Out +
                       "', which ilkc replaces; write it elsewhere");
    for (const std::string &In : Inputs)
      if (In != "-" && isSameFile(EmitILK, In))
        return toolError("--emit-ilk '" + EmitILK +
                         "' would overwrite the input '" + In + "'");
  }
  if (O0 && O2)
    return toolError("-O0 and -O2 are exclusive");
  Tgt = findTarget(TargetName);
  if (!Tgt)
    return toolError("unknown target '" + TargetName +
                     "' (targets: " + listTargetNames() + ")");
  if (!parseTrigMode(Trig, EO))
    return toolError("--trig must be 'libm' or 'batch', not '" + Trig + "'");
  if (!parseFPContract(FPContract, EO))
    return toolError("--fp-contract must be 'off' or 'fast', not '" +
                     FPContract + "'");
  std::string SizeErr;
  if (!MaxSize.empty() && !parseMaxFunctionSize(MaxSize, EO, SizeErr))
    return toolError(SizeErr);
  std::string NsErr;
  if (!Namespace.empty() && !parseNamespace(Namespace, EO, NsErr))
    return toolError(NsErr);
  if (!parseAPI(Api, EO))
    return toolError("--api must be 'ilk' or 'kingen', not '" + Api + "'");
  if (EO.Api == CodeGenOptions::API::KinGen && !Tgt->KinGenAPI)
    return toolError(
        "--api kingen is the original tool chain's C++ API: it "
        "goes with --target " +
        listTargetNames([](const Target &T) { return T.KinGenAPI; }));

  if (Python) {
    if (!Tgt->PythonModule)
      return toolError(
          "--python builds a module of the C++ package: it goes with "
          "--target " +
          listTargetNames([](const Target &T) { return T.PythonModule; }) +
          " (--target python writes array code instead)");
    if (EO.Api != CodeGenOptions::API::ILK)
      return toolError("--python binds ILK's API: it cannot go with --api "
                       "kingen");
    EO.PythonBinding = true;
  }
  if (TasteFile.empty() && !TasteASN1.empty())
    return toolError("--taste-asn1 goes with --taste");
  {
    std::string E;
    if (!asn1::collectASN1Files(TasteASN1, TasteASN1Files, E, "ILK-Types.asn"))
      return toolError(E);
  }
  if (!TasteFile.empty()) {
    if (!Tgt->Taste)
      return toolError(
          "--taste needs --target " +
          listTargetNames([](const Target &T) { return T.Taste != nullptr; }));
    if (EO.Api != CodeGenOptions::API::ILK)
      return toolError("--taste bridges ILK's API: it cannot go with --api "
                       "kingen");
  }

  return Continue;
}

/// The TASTE config (its mistakes cost no compilation), the model and the
/// query, then the -O2 pipeline.
int CompileJob::importAndOptimize() {
  // The TASTE config is read first: its mistakes cost no compilation.
  if (!TasteFile.empty()) {
    if (!readTasteConfig(TasteFile, SM, Diags, Taste))
      return 1;
    if (Taste.OutputDirectory.Given)
      Diags.note(Taste.OutputDirectory.Loc)
          << "output_directory is not used: the block goes to '" << Out << "/"
          << TasteDirName << "'";
  }
  Opts.QueryPath = Pos.size() > 1 ? Pos[1] : "";
  std::string Err;
  if ((!Frames.empty() || !Wrt.empty()) && !Opts.QueryPath.empty())
    return toolError("--frames and --wrt choose what the query made without "
                     "one holds: they go without a query");
  if (!parseDefaultQueryOptions(Frames, Wrt, Opts.DefaultQuery, Err))
    return toolError(Err);
  for (const std::string &A : Params)
    if (!addParamAssignment(A, Opts.Params, Err))
      return toolError(Err);
  if (!ParamFile.empty() && !loadParamFile(ParamFile, Opts.Params, SM, Diags))
    return 1;
  M = importRobot(Opts, SM, Diags, Syms);
  if (!M)
    return 1;
  if (EO.Api == CodeGenOptions::API::KinGen)
    keepConstantPoses(*M, EO); // before -O2 folds them into the code
  if (!O0) {
    // The imported module is verified; the pipeline's result is verified
    // once (verifying after every pass costs more than the passes on large
    // robots; ilk-opt --verify-each is there to hunt pass bugs).
    PassManager PM;
    PM.setVerifyEach(false);
    PM.add("O2");
    if (failed(PM.run(*M, Diags)) || failed(verifyModule(*M, Diags)))
      return 1;
  }
  return Continue;
}

/// The target's package and the TASTE block, in memory.
int CompileJob::emit() {
  EO.Origin = Opts.ModelPath +
              (Opts.QueryPath.empty() ? "" : " and " + Opts.QueryPath) +
              (O0 ? " at -O0" : " at -O2");
  recordInputs(SM, EO);
  if (!EmitILK.empty())
    ILKText = printModuleToString(*M, SM);
  if (failed(prepareModuleFor(*Tgt, *M, Diags)) ||
      failed(Tgt->Emit(*M, Diags, EO, Files, &PkgName)))
    return 1;
  if (!TasteFile.empty() &&
      failed(emitTasteBlock(*M, *Tgt, Taste, TasteASN1Files, SM, Diags, EO,
                            Files)))
    return 1;

  return Continue;
}

/// Replaces the package directory, builds and tests it with --build, and
/// keeps the previous package until everything succeeded.
int CompileJob::writeAndBuild() {
  std::string Err;
  PackageDirectory Dir(Out);
  if (!Dir.stage(Files, Err))
    return toolError(Err);
  for (const std::string &N : Dir.notes())
    toolNote(N);
  if (!Dir.install(Err))
    return toolError(Err);
  // Until commit() the previous package is kept aside; every failure from
  // here on puts it back (or removes the new one, when there was none).
  // What a rollback leaves, said only as it is.
  auto RollBack = [&]() {
    bool Had = Dir.replacedExisting();
    Dir.rollback();
    return Had ? "the previous contents of '" + Out + "' are kept"
               : "'" + Out + "' is not written";
  };
  auto Abandon = [&](const std::string &Msg) {
    return toolError(Msg + "; " + RollBack());
  };
  if (Build) {
    PackageBuildOptions BO;
    BO.PackageDir = Dir.path();
    BO.PackageName = PkgName;
    BO.CMake = CMake;
    BO.CMakeArgs = CMakeArgs;
    BO.Tests = !NoTests;
    BO.Jobs = BuildJobs;
    if (Tgt->UsesRuntimePackage) {
      BO.RuntimeDir = RuntimeDir.empty() ? defaultRuntimeDir() : RuntimeDir;
      if (BO.RuntimeDir.empty())
        toolNote("no ILK runtime next to this ilkc (<prefix>/share/ilk/"
                 "runtime/cmake); CMake looks for an installed ilk-runtime");
    }
    PackageBuildResult R = buildPackage(BO);
    if (R.Signal) {
      std::cerr << "ilkc: interrupted; " << RollBack() << "\n";
      sys::exitForSignal(R.Signal);
    }
    if (!R.Ok)
      return Abandon(R.Error +
                     (R.KeptLogs.empty()
                          ? std::string()
                          : "; its logs are kept in '" + R.KeptLogs + "'"));
  }
  if (!EmitILK.empty() && !writeOutputFile(EmitILK, ILKText, Err))
    return Abandon(Err);
  Dir.commit();
  std::cout << "ilkc: wrote " << Files.size() << " files to " << Out
            << (Build ? " and built them in " + Out + "/build" : "") << "\n";
  return 0;
}

int ilk::compileMain(int Argc, char **Argv) {
  CompileJob J;
  int RC = J.parseOptions(Argc, Argv);
  if (RC == CompileJob::Continue)
    RC = J.validate();
  if (RC == CompileJob::Continue)
    RC = J.importAndOptimize();
  if (RC == CompileJob::Continue)
    RC = J.emit();
  if (RC == CompileJob::Continue)
    RC = J.writeAndBuild();
  return RC;
}
