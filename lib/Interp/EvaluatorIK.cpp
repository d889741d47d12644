//===- EvaluatorIK.cpp - The evaluator's ik.* ops -------------------------===//
//
// The runtime's IK solvers (ilk/runtime/ik.h) instantiated at Eigen::Dynamic,
// in a translation unit of their own: the instantiation is the costliest
// code of the compiler to build, and no other evaluator code needs it.
//
//===----------------------------------------------------------------------===//
#include "ilk/IR/IK.h"
#include "ilk/Interp/Evaluator.h"

#include <ilk/runtime/ik.h>

using namespace ilk;

void Evaluator::getIKPosTolerances(double &Pos, double &Rot) {
  ilk::ik_pos_cfg Cfg;
  Pos = Cfg.eps_pos_err_norm;
  Rot = Cfg.eps_or_err_norm;
}

void Evaluator::evalIK(const Op &O, const std::vector<const RtValue *> &Ops,
                       RtValue &Res) const {
  // The runtime's solvers (ilk/runtime/ik.h) with dynamic sizes and the
  // default configuration, so ilk-run and generated code agree.
  IKInfo Info = getVerifiedIKInfo(M, *G, O);
  const int K = int(Info.Coords.size());
  std::vector<int> Coords(Info.Coords.begin(), Info.Coords.end());
  std::vector<double> Lo, Hi;
  getCoordLimits(M, Info.Coords, Lo, Hi);
  FunctionEvaluator FK(*this, *Info.FK);
  auto Fk = [&](const Eigen::VectorXd &Q, ilk::pose_t &T,
                Eigen::Matrix<double, 6, Eigen::Dynamic> &J) {
    std::vector<RtValue> Out;
    FK.run({Q}, Out);
    T = Out[Info.PoseOut];
    J = Out[Info.JacOut];
  };
  ilk::ik_space Space =
      getIKSpace(O.Kind) == IKSpace::Linear    ? ilk::ik_space::linear
      : getIKSpace(O.Kind) == IKSpace::Angular ? ilk::ik_space::angular
                                               : ilk::ik_space::pose;
  const RtValue &Target = *Ops[1];
  Eigen::VectorXd Q = *Ops[0], Out;
  if (isPositionIK(O.Kind)) {
    ilk::vector3_t P = ilk::vector3_t::Zero();
    ilk::rot_m_t R = ilk::rot_m_t::Identity();
    if (Space == ilk::ik_space::pose) {
      P = Target.block<3, 1>(0, 3);
      R = Target.topLeftCorner<3, 3>();
    } else if (Space == ilk::ik_space::linear) {
      P = Target.col(0).head<3>();
    } else {
      R = Target.topLeftCorner<3, 3>();
    }
    ilk::ik_pos_cfg Cfg;
    ilk::ik_pos_dbg Dbg;
    ilk::ik_pos_solve<Eigen::Dynamic, Eigen::Dynamic>(
        Fk, Space, P, R, Q, Coords.data(), Lo.data(), Hi.data(), K, Cfg, Out,
        Dbg);
    if (IKLog) {
      IKSolveReport Rep;
      Rep.Solve = &O;
      Rep.Converged = Dbg.status == ilk::ik_status::converged;
      Rep.Status = ilk::ik_status_name(Dbg.status);
      Rep.Iterations = Dbg.iter_count;
      Rep.Restarts = Dbg.restarts;
      Rep.PosError = Dbg.pos_error;
      Rep.RotError = Dbg.or_error;
      IKLog->push_back(Rep);
    }
  } else {
    ilk::pose_t T;
    Eigen::Matrix<double, 6, Eigen::Dynamic> J;
    Fk(Q, T, J);
    ilk::vector6_t V = ilk::vector6_t::Zero();
    if (Space == ilk::ik_space::pose)
      V = Target.col(0).head<6>();
    else if (Space == ilk::ik_space::linear)
      V.tail<3>() = Target.col(0).head<3>();
    else
      V.head<3>() = Target.col(0).head<3>();
    Out.resize(Q.size());
    ilk::ik_vel_solve<Eigen::Dynamic, Eigen::Dynamic>(J, Space, V,
                                                      Coords.data(), Out);
  }
  Res = Out;
}
