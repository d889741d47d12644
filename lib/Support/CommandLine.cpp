//===- CommandLine.cpp - A small command-line option parser ---------------===//
#include "ilk/Support/CommandLine.h"
#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/Format.h"

#include <algorithm>
#include <ostream>

using namespace ilk;

ArgParser::ArgParser(std::string Tool, std::string Overview)
    : Tool(std::move(Tool)), Overview(std::move(Overview)) {}

static std::vector<std::string> splitNames(const std::string &Names) {
  return splitString(Names, ',');
}

void ArgParser::addFlag(const std::string &Names, bool &Target,
                        const std::string &Help) {
  Opt O;
  O.Names = splitNames(Names);
  O.K = Kind::Flag;
  O.FlagTarget = &Target;
  O.Help = Help;
  Opts.push_back(O);
}

void ArgParser::addOption(const std::string &Names, std::string &Target,
                          const std::string &Meta, const std::string &Help) {
  Opt O;
  O.Names = splitNames(Names);
  O.K = Kind::Option;
  O.StrTarget = &Target;
  O.Meta = Meta;
  O.Help = Help;
  Opts.push_back(O);
}

void ArgParser::addList(const std::string &Names,
                        std::vector<std::string> &Target,
                        const std::string &Meta, const std::string &Help) {
  Opt O;
  O.Names = splitNames(Names);
  O.K = Kind::List;
  O.ListTarget = &Target;
  O.Meta = Meta;
  O.Help = Help;
  Opts.push_back(O);
}

void ArgParser::addPositional(std::vector<std::string> &Target,
                              const std::string &Meta, const std::string &Help,
                              unsigned Max) {
  Positional = &Target;
  PosMeta = Meta;
  PosHelp = Help;
  PosMax = Max;
}

const ArgParser::Opt *ArgParser::find(const std::string &Name) const {
  for (const Opt &O : Opts)
    if (std::find(O.Names.begin(), O.Names.end(), Name) != O.Names.end())
      return &O;
  return nullptr;
}

int ArgParser::parse(int Argc, char **Argv, std::ostream &Out,
                     std::ostream &Err) {
  bool OnlyPositional = false;
  for (int I = 1; I < Argc; ++I) {
    std::string A = Argv[I];
    if (OnlyPositional || A == "-" || A.size() < 2 || A[0] != '-') {
      if (!Positional || (PosMax && Positional->size() >= PosMax)) {
        Err << Tool << ": error: unexpected argument '" << A
            << "' (see --help)\n";
        return 1;
      }
      Positional->push_back(A);
      continue;
    }
    if (A == "--") {
      OnlyPositional = true;
      continue;
    }
    if (A == "--help" || A == "-h") {
      printHelp(Out);
      return -1;
    }
    if (A == "--version") {
      Out << Tool << " (ILK) " << getILKVersion() << " (commit "
          << getILKRevision() << ")\n";
      return -1;
    }
    std::string Name = A, Value;
    bool HasValue = false;
    size_t Eq = A.find('=');
    if (Eq != std::string::npos && A.compare(0, 2, "--") == 0) {
      Name = A.substr(0, Eq);
      Value = A.substr(Eq + 1);
      HasValue = true;
    }
    if (Name == "--error-limit") {
      if (!HasValue && I + 1 < Argc) {
        Value = Argv[++I];
        HasValue = true;
      }
      auto N = parseInt(Value);
      if (!HasValue || !N || *N < 0 || *N > 1000000000) {
        Err << Tool << ": error: option '--error-limit' needs a count (0 for "
            << "no limit), not '" << Value << "'\n";
        return 1;
      }
      DiagEngine::setDefaultErrorLimit(unsigned(*N));
      continue;
    }
    const Opt *O = find(Name);
    if (!O) {
      std::vector<std::string> All;
      for (const Opt &Op : Opts)
        for (const std::string &N : Op.Names)
          All.push_back(N);
      All.insert(All.end(), {"--help", "--version", "--error-limit"});
      Err << Tool << ": error: unknown option '" << Name << "'";
      std::string Near = closestMatch(Name, All);
      if (!Near.empty())
        Err << "; did you mean '" << Near << "'?";
      Err << " (see --help)\n";
      return 1;
    }
    if (O->K == Kind::Flag) {
      if (!HasValue || Value == "true" || Value == "1") {
        *O->FlagTarget = true;
      } else if (Value == "false" || Value == "0") {
        *O->FlagTarget = false;
      } else {
        Err << Tool << ": error: option '" << Name
            << "' takes true or false, not '" << Value << "'\n";
        return 1;
      }
      continue;
    }
    if (!HasValue) {
      if (I + 1 >= Argc) {
        Err << Tool << ": error: option '" << Name << "' needs a value\n";
        return 1;
      }
      Value = Argv[++I];
    }
    if (O->K == Kind::Option)
      *O->StrTarget = Value;
    else
      O->ListTarget->push_back(Value);
  }
  return 0;
}

void ArgParser::printHelp(std::ostream &OS) const {
  OS << "OVERVIEW: " << Overview << "\n\nUSAGE: " << Tool << " [options]";
  if (Positional)
    OS << " " << PosMeta;
  OS << "\n\n";
  if (Positional && !PosHelp.empty())
    OS << "  " << PosMeta << "\n      " << PosHelp << "\n\n";
  OS << "OPTIONS:\n";
  for (const Opt &O : Opts) {
    std::string Head = "  ";
    for (size_t I = 0; I < O.Names.size(); ++I) {
      if (I)
        Head += ", ";
      Head += O.Names[I];
    }
    if (O.K != Kind::Flag)
      Head += " " + O.Meta;
    OS << Head << "\n      " << O.Help << "\n";
  }
  OS << "  --error-limit <n>\n      Stop showing errors after n of them "
        "(default "
     << DiagEngine::DefaultErrorLimit << "; 0: show all)\n"
     << "  -h, --help\n      Print this help and exit\n"
     << "  --version\n      Print the version and the commit and exit\n";
  if (!Examples.empty()) {
    OS << "\nEXAMPLES:\n";
    for (const auto &[Cmd, What] : Examples)
      OS << "  " << Cmd << "\n      " << What << "\n";
  }
  if (!Doc.empty())
    OS << "\nSee docs/" << Doc << " (installed: share/doc/ilk/" << Doc
       << "); docs/GettingStarted.md walks a model to a program.\n";
}

void ArgParser::addExample(const std::string &Command,
                           const std::string &What) {
  Examples.push_back({Command, What});
}
