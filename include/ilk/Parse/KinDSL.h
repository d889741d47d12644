//===- KinDSL.h - Reading KinDSL robot models -------------------*- C++ -*-===//
//
// Accepts the union of the two KinDSL dialects of the original tool chain
// (the Xtext grammar of the old generator and the textX grammar of
// robot-model-tools): see docs/Frontend.md for the grammar and the checks.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_PARSE_KINDSL_H
#define ILK_PARSE_KINDSL_H

#include "ilk/Parse/RobotModel.h"

#include <map>
#include <optional>
#include <string>

namespace ilk {

/// Values for model parameters, from --param and --params.
struct ParamSet {
  std::map<std::string, double> Values;
  std::map<std::string, std::string> Origin; ///< where each value was given
};

/// Reads `name=value` into \p P.
bool addParamAssignment(const std::string &Text, ParamSet &P, std::string &Err);
/// Reads a YAML or JSON mapping of parameter names to numbers.
bool loadParamFile(const std::string &Path, ParamSet &P, SourceMgr &SM,
                   DiagEngine &Diags);

/// Parses and checks a KinDSL model. Parameters take their values from \p P,
/// else from their defaults in the model. Returns nullopt after reporting
/// errors. Unused entries of \p P are reported as warnings.
/// Only bytes [Begin, End) of the file are read (--split-input-file).
std::optional<RobotModel> parseKinDSL(SourceMgr &SM, DiagEngine &Diags,
                                      uint32_t File, const ParamSet &P,
                                      size_t Begin = 0,
                                      size_t End = std::string::npos);

} // namespace ilk

#endif // ILK_PARSE_KINDSL_H
