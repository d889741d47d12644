//===- CodeGenOptions.h - Options every back end takes ----------*- C++ -*-===//
#ifndef ILK_CODEGEN_CODEGENOPTIONS_H
#define ILK_CODEGEN_CODEGENOPTIONS_H

#include <cstddef>
#include <string>
#include <vector>

namespace ilk {

struct CodeGenOptions {
  /// Text placed in the header banners, e.g. how the package was made.
  std::string Origin;
  /// The files the module was made from (model, query, parameters, limits),
  /// each with the SHA-256 of its text: a C99 package's traceability.
  struct InputDigest {
    std::string Path, SHA256;
  };
  std::vector<InputDigest> Inputs;
  /// How sines and cosines are computed: one libm call each, or all joint
  /// angles of a call at once with the runtime's vectorized polynomial
  /// (ilk/runtime/sincos.h).
  enum class Trig { Libm, Batch } TrigMode = Trig::Batch;
  /// The namespace (or name prefix), file stem and package suffix; empty:
  /// the robot name made an identifier. Lets one program link several
  /// variants of a robot.
  std::string Namespace;
  /// The API's shape: ILK's, or the original tool chain's (--api kingen,
  /// Eigen target only: <ilk/eigen/...> includes, kul:: spellings, every
  /// constant pose a member of mc_config; docs/CodeGen.md).
  enum class API { ILK, KinGen } Api = API::ILK;
  /// A constant pose as the module spells it, with its literal.
  struct ConstantPoseText {
    std::string Target, Ref;
    std::vector<double> Nums; ///< the top three rows, row-major
  };
  /// A forward solver body of more elements than this is printed as parts
  /// of about half as many (BodySplit, docs/CodeGen.md, "Large bodies"), so
  /// that C compilers build it in time linear in its size; 0 never splits.
  size_t MaxFunctionElements = 4000;
  /// --fp-contract=fast: the package's build contracts a * b + c into
  /// fused multiply-adds where the ISA has them (faster, no longer the bits
  /// of a baseline build; docs/CodeGen.md, "Contraction"). Off by default.
  bool FPContractFast = false;
  /// Eigen target: also a pybind11 module of the package (ilkc --python,
  /// docs/Python.md).
  bool PythonBinding = false;
  /// With --api kingen: the constant poses of the unoptimized module, which
  /// stay mc_config members when optimized code has folded them in.
  std::vector<ConstantPoseText> KinGenConstants;
};

class SourceMgr;
/// Fills \p Opts.Inputs with every file \p SM loaded, in order.
void recordInputs(SourceMgr &SM, CodeGenOptions &Opts);

bool parseAPI(const std::string &Name, CodeGenOptions &Opts);

/// Reads the value of a --namespace option into \p Opts; false with \p Err
/// set when it is not a usable identifier.
bool parseNamespace(const std::string &Name, CodeGenOptions &Opts,
                    std::string &Err);

/// Reads the value of a --trig option ("libm" or "batch") into \p Opts.
bool parseTrigMode(const std::string &Name, CodeGenOptions &Opts);

/// Reads the value of a --fp-contract option ("off" or "fast") into \p Opts.
bool parseFPContract(const std::string &Name, CodeGenOptions &Opts);
extern const char *const FPContractOptionHelp;
/// The compiler flags of a package's contraction setting (its Makefile's
/// FPFLAGS), and the default of its CMake option <package>_FP_CONTRACT.
std::string fpContractFlags(const CodeGenOptions &Opts);
/// How far a contracted build's values may be from another build's or the
/// single calls', relative to max(1, |value|): the generated batch tests'
/// bound under ILK_FP_CONTRACT_FAST (docs/CodeGen.md, "Contraction").
constexpr const char *FPContractTolerance = "2e-15";
inline const char *fpContractDefault(const CodeGenOptions &Opts) {
  return Opts.FPContractFast ? "ON" : "OFF";
}

/// Reads the value of a --max-function-size option (a count, 0 or more)
/// into \p Opts; false with \p Err set when it is not one.
bool parseMaxFunctionSize(const std::string &Text, CodeGenOptions &Opts,
                          std::string &Err);
extern const char *const MaxFunctionSizeHelp;

/// The help text of the --trig option, shared by the tools.
extern const char *const TrigOptionHelp;
/// The help text of the --namespace option.
extern const char *const NamespaceOptionHelp;
extern const char *const APIOptionHelp;

} // namespace ilk

#endif // ILK_CODEGEN_CODEGENOPTIONS_H
