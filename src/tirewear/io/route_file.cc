#include "tirewear/io/route_file.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <pugixml.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "tirewear/common/units.h"
#include "tirewear/common/validate.h"
#include "tirewear/io/csv_text.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/input_file.h"

namespace tirewear::io {

namespace {

constexpr InputFileKind kCycleKind{"a drive-cycle CSV file", "drive-cycle file not found",
                                   kCsvFileLimitBytes};
constexpr InputFileKind kRouteKind{"a route CSV file", "route file not found", kCsvFileLimitBytes};
constexpr InputFileKind kGpsKind{"a GPS CSV file", "GPS file not found", kCsvFileLimitBytes};
constexpr InputFileKind kGpxKind{"a GPX file", "GPX file not found", kCsvFileLimitBytes};

// What a column's values must satisfy.
enum class Check {
  kAny,                 // any finite number
  kNonNegative,         // >= 0
  kFromZeroIncreasing,  // first 0, then strictly increasing
  kIncreasing,          // strictly increasing
  kLatitude,            // -90..90
  kLongitude,           // -180..180
};

struct ColumnSpec {
  std::string_view name;  // as in the header, with its unit suffix
  bool required;
  Check check;
  double scale;  // to SI
};

struct Columns {
  std::vector<std::vector<double>> values;  // per spec, SI; empty for an absent optional column
  std::vector<bool> present;
  int header_line = 0;
};

std::string ColumnList(const std::vector<ColumnSpec>& specs) {
  std::string s;
  for (const ColumnSpec& c : specs) {
    if (!s.empty()) s += ", ";
    s += std::string(c.name);
    if (!c.required) s += " (optional)";
  }
  return s;
}

// A CSV of named columns (any order, each once). Messages: file, line, the column as the key.
Columns ParseColumns(std::string_view text, const std::string& source, const std::string& key,
                     const std::vector<ColumnSpec>& specs) {
  Columns out;
  out.values.resize(specs.size());
  out.present.assign(specs.size(), false);
  std::vector<int> spec_of;  // file column -> spec index
  std::vector<std::string_view> previous(specs.size());
  std::string why;
  CsvLines lines(text);
  while (lines.Next()) {
    const int line = lines.number();
    const std::vector<std::string_view> fields = SplitFields(lines.line());
    if (out.header_line == 0) {
      out.header_line = line;
      for (std::size_t col = 0; col < fields.size(); ++col) {
        const auto it = std::find_if(specs.begin(), specs.end(),
                                     [&](const ColumnSpec& c) { return c.name == fields[col]; });
        const std::string where = "column " + std::to_string(col + 1) + " of the header";
        if (it == specs.end()) {
          throw InputError(source, line, "",
                           where + ": unknown column '" + SafeToken(fields[col]) +
                               "'; expected the columns " + ColumnList(specs));
        }
        const auto index = static_cast<std::size_t>(it - specs.begin());
        if (out.present[index]) {
          throw InputError(source, line, "",
                           where + ": column '" + std::string(it->name) + "' given twice");
        }
        out.present[index] = true;
        spec_of.push_back(static_cast<int>(index));
      }
      for (std::size_t i = 0; i < specs.size(); ++i) {
        if (specs[i].required && !out.present[i]) {
          throw InputError(source, line, key,
                           "missing column '" + std::string(specs[i].name) +
                               "'; expected the columns " + ColumnList(specs));
        }
      }
      continue;
    }
    if (fields.size() != spec_of.size()) {
      throw InputError(source, line, "",
                       "expected " + std::to_string(spec_of.size()) +
                           " fields as in the header on line " + std::to_string(out.header_line) +
                           ", got " + std::to_string(fields.size()));
    }
    for (std::size_t col = 0; col < fields.size(); ++col) {
      const auto index = static_cast<std::size_t>(spec_of[col]);
      const ColumnSpec& spec = specs[index];
      const std::string column_key(spec.name);
      const std::string where = "column " + std::to_string(col + 1) + ": ";
      double value = 0.0;
      if (!ParseNumber(fields[col], &value, &why)) {
        throw InputError(source, line, column_key, where + why);
      }
      std::vector<double>& v = out.values[index];
      switch (spec.check) {
        case Check::kAny:
          break;
        case Check::kNonNegative:
          if (value < 0.0) {
            throw InputError(
                source, line, column_key,
                where + "expected a non-negative value, got " + SafeToken(fields[col]));
          }
          break;
        case Check::kFromZeroIncreasing:
          if (v.empty() && value != 0.0) {
            throw InputError(
                source, line, column_key,
                where + "expected the first value to be 0, got " + SafeToken(fields[col]));
          }
          [[fallthrough]];
        case Check::kIncreasing:
          if (!v.empty() && !(value * spec.scale > v.back())) {
            throw InputError(source, line, column_key,
                             where + "must increase strictly: " + SafeToken(fields[col]) +
                                 " after " + SafeToken(previous[index]));
          }
          break;
        case Check::kLatitude:
          if (value < -90.0 || value > 90.0) {
            throw InputError(
                source, line, column_key,
                where + "expected a latitude in -90..90 degrees, got " + SafeToken(fields[col]));
          }
          break;
        case Check::kLongitude:
          if (value < -180.0 || value > 180.0) {
            throw InputError(
                source, line, column_key,
                where + "expected a longitude in -180..180 degrees, got " + SafeToken(fields[col]));
          }
          break;
      }
      previous[index] = fields[col];
      v.push_back(value * spec.scale);
    }
  }
  if (out.header_line == 0) {
    throw InputError(source, 0, key,
                     "empty file: expected a header line with the columns " + ColumnList(specs));
  }
  const std::size_t rows = out.values[0].size();
  if (rows < 2) {
    throw InputError(source, 0, key,
                     "expected at least 2 rows after the header, got " + std::to_string(rows));
  }
  return out;
}

road::Route ParseCycle(std::string_view text, const std::string& source, const std::string& key,
                       const std::string& name) {
  const Columns c = ParseColumns(text, source, key,
                                 {{"time_s", true, Check::kFromZeroIncreasing, 1.0},
                                  {"speed_kmh", true, Check::kNonNegative, common::kKmhToMs},
                                  {"curvature_1pm", false, Check::kAny, 1.0}});
  try {
    return road::RouteFromCycle(name, c.values[0], c.values[1], c.values[2],
                                road::CurvatureBasis::kTime, {}, source);
  } catch (const std::invalid_argument& e) {
    throw InputError(source, 0, key, e.what());
  }
}

road::DistanceProfile ParseRoute(std::string_view text, const std::string& source,
                                 const std::string& key) {
  Columns c = ParseColumns(text, source, key,
                           {{"distance_m", true, Check::kFromZeroIncreasing, 1.0},
                            {"curvature_1pm", true, Check::kAny, 1.0},
                            {"grade_pct", true, Check::kAny, 0.01},
                            {"speed_kmh", true, Check::kNonNegative, common::kKmhToMs}});
  road::DistanceProfile p;
  p.distance = std::move(c.values[0]);
  p.curvature = std::move(c.values[1]);
  p.grade = std::move(c.values[2]);
  p.speed = std::move(c.values[3]);
  return p;
}

std::vector<road::GpsSample> ParseGps(std::string_view text, const std::string& source,
                                      const std::string& key) {
  const Columns c = ParseColumns(text, source, key,
                                 {{"lat_deg", true, Check::kLatitude, 1.0},
                                  {"lon_deg", true, Check::kLongitude, 1.0},
                                  {"elevation_m", true, Check::kAny, 1.0},
                                  {"time_s", false, Check::kIncreasing, 1.0}});
  std::vector<road::GpsSample> out(c.values[0].size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].lat_deg = c.values[0][i];
    out[i].lon_deg = c.values[1][i];
    out[i].elevation_m = c.values[2][i];
    if (c.present[3]) out[i].time_s = c.values[3][i];
  }
  return out;
}

// Line (from 1) of byte `offset` in text.
int LineOf(std::string_view text, std::ptrdiff_t offset) {
  if (offset < 0) return 0;
  const auto end = static_cast<std::size_t>(
      std::min<std::ptrdiff_t>(offset, static_cast<std::ptrdiff_t>(text.size())));
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
}

// Element name without a namespace prefix.
std::string_view LocalName(const pugi::xml_node& node) {
  const std::string_view name = node.name();
  const std::size_t colon = name.find(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

pugi::xml_node Child(const pugi::xml_node& node, std::string_view local) {
  for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) {
    if (c.type() == pugi::node_element && LocalName(c) == local) return c;
  }
  return {};
}

std::vector<road::GpsSample> ParseGpxText(std::string_view text, const std::string& source,
                                          const std::string& key) {
  pugi::xml_document doc;
  const pugi::xml_parse_result result =
      doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    throw InputError(source, LineOf(text, result.offset), key,
                     std::string("not well-formed XML: ") + result.description());
  }
  const pugi::xml_node root = doc.document_element();
  if (!root || LocalName(root) != "gpx") {
    throw InputError(source, root ? LineOf(text, root.offset_debug()) : 0, key,
                     "expected a <gpx> root element (GPX 1.1)");
  }
  std::vector<road::GpsSample> out;
  std::vector<int> lines;
  int with_ele = 0, with_time = 0;
  double t0 = 0.0;
  std::string why;
  for (pugi::xml_node trk = root.first_child(); trk; trk = trk.next_sibling()) {
    if (trk.type() != pugi::node_element || LocalName(trk) != "trk") continue;
    for (pugi::xml_node seg = trk.first_child(); seg; seg = seg.next_sibling()) {
      if (seg.type() != pugi::node_element || LocalName(seg) != "trkseg") continue;
      for (pugi::xml_node pt = seg.first_child(); pt; pt = pt.next_sibling()) {
        if (pt.type() != pugi::node_element || LocalName(pt) != "trkpt") continue;
        const int line = LineOf(text, pt.offset_debug());
        road::GpsSample g;
        const auto attribute = [&](const char* name, double lo, double hi, double* value) {
          const pugi::xml_attribute a = pt.attribute(name);
          if (!a) throw InputError(source, line, name, "<trkpt> without the attribute");
          if (!ParseNumber(Trim(a.value()), value, &why)) {
            throw InputError(source, line, name, why);
          }
          if (*value < lo || *value > hi) {
            throw InputError(source, line, name,
                             "expected degrees in " + common::FormatNumber(lo) + ".." +
                                 common::FormatNumber(hi) + ", got " + SafeToken(a.value()));
          }
        };
        attribute("lat", -90.0, 90.0, &g.lat_deg);
        attribute("lon", -180.0, 180.0, &g.lon_deg);
        if (const pugi::xml_node ele = Child(pt, "ele")) {
          if (!ParseNumber(Trim(ele.text().get()), &g.elevation_m, &why)) {
            throw InputError(source, LineOf(text, ele.offset_debug()), "ele", why);
          }
          ++with_ele;
        }
        if (const pugi::xml_node tn = Child(pt, "time")) {
          double t = 0.0;
          const std::string_view tt = Trim(tn.text().get());
          if (!ParseIso8601(tt, &t)) {
            throw InputError(source, LineOf(text, tn.offset_debug()), "time",
                             "expected an ISO 8601 date-time such as 2024-05-01T10:00:00Z, got '" +
                                 SafeToken(tt) + "'");
          }
          if (with_time == 0) t0 = t;
          if (with_time > 0 && !(t - t0 > *out.back().time_s)) {
            throw InputError(source, LineOf(text, tn.offset_debug()), "time",
                             "must increase strictly: " + SafeToken(tt) +
                                 " is not after the previous point's time");
          }
          g.time_s = t - t0;
          ++with_time;
        }
        const auto count = static_cast<int>(out.size()) + 1;
        if ((with_ele != 0 && with_ele != count) || (with_time != 0 && with_time != count)) {
          throw InputError(source, line, with_ele != 0 && with_ele != count ? "ele" : "time",
                           "given on some <trkpt> only: expected it on every point or none");
        }
        out.push_back(g);
        lines.push_back(line);
      }
    }
  }
  if (out.empty()) {
    throw InputError(source, LineOf(text, root.offset_debug()), key,
                     "no <trkpt> in <gpx>/<trk>/<trkseg>: expected a GPX 1.1 track");
  }
  if (out.size() < 2) {
    throw InputError(source, lines[0], key, "expected at least 2 <trkpt>, got 1");
  }
  return out;
}

bool Digits(std::string_view s, std::size_t pos, std::size_t n, int* value) {
  if (pos + n > s.size()) return false;
  int v = 0;
  for (std::size_t i = pos; i < pos + n; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    v = v * 10 + (s[i] - '0');
  }
  *value = v;
  return true;
}

// Days from 1970-01-01 to y-m-d in the proleptic Gregorian calendar (H. Hinnant,
// "chrono-Compatible Low-Level Date Algorithms", days_from_civil).
std::int64_t DaysFromCivil(std::int64_t y, unsigned m, unsigned d) {
  y -= m <= 2 ? 1 : 0;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

}  // namespace

bool ParseIso8601(std::string_view s, double* seconds) {
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  if (!Digits(s, 0, 4, &year) || s.size() < 19 || s[4] != '-' || !Digits(s, 5, 2, &month) ||
      s[7] != '-' || !Digits(s, 8, 2, &day) || (s[10] != 'T' && s[10] != 't') ||
      !Digits(s, 11, 2, &hour) || s[13] != ':' || !Digits(s, 14, 2, &minute) || s[16] != ':' ||
      !Digits(s, 17, 2, &second)) {
    return false;
  }
  static constexpr std::array<int, 12> kDays = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  if (month < 1 || month > 12 || day < 1 || day > kDays[month - 1] ||
      (month == 2 && day == 29 && !leap) || hour > 23 || minute > 59 || second > 59) {
    return false;
  }
  std::size_t pos = 19;
  double fraction = 0.0;
  if (pos < s.size() && s[pos] == '.') {
    double scale = 0.1;
    ++pos;
    const std::size_t start = pos;
    while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9') {
      fraction += scale * (s[pos] - '0');
      scale *= 0.1;
      ++pos;
    }
    if (pos == start) return false;
  }
  int offset_min = 0;
  if (pos < s.size() && (s[pos] == 'Z' || s[pos] == 'z')) {
    ++pos;
  } else if (pos < s.size() && (s[pos] == '+' || s[pos] == '-')) {
    int oh = 0, om = 0;
    if (!Digits(s, pos + 1, 2, &oh) || pos + 3 >= s.size() || s[pos + 3] != ':' ||
        !Digits(s, pos + 4, 2, &om) || oh > 23 || om > 59) {
      return false;
    }
    offset_min = (s[pos] == '+' ? 1 : -1) * (oh * 60 + om);
    pos += 6;
  } else {
    return false;  // a time without a zone is ambiguous: refused
  }
  if (pos != s.size()) return false;
  const std::int64_t days =
      DaysFromCivil(year, static_cast<unsigned>(month), static_cast<unsigned>(day));
  *seconds =
      static_cast<double>(days * 86400 + hour * 3600 + minute * 60 + second - offset_min * 60) +
      fraction;
  return true;
}

road::Route ReadDriveCycleCsv(const std::string& path, const std::string& key,
                              const std::string& name) {
  return ParseCycle(ReadInputFile(path, key, kCycleKind), path, key, name);
}
road::Route ParseDriveCycleCsv(std::string_view text, const std::string& source,
                               const std::string& name) {
  return ParseCycle(text, source, "", name);
}

road::DistanceProfile ReadRouteCsv(const std::string& path, const std::string& key) {
  return ParseRoute(ReadInputFile(path, key, kRouteKind), path, key);
}
road::DistanceProfile ParseRouteCsv(std::string_view text, const std::string& source) {
  return ParseRoute(text, source, "");
}

road::Route ReadRouteCsvAsRoute(const std::string& path, road::SpeedMode mode,
                                const road::DrivingLimits& limits, const std::string& key,
                                const std::string& name) {
  const road::DistanceProfile p = ReadRouteCsv(path, key);
  try {
    return road::RouteFromDistanceProfile(name, p, mode, limits, path);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, 0, key, e.what());
  }
}

std::vector<road::GpsSample> ReadGpsCsv(const std::string& path, const std::string& key) {
  return ParseGps(ReadInputFile(path, key, kGpsKind), path, key);
}
std::vector<road::GpsSample> ParseGpsCsv(std::string_view text, const std::string& source) {
  return ParseGps(text, source, "");
}

std::vector<road::GpsSample> ReadGpx(const std::string& path, const std::string& key) {
  return ParseGpxText(ReadInputFile(path, key, kGpxKind), path, key);
}
std::vector<road::GpsSample> ParseGpx(std::string_view text, const std::string& source) {
  return ParseGpxText(text, source, "");
}

}  // namespace tirewear::io
