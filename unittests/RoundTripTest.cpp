//===- RoundTripTest.cpp - Printer and parser on random modules ----------===//
#include "TestUtils.h"

#include <gtest/gtest.h>

using namespace ilk;

// Print then parse is the identity on random valid modules, and the parsed
// module computes exactly what the original does.
TEST(RoundTrip, RandomModules) {
  for (uint64_t Seed = 1; Seed <= 200; ++Seed) {
    std::string Text = randomModuleText(Seed);
    auto A = parseIR(Text);
    ASSERT_TRUE(A->M) << "seed " << Seed << ":\n" << A->Errors << "\n" << Text;
    std::string P1 = printIR(*A);
    auto B = parseIR(P1);
    ASSERT_TRUE(B->M) << B->Errors << "\n" << P1;
    EXPECT_EQ(printIR(*B), P1) << "seed " << Seed;
    std::mt19937_64 G(Seed);
    for (size_t I = 0; I < A->M->Functions.size(); ++I) {
      auto In = randomArgs(*A->M->Functions[I], G);
      auto OA = evaluate(*A->M, *A->M->Functions[I], In);
      auto OB = evaluate(*B->M, *B->M->Functions[I], In);
      ASSERT_FALSE(OA.empty());
      EXPECT_EQ(maxRelDiff(OA, OB), 0.0) << "seed " << Seed;
    }
  }
}
