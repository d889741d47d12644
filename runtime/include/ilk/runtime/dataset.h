//===- dataset.h - Reading reference datasets -------------------*- C++ -*-===//
//
// Part of the ILK runtime, for generated tests. A dataset is a sequence of
// records of a fixed number of values: the joint state, then for each pose
// output its position (3) and row-major rotation (9). Two encodings:
//  - binary: little-endian float32, the original tool chain's format;
//  - text: numbers separated by blanks or by a comma (with blanks around it
//    or not; one trailing comma per line is allowed, two commas in a row
//    are an empty field, an error); '#' starts a comment line.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_RUNTIME_DATASET_H
#define ILK_RUNTIME_DATASET_H

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ilk {

class Dataset {
public:
  /// Loads \p Path; on failure returns false and sets Error.
  bool load(const std::string &Path, bool Text, size_t RecordSize) {
    Record = RecordSize;
    Values.clear();
    std::ifstream In(Path, Text ? std::ios::in : std::ios::binary);
    if (!In) {
      Error = "cannot open '" + Path + "'";
      return false;
    }
    if (Text) {
      std::string Line;
      for (size_t No = 1; std::getline(In, Line); ++No) {
        if (!Line.empty() && Line[0] == '#')
          continue;
        // Commas become blanks, after checking that no field is empty.
        bool Field = false; // a number since the last comma
        for (char &C : Line) {
          if (C == ',') {
            if (!Field) {
              Error = "'" + Path + "' line " + std::to_string(No) +
                      ": an empty field between commas";
              return false;
            }
            Field = false;
            C = ' ';
          } else if (C != ' ' && C != '\t' && C != '\r') {
            Field = true;
          }
        }
        std::istringstream LS(Line);
        double V;
        while (LS >> V)
          Values.push_back(V);
        if (!LS.eof()) {
          Error = "'" + Path + "' has a token that is not a number";
          return false;
        }
      }
    } else {
      float F;
      while (In.read(reinterpret_cast<char *>(&F), sizeof(F)))
        Values.push_back(F);
    }
    if (Values.empty() || Values.size() % Record) {
      Error = "'" + Path + "' does not hold records of " +
              std::to_string(Record) + " values (" +
              std::to_string(Values.size()) + " values read)";
      return false;
    }
    return true;
  }
  /// Checks that every record holds rotation matrices (within 1e-4) where
  /// \p Poses poses after \p Dofs joint values put them. A dataset written
  /// for another number of poses usually has the same byte count divisible
  /// by both record sizes; read as this one, its "rotations" are other
  /// numbers. On failure sets Error, naming the pose counts that fit.
  bool checkPoses(size_t Dofs, size_t Poses, const std::string &Path) {
    size_t BadRec = 0, BadPose = 0;
    double Off = 0;
    if (rotationsFit(Record, Dofs, Poses, BadRec, BadPose, Off))
      return true;
    std::ostringstream M;
    M << "'" << Path << "' record " << BadRec + 1
      << ": the values where the rotation of pose " << BadPose + 1
      << " belongs are no rotation matrix (off by " << Off
      << "), so the file does not hold records of " << Dofs
      << " joint values and " << Poses << " pose(s) (" << Record << " values)";
    std::string Fits;
    for (size_t P = 1; P <= 16; ++P) {
      size_t R = Dofs + 12 * P, B1, B2;
      double O;
      if (P != Poses && Values.size() % R == 0 &&
          rotationsFit(R, Dofs, P, B1, B2, O))
        Fits += (Fits.empty() ? "" : ", ") + std::to_string(P);
    }
    if (!Fits.empty())
      M << "; it reads as records of " << Fits
        << " pose(s): a dataset of another query";
    Error = M.str();
    return false;
  }
  size_t size() const { return Record ? Values.size() / Record : 0; }
  const double *record(size_t I) const { return Values.data() + I * Record; }

  std::string Error;

private:
  /// Whether the values, read as records of \p Rec values, hold rotations
  /// where \p Poses poses after \p Dofs joint values put them.
  bool rotationsFit(size_t Rec, size_t Dofs, size_t Poses, size_t &BadRec,
                    size_t &BadPose, double &Off) const {
    for (size_t I = 0; I < Values.size() / Rec; ++I)
      for (size_t P = 0; P < Poses; ++P) {
        const double *R = Values.data() + I * Rec + Dofs + 12 * P + 3;
        // |R R^T - I| entrywise, and the determinant against +1.
        double Worst = 0;
        for (int A = 0; A < 3; ++A)
          for (int B = 0; B < 3; ++B) {
            double D = R[3 * A] * R[3 * B] + R[3 * A + 1] * R[3 * B + 1] +
                       R[3 * A + 2] * R[3 * B + 2] - (A == B ? 1.0 : 0.0);
            Worst = D < 0 ? (-D > Worst ? -D : Worst) : (D > Worst ? D : Worst);
          }
        double Det = R[0] * (R[4] * R[8] - R[5] * R[7]) -
                     R[1] * (R[3] * R[8] - R[5] * R[6]) +
                     R[2] * (R[3] * R[7] - R[4] * R[6]);
        double DD = Det > 1 ? Det - 1 : 1 - Det;
        Worst = DD > Worst ? DD : Worst;
        if (!(Worst <= 1e-4)) { // NaN fails too
          BadRec = I;
          BadPose = P;
          Off = Worst;
          return false;
        }
      }
    return true;
  }

  size_t Record = 0;
  std::vector<double> Values;
};

} // namespace ilk

#endif // ILK_RUNTIME_DATASET_H
