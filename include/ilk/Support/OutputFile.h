//===- OutputFile.h - Writing outputs safely --------------------*- C++ -*-===//
//
// How every tool writes a file named by -o:
//  - "-" is standard output;
//  - a regular file (or a new one) is replaced atomically: the text goes to a
//    temporary file in the same directory, which is renamed over it, keeping
//    the old file's permissions; an interrupt removes the temporary;
//  - a symbolic link is followed: its target is written that way and the
//    link stays;
//  - a device, FIFO or other special file is opened and written in place
//    (`-o /dev/null`, `-o /dev/stdout`, a pipe);
//  - a directory, or a path ending in '/', is an error.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_SUPPORT_OUTPUTFILE_H
#define ILK_SUPPORT_OUTPUTFILE_H

#include <string>
#include <string_view>

namespace ilk {

/// Writes \p Data to \p Path as described above. Returns false and sets
/// \p Error (which names the path) on failure; nothing is changed then.
bool writeOutputFile(const std::string &Path, std::string_view Data,
                     std::string &Error);

/// Follows symbolic links from \p Path to the path they finally name (which
/// need not exist). False with \p Error on a loop or an unreadable link.
bool resolveSymlinks(const std::string &Path, std::string &Out,
                     std::string &Error);

} // namespace ilk

#endif // ILK_SUPPORT_OUTPUTFILE_H
