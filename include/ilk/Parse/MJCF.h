//===- MJCF.h - Reading MuJoCo MJCF robot models ----------------*- C++ -*-===//
//
// MJCF is MuJoCo's XML model format (the MuJoCo Menagerie's). ILK reads its
// kinematic part: the <worldbody> tree of bodies, their joints and sites,
// <default> classes, <include>d files and the <compiler> options that change
// what numbers mean. docs/Frontend.md ("MJCF models") lists what is read,
// what is ignored and how MJCF maps onto the robot model; the generated code
// is checked against MuJoCo 2.2.2 itself (unittests/MjcfMujocoTest.cpp).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_PARSE_MJCF_H
#define ILK_PARSE_MJCF_H

#include "ilk/Parse/RobotModel.h"

#include <optional>

namespace ilk {

/// The deepest nesting of XML elements an MJCF file may have: every body
/// nests in its parent, so a long chain nests deep.
constexpr size_t MaxMJCFDepth = 1000;

struct MJCFOptions {
  /// --allow-include-outside: <include> may read files outside the model's
  /// folder (absolute paths, '../', symbolic links leading out).
  bool AllowIncludeOutside = false;
  /// Whose rules: current MuJoCo's (3.x, the Menagerie's), or, with
  /// --mjcf-compat 2.2, MuJoCo 2.2.2's (Debian's, which the tests compare
  /// with): autolimits defaults to false there, and vectors within 1e-14 of
  /// unit length are divided by their length as well.
  enum class Rules { Current, MuJoCo22 } Compat = Rules::Current;
};

/// Reads the value of --mjcf-compat ("2.2", "current" or "3"; empty: the
/// default) into \p O; false with the message in \p Err otherwise.
bool parseMJCFCompat(const std::string &Text, MJCFOptions &O, std::string &Err);

/// Parses and checks the MJCF model in bytes [Begin, End) of \p File
/// (--split-input-file); <include> files are read relative to its
/// directory, and must lie inside it unless \p Opts allows otherwise.
/// Returns nullopt after reporting errors.
std::optional<RobotModel> parseMJCF(SourceMgr &SM, DiagEngine &Diags,
                                    uint32_t File, size_t Begin = 0,
                                    size_t End = std::string::npos,
                                    const MJCFOptions &Opts = {});

} // namespace ilk

#endif // ILK_PARSE_MJCF_H
