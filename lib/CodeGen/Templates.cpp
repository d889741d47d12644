//===- Templates.cpp - Text files of generated packages -------------------===//
#include "ilk/CodeGen/Templates.h"
#include "ilk/CodeGen/EmbeddedFiles.h"
#include "ilk/Support/ErrorHandling.h"

#include <cctype>
#include <cstring>

using namespace ilk;

std::vector<std::string> ilk::listTemplates() {
  std::vector<std::string> Names;
  for (const EmbeddedFile &E : getEmbeddedFiles(EmbeddedSet::Templates))
    Names.push_back(E.Name);
  return Names;
}

std::string ilk::renderTemplate(const std::string &Name,
                                const TemplateVars &Vars) {
  const char *Text = findEmbeddedFile(EmbeddedSet::Templates, Name.c_str());
  ILK_ASSERT(Text, "no such template");
  std::vector<bool> Used(Vars.size(), false);
  std::string Out;
  const size_t N = std::strlen(Text);
  for (size_t I = 0; I < N;) {
    if (Text[I] != '@' || I + 1 >= N || Text[I + 1] != '{') {
      Out += Text[I++];
      continue;
    }
    size_t E = I + 2;
    while (E < N && (std::isupper((unsigned char)Text[E]) ||
                     std::isdigit((unsigned char)Text[E]) || Text[E] == '_'))
      ++E;
    ILK_ASSERT(E < N && Text[E] == '}' && E > I + 2,
               "malformed placeholder in a template");
    std::string Key(Text + I + 2, E - I - 2);
    size_t K = 0;
    while (K < Vars.size() && Vars[K].first != Key)
      ++K;
    ILK_ASSERT(K < Vars.size(), "template placeholder without a value");
    Used[K] = true;
    Out += Vars[K].second;
    I = E + 1;
  }
  for (bool U : Used)
    ILK_ASSERT(U, "template value that no placeholder uses");
  return Out;
}
