//===- ilkc.cpp - Robot model + query -> built C++ package -----------------===//
//
//   ilkc MODEL QUERY -o DIR [-O0|-O2] [--emit-ilk FILE] [--build]
//
// Imports, optimizes (-O2 by default) and emits the Eigen package in one
// process; --build then configures and builds it in DIR/build and runs its
// generated tests.
//
//===----------------------------------------------------------------------===//
#include "ilk/CodeGen/EigenEmitter.h"
#include "ilk/IR/Printer.h"
#include "ilk/IR/Verifier.h"
#include "ilk/Parse/Frontend.h"
#include "ilk/Passes/Pass.h"
#include "ilk/Support/CommandLine.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

using namespace ilk;

static std::string quote(const std::string &S) {
  std::string Q = "'";
  for (char C : S)
    Q += C == '\'' ? std::string("'\\''") : std::string(1, C);
  return Q + "'";
}

static int run(const std::string &Cmd) {
  std::cout << "ilkc: " << Cmd << std::endl;
  int RC = std::system(Cmd.c_str());
  return RC == 0 ? 0 : 1;
}

int main(int Argc, char **Argv) {
  std::vector<std::string> Pos, Params, CMakeArgs;
  std::string Out, EmitILK, ParamFile, JointLimits, RuntimeDir, Trig = "batch",
      Namespace;
  bool O0 = false, O2 = false, Build = false;
  ArgParser P("ilkc", "Compile a robot model and a query into a C++ package");
  P.addPositional(Pos, "<model> [<query>]",
                  "A KinDSL model, and a query (.dtdsl or YAML); without a "
                  "query, the pose of the last link wrt the base",
                  2);
  P.addOption("-o,--output", Out, "<dir>", "The package directory to write");
  P.addFlag("-O0", O0, "Do not optimize");
  P.addFlag("-O2", O2, "Optimize (default)");
  P.addOption("--trig", Trig, "<libm|batch>", TrigOptionHelp);
  P.addOption("--namespace", Namespace, "<name>", NamespaceOptionHelp);
  P.addOption("--emit-ilk", EmitILK, "<file>",
              "Also write the ILK the package is generated from");
  P.addList("--param", Params, "<name=value>", "Value of a model parameter");
  P.addOption("--params", ParamFile, "<file>",
              "YAML or JSON file of parameter values");
  P.addOption("--joint-limits", JointLimits, "<file>",
              "YAML joint limits (robot-model-tools format) applied to the "
              "model's joints, overriding its own; IK solvers respect them");
  P.addFlag("--build", Build,
            "Configure and build the package in <dir>/build and run its tests");
  P.addList("--cmake-arg", CMakeArgs, "<arg>",
            "Extra argument for configuring the package (with --build)");
  P.addOption("--runtime-dir", RuntimeDir, "<dir>",
              "Directory of ilk-runtimeConfig.cmake (default: this ILK's "
              "runtime)");
  if (int RC = P.parse(Argc, Argv, std::cout, std::cerr))
    return RC < 0 ? 0 : RC;
  auto Fail = [](const std::string &Msg) {
    std::cerr << "ilkc: error: " << Msg << "\n";
    return 1;
  };
  if (Pos.empty())
    return Fail("no robot model given (see --help)");
  if (Out.empty())
    return Fail("no output directory: give -o DIR");
  if (O0 && O2)
    return Fail("-O0 and -O2 are exclusive");
  EigenOptions EO;
  if (!parseTrigMode(Trig, EO))
    return Fail("--trig must be 'libm' or 'batch', not '" + Trig + "'");
  std::string NsErr;
  if (!Namespace.empty() && !parseNamespace(Namespace, EO, NsErr))
    return Fail(NsErr);

  SourceMgr SM;
  DiagEngine Diags(SM);
  ImportOptions Opts;
  Opts.ModelPath = Pos[0];
  Opts.QueryPath = Pos.size() > 1 ? Pos[1] : "";
  Opts.JointLimitsPath = JointLimits;
  std::string Err;
  for (const std::string &A : Params)
    if (!addParamAssignment(A, Opts.Params, Err))
      return Fail(Err);
  if (!ParamFile.empty() && !loadParamFile(ParamFile, Opts.Params, SM, Diags))
    return 1;
  SymbolTable Syms;
  auto M = importRobot(Opts, SM, Diags, Syms);
  if (!M)
    return 1;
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
  if (!EmitILK.empty() &&
      !writeFileAtomically(EmitILK, printModuleToString(*M, SM), Err))
    return Fail(Err);
  FileMap Files;
  EO.Origin = Opts.ModelPath + (Opts.QueryPath.empty() ? "" : " and " + Opts.QueryPath) +
              (O0 ? " at -O0" : " at -O2");
  if (failed(emitEigenPackage(*M, Diags, EO, Files)))
    return 1;
  if (!writeDirectoryAtomically(Out, Files, Err))
    return Fail(Err);
  std::cout << "ilkc: wrote " << Files.size() << " files to " << Out << "\n";
  if (!Build)
    return 0;

  std::string Pkg;
  for (const auto &[Name, Text] : Files)
    if (Name.size() > 15 && Name.compare(Name.size() - 15, 15, "Config.cmake.in") == 0)
      Pkg = Name.substr(0, Name.size() - 15);
  if (RuntimeDir.empty())
    RuntimeDir = ILK_RUNTIME_CMAKE_DIR;
  std::string BuildDir = (std::filesystem::path(Out) / "build").string();
  std::string Cfg = "cmake -S " + quote(Out) + " -B " + quote(BuildDir) +
                    " -DCMAKE_BUILD_TYPE=Release -D" + Pkg + "_BUILD_TESTS=ON";
  if (std::filesystem::exists(RuntimeDir))
    Cfg += " -Dilk-runtime_DIR=" + quote(RuntimeDir);
  for (const std::string &A : CMakeArgs)
    Cfg += " " + quote(A);
  unsigned Jobs = std::max(1u, std::thread::hardware_concurrency());
  std::string Log = BuildDir + "-configure.log";
  if (run(Cfg + " > " + quote(Log) + " 2>&1")) {
    run("cat " + quote(Log));
    return Fail("configuring the package failed");
  }
  if (run("cmake --build " + quote(BuildDir) + " -j " + std::to_string(Jobs)))
    return Fail("building the package failed");
  if (run("ctest --test-dir " + quote(BuildDir) + " --output-on-failure"))
    return Fail("the package's tests failed");
  return 0;
}
