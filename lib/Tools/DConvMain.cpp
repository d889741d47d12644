//===- DConvMain.cpp - The body of ilk-dconv ------------------------------===//
//
// Reads dproto models and ASN.1 modules, checks them, and writes conversion
// code between two dprotos, the asn1scc-style data view header, or a listing.
// Output is written only when every step succeeded.
//
//===----------------------------------------------------------------------===//
#include "ilk/DConv/ASN1.h"
#include "ilk/DConv/Conversion.h"
#include "ilk/DConv/DProto.h"
#include "ilk/DConv/DataView.h"
#include "ilk/IR/Parser.h"
#include "ilk/Support/CommandLine.h"
#include "ilk/Support/OutputFile.h"
#include "ilk/Support/ToolMain.h"
#include "ilk/Tools/Drivers.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

using namespace ilk;
using namespace ilk::dconv;

namespace {
struct Options {
  std::vector<std::string> DProtos, ASN1s, Includes, Roots, Positional;
  std::string From, To, Lang = "c99", Output = "-", SrcExpr = "src",
                        DstExpr = "dst", DataViewHeader = "dataview-uniq.h";
  bool Statements = false, EmitDataView = false, List = false,
       PrintASN1 = false, Check = false, Split = false, VerifyDiags = false;
};
} // namespace

/// Every dproto with its semantic, coord and DDR, and the dprotos it
/// converts to; \p Count gets the number of conversions listed.
static std::string listModel(const Model &M, Generator &G,
                             size_t *Count = nullptr) {
  std::string Out;
  size_t N = 0;
  for (const DProto &D : M.getDProtos()) {
    Out += D.Name + ": " + D.Semantic;
    if (!D.Composite)
      Out += ", coord " + D.Coord + ", algebraic " + D.AlgebraicName;
    Out += ", " + G.describeDDR(D) + "\n  converts to:";
    std::vector<std::string> To;
    if (D.Composite) {
      for (const DProto &E : M.getDProtos())
        if (&E != &D && E.Composite && E.Semantic == D.Semantic &&
            G.canConvert(D, E))
          To.push_back(E.Name);
    } else if (G.canConvert(D, D)) {
      for (const DProto *E : G.getReachable(D))
        To.push_back(E->Name);
    }
    std::sort(To.begin(), To.end());
    for (const std::string &Name : To)
      Out += " " + Name;
    Out += To.empty() ? " (none)\n" : "\n";
    N += To.size();
  }
  if (Count)
    *Count = N;
  return Out;
}

int ilk::dconvMain(int Argc, char **Argv) {
  Options Opt;
  ArgParser P("ilk-dconv",
              "Conversion code between data representations of the same "
              "meaning, from dproto models (docs/DConv.md)");
  P.addExample("ilk-dconv --dproto types.dproto --asn1 asn/ --list",
               "What converts to what");
  P.addExample("ilk-dconv --dproto types.dproto --asn1 asn/ --from rot_m_t "
               "--to asn1SccWrappers_Quaterniond --lang c++ -o conv.cpp",
               "The conversion function between two representations");
  P.setDoc("DConv.md");
  P.addList("--dproto", Opt.DProtos, "<file.dproto>",
            "A dproto model ('-' for stdin); repeat for several files");
  P.addList("--asn1", Opt.ASN1s, "<file.asn|dir>",
            "An ASN.1 module file for the ASN1 DDRs, or a directory of "
            "them (its *.asn files); repeat for several");
  P.addOption("--from", Opt.From, "<dproto>", "The source dproto");
  P.addOption("--to", Opt.To, "<dproto>", "The destination dproto");
  P.addOption("--lang", Opt.Lang, "c99|c++",
              "Language of the generated code (default c99)");
  P.addOption("-o,--output", Opt.Output, "<file>",
              "Output file, '-' for stdout (default)");
  P.addFlag("--statements", Opt.Statements,
            "Write a statement list on --src-expr/--dst-expr instead of a "
            "function conv_<from>_to_<to>(src, dst)");
  P.addOption("--src-expr", Opt.SrcExpr, "<expr>",
              "With --statements: the source object (default src)");
  P.addOption("--dst-expr", Opt.DstExpr, "<expr>",
              "With --statements: the destination object (default dst)");
  P.addOption("--dataview-header", Opt.DataViewHeader, "<name>",
              "Header the function includes for ASN.1 types (default "
              "dataview-uniq.h, TASTE's)");
  P.addList("--include", Opt.Includes, "<header>",
            "Another header for the function to include (e.g. the types of "
            "composites); repeatable");
  P.addFlag("--emit-dataview", Opt.EmitDataView,
            "Write the asn1scc-style C declarations of the --asn1 types");
  P.addList("--dataview-type", Opt.Roots, "<Module.Type>",
            "With --emit-dataview: only this type and what it uses "
            "(repeatable; default: the ASN1 DDRs of the --dproto models, or "
            "every type without --dproto)");
  P.addFlag("--list", Opt.List,
            "List every dproto with its semantic, coord, DDR and the dprotos "
            "it converts to");
  P.addFlag("--print-asn1", Opt.PrintASN1,
            "Print the types and fields read from the --asn1 files");
  P.addFlag("--check", Opt.Check, "Only read and check the inputs");
  P.addFlag("--split-input-file", Opt.Split,
            "With --check: check the chunks of the --dproto file separated "
            "by '// -----' as separate models");
  P.addFlag("--verify-diagnostics", Opt.VerifyDiags,
            "Check emitted diagnostics against expected-error/warning/note "
            "comments");
  P.addPositional(Opt.Positional, "", "", 0);
  if (int RC = P.parse(Argc, Argv, std::cout, std::cerr))
    return RC < 0 ? 0 : RC;
  if (!Opt.Positional.empty())
    return toolError("unexpected argument '" + Opt.Positional[0] +
                     "' (inputs are given with --dproto and --asn1)");
  if (Opt.Lang != "c99" && Opt.Lang != "c++")
    return toolError("--lang must be c99 or c++, not '" + Opt.Lang + "'");
  int Modes = int(Opt.EmitDataView) + int(Opt.List) + int(Opt.PrintASN1) +
              int(!Opt.From.empty() || !Opt.To.empty()) + int(Opt.Check);
  if (Modes != 1)
    return toolError("give one of --from/--to, --emit-dataview, --list, "
                     "--print-asn1 or --check (see --help)");
  if ((!Opt.From.empty() || !Opt.To.empty()) &&
      (Opt.From.empty() || Opt.To.empty()))
    return toolError("a conversion needs both --from and --to");
  // These strings are written into the code: no line breaks, and header
  // names that stay inside their quotes.
  for (const std::string *V : {&Opt.SrcExpr, &Opt.DstExpr})
    if (V->empty() || V->find_first_of("\n\r") != std::string::npos)
      return toolError("--src-expr and --dst-expr need a one-line C "
                       "expression");
  std::vector<std::string> Headers = Opt.Includes;
  Headers.push_back(Opt.DataViewHeader);
  for (const std::string &H : Headers)
    if (H.empty() || H.find_first_of("\"\n\r\\") != std::string::npos)
      return toolError("header name '" + H +
                       "' cannot be written in #include \"...\"");
  if (!Opt.Statements && (Opt.SrcExpr != "src" || Opt.DstExpr != "dst"))
    return toolError("--src-expr and --dst-expr are for --statements");
  if ((Opt.List || !Opt.From.empty()) && Opt.DProtos.empty())
    return toolError("no dproto model given (--dproto)");
  if ((Opt.EmitDataView || Opt.PrintASN1) && Opt.ASN1s.empty())
    return toolError("no ASN.1 file given (--asn1)");

  SourceMgr SM;
  DiagEngine Diags(SM);
  std::string Err;
  asn1::Schema Schema;
  bool OK = true;
  std::vector<std::string> ASN1Files;
  if (!asn1::collectASN1Files(Opt.ASN1s, ASN1Files, Err))
    return toolError(Err);
  // The output replaces its file atomically: it must not be an input (a
  // --dproto file, or an ASN.1 module given or found in a --asn1 directory).
  std::vector<std::string> Inputs = Opt.DProtos;
  Inputs.insert(Inputs.end(), ASN1Files.begin(), ASN1Files.end());
  if (std::string E = outputOverwritesInput(Opt.Output, Inputs); !E.empty())
    return toolError(E);
  for (const std::string &F : ASN1Files) {
    auto File = SM.addFile(F, Err);
    if (!File)
      return toolError(Err);
    OK &= succeeded(Schema.parseFile(SM, Diags, *File));
  }
  if ((Opt.Split || Opt.VerifyDiags) && (!Opt.Check || Opt.DProtos.size() != 1))
    return toolError("--split-input-file and --verify-diagnostics need "
                     "--check and one --dproto file");
  std::unique_ptr<DiagVerifier> Verifier;
  if (Opt.VerifyDiags)
    Verifier = std::make_unique<DiagVerifier>(Diags);
  if (Opt.Split || Opt.VerifyDiags) {
    auto File = SM.addFile(Opt.DProtos[0], Err);
    if (!File)
      return toolError(Err);
    const std::string &Text = *SM.getText(*File);
    auto Chunks =
        Opt.Split ? splitInputChunks(Text)
                  : std::vector<std::pair<size_t, size_t>>{{0, Text.size()}};
    for (auto [B, E] : Chunks) {
      Model Chunk;
      if (succeeded(Chunk.parseFile(SM, Diags, *File, B, E)))
        (void)Chunk.check(Diags);
    }
    if (Verifier)
      return failed(Verifier->finish()) ? 1 : 0;
    return Diags.getNumErrors() ? 1 : 0;
  }
  Model M;
  for (const std::string &F : Opt.DProtos) {
    auto File = SM.addFile(F, Err);
    if (!File)
      return toolError(Err);
    OK &= succeeded(M.parseFile(SM, Diags, *File));
  }
  if (!OK || failed(M.check(Diags)))
    return 1;
  // Types nothing uses may stay unresolved (TASTE's own Base-Pose names an
  // undefined type); --check and --emit-dataview of everything report them.
  if ((Opt.Check ||
       (Opt.EmitDataView && Opt.Roots.empty() && Opt.DProtos.empty())) &&
      failed(Schema.check(Diags)))
    return 1;

  std::string Out;
  Generator G(M, Opt.ASN1s.empty() ? nullptr : &Schema, Diags,
              Opt.Lang == "c99" ? dconv::Lang::C99 : dconv::Lang::Cxx);
  if (Opt.PrintASN1) {
    Out = asn1::printSchemaSummary(Schema);
  } else if (Opt.List) {
    size_t Listed = 0, All = 0;
    Out = listModel(M, G, &Listed);
    // C99 cannot use Eigen types: say what C++ would list besides.
    if (Opt.Lang == "c99") {
      Generator Cxx(M, Opt.ASN1s.empty() ? nullptr : &Schema, Diags,
                    dconv::Lang::Cxx);
      listModel(M, Cxx, &All);
      if (All > Listed)
        toolNote(std::to_string(All - Listed) +
                 " more conversions go through Eigen types, which only C++ "
                 "code can use; --lang c++ lists them");
    }
  } else if (Opt.EmitDataView) {
    std::vector<std::string> Roots = Opt.Roots;
    if (Roots.empty())
      for (const DProto &D : M.getDProtos())
        if (const DDR *R = M.getDDROf(D); R && R->MMID == "ASN1") {
          std::string Id;
          for (char C : R->Id)
            if (!std::isspace(static_cast<unsigned char>(C)))
              Id += C;
          if (std::find(Roots.begin(), Roots.end(), Id) == Roots.end())
            Roots.push_back(Id);
        }
    if (failed(asn1::writeDataView(Schema, Roots, Diags, Out)))
      return 1;
  } else if (!Opt.Check) {
    ConvOptions CO;
    CO.L = Opt.Lang == "c99" ? dconv::Lang::C99 : dconv::Lang::Cxx;
    CO.Statements = Opt.Statements;
    CO.SrcExpr = Opt.SrcExpr;
    CO.DstExpr = Opt.DstExpr;
    CO.DataViewHeader = Opt.DataViewHeader;
    CO.Includes = Opt.Includes;
    for (const std::string &Name : {Opt.From, Opt.To})
      if (!M.findDProto(Name))
        return toolError("no dproto '" + Name + "' in the --dproto files");
    if (failed(G.generate(Opt.From, Opt.To, CO, Out)))
      return 1;
  }
  if (Diags.getNumErrors())
    return 1;
  if (Opt.Check)
    return 0;
  if (!writeOutputFile(Opt.Output, Out, Err))
    return toolError(Err);
  return 0;
}
