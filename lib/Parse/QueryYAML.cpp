//===- QueryYAML.cpp - YAML queries of the newer generator ----------------===//
//
//   robot: <name>
//   solvers:
//     - name: <id>
//       kind: sweeping
//       outputs:
//         poses:         [{target, reference}]
//         jacs:          [{target, reference, cframe?}]
//         velocities:    [{target, reference, kind?: 6D, cframe?}]
//         accelerations: [{target, reference, cframe?}]
//     - name: <id>
//       kind: IK
//       level: position | velocity
//       cfgSpace: linear | angular | pose
//       frames: {target, reference}
//       method: numeric | analytic      (position level; default numeric)
//       free: <joint>                   (analytic: a joint given as input)
//     - name: <id>
//       kind: ID | FD | gravity | bias | massMatrix | com (docs/Dynamics.md)
//       gravity: [gx, gy, gz]           (optional; base link coordinates)
//
// As in the original generator, velocities (and accelerations) are given in
// the target's coordinates unless `cframe` names a frame; Jacobians in the
// reference's.
//
//===----------------------------------------------------------------------===//
#include "ilk/Parse/Query.h"
#include "ilk/Parse/YAMLText.h"
#include "ilk/Support/Format.h"

#include <cmath>
#include <yaml-cpp/yaml.h>

using namespace ilk;

namespace {
class YAMLQueryReader {
public:
  YAMLQueryReader(SourceMgr &SM, DiagEngine &Diags, uint32_t File, size_t Begin,
                  size_t End)
      : SM(SM), Diags(Diags), File(File), Begin(Begin), End(End) {
    // yaml-cpp sees only the chunk; its marks are shifted by the chunk's
    // first line.
    LineBase = SM.getLocation(File, Begin).Line - 1;
  }
  std::optional<Query> run();

private:
  Location at(const YAML::Node &N) {
    YAML::Mark M = N.Mark();
    if (M.line < 0)
      return Location{File, LineBase + 1, 1};
    return mark(M);
  }
  bool fail(const YAML::Node &N, const std::string &Msg) {
    Diags.error(at(N)) << Msg;
    return false;
  }
  /// Checks that \p N is a mapping with only \p Allowed keys.
  bool keys(const YAML::Node &N, const std::vector<std::string> &Allowed,
            const char *What);
  bool scalar(const YAML::Node &Parent, const char *Key, std::string &Out,
              Location &L, bool Required = true);
  bool pair(const YAML::Node &N, FramePair &P, bool AllowCFrame,
            bool AllowKind);
  bool solver(const YAML::Node &N, Query &Q);

  SourceMgr &SM;
  DiagEngine &Diags;
  uint32_t File;
  size_t Begin, End;
  uint32_t LineBase = 0;

public:
  Location mark(const YAML::Mark &M) {
    return Location{File, uint32_t(LineBase + M.line + 1),
                    uint32_t(M.column + 1)};
  }
};
} // namespace

bool YAMLQueryReader::keys(const YAML::Node &N,
                           const std::vector<std::string> &Allowed,
                           const char *What) {
  if (!N.IsMap())
    return fail(N, std::string(What) + " must be a mapping");
  for (const auto &KV : N) {
    std::string K = KV.first.IsScalar() ? KV.first.Scalar() : "";
    if (std::find(Allowed.begin(), Allowed.end(), K) != Allowed.end())
      continue;
    std::string Msg = "unknown key '" + K + "' in " + What;
    std::string Near = closestMatch(K, Allowed);
    if (!Near.empty())
      Msg += "; did you mean '" + Near + "'?";
    return fail(KV.first, Msg);
  }
  return true;
}

bool YAMLQueryReader::scalar(const YAML::Node &Parent, const char *Key,
                             std::string &Out, Location &L, bool Required) {
  YAML::Node N = Parent[Key];
  if (!N) {
    if (Required)
      return fail(Parent, std::string("missing '") + Key + "'");
    return true;
  }
  if (!N.IsScalar())
    return fail(N, std::string("'") + Key + "' must be a single value");
  Out = N.Scalar();
  L = at(N);
  return true;
}

bool YAMLQueryReader::pair(const YAML::Node &N, FramePair &P, bool AllowCFrame,
                           bool AllowKind) {
  std::vector<std::string> Allowed = {"target", "reference"};
  if (AllowCFrame)
    Allowed.push_back("cframe");
  if (AllowKind)
    Allowed.push_back("kind");
  if (!keys(N, Allowed, "a frame pair"))
    return false;
  P.Loc = at(N);
  if (!scalar(N, "target", P.Target.Name, P.Target.Loc) ||
      !scalar(N, "reference", P.Ref.Name, P.Ref.Loc))
    return false;
  if (AllowKind && N["kind"]) {
    std::string K;
    Location L;
    if (!scalar(N, "kind", K, L))
      return false;
    if (K != "6D") {
      Diags.error(L) << "velocity kind '" << K
                     << "' is not supported; use 6D (angular and linear)";
      return false;
    }
  }
  if (AllowCFrame && N["cframe"])
    return scalar(N, "cframe", P.Coord.Name, P.Coord.Loc);
  return true;
}

bool YAMLQueryReader::solver(const YAML::Node &N, Query &Q) {
  if (!N.IsMap())
    return fail(N, "a solver must be a mapping");
  SolverSpec S;
  std::string Kind;
  Location KL;
  if (!scalar(N, "name", S.Name, S.Loc) || !scalar(N, "kind", Kind, KL))
    return false;
  if (Kind == "sweeping") {
    if (!keys(N, {"name", "kind", "outputs"}, "a sweeping solver"))
      return false;
    YAML::Node Outs = N["outputs"];
    if (!Outs)
      return fail(N, "sweeping solver '" + S.Name + "' has no 'outputs'");
    if (!keys(Outs, {"poses", "jacs", "velocities", "accelerations"},
              "solver outputs"))
      return false;
    // Keep the file's order: poses, velocities, accelerations, Jacobians
    // come in the order their lists appear.
    for (const auto &KV : Outs) {
      std::string K = KV.first.Scalar();
      SolverOutput::Kind OK = K == "poses"        ? SolverOutput::Pose
                              : K == "jacs"       ? SolverOutput::Jacobian
                              : K == "velocities" ? SolverOutput::Velocity
                                                  : SolverOutput::Acceleration;
      if (!KV.second.IsSequence())
        return fail(KV.second, "'" + K + "' must be a list of frame pairs");
      for (const YAML::Node &P : KV.second) {
        SolverOutput O;
        O.K = OK;
        bool Motion =
            OK == SolverOutput::Velocity || OK == SolverOutput::Acceleration;
        if (!pair(P, O.Frames, OK != SolverOutput::Pose,
                  OK == SolverOutput::Velocity))
          return false;
        if (Motion)
          O.Frames.DefaultCoordIsTarget = true;
        S.Outputs.push_back(O);
      }
    }
    Q.Solvers.push_back(S);
    return true;
  }
  if (Kind == "IK") {
    if (!keys(N,
              {"name", "kind", "level", "cfgSpace", "frames", "method", "free"},
              "an IK solver"))
      return false;
    std::string Method;
    if (!scalar(N, "method", Method, S.MethodLoc, false) ||
        !scalar(N, "free", S.FreeJoint.Name, S.FreeJoint.Loc, false))
      return false;
    if (Method == "analytic")
      S.IKMethod = SolverSpec::Analytic;
    else if (!Method.empty() && Method != "numeric") {
      Diags.error(S.MethodLoc)
          << "IK method must be 'numeric' or 'analytic', not '" << Method
          << "'";
      return false;
    }
    S.K = SolverSpec::Inverse;
    std::string Level, Space;
    Location LL, SL;
    if (!scalar(N, "level", Level, LL) || !scalar(N, "cfgSpace", Space, SL))
      return false;
    if (Level == "position")
      S.IKLevel = SolverSpec::Position;
    else if (Level == "velocity")
      S.IKLevel = SolverSpec::Velocity;
    else {
      Diags.error(LL) << "IK level must be 'position' or 'velocity', not '"
                      << Level << "'";
      return false;
    }
    if (Space == "linear")
      S.IKSpace = SolverSpec::Linear;
    else if (Space == "angular")
      S.IKSpace = SolverSpec::Angular;
    else if (Space == "pose")
      S.IKSpace = SolverSpec::Full;
    else {
      Diags.error(SL) << "IK cfgSpace must be 'linear', 'angular' or 'pose', "
                      << "not '" << Space << "'";
      return false;
    }
    YAML::Node F = N["frames"];
    if (!F)
      return fail(N, "IK solver '" + S.Name + "' has no 'frames'");
    if (!pair(F, S.IKFrames, false, false))
      return false;
    Q.Solvers.push_back(S);
    return true;
  }
  static const std::pair<const char *, DynamicsKind> DynKinds[] = {
      {"ID", DynamicsKind::Inverse},
      {"FD", DynamicsKind::Forward},
      {"gravity", DynamicsKind::Gravity},
      {"bias", DynamicsKind::Bias},
      {"massMatrix", DynamicsKind::MassMatrix},
      {"com", DynamicsKind::CentreOfMass}};
  for (const auto &[Name, DK] : DynKinds) {
    if (Kind != Name)
      continue;
    if (!keys(N, {"name", "kind", "gravity"}, "a dynamics solver"))
      return false;
    S.K = SolverSpec::Dynamics;
    S.DynKind = DK;
    if (YAML::Node G = N["gravity"]) {
      S.GravityLoc = at(G);
      if (!G.IsSequence() || G.size() != 3)
        return fail(G, "'gravity' must be a list of three numbers [gx, gy, "
                       "gz] (m/s^2, base link coordinates)");
      for (size_t I = 0; I < 3; ++I) {
        double V = 0;
        if (!G[I].IsScalar() || !YAML::convert<double>::decode(G[I], V) ||
            !std::isfinite(V) || std::fabs(V) > 1e12)
          return fail(G[I], "'gravity' needs finite numbers of at most 1e12 "
                            "in magnitude");
        S.Gravity[I] = V;
      }
    }
    Q.Solvers.push_back(S);
    return true;
  }
  Diags.error(KL) << "solver kind must be 'sweeping', 'IK', 'ID', 'FD', "
                     "'gravity', 'bias', 'massMatrix' or 'com', not '"
                  << Kind << "'";
  return false;
}

std::optional<Query> YAMLQueryReader::run() {
  const std::string *Text = SM.getText(File);
  std::string Chunk;
  if (Text && Begin < Text->size())
    Chunk = Text->substr(Begin, std::min(End, Text->size()) - Begin);
  YAML::Node Root;
  if (!parseYAML(Chunk, File, LineBase, "invalid YAML", Diags, Root))
    return std::nullopt;
  if (!Root || Root.IsNull()) {
    Diags.error(Location{File, LineBase + 1, 1})
        << "empty query: expected 'solvers:'";
    return std::nullopt;
  }
  if (!keys(Root, {"robot", "solvers"}, "a query"))
    return std::nullopt;
  Query Q;
  if (!scalar(Root, "robot", Q.Robot, Q.RobotLoc, /*Required=*/false))
    return std::nullopt;
  YAML::Node Solvers = Root["solvers"];
  if (!Solvers) {
    fail(Root, "missing 'solvers'");
    return std::nullopt;
  }
  if (!Solvers.IsSequence()) {
    fail(Solvers, "'solvers' must be a list");
    return std::nullopt;
  }
  for (const YAML::Node &S : Solvers)
    if (!solver(S, Q))
      return std::nullopt;
  return Q;
}

std::optional<Query> ilk::parseQueryYAML(SourceMgr &SM, DiagEngine &Diags,
                                         uint32_t File, size_t Begin,
                                         size_t End) {
  YAMLQueryReader R(SM, Diags, File, Begin, End);
  try {
    return R.run();
  } catch (const YAML::Exception &E) {
    Diags.error(R.mark(E.mark)) << "invalid YAML query: " << E.msg;
    return std::nullopt;
  }
}
