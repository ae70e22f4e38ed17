#include "tirewear/io/tir_file.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <utility>
#include <vector>

#include "tirewear/io/errors.h"
#include "tirewear/io/input_file.h"

namespace tirewear::io {
namespace {

// Dimensions of the dimensional keys, as exponents of (length, force, angle, mass, time,
// pressure). Sources: the meaning of each key in the MF-Tyre/MF-Swift manual's parameter list
// (e.g. VERTICAL_STIFFNESS in N/m, VERTICAL_DAMPING in N s/m, IXX in kg m^2).
struct Dim {
  std::string_view key;
  int length, force, angle, mass, time, pressure;
};
constexpr std::array<Dim, 41> kDimensions = {{
    {"LONGVL", 1, 0, 0, 0, -1, 0},
    {"VXLOW", 1, 0, 0, 0, -1, 0},
    {"ROAD_INCREMENT", 1, 0, 0, 0, 0, 0},
    {"UNLOADED_RADIUS", 1, 0, 0, 0, 0, 0},
    {"WIDTH", 1, 0, 0, 0, 0, 0},
    {"RIM_RADIUS", 1, 0, 0, 0, 0, 0},
    {"RIM_WIDTH", 1, 0, 0, 0, 0, 0},
    {"INFLPRES", 0, 0, 0, 0, 0, 1},
    {"NOMPRES", 0, 0, 0, 0, 0, 1},
    {"PRESMIN", 0, 0, 0, 0, 0, 1},
    {"PRESMAX", 0, 0, 0, 0, 0, 1},
    {"MASS", 0, 0, 0, 1, 0, 0},
    {"BELT_MASS", 0, 0, 0, 1, 0, 0},
    {"IXX", 2, 0, 0, 1, 0, 0},
    {"IYY", 2, 0, 0, 1, 0, 0},
    {"BELT_IXX", 2, 0, 0, 1, 0, 0},
    {"BELT_IYY", 2, 0, 0, 1, 0, 0},
    {"GRAVITY", 1, 0, 0, 0, -2, 0},
    {"FNOMIN", 0, 1, 0, 0, 0, 0},
    {"FZMIN", 0, 1, 0, 0, 0, 0},
    {"FZMAX", 0, 1, 0, 0, 0, 0},
    {"VERTICAL_STIFFNESS", -1, 1, 0, 0, 0, 0},
    {"VERTICAL_DAMPING", -1, 1, 0, 0, 1, 0},
    {"BOTTOM_OFFST", 1, 0, 0, 0, 0, 0},
    {"BOTTOM_STIFF", -1, 1, 0, 0, 0, 0},
    {"MC_CONTOUR_A", 1, 0, 0, 0, 0, 0},
    {"MC_CONTOUR_B", 1, 0, 0, 0, 0, 0},
    {"LONGITUDINAL_STIFFNESS", -1, 1, 0, 0, 0, 0},
    {"LATERAL_STIFFNESS", -1, 1, 0, 0, 0, 0},
    {"YAW_STIFFNESS", 1, 1, -1, 0, 0, 0},
    {"ALPMIN", 0, 0, 1, 0, 0, 0},
    {"ALPMAX", 0, 0, 1, 0, 0, 0},
    {"CAMMIN", 0, 0, 1, 0, 0, 0},
    {"CAMMAX", 0, 0, 1, 0, 0, 0},
    {"ELLIPS_SHIFT", 1, 0, 0, 0, 0, 0},
    {"ELLIPS_LENGTH", 1, 0, 0, 0, 0, 0},
    {"ELLIPS_HEIGHT", 1, 0, 0, 0, 0, 0},
    {"ELLIPS_MAX_STEP", 1, 0, 0, 0, 0, 0},
    {"FREQ_LONG", 0, 0, 0, 0, -1, 0},
    {"FREQ_LAT", 0, 0, 0, 0, -1, 0},
    {"FREQ_YAW", 0, 0, 0, 0, -1, 0},
}};

// Keys whose value is text; an unquoted word is accepted for these (and for the [UNITS]
// entries).
constexpr std::array<std::string_view, 6> kTextKeys = {
    "FILE_TYPE", "FILE_FORMAT", "TYRESIDE", "PROPERTY_FILE_FORMAT", "FUNCTION_NAME", "TIRE_SIDE"};

std::string Upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}
std::string Lower(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return u;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

// The line without its comment ($ or ! outside quotes). Sets `unterminated` for an open quote.
std::string_view StripComment(std::string_view line, bool& unterminated) {
  char quote = 0;
  unterminated = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '$' || c == '!') {
      return line.substr(0, i);
    }
  }
  unterminated = quote != 0;
  return line;
}

bool ParseNumber(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

bool IsKeyChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

// SI factor of a unit name for one dimension; 0 where unknown.
double LengthFactor(const std::string& u) {
  if (u == "meter" || u == "meters" || u == "metre" || u == "m") return 1.0;
  if (u == "millimeter" || u == "millimeters" || u == "mm") return 1e-3;
  if (u == "centimeter" || u == "centimeters" || u == "cm") return 1e-2;
  if (u == "kilometer" || u == "km") return 1e3;
  if (u == "inch" || u == "inches" || u == "in") return 0.0254;  // exact, by definition
  if (u == "foot" || u == "feet" || u == "ft") return 0.3048;    // exact, by definition
  return 0.0;
}
double ForceFactor(const std::string& u) {
  if (u == "newton" || u == "newtons" || u == "n") return 1.0;
  if (u == "kilonewton" || u == "kn") return 1e3;
  // 1 lbf = 0.45359237 kg x 9.80665 m/s^2 (exact by definition).
  if (u == "lbf" || u == "pound_force" || u == "pound") return 4.4482216152605;
  if (u == "kgf" || u == "kilogram_force") return 9.80665;
  return 0.0;
}
double AngleFactor(const std::string& u) {
  if (u == "radians" || u == "radian" || u == "rad") return 1.0;
  if (u == "degrees" || u == "degree" || u == "deg") return 3.14159265358979323846 / 180.0;
  return 0.0;
}
double MassFactor(const std::string& u) {
  if (u == "kg" || u == "kilogram" || u == "kilograms") return 1.0;
  if (u == "gram" || u == "grams" || u == "g") return 1e-3;
  if (u == "tonne" || u == "t" || u == "megagram") return 1e3;
  if (u == "lbm" || u == "pound_mass") return 0.45359237;  // exact, by definition
  if (u == "slug") return 14.5939029372064;                // lbf s^2/ft
  return 0.0;
}
double TimeFactor(const std::string& u) {
  if (u == "second" || u == "seconds" || u == "sec" || u == "s") return 1.0;
  if (u == "millisecond" || u == "milliseconds" || u == "ms") return 1e-3;
  if (u == "minute" || u == "minutes" || u == "min") return 60.0;
  if (u == "hour" || u == "hours" || u == "h") return 3600.0;
  return 0.0;
}
double PressureFactor(const std::string& u) {
  if (u == "pascal" || u == "pa") return 1.0;
  if (u == "kilopascal" || u == "kpa") return 1e3;
  if (u == "megapascal" || u == "mpa") return 1e6;
  if (u == "bar") return 1e5;
  if (u == "psi") return 6894.757293168361;  // lbf/in^2
  return 0.0;
}

struct Raw {
  std::string section;
  std::string value;  // trimmed, quotes removed for strings
  bool quoted = false;
  bool empty = false;
  int line = 0;
};

}  // namespace

tire::TirParameters ParseTir(std::string_view text, const std::string& file) {
  tire::TirParameters p;
  p.file = file;
  std::map<std::string, Raw, std::less<>> raw;
  std::map<std::string, int, std::less<>> section_line;
  std::string section;
  bool in_table = false;
  int line_no = 0;
  std::size_t pos = 0;
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;  // UTF-8 BOM
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    bool unterminated = false;
    line = Trim(StripComment(line, unterminated));
    if (unterminated) throw InputError(file, line_no, "", "unterminated quoted string");
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']' || line.size() < 3) {
        throw InputError(file, line_no, "",
                         "expected a section header [NAME], got '" + SafeToken(line) + "'");
      }
      const std::string name = Upper(Trim(line.substr(1, line.size() - 2)));
      for (char c : name) {
        if (!IsKeyChar(c)) {
          throw InputError(file, line_no, "",
                           "section name '" + SafeToken(name) +
                               "' has a character other than "
                               "letters, digits and '_'");
        }
      }
      if (section_line.count(name) != 0) {
        throw InputError(
            file, line_no, "[" + name + "]",
            "section given twice (first on line " + std::to_string(section_line[name]) + ")");
      }
      section = name;
      section_line[name] = line_no;
      p.sections.push_back(name);
      in_table = false;
      continue;
    }
    if (section.empty()) {
      throw InputError(file, line_no, "",
                       "text before the first [SECTION]: '" + SafeToken(line) + "'");
    }
    if (line.front() == '{') {
      if (line.back() != '}') {
        throw InputError(file, line_no, "[" + section + "]",
                         "table header '{' without a closing '}'");
      }
      tire::TirTable& t = p.tables[section];
      if (!t.header.empty() || !t.rows.empty()) {
        throw InputError(file, line_no, "[" + section + "]", "a second table header");
      }
      t.line = section_line[section];
      std::string_view h = Trim(line.substr(1, line.size() - 2));
      while (!h.empty()) {
        const std::size_t sp = h.find_first_of(" \t");
        t.header.emplace_back(h.substr(0, sp));
        h = sp == std::string_view::npos ? std::string_view() : Trim(h.substr(sp));
      }
      in_table = true;
      continue;
    }
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) {
      if (!in_table) {
        throw InputError(file, line_no, "[" + section + "]",
                         "expected KEY = value, got '" + SafeToken(line) + "'");
      }
      tire::TirTable& t = p.tables[section];
      std::vector<double> row;
      std::string_view r = line;
      while (!r.empty()) {
        const std::size_t sp = r.find_first_of(" \t,");
        const std::string_view tok = r.substr(0, sp);
        double v = 0.0;
        if (!ParseNumber(tok, v)) {
          throw InputError(file, line_no, "[" + section + "]",
                           "expected a number in the table row, got '" + SafeToken(tok) + "'");
        }
        row.push_back(v);
        r = sp == std::string_view::npos ? std::string_view() : Trim(r.substr(sp + 1));
      }
      if (!t.header.empty() && row.size() != t.header.size()) {
        throw InputError(file, line_no, "[" + section + "]",
                         "table row has " + std::to_string(row.size()) + " values, header " +
                             std::to_string(t.header.size()));
      }
      t.rows.push_back(std::move(row));
      continue;
    }
    const std::string_view key_text = Trim(line.substr(0, eq));
    if (key_text.empty()) throw InputError(file, line_no, "", "'=' without a key");
    for (char c : key_text) {
      if (!IsKeyChar(c)) {
        throw InputError(file, line_no, SafeToken(key_text),
                         "a key has only letters, digits and '_'");
      }
    }
    const std::string key = Upper(key_text);
    std::string_view value = Trim(line.substr(eq + 1));
    Raw r;
    r.section = section;
    r.line = line_no;
    if (value.empty()) {
      r.empty = true;
    } else if (value.front() == '\'' || value.front() == '"') {
      const std::size_t close = value.find(value.front(), 1);
      if (close != value.size() - 1) {
        throw InputError(file, line_no, key, "text after the closing quote");
      }
      r.quoted = true;
      r.value = std::string(value.substr(1, value.size() - 2));
    } else {
      r.value = std::string(value);
    }
    // [UNITS] names MASS (a unit) as [INERTIA] does (a value): its keys are kept apart.
    const auto [it, inserted] = raw.emplace(section == "UNITS" ? "UNITS/" + key : key, r);
    if (!inserted) {
      throw InputError(file, line_no, key,
                       "given twice (first on line " + std::to_string(it->second.line) + ", in [" +
                           it->second.section + "])");
    }
  }

  // Values: numbers, or text for the text keys.
  for (const auto& [raw_key, r] : raw) {
    if (r.section == "UNITS") {
      const std::string key = raw_key.substr(6);
      if (!r.empty) p.units[key] = r.value;
      p.units_line[key] = r.line;
      continue;
    }
    const std::string& key = raw_key;
    p.section_of[key] = r.section;
    p.line_of[key] = r.line;
    if (r.empty) continue;
    bool text_key = false;
    for (std::string_view k : kTextKeys) text_key = text_key || k == key;
    if (r.quoted || text_key) {
      p.strings[key] = r.value;
      continue;
    }
    double v = 0.0;
    if (!ParseNumber(r.value, v)) {
      throw InputError(file, r.line, key, "expected a number, got '" + SafeToken(r.value) + "'");
    }
    p.values[key] = v;
  }

  // [UNITS]: factors to SI.
  auto unit = [&](std::string_view key, double (*factor)(const std::string&),
                  std::string_view accepted) -> double {
    const auto it = p.units.find(key);
    if (it == p.units.end()) return 1.0;  // absent: SI (the unit system of MF-Tyre's defaults)
    const double f = factor(Lower(it->second));
    if (f == 0.0) {
      throw InputError(
          file, p.units_line[std::string(key)], std::string(key),
          "unknown unit '" + SafeToken(it->second) + "', expected one of " + std::string(accepted));
    }
    return f;
  };
  const double f_len = unit("LENGTH", LengthFactor, "meter, mm, cm, km, inch, foot");
  const double f_force = unit("FORCE", ForceFactor, "newton, kN, lbf, kgf");
  const double f_angle = unit("ANGLE", AngleFactor, "radians, degrees");
  const double f_mass = unit("MASS", MassFactor, "kg, gram, tonne, lbm, slug");
  const double f_time = unit("TIME", TimeFactor, "second, millisecond, minute, hour");
  const double f_pres = p.units.count("PRESSURE") != 0
                            ? unit("PRESSURE", PressureFactor, "pascal, kPa, MPa, bar, psi")
                            : f_force / (f_len * f_len);
  for (const Dim& d : kDimensions) {
    const auto it = p.values.find(d.key);
    if (it == p.values.end()) continue;
    it->second *= std::pow(f_len, d.length) * std::pow(f_force, d.force) *
                  std::pow(f_angle, d.angle) * std::pow(f_mass, d.mass) * std::pow(f_time, d.time) *
                  std::pow(f_pres, d.pressure);
  }

  // Required sections and keys.
  auto require = [&](std::string_view sec, std::string_view key) -> double {
    const auto s = section_line.find(sec);
    if (s == section_line.end()) {
      throw InputError(file, 0, "[" + std::string(sec) + "]",
                       "missing section (a .tir file needs [MODEL], [DIMENSION] and "
                       "[VERTICAL])");
    }
    const auto it = p.values.find(key);
    if (it == p.values.end()) {
      const auto l = p.line_of.find(key);
      throw InputError(file, l != p.line_of.end() ? l->second : s->second, std::string(key),
                       "missing value (required in [" + std::string(sec) + "])");
    }
    return it->second;
  };
  const double fittyp = require("MODEL", "FITTYP");
  if (fittyp == 6 || fittyp == 21) {
    p.version = tire::MfVersion::kMf52;
  } else if (fittyp == 61) {
    p.version = tire::MfVersion::kMf61;
  } else if (fittyp == 62) {
    p.version = tire::MfVersion::kMf62;
  } else {
    throw InputError(file, p.line_of["FITTYP"], "FITTYP",
                     "expected 6 or 21 (MF 5.2), 61 (MF 6.1) or 62 (MF 6.2), got " +
                         SafeToken(raw["FITTYP"].value));
  }
  p.fittyp = static_cast<int>(fittyp);
  for (auto [sec, key] :
       {std::pair<std::string_view, std::string_view>{"DIMENSION", "UNLOADED_RADIUS"},
        {"VERTICAL", "FNOMIN"}}) {
    const double v = require(sec, key);
    if (!(v > 0.0)) {
      throw InputError(file, p.line_of[std::string(key)], std::string(key),
                       "expected a positive number, got " + SafeToken(raw[std::string(key)].value));
    }
  }
  return p;
}

tire::TirParameters ReadTirFile(const std::string& path, const std::string& key) {
  static constexpr InputFileKind kKind{
      "a Magic Formula tyre property file (.tir)",
      "file not found: expected a Magic Formula tyre property file (.tir)", kTirFileLimitBytes};
  const std::string text = ReadInputFile(path, key, kKind);
  return ParseTir(text, path);
}

}  // namespace tirewear::io
