//===- YAMLText.h - Parsing YAML inputs with located errors -----*- C++ -*-===//
//
// Queries, parameter files and joint-limits files are YAML, read with
// yaml-cpp. Its syntax errors become located diagnostics; its recursion
// guard (500 levels, reported by yaml-cpp as "bad file") says what it is.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_LIB_PARSE_YAMLTEXT_H
#define ILK_LIB_PARSE_YAMLTEXT_H

#include "ilk/Support/Diagnostics.h"

#include <yaml-cpp/yaml.h>

namespace ilk {

/// Parses \p Text, lines of \p File from line \p LineBase + 1 on, into
/// \p Out. On a syntax error, or a second document (after `---`), reports
/// "<What>: <reason>" at its location and returns false.
bool parseYAML(const std::string &Text, uint32_t File, uint32_t LineBase,
               const char *What, DiagEngine &Diags, YAML::Node &Out);

} // namespace ilk

#endif // ILK_LIB_PARSE_YAMLTEXT_H
