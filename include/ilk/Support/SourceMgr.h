//===- SourceMgr.h - Source buffers, file names and locations ---*- C++ -*-===//
//
// Owns the text of every file the tools read, maps byte offsets to
// line/column pairs and gives each file name a small id so that a Location is
// three integers. Files named by locations but never read (for instance the
// robot model behind an ILK file produced by the front end) are loaded lazily
// when a diagnostic wants to show their source line.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_SUPPORT_SOURCEMGR_H
#define ILK_SUPPORT_SOURCEMGR_H

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace ilk {

/// A position in a source file: file id (see SourceMgr::getFileId), 1-based
/// line and column. File id 0 means "unknown location".
struct Location {
  uint32_t File = 0;
  uint32_t Line = 0;
  uint32_t Col = 0;

  bool isKnown() const { return File != 0; }
  bool operator==(const Location &O) const {
    return File == O.File && Line == O.Line && Col == O.Col;
  }
  bool operator!=(const Location &O) const { return !(*this == O); }
};

class SourceMgr {
public:
  SourceMgr();

  /// Returns the id of a file name, creating it if needed (never 0).
  uint32_t getFileId(std::string_view Name);
  const std::string &getFileName(uint32_t Id) const;

  /// Adds an in-memory buffer under \p Name; returns its file id.
  uint32_t addBuffer(std::string Name, std::string Text);

  /// Reads \p Path ("-" reads standard input, shown as "<stdin>") and adds it.
  /// On failure returns std::nullopt and sets \p Error.
  std::optional<uint32_t> addFile(const std::string &Path, std::string &Error);

  /// The text of a file, loading it from disk on first use when it was only
  /// named. Returns nullptr when the file cannot be read.
  const std::string *getText(uint32_t File);

  /// Converts a byte offset into a location.
  Location getLocation(uint32_t File, size_t Offset);
  /// The byte offset of the start of \p Line (1-based) or npos.
  size_t getLineOffset(uint32_t File, uint32_t Line);
  /// The text of one line without its newline; empty when unavailable.
  std::string_view getLineText(uint32_t File, uint32_t Line);
  /// Files whose text was added or read, in the order they were added.
  const std::vector<uint32_t> &getLoadedFiles() const { return Loaded; }

private:
  struct Buffer {
    std::string Text;
    std::vector<size_t> LineStarts;
    bool Tried = false;
    bool Valid = false;
  };
  Buffer &getBuffer(uint32_t File);
  void indexLines(Buffer &B);

  // Deques: naming a new file must not move the text a lexer is reading.
  std::deque<std::string> Names;
  std::unordered_map<std::string, uint32_t> Ids;
  std::deque<Buffer> Buffers;
  std::vector<uint32_t> Loaded;
};

/// The largest input file ILK reads (256 MiB): more is certainly not a robot
/// model, a query or an ILK module, and reading on would exhaust memory
/// (`ilk-opt /dev/zero`).
constexpr size_t MaxInputBytes = size_t(256) << 20;

/// Reads a whole file ("-" = stdin, which can be read once per process).
/// A UTF-8 byte-order mark is dropped. Returns false and sets \p Error on
/// failure.
bool readFile(const std::string &Path, std::string &Out, std::string &Error);

} // namespace ilk

#endif // ILK_SUPPORT_SOURCEMGR_H
