//===- TasteConfig.cpp - The config.yml of a TASTE function block ---------===//
#include "ilk/Taste/TasteConfig.h"
#include "ilk/Parse/YAMLText.h"
#include "ilk/Support/Format.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>

using namespace ilk;

bool ilk::isTasteInterfaceType(const std::string &Name) {
  return Name == "nonsporadic" || Name == "protected" || Name == "unprotected";
}

namespace {
class ConfigReader {
public:
  ConfigReader(uint32_t File, DiagEngine &Diags, TasteConfig &C)
      : File(File), Diags(Diags), C(C) {}
  bool run(const YAML::Node &Root);

private:
  Location at(const YAML::Node &N) const {
    return Location{File, uint32_t(N.Mark().line + 1),
                    uint32_t(N.Mark().column + 1)};
  }
  bool fail(const YAML::Node &N, const std::string &Msg) {
    Diags.error(at(N)) << Msg;
    return false;
  }
  bool string(const YAML::Node &N, const std::string &Key,
              TasteConfig::Field &Out);
  bool identifier(const YAML::Node &N, const std::string &Key,
                  TasteConfig::Field &Out);
  bool functions(const YAML::Node &N);

  uint32_t File;
  DiagEngine &Diags;
  TasteConfig &C;
};
} // namespace

static bool isCIdentifier(const std::string &S) {
  if (S.empty() || !(std::isalpha((unsigned char)S[0]) || S[0] == '_'))
    return false;
  return std::all_of(S.begin(), S.end(), [](char Ch) {
    return std::isalnum((unsigned char)Ch) || Ch == '_';
  });
}

bool ConfigReader::string(const YAML::Node &N, const std::string &Key,
                          TasteConfig::Field &Out) {
  if (!N.IsScalar())
    return fail(N, "'" + Key + "' must be a string");
  Out.Value = N.Scalar();
  Out.Loc = at(N);
  Out.Given = true;
  return true;
}

bool ConfigReader::identifier(const YAML::Node &N, const std::string &Key,
                              TasteConfig::Field &Out) {
  if (!string(N, Key, Out))
    return false;
  if (!isCIdentifier(Out.Value))
    return fail(N, "'" + Key +
                       "' must be a C identifier (letters, digits "
                       "and '_', not starting with a digit), not '" +
                       Out.Value + "'");
  if (Key == "block_name") {
    // Its names go into file scope and the macro namespace: not the
    // reserved ones, nor ILK's or asn1scc's.
    std::string Lower;
    for (char Ch : Out.Value)
      Lower += char(std::tolower((unsigned char)Ch));
    if (Out.Value[0] == '_' || Lower.rfind("ilk_", 0) == 0 ||
        Lower.rfind("asn1scc", 0) == 0)
      return fail(N, "'block_name' must not start with '_', 'ilk_' or "
                     "'asn1Scc' (names of C, ILK and asn1scc), not '" +
                         Out.Value + "'");
    // taste/<block>.h stands first on the include path: it must not hide
    // a header the bridge, the solvers or a TASTE data view include.
    static const char *const Headers[] = {
        "assert",   "complex",   "ctype",   "errno",  "fenv",   "float",
        "inttypes", "iso646",    "limits",  "locale", "math",   "setjmp",
        "signal",   "stdarg",    "stdbool", "stddef", "stdint", "stdio",
        "stdlib",   "string",    "tgmath",  "time",   "wchar",  "wctype",
        "asn1crt",  "robot-defs"};
    for (const char *H : Headers)
      if (Lower == H)
        return fail(N, "'block_name' '" + Out.Value + "' would write " +
                           Out.Value + ".h, which hides <" + H +
                           ".h> from the block's build");
  }
  return true;
}

bool ConfigReader::functions(const YAML::Node &N) {
  if (!N.IsSequence() || N.size() == 0)
    return fail(N, "'solver_functions' must be a non-empty list of "
                   "'- function_name: <solver>' entries");
  bool Ok = true;
  for (const YAML::Node &E : N) {
    if (!E.IsMap()) {
      Ok = fail(E, "an entry of 'solver_functions' must be a mapping "
                   "'function_name: <solver>'");
      continue;
    }
    // (A default YAML::Node is defined: presence needs its own flag.)
    YAML::Node Name;
    bool Found = false;
    for (const auto &KV : E) {
      std::string K = KV.first.IsScalar() ? KV.first.Scalar() : "";
      if (K == "function_name") {
        if (Found) {
          Ok = fail(KV.first, "'function_name' is given twice in one entry");
          continue;
        }
        Name.reset(KV.second);
        Found = true;
        if (Name.IsNull())
          Ok = fail(KV.first, "'function_name' has no value");
        continue;
      }
      std::string Msg = "unknown key '" + K + "' in a solver_functions entry";
      std::string Near = closestMatch(K, {"function_name"});
      Ok = fail(KV.first,
                Near.empty() ? Msg : Msg + "; did you mean '" + Near + "'?");
    }
    if (!Found) {
      Ok = fail(E, "missing 'function_name' in a solver_functions entry");
      continue;
    }
    if (Name.IsNull())
      continue;
    TasteConfig::Field F;
    if (!identifier(Name, "function_name", F)) {
      Ok = false;
      continue;
    }
    auto Dup = std::find_if(
        C.Functions.begin(), C.Functions.end(),
        [&](const TasteConfig::Field &G) { return G.Value == F.Value; });
    if (Dup != C.Functions.end()) {
      Ok = fail(Name, "solver '" + F.Value + "' is listed twice");
      Diags.note(Dup->Loc) << "first listed here";
      continue;
    }
    C.Functions.push_back(F);
  }
  return Ok;
}

bool ConfigReader::run(const YAML::Node &Root) {
  C.FileStart = Location{File, 1, 1};
  if (!Root.IsMap())
    return fail(Root, "a TASTE config is a mapping with block_name, "
                      "robot_name, solver_functions, interface_type, ...");
  static const std::vector<std::string> Keys = {
      "block_name",          "robot_name",
      "solver_filename",     "solver_functions",
      "output_directory",    "interface_type",
      "solver_library_name", "solver_library_location",
      "bridge_library_name", "model_constants"};
  bool Ok = true;
  std::vector<std::string> Seen;
  for (const auto &KV : Root) {
    if (!KV.first.IsScalar()) {
      Ok = fail(KV.first, "a key of a TASTE config must be a name");
      continue;
    }
    std::string K = KV.first.Scalar();
    if (std::find(Keys.begin(), Keys.end(), K) == Keys.end()) {
      std::string Msg = "unknown key '" + K + "' in a TASTE config";
      std::string Near = closestMatch(K, Keys);
      Ok = fail(KV.first,
                Near.empty() ? Msg : Msg + "; did you mean '" + Near + "'?");
      continue;
    }
    if (std::find(Seen.begin(), Seen.end(), K) != Seen.end()) {
      Ok = fail(KV.first, "'" + K + "' is given twice");
      continue;
    }
    Seen.push_back(K);
    const YAML::Node &V = KV.second;
    // An empty value has no position of its own (yaml-cpp marks it where
    // the next token starts): report it at its key.
    if (V.IsNull()) {
      Ok = fail(KV.first, "'" + K + "' has no value");
      continue;
    }
    if (K == "block_name")
      Ok &= identifier(V, K, C.BlockName);
    else if (K == "robot_name")
      Ok &= string(V, K, C.RobotName);
    else if (K == "solver_filename")
      Ok &= string(V, K, C.SolverFilename);
    else if (K == "solver_functions")
      Ok &= functions(V);
    else if (K == "output_directory")
      Ok &= string(V, K, C.OutputDirectory);
    else if (K == "interface_type") {
      if (!string(V, K, C.InterfaceType)) {
        Ok = false;
      } else if (C.InterfaceType.Value == "sporadic") {
        Ok = fail(V, "interface_type 'sporadic' cannot return the solvers' "
                     "outputs (a sporadic interface has no output "
                     "parameters); use 'nonsporadic' (TASTE's protected or "
                     "unprotected)");
      } else if (!isTasteInterfaceType(C.InterfaceType.Value)) {
        std::string Msg = "unknown interface_type '" + C.InterfaceType.Value +
                          "' (expected nonsporadic, protected or unprotected)";
        Ok = fail(V, Msg);
      }
    } else if (K == "solver_library_name")
      Ok &= string(V, K, C.SolverLibraryName);
    else if (K == "solver_library_location")
      Ok &= string(V, K, C.SolverLibraryLocation);
    else if (K == "bridge_library_name") {
      if (!string(V, K, C.BridgeLibraryName)) {
        Ok = false;
      } else {
        const std::string &L = C.BridgeLibraryName.Value;
        std::string Stem = L.size() > 5 ? L.substr(3, L.size() - 5) : "";
        if (L.rfind("lib", 0) != 0 || L.size() <= 5 ||
            L.compare(L.size() - 2, 2, ".a") != 0 || !isCIdentifier(Stem))
          Ok = fail(V, "'bridge_library_name' must be a static library "
                       "name lib<name>.a with <name> a C identifier, not '" +
                           L + "'");
      }
    } else if (K == "model_constants")
      Ok &= string(V, K, C.ModelConstants);
  }
  for (const char *Required :
       {"block_name", "robot_name", "solver_functions", "interface_type"})
    if (std::find(Seen.begin(), Seen.end(), Required) == Seen.end())
      Ok = fail(Root, std::string("missing '") + Required + "'");
  return Ok;
}

bool ilk::readTasteConfig(const std::string &Path, SourceMgr &SM,
                          DiagEngine &Diags, TasteConfig &Out) {
  std::string Err;
  auto File = SM.addFile(Path, Err);
  if (!File) {
    Diags.error(Location()) << Err;
    return false;
  }
  return readTasteConfig(*File, SM, Diags, Out);
}

bool ilk::readTasteConfig(uint32_t File, SourceMgr &SM, DiagEngine &Diags,
                          TasteConfig &Out) {
  YAML::Node Root;
  if (!parseYAML(*SM.getText(File), File, 0, "invalid TASTE config", Diags,
                 Root))
    return false;
  if (!Root || Root.IsNull()) {
    Diags.error(Location{File, 1, 1})
        << "empty TASTE config: expected block_name, robot_name, "
           "solver_functions and interface_type";
    return false;
  }
  return ConfigReader(File, Diags, Out).run(Root);
}
