//===- MujocoLoad.cpp - Shared models loaded into MuJoCo 2.2.2 ------------===//
#include "MujocoLoad.h"

#include <tinyxml.h>

#include <cstring>
#include <memory>
#include <vector>

namespace {

/// Removes what the Menagerie files need their asset files for (see
/// ../shared/data/mjcf/README.md): assets, mesh and material references; each
/// geom becomes a small sphere, which changes no pose. MuJoCo 2.2.2 does not
/// know integrator="implicitfast".
void strip(TiXmlElement *E, bool InDefault) {
  for (TiXmlElement *K = E->FirstChildElement(); K;) {
    TiXmlElement *Next = K->NextSiblingElement();
    std::string Tag = K->Value();
    if (Tag == "asset") {
      E->RemoveChild(K);
      K = Next;
      continue;
    }
    K->RemoveAttribute("material");
    if (Tag == "geom") {
      K->RemoveAttribute("mesh");
      K->RemoveAttribute("hfield");
      if (!InDefault) {
        std::string Name = K->Attribute("name") ? K->Attribute("name") : "";
        TiXmlElement G("geom");
        if (!Name.empty())
          G.SetAttribute("name", Name);
        G.SetAttribute("type", "sphere");
        G.SetAttribute("size", "0.01");
        E->ReplaceChild(K, G);
        K = Next;
        continue;
      }
    }
    if (Tag == "option" && K->Attribute("integrator") &&
        std::string(K->Attribute("integrator")) == "implicitfast")
      K->SetAttribute("integrator", "implicit");
    strip(K, InDefault || Tag == "default");
    K = Next;
  }
}

} // namespace

mjModel *ilk::loadStripped(const std::string &Path, std::string &Err) {
  std::string Dir = Path.substr(0, Path.rfind('/') + 1);
  auto VFS = std::make_unique<mjVFS>();
  mj_defaultVFS(VFS.get());
  std::vector<std::string> Pending = {Path.substr(Dir.size())};
  std::string Main = Pending[0];
  while (!Pending.empty()) {
    std::string Name = Pending.back();
    Pending.pop_back();
    TiXmlDocument Doc;
    if (!Doc.LoadFile((Dir + Name).c_str())) {
      Err = "cannot read " + Dir + Name;
      return nullptr;
    }
    strip(Doc.RootElement(), false);
    // Included files go into the file system too.
    std::vector<TiXmlElement *> Stack = {Doc.RootElement()};
    while (!Stack.empty()) {
      TiXmlElement *E = Stack.back();
      Stack.pop_back();
      for (TiXmlElement *K = E->FirstChildElement(); K;
           K = K->NextSiblingElement()) {
        if (std::string(K->Value()) == "include")
          Pending.push_back(K->Attribute("file"));
        Stack.push_back(K);
      }
    }
    TiXmlPrinter P;
    Doc.Accept(&P);
    std::string Text = P.CStr();
    if (mj_makeEmptyFileVFS(VFS.get(), Name.c_str(), int(Text.size())) != 0) {
      Err = "MuJoCo's VFS refused " + Name;
      return nullptr;
    }
    int I = mj_findFileVFS(VFS.get(), Name.c_str());
    std::memcpy(VFS->filedata[I], Text.data(), Text.size());
  }
  char Buf[1000] = "";
  mjModel *M = mj_loadXML(Main.c_str(), VFS.get(), Buf, sizeof Buf);
  mj_deleteVFS(VFS.get());
  if (!M)
    Err = std::string("MuJoCo cannot load ") + Path + ": " + Buf;
  return M;
}
