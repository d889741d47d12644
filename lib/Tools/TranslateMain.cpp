//===- TranslateMain.cpp - The body of ilk-translate ----------------------===//
//
//   ilk-translate --import-kindsl MODEL [--query QUERY] [-o OUT.ilk]
//   ilk-translate --import-urdf MODEL.urdf [--query QUERY] [-o OUT.ilk]
//   ilk-translate --import-mjcf MODEL.xml [--query QUERY] [-o OUT.ilk]
//   ilk-translate --emit-eigen MODULE.ilk -o DIR   (--emit-<target>, or
//   ilk-translate --target NAME MODULE.ilk -o DIR   any row of Targets.def)
//   ilk-translate --emit-urdf|--emit-kindsl|--emit-dot MODEL [-o OUT]
//   ilk-translate --emit-dot MODULE.ilk [--function NAME] [-o OUT]
//
// With --split-input-file the query (or, without one, the model) is split at
// lines `// -----` and each chunk is translated on its own; with
// --verify-diagnostics the diagnostics are checked against expected-*
// comments in the inputs instead of printed.
//
//===----------------------------------------------------------------------===//
#include "ilk/Export/ModelExport.h"
#include "ilk/IR/Parser.h"
#include "ilk/IR/Printer.h"
#include "ilk/IR/Verifier.h"
#include "ilk/Parse/Frontend.h"
#include "ilk/Parse/JointLimits.h"
#include "ilk/Parse/Lowering.h"
#include "ilk/Parse/MJCF.h"
#include "ilk/Parse/URDF.h"
#include "ilk/Support/CommandLine.h"
#include "ilk/Support/Format.h"
#include "ilk/Support/OutputFile.h"
#include "ilk/Support/PackageDirectory.h"
#include "ilk/Support/ToolMain.h"
#include "ilk/Target/Targets.h"
#include "ilk/Tools/Drivers.h"

#include "ModelInfo.h"
#include "TargetIR.h"

#include <iostream>

using namespace ilk;

namespace {
struct Options {
  std::vector<std::string> Positional, Params;
  std::string Query, Output, ParamFile, JointLimits, EmitLimits,
      Trig = "batch", FPContract = "off", Namespace, Function, Target,
      Api = "ilk", MaxSize, Frames, MJCFCompat, Wrt;
  /// The --target, or the --emit-<target> given (the flag's spelling).
  const ilk::Target *Emit = nullptr;
  std::string EmitFlag;
  bool ImportKinDSL = false, ImportURDF = false, ImportMJCF = false,
       EmitURDF = false, EmitKinDSL = false, EmitDot = false, Split = false,
       VerifyDiags = false, FloatingBase = false, IncludeOutside = false,
       Info = false;
  MJCFOptions MJCF; ///< --mjcf-compat and --allow-include-outside, checked
};
} // namespace

/// --emit-urdf, --emit-kindsl, --emit-dot: a robot model (KinDSL, or URDF
/// by extension) to text; --emit-dot of an .ilk module draws a function.
static int emitModel(const Options &O) {
  if (O.Positional.empty() && !O.EmitDot)
    return toolError("no input model given (see --help)");
  // --emit-dot reads ILK from stdin ('-' or no input).
  std::string In = O.Positional.empty() ? "-" : O.Positional[0];
  SourceMgr SM;
  DiagEngine Diags(SM);
  std::string Err, Text;
  if (O.EmitDot && (endsWith(In, ".ilk") || In == "-")) {
    auto File = SM.addFile(In, Err);
    if (!File)
      return toolError(Err);
    SymbolTable Syms;
    auto M = parseModule(SM, Diags, Syms, *File);
    if (!M || failed(verifyModule(*M, Diags)))
      return 1;
    const Function *F = nullptr;
    for (const auto &Fn : M->Functions)
      if (O.Function.empty() || M->str(Fn->Name) == O.Function) {
        F = Fn.get();
        break;
      }
    if (!F)
      return toolError(O.Function.empty() ? "the module has no function"
                                          : "no function '" + O.Function + "'");
    Text = writeFunctionDot(*M, *F);
  } else {
    ImportOptions Opts;
    Opts.ModelPath = In;
    Opts.JointLimitsPath = O.JointLimits;
    Opts.FloatingBase = O.FloatingBase;
    Opts.MJCF = O.MJCF;
    for (const std::string &A : O.Params)
      if (!addParamAssignment(A, Opts.Params, Err))
        return toolError(Err);
    if (!O.ParamFile.empty() &&
        !loadParamFile(O.ParamFile, Opts.Params, SM, Diags))
      return 1;
    auto Model = loadRobotModel(Opts, SM, Diags);
    if (!Model)
      return 1;
    unsigned Errors = Diags.getNumErrors();
    std::string Limits;
    Text = O.EmitURDF ? writeURDF(*Model)
           : O.EmitKinDSL
               ? writeKinDSL(*Model, Diags,
                             O.EmitLimits.empty() ? nullptr : &Limits)
               : writeModelDot(*Model);
    if (Diags.getNumErrors() != Errors)
      return 1;
    if (!O.EmitLimits.empty() && !writeOutputFile(O.EmitLimits, Limits, Err))
      return toolError(Err);
  }
  if (!writeOutputFile(O.Output.empty() ? "-" : O.Output, Text, Err))
    return toolError(Err);
  return 0;
}

/// --emit-<target>: ILK module -> package directory.
static int emitPackage(const Options &O) {
  if (O.Output.empty() || O.Output == "-")
    return toolError(O.EmitFlag + " writes a directory: give -o DIR");
  SourceMgr SM;
  DiagEngine Diags(SM);
  std::string Err;
  std::string In = O.Positional.empty() ? "-" : O.Positional[0];
  if (In != "-" && isPathWithin(In, O.Output)) {
    std::cerr << "ilk-translate: error: input '" << In
              << "' is inside the output directory '" << O.Output << "', which "
              << O.EmitFlag << " replaces\n";
    return 1;
  }
  auto File = SM.addFile(In, Err);
  if (!File) {
    return toolError(Err);
  }
  SymbolTable Syms;
  auto M = parseModule(SM, Diags, Syms, *File);
  if (!M || failed(verifyModule(*M, Diags)))
    return 1;
  FileMap Files;
  CodeGenOptions EO;
  if (!parseTrigMode(O.Trig, EO)) {
    std::cerr << "ilk-translate: error: --trig must be 'libm' or 'batch', not '"
              << O.Trig << "'\n";
    return 1;
  }
  if (!parseFPContract(O.FPContract, EO))
    return toolError("--fp-contract must be 'off' or 'fast', not '" +
                     O.FPContract + "'");
  if (!O.Namespace.empty() && !parseNamespace(O.Namespace, EO, Err)) {
    return toolError(Err);
  }
  if (!parseAPI(O.Api, EO))
    return toolError("--api must be 'ilk' or 'kingen', not '" + O.Api + "'");
  if (!O.MaxSize.empty() && !parseMaxFunctionSize(O.MaxSize, EO, Err))
    return toolError(Err);
  // An .ilk module's mc_config members are the constant poses it still has
  // (ilkc --api kingen keeps those of the unoptimized module).
  if (EO.Api == CodeGenOptions::API::KinGen && !O.Emit->KinGenAPI)
    return toolError(
        "--api kingen is the original tool chain's C++ API: it goes with the " +
        listTargetNames([](const Target &T) { return T.KinGenAPI; }) +
        " target");
  EO.Origin = SM.getFileName(*File);
  recordInputs(SM, EO);
  if (failed(prepareModuleFor(*O.Emit, *M, Diags)) ||
      failed(O.Emit->Emit(*M, Diags, EO, Files, nullptr)))
    return 1;
  std::vector<std::string> Notes;
  bool Written = writePackageDirectory(O.Output, Files, Err, &Notes);
  for (const std::string &N : Notes)
    toolNote(N);
  if (!Written) {
    return toolError(Err);
  }
  return 0;
}

int ilk::translateMain(int Argc, char **Argv) {
  Options O;
  ArgParser P("ilk-translate",
              "Translate robot models and queries to ILK, and ILK to code");
  P.addExample("ilk-translate robot.urdf --query query.dtdsl -o robot.ilk",
               "Import a model and a query into ILK (the format inferred)");
  P.addExample("ilk-translate --emit-c99 robot.ilk -o out/robot",
               "The C99 package of an ILK module");
  P.addExample("ilk-translate --emit-dot robot.urdf | dot -Tsvg -o tree.svg",
               "Draw the kinematic tree");
  P.setDoc("Frontend.md");
  P.addPositional(O.Positional, "<input>",
                  "The model to import (without --import-*: URDF, MJCF or "
                  "KinDSL inferred as ilkc does) or the ILK module to emit "
                  "('-' for stdin, also for --emit-dot)",
                  1);
  P.addFlag("--import-kindsl", O.ImportKinDSL,
            "Import a KinDSL robot model (and a query) into ILK");
  P.addFlag("--import-urdf", O.ImportURDF,
            "Import a URDF robot model (and a query) into ILK");
  P.addFlag("--import-mjcf", O.ImportMJCF,
            "Import a MuJoCo MJCF robot model (and a query) into ILK");
  P.addFlag("--emit-urdf", O.EmitURDF,
            "Write a robot model (KinDSL or .urdf) as URDF");
  P.addFlag("--emit-kindsl", O.EmitKinDSL,
            "Write a robot model (.urdf or KinDSL) as KinDSL: joint axes "
            "re-aligned to Z, fixed joints pruned into user frames");
  P.addFlag("--info", O.Info,
            "Describe a robot model (coordinates, joints, limits, links, "
            "chains to each leaf) on stdout");
  P.addFlag("--emit-dot", O.EmitDot,
            "Draw a robot model's kinematic tree, or the dataflow of a "
            "function of an .ilk module (or of ILK on stdin), as Graphviz "
            "DOT");
  P.addOption("--function", O.Function, "<name>",
              "With --emit-dot of an .ilk module: the function to draw "
              "(default: the first)");
  // One --emit-<target> per back end.
  const std::vector<Target> &Targets = getTargets();
  std::unique_ptr<bool[]> EmitTarget(new bool[Targets.size()]());
  for (size_t I = 0; I < Targets.size(); ++I)
    P.addFlag(std::string("--emit-") + Targets[I].Name, EmitTarget[I],
              "Translate an ILK module into a package in directory -o: " +
                  std::string(Targets[I].Description));
  P.addOption("--target", O.Target, "<name>",
              "Translate an ILK module into the package of back end <name> "
              "in directory -o (" +
                  listTargetNames() + ")");
  P.addOption("--trig", O.Trig, "<libm|batch>", TrigOptionHelp);
  P.addOption("--fp-contract", O.FPContract, "<off|fast>",
              FPContractOptionHelp);
  P.addOption("--max-function-size", O.MaxSize, "<n>", MaxFunctionSizeHelp);
  P.addOption("--namespace", O.Namespace, "<name>", NamespaceOptionHelp);
  P.addOption("--api", O.Api, "<ilk|kingen>", APIOptionHelp);
  P.addOption("--query", O.Query, "<query>",
              "The query (.dtdsl language or YAML); without one, the pose of "
              "every link and the Jacobian of every leaf wrt the root "
              "(--frames, --wrt)");
  P.addList("--param", O.Params, "<name=value>",
            "Value of a model parameter (repeatable)");
  P.addOption("--params", O.ParamFile, "<file>",
              "YAML or JSON file of parameter values");
  P.addOption("--emit-limits", O.EmitLimits, "<file>",
              "With --emit-kindsl: write the joint limits, which KinDSL "
              "cannot hold, to <file> (the --joint-limits format)");
  P.addOption("--joint-limits", O.JointLimits, "<file>",
              "YAML joint limits (robot-model-tools format) applied to the "
              "model's joints, overriding its own");
  P.addFlag("--floating-base", O.FloatingBase, FloatingBaseOptionHelp);
  P.addOption("--frames", O.Frames, "<a,b,...>", FramesOptionHelp);
  P.addOption("--wrt", O.Wrt, "<frame>", WrtOptionHelp);
  P.addFlag("--allow-include-outside", O.IncludeOutside,
            AllowIncludeOutsideHelp);
  P.addOption("--mjcf-compat", O.MJCFCompat, "<2.2|current>", MJCFCompatHelp);
  P.addOption("-o,--output", O.Output, "<file>",
              "Output file, '-' for stdout (default); a directory for "
              "--emit-<target>");
  P.addFlag("--split-input-file", O.Split,
            "Translate each '// -----' chunk of the query (or of the model "
            "when there is no query) separately");
  P.addFlag("--verify-diagnostics", O.VerifyDiags,
            "Check diagnostics against expected-* comments in the inputs");
  if (int RC = P.parse(Argc, Argv, std::cout, std::cerr))
    return RC < 0 ? 0 : RC;
  unsigned Translations = O.ImportKinDSL + O.ImportURDF + O.ImportMJCF +
                          O.EmitURDF + O.EmitKinDSL + O.EmitDot + O.Info +
                          !O.Target.empty();
  for (size_t I = 0; I < Targets.size(); ++I)
    if (EmitTarget[I]) {
      ++Translations;
      O.Emit = &Targets[I];
      O.EmitFlag = std::string("--emit-") + Targets[I].Name;
    }
  if (!O.Target.empty()) {
    O.Emit = findTarget(O.Target);
    O.EmitFlag = "--target " + O.Target;
    if (!O.Emit)
      return toolError("unknown target '" + O.Target +
                       "' (targets: " + listTargetNames() + ")");
  }
  // No translation named: a model file is imported, its format inferred as
  // ilkc does (the .ilk modules and stdin need one named).
  bool InferImport = false;
  if (Translations == 0 && !O.Positional.empty() && O.Positional[0] != "-" &&
      !endsWith(O.Positional[0], ".ilk")) {
    InferImport = true;
    Translations = 1;
  }
  if (Translations != 1)
    return toolError("choose one translation: --import-kindsl, --import-urdf, "
                     "--import-mjcf, "
                     "--emit-<target> or --target <name>, --emit-urdf, "
                     "--emit-kindsl, --emit-dot or --info (see --help)");
  O.MJCF.AllowIncludeOutside = O.IncludeOutside;
  std::string CompatErr;
  if (!parseMJCFCompat(O.MJCFCompat, O.MJCF, CompatErr))
    return toolError(CompatErr);
  if (!O.EmitLimits.empty() && !O.EmitKinDSL)
    return toolError("--emit-limits goes with --emit-kindsl");
  if (!O.EmitLimits.empty() &&
      (O.EmitLimits == O.Output ||
       !outputOverwritesInput(O.EmitLimits, {O.Output}).empty()))
    return toolError("--emit-limits and -o name the same file");
  // -o and --emit-limits replace their files: neither may be an input.
  std::vector<std::string> Inputs = O.Positional;
  for (const std::string *F : {&O.Query, &O.ParamFile, &O.JointLimits})
    if (!F->empty())
      Inputs.push_back(*F);
  if (!O.Emit)
    for (const auto &[Out, What] :
         {std::pair{O.Output, "-o"}, {O.EmitLimits, "--emit-limits"}})
      if (!Out.empty())
        if (std::string E = outputOverwritesInput(Out, Inputs, What);
            !E.empty())
          return toolError(E);
  if (O.Emit)
    return emitPackage(O);
  if (O.Info) {
    if (O.Positional.empty())
      return toolError("--info needs a model file");
    ImportOptions Opts;
    Opts.ModelPath = O.Positional[0];
    Opts.JointLimitsPath = O.JointLimits;
    Opts.FloatingBase = O.FloatingBase;
    Opts.MJCF = O.MJCF;
    return printModelInfo(Opts, O.Params, O.ParamFile);
  }
  if (O.EmitURDF || O.EmitKinDSL || O.EmitDot)
    return emitModel(O);
  if (O.Positional.empty())
    return toolError(std::string(O.ImportURDF   ? "--import-urdf"
                                 : O.ImportMJCF ? "--import-mjcf"
                                                : "--import-kindsl") +
                     " needs a model file");
  std::string ModelPath = O.Positional[0];
  std::string Output = O.Output.empty() ? "-" : O.Output;

  SourceMgr SM;
  DiagEngine Diags(SM);
  std::unique_ptr<DiagVerifier> Verifier;
  if (O.VerifyDiags)
    Verifier = std::make_unique<DiagVerifier>(Diags);
  ParamSet Params;
  std::string Err;
  for (const std::string &A : O.Params)
    if (!addParamAssignment(A, Params, Err))
      return toolError(Err);
  if (!O.ParamFile.empty() && !loadParamFile(O.ParamFile, Params, SM, Diags))
    return 1;
  auto ModelFile = SM.addFile(ModelPath, Err);
  if (!ModelFile)
    return toolError(Err);
  if (InferImport) {
    auto F = inferModelFormat(ModelPath, *SM.getText(*ModelFile));
    O.ImportURDF = F == ImportOptions::Format::URDF;
    O.ImportMJCF = F == ImportOptions::Format::MJCF;
  }
  std::optional<uint32_t> QueryFile;
  if (!O.Query.empty()) {
    QueryFile = SM.addFile(O.Query, Err);
    if (!QueryFile)
      return toolError(Err);
  }
  auto Whole = [&](uint32_t F) {
    return std::vector<std::pair<size_t, size_t>>{{0, SM.getText(F)->size()}};
  };
  uint32_t SplitFile = QueryFile ? *QueryFile : *ModelFile;
  auto Chunks =
      O.Split ? splitInputChunks(*SM.getText(SplitFile)) : Whole(SplitFile);
  SymbolTable Syms;
  std::string Out;
  bool Failed = false;
  std::optional<RobotModel> SharedModel;
  auto ParseModel = [&](size_t B, size_t E) {
    std::optional<RobotModel> Model =
        O.ImportURDF   ? parseURDF(SM, Diags, *ModelFile, B, E)
        : O.ImportMJCF ? parseMJCF(SM, Diags, *ModelFile, B, E, O.MJCF)
                       : parseKinDSL(SM, Diags, *ModelFile, Params, B, E);
    if (Model && O.FloatingBase)
      Model->setFloatingBase();
    if (Model && !O.JointLimits.empty() &&
        !applyJointLimits(O.JointLimits, *Model, SM, Diags))
      Model.reset();
    return Model;
  };
  DefaultQueryOptions DefaultQ;
  if ((!O.Frames.empty() || !O.Wrt.empty()) && QueryFile)
    return toolError("--frames and --wrt choose what the query made without "
                     "one holds: they go without --query");
  if (!parseDefaultQueryOptions(O.Frames, O.Wrt, DefaultQ, Err))
    return toolError(Err);
  if ((O.ImportURDF || O.ImportMJCF) && !Params.Values.empty())
    return toolError(std::string(O.ImportURDF ? "URDF" : "MJCF") +
                     " models have no parameters (--param, --params)");
  if (QueryFile) {
    SharedModel = ParseModel(0, std::string::npos);
    if (!SharedModel)
      Chunks.clear(); // nothing to translate the queries against
    Failed = !SharedModel;
  }
  for (auto [B, E] : Chunks) {
    std::optional<RobotModel> Model =
        QueryFile ? SharedModel : ParseModel(B, E);
    if (!Model) {
      Failed = true;
      continue;
    }
    std::optional<Query> Q =
        QueryFile ? parseQuery(SM, Diags, *QueryFile, B, E)
                  : std::optional<Query>(getDefaultQuery(*Model, DefaultQ));
    if (!Q) {
      Failed = true;
      continue;
    }
    auto M = lowerAndVerify(*Model, *Q, Syms, Diags);
    if (!M) {
      Failed = true;
      continue;
    }
    if (!Out.empty())
      Out += "// -----\n";
    Out += printModuleToString(*M, SM);
  }
  if (Verifier)
    Failed = failed(Verifier->finish());
  if (Failed)
    return 1;
  if (!writeOutputFile(Output, Out, Err))
    return toolError(Err);
  return 0;
}
