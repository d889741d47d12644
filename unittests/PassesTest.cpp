//===- PassesTest.cpp - Folding rules and pipeline properties ------------===//
#include "TestUtils.h"
#include "ilk/IR/Verifier.h"
#include "ilk/Passes/Pass.h"

#include <gtest/gtest.h>

using namespace ilk;

namespace {
std::string runPasses(const std::string &Text, const std::string &Pipeline) {
  auto T = parseIR(Text);
  EXPECT_TRUE(T->M) << T->Errors;
  if (!T->M)
    return "";
  PassManager PM;
  std::string Err;
  EXPECT_TRUE(PM.addPipeline(Pipeline, Err)) << Err;
  EXPECT_TRUE(succeeded(PM.run(*T->M, T->Diags)));
  return printIR(*T);
}

std::string scalarFunc(const std::string &Body) {
  return "module @m {\n  func @f(%x: f64, %y: f64) -> (r: f64) {\n" + Body +
         "\n  }\n}\n";
}
} // namespace

TEST(ConstantFold, AlgebraicIdentities) {
  struct Case {
    const char *Body, *Expect;
  } Cases[] = {
      {"%z = const 0 : f64\n %m = mul %x, %z : f64\n return %m",
       "%m = const 0 : f64"},
      {"%o = const 1 : f64\n %m = mul %o, %x : f64\n return %m", "return %x"},
      {"%o = const -1 : f64\n %m = mul %x, %o : f64\n return %m",
       "neg %x : f64"},
      {"%z = const 0 : f64\n %m = add %z, %x : f64\n return %m", "return %x"},
      {"%m = sub %x, %x : f64\n return %m", "const 0 : f64"},
      {"%z = const 0 : f64\n %m = sub %z, %y : f64\n return %m",
       "neg %y : f64"},
      {"%a = neg %x : f64\n %b = neg %a : f64\n return %b", "return %x"},
      {"%o = const 1 : f64\n %m = div %y, %o : f64\n return %m", "return %y"},
      {"%a = const 0.5 : f64\n %b = const 2 : f64\n %m = mul %a, %b : f64\n "
       "%s = sin %m : f64\n return %s",
       "const 0.8414709848078965 : f64"},
  };
  for (const Case &C : Cases) {
    std::string Out = runPasses(scalarFunc(C.Body), "constant-fold,dce");
    EXPECT_NE(Out.find(C.Expect), std::string::npos) << C.Body << "\n" << Out;
  }
}

TEST(ConstantFold, LeavesNonFiniteResultsAlone) {
  std::string Out = runPasses(
      scalarFunc("%z = const 0 : f64\n %o = const 1 : f64\n %d = div %o, %z "
                 ": f64\n return %d"),
      "constant-fold");
  EXPECT_NE(Out.find("div"), std::string::npos) << Out;
}

TEST(CSE, CommutativeOperandsAndDeterminism) {
  std::string In = scalarFunc("%a = mul %x, %y : f64\n %b = mul %y, %x : f64\n"
                              " %c = add %a, %b : f64\n return %c");
  std::string Out = runPasses(In, "cse,dce");
  EXPECT_EQ(Out.find("mul %y, %x"), std::string::npos) << Out;
  EXPECT_NE(Out.find("add %a, %a"), std::string::npos) << Out;
  EXPECT_EQ(runPasses(In, "cse,dce"), Out);
}

// -O1 keeps the numbers of random modules and never grows them; -O2 (which
// lowers to scalars) keeps the numbers too; both are idempotent.
TEST(Pipeline, PipelinesPreserveRandomModules) {
  for (const char *Pipe : {"O1", "O2"}) {
    for (uint64_t Seed = 1; Seed <= 150; ++Seed) {
      std::string Text = randomModuleText(Seed);
      auto A = parseIR(Text), B = parseIR(Text);
      ASSERT_TRUE(A->M && B->M) << A->Errors;
      PassManager PM;
      PM.add(Pipe);
      ASSERT_TRUE(succeeded(PM.run(*B->M, B->Diags)))
          << Pipe << " seed " << Seed;
      std::mt19937_64 G(Seed);
      for (size_t I = 0; I < A->M->Functions.size(); ++I) {
        auto In = randomArgs(*A->M->Functions[I], G);
        auto OA = evaluate(*A->M, *A->M->Functions[I], In);
        auto OB = evaluate(*B->M, *B->M->Functions[I], In);
        EXPECT_LE(maxRelDiff(OA, OB), 1e-12) << Pipe << " seed " << Seed;
        if (std::string(Pipe) == "O1") {
          EXPECT_LE(B->M->Functions[I]->Body.size(),
                    A->M->Functions[I]->Body.size());
        }
      }
      std::string Once = printIR(*B);
      PassManager Again;
      Again.add(Pipe);
      ASSERT_TRUE(succeeded(Again.run(*B->M, B->Diags)));
      EXPECT_EQ(printIR(*B), Once) << Pipe << " seed " << Seed;
    }
  }
}
