//===- Diagnostics.h - Located errors, warnings and notes -------*- C++ -*-===//
//
// Every user-facing message goes through a DiagEngine. A diagnostic is printed
// as `file:line:col: error: message`, followed by the source line and a caret
// under the column; notes attached to it follow. The engine can instead hand
// diagnostics to a handler, which is how --verify-diagnostics checks
// `expected-error` comments.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_SUPPORT_DIAGNOSTICS_H
#define ILK_SUPPORT_DIAGNOSTICS_H

#include "ilk/Support/LogicalResult.h"
#include "ilk/Support/SourceMgr.h"

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace ilk {

enum class Severity { Error, Warning, Note, Remark };

const char *getSeverityName(Severity S);

struct Diagnostic {
  Severity Sev = Severity::Error;
  Location Loc;
  std::string Message;
  std::vector<Diagnostic> Notes;
};

class DiagEngine;

/// A diagnostic being built; it is reported when this object dies.
class InFlightDiag {
public:
  InFlightDiag(DiagEngine &Engine, Diagnostic D)
      : Engine(&Engine), Diag(std::move(D)) {}
  InFlightDiag(InFlightDiag &&O) : Engine(O.Engine), Diag(std::move(O.Diag)) {
    O.Engine = nullptr;
  }
  InFlightDiag(const InFlightDiag &) = delete;
  InFlightDiag &operator=(const InFlightDiag &) = delete;
  ~InFlightDiag();

  InFlightDiag &operator<<(std::string_view S) {
    Diag.Message += S;
    return *this;
  }
  InFlightDiag &operator<<(const char *S) {
    return *this << std::string_view(S);
  }
  InFlightDiag &operator<<(const std::string &S) {
    return *this << std::string_view(S);
  }
  InFlightDiag &operator<<(char C) {
    Diag.Message += C;
    return *this;
  }
  template <typename IntT,
            typename = std::enable_if_t<std::is_integral_v<IntT> &&
                                        !std::is_same_v<IntT, char> &&
                                        !std::is_same_v<IntT, bool>>>
  InFlightDiag &operator<<(IntT V) {
    Diag.Message += std::to_string(V);
    return *this;
  }
  InFlightDiag &operator<<(double V);

  /// Attaches a note; the returned reference appends to the note's message.
  struct NoteBuilder {
    Diagnostic *Note;
    NoteBuilder &operator<<(std::string_view S) {
      Note->Message += S;
      return *this;
    }
    NoteBuilder &operator<<(const std::string &S) {
      return *this << std::string_view(S);
    }
    NoteBuilder &operator<<(const char *S) {
      return *this << std::string_view(S);
    }
  };
  NoteBuilder attachNote(Location Loc);

  /// Converts to failure() so that `return emitError(...) << "x";` works.
  operator LogicalResult() const { return failure(); }

private:
  DiagEngine *Engine;
  Diagnostic Diag;
};

class DiagEngine {
public:
  using Handler = std::function<void(const Diagnostic &)>;

  explicit DiagEngine(SourceMgr &SM);

  SourceMgr &getSourceMgr() { return SM; }

  InFlightDiag error(Location Loc) { return report(Severity::Error, Loc); }
  InFlightDiag warning(Location Loc) { return report(Severity::Warning, Loc); }
  InFlightDiag note(Location Loc) { return report(Severity::Note, Loc); }
  InFlightDiag report(Severity S, Location Loc);

  /// Routes diagnostics to \p H instead of printing them.
  void setHandler(Handler H) { Custom = std::move(H); }
  void emit(const Diagnostic &D);

  unsigned getNumErrors() const { return NumErrors; }
  void resetErrorCount() { NumErrors = 0; }

  /// Prints \p D with its source line, caret and notes.
  void print(std::ostream &OS, const Diagnostic &D);

  /// Where diagnostics are printed when no handler is set (default stderr).
  void setOutput(std::ostream *OS) { Out = OS; }
  std::ostream &getOutput() { return *Out; }

  /// Printed errors stop after this many (0: no limit); the rest are
  /// counted, not shown. Diagnostics routed to a handler are never limited.
  void setErrorLimit(unsigned N) { ErrorLimit = N; }
  /// The limit new engines start with (the tools' --error-limit).
  static void setDefaultErrorLimit(unsigned N);
  static constexpr unsigned DefaultErrorLimit = 20;

  /// The tool name printed before diagnostics without a location
  /// ("ilkc: error: cannot open ..."); empty for none.
  static void setToolName(std::string Name);
  static const std::string &getToolName();

  /// The longest source line shown under a diagnostic, in bytes; longer
  /// lines are cut around the column.
  static constexpr size_t MaxShownLine = 240;

private:
  void printOne(std::ostream &OS, const Diagnostic &D);

  SourceMgr &SM;
  Handler Custom;
  std::ostream *Out;
  unsigned NumErrors = 0;
  unsigned ErrorLimit;
  bool LimitReported = false;
};

/// Implements --verify-diagnostics: collects the diagnostics of a run and
/// compares them against `expected-error|warning|note|remark` comments in the
/// loaded buffers. Designators: none (same line), `@+N`, `@-N`, `@above`,
/// `@below`; the message is a substring match inside `{{...}}`.
class DiagVerifier {
public:
  DiagVerifier(DiagEngine &Engine);
  /// Compares what was collected with the expectations; reports every
  /// mismatch through the engine's printer and returns failure on any.
  LogicalResult finish();

private:
  struct Expected {
    Severity Sev;
    Location Loc;        // where the diagnostic is expected
    Location CommentLoc; // where the comment is
    std::string Text;
    bool Matched = false;
  };
  void collect(const Diagnostic &D);
  void scanBuffer(uint32_t File, std::vector<Expected> &Out, bool &Bad);

  DiagEngine &Engine;
  std::vector<Diagnostic> Seen;
};

} // namespace ilk

#endif // ILK_SUPPORT_DIAGNOSTICS_H
