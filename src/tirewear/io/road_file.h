#pragma once
// Measured road profiles from CSV files.
//
// Format: a header line that is exactly the three columns
//   distance_m,left_mm,right_mm
// (distance along the road [m], then the left and right wheel-track heights [mm], positive
// upwards), then one row per sample with three comma-separated numbers. Spaces around fields,
// blank lines and lines starting with '#' are allowed; a UTF-8 byte-order mark is skipped.
// The distance must increase strictly; at least 2 samples. Heights are converted to metres
// here (the only unit conversion) and the samples passed to road::FromSamples, which keeps a
// uniform grid or resamples a non-uniform one (road/road_profile.h). The profile holds its end
// heights beyond the last sample.
//
// Errors are io::InputError (io/errors.h) naming the file, the line and the column:
//   "road.csv:7: key 'left_mm': column 2: expected a number, got 'abc'"
// for an empty file, a wrong header (named by position, never quoted), a row with the wrong number
// of fields, a field that is not a finite number (parsed with std::from_chars: no locale), and a
// non-increasing distance.

#include <string>
#include <string_view>

#include "tirewear/road/road_profile.h"

namespace tirewear::io {

/// Reads a road profile CSV (io::ReadInputFile: a regular file of at most kCsvFileLimitBytes).
/// `key` is the scenario key that named it ("road.file"), "" when none. Throws io::InputError
/// naming the file, line and column.
road::RoadProfile ReadRoadCsv(const std::string& path, const std::string& key = "");
/// Parses CSV text; `source` names it in messages (and becomes the profile's source).
road::RoadProfile ParseRoadCsv(std::string_view text, const std::string& source);

}  // namespace tirewear::io
