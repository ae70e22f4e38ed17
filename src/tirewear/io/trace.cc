#include "tirewear/io/trace.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "tirewear/common/units.h"
#include "tirewear/common/validate.h"
#include "tirewear/io/csv_text.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/input_file.h"

namespace tirewear::io {

Trace ParseTraceCsv(std::string_view text, const std::string& source) {
  std::vector<std::string> raw_names;  // header names as written, time_s first
  std::vector<ChannelUnit> units;      // parsed units, time first
  // SI name -> column index (from 0), to find a repeated channel in one pass.
  std::unordered_map<std::string, std::size_t> column_of;
  int header_line = 0;
  std::vector<double> time;
  std::vector<std::vector<double>> channels;
  std::string_view previous_time_text;
  std::string why;

  // Messages never quote the file beyond a channel name or field made safe by SafeToken;
  // a header that is not a trace (say, the first line of /etc/passwd) is named by position.
  CsvLines lines(text);
  while (lines.Next()) {
    const int line_number = lines.number();
    const std::vector<std::string_view> fields = SplitFields(lines.line());
    if (header_line == 0) {
      header_line = line_number;
      if (fields.front() != "time_s") {
        throw InputError(source, line_number, "",
                         "column 1 of the header: expected time_s (time in seconds), as in "
                         "time_s,speed_kmh");
      }
      if (fields.size() < 2) {
        throw InputError(source, line_number, "",
                         "expected at least one channel after time_s, such as "
                         "time_s,speed_kmh");
      }
      for (std::size_t col = 0; col < fields.size(); ++col) {
        const std::string name(fields[col]);
        const std::string column = "column " + std::to_string(col + 1) + " of the header";
        ChannelUnit unit;
        if (!TryParseChannelUnit(name, &unit, &why)) {
          throw InputError(source, line_number, "", column + ": " + why);
        }
        const auto [it, inserted] = column_of.emplace(unit.si_name, col);
        if (!inserted) {
          throw InputError(source, line_number, "",
                           column + " repeats column " + std::to_string(it->second + 1) +
                               ": duplicate channel '" + SafeToken(unit.si_name) + "'");
        }
        raw_names.push_back(name);
        units.push_back(std::move(unit));
      }
      channels.resize(units.size() - 1);
      continue;
    }

    if (fields.size() != units.size()) {
      throw InputError(source, line_number, "",
                       "expected " + std::to_string(units.size()) +
                           " fields as in the header on line " + std::to_string(header_line) +
                           ", got " + std::to_string(fields.size()));
    }
    for (std::size_t col = 0; col < fields.size(); ++col) {
      const std::string key = SafeToken(raw_names[col]);
      const std::string column = "column " + std::to_string(col + 1) + ": ";
      double value = 0.0;
      if (!ParseNumber(fields[col], &value, &why)) {
        throw InputError(source, line_number, key, column + why);
      }
      const ChannelUnit& unit = units[col];
      const double si = unit.scale * value + unit.offset;
      if (!std::isfinite(si)) {
        throw InputError(
            source, line_number, key,
            column + "expected a value whose SI value is finite, got " + SafeToken(fields[col]));
      }
      if (unit.non_negative && si < 0.0) {
        throw InputError(source, line_number, key,
                         column + "expected a non-negative value, got " + SafeToken(fields[col]));
      }
      if (col == 0) {
        if (!time.empty() && !(si > time.back())) {
          throw InputError(source, line_number, key,
                           column + "time must increase strictly: " + SafeToken(fields[0]) +
                               " after " + SafeToken(previous_time_text));
        }
        time.push_back(si);
        previous_time_text = fields[0];
      } else {
        channels[col - 1].push_back(si);
      }
    }
  }

  if (header_line == 0) {
    throw InputError(source, 0, "", "empty file: expected a header line such as time_s,speed_kmh");
  }
  if (time.size() < 2) {
    throw InputError(
        source, 0, "",
        "expected at least 2 samples after the header, got " + std::to_string(time.size()));
  }
  std::vector<std::string> names;
  names.reserve(units.size() - 1);
  for (std::size_t c = 1; c < units.size(); ++c) names.push_back(units[c].si_name);
  return Trace(std::move(time), std::move(names), std::move(channels), source);
}

Trace ReadTraceCsv(const std::string& path, const std::string& key) {
  static constexpr InputFileKind kTrace{"a CSV trace (time_s,...)",
                                        "file not found: expected a CSV trace (time_s,...)",
                                        kCsvFileLimitBytes};
  return ParseTraceCsv(ReadInputFile(path, key, kTrace), path);
}
}  // namespace tirewear::io
