//===- Diagnostics.cpp - Located diagnostics and their verifier -----------===//
#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/Format.h"

#include <algorithm>
#include <iostream>

using namespace ilk;

const char *ilk::getSeverityName(Severity S) {
  switch (S) {
  case Severity::Error:
    return "error";
  case Severity::Warning:
    return "warning";
  case Severity::Note:
    return "note";
  case Severity::Remark:
    return "remark";
  }
  return "error";
}

InFlightDiag::~InFlightDiag() {
  if (Engine)
    Engine->emit(Diag);
}

InFlightDiag &InFlightDiag::operator<<(double V) {
  Diag.Message += formatNumber(V);
  return *this;
}

InFlightDiag::NoteBuilder InFlightDiag::attachNote(Location Loc) {
  Diagnostic N;
  N.Sev = Severity::Note;
  N.Loc = Loc;
  Diag.Notes.push_back(std::move(N));
  return NoteBuilder{&Diag.Notes.back()};
}

static unsigned DefaultLimit = DiagEngine::DefaultErrorLimit;
static std::string &toolName() {
  static std::string Name;
  return Name;
}

void DiagEngine::setDefaultErrorLimit(unsigned N) { DefaultLimit = N; }
void DiagEngine::setToolName(std::string Name) { toolName() = std::move(Name); }
const std::string &DiagEngine::getToolName() { return toolName(); }

DiagEngine::DiagEngine(SourceMgr &SM)
    : SM(SM), Out(&std::cerr), ErrorLimit(DefaultLimit) {}

InFlightDiag DiagEngine::report(Severity S, Location Loc) {
  Diagnostic D;
  D.Sev = S;
  D.Loc = Loc;
  return InFlightDiag(*this, std::move(D));
}

void DiagEngine::emit(const Diagnostic &D) {
  if (D.Sev == Severity::Error)
    ++NumErrors;
  if (Custom) {
    Custom(D);
    return;
  }
  if (ErrorLimit && NumErrors > ErrorLimit) {
    if (!LimitReported && D.Sev == Severity::Error) {
      LimitReported = true;
      if (!getToolName().empty())
        *Out << getToolName() << ": ";
      *Out << "error: too many errors; stopped showing them after "
           << ErrorLimit << " (--error-limit=0 shows all)\n";
      Out->flush();
    }
    return;
  }
  print(*Out, D);
}

/// A message that quotes a huge name is cut in the middle, at character
/// boundaries, so that one diagnostic stays readable.
static std::string shortened(const std::string &M) {
  const size_t Max = DiagEngine::MaxShownLine * 4, Half = Max / 2;
  if (M.size() <= Max)
    return M;
  auto Boundary = [&](size_t P) {
    while (P > 0 && P < M.size() &&
           (static_cast<unsigned char>(M[P]) & 0xC0) == 0x80)
      --P;
    return P;
  };
  size_t Head = Boundary(Half), Tail = Boundary(M.size() - Half);
  return M.substr(0, Head) + " [... " + std::to_string(Tail - Head) +
         " bytes ...] " + M.substr(Tail);
}

void DiagEngine::printOne(std::ostream &OS, const Diagnostic &D) {
  if (D.Loc.isKnown()) {
    OS << SM.getFileName(D.Loc.File);
    if (D.Loc.Line) {
      OS << ':' << D.Loc.Line;
      if (D.Loc.Col)
        OS << ':' << D.Loc.Col;
    }
    OS << ": ";
  } else if (!getToolName().empty() && D.Sev != Severity::Note) {
    OS << getToolName() << ": ";
  }
  OS << getSeverityName(D.Sev) << ": " << shortened(D.Message) << '\n';
  if (!D.Loc.isKnown() || !D.Loc.Line)
    return;
  std::string_view Line = SM.getLineText(D.Loc.File, D.Loc.Line);
  if (Line.empty() &&
      SM.getLineOffset(D.Loc.File, D.Loc.Line) == std::string::npos)
    return;
  // A very long line is shown as a window around the column, cut at
  // character boundaries, marked with "...".
  uint32_t Col = D.Loc.Col;
  std::string Cut;
  if (Line.size() > MaxShownLine) {
    size_t At = Col ? std::min<size_t>(Col - 1, Line.size()) : 0;
    size_t Begin = At > MaxShownLine / 2 ? At - MaxShownLine / 2 : 0;
    while (Begin > 0 &&
           (static_cast<unsigned char>(Line[Begin]) & 0xC0) == 0x80)
      --Begin;
    size_t End = std::min(Line.size(), Begin + MaxShownLine);
    while (End < Line.size() &&
           (static_cast<unsigned char>(Line[End]) & 0xC0) == 0x80)
      ++End;
    Cut = std::string(Begin ? "..." : "") +
          std::string(Line.substr(Begin, End - Begin)) +
          (End < Line.size() ? "..." : "");
    if (Col)
      Col = uint32_t(At - Begin + (Begin ? 3 : 0) + 1);
    Line = Cut;
  }
  // Show control bytes and bytes that are not UTF-8 as '?', so the terminal
  // stays sane; each multi-byte character counts as one column for the caret.
  std::string Shown;
  for (size_t I = 0; I < Line.size();) {
    unsigned char C = Line[I];
    unsigned Len = C < 0x80             ? 1
                   : (C & 0xE0) == 0xC0 ? 2
                   : (C & 0xF0) == 0xE0 ? 3
                   : (C & 0xF8) == 0xF0 ? 4
                                        : 0;
    bool Valid = Len && I + Len <= Line.size();
    for (unsigned K = 1; Valid && K < Len; ++K)
      Valid = ((unsigned char)Line[I + K] & 0xC0) == 0x80;
    if (!Valid || (C < 0x20 && C != '\t') || C == 0x7F) {
      Shown += '?';
      ++I;
      continue;
    }
    Shown.append(Line.substr(I, Len));
    I += Len;
  }
  OS << Shown << '\n';
  std::string Caret;
  for (uint32_t I = 1; I < Col && I - 1 < Line.size(); ++I) {
    unsigned char C = Line[I - 1];
    if ((C & 0xC0) == 0x80)
      continue; // continuation byte of a character already counted
    Caret += C == '\t' ? '\t' : ' ';
  }
  OS << Caret << "^\n";
}

void DiagEngine::print(std::ostream &OS, const Diagnostic &D) {
  printOne(OS, D);
  for (const Diagnostic &N : D.Notes)
    printOne(OS, N);
  OS.flush();
}

//===----------------------------------------------------------------------===//
// DiagVerifier
//===----------------------------------------------------------------------===//

DiagVerifier::DiagVerifier(DiagEngine &Engine) : Engine(Engine) {
  Engine.setHandler([this](const Diagnostic &D) { collect(D); });
}

void DiagVerifier::collect(const Diagnostic &D) {
  Diagnostic Top = D;
  Top.Notes.clear();
  Seen.push_back(Top);
  for (const Diagnostic &N : D.Notes)
    Seen.push_back(N);
}

void DiagVerifier::scanBuffer(uint32_t File, std::vector<Expected> &Out,
                              bool &Bad) {
  SourceMgr &SM = Engine.getSourceMgr();
  const std::string *Text = SM.getText(File);
  if (!Text)
    return;
  static const char *Kinds[] = {"error", "warning", "note", "remark"};
  static const Severity Sevs[] = {Severity::Error, Severity::Warning,
                                  Severity::Note, Severity::Remark};
  size_t Pos = 0;
  while ((Pos = Text->find("expected-", Pos)) != std::string::npos) {
    size_t Start = Pos;
    Pos += 9;
    int K = -1;
    for (int I = 0; I < 4; ++I) {
      size_t L = std::char_traits<char>::length(Kinds[I]);
      if (Text->compare(Pos, L, Kinds[I]) == 0) {
        K = I;
        Pos += L;
        break;
      }
    }
    if (K < 0)
      continue;
    Location CommentLoc = SM.getLocation(File, Start);
    Location Target = CommentLoc;
    Target.Col = 0;
    size_t P = Pos;
    while (P < Text->size() && (*Text)[P] == ' ')
      ++P;
    if (P < Text->size() && (*Text)[P] == '@') {
      ++P;
      if (Text->compare(P, 5, "above") == 0) {
        Target.Line -= 1;
        P += 5;
      } else if (Text->compare(P, 5, "below") == 0) {
        Target.Line += 1;
        P += 5;
      } else if (P < Text->size() && ((*Text)[P] == '+' || (*Text)[P] == '-')) {
        bool Neg = (*Text)[P] == '-';
        size_t Q = ++P;
        while (Q < Text->size() && std::isdigit((unsigned char)(*Text)[Q]))
          ++Q;
        auto N = parseInt(std::string_view(*Text).substr(P, Q - P));
        if (!N) {
          Engine.print(Engine.getOutput(), Diagnostic{Severity::Error,
                                                      CommentLoc,
                                                      "invalid line offset in "
                                                      "expected-* designator",
                                                      {}});
          Bad = true;
          continue;
        }
        Target.Line =
            Neg ? Target.Line - uint32_t(*N) : Target.Line + uint32_t(*N);
        P = Q;
      } else {
        Engine.print(Engine.getOutput(),
                     Diagnostic{Severity::Error,
                                CommentLoc,
                                "unknown expected-* designator",
                                {}});
        Bad = true;
        continue;
      }
      while (P < Text->size() && (*Text)[P] == ' ')
        ++P;
    }
    if (Text->compare(P, 2, "{{") != 0) {
      Engine.print(
          Engine.getOutput(),
          Diagnostic{Severity::Error,
                     CommentLoc,
                     "expected '{{' after expected-" + std::string(Kinds[K]),
                     {}});
      Bad = true;
      continue;
    }
    size_t End = Text->find("}}", P + 2);
    size_t Nl = Text->find('\n', P);
    if (End == std::string::npos || (Nl != std::string::npos && End > Nl)) {
      Engine.print(Engine.getOutput(), Diagnostic{Severity::Error,
                                                  CommentLoc,
                                                  "missing '}}' in expected-" +
                                                      std::string(Kinds[K]),
                                                  {}});
      Bad = true;
      continue;
    }
    Expected E;
    E.Sev = Sevs[K];
    E.Loc = Target;
    E.CommentLoc = CommentLoc;
    E.Text = Text->substr(P + 2, End - P - 2);
    Out.push_back(std::move(E));
    Pos = End + 2;
  }
}

LogicalResult DiagVerifier::finish() {
  SourceMgr &SM = Engine.getSourceMgr();
  std::vector<Expected> Exp;
  bool Bad = false;
  for (uint32_t File : SM.getLoadedFiles())
    scanBuffer(File, Exp, Bad);
  for (const Diagnostic &D : Seen) {
    auto It = std::find_if(Exp.begin(), Exp.end(), [&](const Expected &E) {
      return !E.Matched && E.Sev == D.Sev && E.Loc.File == D.Loc.File &&
             E.Loc.Line == D.Loc.Line &&
             D.Message.find(E.Text) != std::string::npos;
    });
    if (It != Exp.end()) {
      It->Matched = true;
      continue;
    }
    Diagnostic U = D;
    U.Sev = Severity::Error;
    U.Message =
        std::string("unexpected ") + getSeverityName(D.Sev) + ": " + D.Message;
    Engine.print(Engine.getOutput(), U);
    Bad = true;
  }
  for (const Expected &E : Exp) {
    if (E.Matched)
      continue;
    Diagnostic M;
    M.Sev = Severity::Error;
    M.Loc = E.CommentLoc;
    M.Message = std::string("expected ") + getSeverityName(E.Sev) + " \"" +
                E.Text + "\" was not produced";
    Engine.print(Engine.getOutput(), M);
    Bad = true;
  }
  return Bad ? failure() : success();
}
