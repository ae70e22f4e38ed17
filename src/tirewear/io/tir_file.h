#pragma once
// Reader of Magic Formula tyre property files (.tir): MF 5.2 (FITTYP 6 or 21), MF 6.1 (61)
// and MF 6.2 (62), the exchange format of Adams, CarMaker, Chrono and MFeval.
//
// Syntax (MSC ADAMS tire property file format, as the MF-Tyre/MF-Swift manual describes it):
//   [SECTION]                 a section header; every section is read
//   KEY = value               a number, a quoted string ('...' or "..."), or nothing
//                             (`KEY =`: absent, the default applies, tire/tir_parameters.h)
//   $ ... or ! ...            a comment, to the end of the line (outside quotes)
//   {a b c}                   the column header of a table section ([SHAPE]), then rows of
//                             numbers
// Lines may end in CRLF; keys and section names are case-insensitive (stored upper case).
//
// [UNITS] is honoured: LENGTH, FORCE, ANGLE, MASS, TIME (and PRESSURE, where given; else
// FORCE / LENGTH^2) name the units the file's dimensional keys are written in; they are
// converted to SI. Accepted names: LENGTH meter|m|millimeter|mm|centimeter|cm|km|inch|in|
// foot|feet|ft; FORCE newton|n|kn|kilonewton|lbf|pound_force|kgf|kilogram_force; ANGLE
// radian(s)|rad|degree(s)|deg; MASS kg|kilogram|gram|g|tonne|lbm|pound_mass|slug; TIME
// second|sec|s|millisecond|ms|minute|min|hour|h; PRESSURE pascal|pa|kpa|bar|psi|mpa. Another
// name is an error. The coefficients of the Magic Formula are dimensionless and are not
// converted; the dimensional keys are listed in tir_file.cc (kDimensions).
//
// Errors: InputError naming file, line and key: a missing required section ([MODEL],
// [DIMENSION], [VERTICAL]) or key (FITTYP, UNLOADED_RADIUS, FNOMIN), an unsupported FITTYP,
// a non-numeric value, an unknown unit, a key twice in a section, text outside a section,
// a line that is neither.

#include <string>
#include <string_view>

#include "tirewear/tire/tir_parameters.h"

namespace tirewear::io {

/// .tir files are small (the reference files are about 20 KB); 4 MiB bounds a hostile one.
inline constexpr std::size_t kTirFileLimitBytes = std::size_t{4} << 20;

/// Parses the text of a .tir file; `file` names it in messages.
tire::TirParameters ParseTir(std::string_view text, const std::string& file);

/// Reads (io::ReadInputFile) and parses the .tir file at `path`; `key` is the scenario key that
/// named it ("" for the command line).
tire::TirParameters ReadTirFile(const std::string& path, const std::string& key = "");

}  // namespace tirewear::io
