//===- ExportFuzzer.cpp - libFuzzer target for the model exporters --------===//
//
// Reads arbitrary bytes as a robot model (URDF when they start with '<',
// KinDSL otherwise); a model that imports must export to URDF and to KinDSL
// as files that import again, with the same number of joint coordinates
// (plus the mimic joints, in KinDSL; the exporters wrote `inf.0`, `nan` and
// negative masses ILK then rejected). The numbers themselves are compared by
// scripts/mutate.py.
//
//===----------------------------------------------------------------------===//
#include "FuzzInput.h"
#include "ilk/Export/ModelExport.h"
#include "ilk/Parse/KinDSL.h"
#include "ilk/Parse/URDF.h"

#include <cstdio>
#include <cstdlib>

using namespace ilk;

static std::optional<RobotModel> read(FuzzInput &In, uint32_t File, bool URDF) {
  return URDF ? parseURDF(In.SM, In.Diags, File)
              : parseKinDSL(In.SM, In.Diags, File, ParamSet());
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *Data, size_t Size) {
  if (Size > 20000)
    return 0;
  bool URDF = Size > 0 && Data[0] == '<';
  FuzzInput In(URDF ? "fuzz.urdf" : "fuzz.kindsl", Data, Size);
  auto Model = read(In, In.File, URDF);
  if (!Model)
    return 0;
  unsigned Errors = In.Diags.getNumErrors();
  // KinDSL has no mimic joints: they become coordinates of their own.
  unsigned Mimics = 0;
  for (const ModelJoint &J : Model->Joints)
    Mimics += J.MimicOf >= 0;
  std::string Texts[2] = {writeURDF(*Model), writeKinDSL(*Model, In.Diags)};
  if (In.Diags.getNumErrors() != Errors)
    return 0; // refused, with an error (a robot without moving joints)
  for (int K = 0; K < 2; ++K) {
    uint32_t F = In.SM.addBuffer(K ? "out.kindsl" : "out.urdf", Texts[K]);
    auto Back = read(In, F, K == 0);
    if (!Back || In.Diags.getNumErrors() != Errors ||
        Back->getNumDofs() != Model->getNumDofs() + (K ? Mimics : 0)) {
      std::fprintf(
          stderr, "the %s export does not import as the model:\n%s\n%s\n",
          K ? "KinDSL" : "URDF", In.Sink.str().c_str(), Texts[K].c_str());
      std::abort();
    }
  }
  return 0;
}
