#include "tirewear/io/road_file.h"

#include <array>
#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tirewear/io/csv_text.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/input_file.h"

namespace tirewear::io {
namespace {

constexpr std::array<std::string_view, 3> kColumns = {"distance_m", "left_mm", "right_mm"};
constexpr std::string_view kHeader = "distance_m,left_mm,right_mm";
constexpr double kMmToM = 1e-3;

// Appends the pieces (a chain of operator+ trips GCC 12's -Wrestrict false positive at -O3).
std::string Cat(std::initializer_list<std::string_view> pieces) {
  std::string s;
  for (std::string_view p : pieces) s.append(p);
  return s;
}

std::string ColumnText(std::size_t col) { return Cat({"column ", std::to_string(col + 1), ": "}); }

}  // namespace

road::RoadProfile ParseRoadCsv(std::string_view text, const std::string& source) {
  int header_line = 0;
  std::vector<double> distance;
  std::vector<double> left;
  std::vector<double> right;
  std::string_view previous_distance;
  std::string why;

  CsvLines lines(text);
  while (lines.Next()) {
    const int line_number = lines.number();
    const std::vector<std::string_view> fields = SplitFields(lines.line());
    if (header_line == 0) {
      header_line = line_number;
      for (std::size_t col = 0; col < kColumns.size(); ++col) {
        if (col >= fields.size()) {
          throw InputError(source, line_number, "",
                           Cat({"header has ", std::to_string(fields.size()),
                                " columns, expected exactly ", kHeader}));
        }
        // The header is named by position, never quoted: a file that is not a road profile
        // (say, /etc/passwd) must not have its first line shown.
        if (fields[col] != kColumns[col]) {
          throw InputError(source, line_number, "",
                           Cat({"column ", std::to_string(col + 1), " of the header: expected '",
                                kColumns[col], "' (the header is exactly ", kHeader, ")"}));
        }
      }
      if (fields.size() != kColumns.size()) {
        throw InputError(source, line_number, "",
                         Cat({"header has ", std::to_string(fields.size()),
                              " columns, expected exactly ", kHeader}));
      }
      continue;
    }

    if (fields.size() != kColumns.size()) {
      throw InputError(source, line_number, "",
                       Cat({"expected 3 fields (", kHeader, ") as in the header on line ",
                            std::to_string(header_line), ", got ", std::to_string(fields.size())}));
    }
    std::array<double, 3> values{};
    for (std::size_t col = 0; col < kColumns.size(); ++col) {
      if (!ParseNumber(fields[col], &values[col], &why)) {
        throw InputError(source, line_number, std::string(kColumns[col]),
                         Cat({ColumnText(col), why}));
      }
    }
    if (!distance.empty() && !(values[0] > distance.back())) {
      throw InputError(source, line_number, std::string(kColumns[0]),
                       Cat({ColumnText(0), "distance must increase strictly: ",
                            SafeToken(fields[0]), " after ", SafeToken(previous_distance)}));
    }
    previous_distance = fields[0];
    distance.push_back(values[0]);
    left.push_back(kMmToM * values[1]);
    right.push_back(kMmToM * values[2]);
  }

  if (header_line == 0) {
    throw InputError(
        source, 0, "",
        Cat({"empty file: expected the header line ", kHeader, " and at least 2 samples"}));
  }
  if (distance.size() < 2) {
    throw InputError(source, 0, "",
                     Cat({"expected at least 2 samples after the header on line ",
                          std::to_string(header_line), ", got ", std::to_string(distance.size())}));
  }
  try {
    return road::FromSamples(std::move(distance), std::move(left), std::move(right), source);
  } catch (const std::invalid_argument& e) {
    // Only FromSamples' size limit on resampling remains possible here.
    throw InputError(source, 0, "", e.what());
  }
}

road::RoadProfile ReadRoadCsv(const std::string& path, const std::string& key) {
  static constexpr InputFileKind kRoad{
      "a road profile CSV (distance_m,left_mm,right_mm)",
      "file not found: expected a road profile CSV (distance_m,left_mm,right_mm)",
      kCsvFileLimitBytes};
  return ParseRoadCsv(ReadInputFile(path, key, kRoad), path);
}

}  // namespace tirewear::io
