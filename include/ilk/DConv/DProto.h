//===- DProto.h - dproto data models (seed section 9) -----------*- C++ -*-===//
//
// A dproto model says what a piece of data means (semantic, coordinate
// representation, algebraic elements) and how a concrete type stores it (a
// digital data representation, DDR: an ASN.1 type, an Eigen matrix, a C
// array, a struct of ILK's C99 runtime). The reader checks the schema; the
// conversion generator (Conversion.h) works on the checked model.
// Language reference: docs/DConv.md.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_DCONV_DPROTO_H
#define ILK_DCONV_DPROTO_H

#include "ilk/Support/Diagnostics.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ilk {
namespace dconv {

/// One component of a dr path: a name (`re`), an index (`0`, `{0}`) or a
/// pair (`{0,1}`).
struct PathPart {
  enum Kind { Name, Index, Pair } K = Name;
  std::string Text; // Name
  unsigned I = 0, J = 0;
  bool operator==(const PathPart &O) const {
    return K == O.K && Text == O.Text && I == O.I && J == O.J;
  }
  bool operator<(const PathPart &O) const;
};

/// A dotted path (`im.0`, `data.arr`, `{1,2}`).
struct Path {
  std::vector<PathPart> Parts;
  Location Loc;
  std::string str() const;
  bool operator==(const Path &O) const { return Parts == O.Parts; }
  bool operator<(const Path &O) const { return Parts < O.Parts; }
};

struct MapEntry {
  Path Left, Right;
};

struct Algebraic {
  enum Kind { Scalar, Vector, Matrix } K = Scalar;
  std::string Name;
  std::vector<std::string> Names; // Scalar
  unsigned Size = 0;              // Vector
  unsigned Rows = 0, Cols = 0;    // Matrix
  Location Loc;

  unsigned getNumElements() const;
  /// The element \p P names (a name, an index or a pair), if any.
  std::optional<unsigned> findElement(const Path &P) const;
  /// Element \p E as written in a dr map: `x`, `2`, `{1,0}`.
  std::string getElementText(unsigned E) const;
  std::string getShape() const; // Scalar{x,y} / Vector{3} / Matrix{3,3}
};

/// A digital data representation: the model (ASN1, Eigen, c99, ilk, ROS,
/// SMDSD, ...) and the raw model id between braces.
struct DDR {
  std::string Name; // empty for inline DDRs
  std::string MMID, Id;
  Location Loc, IdLoc;
};

struct Alias {
  std::string From, To; // algebraic names
  std::vector<MapEntry> Pairs;
  Location Loc, FromLoc, ToLoc;
};

struct Conversion {
  std::string From, To, Function; // dproto names, function name
  Location Loc, FromLoc, ToLoc;
};

struct FProto {
  std::string Name, Library, Symbol;
  std::vector<std::tuple<unsigned, bool, std::string>> Args; // (n, out, dproto)
  Location Loc;
};

struct DProto {
  std::string Name, Domain;
  Location Loc;
  bool Composite = false;
  std::string Semantic, Coord, AlgebraicName, Units;
  std::shared_ptr<DDR> Repr; // simple
  std::vector<MapEntry>
      Dr; // simple: accessor = element; composite: field = role
  std::vector<std::pair<std::string, std::string>> Composes; // role, dproto
  std::vector<Location> ComposesLocs;                        // of each role
  std::string UsingMid, UsingMmid;                           // usingddr
  Location SemanticLoc, CoordLoc, AlgebraicLoc, DrLoc, ComposesLoc;

  /// Composite: the field holding \p Role.
  const Path *getFieldOf(const std::string &Role) const;
};

/// The conversion functions of ILK's runtime (runtime/c99/ilk/ilk_dconv.h)
/// that a `conversion` may name: name, input coord, output coord, the
/// runtime's function.
struct StandardConversion {
  const char *Name, *From, *To, *RuntimeName;
};
const std::vector<StandardConversion> &getStandardConversions();

/// Statements stored for completeness; ILK generates nothing from them.
struct OtherStatement {
  std::string Kind, Text;
  Location Loc;
};

class Model {
public:
  /// Reads one file (or its bytes [Begin, End)); several files add to one
  /// model. Reports syntax errors.
  LogicalResult parseFile(SourceMgr &SM, DiagEngine &Diags, uint32_t File,
                          size_t Begin = 0, size_t End = std::string::npos);
  /// The schema checks of docs/DConv.md, over everything read.
  LogicalResult check(DiagEngine &Diags) const;

  const DProto *findDProto(const std::string &Name) const;
  const Algebraic *findAlgebraic(const std::string &Name) const;
  const DDR *findDDR(const std::string &Name) const;
  /// The alias between \p A and \p B (either direction); Reversed tells
  /// whether it was declared B <-> A.
  const Alias *findAlias(const std::string &A, const std::string &B,
                         bool &Reversed) const;

  /// The DDR of simple dproto \p D (its inline one or the named one).
  const DDR *getDDROf(const DProto &D) const;

  const std::vector<DProto> &getDProtos() const { return DProtos; }
  const std::vector<Conversion> &getConversions() const { return Conversions; }
  const std::vector<Alias> &getAliases() const { return Aliases; }
  const std::vector<std::string> &getLoads() const { return Loads; }

private:
  friend class DProtoParser;
  std::vector<Algebraic> Algebraics;
  std::vector<std::shared_ptr<DDR>> DDRs;
  std::vector<Alias> Aliases;
  std::vector<Conversion> Conversions;
  std::vector<FProto> FProtos;
  std::vector<DProto> DProtos;
  std::vector<std::string> Loads;
  std::vector<OtherStatement> Others; // units, view
};

} // namespace dconv
} // namespace ilk

#endif // ILK_DCONV_DPROTO_H
