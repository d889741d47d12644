//===- XMLFile.cpp - Checked XML parsing for the XML front ends -----------===//
#include "XMLFile.h"
#include "ilk/Support/Format.h"

#include <cmath>
#include <cstring>
#include <optional>
#include <vector>

using namespace ilk;

/// The offset of the first element nested deeper than \p Max in XML text,
/// or npos. Comments, CDATA, processing instructions, declarations and
/// quoted attribute values are skipped; malformed text is left to the
/// parser.
static size_t findTooDeepElement(const std::string &T, size_t Max) {
  size_t Depth = 0;
  auto Skip = [&](size_t P, const char *End) {
    size_t E = T.find(End, P);
    return E == std::string::npos ? T.size() : E + std::strlen(End);
  };
  for (size_t P = T.find('<'); P < T.size(); P = T.find('<', P)) {
    if (T.compare(P, 4, "<!--") == 0) {
      P = Skip(P + 4, "-->");
    } else if (T.compare(P, 9, "<![CDATA[") == 0) {
      P = Skip(P + 9, "]]>");
    } else if (T.compare(P, 2, "<?") == 0) {
      P = Skip(P + 2, "?>");
    } else if (T.compare(P, 2, "<!") == 0) {
      P = Skip(P + 2, ">");
    } else if (T.compare(P, 2, "</") == 0) {
      Depth -= Depth > 0;
      P = Skip(P + 2, ">");
    } else {
      size_t Start = P++;
      char Quote = 0;
      for (; P < T.size(); ++P) {
        char C = T[P];
        if (Quote) {
          Quote = C == Quote ? 0 : Quote;
        } else if (C == '"' || C == '\'') {
          Quote = C;
        } else if (C == '>') {
          break;
        }
      }
      bool SelfClosing = P < T.size() && T[P - 1] == '/';
      if (!SelfClosing && ++Depth > Max)
        return Start;
      ++P;
    }
  }
  return std::string::npos;
}
bool ilk::parseXMLChecked(SourceMgr &SM, DiagEngine &Diags, uint32_t File,
                          size_t Begin, size_t End, size_t MaxDepth,
                          const char *DepthHint, TiXmlDocument &Doc,
                          XMLChunk &Chunk) {
  const std::string *Whole = SM.getText(File);
  if (!Whole) {
    Diags.error(Location{File, 0, 0}) << "cannot read the file";
    return false;
  }
  End = std::min(End, Whole->size());
  Begin = std::min(Begin, End);
  Chunk.File = File;
  Chunk.FirstLine = SM.getLocation(File, Begin).Line;
  Chunk.Text = Whole->substr(Begin, End - Begin);
  const std::string &Text = Chunk.Text;
  size_t Nul = Text.find('\0');
  if (Nul != std::string::npos) {
    Diags.error(SM.getLocation(File, Begin + Nul)) << "NUL byte in an XML file";
    return false;
  }
  // TinyXML 2.6 steps over a UTF-8 sequence by its lead byte, so a sequence
  // cut short at the end reads past the terminator: reject invalid UTF-8.
  for (size_t P = 0; P < Text.size();) {
    if (static_cast<unsigned char>(Text[P]) < 0x80) {
      ++P;
      continue;
    }
    unsigned Len = validUtf8Length(Text, P, Text.size());
    if (!Len) {
      Diags.error(SM.getLocation(File, Begin + P))
          << "invalid UTF-8 in an XML file";
      return false;
    }
    P += Len;
  }
  // TinyXML recurses once per level of nesting (a file 40,000 levels deep
  // crashed it) and its time grows with the square of the depth.
  if (size_t At = findTooDeepElement(Text, MaxDepth); At != std::string::npos) {
    Diags.error(SM.getLocation(File, Begin + At))
        << "elements nest more than " << unsigned(MaxDepth)
        << " levels deep here; " << DepthHint;
    return false;
  }
  Doc.SetTabSize(1);
  Doc.Parse(Text.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (Doc.Error()) {
    Diags.error(Chunk.loc(Doc.ErrorRow(), Doc.ErrorCol()))
        << "malformed XML: " << Doc.ErrorDesc();
    return false;
  }
  return true;
}

std::string ilk::getXMLRootName(const std::string &T) {
  size_t P = 0;
  while (true) {
    P = T.find('<', P);
    if (P == std::string::npos)
      return "";
    if (T.compare(P, 4, "<!--") == 0) {
      P = T.find("-->", P + 4);
    } else if (T.compare(P, 2, "<?") == 0) {
      P = T.find("?>", P + 2);
    } else if (T.compare(P, 2, "<!") == 0) {
      P = T.find('>', P + 2);
    } else {
      size_t E = P + 1;
      while (E < T.size() && !std::strchr(" \t\r\n/>", T[E]))
        ++E;
      return T.substr(P + 1, E - P - 1);
    }
    if (P == std::string::npos)
      return "";
  }
}

bool ilk::parseXMLNumbers(const std::string &Text, unsigned N, double *Out,
                          std::string &Why) {
  std::vector<std::string> Parts;
  std::string Cur;
  for (char C : Text) {
    if (C == ' ' || C == '\t' || C == '\n' || C == '\r') {
      if (!Cur.empty())
        Parts.push_back(Cur);
      Cur.clear();
    } else {
      Cur += C;
    }
  }
  if (!Cur.empty())
    Parts.push_back(Cur);
  if (Parts.size() != N) {
    Why = " needs " + std::to_string(N) + (N == 1 ? " number" : " numbers") +
          ", found '" + Text + "'";
    return false;
  }
  for (unsigned I = 0; I < N; ++I) {
    std::optional<double> V = parseDouble(Parts[I]);
    if (!V || !std::isfinite(*V)) {
      Why = ": '" + Parts[I] + "' is not a finite number";
      return false;
    }
    Out[I] = *V;
  }
  return true;
}
