//===- Lowering.cpp - From a robot and a query to an ILK module -----------===//
#include "ilk/Parse/Lowering.h"
#include "ilk/IR/Builder.h"
#include "ilk/IR/FrameGraph.h"
#include "ilk/Parse/ClosedFormIK.h"
#include "ilk/Parse/Dynamics.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/Format.h"

#include <algorithm>
#include <map>

using namespace ilk;

/// Output names are identifiers: other characters of frame names become
/// '_' (URDF names such as "lift/carriage"), a leading digit gets a '_'.
static std::string identifierOf(const std::string &S) {
  std::string Out;
  for (char C : S)
    Out += isIdentifierChar(C) ? C : '_';
  if (Out.empty() || !isIdentifierStart(Out[0]))
    Out = "_" + Out;
  return Out;
}

/// Value name hints: [A-Za-z0-9_] only.
static std::string valueNameOf(const std::string &S) {
  std::string Out;
  for (char C : S)
    Out += isIdentifierChar(C) ? C : '_';
  return Out;
}

/// Declares \p V, of its own type, as \p F's output \p N (solvers whose
/// results are built whole: closed-form IK, dynamics).
static Value *addOutput(Function &F, Symbol N, Value *V, Location L) {
  FuncOutput O;
  O.Name = N;
  O.Ty = V->Ty;
  O.Loc = L;
  F.Outputs.push_back(O);
  V->Name = N;
  return V;
}

namespace {

/// A model frame turned into an ILK frame.
struct FrameFact {
  int ModelFrame;     ///< index in RobotModel::Frames
  RigidPose ToParent; ///< rigid pose relative to the parent frame
  Location Loc;
};

/// Resolved frames of one output.
struct Resolved {
  int A, B, C; ///< ILK frame indices: target, reference, coordinates
};

class Lowering {
public:
  Lowering(const RobotModel &M, const Query &Q, SymbolTable &Syms,
           DiagEngine &Diags)
      : RM(M), Q(Q), Syms(Syms), Diags(Diags) {}
  std::unique_ptr<Module> run();

private:
  void buildFacts();
  bool resolve(const FrameRef &R, int &Out);
  bool resolvePair(const FramePair &P, Resolved &Out);
  void lowerInverse(const SolverSpec &S, const Resolved &R,
                    const std::string &FK);
  /// A `method: analytic` solver and its `_nearest` companion.
  void lowerClosedForm(const SolverSpec &S, const Resolved &R);
  /// The chain from ILK frame \p B out to \p A, or nothing and why not.
  std::optional<ClosedFormChain> closedFormChain(int A, int B, bool Position,
                                                 const std::string &FreeJoint,
                                                 std::string &Why);

public:
  /// For ilkc --info: the family of the chain from \p Ref to \p Target.
  std::string describeClosedForm(const std::string &Target,
                                 const std::string &Ref);

private:
  void lowerForward(const std::string &Name, Location Loc,
                    const std::vector<SolverOutput> &Outs,
                    const std::vector<Resolved> &Frames);
  /// ID, FD, Gravity, Bias and MassMatrix solvers (docs/Dynamics.md).
  void lowerDynamics(const SolverSpec &S);

  const RobotModel &RM;
  const Query &Q;
  SymbolTable &Syms;
  DiagEngine &Diags;
  std::unique_ptr<Module> IM;
  std::vector<FrameFact> Facts;
  std::vector<int> ModelToILK; ///< model frame -> ILK frame
  std::vector<int> ModelJointToILK;
  int World = -1, FreeJoint = -1; ///< ILK frame and joint of a floating base
  /// Whether a query's frame name \p N is the floating base's world.
  bool isWorld(const std::string &N) const {
    return World >= 0 && N == RM.WorldName;
  }
  std::unique_ptr<FrameGraph> G;
  bool Ok = true;
};

/// Emits the ops of one function, memoizing poses and motions.
class FunctionBuilder {
public:
  FunctionBuilder(Module &M, const FrameGraph &G,
                  const std::vector<FrameFact> &Facts, Function &F)
      : M(M), G(G), Facts(Facts), F(F) {}

  Value *Q = nullptr, *Qd = nullptr, *Qdd = nullptr;
  Location Loc;              ///< where ops built now come from
  int World = -1, Base = -1; ///< ILK frames of a floating base

  /// Puts the floating base's arguments, added when first used, after the
  /// joint states in a fixed order.
  void orderArgs();

  Value *pose(int A, int B);
  Value *jacobian(int A, int B, int C);
  /// Twist and (if WithAccel) acceleration of A wrt B, at A in C.
  std::pair<Value *, Value *> motion(int A, int B, int C, bool WithAccel);

private:
  Symbol sym(int Frame) const { return M.Frames[Frame].Name; }
  std::string name(int Frame) const { return M.str(sym(Frame)); }
  Value *emit(std::unique_ptr<Op> O, const std::string &Hint = "") {
    if (!Hint.empty())
      O->Result.Name = M.getSymbols().intern(valueNameOf(Hint));
    return F.append(std::move(O))->getResult();
  }
  Value *constPose(int A, int B, const RigidPose &P, Location L);
  /// The floating base's pose, twist and acceleration arguments (body twist
  /// and acceleration: at the base, in base coordinates).
  Value *baseArg(TypeKind K);
  Value *prim(int From, int To);
  Type poseType(int A, int B) const { return Type::pose(sym(A), sym(B)); }
  Type motionType(TypeKind K, int A, int B, int P, int C) const {
    return Type::motion(K, sym(A), sym(B), sym(P), sym(C));
  }

  Module &M;
  const FrameGraph &G;
  const std::vector<FrameFact> &Facts;
  Function &F;
  std::map<std::pair<int, int>, Value *> Poses;
  std::map<std::tuple<int, int, bool>, std::pair<Value *, Value *>> Bodies;
  Value *BaseArgs[3] = {nullptr, nullptr, nullptr}; ///< pose, twist, accel
};

} // namespace

Value *FunctionBuilder::constPose(int A, int B, const RigidPose &P,
                                  Location L) {
  std::vector<double> N;
  for (int R = 0; R < 3; ++R) {
    for (int C = 0; C < 3; ++C)
      N.push_back(P.R(R, C));
    N.push_back(P.P(R));
  }
  return emit(makeConst(poseType(A, B), N, L), name(A) + "__" + name(B));
}

Value *FunctionBuilder::baseArg(TypeKind K) {
  static const char *const Names[] = {"base_pose", "base_twist", "base_accel"};
  int I = K == TypeKind::Pose ? 0 : K == TypeKind::Twist ? 1 : 2;
  if (!BaseArgs[I]) {
    Type T = K == TypeKind::Pose ? poseType(Base, World)
                                 : motionType(K, Base, World, Base, Base);
    BaseArgs[I] = F.addArg(M.getSymbols().intern(Names[I]), T);
  }
  return BaseArgs[I];
}

void FunctionBuilder::orderArgs() {
  std::unique_ptr<Value> Bases[3];
  std::vector<std::unique_ptr<Value>> Args;
  for (auto &A : F.Args) {
    auto *It = std::find(std::begin(BaseArgs), std::end(BaseArgs), A.get());
    if (It == std::end(BaseArgs))
      Args.push_back(std::move(A));
    else
      Bases[It - std::begin(BaseArgs)] = std::move(A);
  }
  for (auto &B : Bases)
    if (B)
      Args.push_back(std::move(B));
  F.Args = std::move(Args);
  for (size_t I = 0; I < F.Args.size(); ++I)
    F.Args[I]->ArgNo = int(I);
}

Value *FunctionBuilder::prim(int From, int To) {
  auto Key = std::make_pair(From, To);
  auto It = Poses.find(Key);
  if (It != Poses.end())
    return It->second;
  bool Up = M.Frames[From].Parent == To; // From is the child
  int Child = Up ? From : To;
  const Frame &CF = M.Frames[Child];
  Location L = Facts[Child].Loc;
  Value *V;
  if (CF.Joint >= 0 && M.Joints[CF.Joint].isFree()) {
    V = baseArg(TypeKind::Pose);
    if (!Up)
      V = emit(makeOp(OpKind::PoseInverse, poseType(From, To), {V}, L),
               name(From) + "__" + name(To));
  } else if (CF.Joint >= 0) {
    auto O = makeOp(OpKind::PoseJoint, poseType(From, To), {Q}, L);
    O->Sym = M.Joints[CF.Joint].Name;
    V = emit(std::move(O), name(From) + "__" + name(To));
  } else if (Up) {
    V = constPose(From, To, Facts[Child].ToParent, L);
  } else {
    RigidPose Inv;
    Inv.R = Facts[Child].ToParent.R.transpose();
    Inv.P = -(Inv.R * Facts[Child].ToParent.P);
    V = constPose(From, To, Inv, L);
  }
  Poses[Key] = V;
  return V;
}

Value *FunctionBuilder::pose(int A, int B) {
  auto Key = std::make_pair(A, B);
  auto It = Poses.find(Key);
  if (It != Poses.end())
    return It->second;
  if (A == B) {
    Value *I = constPose(A, A, RigidPose(), Loc);
    Poses[Key] = I;
    return I;
  }
  // pose(f_k wrt B) = pose(f_k wrt f_k+1) o pose(f_k+1 wrt B), built from
  // the nearest frame on the path whose pose wrt B is already known.
  std::vector<FrameGraph::Step> Path = G.getPath(A, B);
  size_t Known = Path.size(); // index of the first frame with a known pose
  Value *Acc = nullptr;
  for (size_t K = 1; K < Path.size(); ++K) {
    auto Hit = Poses.find({Path[K].From, B});
    if (Hit != Poses.end()) {
      Known = K;
      Acc = Hit->second;
      break;
    }
  }
  if (!Acc) {
    Known = Path.size() - 1;
    Acc = prim(Path[Known].From, B);
  }
  for (size_t K = Known; K-- > 0;) {
    int From = Path[K].From;
    auto O = makeOp(OpKind::PoseCompose, poseType(From, B),
                    {prim(From, Path[K].To), Acc}, Loc);
    Acc = emit(std::move(O), name(From) + "__" + name(B));
    Poses[{From, B}] = Acc;
  }
  return Acc;
}

Value *FunctionBuilder::jacobian(int A, int B, int C) {
  Type ColTy = motionType(TypeKind::Twist, A, B, A, C);
  std::vector<std::pair<int64_t, Value *>> Cols;
  for (const FrameGraph::Step &S : G.getJointSteps(A, B)) {
    if (M.Joints[S.Joint].isFree()) {
      // The floating base's columns, first: the motion of A per unit
      // component of the base's body twist, moved from the base to A.
      Value *X = emit(
          makeOp(OpKind::PoseInverse, poseType(Base, A), {pose(A, Base)}, Loc));
      for (int K = 0; K < 6; ++K) {
        std::vector<double> E(6, 0.0);
        E[size_t(K)] = 1.0;
        Value *Ek = emit(
            makeConst(motionType(TypeKind::Twist, A, B, Base, Base), E, Loc));
        Value *Col =
            emit(makeOp(OpKind::TwistTransport,
                        motionType(TypeKind::Twist, A, B, A, A), {X, Ek}, Loc));
        if (C != A)
          Col =
              emit(makeOp(OpKind::TwistRotate, ColTy, {pose(A, C), Col}, Loc));
        Cols.push_back({K - 6, Col});
      }
      continue;
    }
    int Jf = G.getJointFrame(S.Joint);
    Value *Tj = pose(Jf, C);
    Value *Tp = pose(A, C);
    auto O = makeOp(OpKind::JacCol, ColTy, {Tj, Tp}, Loc);
    O->Sym = M.Joints[S.Joint].Name;
    O->Ints.push_back(S.Polarity);
    Cols.push_back({M.Joints[S.Joint].Coord, emit(std::move(O))});
  }
  std::stable_sort(Cols.begin(), Cols.end(), [](const auto &X, const auto &Y) {
    return X.first < Y.first;
  });
  std::vector<Value *> Merged;
  for (size_t I = 0; I < Cols.size(); ++I) {
    if (I && Cols[I].first == Cols[I - 1].first) {
      // Joints sharing a coordinate (mimic joints) add up in one column.
      Merged.back() = emit(makeOp(OpKind::TwistSum, ColTy,
                                  {Merged.back(), Cols[I].second}, Loc));
      continue;
    }
    Merged.push_back(Cols[I].second);
  }
  Type JT = Type::jac(Merged.size(), sym(A), sym(B), sym(A), sym(C));
  return emit(makeOp(OpKind::JacMake, JT, Merged, Loc),
              "J_" + name(A) + "_" + name(B));
}

std::pair<Value *, Value *> FunctionBuilder::motion(int A, int B, int C,
                                                    bool WithAccel) {
  // The body motion of A wrt B, at A in A, propagated from B outwards.
  auto Key = std::make_tuple(A, B, WithAccel);
  std::pair<Value *, Value *> Body;
  auto It = Bodies.find(Key);
  if (It != Bodies.end()) {
    Body = It->second;
  } else {
    Value *V = nullptr, *Acc = nullptr;
    int Target = B; // frame naming the body V describes
    for (const FrameGraph::Step &S : G.getPath(B, A)) {
      Value *Vt = nullptr, *At = nullptr;
      if (V) {
        Value *T = prim(S.From, S.To);
        int Named = S.Joint < 0 ? S.To : Target;
        Vt = emit(makeOp(OpKind::TwistTransport,
                         motionType(TypeKind::Twist, Named, B, S.To, S.To),
                         {T, V}, Loc));
        if (WithAccel)
          At = emit(makeOp(OpKind::AccelTransport,
                           motionType(TypeKind::Accel, Named, B, S.To, S.To),
                           {T, Acc, V}, Loc));
      }
      if (S.Joint < 0) {
        V = Vt, Acc = At;
        if (V)
          Target = S.To;
        continue;
      }
      Value *Vj, *Aj = nullptr;
      if (M.Joints[S.Joint].isFree()) {
        // Lowering::lowerForward rejects motions of the world wrt the robot.
        ILK_ASSERT(S.Polarity == 1, "floating base crossed backwards");
        Vj = baseArg(TypeKind::Twist);
        if (WithAccel)
          Aj = baseArg(TypeKind::Accel);
      } else {
        Symbol J = M.Joints[S.Joint].Name;
        auto JO = makeOp(OpKind::TwistJoint,
                         motionType(TypeKind::Twist, S.To, S.From, S.To, S.To),
                         {Qd}, Loc);
        JO->Sym = J;
        Vj = emit(std::move(JO));
        if (WithAccel) {
          auto AO =
              makeOp(OpKind::AccelJoint,
                     motionType(TypeKind::Accel, S.To, S.From, S.To, S.To),
                     {Qdd}, Loc);
          AO->Sym = J;
          Aj = emit(std::move(AO));
        }
      }
      if (!V) {
        V = Vj, Acc = Aj;
      } else {
        V = emit(makeOp(OpKind::TwistAdd,
                        motionType(TypeKind::Twist, S.To, B, S.To, S.To),
                        {Vj, Vt}, Loc));
        if (WithAccel)
          Acc = emit(makeOp(OpKind::AccelAdd,
                            motionType(TypeKind::Accel, S.To, B, S.To, S.To),
                            {Aj, At, Vj, Vt}, Loc));
      }
      Target = S.To;
    }
    if (!V) {
      // Nothing moves A relative to B.
      V = emit(makeConst(motionType(TypeKind::Twist, A, B, A, A),
                         std::vector<double>(6, 0.0), Loc));
      if (WithAccel)
        Acc = emit(makeConst(motionType(TypeKind::Accel, A, B, A, A),
                             std::vector<double>(6, 0.0), Loc));
    }
    Body = {V, Acc};
    Bodies[Key] = Body;
  }
  if (C == A)
    return Body;
  Value *R = pose(A, C);
  Value *V =
      emit(makeOp(OpKind::TwistRotate, motionType(TypeKind::Twist, A, B, A, C),
                  {R, Body.first}, Loc));
  Value *Acc = nullptr;
  if (WithAccel)
    Acc = emit(makeOp(OpKind::AccelRotate,
                      motionType(TypeKind::Accel, A, B, A, C), {R, Body.second},
                      Loc));
  return {V, Acc};
}

void Lowering::buildFacts() {
  IM->Name = Syms.intern(RM.Name);
  IM->Loc = RM.Loc;
  ModelToILK.assign(RM.Frames.size(), -1);
  ModelJointToILK.assign(RM.Joints.size(), -1);
  if (RM.FloatingBase) {
    // The floating base's free joint first, named apart from the model's.
    std::string Name = RM.getFloatingJointName();
    while (RM.findJoint(Name) >= 0 && RM.FloatingJointName.empty())
      Name += "_";
    Joint FJ;
    FJ.Name = Syms.intern(Name);
    FJ.Kind = JointKind::Free;
    FJ.Loc = RM.FloatingLoc;
    FreeJoint = int(IM->Joints.size());
    IM->Joints.push_back(FJ);
  }
  // Movable joints, in coordinate order, mimic joints after their master.
  std::vector<int> Order = RM.getCoordJoints();
  for (size_t J = 0; J < RM.Joints.size(); ++J)
    if (RM.Joints[J].Kind != ModelJointKind::Fixed && RM.Joints[J].Coord < 0)
      Order.push_back(int(J));
  for (int J : Order) {
    const ModelJoint &MJ = RM.Joints[J];
    Joint IJ;
    IJ.Name = Syms.intern(MJ.Name);
    IJ.Kind = MJ.Kind == ModelJointKind::Prismatic ? JointKind::Prismatic
                                                   : JointKind::Revolute;
    if (MJ.MimicOf >= 0) {
      IJ.Coord = uint32_t(RM.Joints[MJ.MimicOf].Coord);
      IJ.Scale = MJ.MimicMultiplier;
      IJ.Offset = MJ.MimicOffset;
    } else {
      IJ.Coord = uint32_t(MJ.Coord);
    }
    for (int K = 0; K < 3; ++K)
      IJ.Axis[K] = MJ.Axis(K);
    IJ.HasLimits = MJ.HasLimits;
    IJ.Lower = MJ.Lower;
    IJ.Upper = MJ.Upper;
    // A URDF's speed and effort limits, where they are numbers at all.
    auto Usable = [](double V) { return std::isfinite(V) && V > 0 ? V : 0.0; };
    IJ.MaxVelocity = Usable(MJ.Velocity);
    IJ.MaxEffort = Usable(MJ.Effort);
    IJ.Loc = MJ.Loc;
    ModelJointToILK[J] = int(IM->Joints.size());
    IM->Joints.push_back(IJ);
  }
  // Frames depth-first from the base: link, its user frames, then for each
  // child joint the joint frame and the child's subtree.
  std::vector<int> LinkFrame(RM.Links.size(), -1),
      JointFrame(RM.Joints.size(), -1);
  std::vector<std::vector<int>> UserFrames(RM.Links.size());
  for (size_t I = 0; I < RM.Frames.size(); ++I) {
    const ModelFrame &MF = RM.Frames[I];
    if (MF.K == ModelFrame::LinkFrame)
      LinkFrame[MF.Link] = int(I);
    else if (MF.K == ModelFrame::JointFrame)
      JointFrame[MF.Joint] = int(I);
    else
      UserFrames[MF.Link].push_back(int(I));
  }
  auto Add = [&](int MF, int Parent, int Joint, const RigidPose &P,
                 Location L) {
    Frame F;
    F.Name = Syms.intern(RM.Frames[MF].Name);
    F.Parent = Parent;
    F.Joint = Joint;
    F.Loc = L;
    ModelToILK[MF] = int(IM->Frames.size());
    IM->Frames.push_back(F);
    Facts.push_back({MF, P, L});
    return int(IM->Frames.size()) - 1;
  };
  int BaseParent = -1;
  if (RM.FloatingBase) {
    // The world: a root frame of no model frame.
    Frame W;
    W.Name = Syms.intern(RM.WorldName);
    W.Loc = RM.FloatingLoc;
    World = BaseParent = int(IM->Frames.size());
    IM->Frames.push_back(W);
    Facts.push_back({-1, RigidPose(), W.Loc});
  }
  std::vector<std::pair<int, int>> Stack; // (link, its ILK frame)
  Stack.push_back({0, Add(LinkFrame[0], BaseParent, FreeJoint, RigidPose(),
                          RM.Links[0].Loc)});
  while (!Stack.empty()) {
    auto [L, LF] = Stack.back();
    Stack.pop_back();
    for (int U : UserFrames[L]) {
      const ModelFrame &MF = RM.Frames[U];
      const UserFrame &UF = RM.Links[L].Frames[MF.UserIndex];
      Add(U, LF, -1, UF.Pose, UF.Loc);
    }
    const std::vector<int> &Kids = RM.Links[L].ChildJoints;
    std::vector<std::pair<int, int>> Next;
    for (int J : Kids) {
      const ModelJoint &MJ = RM.Joints[J];
      int JF = Add(JointFrame[J], LF, -1, MJ.Origin, MJ.Loc);
      int CF =
          Add(LinkFrame[MJ.Child], JF, ModelJointToILK[J], RigidPose(), MJ.Loc);
      Next.push_back({MJ.Child, CF});
    }
    // Depth-first in declaration order.
    for (auto It = Next.rbegin(); It != Next.rend(); ++It)
      Stack.push_back(*It);
  }
  IM->reindex();
  G = std::make_unique<FrameGraph>(*IM);
}

/// What frame \p F of \p RM is, for messages.
static std::string describeFrame(const RobotModel &RM, int F) {
  const ModelFrame &MF = RM.Frames[F];
  switch (MF.K) {
  case ModelFrame::LinkFrame:
    return "the frame '" + MF.Name + "' of link '" + RM.Links[MF.Link].Name +
           "'";
  case ModelFrame::JointFrame:
    return "the frame '" + MF.Name + "' of joint '" + RM.Joints[MF.Joint].Name +
           "'";
  case ModelFrame::User:
    return "the user frame '" + MF.Name + "' of link '" +
           RM.Links[MF.Link].Name + "'";
  }
  return "'" + MF.Name + "'";
}

bool Lowering::resolve(const FrameRef &R, int &Out) {
  if (isWorld(R.Name)) {
    Out = World;
    return true;
  }
  std::vector<int> Amb = RM.findAmbiguous(R.Name);
  if (!Amb.empty()) {
    auto E = Diags.error(R.Loc);
    E << "frame name '" << R.Name << "' is ambiguous in robot '" << RM.Name
      << "': it could be";
    for (size_t I = 0; I < Amb.size(); ++I)
      E << (I ? (I + 1 == Amb.size() ? " or " : ", ") : " ")
        << describeFrame(RM, Amb[I]);
    E << "; use a frame's full name, or rename one of them";
    for (int F : Amb)
      E.attachNote(RM.Frames[F].Loc)
          << "'" << RM.Frames[F].Name << "' is defined here";
    Ok = false;
    return false;
  }
  int MF = RM.findFrame(R.Name);
  if (MF < 0) {
    auto E = Diags.error(R.Loc);
    E << "unknown frame '" << R.Name << "' in robot '" << RM.Name << "'";
    std::string Near = closestMatch(R.Name, RM.getFrameSpellings());
    if (!Near.empty())
      E << "; did you mean '" << Near << "'?";
    Ok = false;
    return false;
  }
  if (Q.HasFramesBlock) {
    bool Declared = false;
    for (const FrameRef &D : Q.DeclaredFrames)
      Declared |= RM.findFrame(D.Name) == MF;
    if (!Declared) {
      auto E = Diags.error(R.Loc);
      E << "frame '" << R.Name << "' is not declared in the Frames block";
      E.attachNote(Q.DeclaredFrames.empty() ? Q.RobotLoc
                                            : Q.DeclaredFrames.front().Loc)
          << "add it here";
      Ok = false;
      return false;
    }
  }
  Out = ModelToILK[MF];
  return true;
}

bool Lowering::resolvePair(const FramePair &P, Resolved &Out) {
  if (!resolve(P.Target, Out.A) || !resolve(P.Ref, Out.B))
    return false;
  Out.C = P.DefaultCoordIsTarget ? Out.A : Out.B;
  if (!P.Coord.Name.empty()) {
    if (P.DefaultCoordIsTarget && RM.findFrame(P.Coord.Name) < 0 &&
        !isWorld(P.Coord.Name)) {
      // The original generator required `cframe` but ignored it.
      Diags.warning(P.Coord.Loc)
          << "cframe '" << P.Coord.Name << "' is not a frame of robot '"
          << RM.Name << "'; using the coordinates of the target '"
          << P.Target.Name << "', as the original generator did";
      return true;
    }
    if (!resolve(P.Coord, Out.C))
      return false;
  }
  return true;
}

void Lowering::lowerForward(const std::string &Name, Location Loc,
                            const std::vector<SolverOutput> &Outs,
                            const std::vector<Resolved> &Frames) {
  auto F = std::make_unique<Function>();
  F->Name = Syms.intern(Name);
  F->Loc = Loc;
  bool NeedQd = false, NeedQdd = false;
  for (const SolverOutput &O : Outs) {
    NeedQd |=
        O.K == SolverOutput::Velocity || O.K == SolverOutput::Acceleration;
    NeedQdd |= O.K == SolverOutput::Acceleration;
  }
  FunctionBuilder B(*IM, *G, Facts, *F);
  if (World >= 0) {
    B.World = World;
    B.Base = G->getSuccessorFrame(FreeJoint);
  }
  Type JS = Type::jstate(IM->getNumDofs());
  B.Q = F->addArg(Syms.intern("q"), JS);
  if (NeedQd)
    B.Qd = F->addArg(Syms.intern("qd"), JS);
  if (NeedQdd)
    B.Qdd = F->addArg(Syms.intern("qdd"), JS);
  std::vector<Value *> Rets;
  // Output name -> where it was requested and which output it is.
  std::map<std::string, std::pair<Location, std::string>> Names;
  for (size_t I = 0; I < Outs.size(); ++I) {
    const SolverOutput &O = Outs[I];
    const Resolved &R = Frames[I];
    B.Loc = O.Frames.Loc;
    std::string T = identifierOf(O.Frames.Target.Name);
    std::string Ref = identifierOf(O.Frames.Ref.Name);
    std::string Out;
    FuncOutput FO;
    FO.Loc = O.Frames.Loc;
    Symbol SA = IM->Frames[R.A].Name, SB = IM->Frames[R.B].Name,
           SC = IM->Frames[R.C].Name;
    bool Floats = FreeJoint >= 0 && G->crossesFreeJoint(R.A, R.B);
    if (Floats && O.K != SolverOutput::Pose &&
        G->getPolarity(FreeJoint, R.A, R.B) < 0) {
      Diags.error(O.Frames.Loc)
          << "the " << getOutputKindName(O.K) << " of '" << O.Frames.Target.Name
          << "' wrt '" << O.Frames.Ref.Name
          << "' is the world's motion relative to the floating robot, which "
             "ILK does not compute; ask for '"
          << O.Frames.Ref.Name << "' wrt '" << O.Frames.Target.Name
          << "' instead";
      Ok = false;
      continue;
    }
    Value *V = nullptr;
    switch (O.K) {
    case SolverOutput::Pose:
      Out = T + "__" + Ref;
      FO.Ty = Type::pose(SA, SB);
      V = B.pose(R.A, R.B);
      if (!O.Implicit && !Floats && G->getPathCoords(*IM, R.A, R.B).empty())
        Diags.warning(O.Frames.Loc)
            << "the pose of '" << O.Frames.Target.Name << "' wrt '"
            << O.Frames.Ref.Name << "' is constant: no joint moves one "
            << "relative to the other";
      break;
    case SolverOutput::Jacobian: {
      Out = "J_" + T + "_" + Ref;
      auto Coords = G->getPathCoords(*IM, R.A, R.B);
      if (Coords.empty() && !Floats && O.Implicit)
        continue; // an end effector fixed to the reference
      if (Coords.empty() && !Floats) {
        Diags.error(O.Frames.Loc)
            << "no joint moves '" << O.Frames.Target.Name << "' relative to '"
            << O.Frames.Ref.Name << "', so their Jacobian has no columns";
        Ok = false;
        continue;
      }
      FO.Ty = Type::jac(Coords.size() + (Floats ? 6 : 0), SA, SB, SA, SC);
      V = B.jacobian(R.A, R.B, R.C);
      break;
    }
    case SolverOutput::Velocity:
      Out = "v__" + T + "__" + Ref;
      FO.Ty = Type::twist(SA, SB, SA, SC);
      V = B.motion(R.A, R.B, R.C, false).first;
      break;
    case SolverOutput::Acceleration:
      Out = "a__" + T + "__" + Ref;
      FO.Ty = Type::accel(SA, SB, SA, SC);
      V = B.motion(R.A, R.B, R.C, true).second;
      break;
    }
    if (!O.Frames.Coord.Name.empty() &&
        R.C != (O.Frames.DefaultCoordIsTarget ? R.A : R.B))
      Out += "__in__" + identifierOf(O.Frames.Coord.Name);
    // The same output twice is an error; different frames whose names
    // sanitize alike ("a-b", "a_b") get numbered names instead.
    std::string Key = std::to_string(int(O.K)) + " " + std::to_string(R.A) +
                      " " + std::to_string(R.B) + " " + std::to_string(R.C);
    const std::string Base = Out;
    for (unsigned N = 2;; ++N) {
      auto It = Names.find(Out);
      if (It == Names.end() || It->second.second == Key)
        break;
      Out = Base + "_" + std::to_string(N);
    }
    auto [It, New] = Names.emplace(Out, std::make_pair(O.Frames.Loc, Key));
    if (!New) {
      auto E = Diags.error(O.Frames.Loc);
      E << "solver '" << Name << "' already has the " << getOutputKindName(O.K)
        << " output '" << Out << "'";
      E.attachNote(It->second.first) << "requested here first";
      Ok = false;
      continue;
    }
    FO.Name = Syms.intern(Out);
    F->Outputs.push_back(FO);
    Rets.push_back(V);
  }
  F->append(makeOp(OpKind::Return, Type(), Rets, Loc));
  B.orderArgs();
  IM->Functions.push_back(std::move(F));
}

void Lowering::lowerInverse(const SolverSpec &S, const Resolved &R,
                            const std::string &FK) {
  // The seed's signatures: ik(desired_position, desired_orientation,
  // q_guess) -> q_ik at position level, ik(q, vector) -> qd_ik at velocity
  // level.
  auto F = std::make_unique<Function>();
  F->Name = Syms.intern(S.Name);
  F->Loc = S.Loc;
  Type JS = Type::jstate(IM->getNumDofs());
  Symbol A = IM->Frames[R.A].Name, B = IM->Frames[R.B].Name;
  Location L = S.IKFrames.Loc;
  bool Pos = S.IKLevel == SolverSpec::Position;
  OpKind K;
  Value *Q = nullptr, *Target = nullptr;
  if (Pos) {
    Value *P = nullptr, *Rot = nullptr;
    if (S.IKSpace != SolverSpec::Angular)
      P = F->addArg(Syms.intern("desired_position"), Type::vec3());
    if (S.IKSpace != SolverSpec::Linear)
      Rot = F->addArg(Syms.intern("desired_orientation"), Type::rot3());
    Q = F->addArg(Syms.intern("q_guess"), JS);
    if (S.IKSpace == SolverSpec::Full) {
      Target =
          F->append(makeOp(OpKind::PoseMake, Type::pose(A, B), {Rot, P}, L))
              ->getResult();
      Target->Name = Syms.intern("desired_pose");
    } else {
      Target = P ? P : Rot;
    }
    K = S.IKSpace == SolverSpec::Full     ? OpKind::IKPos
        : S.IKSpace == SolverSpec::Linear ? OpKind::IKPosLin
                                          : OpKind::IKPosAng;
  } else {
    Q = F->addArg(Syms.intern("q"), JS);
    Target = F->addArg(Syms.intern("vector"), S.IKSpace == SolverSpec::Full
                                                  ? Type::twist(A, B, A, B)
                                                  : Type::vec3());
    K = S.IKSpace == SolverSpec::Full     ? OpKind::IKVel
        : S.IKSpace == SolverSpec::Linear ? OpKind::IKVelLin
                                          : OpKind::IKVelAng;
  }
  auto IK = makeOp(K, JS, {Q, Target}, L);
  IK->Sym = Syms.intern(FK);
  Value *Res = F->append(std::move(IK))->getResult();
  Res->Name = Syms.intern(Pos ? "q_ik" : "qd_ik");
  FuncOutput Out;
  Out.Name = Syms.intern(Pos ? "q_ik" : "qd_ik");
  Out.Ty = JS;
  Out.Loc = L;
  F->Outputs.push_back(Out);
  F->append(makeOp(OpKind::Return, Type(), {Res}, S.Loc));
  IM->Functions.push_back(std::move(F));
}

std::optional<ClosedFormChain>
Lowering::closedFormChain(int A, int B, bool Position,
                          const std::string &FreeJoint, std::string &Why) {
  // The reference must be an ancestor of the target.
  std::vector<int> Path; // frames from the target up to the reference
  for (int F = A; F != B; F = IM->Frames[F].Parent) {
    if (F < 0) {
      Why = "'" + IM->str(IM->Frames[B].Name) + "' is not an ancestor of '" +
            IM->str(IM->Frames[A].Name) +
            "'; a closed form needs a chain from the reference out to the "
            "target";
      return std::nullopt;
    }
    Path.push_back(F);
  }
  // Poses relative to the reference, every joint at angle 0.
  RigidPose Acc;
  ClosedFormChain C;
  C.Position = Position;
  std::vector<bool> Coords(IM->getNumDofs(), false);
  for (size_t I = Path.size(); I-- > 0;) {
    int F = Path[I];
    const RigidPose &P = Facts[F].ToParent;
    Acc.P = Acc.P + Acc.R * P.P;
    Acc.R = Acc.R * P.R;
    int JI = IM->Frames[F].Joint;
    if (JI < 0)
      continue;
    const Joint &J = IM->Joints[JI];
    std::string JN = IM->str(J.Name);
    if (J.Kind != JointKind::Revolute) {
      Why = "joint '" + JN +
            "' is prismatic; ILK's closed forms are for revolute chains";
      return std::nullopt;
    }
    if (Coords[J.Coord]) {
      Why = "joint '" + JN +
            "' shares its coordinate with another joint of the chain (a "
            "mimic joint)";
      return std::nullopt;
    }
    Coords[J.Coord] = true;
    ClosedFormJoint CJ;
    CJ.Joint = unsigned(JI);
    CJ.Axis = Acc.R * Eigen::Vector3d(J.Axis[0], J.Axis[1], J.Axis[2]);
    CJ.Point = Acc.P;
    if (JN == FreeJoint)
      C.Free = int(C.Joints.size());
    C.Joints.push_back(CJ);
  }
  C.Tool = Acc;
  if (!FreeJoint.empty() && C.Free < 0) {
    Why = "'free: " + FreeJoint + "' is not a joint between '" +
          IM->str(IM->Frames[B].Name) + "' and '" +
          IM->str(IM->Frames[A].Name) + "'";
    return std::nullopt;
  }
  return C;
}

void Lowering::lowerClosedForm(const SolverSpec &S, const Resolved &R) {
  auto Fail = [&](Location L, const std::string &Msg) {
    Diags.error(L) << "IK solver '" << S.Name << "': " << Msg;
    Ok = false;
  };
  Location ML = S.MethodLoc.isKnown() ? S.MethodLoc : S.Loc;
  if (S.IKMethod != SolverSpec::Analytic)
    return Fail(S.FreeJoint.Loc, "'free' needs 'method: analytic'");
  if (S.IKLevel != SolverSpec::Position)
    return Fail(ML, "'method: analytic' is for position IK; velocity IK is "
                    "linear and always solved exactly by 'IKvel'");
  if (S.IKSpace == SolverSpec::Angular)
    return Fail(ML, "no closed form for the orientation alone; use 'vect: "
                    "pose' or 'method: numeric'");
  std::string Why;
  std::optional<ClosedFormChain> C = closedFormChain(
      R.A, R.B, S.IKSpace == SolverSpec::Linear, S.FreeJoint.Name, Why);
  std::optional<ClosedFormPlan> Plan;
  if (C)
    Plan = classifyClosedForm(*C, Why);
  if (!Plan) {
    bool AtFree =
        !C && !S.FreeJoint.Name.empty() && Why.rfind("'free:", 0) == 0;
    return Fail(
        AtFree ? S.FreeJoint.Loc : ML,
        "no closed form for this chain: " + Why +
            (C ? " (tolerance " + formatNumber(ClosedFormTolerance) + ")"
               : "") +
            "; use 'method: numeric'");
  }

  Location L = S.IKFrames.Loc;
  unsigned Dofs = IM->getNumDofs();
  for (bool Nearest : {false, true}) {
    auto F = std::make_unique<Function>();
    F->Name = Syms.intern(S.Name + (Nearest ? "_nearest" : ""));
    F->Loc = S.Loc;
    Value *P = F->addArg(Syms.intern("desired_position"), Type::vec3());
    Value *Rot = C->Position ? nullptr
                             : F->addArg(Syms.intern("desired_orientation"),
                                         Type::rot3());
    Value *Free = C->Free < 0
                      ? nullptr
                      : F->addArg(Syms.intern("free_position"), Type::f64());
    Value *QRef =
        Nearest ? F->addArg(Syms.intern("q_ref"), Type::jstate(Dofs)) : nullptr;
    ClosedFormResult Res =
        buildClosedFormIK(*IM, *F, *C, *Plan, P, Rot, Free, L);
    auto Out = [&](const char *N, Value *V) {
      return addOutput(*F, Syms.intern(N), V, L);
    };
    std::vector<Value *> Rets;
    if (Nearest) {
      auto [Q, Kind] =
          buildNearestSolution(*IM, *F, Res, Plan->NumSolutions, QRef, L);
      Rets = {Out("q_ik", Q), Out("kind", Kind)};
    } else {
      Rets = {Out("solutions", Res.Solutions), Out("kinds", Res.Kinds),
              Out("num_solutions", Res.Count)};
    }
    F->append(makeOp(OpKind::Return, Type(), Rets, S.Loc));
    IM->Functions.push_back(std::move(F));
  }
}

void Lowering::lowerDynamics(const SolverSpec &S) {
  std::string Why;
  Location Where;
  if (!checkDynamics(RM, Why, Where)) {
    auto E = Diags.error(S.Loc);
    E << "dynamics solver '" << S.Name << "': " << Why;
    if (Where.isKnown())
      E.attachNote(Where) << "here";
    Ok = false;
    return;
  }
  auto F = std::make_unique<Function>();
  F->Name = Syms.intern(S.Name);
  F->Loc = S.Loc;
  unsigned N = IM->getNumDofs();
  // With a floating base, forces and accelerations have the base's six
  // components first.
  unsigned NB = World >= 0 ? 6 : 0;
  Type JS = Type::jstate(N), Full = Type::jstate(NB + N);
  DynamicsKind K = S.DynKind;
  DynamicsArgs A;
  A.Q = F->addArg(Syms.intern("q"), JS);
  if (K == DynamicsKind::Inverse || K == DynamicsKind::Bias ||
      K == DynamicsKind::Forward)
    A.Qd = F->addArg(Syms.intern("qd"), JS);
  if (K == DynamicsKind::Inverse)
    A.In = F->addArg(Syms.intern("qdd"), JS);
  if (K == DynamicsKind::Forward)
    A.In = F->addArg(Syms.intern("tau"), Full);
  Eigen::Vector3d Grav(S.Gravity[0], S.Gravity[1], S.Gravity[2]);
  if (World >= 0) {
    Symbol W = IM->Frames[size_t(World)].Name,
           Bs = IM->Frames[size_t(G->getSuccessorFrame(FreeJoint))].Name;
    bool Com = K == DynamicsKind::CentreOfMass;
    if ((K != DynamicsKind::MassMatrix && !Grav.isZero(0)) || Com)
      A.BasePose = F->addArg(Syms.intern("base_pose"), Type::pose(Bs, W));
    if (K != DynamicsKind::MassMatrix && K != DynamicsKind::Gravity && !Com)
      A.BaseTwist =
          F->addArg(Syms.intern("base_twist"), Type::twist(Bs, W, Bs, Bs));
    if (K == DynamicsKind::Inverse)
      A.BaseAccel =
          F->addArg(Syms.intern("base_accel"), Type::accel(Bs, W, Bs, Bs));
  }
  auto Out = [&](const char *N, Value *V) {
    return addOutput(*F, Syms.intern(N), V, S.Loc);
  };
  if (K == DynamicsKind::CentreOfMass) {
    if (S.GravityLoc.isKnown()) {
      Diags.error(S.GravityLoc)
          << "solver '" << S.Name << "': the centre of mass takes no gravity";
      Ok = false;
      return;
    }
    auto [C, J] = buildCentreOfMass(*F, RM, A, S.Loc, Why);
    if (!C) {
      Diags.error(S.Loc) << "dynamics solver '" << S.Name << "': " << Why;
      Ok = false;
      return;
    }
    F->append(makeOp(OpKind::Return, Type(),
                     {Out("com", C), Out("com_jacobian", J)}, S.Loc));
    IM->Functions.push_back(std::move(F));
    return;
  }
  DynamicsFrames Fr;
  size_t NJ = RM.Joints.size();
  Fr.Joint.resize(NJ), Fr.JointFrame.resize(NJ), Fr.Child.resize(NJ);
  for (size_t J = 0; J < NJ; ++J) {
    int IJ = ModelJointToILK[J];
    if (IJ < 0 || IM->Joints[size_t(IJ)].isFree())
      continue;
    Fr.Joint[J] = IM->Joints[size_t(IJ)].Name;
    Fr.JointFrame[J] = IM->Frames[size_t(G->getJointFrame(IJ))].Name;
    Fr.Child[J] = IM->Frames[size_t(G->getSuccessorFrame(IJ))].Name;
  }
  for (size_t I = 0; I < RM.Frames.size(); ++I)
    if (RM.Frames[I].K == ModelFrame::LinkFrame && RM.Frames[I].Link == 0)
      Fr.Base = IM->Frames[size_t(ModelToILK[I])].Name;
  if (World >= 0)
    Fr.World = IM->Frames[size_t(World)].Name;
  Value *R = buildDynamics(*F, RM, Fr, K, Grav, A, S.Loc, Why);
  if (!R) {
    Diags.error(S.Loc) << "dynamics solver '" << S.Name << "': " << Why;
    Ok = false;
    return;
  }
  const char *Name = K == DynamicsKind::Inverse      ? "tau"
                     : K == DynamicsKind::Gravity    ? "tau_g"
                     : K == DynamicsKind::Bias       ? "bias"
                     : K == DynamicsKind::MassMatrix ? "mass_matrix"
                                                     : "qdd";
  F->append(makeOp(OpKind::Return, Type(), {Out(Name, R)}, S.Loc));
  IM->Functions.push_back(std::move(F));
}

std::string Lowering::describeClosedForm(const std::string &Target,
                                         const std::string &Ref) {
  IM = std::make_unique<Module>(Syms);
  buildFacts();
  int MA = RM.findFrame(Target), MB = RM.findFrame(Ref);
  ILK_ASSERT(MA >= 0 && MB >= 0, "--info names frames of the model");
  int A = ModelToILK[size_t(MA)], B = ModelToILK[size_t(MB)];
  std::string Why;
  auto Try = [&](bool Position, const std::string &Free) -> std::string {
    std::optional<ClosedFormChain> C =
        closedFormChain(A, B, Position, Free, Why);
    std::optional<ClosedFormPlan> P;
    if (C)
      P = classifyClosedForm(*C, Why);
    return P ? P->describe() : "";
  };
  std::optional<ClosedFormChain> C = closedFormChain(A, B, false, "", Why);
  if (!C)
    return "none: " + Why;
  std::string D;
  switch (C->Joints.size()) {
  case 3:
    D = Try(true, "");
    return D.empty() ? "none: " + Why : "position (vect: linear), " + D;
  case 6:
    D = Try(false, "");
    return D.empty() ? "none: " + Why : "pose, " + D;
  case 7:
    for (const ClosedFormJoint &J : C->Joints) {
      std::string N = IM->str(IM->Joints[J.Joint].Name);
      std::string F = Try(false, N);
      if (!F.empty())
        D += (D.empty() ? "" : "; ") + ("free: " + N + ", " + F);
    }
    return D.empty() ? "none with any one joint given (free:)"
                     : "pose with " + D;
  default:
    return "none: closed forms are for 3 joints (position), 6, or 7 with one "
           "given";
  }
}

std::string ilk::describeClosedForm(const RobotModel &M,
                                    const std::string &Target,
                                    const std::string &Ref) {
  Query Q;
  SymbolTable Syms;
  SourceMgr SM;
  DiagEngine Diags(SM);
  return Lowering(M, Q, Syms, Diags).describeClosedForm(Target, Ref);
}

std::unique_ptr<Module> Lowering::run() {
  IM = std::make_unique<Module>(Syms);
  if (!Q.Robot.empty() && Q.Robot != RM.Name) {
    Diags.error(Q.RobotLoc) << "the query is for robot '" << Q.Robot
                            << "', but the model is robot '" << RM.Name << "'";
    return nullptr;
  }
  if (RM.getNumDofs() == 0) {
    Diags.error(RM.Loc) << "robot '" << RM.Name << "' has no moving joints"
                        << (RM.FloatingBase
                                ? " besides its floating base: ILK needs at "
                                  "least one joint coordinate"
                                : ": its poses are constants, there is no "
                                  "solver to generate");
    return nullptr;
  }
  if (RM.FloatingBase && RM.findFrame(RM.WorldName) >= 0) {
    auto E = Diags.error(RM.FloatingLoc);
    E << "robot '" << RM.Name << "' has a frame named '" << RM.WorldName
      << "', the name of the world frame its floating base moves in";
    if (RM.findFrame(RM.WorldName) == RM.findFrame(RM.Links[0].Name))
      E << " (here its root link: a model fixed to a world link floats by a "
           "free or floating joint from it, not by --floating-base)";
    E.attachNote(RM.Frames[size_t(RM.findFrame(RM.WorldName))].Loc)
        << "'" << RM.WorldName << "' is defined here";
    return nullptr;
  }
  buildFacts();
  for (const FrameRef &D : Q.DeclaredFrames)
    if (RM.findFrame(D.Name) < 0 && !isWorld(D.Name)) {
      auto E = Diags.error(D.Loc);
      E << "unknown frame '" << D.Name << "' in robot '" << RM.Name << "'";
      std::string Near = closestMatch(D.Name, RM.getFrameSpellings());
      if (!Near.empty())
        E << "; did you mean '" << Near << "'?";
      Ok = false;
    }

  std::map<std::string, Location> SolverNames;
  auto Claim = [&](const std::string &N, Location L) {
    auto [It, New] = SolverNames.emplace(N, L);
    if (New)
      return true;
    auto E = Diags.error(L);
    E << "duplicate solver name '" << N << "'";
    E.attachNote(It->second) << "first used here";
    Ok = false;
    return false;
  };
  for (const SolverSpec &S : Q.Solvers)
    if (!isIdentifier(S.Name)) {
      Diags.error(S.Loc) << "solver name '" << S.Name
                         << "' is not a valid identifier";
      Ok = false;
    } else {
      Claim(S.Name, S.Loc);
    }
  if (!Ok)
    return nullptr;

  // Forward solvers first, in query order.
  struct FKSpec {
    std::string Name;
    std::vector<std::tuple<int, int, int, int>> Key; // kind, A, B, C
  };
  std::vector<FKSpec> Specs;
  for (const SolverSpec &S : Q.Solvers) {
    if (S.K != SolverSpec::Forward)
      continue;
    std::vector<Resolved> Frames(S.Outputs.size());
    bool Good = true;
    FKSpec Spec{S.Name, {}};
    for (size_t I = 0; I < S.Outputs.size(); ++I) {
      Good &= resolvePair(S.Outputs[I].Frames, Frames[I]);
      Spec.Key.push_back(
          {S.Outputs[I].K, Frames[I].A, Frames[I].B, Frames[I].C});
    }
    if (!Good)
      continue;
    lowerForward(S.Name, S.Loc, S.Outputs, Frames);
    Specs.push_back(Spec);
  }
  // Each IK solver needs the pose and Jacobian of its frame pair.
  for (const SolverSpec &S : Q.Solvers) {
    if (S.K != SolverSpec::Inverse)
      continue;
    Resolved R;
    if (!resolvePair(S.IKFrames, R))
      continue;
    if (S.IKMethod == SolverSpec::Analytic || !S.FreeJoint.Name.empty()) {
      if (Claim(S.Name + "_nearest", S.Loc))
        lowerClosedForm(S, R);
      continue;
    }
    if (FreeJoint >= 0 && G->crossesFreeJoint(R.A, R.B)) {
      Diags.error(S.IKFrames.Loc)
          << "IK solver '" << S.Name << "': '" << S.IKFrames.Target.Name
          << "' wrt '" << S.IKFrames.Ref.Name
          << "' crosses the floating base; ILK solves IK relative to the base "
             "('"
          << RM.Links[0].Name << "' or a frame on the robot)";
      Ok = false;
      continue;
    }
    if (G->getPathCoords(*IM, R.A, R.B).empty()) {
      Diags.error(S.IKFrames.Loc)
          << "IK solver '" << S.Name << "': no joint moves '"
          << S.IKFrames.Target.Name << "' relative to '" << S.IKFrames.Ref.Name
          << "'";
      Ok = false;
      continue;
    }
    std::vector<std::tuple<int, int, int, int>> Key = {
        {SolverOutput::Pose, R.A, R.B, R.B},
        {SolverOutput::Jacobian, R.A, R.B, R.B}};
    std::string FK;
    for (const FKSpec &Sp : Specs)
      if (Sp.Key == Key)
        FK = Sp.Name;
    if (FK.empty()) {
      FK = "fk__" + S.Name;
      if (!Claim(FK, S.Loc))
        continue;
      SolverOutput P{SolverOutput::Pose, S.IKFrames};
      SolverOutput J{SolverOutput::Jacobian, S.IKFrames};
      P.Frames.Coord = J.Frames.Coord = FrameRef();
      lowerForward(FK, S.Loc, {P, J}, {R, R});
      Specs.push_back({FK, Key});
    }
    lowerInverse(S, R, FK);
  }
  for (const SolverSpec &S : Q.Solvers)
    if (S.K == SolverSpec::Dynamics)
      lowerDynamics(S);
  if (!Ok)
    return nullptr;
  return std::move(IM);
}

std::unique_ptr<Module> ilk::lowerToILK(const RobotModel &M, const Query &Q,
                                        SymbolTable &Syms, DiagEngine &Diags) {
  return Lowering(M, Q, Syms, Diags).run();
}

Query ilk::getDefaultQuery(const RobotModel &M, const DefaultQueryOptions &O) {
  Query Q;
  Q.RobotLoc = M.Loc;
  auto LinkFrameName = [&](int L) {
    for (const ModelFrame &F : M.Frames)
      if (F.K == ModelFrame::LinkFrame && F.Link == L)
        return F.Name;
    return M.Links[L].Name;
  };
  FrameRef Ref =
      O.Wrt.Name.empty() ? FrameRef{LinkFrameName(0), M.Links[0].Loc} : O.Wrt;
  SolverSpec S;
  S.Name = "fk";
  S.Loc = M.Loc;
  auto Add = [&](SolverOutput::Kind K, const FrameRef &T, bool Implicit) {
    SolverOutput Out;
    Out.K = K;
    Out.Frames.Target = T;
    Out.Frames.Ref = Ref;
    Out.Frames.Loc = T.Loc;
    Out.Implicit = Implicit;
    S.Outputs.push_back(Out);
  };
  std::vector<FrameRef> Targets = O.Frames;
  if (Targets.empty())
    for (const ModelFrame &F : M.Frames)
      if ((F.K == ModelFrame::LinkFrame || F.K == ModelFrame::User) &&
          F.Name != Ref.Name && M.findFrame(F.Name) != M.findFrame(Ref.Name))
        Targets.push_back({F.Name, F.Loc});
  for (const FrameRef &T : Targets)
    Add(SolverOutput::Pose, T, O.Frames.empty());
  // End effectors: the leaf links, or the frames asked for.
  if (O.Frames.empty()) {
    for (size_t L = 0; L < M.Links.size(); ++L)
      if (M.Links[L].ChildJoints.empty() && L != 0)
        Add(SolverOutput::Jacobian, {LinkFrameName(int(L)), M.Links[L].Loc},
            true);
  } else {
    for (const FrameRef &T : O.Frames)
      if (M.findFrame(T.Name) >= 0) // else the pose reports it
        Add(SolverOutput::Jacobian, T, true);
  }
  Q.Solvers.push_back(S);
  return Q;
}
