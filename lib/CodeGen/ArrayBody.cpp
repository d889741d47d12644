//===- ArrayBody.cpp - Straight-line array code of a lowered function -----===//
#include "ilk/CodeGen/ArrayBody.h"
#include "ilk/IR/IK.h"
#include "ilk/IR/OpCases.h"
#include "ilk/Support/ErrorHandling.h"

#include <algorithm>
#include <cmath>

using namespace ilk;

std::string ArrayBodyWriter::constText(double V) const {
  std::string T = Syn.Number(V);
  return std::signbit(V) && !std::isnan(V) ? "(" + T + ")" : T;
}

unsigned ArrayBodyWriter::node(Node N) {
  for (unsigned A : N.Args)
    ++Nodes[A].Uses;
  Nodes.push_back(std::move(N));
  return unsigned(Nodes.size() - 1);
}

unsigned ArrayBodyWriter::constant(double V) {
  Node N;
  N.C = V;
  return node(N);
}

unsigned ArrayBodyWriter::leaf(const std::string &Text) {
  Node N;
  N.K = Node::Leaf;
  N.Text = Text;
  return node(N);
}

unsigned ArrayBodyWriter::less(unsigned X, unsigned Y) {
  Node N;
  N.K = Node::Binary;
  N.Text = "<";
  N.Args = {X, Y};
  return node(N);
}

void ArrayBodyWriter::stmt(const std::string &Name, Stmt Parts) {
  if (!Name.empty())
    Parts.insert(Parts.begin(), Part{Name + " = "});
  for (const Part &P : Parts)
    if (P.Node >= 0)
      ++Nodes[P.Node].Uses;
  Stmts.push_back(std::move(Parts));
}

ArrayBodyWriter::Stmt ArrayBodyWriter::list(const std::vector<unsigned> &E,
                                            const char *Sep) {
  Stmt S;
  for (size_t I = 0; I < E.size(); ++I) {
    if (I)
      S.push_back({Sep});
    S.push_back({"", int(E[I])});
  }
  return S;
}

const char *ArrayBodyWriter::ikSpaceLiteral(const Op &O) {
  const IKSpace Space = getIKSpace(O.Kind);
  return Space == IKSpace::Linear    ? "'linear'"
         : Space == IKSpace::Angular ? "'angular'"
                                     : "'pose'";
}

ArrayBodyWriter::IKTarget ArrayBodyWriter::ikTarget(const Op &O) {
  const std::vector<unsigned> T = elems(O.Operands[1]);
  const IKSpace Space = getIKSpace(O.Kind);
  IKTarget Out;
  if (!isPositionIK(O.Kind)) {
    Out.Twist.assign(6, constant(0));
    for (unsigned I = 0; I < T.size(); ++I)
      Out.Twist[(Space == IKSpace::Linear ? 3 : 0) + I] = T[I];
    return Out;
  }
  Out.Pos.assign(3, constant(0));
  Out.Rot.assign(9, constant(0));
  Out.Rot[0] = Out.Rot[4] = Out.Rot[8] = constant(1);
  if (Space == IKSpace::Linear)
    Out.Pos = T;
  else if (Space == IKSpace::Angular)
    Out.Rot = T;
  else
    for (unsigned Row = 0; Row < 3; ++Row) {
      for (unsigned C = 0; C < 3; ++C)
        Out.Rot[Row * 3 + C] = T[Row * 4 + C];
      Out.Pos[Row] = T[Row * 4 + 3];
    }
  return Out;
}

const std::vector<unsigned> &ArrayBodyWriter::elems(const Value *V) {
  Val &P = Vals[V];
  if (P.E.empty() && !P.Whole.empty())
    readWhole(V, P);
  return P.E;
}

std::string ArrayBodyWriter::whole(const Value *V, int Out) {
  Val &P = Vals[V];
  if (P.Whole.empty())
    P.Whole = assemble(P.E, V->Ty, Out);
  return P.Whole;
}

void ArrayBodyWriter::op(const Op &O) {
  auto A = [&](unsigned I) { return elems(O.Operands[I])[0]; };
  auto Set = [&](unsigned N) { Vals[&O.Result].E = {N}; };
  auto IsConst = [&](unsigned N) { return Nodes[N].K == Node::Const; };
  auto Binary = [&](const char *Sym, double (*Fold)(double, double)) {
    unsigned X = A(0), Y = A(1);
    if (IsConst(X) && IsConst(Y))
      return Set(constant(Fold(Nodes[X].C, Nodes[Y].C)));
    Node N;
    N.K = Node::Binary;
    N.Text = Sym;
    N.Args = {X, Y};
    Set(node(N));
  };
  auto Call = [&](const char *Fn, double (*Fold)(double)) {
    unsigned X = A(0);
    if (IsConst(X))
      return Set(constant(Fold(Nodes[X].C)));
    Node N;
    N.K = Node::Call;
    N.Text = Fn;
    N.Args = {X};
    Set(node(N));
  };
  std::vector<unsigned> Moved;
  if (structuralElements<unsigned>(
          O, [&](const Value *V) { return elems(V); }, Moved)) {
    Vals[&O.Result].E = Moved;
    return;
  }
  switch (O.Kind) {
  case OpKind::Const: {
    std::vector<unsigned> E;
    for (double V : O.Nums)
      E.push_back(constant(V));
    Vals[&O.Result].E = E;
    return;
  }
  case OpKind::Add:
    return Binary("+", [](double X, double Y) { return X + Y; });
  case OpKind::Sub:
    return Binary("-", [](double X, double Y) { return X - Y; });
  case OpKind::Mul:
    return Binary(Syn.Mul, [](double X, double Y) { return X * Y; });
  case OpKind::Div:
    return Binary(Syn.Div, [](double X, double Y) { return X / Y; });
  case OpKind::Neg: {
    unsigned X = A(0);
    if (IsConst(X))
      return Set(constant(-Nodes[X].C));
    Node N;
    N.K = Node::Neg;
    N.Args = {X};
    return Set(node(N));
  }
  case OpKind::Sin:
    return Call(Syn.Sin, [](double X) { return std::sin(X); });
  case OpKind::Cos:
    return Call(Syn.Cos, [](double X) { return std::cos(X); });
  case OpKind::Sqrt:
    return Call(Syn.Sqrt, [](double X) { return std::sqrt(X); });
  case OpKind::Acos:
    return Call(Syn.Acos, [](double X) { return std::acos(X); });
  case OpKind::Floor:
    return Call(Syn.Floor, [](double X) { return std::floor(X); });
  case OpKind::Lt: {
    // A float array, so that arithmetic and outputs keep float64; a select
    // tests the comparison itself.
    unsigned X = A(0), Y = A(1);
    if (IsConst(X) && IsConst(Y))
      return Set(constant(Nodes[X].C < Nodes[Y].C ? 1.0 : 0.0));
    Node Z;
    Z.K = Node::Leaf;
    Z.Text = Syn.Zero;
    Node N;
    N.K = Node::Binary;
    N.Text = "+";
    N.Args = {node(Z), less(X, Y)};
    return Set(node(N));
  }
  case OpKind::Select: {
    unsigned C = A(0);
    if (IsConst(C))
      return Set(Nodes[C].C != 0.0 ? A(1) : A(2));
    const Op *Def = O.Operands[0]->Def;
    unsigned Cond;
    if (Def && Def->Kind == OpKind::Lt) {
      Cond = less(elems(Def->Operands[0])[0], elems(Def->Operands[1])[0]);
    } else {
      Node Ne;
      Ne.K = Node::Binary;
      Ne.Text = Syn.NotEqual;
      Ne.Args = {C, constant(0.0)};
      Cond = node(Ne);
    }
    Node N;
    N.K = Node::Call;
    N.Text = Syn.Where;
    N.Args = {Cond, A(1), A(2)};
    return Set(node(N));
  }
  case OpKind::Atan2: {
    unsigned Y = A(0), X = A(1);
    if (IsConst(Y) && IsConst(X))
      return Set(constant(std::atan2(Nodes[Y].C, Nodes[X].C)));
    Node N;
    N.K = Node::Call;
    N.Text = Syn.Atan2;
    N.Args = {Y, X};
    return Set(node(N));
  }
  ILK_IK_OP_CASES:
    return ikOp(O);
  ILK_MOVE_OP_CASES:
    ilk_unreachable("a make or get op structuralElements did not take");
  ILK_GEOMETRIC_OP_CASES:
    ilk_unreachable("a geometric op after lower-to-scalar");
  case OpKind::Return:
    ilk_unreachable("the return op is written with the outputs");
  }
}

std::string ArrayBodyWriter::expr(unsigned I, std::vector<std::string> &Dead,
                                  unsigned &Depth) {
  const Node &N = Nodes[I];
  std::vector<std::string> A;
  unsigned D = 0;
  for (unsigned X : N.Args) {
    unsigned DX = 0;
    std::string T;
    if (N.K == Node::Call && Nodes[X].K == Node::Const)
      T = "(" + std::string(Syn.Zero) + " + " + constText(Nodes[X].C) +
          ")"; // calls take arrays only
    else
      T = ref(X, Dead);
    const Node &C = Nodes[X];
    bool Inlined = C.Name.empty() && C.K != Node::Const && C.K != Node::Leaf;
    if (Inlined && (C.K == Node::Binary || C.K == Node::Neg))
      T = "(" + T + ")";
    if (Inlined)
      DX = C.Depth;
    D = std::max(D, DX);
    A.push_back(T);
  }
  Depth = D + 1;
  switch (N.K) {
  case Node::Neg:
    return "-" + A[0];
  case Node::Binary:
    return A[0] + " " + N.Text + " " + A[1];
  case Node::Call: {
    std::string L = Syn.CallPrefix + N.Text + "(" + A[0];
    for (size_t I = 1; I < A.size(); ++I)
      L += ", " + A[I];
    return L + ")";
  }
  default:
    ilk_unreachable("leaves have no expression");
  }
}

std::string ArrayBodyWriter::ref(unsigned I, std::vector<std::string> &Dead) {
  Node &N = Nodes[I];
  if (N.K == Node::Const)
    return constText(N.C);
  if (N.K == Node::Leaf)
    return N.Text;
  if (N.Name.empty()) {
    unsigned Depth = 0;
    std::string E = expr(I, Dead, Depth);
    if (N.Uses == 1 && Depth < Syn.MaxInlineDepth) {
      N.Depth = Depth;
      return E;
    }
    // Written before the statement being built, which may still read
    // what E reads: deletions wait for the end of that statement (Dead).
    N.Name = fresh();
    N.Left = N.Uses;
    OS << Syn.Indent << N.Name << " = " << E << Syn.End << "\n";
  }
  if (--N.Left == 0)
    Dead.push_back(N.Name);
  return N.Name;
}

void ArrayBodyWriter::emit(const std::string &Line,
                           std::vector<std::string> &Dead) {
  OS << Syn.Indent << Line << Syn.End << "\n";
  if (Dead.empty())
    return;
  std::string R = release(Dead);
  if (!R.empty())
    OS << Syn.Indent << R << "\n";
  Dead.clear();
}

std::vector<std::string> ArrayBodyWriter::run() {
  for (size_t I = 0; I < F.Args.size(); ++I)
    Vals[F.Args[I].get()].Whole = ArgNames[I];
  // Liveness: what the return reads, transitively.
  PtrSet<Op> Live;
  PtrSet<Value> Used;
  for (size_t I = F.Body.size(); I-- > 0;) {
    const Op &O = *F.Body[I];
    if (O.hasResult() && !Used.count(&O.Result))
      continue;
    Live.insert(&O);
    for (const Value *V : O.Operands)
      Used.insert(V);
  }
  std::vector<std::string> Outs;
  for (const auto &O : F.Body) {
    if (!Live.count(O.get()))
      continue;
    if (O->Kind != OpKind::Return) {
      op(*O);
      continue;
    }
    for (size_t K = 0; K < O->Operands.size(); ++K) {
      const Value *V = O->Operands[K];
      int Out = int(K);
      // An argument returned as it is is assembled anew: of the batch's
      // shape and dtype, and not the caller's array.
      Outs.push_back(V->ArgNo >= 0 ? assemble(elems(V), V->Ty, Out)
                                   : whole(V, Out));
    }
  }
  for (const Stmt &S : Stmts) {
    std::vector<std::string> Dead;
    std::string Line;
    for (const Part &P : S)
      Line += P.Node >= 0 ? ref(unsigned(P.Node), Dead) : P.Text;
    emit(Line, Dead);
  }
  return Outs;
}
