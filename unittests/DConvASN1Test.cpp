//===- DConvASN1Test.cpp - ASN.1 reader and data view writer --------------===//
#include "ilk/DConv/ASN1.h"
#include "ilk/DConv/DataView.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>

using namespace ilk;
using namespace ilk::asn1;

namespace {
/// A schema with the diagnostics of reading and checking it collected.
struct Fixture {
  SourceMgr SM;
  DiagEngine Diags{SM};
  Schema S;
  std::vector<Diagnostic> Got;

  Fixture() {
    Diags.setHandler([this](const Diagnostic &D) { Got.push_back(D); });
  }
  bool parse(const std::string &Name, const std::string &Text) {
    return succeeded(S.parseFile(SM, Diags, SM.addBuffer(Name, Text)));
  }
  /// Reads every .asn file of \p Dir (in name order); false if missing.
  bool parseDir(const std::string &Dir) {
    namespace fs = std::filesystem;
    if (!fs::is_directory(Dir))
      return false;
    std::vector<std::string> Files;
    for (const auto &E : fs::directory_iterator(Dir))
      if (E.path().extension() == ".asn")
        Files.push_back(E.path().string());
    std::sort(Files.begin(), Files.end());
    for (const std::string &F : Files) {
      std::string Err;
      auto Id = SM.addFile(F, Err);
      EXPECT_TRUE(Id.has_value()) << Err;
      if (Id) {
        EXPECT_TRUE(succeeded(S.parseFile(SM, Diags, *Id))) << F;
      }
    }
    return !Files.empty();
  }
  const TypeAssignment *find(const std::string &Q, const Module **M) {
    return S.findQualified(Q, Location(), Diags, M);
  }
  std::shared_ptr<const Type> resolve(const std::string &Q) {
    const Module *M = nullptr;
    const TypeAssignment *TA = find(Q, &M);
    return TA ? S.resolveAssignment(*M, *TA, Diags) : nullptr;
  }
  std::string errors() const {
    std::string E;
    for (const Diagnostic &D : Got)
      E += std::to_string(D.Loc.Line) + ":" + std::to_string(D.Loc.Col) + ": " +
           D.Message + "\n";
    return E;
  }
};

std::string dataDir(const std::string &P) {
  return std::string(ILK_SHARED_DATA_DIR) + "/" + P;
}

double num(const std::optional<Bound> &B) {
  return B && B->Number ? *B->Number : -12345;
}
} // namespace

TEST(DConvASN1, ReadsTheSharedDataViews) {
  for (const char *D : {"dconv/test1/asn", "taste/asn"}) {
    Fixture F;
    if (!F.parseDir(dataDir(D)))
      GTEST_SKIP() << "no " << dataDir(D);
    EXPECT_EQ(F.S.getModules().size(), 4u) << D;
    EXPECT_TRUE(F.Got.empty()) << F.errors();
    std::string Sum = printSchemaSummary(F.S);
    EXPECT_NE(Sum.find("TASTE-ExtendedTypes.T-String ::= T-StringP\n"),
              std::string::npos);
    EXPECT_NE(Sum.find("Base-Types.Wrappers-Vector3d ::= SEQUENCE\n"
                       "  data SEQUENCE OF T-Double\n"),
              std::string::npos);
    EXPECT_EQ(Sum.find("numT-String"), std::string::npos); // a value
  }
  Fixture F;
  ASSERT_TRUE(F.parseDir(dataDir("dconv/test1/asn")));
  EXPECT_TRUE(succeeded(F.S.check(F.Diags))) << F.errors();
}

TEST(DConvASN1, ResolvesWrappersQuaterniond) {
  Fixture F;
  if (!F.parseDir(dataDir("dconv/test1/asn")))
    GTEST_SKIP();
  auto T = F.resolve("Base-Types.Wrappers-Quaterniond");
  ASSERT_TRUE(T) << F.errors();
  EXPECT_EQ(T->K, Type::Sequence);
  EXPECT_EQ(T->AssignedName, "Wrappers-Quaterniond");
  EXPECT_EQ(T->AssignedModule, "Base-Types");
  ASSERT_EQ(T->Fields.size(), 2u);
  const Field &Im = T->Fields[0], &Re = T->Fields[1];
  EXPECT_EQ(Im.Name, "im");
  ASSERT_EQ(Im.Ty->K, Type::SequenceOf);
  EXPECT_EQ(num(Im.Ty->SizeMin), 1);
  EXPECT_EQ(num(Im.Ty->SizeMax), 3);
  ASSERT_TRUE(Im.Ty->Element);
  EXPECT_EQ(Im.Ty->Element->K, Type::Real);
  EXPECT_EQ(Im.Ty->Element->AssignedName, "T-Double");
  EXPECT_EQ(Im.Ty->Element->AssignedModule, "TASTE-ExtendedTypes");
  EXPECT_EQ(num(Im.Ty->Element->Max), 1.7976931348623157e308);
  EXPECT_EQ(Re.Name, "re");
  EXPECT_EQ(Re.Ty->K, Type::Real);
  // The way dconv asks: the assignment's own type.
  const Module *M = nullptr;
  const TypeAssignment *TA = F.find("Base-Types.Wrappers-Quaterniond", &M);
  ASSERT_TRUE(TA);
  auto U = F.S.resolve(*M, *TA->Ty, F.Diags);
  ASSERT_TRUE(U);
  EXPECT_EQ(U->Fields.size(), 2u);
  EXPECT_TRUE(F.Got.empty()) << F.errors();
}

TEST(DConvASN1, ParameterizedStringIsAnOctetString) {
  Fixture F;
  if (!F.parseDir(dataDir("taste/asn")))
    GTEST_SKIP();
  auto T = F.resolve("TASTE-ExtendedTypes.T-String");
  ASSERT_TRUE(T) << F.errors();
  EXPECT_EQ(T->K, Type::OctetString);
  EXPECT_EQ(num(T->SizeMin), 0);
  EXPECT_EQ(num(T->SizeMax), 60);
  EXPECT_EQ(T->AssignedName, "T-String");
  // Aliases resolve to their target, named after the outermost alias.
  auto D = F.resolve("UserDefs-Base-Types.DummyBase-T");
  ASSERT_TRUE(D);
  EXPECT_EQ(D->K, Type::Integer);
  EXPECT_EQ(D->AssignedName, "DummyBase-T");
  EXPECT_EQ(num(D->Max), 4294967295.0);
}

TEST(DConvASN1, CheckReportsTheUndefinedQuaterniondOfMyBase) {
  Fixture F;
  if (!F.parseDir(dataDir("taste/asn")))
    GTEST_SKIP();
  EXPECT_TRUE(failed(F.S.check(F.Diags)));
  ASSERT_EQ(F.Got.size(), 1u) << F.errors();
  const Diagnostic &D = F.Got[0];
  EXPECT_EQ(D.Message, "unknown type 'Wrappers-Quaterniond'");
  EXPECT_NE(F.SM.getFileName(D.Loc.File).find("mybase.asn"), std::string::npos);
  EXPECT_EQ(D.Loc.Line, 25u);
  EXPECT_EQ(D.Loc.Col, 18u);
  // The rest of the module is usable.
  EXPECT_TRUE(F.resolve("Base-Types.Quaterniond"));
  EXPECT_TRUE(F.resolve("Base-Types.Wrappers-Vector3d"));
  EXPECT_FALSE(F.resolve("Base-Types.Base-Pose"));
}

TEST(DConvASN1, CyclesAreReportedOnce) {
  Fixture F;
  ASSERT_TRUE(F.parse("c.asn", "M DEFINITIONS ::= BEGIN\n"
                               "A ::= B\n"
                               "B ::= A\n"
                               "C ::= SEQUENCE { x C }\n"
                               "D ::= SEQUENCE { y SEQUENCE OF E }\n"
                               "E ::= D\n"
                               "Fine ::= INTEGER\n"
                               "END\n"));
  EXPECT_TRUE(failed(F.S.check(F.Diags)));
  EXPECT_EQ(F.errors(), "3:7: cyclic type reference: A -> B -> A\n"
                        "4:20: cyclic type reference: C -> C\n"
                        "6:7: cyclic type reference: D -> E -> D\n");
  F.Got.clear();
  EXPECT_FALSE(F.resolve("M.B"));
  EXPECT_EQ(F.errors(), "2:7: cyclic type reference: B -> A -> B\n");
  EXPECT_TRUE(F.resolve("M.Fine"));
}

TEST(DConvASN1, ImportsNeedTheirModulesAndNames) {
  Fixture F;
  ASSERT_TRUE(F.parse("i.asn", "M DEFINITIONS ::= BEGIN\n"
                               "IMPORTS X, Y FROM Nope Z, W FROM N;\n"
                               "A ::= SEQUENCE { a X, b Z, c W, d Nope.Q }\n"
                               "END\n"
                               "N DEFINITIONS ::= BEGIN\n"
                               "Z ::= REAL\n"
                               "END\n"));
  EXPECT_TRUE(failed(F.S.check(F.Diags)));
  // Each problem once: not again where A uses X or W.
  EXPECT_EQ(F.errors(), "2:19: unknown module 'Nope' in IMPORTS\n"
                        "2:27: 'W' is not defined in module 'N'\n"
                        "3:35: unknown module 'Nope'\n");
  F.Got.clear();
  const Module *M = F.S.findModule("M");
  ASSERT_TRUE(M);
  const Module *Where = nullptr;
  EXPECT_TRUE(F.S.lookup(*M, "Z", &Where));
  EXPECT_EQ(Where, F.S.findModule("N"));
  EXPECT_FALSE(F.S.lookup(*M, "X"));
  EXPECT_FALSE(F.resolve("M.A"));
  EXPECT_EQ(F.errors(),
            "3:20: type 'X' is imported from unknown module 'Nope'\n"
            "3:30: type 'W' is not defined in module 'N'\n"
            "3:35: unknown module 'Nope'\n");
}

TEST(DConvASN1, SyntaxErrorsAreLocated) {
  Fixture F;
  EXPECT_FALSE(F.parse("s.asn", "M DEFINITIONS ::= BEGIN\n"
                                "A ::= SEQUENCE {\n"
                                "  a INTEGER (0 .. 5),\n"
                                "  b REAL (0 ..),\n"
                                "}\n"
                                "END\n"));
  EXPECT_EQ(F.errors(),
            "4:15: expected a number, MIN, MAX or a value name, found ')'\n");
  EXPECT_TRUE(F.S.getModules().empty()); // nothing of a broken file

  struct Case {
    const char *Text, *Error;
  } Cases[] = {
      {"", "1:1: expected a module definition ('Name DEFINITIONS ::= BEGIN "
           "... END'), found end of input\n"},
      {"M DEFINITIONS ::= BEGIN\nA ::= REAL (0 .. 1e400)\nEND\n",
       "2:18: number '1e400' is out of the range of a double\n"},
      {"M DEFINITIONS ::= BEGIN\n/* a /* nested */\nA ::= REAL\nEND\n",
       "2:1: unterminated '/*' comment\n"},
      {"M DEFINITIONS ::= BEGIN\nA- ::= REAL\nEND\n",
       "2:2: an identifier cannot end with '-'\n"},
      {"M DEFINITIONS ::= BEGIN\na ::= REAL\nEND\n",
       "2:1: type names start with an upper-case letter: 'a'\n"},
      {"M DEFINITIONS ::= BEGIN\nA ::= SET OF REAL\nEND\n",
       "2:7: ASN.1 type 'SET' is not supported (ILK reads REAL, INTEGER, "
       "BOOLEAN, ENUMERATED, SEQUENCE, SEQUENCE OF, CHOICE and OCTET "
       "STRING)\n"},
      {"M DEFINITIONS ::= BEGIN\nA ::= OCTET STRING (1 .. 2)\nEND\n",
       "2:20: a value range does not apply to OCTET STRING\n"},
      {"M DEFINITIONS ::= BEGIN\nA ::= SEQUENCE { a REAL DEFAULT 1 }\nEND\n",
       "2:25: DEFAULT values are not supported\n"},
      {"M DEFINITIONS ::= BEGIN\nA ::= REAL\n", // no END
       "3:1: expected a type or value assignment or 'END', found end of "
       "input\n"},
  };
  for (const Case &C : Cases) {
    Fixture G;
    EXPECT_FALSE(G.parse("x.asn", C.Text)) << C.Text;
    EXPECT_EQ(G.errors(), C.Error) << C.Text;
  }
}

TEST(DConvASN1, DuplicatesAreReportedWithTheFirst) {
  Fixture F;
  EXPECT_FALSE(F.parse("d.asn", "M DEFINITIONS ::= BEGIN\n"
                                "A ::= SEQUENCE { x REAL, x INTEGER }\n"
                                "A ::= REAL\n"
                                "END\n"
                                "M DEFINITIONS ::= BEGIN\nEND\n"));
  ASSERT_EQ(F.Got.size(), 3u) << F.errors();
  EXPECT_EQ(F.errors(), "2:26: duplicate field 'x'\n"
                        "3:1: duplicate assignment 'A' in module 'M'\n"
                        "5:1: duplicate module 'M'\n");
  for (const Diagnostic &D : F.Got) {
    ASSERT_EQ(D.Notes.size(), 1u);
    EXPECT_EQ(D.Notes[0].Message, "first defined here");
  }
  EXPECT_EQ(F.Got[2].Notes[0].Loc.Line, 1u);
  EXPECT_EQ(F.S.getModules().size(), 1u); // the first M, not the second
}

TEST(DConvASN1, LexicalCornersAndEnumeratedValues) {
  Fixture F;
  ASSERT_TRUE(F.parse(
      "l.asn",
      "M { iso(1) 2 } DEFINITIONS AUTOMATIC TAGS ::= BEGIN\n"
      "EXPORTS ALL;\n"
      "---- a section: three or more hyphens open a comment ----\n"
      "E ::= ENUMERATED { a, b(5), c, d(-1) } -- closed -- F ::= BOOLEAN\n"
      "/* nested /* block */ comments */ G ::= SEQUENCE SIZE(2) OF INTEGER\n"
      "H ::= SEQUENCE (SIZE(1..n)) OF M.F\n"
      "n INTEGER ::= 4\n"
      "R ::= REAL (-1.5e+2 .. 2.E3)\n"
      "END\n"))
      << F.errors();
  auto E = F.resolve("M.E");
  ASSERT_TRUE(E);
  std::vector<std::pair<std::string, long long>> Items = {
      {"a", 0}, {"b", 5}, {"c", 1}, {"d", -1}}; // X.680 19.3
  EXPECT_EQ(E->Items, Items);
  EXPECT_TRUE(F.resolve("M.F"));
  auto G = F.resolve("M.G");
  ASSERT_TRUE(G);
  EXPECT_EQ(num(G->SizeMin), 2);
  EXPECT_EQ(num(G->SizeMax), 2);
  auto H = F.resolve("M.H");
  ASSERT_TRUE(H);
  EXPECT_EQ(num(H->SizeMax), 4);
  EXPECT_EQ(H->SizeMax->ValueRef, "n");
  EXPECT_EQ(H->Element->K, Type::Boolean);
  auto R = F.resolve("M.R");
  ASSERT_TRUE(R);
  EXPECT_EQ(num(R->Min), -150);
  EXPECT_EQ(num(R->Max), 2000);
  EXPECT_TRUE(succeeded(F.S.check(F.Diags))) << F.errors();
}

TEST(DConvASN1, DeepNestingIsAnErrorNotACrash) {
  std::string Deep = "M DEFINITIONS ::= BEGIN\nA ::= ";
  for (int I = 0; I < 200; ++I)
    Deep += "SEQUENCE { a ";
  Fixture F;
  EXPECT_FALSE(F.parse("deep.asn", Deep + "REAL }\nEND\n"));
  ASSERT_EQ(F.Got.size(), 1u);
  EXPECT_EQ(F.Got[0].Message, "type nested too deeply (more than 100 levels)");

  // A chain of aliases longer than MaxResolveDepth.
  std::string Chain = "M DEFINITIONS ::= BEGIN\n";
  for (int I = 0; I < 600; ++I)
    Chain += "A" + std::to_string(I) + " ::= A" + std::to_string(I + 1) + "\n";
  Chain += "A600 ::= REAL\nEND\n";
  Fixture G;
  ASSERT_TRUE(G.parse("chain.asn", Chain));
  EXPECT_FALSE(G.resolve("M.A0"));
  ASSERT_EQ(G.Got.size(), 1u);
  EXPECT_EQ(G.Got[0].Message, "type nesting too deep (more than 500 levels, "
                              "counting references)");
  EXPECT_TRUE(G.resolve("M.A300"));

  // Doubling at every level stays linear.
  std::string Wide = "M DEFINITIONS ::= BEGIN\nT0 ::= REAL\n";
  for (int I = 1; I <= 60; ++I)
    Wide += "T" + std::to_string(I) + " ::= SEQUENCE { a T" +
            std::to_string(I - 1) + ", b T" + std::to_string(I - 1) + " }\n";
  Fixture W;
  ASSERT_TRUE(W.parse("wide.asn", Wide + "END\n"));
  EXPECT_TRUE(succeeded(W.S.check(W.Diags)));
  EXPECT_TRUE(W.resolve("M.T60"));
}

TEST(DConvASN1, DataViewOfTheTasteFilesCompiles) {
  Fixture F;
  if (!F.parseDir(dataDir("taste/asn")))
    GTEST_SKIP();
  std::string H;
  EXPECT_TRUE(succeeded(writeDataView(F.S, {}, F.Diags, H)));
  // Base-Pose uses the undefined Wrappers-Quaterniond: left out, warned.
  ASSERT_EQ(F.Got.size(), 1u) << F.errors();
  EXPECT_EQ(F.Got[0].Sev, Severity::Warning);
  EXPECT_EQ(F.Got[0].Message,
            "leaving 'Base-Types.Base-Pose' out of the data view: unknown "
            "type 'Wrappers-Quaterniond'");
  for (const char *Decl :
       {"typedef asn1Real asn1SccT_Double;",
        "typedef struct {\n    int nCount;\n    asn1SccT_Double arr[3];\n"
        "} asn1SccWrappers_Vector3d_data;",
        "typedef struct {\n    asn1SccWrappers_Vector3d_data data;\n"
        "} asn1SccWrappers_Vector3d;",
        "typedef struct {\n    asn1SccQuaterniond_im im;\n"
        "    asn1SccT_Double re;\n} asn1SccQuaterniond;",
        "typedef struct {\n    int nCount;\n    byte arr[60];\n"
        "} asn1SccT_String;",
        "typedef asn1SccSint asn1SccT_UInt32;",
        "typedef flag asn1SccT_Boolean;",
        "typedef asn1SccT_UInt32 asn1SccDummyBase_T;",
        "#if !defined(ASN1SCC_ASN1CRT_H) && !defined(ASN1SCC_ASN1CRT_H_)"})
    EXPECT_NE(H.find(Decl), std::string::npos) << Decl;
  EXPECT_EQ(H.find("Base_Pose"), std::string::npos);
  EXPECT_EQ(H.find("T_StringP"), std::string::npos);
  // Referenced types come first.
  EXPECT_LT(H.find("} asn1SccWrappers_Vector3d_data;"),
            H.find("} asn1SccWrappers_Vector3d;"));
  EXPECT_LT(H.find("asn1SccT_UInt32;"), H.find("} asn1SccT_Time;"));
  std::string Again;
  EXPECT_TRUE(succeeded(writeDataView(F.S, {}, F.Diags, Again)));
  EXPECT_EQ(H, Again);

  std::string Dir = std::string(ILK_TEST_TMPDIR) + "/dconv-asn1";
  std::filesystem::create_directories(Dir);
  {
    std::ofstream(Dir + "/dataview.h") << H;
    std::ofstream(Dir + "/use.c") << "#include \"dataview.h\"\n"
                                     "#include \"dataview.h\"\n"
                                     "asn1SccWrappers_Vector3d v;\n"
                                     "asn1SccT_Time t;\n";
  }
  std::string Flags = " -Wall -Wextra -pedantic -Werror -fsyntax-only ";
  EXPECT_EQ(std::system(("cc -std=c99" + Flags + Dir + "/use.c").c_str()), 0);
  EXPECT_EQ(
      std::system(("c++ -x c++ -std=c++17" + Flags + Dir + "/use.c").c_str()),
      0);

  // One root and what it uses.
  F.Got.clear();
  std::string One;
  EXPECT_TRUE(
      succeeded(writeDataView(F.S, {"Base-Types.Quaterniond"}, F.Diags, One)));
  EXPECT_NE(One.find("} asn1SccQuaterniond;"), std::string::npos);
  EXPECT_NE(One.find("typedef asn1Real asn1SccT_Double;"), std::string::npos);
  EXPECT_EQ(One.find("asn1SccT_Time"), std::string::npos);
  EXPECT_TRUE(F.Got.empty()) << F.errors();
  // A root that does not resolve is an error.
  EXPECT_TRUE(
      failed(writeDataView(F.S, {"Base-Types.Base-Pose"}, F.Diags, One)));
  EXPECT_EQ(F.Got.back().Sev, Severity::Error);
}

TEST(DConvASN1, DataViewLayoutsFollowAsn1scc) {
  Fixture F;
  ASSERT_TRUE(F.parse("v.asn",
                      "V DEFINITIONS ::= BEGIN\n"
                      "Color ::= ENUMERATED { red, green }\n"
                      "Light ::= ENUMERATED { red, off }\n"
                      "C ::= CHOICE { x INTEGER, y Color }\n"
                      "S ::= SEQUENCE { int REAL, o BOOLEAN OPTIONAL,\n"
                      "  l SEQUENCE (SIZE(2)) OF SEQUENCE { k REAL } }\n"
                      "U ::= SEQUENCE OF REAL\n"
                      "END\n"));
  std::string H;
  EXPECT_TRUE(succeeded(writeDataView(F.S, {}, F.Diags, H)));
  for (const char *Decl :
       {"typedef enum {\n    asn1SccColor_red = 0,\n    asn1Sccgreen = 1\n"
        "} asn1SccColor;",
        "asn1SccLight_red = 0,",
        "typedef enum {\n    C_NONE,\n    x_PRESENT,\n    y_PRESENT\n"
        "} asn1SccC_selection;",
        "typedef struct {\n    asn1SccC_selection kind;\n    union {\n"
        "        asn1SccSint x;\n        asn1SccColor y;\n    } u;\n"
        "} asn1SccC;",
        "} asn1SccS_l_elem;",
        "typedef struct {\n    asn1SccS_l_elem arr[2];\n} asn1SccS_l;",
        "typedef struct {\n    asn1Real S_int;\n    flag o;\n"
        "    asn1SccS_l l;\n    struct {\n        unsigned int o:1;\n"
        "    } exist;\n} asn1SccS;"})
    EXPECT_NE(H.find(Decl), std::string::npos) << Decl << "\n" << H;
  ASSERT_EQ(F.Got.size(), 1u) << F.errors();
  EXPECT_EQ(F.Got[0].Message, "leaving 'V.U' out of the data view: SEQUENCE "
                              "OF 'V.U' has no maximum SIZE, hence no C "
                              "layout");
}

TEST(DConvASN1, MutatedInputNeverCrashes) {
  // A small in-process fuzz: every input is read, checked and written
  // without crashing, and a failure always comes with an error.
  Fixture Seed;
  std::string Text = "M DEFINITIONS ::= BEGIN\n"
                     "IMPORTS T FROM N;\n"
                     "A ::= SEQUENCE { a SEQUENCE (SIZE(1..3)) OF T,\n"
                     "  b CHOICE { c P{4}, d ENUMERATED { e, f(3) } } "
                     "OPTIONAL }\n"
                     "P{INTEGER: n} ::= OCTET STRING (SIZE(0..n))\n"
                     "v INTEGER ::= -5 -- comment\n"
                     "B ::= A\n"
                     "END\n"
                     "N DEFINITIONS ::= BEGIN T ::= REAL (-1.5e3..MAX) END\n";
  std::mt19937 G(42);
  const std::string Alphabet = "{}(),.;:-= \nABabSIZEOF0189eE/*\x80";
  for (int I = 0; I < 3000; ++I) {
    std::string M = Text;
    for (int K = 0, N = 1 + G() % 4; K < N; ++K) {
      size_t At = G() % (M.size() + 1);
      switch (G() % 3) {
      case 0:
        M.insert(At, 1, Alphabet[G() % Alphabet.size()]);
        break;
      case 1:
        if (At < M.size())
          M.erase(At, 1 + G() % 8);
        break;
      default:
        M.insert(At, M.substr(G() % M.size(), G() % 40));
      }
    }
    Fixture F;
    bool Ok = F.parse("m.asn", M);
    EXPECT_EQ(Ok, F.Diags.getNumErrors() == 0) << M;
    if (!Ok)
      continue;
    if (failed(F.S.check(F.Diags))) {
      EXPECT_GT(F.Diags.getNumErrors(), 0u) << M;
    }
    std::string H;
    (void)writeDataView(F.S, {}, F.Diags, H);
    (void)printSchemaSummary(F.S);
  }
}
