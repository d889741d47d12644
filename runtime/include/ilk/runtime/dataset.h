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
  size_t size() const { return Record ? Values.size() / Record : 0; }
  const double *record(size_t I) const { return Values.data() + I * Record; }

  std::string Error;

private:
  size_t Record = 0;
  std::vector<double> Values;
};

} // namespace ilk

#endif // ILK_RUNTIME_DATASET_H
