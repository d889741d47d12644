//===- SourceMgr.cpp - Source buffers and locations -----------------------===//
#include "ilk/Support/SourceMgr.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <iterator>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

using namespace ilk;

SourceMgr::SourceMgr() {
  // File id 0 is reserved for "unknown".
  Names.emplace_back("<unknown>");
  Buffers.emplace_back();
}

uint32_t SourceMgr::getFileId(std::string_view Name) {
  auto It = Ids.find(std::string(Name));
  if (It != Ids.end())
    return It->second;
  uint32_t Id = Names.size();
  Names.emplace_back(Name);
  Buffers.emplace_back();
  Ids.emplace(std::string(Name), Id);
  return Id;
}

const std::string &SourceMgr::getFileName(uint32_t Id) const {
  return Id < Names.size() ? Names[Id] : Names[0];
}

void SourceMgr::indexLines(Buffer &B) {
  B.LineStarts.clear();
  B.LineStarts.push_back(0);
  for (size_t I = 0, E = B.Text.size(); I != E; ++I)
    if (B.Text[I] == '\n')
      B.LineStarts.push_back(I + 1);
}

uint32_t SourceMgr::addBuffer(std::string Name, std::string Text) {
  if (Text.compare(0, 3, "\xEF\xBB\xBF") == 0)
    Text.erase(0, 3); // a byte-order mark, as readFile drops it
  uint32_t Id = getFileId(Name);
  Buffer &B = Buffers[Id];
  B.Text = std::move(Text);
  B.Tried = B.Valid = true;
  indexLines(B);
  if (std::find(Loaded.begin(), Loaded.end(), Id) == Loaded.end())
    Loaded.push_back(Id);
  return Id;
}

std::optional<uint32_t> SourceMgr::addFile(const std::string &Path,
                                           std::string &Error) {
  std::string Text;
  if (!readFile(Path, Text, Error))
    return std::nullopt;
  return addBuffer(Path == "-" ? "<stdin>" : Path, std::move(Text));
}

SourceMgr::Buffer &SourceMgr::getBuffer(uint32_t File) {
  if (File >= Buffers.size())
    return Buffers[0];
  Buffer &B = Buffers[File];
  if (!B.Tried && File != 0) {
    B.Tried = true;
    std::string Err;
    const std::string &Name = Names[File];
    if (Name != "<stdin>" && readFile(Name, B.Text, Err)) {
      B.Valid = true;
      indexLines(B);
    }
  }
  return B;
}

const std::string *SourceMgr::getText(uint32_t File) {
  Buffer &B = getBuffer(File);
  return B.Valid ? &B.Text : nullptr;
}

Location SourceMgr::getLocation(uint32_t File, size_t Offset) {
  Buffer &B = getBuffer(File);
  if (!B.Valid)
    return Location{File, 0, 0};
  auto It = std::upper_bound(B.LineStarts.begin(), B.LineStarts.end(), Offset);
  size_t Line = It - B.LineStarts.begin();
  size_t Col = Offset - B.LineStarts[Line - 1] + 1;
  return Location{File, uint32_t(Line), uint32_t(Col)};
}

size_t SourceMgr::getLineOffset(uint32_t File, uint32_t Line) {
  Buffer &B = getBuffer(File);
  if (!B.Valid || Line == 0 || Line > B.LineStarts.size())
    return std::string::npos;
  return B.LineStarts[Line - 1];
}

std::string_view SourceMgr::getLineText(uint32_t File, uint32_t Line) {
  size_t Start = getLineOffset(File, Line);
  if (Start == std::string::npos)
    return {};
  const std::string &T = Buffers[File].Text;
  size_t End = T.find('\n', Start);
  if (End == std::string::npos)
    End = T.size();
  if (End > Start && T[End - 1] == '\r')
    --End;
  return std::string_view(T).substr(Start, End - Start);
}

/// Drops a UTF-8 byte-order mark: every input format accepts one.
static void stripByteOrderMark(std::string &Text) {
  if (Text.compare(0, 3, "\xEF\xBB\xBF") == 0)
    Text.erase(0, 3);
}

static bool StdinTaken = false;

bool ilk::readFile(const std::string &Path, std::string &Out,
                   std::string &Error) {
  auto TooLarge = [&]() {
    Error = "'" + (Path == "-" ? std::string("<stdin>") : Path) +
            "' is larger than " + std::to_string(MaxInputBytes >> 20) +
            " MiB, the largest input ILK reads";
    Out.clear();
    return false;
  };
  char Buf[65536];
  Out.clear();
  if (Path == "-") {
    if (StdinTaken) {
      Error = "standard input ('-') is named twice: it can be read only once";
      return false;
    }
    StdinTaken = true;
    std::cin.clear();
    while (std::cin.read(Buf, sizeof Buf) || std::cin.gcount() > 0) {
      Out.append(Buf, size_t(std::cin.gcount()));
      if (Out.size() > MaxInputBytes)
        return TooLarge();
    }
    if (std::cin.bad()) {
      Error = "cannot read standard input";
      return false;
    }
    stripByteOrderMark(Out);
    return true;
  }
  struct stat St;
  if (stat(Path.c_str(), &St) == 0 && S_ISDIR(St.st_mode)) {
    Error = "'" + Path + "' is a directory";
    return false;
  }
  FILE *F = std::fopen(Path.c_str(), "rb");
  if (!F) {
    Error = "cannot open '" + Path + "': " + std::strerror(errno);
    return false;
  }
  size_t N;
  while ((N = std::fread(Buf, 1, sizeof(Buf), F)) > 0) {
    Out.append(Buf, N);
    if (Out.size() > MaxInputBytes) {
      std::fclose(F);
      return TooLarge();
    }
  }
  bool Bad = std::ferror(F);
  std::fclose(F);
  if (Bad) {
    Error = "cannot read '" + Path + "'";
    return false;
  }
  stripByteOrderMark(Out);
  return true;
}
