//===- TestUtils.cpp - Helpers shared by the unit tests -------------------===//
#include "TestUtils.h"
#include "ilk/IR/Parser.h"
#include "ilk/IR/Printer.h"
#include "ilk/IR/Verifier.h"
#include "ilk/Support/Format.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <sstream>

using namespace ilk;

std::unique_ptr<TestModule> ilk::parseIR(const std::string &Text, bool Verify) {
  auto T = std::make_unique<TestModule>();
  std::ostringstream Errs;
  T->Diags.setOutput(&Errs);
  T->File = T->SM.addBuffer("test.ilk", Text);
  T->M = parseModule(T->SM, T->Diags, T->Syms, T->File);
  if (T->M && Verify && failed(verifyModule(*T->M, T->Diags)))
    T->M.reset();
  T->Errors = Errs.str();
  return T;
}

std::string ilk::printIR(TestModule &T) {
  PrintOptions PO;
  PO.NativeFile = T.File;
  return printModuleToString(*T.M, T.SM, PO);
}

std::vector<RtValue> ilk::evaluate(const Module &M, const Function &F,
                                   const std::vector<RtValue> &Args) {
  // Callers pass q, qd, qdd to functions of q or of q and qd too.
  std::vector<RtValue> Used(
      Args.begin(), Args.begin() + std::min(Args.size(), F.Args.size()));
  return Evaluator(M).evalFunction(F, Used);
}

static double uni(std::mt19937_64 &G, double Lo, double Hi) {
  return std::uniform_real_distribution<double>(Lo, Hi)(G);
}

static Eigen::Matrix3d randomRotation(std::mt19937_64 &G) {
  Eigen::Quaterniond Q(uni(G, -1, 1), uni(G, -1, 1), uni(G, -1, 1),
                       uni(G, -1, 1));
  Q.normalize();
  return Q.toRotationMatrix();
}

std::vector<RtValue> ilk::randomArgs(const Function &F, std::mt19937_64 &G) {
  std::vector<RtValue> In;
  for (const auto &A : F.Args) {
    const Type &T = A->Ty;
    RtValue V(T.rows(), T.cols());
    if (T.Kind == TypeKind::Pose) {
      V.setIdentity();
      V.topLeftCorner<3, 3>() = randomRotation(G);
      for (int I = 0; I < 3; ++I)
        V(I, 3) = uni(G, -1, 1);
    } else if (T.Kind == TypeKind::Rot3) {
      V = randomRotation(G);
    } else {
      for (int I = 0; I < V.size(); ++I)
        V(I) = uni(G, -2, 2);
    }
    In.push_back(V);
  }
  return In;
}

double ilk::maxRelDiff(const std::vector<RtValue> &A,
                       const std::vector<RtValue> &B) {
  if (A.size() != B.size())
    return INFINITY;
  double W = 0;
  for (size_t K = 0; K < A.size(); ++K) {
    if (A[K].rows() != B[K].rows() || A[K].cols() != B[K].cols())
      return INFINITY;
    for (int I = 0; I < A[K].size(); ++I) {
      double X = A[K](I), Y = B[K](I);
      double D =
          (X == Y || (std::isnan(X) && std::isnan(Y)))
              ? 0.0
              : std::fabs(X - Y) / std::max({1.0, std::fabs(X), std::fabs(Y)});
      if (!(D <= W))
        W = std::isnan(D) ? INFINITY : D;
    }
  }
  return W;
}

namespace {
/// Writes a random module as text, keeping enough bookkeeping to emit only
/// well-typed geometry.
class RandomModule {
public:
  explicit RandomModule(uint64_t Seed) : G(Seed) {}
  std::string build();

private:
  struct FrameInfo {
    std::string Name;
    int Parent = -1;
    int Joint = -1;
    std::string Const; ///< literal of the rigid pose to the parent
  };
  struct JointInfo {
    std::string Name;
    bool Revolute;
    int Coord;
  };
  std::string num(double V) { return formatDouble(V); }
  std::string poseLiteral();
  std::string fresh() { return "%v" + std::to_string(Next++); }
  /// Emits ops computing pose(A wrt B) and returns the value name.
  std::string pose(int A, int B);
  std::string edgePose(int Child, bool Up);
  std::string poseType(int A, int B) {
    return "pose<@" + Frames[A].Name + " wrt @" + Frames[B].Name + ">";
  }
  void function(unsigned Index);

  std::mt19937_64 G;
  std::vector<FrameInfo> Frames;
  std::vector<JointInfo> Joints;
  std::ostringstream Body;
  std::map<std::pair<int, int>, std::string> PoseCache;
  std::string Functions;
  unsigned Next = 0;
  int Dofs = 0;
};
} // namespace

std::string RandomModule::poseLiteral() {
  Eigen::Matrix3d R = randomRotation(G);
  // Axis-aligned rotations and zero offsets, as in real models, half the
  // time: they exercise the folding of exact zeros and ones.
  if (G() % 2) {
    static const double Rs[4][9] = {{1, 0, 0, 0, 1, 0, 0, 0, 1},
                                    {0, -1, 0, 1, 0, 0, 0, 0, 1},
                                    {1, 0, 0, 0, 0, -1, 0, 1, 0},
                                    {0, 0, 1, 0, 1, 0, -1, 0, 0}};
    const double *P = Rs[G() % 4];
    R << P[0], P[1], P[2], P[3], P[4], P[5], P[6], P[7], P[8];
  }
  std::string S = "[";
  for (int I = 0; I < 3; ++I) {
    for (int J = 0; J < 3; ++J)
      S += num(R(I, J)) + ", ";
    S += num(G() % 3 ? uni(G, -1, 1) : 0.0) + (I < 2 ? ", " : "]");
  }
  return S;
}

std::string RandomModule::edgePose(int Child, bool Up) {
  // Pose of Child wrt its parent (Up = false) or of the parent wrt Child.
  const FrameInfo &F = Frames[Child];
  int P = F.Parent;
  std::string V = fresh();
  if (F.Joint >= 0) {
    Body << "    " << V << " = pose.joint @" << Joints[F.Joint].Name
         << ", %q : " << (Up ? poseType(P, Child) : poseType(Child, P)) << "\n";
    return V;
  }
  Body << "    " << V << " = const " << F.Const << " : " << poseType(Child, P)
       << "\n";
  if (!Up)
    return V;
  std::string I = fresh();
  Body << "    " << I << " = pose.inverse " << V << " : " << poseType(P, Child)
       << "\n";
  return I;
}

std::string RandomModule::pose(int A, int B) {
  auto Key = std::make_pair(A, B);
  auto It = PoseCache.find(Key);
  if (It != PoseCache.end())
    return It->second;
  // Walk from A to B: up from A to the common ancestor, then down to B.
  std::vector<int> UpA, UpB;
  for (int F = A; F >= 0; F = Frames[F].Parent)
    UpA.push_back(F);
  for (int F = B; F >= 0; F = Frames[F].Parent)
    UpB.push_back(F);
  int Lca = -1;
  for (int F : UpA)
    if (std::find(UpB.begin(), UpB.end(), F) != UpB.end()) {
      Lca = F;
      break;
    }
  std::string Cur;
  int CurFrame = A;
  for (int F = A; F != Lca; F = Frames[F].Parent) {
    // pose(F wrt parent), composed onto pose(A wrt F).
    std::string E = edgePose(F, false);
    int P = Frames[F].Parent;
    if (Cur.empty()) {
      Cur = E;
    } else {
      std::string V = fresh();
      Body << "    " << V << " = pose.compose " << Cur << ", " << E << " : "
           << poseType(A, P) << "\n";
      Cur = V;
    }
    CurFrame = P;
  }
  std::vector<int> Down;
  for (int F = B; F != Lca; F = Frames[F].Parent)
    Down.push_back(F);
  for (size_t I = Down.size(); I-- > 0;) {
    int F = Down[I];
    std::string E = edgePose(F, true); // pose(parent wrt F)
    if (Cur.empty()) {
      Cur = E;
    } else {
      std::string V = fresh();
      Body << "    " << V << " = pose.compose " << Cur << ", " << E << " : "
           << poseType(A, F) << "\n";
      Cur = V;
    }
    CurFrame = F;
  }
  if (Cur.empty()) {
    Cur = fresh();
    Body << "    " << Cur
         << " = const [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0] : " << poseType(A, A)
         << "\n";
  }
  (void)CurFrame;
  PoseCache[Key] = Cur;
  return Cur;
}

void RandomModule::function(unsigned Index) {
  Body.str("");
  PoseCache.clear();
  std::vector<std::string> Outs, Rets;
  int N = int(Frames.size());
  unsigned NumOut = 1 + G() % 3;
  for (unsigned K = 0; K < NumOut; ++K) {
    int A = int(G() % N), B = int(G() % N);
    std::string P = pose(A, B);
    switch (G() % 3) {
    case 0:
      Outs.push_back("o" + std::to_string(K) + ": " + poseType(A, B));
      Rets.push_back(P);
      break;
    case 1: {
      // A scalar expression of the position and rotation.
      std::string Pos = fresh(), R = fresh(), X = fresh(), Y = fresh(),
                  Z = fresh(), S = fresh(), T = fresh(), U = fresh();
      Body << "    " << Pos << " = pose.pos " << P << " : vec3\n"
           << "    " << R << " = pose.rot " << P << " : rot3\n"
           << "    " << X << " = vec3.get " << Pos << ", " << G() % 3
           << " : f64\n"
           << "    " << Y << " = rot3.get " << R << ", " << G() % 3 << ", "
           << G() % 3 << " : f64\n"
           << "    " << Z << " = mul " << X << ", " << Y << " : f64\n"
           << "    " << S << " = sin " << Z << " : f64\n"
           << "    " << T << " = sub " << S << ", " << X << " : f64\n"
           << "    " << U << " = add " << T << ", " << Y << " : f64\n";
      Outs.push_back("o" + std::to_string(K) + ": f64");
      Rets.push_back(U);
      break;
    }
    default: {
      // The Jacobian of A wrt B in B coordinates, columns by coordinate.
      std::vector<std::pair<int, std::string>> Cols;
      std::vector<int> UpA, UpB;
      for (int F = A; F >= 0; F = Frames[F].Parent)
        UpA.push_back(F);
      for (int F = B; F >= 0; F = Frames[F].Parent)
        UpB.push_back(F);
      auto OnlyIn = [](const std::vector<int> &X, const std::vector<int> &Y,
                       int F) {
        return std::find(X.begin(), X.end(), F) != X.end() &&
               std::find(Y.begin(), Y.end(), F) == Y.end();
      };
      std::string Ty =
          "twist<@" + Frames[A].Name + " wrt @" + Frames[B].Name + ">";
      for (int F = 0; F < N; ++F) {
        if (Frames[F].Joint < 0)
          continue;
        int Pol = OnlyIn(UpA, UpB, F) ? 1 : OnlyIn(UpB, UpA, F) ? -1 : 0;
        if (!Pol)
          continue;
        std::string Tj = pose(Frames[F].Parent, B);
        std::string C = fresh();
        Body << "    " << C << " = jac.col @" << Joints[Frames[F].Joint].Name
             << ", " << Pol << ", " << Tj << ", " << P << " : " << Ty << "\n";
        Cols.push_back({Joints[Frames[F].Joint].Coord, C});
      }
      if (Cols.empty()) {
        Outs.push_back("o" + std::to_string(K) + ": " + poseType(A, B));
        Rets.push_back(P);
        break;
      }
      std::stable_sort(Cols.begin(), Cols.end(),
                       [](auto &X, auto &Y) { return X.first < Y.first; });
      std::vector<std::string> Merged;
      for (size_t I = 0; I < Cols.size(); ++I) {
        if (I && Cols[I].first == Cols[I - 1].first) {
          std::string S = fresh();
          Body << "    " << S << " = twist.sum " << Merged.back() << ", "
               << Cols[I].second << " : " << Ty << "\n";
          Merged.back() = S;
          continue;
        }
        Merged.push_back(Cols[I].second);
      }
      std::string J = fresh();
      std::string JTy = "jac<" + std::to_string(Merged.size()) + ", @" +
                        Frames[A].Name + " wrt @" + Frames[B].Name + ">";
      Body << "    " << J << " = jac.make ";
      for (size_t I = 0; I < Merged.size(); ++I)
        Body << (I ? ", " : "") << Merged[I];
      Body << " : " << JTy << "\n";
      Outs.push_back("o" + std::to_string(K) + ": " + JTy);
      Rets.push_back(J);
      break;
    }
    }
  }
  std::ostringstream F;
  F << "  func @f" << Index << "(%q: jstate<" << Dofs << ">) -> (";
  for (size_t I = 0; I < Outs.size(); ++I)
    F << (I ? ", " : "") << Outs[I];
  F << ") {\n" << Body.str() << "    return ";
  for (size_t I = 0; I < Rets.size(); ++I)
    F << (I ? ", " : "") << Rets[I];
  F << "\n  }\n";
  Functions += F.str();
}

std::string RandomModule::build() {
  unsigned NumLinks = 2 + G() % 6;
  Frames.push_back({"base", -1, -1, ""});
  std::ostringstream Facts;
  for (unsigned L = 1; L <= NumLinks; ++L) {
    int Parent = int(G() % Frames.size());
    // A joint frame on the parent, then the link moved by the joint, and
    // sometimes a user frame on the link.
    FrameInfo Jf{"fj" + std::to_string(L), Parent, -1, poseLiteral()};
    Frames.push_back(Jf);
    JointInfo J{"j" + std::to_string(L), G() % 3 != 0, 0};
    bool Mimic = Dofs > 0 && G() % 5 == 0;
    J.Coord = Mimic ? int(G() % Dofs) : Dofs++;
    // Random unit axes, coordinate axes, and coordinate axes with a small
    // component beside an exact +-1 (unit within the verifier's 1e-9: the
    // lowering used to drop the small component).
    Eigen::Vector3d Axis(uni(G, -1, 1), uni(G, -1, 1), uni(G, -1, 1));
    Axis.normalize();
    int K = int(G() % 3);
    switch (G() % 4) {
    case 0:
      Axis = Eigen::Vector3d::Zero();
      Axis[K] = G() % 2 ? 1 : -1;
      break;
    case 1:
      Axis = Eigen::Vector3d::Zero();
      Axis[K] = G() % 2 ? 1 : -1;
      Axis[(K + 1 + G() % 2) % 3] = uni(G, -3e-5, 3e-5);
      break;
    default:
      break;
    }
    Facts << "  joint @" << J.Name << (J.Revolute ? " revolute" : " prismatic")
          << " coord " << J.Coord;
    if (Mimic)
      Facts << " scale " << num(uni(G, -2, 2)) << " offset "
            << num(uni(G, -1, 1));
    Facts << " axis [" << num(Axis.x()) << ", " << num(Axis.y()) << ", "
          << num(Axis.z()) << "]\n";
    Joints.push_back(J);
    Frames.push_back({"l" + std::to_string(L), int(Frames.size()) - 1,
                      int(Joints.size()) - 1, ""});
    if (G() % 3 == 0)
      Frames.push_back(
          {"u" + std::to_string(L), int(Frames.size()) - 1, -1, poseLiteral()});
  }
  for (const FrameInfo &F : Frames) {
    Facts << "  frame @" << F.Name;
    if (F.Parent >= 0) {
      Facts << " : @" << Frames[F.Parent].Name;
      if (F.Joint >= 0)
        Facts << " via @" << Joints[F.Joint].Name;
    }
    Facts << "\n";
  }
  unsigned NumFuncs = 1 + G() % 3;
  for (unsigned I = 0; I < NumFuncs; ++I)
    function(I);
  return "module @random {\n" + Facts.str() + "\n" + Functions + "}\n";
}

std::string ilk::randomModuleText(uint64_t Seed) {
  return RandomModule(Seed).build();
}
