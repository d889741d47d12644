//===- ErrorHandling.cpp - Invariants of the compiler ---------------------===//
#include "ilk/Support/ErrorHandling.h"

#include <cstdio>
#include <cstdlib>

void ilk::reportInternalError(const char *Msg, const char *File,
                              unsigned Line) {
  std::fflush(stdout);
  std::fprintf(stderr,
               "ILK internal error: %s\n  at %s:%u\nThis is a bug in ILK; "
               "please report it with the input that triggers it.\n",
               Msg, File, Line);
  std::abort();
}
