//===- ASN1.h - The ASN.1 subset of TASTE data views ------------*- C++ -*-===//
//
// The ASN.1 that ESROCOS/TASTE data views use (modules with IMPORTS/EXPORTS,
// SEQUENCE, SEQUENCE OF with SIZE, REAL/INTEGER/BOOLEAN with ranges,
// ENUMERATED, CHOICE, OCTET STRING, value assignments, parameterized types
// with value parameters), read into modules of type assignments. References
// between modules are resolved after every file is read; unknown names and
// cycles are reported where they are used. dconv uses it to find the fields of
// ASN1 DDRs; the data view writer prints the C declarations asn1scc would.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_DCONV_ASN1_H
#define ILK_DCONV_ASN1_H

#include "ilk/Support/Diagnostics.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ilk {
namespace asn1 {

struct Type;

/// Nesting limits: deeper input is reported, never followed (the parser and
/// the resolver recurse).
constexpr unsigned MaxTypeNesting = 100;  // levels of inline types
constexpr unsigned MaxResolveDepth = 500; // levels through references

/// A size or range bound: a number or the name of a value assignment. MIN and
/// MAX are no bound (the optional holding a Bound is empty).
struct Bound {
  std::optional<double> Number; // for REAL and INTEGER bounds
  std::string ValueRef;         // a value name, resolved by the Schema
  Location Loc;
};

struct Field {
  std::string Name;
  std::shared_ptr<Type> Ty;
  bool Optional = false;
  Location Loc;
};

struct Type {
  enum Kind {
    Real,
    Integer,
    Boolean,
    Enumerated,
    Choice,
    Sequence,
    SequenceOf,
    OctetString,
    Reference, // a named type, possibly Module.Name, possibly with arguments
  } K = Reference;
  Location Loc;
  // Integer/Real ranges (optional).
  std::optional<Bound> Min, Max;
  // SequenceOf / OctetString sizes: SIZE(n) gives Min = Max.
  std::optional<Bound> SizeMin, SizeMax;
  // Sequence and Choice fields.
  std::vector<Field> Fields;
  // Enumerated items with their values.
  std::vector<std::pair<std::string, long long>> Items;
  // SequenceOf element.
  std::shared_ptr<Type> Element;
  // Reference: the module (empty: this module or its imports), the name, and
  // the actual parameters of a parameterized type.
  std::string RefModule, RefName;
  std::vector<Bound> Args;
  // Set by Schema::resolve on the type a reference resolved to: the outermost
  // named, non-parameterized assignment it resolved through (`x D` with
  // `D ::= T-UInt32` gives "D") and its module; empty for inline types and
  // for instantiations of parameterized types, which have no name of their
  // own.
  std::string AssignedName, AssignedModule;
};

struct TypeAssignment {
  std::string Name;
  std::shared_ptr<Type> Ty;
  /// Formal value parameters of a parameterized type (`T{Ty: name}`).
  std::vector<std::pair<std::string, std::string>> Params; // (type, name)
  std::vector<Location> ParamLocs;                         // of each type
  Location Loc;
};

struct ValueAssignment {
  std::string Name, TypeName;
  double Value = 0;
  /// False for TRUE, FALSE and `{...}` values, which are read past (bounds
  /// cannot use them).
  bool Numeric = true;
  Location Loc;
};

struct Import {
  std::string Module;
  Location Loc; // of the module name after FROM
  std::vector<std::pair<std::string, Location>> Names;
};

struct Module {
  std::string Name;
  Location Loc;
  std::vector<Import> Imports;
  std::vector<TypeAssignment> Types;   // in source order
  std::vector<ValueAssignment> Values; // in source order
  /// No EXPORTS clause or `EXPORTS ALL;` exports everything, otherwise the
  /// names listed (none for `EXPORTS;`).
  bool ExportsAll = true;
  std::vector<std::pair<std::string, Location>> Exports;
};

/// Every module of every file read, with name resolution across them.
class Schema {
public:
  /// Parses one file (already in the SourceMgr); reports syntax errors.
  /// A file with a syntax error adds no module; duplicate modules are not
  /// added; duplicate assignments or fields are reported (the first one
  /// counts). Fails on any error.
  LogicalResult parseFile(SourceMgr &SM, DiagEngine &Diags, uint32_t File);

  const std::vector<Module> &getModules() const { return Modules; }
  const Module *findModule(const std::string &Name) const;

  /// The assignment \p Name names in \p From (its own types, then its
  /// imports); nullptr if none.
  const TypeAssignment *lookup(const Module &From, const std::string &Name,
                               const Module **Where = nullptr) const;

  /// The type behind references (following aliases and instantiating
  /// parameterized types), with sizes resolved to numbers; reports unknown
  /// names and cycles where they are used and returns nullptr. No Reference
  /// is left in the result; bounds hold numbers. A fresh tree per call,
  /// though one named type used twice in it may be one shared node.
  std::shared_ptr<const Type> resolve(const Module &From, const Type &T,
                                      DiagEngine &Diags) const;

  /// The type of assignment \p TA of \p M, resolved, with AssignedName and
  /// AssignedModule naming it. Parameterized assignments are an error.
  std::shared_ptr<const Type> resolveAssignment(const Module &M,
                                                const TypeAssignment &TA,
                                                DiagEngine &Diags) const;

  /// Finds `Module.Type` (or a `Type` defined by exactly one module);
  /// reports at \p Use why not. Sets \p Where to its module.
  const TypeAssignment *findQualified(const std::string &Name, Location Use,
                                      DiagEngine &Diags,
                                      const Module **Where = nullptr) const;

  /// A value assignment's number, by name as seen from \p From.
  std::optional<double> lookupValue(const Module &From,
                                    const std::string &Name) const;

  /// Checks every reference of every module; reports each unknown name or
  /// cycle once. Modules with errors remain usable for the rest.
  LogicalResult check(DiagEngine &Diags) const;

private:
  std::vector<Module> Modules;
};

/// The files of \p Paths: a directory stands for its *.asn files in name
/// order (those named \p Skip left out), anything else for itself. False
/// with \p Error set for an unreadable directory or one without .asn files.
bool collectASN1Files(const std::vector<std::string> &Paths,
                      std::vector<std::string> &Out, std::string &Error,
                      const std::string &Skip = "");

/// One line per type assignment in source order, `Module.Name ::= KIND`
/// (REAL, INTEGER, BOOLEAN, ENUMERATED, CHOICE, SEQUENCE, SEQUENCE OF,
/// OCTET STRING, or the name a reference is written with), followed for a
/// SEQUENCE or CHOICE by `  field KIND` lines, where a SEQUENCE OF field is
/// `SEQUENCE OF ELEMKIND`. Value assignments are not listed. The format
/// test/lit/tools/asn1c-compare.py derives from `asn1c -E`.
std::string printSchemaSummary(const Schema &S);

} // namespace asn1
} // namespace ilk

#endif // ILK_DCONV_ASN1_H
