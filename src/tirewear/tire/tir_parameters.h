#pragma once
// The contents of a Magic Formula tyre property file (.tir, MF 5.2 / 6.1 / 6.2), as read by
// io::ParseTir (io/tir_file.h). Every numeric key of every [SECTION] is kept, converted to SI
// (m, N, rad, kg, s, Pa) from the file's [UNITS]; quoted strings (TYRESIDE, ...) are kept as
// text, and table sections ([SHAPE] and the like: a {header} line and rows of numbers) as rows.
//
// Absent keys (and keys written with an empty value, `KEY =`): Get() answers the format's
// default. Pacejka, Tire and Vehicle Dynamics, 3rd ed., sec. 4.3.2: the scaling factors
// (lambda, the L... keys of [SCALING_COEFFICIENTS]) are 1 by default; an absent Magic Formula
// coefficient is 0, i.e. the term it multiplies is absent (the same convention as MFeval's
// parameter set). Keys without such a default (FITTYP, UNLOADED_RADIUS, FNOMIN) are required
// by the reader.

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace tirewear::tire {

/// Magic Formula versions that the reader accepts, from [MODEL] FITTYP.
enum class MfVersion {
  kMf52,  // FITTYP = 6 or 21
  kMf61,  // FITTYP = 61
  kMf62,  // FITTYP = 62
};

/// A table section: its {header} names and its rows of numbers (as written, no unit
/// conversion: the header names the columns' meaning, not their units).
struct TirTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int line = 0;  // line of the section header
};

struct TirParameters {
  std::string file;  // for messages
  int fittyp = 0;
  MfVersion version = MfVersion::kMf61;
  /// Numeric keys (upper case) -> value in SI units.
  std::map<std::string, double, std::less<>> values;
  /// Quoted (and the few unquoted word) values, upper-case key -> text without the quotes.
  std::map<std::string, std::string, std::less<>> strings;
  /// Key (upper case) -> section it was read in (upper case, without brackets).
  std::map<std::string, std::string, std::less<>> section_of;
  /// Key (upper case) -> line it was read on (1-based).
  std::map<std::string, int, std::less<>> line_of;
  /// [UNITS] entries (LENGTH, FORCE, ANGLE, MASS, TIME, PRESSURE) -> unit name as written,
  /// and their lines; values are already converted, these are kept for messages.
  std::map<std::string, std::string, std::less<>> units;
  std::map<std::string, int, std::less<>> units_line;
  /// Table sections by name.
  std::map<std::string, TirTable, std::less<>> tables;
  /// Every section seen, in file order.
  std::vector<std::string> sections;

  /// True where the file gives the key a value (an empty `KEY =` does not count).
  bool Has(std::string_view key) const { return values.find(key) != values.end(); }
  /// The value in SI, else the default (see the header comment).
  double Get(std::string_view key) const;
};

/// The default of an absent key: 1 for a scaling factor (L... of [SCALING_COEFFICIENTS]),
/// else 0 (Pacejka 3rd ed. sec. 4.3.2).
double TirDefault(std::string_view key);

}  // namespace tirewear::tire
