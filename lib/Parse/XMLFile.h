//===- XMLFile.h - Checked XML parsing for the XML front ends ---*- C++ -*-===//
//
// URDF and MJCF are both read with TinyXML (urdfdom's XML library, which
// knows the line and column of every element). TinyXML 2.6 needs guarding:
// it reads past the terminator on UTF-8 sequences cut short, stops at NUL
// bytes, and recurses once per level of nesting. parseXMLChecked rejects
// those inputs with located errors before TinyXML sees them.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_LIB_PARSE_XMLFILE_H
#define ILK_LIB_PARSE_XMLFILE_H

#include "ilk/Support/Diagnostics.h"

#include <tinyxml.h>

namespace ilk {

/// Where the elements of a chunk of an XML file are: TinyXML counts rows
/// from the start of the text it parsed.
struct XMLChunk {
  std::string Text; ///< the bytes parsed
  uint32_t File = 0;
  uint32_t FirstLine = 1;
  Location loc(int Row, int Col) const {
    return Location{File, uint32_t(Row < 1 ? 1 : Row) + FirstLine - 1,
                    uint32_t(Col < 1 ? 1 : Col)};
  }
  Location loc(const TiXmlBase *N) const {
    return N ? loc(N->Row(), N->Column()) : loc(1, 1);
  }
};

/// Parses bytes [Begin, End) of \p File into \p Doc. Rejects NUL bytes,
/// invalid UTF-8, elements nested deeper than \p MaxDepth (\p DepthHint says
/// how deep the format usually nests) and malformed XML, each error located.
/// \p Chunk receives the file and first line for locating elements.
bool parseXMLChecked(SourceMgr &SM, DiagEngine &Diags, uint32_t File,
                     size_t Begin, size_t End, size_t MaxDepth,
                     const char *DepthHint, TiXmlDocument &Doc,
                     XMLChunk &Chunk);

/// Reads exactly \p N finite numbers separated by XML blanks from \p Text.
/// On failure returns false and sets \p Why to the end of a message that
/// begins "attribute 'a' of <e>": " needs 3 numbers, found '...'" or
/// ": 'x' is not a finite number".
bool parseXMLNumbers(const std::string &Text, unsigned N, double *Out,
                     std::string &Why);

/// The name of the first element of XML text \p T (after declarations,
/// comments and processing instructions), or empty.
std::string getXMLRootName(const std::string &T);

} // namespace ilk

#endif // ILK_LIB_PARSE_XMLFILE_H
