//===- ASN1Fuzzer.cpp - libFuzzer target for the ASN.1 reader -------------===//
//
// Reads arbitrary bytes as ASN.1 modules; whatever reads must check, print
// its summary and write its data view without crashing or hanging.
//
//===----------------------------------------------------------------------===//
#include "FuzzInput.h"
#include "ilk/DConv/ASN1.h"
#include "ilk/DConv/DataView.h"

using namespace ilk;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  if (Size > 20000)
    return 0;
  FuzzInput In("fuzz.asn", Data, Size);
  asn1::Schema S;
  if (failed(S.parseFile(In.SM, In.Diags, In.File)))
    return 0;
  (void)S.check(In.Diags);
  (void)asn1::printSchemaSummary(S);
  std::string Out;
  (void)asn1::writeDataView(S, {}, In.Diags, Out);
  return 0;
}
