//===- Conversion.cpp - Conversion code between data representations ------===//
//
// A simple dproto's DDR is first turned into a Store: its C type and, for
// each algebraic element, the accessor text (".im.arr[0]", "(0, 1)", "[3]")
// plus the variable-size ASN.1 arrays whose nCount a write must set. A
// conversion is then a chain of hops between simple dprotos of the same
// semantic (same coord and algebraic: copy; same coord and an alias: copy in
// alias order; a declared conversion: call it), found by breadth-first search,
// with a typed temporary for every intermediate; composites recurse role by
// role in role-name order.
//
//===----------------------------------------------------------------------===//
#include "ilk/DConv/Conversion.h"
#include "ilk/DConv/DataView.h"
#include "ilk/Support/CommandLine.h"
#include "ilk/Support/ErrorHandling.h"

#include <algorithm>
#include <cctype>
#include <deque>
#include <map>
#include <set>

using namespace ilk;
using namespace ilk::dconv;

static const StandardConversion *findStandard(const std::string &Name) {
  for (const StandardConversion &S : getStandardConversions())
    if (Name == S.Name)
      return &S;
  return nullptr;
}

/// A name as a C identifier: '-' and anything else not alphanumeric -> '_'.
static std::string cName(const std::string &N) {
  std::string S = N;
  for (char &C : S)
    if (!std::isalnum(static_cast<unsigned char>(C)) && C != '_')
      C = '_';
  if (S.empty() || std::isdigit(static_cast<unsigned char>(S[0])))
    S = "_" + S;
  return S;
}

static bool isDigitChar(char C) { return C >= '0' && C <= '9'; }

static std::string trim(std::string S) {
  std::string Out;
  for (char C : S)
    if (!std::isspace(static_cast<unsigned char>(C)))
      Out += C;
  return Out;
}

namespace {
struct Store {
  enum Kind { ASN1, Eigen, Array, Ilk } K = Array;
  std::string Type;                       // declaration type
  std::string ArraySuffix;                // "[4]" for c99 arrays
  std::vector<std::string> Access;        // per algebraic element
  std::vector<std::string> ElemScalar;    // per algebraic element
  std::map<std::string, unsigned> Counts; // ".im" -> the nCount writes set
  std::set<std::string> Present; // ".exist.f" of OPTIONAL fields written
  unsigned Rows = 0, Cols = 0;   // Eigen, Ilk, Array shapes
};

/// Where a value lives: an object expression or a pointer to one. Arrays
/// are always named directly.
struct Base {
  std::string Expr;
  bool Pointer = false;
};

std::string access(const Base &B, const Store &St, const std::string &Suffix) {
  switch (St.K) {
  case Store::ASN1:
  case Store::Ilk:
    return B.Expr + (B.Pointer ? "->" : ".") + Suffix.substr(1);
  case Store::Eigen:
    return (B.Pointer ? "(*" + B.Expr + ")" : B.Expr) + Suffix;
  case Store::Array:
    return B.Expr + Suffix;
  }
  return "";
}

std::string addressOf(const Base &B, const Store *St) {
  if (B.Pointer || (St && St->K == Store::Array))
    return B.Expr;
  return "&" + B.Expr;
}

/// The canonical element order of the standard functions' arrays.
struct Canonical {
  std::vector<std::string> Names; // named elements, or
  unsigned Rows = 0, Cols = 0;    // a matrix, row-major
  unsigned size() const {
    return Names.empty() ? Rows * Cols : unsigned(Names.size());
  }
};

Canonical canonicalOf(const std::string &Coord) {
  Canonical C;
  if (Coord == "quaternion")
    C.Names = {"w", "x", "y", "z"};
  else if (Coord == "rpy")
    C.Names = {"roll", "pitch", "yaw"};
  else
    C.Rows = C.Cols = 3;
  return C;
}
} // namespace

struct Generator::Impl {
  Generator &G;
  const ConvOptions &Opts;
  std::vector<std::string> Decls;
  std::string Body;
  unsigned NextTmp = 0, Work = 0, Depth = 0;
  static constexpr unsigned MaxWork = 4096, MaxDepth = 64;
  bool UsesStd = false, UsesASN1 = false, UsesEigen = false, UsesIlk = false;
  std::map<const DProto *, Store> Stores;

  Impl(Generator &G, const ConvOptions &Opts) : G(G), Opts(Opts) {}

  const Model &model() { return G.M; }
  DiagEngine &diags() { return G.Diags; }

  LogicalResult getStore(const DProto &D, const Store *&Out);
  LogicalResult buildASN1(const DProto &D, const DDR &R, const Algebraic &A,
                          Store &St);
  LogicalResult buildEigen(const DProto &D, const DDR &R, const Algebraic &A,
                           Store &St);
  LogicalResult buildArray(const DProto &D, const DDR &R, const Algebraic &A,
                           Store &St);
  LogicalResult buildIlk(const DProto &D, const DDR &R, const Algebraic &A,
                         Store &St);
  LogicalResult convert(const DProto &A, const Base &SA, const DProto &B,
                        const Base &SB);
  LogicalResult convertSimple(const DProto &A, const Base &SA, const DProto &B,
                              const Base &SB);
  LogicalResult hop(const DProto &A, const Base &SA, const DProto &B,
                    const Base &SB);
  LogicalResult canonicalElements(const DProto &D, const std::string &Coord,
                                  const Location &At,
                                  std::vector<unsigned> &Elems);
  void assign(const std::string &Dst, const std::string &DstScalar,
              const std::string &Src, const std::string &SrcScalar);
  void setCounts(const Store &St, const Base &B);
  std::string member(const Base &B, const Path &Field);
};

//===----------------------------------------------------------------------===//
// Stores
//===----------------------------------------------------------------------===//

LogicalResult Generator::Impl::getStore(const DProto &D, const Store *&Out) {
  auto It = Stores.find(&D);
  if (It != Stores.end()) {
    Out = &It->second;
    return success();
  }
  const DDR *R = model().getDDROf(D);
  const Algebraic *A = model().findAlgebraic(D.AlgebraicName);
  if (!R || !A) // check() reported it
    return failure();
  Store St;
  St.Access.resize(A->getNumElements());
  St.ElemScalar.resize(A->getNumElements(), "double");
  LogicalResult OK = failure();
  if (R->MMID == "ASN1")
    OK = buildASN1(D, *R, *A, St);
  else if (R->MMID == "Eigen")
    OK = buildEigen(D, *R, *A, St);
  else if (R->MMID == "c99")
    OK = buildArray(D, *R, *A, St);
  else if (R->MMID == "ilk")
    OK = buildIlk(D, *R, *A, St);
  else
    diags().error(R->Loc) << "dproto '" << D.Name << "': ILK generates no "
                          << "code for data model '" << R->MMID
                          << "' (ASN1, Eigen, c99, ilk)";
  if (failed(OK))
    return failure();
  // Two accessors spelled differently may still name one element.
  std::map<std::string, unsigned> Seen;
  for (const MapEntry &E : D.Dr) {
    unsigned El = *A->findElement(E.Right);
    auto [It, New] = Seen.emplace(St.Access[El], El);
    if (!New && It->second != El) {
      diags().error(E.Left.Loc)
          << "accessor '" << E.Left.str() << "' of dproto '" << D.Name
          << "' names the same storage as the accessor of element '"
          << A->getElementText(It->second) << "'";
      return failure();
    }
  }
  if (St.K == Store::Eigen && G.L == Lang::C99) {
    diags().error(R->Loc) << "dproto '" << D.Name
                          << "' is an Eigen type, which C99 code cannot use "
                             "(--lang c++)";
    return failure();
  }
  Out = &Stores.emplace(&D, std::move(St)).first->second;
  return success();
}

LogicalResult Generator::Impl::buildASN1(const DProto &D, const DDR &R,
                                         const Algebraic &A, Store &St) {
  St.K = Store::ASN1;
  if (!G.S) {
    diags().error(R.IdLoc) << "dproto '" << D.Name << "' is the ASN.1 type '"
                           << R.Id << "': give its module with --asn1";
    return failure();
  }
  std::string Id = trim(R.Id), Mod, Name = Id;
  size_t Dot = Id.rfind('.');
  if (Dot != std::string::npos) {
    Mod = Id.substr(0, Dot);
    Name = Id.substr(Dot + 1);
  }
  const asn1::Module *From = nullptr;
  const asn1::TypeAssignment *TA =
      G.S->findQualified(Id, R.IdLoc, diags(), &From);
  if (!TA)
    return failure();
  if (!TA->Params.empty()) {
    diags().error(R.IdLoc) << "dproto '" << D.Name << "': ASN.1 type '" << Id
                           << "' is parameterized";
    return failure();
  }
  auto T = G.S->resolve(*From, *TA->Ty, diags());
  if (!T)
    return failure();
  St.Type = "asn1Scc" + cName(Name);
  for (const MapEntry &E : D.Dr) {
    unsigned El = *A.findElement(E.Right);
    const asn1::Type *Cur = T.get();
    std::string Suffix;
    auto Fail = [&](const std::string &Why) {
      diags().error(E.Left.Loc) << "accessor '" << E.Left.str() << "' of " << Id
                                << " in dproto '" << D.Name << "': " << Why;
      return failure();
    };
    for (const PathPart &P : E.Left.Parts) {
      if (P.K == PathPart::Pair)
        return Fail("ASN.1 types have no {i,j} elements");
      if (P.K == PathPart::Name) {
        if (Cur->K != asn1::Type::Sequence)
          return Fail("'" + P.Text +
                      "' names a field of something that is "
                      "not a SEQUENCE");
        const asn1::Field *F = nullptr;
        for (const asn1::Field &X : Cur->Fields)
          if (X.Name == P.Text || cName(X.Name) == P.Text)
            F = &X;
        if (!F)
          return Fail("no field '" + P.Text + "'");
        if (asn1::isRenamedDataViewMember(cName(F->Name)) ||
            cName(F->Name) == "exist")
          return Fail("field '" + F->Name +
                      "' has a C keyword or reserved name, which the data "
                      "view renames; ILK does not convert it");
        if (F->Optional)
          St.Present.insert(Suffix + ".exist." + cName(F->Name));
        Suffix += "." + cName(F->Name);
        Cur = F->Ty.get();
        continue;
      }
      // An index into a SEQUENCE OF, or into the one SEQUENCE OF field of a
      // wrapper SEQUENCE (Wrappers-Vector3d's `data`), as the original did.
      if (Cur->K == asn1::Type::Sequence && Cur->Fields.size() == 1 &&
          Cur->Fields[0].Ty->K == asn1::Type::SequenceOf &&
          !asn1::isRenamedDataViewMember(cName(Cur->Fields[0].Name))) {
        if (Cur->Fields[0].Optional)
          St.Present.insert(Suffix + ".exist." + cName(Cur->Fields[0].Name));
        Suffix += "." + cName(Cur->Fields[0].Name);
        Cur = Cur->Fields[0].Ty.get();
      }
      if (Cur->K != asn1::Type::SequenceOf)
        return Fail("index " + std::to_string(P.I) +
                    " into something that is not a SEQUENCE OF");
      // Sizes are whole numbers after resolution; anything else (or beyond
      // any C array) has no layout.
      auto Size = [](const std::optional<asn1::Bound> &B) -> double {
        return B && B->Number ? *B->Number : 0.0;
      };
      double MaxD = Size(Cur->SizeMax), MinD = Size(Cur->SizeMin);
      if (!(MaxD >= 0 && MaxD <= 1e7 && MinD >= 0 && MinD <= MaxD) ||
          MaxD != double(unsigned(MaxD)) || MinD != double(unsigned(MinD)))
        return Fail("its SEQUENCE OF has no usable SIZE");
      unsigned Max = unsigned(MaxD), Min = unsigned(MinD);
      if (P.I >= Max)
        return Fail("index " + std::to_string(P.I) +
                    " is beyond the SEQUENCE OF's size " + std::to_string(Max));
      if (Min != Max) {
        unsigned &N = St.Counts[Suffix];
        N = std::max(N, P.I + 1);
      }
      Suffix += ".arr[" + std::to_string(P.I) + "]";
      Cur = Cur->Element.get();
    }
    // Algebraic elements are real numbers: an INTEGER field would truncate
    // them (a position to whole metres, a quaternion's re to 0) and take
    // NaN or out-of-range values with undefined behaviour.
    if (Cur->K == asn1::Type::Integer)
      return Fail("it is an INTEGER, and dproto elements are real numbers "
                  "that an INTEGER would truncate; the field must be a REAL");
    if (Cur->K != asn1::Type::Real)
      return Fail("it is not a REAL");
    St.ElemScalar[El] = "double";
    St.Access[El] = Suffix;
  }
  UsesASN1 = true;
  return success();
}

/// "Matrix<3,3>", "Matrix<double,4,4>", "Vector4d", "Matrix3f", with or
/// without "Eigen::".
static bool parseEigenId(std::string Id, std::string &Scalar, unsigned &R,
                         unsigned &C) {
  Id = trim(Id);
  if (Id.rfind("Eigen::", 0) == 0)
    Id = Id.substr(7);
  Scalar = "double";
  auto Num = [](const std::string &S, unsigned &V) {
    if (S.empty() || S.size() > 3 ||
        !std::all_of(S.begin(), S.end(), isDigitChar))
      return false;
    V = unsigned(std::stoul(S));
    return V > 0;
  };
  if (Id.rfind("Matrix<", 0) == 0 && Id.back() == '>') {
    std::string In = Id.substr(7, Id.size() - 8);
    std::vector<std::string> Parts;
    size_t B = 0;
    for (size_t I = 0; I <= In.size(); ++I)
      if (I == In.size() || In[I] == ',') {
        Parts.push_back(In.substr(B, I - B));
        B = I + 1;
      }
    if (Parts.size() == 3) {
      if (Parts[0] != "double" && Parts[0] != "float")
        return false;
      Scalar = Parts[0];
      Parts.erase(Parts.begin());
    }
    return Parts.size() == 2 && Num(Parts[0], R) && Num(Parts[1], C);
  }
  for (const char *Kind : {"Vector", "RowVector", "Matrix"}) {
    std::string K = Kind;
    if (Id.rfind(K, 0) != 0 || Id.size() != K.size() + 2)
      continue;
    char N = Id[K.size()], T = Id[K.size() + 1];
    if (N < '2' || N > '6' || (T != 'd' && T != 'f'))
      return false;
    Scalar = T == 'd' ? "double" : "float";
    unsigned V = unsigned(N - '0');
    R = K == "RowVector" ? 1 : V;
    C = K == "Vector" ? 1 : V;
    return true;
  }
  return false;
}

LogicalResult Generator::Impl::buildEigen(const DProto &D, const DDR &R,
                                          const Algebraic &A, Store &St) {
  St.K = Store::Eigen;
  std::string Scalar;
  if (!parseEigenId(R.Id, Scalar, St.Rows, St.Cols)) {
    diags().error(R.IdLoc) << "dproto '" << D.Name << "': '" << R.Id
                           << "' is not an Eigen matrix type (Matrix<R,C>, "
                              "Matrix<double,R,C>, Vector3d, Matrix4f, ...)";
    return failure();
  }
  St.Type = "Eigen::Matrix<" + Scalar + ", " + std::to_string(St.Rows) + ", " +
            std::to_string(St.Cols) + ">";
  for (const MapEntry &E : D.Dr) {
    unsigned El = *A.findElement(E.Right);
    St.ElemScalar[El] = Scalar;
    const Path &P = E.Left;
    bool Vec = St.Rows == 1 || St.Cols == 1;
    if (P.Parts.size() == 1 && P.Parts[0].K == PathPart::Pair &&
        P.Parts[0].I < St.Rows && P.Parts[0].J < St.Cols) {
      St.Access[El] = "(" + std::to_string(P.Parts[0].I) + ", " +
                      std::to_string(P.Parts[0].J) + ")";
    } else if (P.Parts.size() == 1 && P.Parts[0].K == PathPart::Index && Vec &&
               P.Parts[0].I < St.Rows * St.Cols) {
      St.Access[El] = "(" + std::to_string(P.Parts[0].I) + ")";
    } else {
      diags().error(P.Loc) << "accessor '" << P.str() << "' of dproto '"
                           << D.Name << "' is not an element of its " << St.Rows
                           << "x" << St.Cols << " Eigen matrix"
                           << (Vec ? " ({i,j} or an index)" : " ({i,j})");
      return failure();
    }
  }
  UsesEigen = true;
  return success();
}

LogicalResult Generator::Impl::buildArray(const DProto &D, const DDR &R,
                                          const Algebraic &A, Store &St) {
  St.K = Store::Array;
  std::string Id = trim(R.Id);
  std::string Scalar;
  std::vector<unsigned> Dims;
  size_t B = Id.find('[');
  if (B != std::string::npos) {
    Scalar = Id.substr(0, B);
    while (B < Id.size() && Id[B] == '[') {
      size_t E = Id.find(']', B);
      std::string N = E == std::string::npos ? "" : Id.substr(B + 1, E - B - 1);
      if (N.empty() || N.size() > 6 ||
          !std::all_of(N.begin(), N.end(), isDigitChar) || std::stoul(N) == 0) {
        Dims.clear();
        break;
      }
      Dims.push_back(unsigned(std::stoul(N)));
      B = E + 1;
    }
    if (B != Id.size())
      Dims.clear();
  }
  if ((Scalar != "double" && Scalar != "float") || Dims.empty() ||
      Dims.size() > 2) {
    diags().error(R.IdLoc) << "dproto '" << D.Name << "': '" << R.Id
                           << "' is not a C array type (double[N], "
                              "double[R][C], float[N])";
    return failure();
  }
  St.Type = Scalar;
  St.Rows = Dims[0];
  St.Cols = Dims.size() == 2 ? Dims[1] : 1;
  for (unsigned N : Dims)
    St.ArraySuffix += "[" + std::to_string(N) + "]";
  for (const MapEntry &E : D.Dr) {
    unsigned El = *A.findElement(E.Right);
    St.ElemScalar[El] = Scalar;
    const Path &P = E.Left;
    bool One = P.Parts.size() == 1;
    const PathPart *Q = One ? &P.Parts[0] : nullptr;
    if (Q && Dims.size() == 1 && Q->K == PathPart::Index && Q->I < Dims[0]) {
      St.Access[El] = "[" + std::to_string(Q->I) + "]";
    } else if (Q && Dims.size() == 2 && Q->K == PathPart::Pair &&
               Q->I < Dims[0] && Q->J < Dims[1]) {
      St.Access[El] =
          "[" + std::to_string(Q->I) + "][" + std::to_string(Q->J) + "]";
    } else if (Q && Dims.size() == 1 && Q->K == PathPart::Pair &&
               A.K == Algebraic::Matrix && A.Rows * A.Cols == Dims[0] &&
               Q->I < A.Rows && Q->J < A.Cols) {
      // {i,j} into a flat array: row-major in the algebraic's shape.
      St.Access[El] = "[" + std::to_string(Q->I * A.Cols + Q->J) + "]";
    } else {
      diags().error(P.Loc) << "accessor '" << P.str() << "' of dproto '"
                           << D.Name << "' is not an element of " << R.Id;
      return failure();
    }
  }
  return success();
}

LogicalResult Generator::Impl::buildIlk(const DProto &D, const DDR &R,
                                        const Algebraic &A, Store &St) {
  St.K = Store::Ilk;
  static const struct {
    const char *Names[3];
    const char *Type;
    unsigned Rows, Cols;
  } Types[] = {
      {{"pose", "pose_t", "ilk_pose_t"}, "ilk_pose_t", 4, 4},
      {{"rot", "rot_m_t", "ilk_rot_t"}, "ilk_rot_t", 3, 3},
      {{"vec3", "vector3_t", "ilk_vec3_t"}, "ilk_vec3_t", 3, 1},
      {{"twist", "twist_t", "ilk_twist_t"}, "ilk_twist_t", 6, 1},
  };
  std::string Id = trim(R.Id);
  for (const auto &T : Types)
    for (const char *N : T.Names)
      if (Id == N) {
        St.Type = T.Type;
        St.Rows = T.Rows;
        St.Cols = T.Cols;
      }
  if (St.Type.empty()) {
    diags().error(R.IdLoc) << "dproto '" << D.Name << "': '" << R.Id
                           << "' is not a type of ILK's C99 runtime (pose, "
                              "rot, vec3, twist)";
    return failure();
  }
  for (const MapEntry &E : D.Dr) {
    unsigned El = *A.findElement(E.Right);
    const Path &P = E.Left;
    const PathPart *Q = P.Parts.size() == 1 ? &P.Parts[0] : nullptr;
    if (Q && Q->K == PathPart::Pair && Q->I < St.Rows && Q->J < St.Cols)
      St.Access[El] = ".data[" + std::to_string(Q->I * St.Cols + Q->J) + "]";
    else if (Q && Q->K == PathPart::Index && St.Cols == 1 && Q->I < St.Rows)
      St.Access[El] = ".data[" + std::to_string(Q->I) + "]";
    else {
      diags().error(P.Loc) << "accessor '" << P.str() << "' of dproto '"
                           << D.Name << "' is not an element of " << St.Type;
      return failure();
    }
  }
  UsesIlk = true;
  return success();
}

//===----------------------------------------------------------------------===//
// Path search
//===----------------------------------------------------------------------===//

/// The element of \p From that alias \p X (declared either way round)
/// pairs with element \p E of \p To.
static std::optional<unsigned> pairedElement(const Alias &X,
                                             const Algebraic &From,
                                             const Algebraic &To, unsigned E) {
  bool Rev = X.From != From.Name; // declared `To <-> From`
  for (const MapEntry &P : X.Pairs) {
    auto L = (Rev ? To : From).findElement(P.Left);
    auto R = (Rev ? From : To).findElement(P.Right);
    if (L && R && (Rev ? *L : *R) == E)
      return Rev ? *R : *L;
  }
  return std::nullopt;
}

static const Conversion *findDeclared(const Model &M, const DProto &A,
                                      const DProto &B) {
  for (const Conversion &C : M.getConversions())
    if (C.From == A.Name && C.To == B.Name)
      return &C;
  return nullptr;
}

/// The graph the path search walks, for one semantic: its nodes are the
/// simple dprotos of that semantic whose DDR the language holds, in name
/// order. There is a hop X -> Y for a declared conversion X -> Y, and between
/// any two nodes of the same coord whose algebraics are equal or joined by
/// an alias; nodes of one coord and algebraic form a group, and copy hops
/// join whole groups. Built once, so a search costs O(V + E log E) (it used
/// to test every pair of nodes against every conversion).
struct Generator::HopGraph {
  std::vector<const DProto *> Nodes;
  std::map<std::string, unsigned> Index; ///< node by dproto name
  std::vector<unsigned> GroupOf;         ///< node -> group
  std::vector<std::vector<unsigned>> Members,
      Joined;                                  ///< group -> nodes, groups
  std::vector<std::vector<unsigned>> Declared; ///< node -> nodes
  std::map<std::pair<std::string, std::string>, unsigned> GroupIndex;
  std::map<std::string, std::vector<std::string>> Partners; ///< by alias

  /// The groups copy hops join to nodes of \p Coord and \p Algebraic.
  std::vector<unsigned> joinedGroups(const std::string &Coord,
                                     const std::string &Algebraic) const {
    std::vector<unsigned> Out;
    auto Add = [&](const std::string &A) {
      auto It = GroupIndex.find({Coord, A});
      if (It != GroupIndex.end())
        Out.push_back(It->second);
    };
    Add(Algebraic);
    if (auto It = Partners.find(Algebraic); It != Partners.end())
      for (const std::string &B : It->second)
        Add(B);
    return Out;
  }
};

const Generator::HopGraph &Generator::getGraph(const std::string &Semantic) {
  if (!Graphs)
    Graphs = std::make_shared<std::map<std::string, HopGraph>>();
  auto [It, New] = Graphs->emplace(Semantic, HopGraph());
  HopGraph &G = It->second;
  if (!New)
    return G;
  SourceMgr &SM = Diags.getSourceMgr();
  DiagEngine Quiet(SM);
  Quiet.setHandler([](const Diagnostic &) {});
  Generator Q(M, S, Quiet, L);
  ConvOptions O;
  Impl I(Q, O);
  for (const DProto &D : M.getDProtos()) {
    const Store *St;
    if (!D.Composite && D.Semantic == Semantic && succeeded(I.getStore(D, St)))
      G.Nodes.push_back(&D);
  }
  std::sort(G.Nodes.begin(), G.Nodes.end(),
            [](const DProto *A, const DProto *B) { return A->Name < B->Name; });
  for (const Alias &X : M.getAliases())
    if (X.From != X.To) {
      G.Partners[X.From].push_back(X.To);
      G.Partners[X.To].push_back(X.From);
    }
  G.Declared.resize(G.Nodes.size());
  for (unsigned N = 0; N < G.Nodes.size(); ++N) {
    const DProto &D = *G.Nodes[N];
    G.Index.emplace(D.Name, N);
    auto [GI, NewGroup] = G.GroupIndex.emplace(
        std::make_pair(D.Coord, D.AlgebraicName), unsigned(G.Members.size()));
    if (NewGroup)
      G.Members.emplace_back();
    G.Members[GI->second].push_back(N);
    G.GroupOf.push_back(GI->second);
  }
  G.Joined.resize(G.Members.size());
  for (const auto &[Key, Group] : G.GroupIndex)
    G.Joined[Group] = G.joinedGroups(Key.first, Key.second);
  for (const Conversion &C : M.getConversions()) {
    auto F = G.Index.find(C.From), T = G.Index.find(C.To);
    if (F != G.Index.end() && T != G.Index.end())
      G.Declared[F->second].push_back(T->second);
  }
  return G;
}

std::vector<const DProto *> Generator::getReachable(const DProto &From) {
  std::vector<const DProto *> Out;
  if (From.Composite)
    return Out;
  // A path to a dproto that is not in the graph visits everything reachable.
  DProto Nowhere;
  Nowhere.Semantic = From.Semantic;
  findPath(From, Nowhere, &Out);
  std::sort(Out.begin(), Out.end(),
            [](const DProto *A, const DProto *B) { return A->Name < B->Name; });
  return Out;
}

std::vector<const DProto *>
Generator::findPath(const DProto &From, const DProto &To,
                    std::vector<const DProto *> *Seen) {
  if (&From == &To)
    return {&From};
  if (From.Composite || From.Semantic != To.Semantic)
    return {};
  const HopGraph &G = getGraph(From.Semantic);
  // Breadth-first, neighbours in name order (node order), so the search
  // picks the same chain every time. A node's copy hops are the same for
  // its whole group: once one member was expanded, they are all visited.
  constexpr int Unseen = -2, Root = -1;
  std::vector<int> Prev(G.Nodes.size(), Unseen);
  std::vector<char> Expanded(G.Members.size(), 0);
  auto FromIt = G.Index.find(From.Name);
  bool FromInGraph =
      FromIt != G.Index.end() && G.Nodes[FromIt->second] == &From;
  std::deque<int> Queue{FromInGraph ? int(FromIt->second) : Root};
  if (FromInGraph)
    Prev[FromIt->second] = Root;
  std::vector<unsigned> Next;
  while (!Queue.empty()) {
    int X = Queue.front();
    Queue.pop_front();
    Next.clear();
    std::vector<unsigned> Groups;
    if (X == Root) { // From has no store here: its hops by name
      Groups = G.joinedGroups(From.Coord, From.AlgebraicName);
      for (const Conversion &C : M.getConversions())
        if (C.From == From.Name)
          if (auto T = G.Index.find(C.To); T != G.Index.end())
            Next.push_back(T->second);
    } else {
      Next = G.Declared[X];
      if (!Expanded[G.GroupOf[X]]) {
        Expanded[G.GroupOf[X]] = 1;
        Groups = G.Joined[G.GroupOf[X]];
      }
    }
    for (unsigned Gr : Groups)
      Next.insert(Next.end(), G.Members[Gr].begin(), G.Members[Gr].end());
    std::sort(Next.begin(), Next.end());
    Next.erase(std::unique(Next.begin(), Next.end()), Next.end());
    for (unsigned Y : Next) {
      if (Prev[Y] != Unseen)
        continue;
      Prev[Y] = X;
      if (Seen)
        Seen->push_back(G.Nodes[Y]);
      if (G.Nodes[Y] == &To) {
        std::vector<const DProto *> P;
        for (int Z = int(Y); Z != Root; Z = Prev[Z])
          P.push_back(G.Nodes[Z]);
        if (!FromInGraph)
          P.push_back(&From);
        std::reverse(P.begin(), P.end());
        return P;
      }
      Queue.push_back(int(Y));
    }
  }
  return {};
}

//===----------------------------------------------------------------------===//
// Code
//===----------------------------------------------------------------------===//

void Generator::Impl::assign(const std::string &Dst,
                             const std::string &DstScalar,
                             const std::string &Src,
                             const std::string &SrcScalar) {
  Body += "  " + Dst + " = ";
  if (DstScalar != SrcScalar)
    Body += "(" + DstScalar + ")";
  Body += Src + ";\n";
}

void Generator::Impl::setCounts(const Store &St, const Base &B) {
  for (const auto &[Field, N] : St.Counts)
    Body += "  " + access(B, St, Field + ".nCount") + " = " +
            std::to_string(N) + ";\n";
  for (const std::string &Bit : St.Present)
    Body += "  " + access(B, St, Bit) + " = 1;\n";
}

std::string Generator::Impl::member(const Base &B, const Path &Field) {
  std::string Suffix;
  for (const PathPart &P : Field.Parts) {
    if (P.K == PathPart::Name)
      Suffix += "." + cName(P.Text);
    else if (P.K == PathPart::Index)
      Suffix += "[" + std::to_string(P.I) + "]";
    else
      Suffix += "[" + std::to_string(P.I) + "][" + std::to_string(P.J) + "]";
  }
  if (Suffix[0] == '.')
    return B.Expr + (B.Pointer ? "->" : ".") + Suffix.substr(1);
  return (B.Pointer ? "(*" + B.Expr + ")" : B.Expr) + Suffix;
}

LogicalResult Generator::Impl::canonicalElements(const DProto &D,
                                                 const std::string &Coord,
                                                 const Location &At,
                                                 std::vector<unsigned> &Elems) {
  const Algebraic *A = model().findAlgebraic(D.AlgebraicName);
  Canonical C = canonicalOf(Coord);
  auto Direct = [&](const Algebraic &X, std::vector<unsigned> &Out) {
    Out.clear();
    if (!C.Names.empty()) {
      if (X.K == Algebraic::Vector && X.Size == C.size() && Coord == "rpy") {
        for (unsigned I = 0; I < X.Size; ++I)
          Out.push_back(I);
        return true;
      }
      for (const std::string &N : C.Names) {
        Path P;
        P.Parts.push_back(PathPart{PathPart::Name, N, 0, 0});
        auto E = X.findElement(P);
        if (X.K != Algebraic::Scalar || !E)
          return false;
        Out.push_back(*E);
      }
      return X.getNumElements() == C.size();
    }
    if (X.K != Algebraic::Matrix || X.Rows != C.Rows || X.Cols != C.Cols)
      return false;
    for (unsigned I = 0; I < C.size(); ++I)
      Out.push_back(I);
    return true;
  };
  if (Direct(*A, Elems))
    return success();
  // Through an alias to an algebraic in the canonical form.
  std::vector<unsigned> Via;
  for (const Alias &X : model().getAliases()) {
    bool Rev = X.To == A->Name;
    if (X.From != A->Name && !Rev)
      continue;
    const Algebraic *B = model().findAlgebraic(Rev ? X.From : X.To);
    if (!B || B == A || !Direct(*B, Via))
      continue;
    Elems.clear();
    for (unsigned K : Via)
      if (auto InA = pairedElement(X, *A, *B, K))
        Elems.push_back(*InA);
    if (Elems.size() == Via.size())
      return success();
  }
  auto E = diags().error(At);
  E << "dproto '" << D.Name << "' (algebraic " << A->Name << " "
    << A->getShape() << ") cannot feed the standard " << Coord
    << " functions: they need ";
  if (!C.Names.empty()) {
    E << "Scalar{";
    for (size_t I = 0; I < C.Names.size(); ++I)
      E << (I ? "," : "") << C.Names[I];
    E << "}";
  } else {
    E << "Matrix{3,3}";
  }
  E << " or an alias to it";
  return failure();
}

LogicalResult Generator::Impl::hop(const DProto &A, const Base &SA,
                                   const DProto &B, const Base &SB) {
  const Store *TA, *TB;
  if (failed(getStore(A, TA)) || failed(getStore(B, TB)))
    return failure();
  const Algebraic *AA = model().findAlgebraic(A.AlgebraicName);
  const Algebraic *AB = model().findAlgebraic(B.AlgebraicName);
  if (const Conversion *C = findDeclared(model(), A, B)) {
    const StandardConversion *Std = findStandard(C->Function);
    if (!Std) {
      // A user function: f(&src, &dst), arrays by name.
      Body += "  " + C->Function + "(" + addressOf(SA, TA) + ", " +
              addressOf(SB, TB) + ");\n";
      return success();
    }
    ILK_ASSERT(A.Coord == Std->From && B.Coord == Std->To,
               "Model::check() rejects ILK's functions between other coords");
    std::vector<unsigned> In, Out;
    if (failed(canonicalElements(A, Std->From, C->Loc, In)) ||
        failed(canonicalElements(B, Std->To, C->Loc, Out)))
      return failure();
    unsigned K = ++NextTmp;
    std::string TIn = "std" + std::to_string(K) + "_in";
    std::string TOut = "std" + std::to_string(K) + "_out";
    Body += "  {\n    double " + TIn + "[" + std::to_string(In.size()) +
            "];\n    double " + TOut + "[" + std::to_string(Out.size()) +
            "];\n";
    for (unsigned I = 0; I < In.size(); ++I) {
      Body += "  ";
      assign(TIn + "[" + std::to_string(I) + "]", "double",
             access(SA, *TA, TA->Access[In[I]]), TA->ElemScalar[In[I]]);
    }
    Body += "    " + std::string(Std->RuntimeName) + "(" + TIn + ", " + TOut +
            ");\n";
    for (unsigned I = 0; I < Out.size(); ++I) {
      Body += "  ";
      assign(access(SB, *TB, TB->Access[Out[I]]), TB->ElemScalar[Out[I]],
             TOut + "[" + std::to_string(I) + "]", "double");
    }
    Body += "  }\n";
    setCounts(*TB, SB);
    UsesStd = true;
    return success();
  }
  // Element by element, in the destination's element order.
  bool Rev = false;
  const Alias *X =
      AA == AB ? nullptr : model().findAlias(AA->Name, AB->Name, Rev);
  for (unsigned E = 0; E < AB->getNumElements(); ++E) {
    // check() made the alias pair every element.
    unsigned From = X ? pairedElement(*X, *AA, *AB, E).value_or(E) : E;
    assign(access(SB, *TB, TB->Access[E]), TB->ElemScalar[E],
           access(SA, *TA, TA->Access[From]), TA->ElemScalar[From]);
  }
  setCounts(*TB, SB);
  return success();
}

LogicalResult Generator::Impl::convertSimple(const DProto &A, const Base &SA,
                                             const DProto &B, const Base &SB) {
  const Store *St;
  if (failed(getStore(A, St)) || failed(getStore(B, St)))
    return failure();
  std::vector<const DProto *> P = G.findPath(A, B);
  if (P.empty()) {
    auto E = diags().error(B.Loc);
    E << "no conversion from dproto '" << A.Name << "' (" << A.Coord << ", "
      << A.AlgebraicName << ") to dproto '" << B.Name << "' (" << B.Coord
      << ", " << B.AlgebraicName << "): ";
    if (A.Coord == B.Coord)
      E << "the algebraics differ and no alias " << A.AlgebraicName << " <-> "
        << B.AlgebraicName << " is declared";
    else
      E << "no chain of conversions declared from coord " << A.Coord << " to "
        << B.Coord;
    E.attachNote(A.Loc) << "'" << A.Name << "' is defined here";
    return failure();
  }
  if (P.size() <= 2) // the same dproto, or one hop
    return hop(A, SA, B, SB);
  // Intermediates live in typed temporaries.
  std::vector<Base> Bases{SA};
  for (size_t I = 1; I + 1 < P.size(); ++I) {
    const Store *T;
    if (failed(getStore(*P[I], T)))
      return failure();
    std::string Name =
        "tmp" + std::to_string(++NextTmp) + "_" + cName(P[I]->Name);
    Decls.push_back(T->Type + " " + Name + T->ArraySuffix + ";");
    Bases.push_back(Base{Name, false});
  }
  Bases.push_back(SB);
  for (size_t I = 0; I + 1 < P.size(); ++I) {
    Body += "  /* " + P[I]->Name + " -> " + P[I + 1]->Name + " */\n";
    if (failed(hop(*P[I], Bases[I], *P[I + 1], Bases[I + 1])))
      return failure();
  }
  return success();
}

LogicalResult Generator::Impl::convert(const DProto &A, const Base &SA,
                                       const DProto &B, const Base &SB) {
  // Composites of composites can share roles: bound the work and the depth
  // (a role graph of 2^26 leaves is 2 KB of dproto).
  if (++Work > MaxWork || Depth > MaxDepth) {
    diags().error(B.Loc) << "converting '" << A.Name << "' to '" << B.Name
                         << "' needs more than " << MaxWork
                         << " role conversions or nests composites more than "
                         << MaxDepth << " deep";
    return failure();
  }
  if (A.Semantic != B.Semantic) {
    diags().error(B.Loc) << "dprotos '" << A.Name << "' and '" << B.Name
                         << "' have different semantics (" << A.Semantic << ", "
                         << B.Semantic << ")";
    return failure();
  }
  if (A.Composite != B.Composite) {
    const DProto &C = A.Composite ? A : B, &N = A.Composite ? B : A;
    diags().error(B.Loc) << "dproto '" << C.Name << "' is composite and '"
                         << N.Name << "' is not";
    return failure();
  }
  if (!A.Composite)
    return convertSimple(A, SA, B, SB);
  std::set<std::string> RA, RB;
  for (const auto &R : A.Composes)
    RA.insert(R.first);
  for (const auto &R : B.Composes)
    RB.insert(R.first);
  if (RA != RB) {
    std::string Missing;
    for (const std::string &R : RA)
      if (!RB.count(R))
        Missing += (Missing.empty() ? "" : ", ") + R + " (in " + A.Name + ")";
    for (const std::string &R : RB)
      if (!RA.count(R))
        Missing += (Missing.empty() ? "" : ", ") + R + " (in " + B.Name + ")";
    diags().error(B.Loc) << "composite dprotos '" << A.Name << "' and '"
                         << B.Name << "' have different roles: " << Missing;
    return failure();
  }
  for (const std::string &Role : RA) {
    auto Of = [&](const DProto &D) {
      for (const auto &[R, N] : D.Composes)
        if (R == Role)
          return model().findDProto(N);
      return static_cast<const DProto *>(nullptr);
    };
    const DProto *CA = Of(A), *CB = Of(B);
    const Path *FA = A.getFieldOf(Role), *FB = B.getFieldOf(Role);
    if (!CA || !CB || !FA || !FB) // check() reported it
      return failure();
    Body += "  /* " + Role + " */\n";
    ++Depth;
    LogicalResult R = convert(*CA, Base{member(SA, *FA), false}, *CB,
                              Base{member(SB, *FB), false});
    --Depth;
    if (failed(R)) {
      if (Work <= MaxWork)
        diags().note(B.Loc) << "converting role '" << Role << "' of '" << A.Name
                            << "' to '" << B.Name << "'";
      return failure();
    }
  }
  return success();
}

//===----------------------------------------------------------------------===//
// Entry points
//===----------------------------------------------------------------------===//

std::string Generator::describeDDR(const DProto &D) const {
  if (D.Composite) {
    std::string S = "composite {";
    for (size_t I = 0; I < D.Composes.size(); ++I)
      S += (I ? ", " : "") + D.Composes[I].first + " = " + D.Composes[I].second;
    return S + "}";
  }
  const DDR *R = M.getDDROf(D);
  return R ? R->MMID + "{" + R->Id + "}" : "?";
}

LogicalResult Generator::getCType(const DProto &D, std::string &Type,
                                  std::string &ArraySuffix) {
  ArraySuffix.clear();
  if (D.Composite) {
    Type = D.UsingMid.empty() ? cName(D.Name) : D.UsingMid;
    if (L == Lang::C99 && Type.find("::") != std::string::npos) {
      Diags.error(D.Loc) << "usingddr mid '" << Type << "' of dproto '"
                         << D.Name
                         << "' is a C++ name, which C99 code cannot use "
                            "(--lang c++)";
      return failure();
    }
    return success();
  }
  ConvOptions O;
  Impl I(*this, O);
  const Store *St;
  if (failed(I.getStore(D, St)))
    return failure();
  Type = St->Type;
  ArraySuffix = St->ArraySuffix;
  return success();
}

bool Generator::canConvert(const DProto &From, const DProto &To) {
  DiagEngine Quiet(Diags.getSourceMgr());
  Quiet.setHandler([](const Diagnostic &) {});
  Generator Q(M, S, Quiet, L);
  if (!Graphs)
    Graphs = std::make_shared<std::map<std::string, HopGraph>>();
  Q.Graphs = Graphs;
  ConvOptions O;
  Impl I(Q, O);
  return succeeded(I.convert(From, Base{"src", true}, To, Base{"dst", true}));
}

LogicalResult Generator::generate(const std::string &From,
                                  const std::string &To,
                                  const ConvOptions &Opts, std::string &Out) {
  const DProto *A = M.findDProto(From), *B = M.findDProto(To);
  if (!A || !B) {
    Diags.error(Location()) << "no dproto '" << (A ? To : From) << "'";
    return failure();
  }
  Impl I(*this, Opts);
  std::string TA, SA, TB, SB;
  if (failed(getCType(*A, TA, SA)) || failed(getCType(*B, TB, SB)))
    return failure();
  // Accessors are appended to the expressions: anything but a name or a
  // member path is parenthesized (`*p` -> `(*p).x`).
  auto Operand = [](const std::string &E) {
    bool Simple = !E.empty() && !std::isdigit(static_cast<unsigned char>(E[0]));
    for (char C : E)
      Simple = Simple && (std::isalnum(static_cast<unsigned char>(C)) ||
                          C == '_' || C == '.');
    return Simple ? E : "(" + E + ")";
  };
  Base BA{Operand(Opts.SrcExpr), !Opts.Statements && SA.empty()};
  Base BB{Operand(Opts.DstExpr), !Opts.Statements && SB.empty()};
  if (failed(I.convert(*A, BA, *B, BB)))
    return failure();
  std::string Decls;
  for (const std::string &D : I.Decls)
    Decls += "  " + D + "\n";
  if (Opts.Statements) {
    Out = Decls.empty() ? I.Body.substr(0) : "{\n" + Decls + I.Body + "}\n";
    // Statement lists are unindented at top level.
    if (Decls.empty()) {
      std::string S;
      size_t P = 0;
      while (P < Out.size()) {
        size_t E = Out.find('\n', P);
        std::string Line = Out.substr(P, E - P);
        S += (Line.rfind("  ", 0) == 0 ? Line.substr(2) : Line) + "\n";
        P = E + 1;
      }
      Out = S;
    }
    return success();
  }
  Out = "/* Generated by ILK " + std::string(getILKVersion()) +
        " (ilk-dconv): " + A->Name + " -> " + B->Name + ". Do not edit. */\n";
  if (I.UsesASN1)
    Out += "#include \"" + Opts.DataViewHeader + "\"\n";
  if (I.UsesIlk)
    Out += "#include \"ilk/ilk_types.h\"\n";
  if (I.UsesStd)
    Out += "#include \"ilk/ilk_dconv.h\"\n";
  for (const std::string &H : Opts.Includes)
    Out += "#include \"" + H + "\"\n";
  if (I.UsesEigen)
    Out += "#include <Eigen/Core>\n";
  // C before C2X cannot pass a double[R][C] to a const double[R][C]
  // parameter without a diagnostic under -pedantic: such sources are not
  // const there.
  bool ConstSrc =
      !(L == Lang::C99 && std::count(SA.begin(), SA.end(), '[') > 1);
  // The declaration first: MISRA C:2012 rule 8.4 wants one visible at an
  // external definition.
  std::string Head = "void conv_" + cName(A->Name) + "_to_" + cName(B->Name) +
                     "(" + (ConstSrc ? "const " : "") + TA +
                     (SA.empty() ? " *src" : " src" + SA) + ", " + TB +
                     (SB.empty() ? " *dst" : " dst" + SB) + ")";
  Out += "\n" + Head + ";\n" + Head + " {\n" + Decls + I.Body + "}\n";
  return success();
}
