//===- ilk-translate.cpp - Translations into and out of ILK ---------------===//
//
//   ilk-translate --import-kindsl MODEL [--query QUERY] [-o OUT.ilk]
//
//===----------------------------------------------------------------------===//
#include "ilk/IR/Printer.h"
#include "ilk/Parse/Frontend.h"
#include "ilk/Support/CommandLine.h"

#include <iostream>

using namespace ilk;

int main(int Argc, char **Argv) {
  std::vector<std::string> Positional, Params;
  std::string ImportKinDSL, Query, Output = "-", ParamFile;
  ArgParser P("ilk-translate",
              "Translate robot models and queries to ILK, and ILK to code");
  P.addPositional(Positional, "", "", 0);
  P.addOption("--import-kindsl", ImportKinDSL, "<model.kindsl>",
              "Import a KinDSL robot model ('-' for stdin)");
  P.addOption("--query", Query, "<query>",
              "The query (.dtdsl language or YAML); without one, the pose of "
              "the last link wrt the base");
  P.addList("--param", Params, "<name=value>",
            "Value of a model parameter (repeatable)");
  P.addOption("--params", ParamFile, "<file>",
              "YAML or JSON file of parameter values");
  P.addOption("-o,--output", Output, "<file>",
              "Output file, '-' for stdout (default)");
  if (int RC = P.parse(Argc, Argv, std::cout, std::cerr))
    return RC < 0 ? 0 : RC;
  auto Fail = [](const std::string &Msg) {
    std::cerr << "ilk-translate: error: " << Msg << "\n";
    return 1;
  };
  if (ImportKinDSL.empty())
    return Fail("nothing to do: give --import-kindsl MODEL (see --help)");
  if (!Positional.empty())
    return Fail("unexpected argument '" + Positional[0] + "'");

  SourceMgr SM;
  DiagEngine Diags(SM);
  ImportOptions Opts;
  Opts.ModelPath = ImportKinDSL;
  Opts.ModelFormat = ImportOptions::Format::KinDSL;
  Opts.QueryPath = Query;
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
  if (!writeFileAtomically(Output, printModuleToString(*M, SM), Err))
    return Fail(Err);
  return 0;
}
