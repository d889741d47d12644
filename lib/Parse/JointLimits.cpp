//===- JointLimits.cpp - Joint limits from a YAML file --------------------===//
#include "ilk/Parse/JointLimits.h"
#include "ilk/Parse/YAMLText.h"
#include "ilk/Support/Format.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

using namespace ilk;

namespace {
class LimitsReader {
public:
  LimitsReader(uint32_t File, RobotModel &Model, DiagEngine &Diags)
      : File(File), Model(Model), Diags(Diags) {}
  bool run(const YAML::Node &Root);

private:
  Location at(const YAML::Node &N) {
    return Location{File, uint32_t(N.Mark().line + 1),
                    uint32_t(N.Mark().column + 1)};
  }
  bool fail(const YAML::Node &N, const std::string &Msg) {
    Diags.error(at(N)) << Msg;
    return false;
  }
  bool unknownKey(const YAML::Node &K, const std::vector<std::string> &Allowed,
                  const char *What);
  bool number(const YAML::Node &N, const std::string &Key, double &Out);
  bool entry(const YAML::Node &Name, const YAML::Node &Body);

  uint32_t File;
  RobotModel &Model;
  DiagEngine &Diags;
};
} // namespace

bool LimitsReader::unknownKey(const YAML::Node &K,
                              const std::vector<std::string> &Allowed,
                              const char *What) {
  std::string Name = K.IsScalar() ? K.Scalar() : "";
  std::string Msg = "unknown key '" + Name + "' in " + What;
  std::string Near = closestMatch(Name, Allowed);
  if (!Near.empty())
    Msg += "; did you mean '" + Near + "'?";
  return fail(K, Msg);
}

bool LimitsReader::number(const YAML::Node &N, const std::string &Key,
                          double &Out) {
  std::optional<double> V;
  if (N.IsScalar())
    V = parseDouble(N.Scalar());
  if (!V || !std::isfinite(*V))
    return fail(N, "'" + Key + "' must be a finite number");
  Out = *V;
  return true;
}

bool LimitsReader::entry(const YAML::Node &Name, const YAML::Node &Body) {
  std::string J = Name.IsScalar() ? Name.Scalar() : "";
  int JI = Model.findJoint(J);
  if (JI < 0) {
    std::vector<std::string> Names;
    for (const ModelJoint &MJ : Model.Joints)
      Names.push_back(MJ.Name);
    std::string Msg = "robot '" + Model.Name + "' has no joint '" + J + "'";
    std::string Near = closestMatch(J, Names);
    if (!Near.empty())
      Msg += "; did you mean '" + Near + "'?";
    return fail(Name, Msg);
  }
  ModelJoint &MJ = Model.Joints[JI];
  if (MJ.Kind == ModelJointKind::Fixed)
    return fail(Name, "joint '" + J + "' is fixed and cannot have limits");
  if (MJ.MimicOf >= 0)
    return fail(Name, "joint '" + J + "' mimics '" +
                          Model.Joints[MJ.MimicOf].Name +
                          "'; limit the joint it follows instead");
  if (!Body.IsMap())
    return fail(Body.IsNull() ? Name : Body,
                "the limits of joint '" + J +
                    "' must be a mapping of lower_pos, upper_pos, velocity, "
                    "effort");
  static const std::vector<std::string> Keys = {"lower_pos", "upper_pos",
                                                "velocity", "effort"};
  double V[4] = {0, 0, 0, 0};
  bool Has[4] = {false, false, false, false};
  bool Ok = true;
  for (const auto &KV : Body) {
    std::string K = KV.first.IsScalar() ? KV.first.Scalar() : "";
    auto It = std::find(Keys.begin(), Keys.end(), K);
    if (It == Keys.end()) {
      Ok = unknownKey(KV.first, Keys, "joint limits");
      continue;
    }
    size_t I = size_t(It - Keys.begin());
    if (!number(KV.second, K, V[I])) {
      Ok = false;
      continue;
    }
    Has[I] = true;
    if (I >= 2 && V[I] < 0)
      Ok = fail(KV.second,
                "'" + K + "' of joint '" + J + "' must not be negative");
  }
  if (!Ok)
    return false;
  if (Has[0] != Has[1])
    return fail(Name, "joint '" + J +
                          "' needs both lower_pos and upper_pos, "
                          "or neither");
  if (Has[0] && V[0] > V[1])
    return fail(Body["lower_pos"],
                "lower_pos " + formatNumber(V[0]) + " of joint '" + J +
                    "' is above its upper_pos " + formatNumber(V[1]));
  if (Has[0]) {
    MJ.HasLimits = true;
    MJ.Lower = V[0];
    MJ.Upper = V[1];
  }
  if (Has[2])
    MJ.Velocity = V[2];
  if (Has[3])
    MJ.Effort = V[3];
  return true;
}

bool LimitsReader::run(const YAML::Node &Root) {
  if (!Root.IsMap())
    return fail(Root, "a joint-limits file is a mapping with 'limits:' (and "
                      "optionally 'robot:')");
  bool Ok = true;
  for (const auto &KV : Root) {
    std::string K = KV.first.IsScalar() ? KV.first.Scalar() : "";
    if (K == "robot") {
      if (!KV.second.IsScalar())
        Ok = fail(KV.second, "'robot' must be a name");
      else if (KV.second.Scalar() != Model.Name)
        Ok = fail(KV.second, "joint limits are for robot '" +
                                 KV.second.Scalar() + "', but the model is '" +
                                 Model.Name + "'");
    } else if (K != "limits") {
      Ok = unknownKey(KV.first, {"robot", "limits"}, "a joint-limits file");
    }
  }
  YAML::Node L = Root["limits"];
  if (!L)
    return fail(Root, "missing 'limits'");
  if (!L.IsMap())
    return fail(L, "'limits' must be a mapping of joint names to limits");
  std::vector<std::string> Seen;
  for (const auto &KV : L) {
    std::string J = KV.first.IsScalar() ? KV.first.Scalar() : "";
    if (std::find(Seen.begin(), Seen.end(), J) != Seen.end()) {
      Ok = fail(KV.first, "joint '" + J + "' is given limits twice");
      continue;
    }
    Seen.push_back(J);
    Ok &= entry(KV.first, KV.second);
  }
  return Ok;
}

bool ilk::applyJointLimits(const std::string &Path, RobotModel &Model,
                           SourceMgr &SM, DiagEngine &Diags) {
  std::string Err;
  auto File = SM.addFile(Path, Err);
  if (!File) {
    Diags.error(Location()) << Err;
    return false;
  }
  YAML::Node Root;
  if (!parseYAML(*SM.getText(*File), *File, 0, "invalid joint-limits file",
                 Diags, Root))
    return false;
  if (!Root || Root.IsNull()) {
    Diags.error(Location{*File, 1, 1})
        << "empty joint-limits file: expected 'limits:'";
    return false;
  }
  return LimitsReader(*File, Model, Diags).run(Root);
}
