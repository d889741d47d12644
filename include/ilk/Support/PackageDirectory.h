//===- PackageDirectory.h - Replacing a generated directory -----*- C++ -*-===//
//
// A package directory (ilkc -o DIR, ilk-translate --emit-eigen -o DIR) is
// replaced as a whole, in steps that can each be undone:
//   stage    put back a package an interrupted run moved aside, check that
//            DIR may be replaced, remove what interrupted runs left next to
//            it (only directories with the marker), write the files into a
//            temporary sibling;
//   install  move the previous DIR aside and the new one into place (two
//            renames with interrupts blocked between them);
//   commit   delete the previous package; or
//   rollback put the previous package back.
// ilkc --build builds and tests between install and commit, so a failing
// build keeps the previous package (CMake build trees cannot be moved, so
// the build happens where the package will stay).
//
// DIR may be replaced only when it does not exist, is empty, or is an ILK
// package: it holds the marker file `.ilk-package` (written into every
// package; it lists the generated files) and nothing but the files it lists,
// `build/` and `build-configure.log`. Anything else is refused, untouched.
// Interrupting signals are deferred while a PackageDirectory is alive
// (Signals.h): the owner polls sys::interrupted() and rolls back.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_SUPPORT_PACKAGEDIRECTORY_H
#define ILK_SUPPORT_PACKAGEDIRECTORY_H

#include "ilk/Support/Signals.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ilk {

/// Files by path relative to a package directory.
using FileMap = std::map<std::string, std::string>;

/// The marker file's name.
extern const char *const PackageMarkerName;

class PackageDirectory {
public:
  /// \p Dir as given by the user; trailing slashes are ignored and a
  /// symbolic link is followed.
  explicit PackageDirectory(const std::string &Dir);
  ~PackageDirectory(); ///< rolls back unless committed
  PackageDirectory(const PackageDirectory &) = delete;
  PackageDirectory &operator=(const PackageDirectory &) = delete;

  bool stage(const FileMap &Files, std::string &Error);
  bool install(std::string &Error);
  void commit();
  void rollback();

  /// After install(): whether DIR existed before (rollback() puts it back)
  /// or rollback() leaves nothing there.
  bool replacedExisting() const { return !Old.empty(); }
  /// The directory that is written (normalized, links resolved).
  const std::string &path() const { return Target; }
  /// What stage() did besides staging (e.g. restored an interrupted run's
  /// package), for the tool to print as notes.
  const std::vector<std::string> &notes() const { return Notes; }

private:
  bool checkReplaceable(const FileMap &Files, std::string &Error);
  void restoreInterrupted();
  void cleanLeftovers();

  std::string Given, Target, Tmp, Old;
  enum class State { Empty, Staged, Installed, Done } St = State::Empty;
  std::vector<std::string> Notes;
  sys::DeferSignals Defer;
};

/// Stages, installs and commits \p Files into \p Dir.
bool writePackageDirectory(const std::string &Dir, const FileMap &Files,
                           std::string &Error,
                           std::vector<std::string> *Notes = nullptr);

/// True when \p Path is \p Dir or lies inside it (after resolving both).
bool isPathWithin(const std::string &Path, const std::string &Dir);

/// True when \p A and \p B name the same file (both must exist), or the
/// same path once normalized.
bool isSameFile(const std::string &A, const std::string &B);

} // namespace ilk

#endif // ILK_SUPPORT_PACKAGEDIRECTORY_H
