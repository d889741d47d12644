//===- DProtoFuzzer.cpp - libFuzzer target for dproto models --------------===//
//
// Reads arbitrary bytes as a dproto model against a fixed ASN.1 module; a
// model that checks must convert (or refuse with a diagnostic) between every
// two dprotos of a semantic, in C99 and C++, deterministically.
//
//===----------------------------------------------------------------------===//
#include "FuzzInput.h"
#include "ilk/DConv/Conversion.h"

using namespace ilk;
using namespace ilk::dconv;

static const char *Types = R"(Base-Types DEFINITIONS ::= BEGIN
T-Double ::= REAL (-1.7976931348623157e+308 .. 1.7976931348623157E308)
Wrappers-Vector3d ::= SEQUENCE { data SEQUENCE (SIZE(1 .. 3)) OF T-Double }
Wrappers-Matrix3d ::= SEQUENCE { data SEQUENCE (SIZE(9)) OF T-Double }
Quaterniond ::= SEQUENCE { im SEQUENCE (SIZE(1 .. 3)) OF T-Double, re T-Double }
Count ::= INTEGER (0 .. 10)
Pair ::= SEQUENCE { a T-Double, b Count, c BOOLEAN }
END
)";

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  if (Size > 20000)
    return 0;
  FuzzInput In("fuzz.dproto", Data, Size);
  asn1::Schema S;
  uint32_t TypesFile = In.SM.addBuffer("types.asn", Types);
  if (failed(S.parseFile(In.SM, In.Diags, TypesFile)))
    std::abort();
  Model M;
  if (failed(M.parseFile(In.SM, In.Diags, In.File)) ||
      failed(M.check(In.Diags)))
    return 0;
  const auto &Ds = M.getDProtos();
  for (Lang L : {Lang::C99, Lang::Cxx}) {
    Generator G(M, &S, In.Diags, L);
    ConvOptions O;
    O.L = L;
    for (size_t I = 0; I < Ds.size() && I < 8; ++I)
      for (size_t J = 0; J < Ds.size() && J < 8; ++J) {
        std::string A, B;
        bool OK = succeeded(G.generate(Ds[I].Name, Ds[J].Name, O, A));
        if (OK != succeeded(G.generate(Ds[I].Name, Ds[J].Name, O, B)) ||
            A != B) {
          std::fprintf(stderr, "conversion %s -> %s is not deterministic\n",
                       Ds[I].Name.c_str(), Ds[J].Name.c_str());
          std::abort();
        }
        if (OK != G.canConvert(Ds[I], Ds[J])) {
          std::fprintf(stderr, "canConvert disagrees on %s -> %s\n",
                       Ds[I].Name.c_str(), Ds[J].Name.c_str());
          std::abort();
        }
      }
  }
  return 0;
}
