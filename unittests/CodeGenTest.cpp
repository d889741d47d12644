//===- CodeGenTest.cpp - Generated files read back as what they say -------===//
#include "TestUtils.h"
#include "ilk/CodeGen/EmissionPlan.h"
#include "ilk/Target/EigenEmitter.h"

// The C99 runtime, for the bound of its small sines and cosines.
#include "../runtime/c99/ilk/ilk_sincos.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

using namespace ilk;

// metadata.yml is YAML whatever the names: a robot name with ": " and " #"
// made it invalid, and a newline in the origin ended a comment.
TEST(CodeGen, MetadataIsYAMLWhateverTheNames) {
  const char *Names[] = {"r: x #y", "a\"b\\c", "- list", "true", "x'y"};
  for (const char *Name : Names) {
    std::string Text =
        std::string("module @\"") + Name +
        "\" {\n  joint @j revolute coord 0 axis [0, 0, 1]\n"
        "  frame @a\n  frame @\"b: #c\" : @a via @j\n"
        "  func @fk(%q: jstate<1>) -> (T: pose<@\"b: #c\" wrt @a>) {\n"
        "    %T = pose.joint @j, %q : pose<@\"b: #c\" wrt @a>\n"
        "    return %T\n  }\n}\n";
    auto T = parseIR(Text);
    if (!T->M) {
      // Not every byte is allowed in a symbol; those cannot reach the back end.
      continue;
    }
    CodeGenOptions O;
    O.Origin = "dir/model\nwith: newline #.kindsl";
    FileMap Files;
    ASSERT_TRUE(succeeded(emitEigenPackage(*T->M, T->Diags, O, Files)));
    YAML::Node Root;
    ASSERT_NO_THROW(Root = YAML::Load(Files.at("metadata.yml")))
        << Files.at("metadata.yml");
    EXPECT_EQ(Root["fk"]["robot_name"].as<std::string>(), Name);
    EXPECT_EQ(Root["fk"]["outputs"][0]["meaning"].as<std::string>(),
              "pose of b: #c wrt a");
  }
}

// The emitter sends to the runtime's small sines and cosines the angles the
// joint limits keep within its bound: the two must be the same number.
TEST(CodeGen, SmallTrigBoundIsTheRuntimes) {
  EXPECT_EQ(SmallTrigBound, ILK_SINCOS_SMALL);
}
