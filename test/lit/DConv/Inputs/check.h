// Checks for the dconv harnesses: count checks, print each mismatch.
#ifndef DCONV_CHECK_H
#define DCONV_CHECK_H
#include <math.h>
#include <stdio.h>
static int Checks, Failures;
#define EXPECT_NEAR(A, B, TOL)                                                 \
  do {                                                                         \
    double A_ = (double)(A), B_ = (double)(B);                                 \
    ++Checks;                                                                  \
    if (!(fabs(A_ - B_) <= (TOL))) {                                           \
      ++Failures;                                                              \
      printf("%s:%d: %s = %.17g, expected %.17g\n", __FILE__, __LINE__, #A,    \
             A_, B_);                                                          \
    }                                                                          \
  } while (0)
#define EXPECT_EQ(A, B) EXPECT_NEAR(A, B, 0.0)
static int report(const char *Name) {
  printf("%s: %d checks, %d failures\n", Name, Checks, Failures);
  return Failures != 0;
}
#endif
