//===- OptMain.cpp - The body of ilk-opt ----------------------------------===//
//
// Reads ILK, verifies it, runs passes and prints ILK. Output is written only
// when every step succeeded.
//
//===----------------------------------------------------------------------===//
#include "ilk/IR/Parser.h"
#include "ilk/IR/Printer.h"
#include "ilk/IR/Verifier.h"
#include "ilk/Passes/Pass.h"
#include "ilk/Support/CommandLine.h"
#include "ilk/Support/OutputFile.h"
#include "ilk/Support/ToolMain.h"
#include "ilk/Tools/Drivers.h"

#include <iostream>
#include <sstream>

using namespace ilk;

namespace {
struct Options {
  std::vector<std::string> Inputs;
  std::string Output = "-", Passes, PrintLocs = "foreign";
  bool O0 = false, O2 = false, PrintAfterAll = false, Split = false,
       VerifyDiags = false, VerifyEach = true, Stats = false,
       VerifyRoundTrip = false, ListPasses = false;
};
} // namespace

/// Prints \p M, parses the text back and prints it again; the two texts must
/// be equal.
static bool checkRoundTrip(const Module &M, const std::string &Text,
                           const PrintOptions &PO, DiagEngine &Diags) {
  SourceMgr SM2;
  DiagEngine D2(SM2);
  std::ostringstream Errs;
  D2.setOutput(&Errs);
  SymbolTable Syms2;
  uint32_t File = SM2.addBuffer("<round-trip>", Text);
  auto M2 = parseModule(SM2, D2, Syms2, File);
  std::string Again;
  if (M2) {
    PrintOptions PO2 = PO;
    PO2.NativeFile = File;
    // Locations native to the first text were not printed; keep the second
    // print equally silent about the round-trip buffer.
    Again = printModuleToString(*M2, SM2, PO2);
  }
  if (M2 && Again == Text)
    return true;
  auto E = Diags.error(M.Loc);
  E << "printed module does not parse back to itself";
  if (!M2)
    E << ":\n" << Errs.str();
  else {
    std::istringstream A(Text), B(Again);
    std::string LA, LB;
    for (unsigned Line = 1; std::getline(A, LA) || std::getline(B, LB);
         ++Line) {
      if (!std::getline(B, LB))
        LB.clear();
      if (LA != LB) {
        E << " (first difference at printed line " << Line << ":\n  " << LA
          << "\nvs\n  " << LB << ")";
        break;
      }
    }
  }
  return false;
}

int ilk::optMain(int Argc, char **Argv) {
  Options Opt;
  ArgParser P("ilk-opt", "ILK modular optimizer: parse, verify, transform "
                         "and print ILK modules");
  P.addExample("ilk-opt -O2 --stats robot.ilk -o robot.opt.ilk",
               "Optimize a module and count what the passes did");
  P.addExample("ilk-translate robot.urdf | ilk-opt -O2 | ilk-translate "
               "--emit-eigen - -o out/robot",
               "The pipeline ilkc runs, one tool per step");
  P.setDoc("Passes.md");
  P.addPositional(Opt.Inputs, "<input.ilk>",
                  "Input file, '-' for stdin "
                  "(default)",
                  1);
  P.addOption("-o,--output", Opt.Output, "<file>",
              "Output file, '-' for stdout (default); may be the input, "
              "which is replaced only once the output is complete");
  P.addOption("--passes", Opt.Passes, "<a,b,...>",
              "Comma-separated passes to run (see --list-passes)");
  P.addFlag("-O0", Opt.O0, "Run no optimization (default)");
  P.addFlag("-O2", Opt.O2, "Run the optimizing pipeline");
  P.addFlag("--verify-each", Opt.VerifyEach,
            "Verify the module after every pass (default true; "
            "--verify-each=false to disable)");
  P.addFlag("--print-ir-after-all", Opt.PrintAfterAll,
            "Print the module to stderr after every pass");
  P.addFlag("--split-input-file", Opt.Split,
            "Process the chunks separated by '// -----' independently");
  P.addFlag("--verify-diagnostics", Opt.VerifyDiags,
            "Check emitted diagnostics against expected-error/warning/note "
            "comments");
  P.addFlag("--stats", Opt.Stats,
            "Print per-function op counts to stderr after the passes");
  P.addOption("--print-locs", Opt.PrintLocs, "none|foreign|all",
              "Which op locations to print (default foreign: those not in "
              "the input file)");
  P.addFlag("--verify-roundtrip", Opt.VerifyRoundTrip,
            "Check that the printed output parses back to the same text");
  P.addFlag("--list-passes", Opt.ListPasses, "List passes and pipelines");
  if (int RC = P.parse(Argc, Argv, std::cout, std::cerr))
    return RC < 0 ? 0 : RC;

  if (Opt.ListPasses) {
    for (const PassInfo &I : getRegisteredPasses())
      std::cout << (I.IsPipeline ? "-" : "") << I.Flag << "\t" << I.Description
                << "\n";
    return 0;
  }
  PrintOptions PO;
  if (Opt.PrintLocs == "none")
    PO.PrintLocs = PrintOptions::Locs::None;
  else if (Opt.PrintLocs == "all")
    PO.PrintLocs = PrintOptions::Locs::All;
  else if (Opt.PrintLocs != "foreign") {
    std::cerr << "ilk-opt: error: --print-locs takes none, foreign or all\n";
    return 1;
  }
  if (Opt.O0 && Opt.O2) {
    std::cerr << "ilk-opt: error: -O0 and -O2 are exclusive\n";
    return 1;
  }
  std::string Input = Opt.Inputs.empty() ? "-" : Opt.Inputs[0];

  SourceMgr SM;
  DiagEngine Diags(SM);
  std::string Err;
  auto File = SM.addFile(Input, Err);
  if (!File) {
    return toolError(Err);
  }
  PO.NativeFile = *File;
  std::unique_ptr<DiagVerifier> Verifier;
  if (Opt.VerifyDiags)
    Verifier = std::make_unique<DiagVerifier>(Diags);

  const std::string &Text = *SM.getText(*File);
  std::vector<std::pair<size_t, size_t>> Chunks =
      Opt.Split ? splitInputChunks(Text)
                : std::vector<std::pair<size_t, size_t>>{{0, Text.size()}};
  SymbolTable Syms;
  std::string Out;
  bool Failed = false;
  for (size_t C = 0; C < Chunks.size(); ++C) {
    unsigned ErrorsBefore = Diags.getNumErrors();
    auto M =
        parseModule(SM, Diags, Syms, *File, Chunks[C].first, Chunks[C].second);
    // The printer must reproduce what was parsed, valid or not.
    if (M && Opt.VerifyRoundTrip &&
        !checkRoundTrip(*M, printModuleToString(*M, SM, PO), PO, Diags)) {
      Failed = true;
      continue;
    }
    if (!M || failed(verifyModule(*M, Diags))) {
      Failed = true;
      continue;
    }
    PassManager PM;
    PM.setVerifyEach(Opt.VerifyEach);
    if (Opt.PrintAfterAll)
      PM.setPrintAfterAll(&std::cerr, PO);
    if (Opt.O2)
      PM.add("O2");
    if (!Opt.Passes.empty() && !PM.addPipeline(Opt.Passes, Err)) {
      return toolError(Err);
    }
    if (failed(PM.run(*M, Diags)) || Diags.getNumErrors() != ErrorsBefore) {
      Failed = true;
      continue;
    }
    if (Opt.Stats)
      for (const auto &F : M->Functions)
        std::cerr << formatStats(*M, *F) << "\n";
    std::string Printed = printModuleToString(*M, SM, PO);
    if (Opt.VerifyRoundTrip && !checkRoundTrip(*M, Printed, PO, Diags)) {
      Failed = true;
      continue;
    }
    if (!Out.empty())
      Out += "// -----\n";
    Out += Printed;
  }
  if (Verifier)
    Failed = failed(Verifier->finish());
  if (Failed)
    return 1;
  if (!writeOutputFile(Opt.Output, Out, Err)) {
    return toolError(Err);
  }
  return 0;
}
