//===- SupportTest.cpp - Source manager, diagnostics, formatting ----------===//
#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/Escape.h"
#include "ilk/Support/Format.h"
#include "ilk/Support/PtrMap.h"
#include "ilk/Support/SHA256.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <random>
#include <sstream>

using namespace ilk;

TEST(Format, ShortestDoubleRoundTrips) {
  std::mt19937_64 G(7);
  for (int I = 0; I < 10000; ++I) {
    double V;
    uint64_t Bits = G();
    std::memcpy(&V, &Bits, sizeof(V));
    if (!std::isfinite(V))
      continue;
    std::string S = formatDouble(V);
    auto Back = parseDouble(S);
    ASSERT_TRUE(Back.has_value()) << S;
    EXPECT_EQ(std::memcmp(&V, &*Back, sizeof(V)), 0) << S;
  }
  EXPECT_EQ(formatDouble(0.13585), "0.13585");
  EXPECT_EQ(formatDouble(-0.0), "-0"); // ILK text keeps the sign of zero
  EXPECT_EQ(formatNumber(-0.0), "0");  // people's text does not
  EXPECT_EQ(formatNumber(-1.5), "-1.5");
  EXPECT_EQ(formatDouble(1.0), "1");
}

// What JSON parsers read back: quotes, backslashes, control characters and
// bytes that are not UTF-8 escaped, UTF-8 kept.
TEST(Escape, JsonString) {
  EXPECT_EQ(jsonString("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(jsonString("x\ny\t"), "\"x\\u000ay\\u0009\"");
  EXPECT_EQ(jsonString("\xC3\xA9"), "\"\xC3\xA9\"");
  EXPECT_EQ(jsonString("\xFF"), "\"\\u00ff\"");
}

// FIPS 180-4's examples (one and two blocks), the padding's edge at 55 and
// 56 bytes, and a million 'a's (many blocks).
TEST(SHA256, MatchesPublishedDigests) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca"
                           "495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9"
                              "cb410ff61f20015ad");
  EXPECT_EQ(
      sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
      "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(55, 'a')),
            "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(sha256Hex(std::string(56, 'a')),
            "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Format, ParseDoubleRejectsBadText) {
  EXPECT_FALSE(parseDouble("1e999").has_value()); // overflow
  EXPECT_FALSE(parseDouble("nan").has_value());
  EXPECT_FALSE(parseDouble("inf").has_value());
  EXPECT_FALSE(parseDouble("1.5x").has_value());
  EXPECT_FALSE(parseDouble("").has_value());
  EXPECT_FALSE(parseDouble("1e").has_value());
  EXPECT_EQ(*parseDouble(".5"), 0.5);
  EXPECT_EQ(*parseDouble("-2."), -2.0);
  EXPECT_EQ(*parseDouble("+3e-2"), 0.03);
  EXPECT_FALSE(parseInt("99999999999999999999").has_value());
  EXPECT_EQ(*parseInt("-12"), -12);
}

TEST(Format, ClosestMatchFindsTypos) {
  std::vector<std::string> C = {"fr_wrist_3", "fr_wrist_2", "fr_base"};
  EXPECT_EQ(closestMatch("fr_wrsit_3", C), "fr_wrist_3");
  EXPECT_EQ(closestMatch("fr_bse", C), "fr_base");
  EXPECT_EQ(closestMatch("completely_else", C), "");
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
}

TEST(SourceMgr, LineAndColumn) {
  SourceMgr SM;
  uint32_t F = SM.addBuffer("x.ilk", "ab\ncde\n\nf");
  Location L = SM.getLocation(F, 4); // 'd'
  EXPECT_EQ(L.Line, 2u);
  EXPECT_EQ(L.Col, 2u);
  EXPECT_EQ(SM.getLineText(F, 2), "cde");
  EXPECT_EQ(SM.getLineText(F, 3), "");
  EXPECT_EQ(SM.getLocation(F, 9).Line, 4u);
}

TEST(Diagnostics, PrintsLocationSourceLineAndCaret) {
  SourceMgr SM;
  uint32_t F = SM.addBuffer("m.ilk", "first\n\tsecond line\n");
  DiagEngine D(SM);
  std::ostringstream OS;
  D.setOutput(&OS);
  {
    auto E = D.error(Location{F, 2, 4});
    E << "bad thing " << 42;
    E.attachNote(Location{F, 1, 1}) << "see here";
  }
  EXPECT_EQ(OS.str(), "m.ilk:2:4: error: bad thing 42\n"
                      "\tsecond line\n"
                      "\t  ^\n"
                      "m.ilk:1:1: note: see here\n"
                      "first\n"
                      "^\n");
  EXPECT_EQ(D.getNumErrors(), 1u);
}

TEST(Diagnostics, VerifierMatchesAndReportsMismatches) {
  SourceMgr SM;
  uint32_t F = SM.addBuffer("v.ilk", "// expected-error @+1 {{oops}}\n"
                                     "line two\n"
                                     "line three // expected-warning {{hm}}\n");
  DiagEngine D(SM);
  {
    DiagVerifier V(D);
    D.error(Location{F, 2, 1}) << "an oops happened";
    D.warning(Location{F, 3, 1}) << "hm, hm";
    EXPECT_TRUE(succeeded(V.finish()));
  }
  DiagEngine D2(SM);
  DiagVerifier V2(D2);
  D2.error(Location{F, 3, 1}) << "an oops happened"; // wrong line
  testing::internal::CaptureStderr();
  EXPECT_TRUE(failed(V2.finish()));
  std::string Err = testing::internal::GetCapturedStderr();
  EXPECT_NE(Err.find("unexpected error: an oops happened"), std::string::npos);
  EXPECT_NE(Err.find("expected error \"oops\" was not produced"),
            std::string::npos);
  EXPECT_NE(Err.find("expected warning \"hm\" was not produced"),
            std::string::npos);
}

TEST(Support, PtrMapBehavesLikeAMap) {
  // Many keys force several rehashes; every value must survive them.
  std::vector<int> Objects(5000);
  PtrMap<int, size_t> M;
  for (size_t I = 0; I < Objects.size(); I += 2)
    M[&Objects[I]] = I;
  EXPECT_EQ(M.size(), 2500u);
  for (size_t I = 0; I < Objects.size(); ++I) {
    const size_t *V = M.lookup(&Objects[I]);
    if (I % 2) {
      EXPECT_EQ(V, nullptr);
    } else {
      ASSERT_NE(V, nullptr);
      EXPECT_EQ(*V, I);
    }
  }
  EXPECT_FALSE(M.insert(&Objects[0], 7));
  EXPECT_EQ(*M.lookup(&Objects[0]), 0u);
  EXPECT_TRUE(M.insert(&Objects[1], 7));
  EXPECT_EQ(M[&Objects[1]], 7u);
  PtrSet<int> S;
  EXPECT_TRUE(S.insert(&Objects[3]));
  EXPECT_FALSE(S.insert(&Objects[3]));
  EXPECT_TRUE(S.count(&Objects[3]));
  EXPECT_FALSE(S.count(&Objects[4]));
  PtrMap<int, int> Empty;
  EXPECT_EQ(Empty.lookup(&Objects[0]), nullptr);
}

// User text in Python strings: quotes and backslashes escaped, control
// characters and invalid UTF-8 as escapes, valid UTF-8 kept.
TEST(Escape, PythonStringText) {
  EXPECT_EQ(pythonStringText("we\"ird\\dir"), "we\\\"ird\\\\dir");
  EXPECT_EQ(pythonStringText("a\nb\tc"), "a\\nb\\x09c");
  EXPECT_EQ(pythonStringText("\"\"\""), "\\\"\\\"\\\"");
  EXPECT_EQ(pythonStringText("caf\xc3\xa9"), "caf\xc3\xa9");
  EXPECT_EQ(pythonStringText("\xff"), "\\xff");
}
