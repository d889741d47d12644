//===- CommandLine.h - A small command-line option parser -------*- C++ -*-===//
//
// Enough of llvm::cl for thin tool drivers: flags, options with values
// (`--name=v`, `--name v`, `-o v`), repeatable options, positional arguments
// and a generated --help.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_SUPPORT_COMMANDLINE_H
#define ILK_SUPPORT_COMMANDLINE_H

#include <iosfwd>
#include <string>
#include <vector>

namespace ilk {

class ArgParser {
public:
  ArgParser(std::string Tool, std::string Overview);

  /// A boolean flag. Also accepts `--name=true|false`.
  void addFlag(const std::string &Names, bool &Target, const std::string &Help);
  /// An option taking one value. \p Names is "-o,--output" style.
  void addOption(const std::string &Names, std::string &Target,
                 const std::string &Meta, const std::string &Help);
  /// An option that may be repeated; values accumulate.
  void addList(const std::string &Names, std::vector<std::string> &Target,
               const std::string &Meta, const std::string &Help);
  /// Positional arguments (at most \p Max, 0 = unlimited).
  void addPositional(std::vector<std::string> &Target, const std::string &Meta,
                     const std::string &Help, unsigned Max);

  /// An example command line for --help, with what it does.
  void addExample(const std::string &Command, const std::string &What);
  /// The document --help points to, e.g. "CodeGen.md" (in docs/ of the
  /// source tree, share/doc/ilk of an install).
  void setDoc(const std::string &Doc) { this->Doc = Doc; }

  /// Parses argv. Returns 0 to continue, or the exit code to return now
  /// (0 after --help/--version, 1 after a usage error, reported on \p Err).
  int parse(int Argc, char **Argv, std::ostream &Out, std::ostream &Err);

  void printHelp(std::ostream &OS) const;

private:
  enum class Kind { Flag, Option, List };
  struct Opt {
    std::vector<std::string> Names;
    Kind K;
    bool *FlagTarget = nullptr;
    std::string *StrTarget = nullptr;
    std::vector<std::string> *ListTarget = nullptr;
    std::string Meta, Help;
  };
  const Opt *find(const std::string &Name) const;

  std::string Tool, Overview;
  std::vector<Opt> Opts;
  std::vector<std::string> *Positional = nullptr;
  std::string PosMeta, PosHelp;
  std::vector<std::pair<std::string, std::string>> Examples;
  std::string Doc;
  unsigned PosMax = 0;
};

/// The project version string printed by --version.
const char *getILKVersion();
/// The commit the tools were built from ("unknown" outside git).
const char *getILKRevision();

} // namespace ilk

#endif // ILK_SUPPORT_COMMANDLINE_H
