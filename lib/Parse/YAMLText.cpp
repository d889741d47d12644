//===- YAMLText.cpp - Parsing YAML inputs with located errors -------------===//
#include "ilk/Parse/YAMLText.h"

#include <yaml-cpp/depthguard.h>

using namespace ilk;

bool ilk::parseYAML(const std::string &Text, uint32_t File, uint32_t LineBase,
                    const char *What, DiagEngine &Diags, YAML::Node &Out) {
  auto At = [&](const YAML::Mark &M) {
    return Location{File, LineBase + uint32_t(M.line + 1),
                    uint32_t(M.column + 1)};
  };
  std::vector<YAML::Node> Docs;
  try {
    Docs = YAML::LoadAll(Text);
  } catch (const YAML::DeepRecursion &E) {
    Diags.error(At(E.mark)) << What << ": nested more than " << E.depth()
                            << " levels deep (the YAML reader's limit)";
    return false;
  } catch (const YAML::Exception &E) {
    Diags.error(At(E.mark)) << What << ": " << E.msg;
    return false;
  }
  // Every input of ILK is one document: one after '---' would be ignored
  // (another TASTE block, a second query), so it is an error.
  if (Docs.size() > 1) {
    Diags.error(At(Docs[1].Mark()))
        << What
        << ": a second YAML document starts here (after '---'); the file "
           "must hold one";
    return false;
  }
  Out = Docs.empty() ? YAML::Node() : Docs[0];
  return true;
}
