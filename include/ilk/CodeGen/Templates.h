//===- Templates.h - Text files of generated packages -----------*- C++ -*-===//
//
// Generated test programs and build files are template files in the source
// tree (lib/CodeGen/Templates/<target>/*.in), readable and diffable as the
// code they become, embedded into the compiler at build time. A template
// holds placeholders @{NAME} (upper case, digits, '_'); rendering replaces
// each with its value. A placeholder without a value, or a value no
// placeholder uses, is a bug in the back end and stops the compiler.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_CODEGEN_TEMPLATES_H
#define ILK_CODEGEN_TEMPLATES_H

#include <string>
#include <utility>
#include <vector>

namespace ilk {

using TemplateVars = std::vector<std::pair<std::string, std::string>>;

/// The template \p Name ("eigen/timing.cpp" for
/// lib/CodeGen/Templates/eigen/timing.cpp.in) with \p Vars substituted.
std::string renderTemplate(const std::string &Name, const TemplateVars &Vars);

/// The names of the embedded templates, for tests.
std::vector<std::string> listTemplates();

} // namespace ilk

#endif // ILK_CODEGEN_TEMPLATES_H
