//===- CodeGenOptions.cpp - Options every back end takes ------------------===//
#include "ilk/CodeGen/CodeGenOptions.h"
#include "ilk/CodeGen/CppNames.h"
#include "ilk/Support/SHA256.h"
#include "ilk/Support/SourceMgr.h"

#include <cctype>

using namespace ilk;

bool ilk::parseTrigMode(const std::string &Name, CodeGenOptions &Opts) {
  if (Name == "libm")
    Opts.TrigMode = CodeGenOptions::Trig::Libm;
  else if (Name == "batch")
    Opts.TrigMode = CodeGenOptions::Trig::Batch;
  else
    return false;
  return true;
}

bool ilk::parseAPI(const std::string &Name, CodeGenOptions &Opts) {
  if (Name == "ilk")
    Opts.Api = CodeGenOptions::API::ILK;
  else if (Name == "kingen")
    Opts.Api = CodeGenOptions::API::KinGen;
  else
    return false;
  return true;
}

bool ilk::parseNamespace(const std::string &Name, CodeGenOptions &Opts,
                         std::string &Err) {
  if (Name.empty() || cppIdentifier(Name) != Name ||
      Name.find("__") != std::string::npos ||
      (Name[0] == '_' && Name.size() > 1 &&
       std::isupper((unsigned char)Name[1]))) {
    Err = "--namespace needs a C++ identifier (not a keyword, no '__'), not '" +
          Name + "'";
    return false;
  }
  Opts.Namespace = Name;
  return true;
}

bool ilk::parseMaxFunctionSize(const std::string &Text, CodeGenOptions &Opts,
                               std::string &Err) {
  size_t N = 0;
  bool Ok = !Text.empty() && Text.size() <= 9;
  for (char C : Text) {
    Ok &= C >= '0' && C <= '9';
    N = N * 10 + size_t(C - '0');
  }
  if (!Ok) {
    Err = "--max-function-size takes a number of elements (0 to 999999999), "
          "not '" +
          Text + "'";
    return false;
  }
  Opts.MaxFunctionElements = N;
  return true;
}

const char *const ilk::MaxFunctionSizeHelp =
    "Print forward solvers of more elements than <n> as functions of about "
    "n/2 each, so that C compilers build large robots in linear time "
    "(default 4000, 0: never; docs/CodeGen.md, \"Large bodies\")";

bool ilk::parseFPContract(const std::string &Name, CodeGenOptions &Opts) {
  if (Name == "off")
    Opts.FPContractFast = false;
  else if (Name == "fast")
    Opts.FPContractFast = true;
  else
    return false;
  return true;
}

std::string ilk::fpContractFlags(const CodeGenOptions &Opts) {
  return Opts.FPContractFast ? "-ffp-contract=fast -DILK_FP_CONTRACT_FAST"
                             : "-ffp-contract=off";
}

const char *const ilk::FPContractOptionHelp =
    "Whether the package's build fuses a * b + c into FMA instructions: "
    "'off' (default: every build, batch and ISA gives the bits of a "
    "baseline build) or 'fast' (about 30 % faster batches on FMA hardware, "
    "within 2e-15 of 'off'; the CMake option <package>_FP_CONTRACT and the "
    "Makefile's FPFLAGS switch it back; docs/CodeGen.md, \"Contraction\")";

const char *const ilk::TrigOptionHelp =
    "How generated code computes sines and cosines: 'batch' (default) "
    "evaluates all of a call's joint angles at once with the runtime's "
    "vectorized polynomial (<= 2 ulp), 'libm' calls std::sin/std::cos";

const char *const ilk::NamespaceOptionHelp =
    "C++ namespace, file names and package name (ilk_<name>) of the "
    "generated code (default: the robot name)";

const char *const ilk::APIOptionHelp =
    "The shape of the generated C++ API: 'ilk' (default) or 'kingen', the "
    "original tool chain's (<ilk/eigen/...> includes, kul:: types, the "
    "constant poses as mc_config members at every -O level; eigen target)";

void ilk::recordInputs(SourceMgr &SM, CodeGenOptions &Opts) {
  Opts.Inputs.clear();
  for (uint32_t File : SM.getLoadedFiles())
    if (const std::string *Text = SM.getText(File))
      Opts.Inputs.push_back({SM.getFileName(File), sha256Hex(*Text)});
}
