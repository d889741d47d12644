//===- Frontend.cpp - Robot model + query -> ILK in one call --------------===//
#include "ilk/Parse/Frontend.h"
#include "XMLFile.h"
#include "ilk/IR/Verifier.h"
#include "ilk/Parse/JointLimits.h"
#include "ilk/Parse/Lowering.h"
#include "ilk/Parse/MJCF.h"
#include "ilk/Parse/URDF.h"
#include "ilk/Support/Format.h"

using namespace ilk;

const char *const ilk::FloatingBaseOptionHelp =
    "Add a free joint between a 'world' frame and the model's base, as URDF "
    "loaders do for legged robots: frames wrt 'world' take the base pose "
    "(docs/Frontend.md, \"Floating bases\")";

const char *const ilk::FramesOptionHelp =
    "Without a query: the frames whose pose (and, where joints move them, "
    "Jacobian) the solver fk computes, comma-separated (default: every link "
    "and user frame, Jacobians of the leaf links)";
const char *const ilk::WrtOptionHelp =
    "Without a query: the reference frame of fk's outputs (default: the "
    "root link)";

bool ilk::parseDefaultQueryOptions(const std::string &Frames,
                                   const std::string &Wrt,
                                   DefaultQueryOptions &O, std::string &Err) {
  if (!Frames.empty()) {
    size_t B = 0;
    while (true) {
      size_t E = Frames.find(',', B);
      std::string N = Frames.substr(B, E == std::string::npos ? E : E - B);
      if (N.empty()) {
        Err = "--frames takes frame names separated by commas, not '" + Frames +
              "'";
        return false;
      }
      O.Frames.push_back({N, Location()});
      if (E == std::string::npos)
        break;
      B = E + 1;
    }
  }
  O.Wrt = {Wrt, Location()};
  return true;
}

const char *const ilk::MJCFCompatHelp =
    "MJCF: read models by the rules of MuJoCo 2.2 ('2.2': autolimits "
    "defaults to false, no <frame>) instead of current MuJoCo's ('current', "
    "the default; docs/Frontend.md)";

const char *const ilk::AllowIncludeOutsideHelp =
    "MJCF: let <include> read files outside the model's folder (absolute "
    "paths, '..', links leading out); refused by default";

ImportOptions::Format ilk::inferModelFormat(const std::string &Path,
                                            const std::string &Text) {
  using Format = ImportOptions::Format;
  // MuJoCo and ROS both write .xml files: the root element tells.
  if (endsWith(Path, ".xml"))
    return getXMLRootName(Text) == "robot" ? Format::URDF : Format::MJCF;
  return endsWith(Path, ".urdf") || endsWith(Path, ".xacro") ? Format::URDF
                                                             : Format::KinDSL;
}

std::optional<RobotModel> ilk::loadRobotModel(const ImportOptions &Opts,
                                              SourceMgr &SM,
                                              DiagEngine &Diags) {
  std::string Err;
  auto File = SM.addFile(Opts.ModelPath, Err);
  if (!File) {
    Diags.error(Location()) << Err;
    return std::nullopt;
  }
  using Format = ImportOptions::Format;
  Format F = Opts.ModelFormat;
  if (F == Format::Auto)
    F = inferModelFormat(Opts.ModelPath, *SM.getText(*File));
  std::optional<RobotModel> Model;
  if (F != Format::KinDSL) {
    for (const auto &[Name, Value] : Opts.Params.Values)
      Diags.warning(Location())
          << "parameter '" << Name
          << "' is ignored: " << (F == Format::URDF ? "URDF" : "MJCF")
          << " models have no "
          << "parameters";
    Model = F == Format::URDF
                ? parseURDF(SM, Diags, *File)
                : parseMJCF(SM, Diags, *File, 0, std::string::npos, Opts.MJCF);
  } else {
    Model = parseKinDSL(SM, Diags, *File, Opts.Params);
  }
  if (Model && Opts.FloatingBase)
    Model->setFloatingBase();
  if (Model && !Opts.JointLimitsPath.empty() &&
      !applyJointLimits(Opts.JointLimitsPath, *Model, SM, Diags))
    return std::nullopt;
  return Model;
}

std::unique_ptr<Module> ilk::lowerAndVerify(const RobotModel &Model,
                                            const Query &Q, SymbolTable &Syms,
                                            DiagEngine &Diags) {
  auto M = lowerToILK(Model, Q, Syms, Diags);
  if (M && failed(verifyModule(*M, Diags))) {
    Diags.error(M->Loc) << "the front end produced invalid ILK (this is a "
                        << "bug in ILK)";
    return nullptr;
  }
  return M;
}

std::unique_ptr<Module> ilk::importRobot(const ImportOptions &Opts,
                                         SourceMgr &SM, DiagEngine &Diags,
                                         SymbolTable &Syms,
                                         RobotModel *ModelOut) {
  auto Model = loadRobotModel(Opts, SM, Diags);
  if (!Model)
    return nullptr;
  std::optional<Query> Q;
  if (Opts.QueryPath.empty()) {
    Q = getDefaultQuery(*Model, Opts.DefaultQuery);
  } else {
    std::string Err;
    auto File = SM.addFile(Opts.QueryPath, Err);
    if (!File) {
      Diags.error(Location()) << Err;
      return nullptr;
    }
    Q = parseQuery(SM, Diags, *File);
  }
  if (!Q)
    return nullptr;
  auto M = lowerAndVerify(*Model, *Q, Syms, Diags);
  if (!M)
    return nullptr;
  if (ModelOut)
    *ModelOut = std::move(*Model);
  return M;
}
