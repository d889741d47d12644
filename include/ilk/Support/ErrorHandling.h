//===- ErrorHandling.h - Invariants of the compiler -------------*- C++ -*-===//
//
// ILK_ASSERT checks an invariant in every build (assertions are part of the
// product: a broken invariant must stop the compiler, not emit wrong code);
// ilk_unreachable marks code that a covered switch or a verified module never
// reaches. Both print "ILK internal error" with the place and abort. Errors
// in the user's input never come here: they are diagnostics (DiagEngine).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_SUPPORT_ERRORHANDLING_H
#define ILK_SUPPORT_ERRORHANDLING_H

namespace ilk {

/// Reports a broken invariant \p Msg at \p File:\p Line and aborts.
[[noreturn]] void reportInternalError(const char *Msg, const char *File,
                                      unsigned Line);

} // namespace ilk

#define ILK_ASSERT(Cond, Msg)                                                  \
  ((Cond) ? (void)0 : ::ilk::reportInternalError(Msg, __FILE__, __LINE__))

#define ilk_unreachable(Msg) ::ilk::reportInternalError(Msg, __FILE__, __LINE__)

#endif // ILK_SUPPORT_ERRORHANDLING_H
