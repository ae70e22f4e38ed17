#pragma once
// Route files (docs/routes.md): drive-cycle CSV, route CSV over distance, GPS CSV and GPX 1.1.
// Every reader opens its file with io::ReadInputFile (a regular file of at most
// kCsvFileLimitBytes) and throws io::InputError naming the file, the line, the column (as the
// key) and what was expected; `key` is the scenario key that named the file ("" when none) and
// is named for file-level errors (missing file, empty file, missing column).
//
// CSV files: a header line naming the columns (any order, each once; unknown columns refused),
// then rows of comma-separated numbers; blank lines and '#' lines skipped (io/csv_text.h).
//   drive cycle: time_s, speed_kmh, optional curvature_1pm (curvature over time);
//     time strictly increasing from 0, speed >= 0.
//   route:       distance_m, curvature_1pm, grade_pct, speed_kmh; distance strictly increasing
//     from 0, speed >= 0 (a limit or a profile: the caller's SpeedMode).
//   GPS:         lat_deg, lon_deg, elevation_m, optional time_s; latitude in -90..90,
//     longitude in -180..180, time strictly increasing.
// GPX 1.1: <gpx><trk><trkseg><trkpt lat=".." lon=".."><ele>..</ele><time>ISO 8601</time>
//   </trkpt>...; all track segments of all tracks in document order; ele optional (0 when
//   absent, on every point or none), time optional (on every point or none) as
//   YYYY-MM-DDThh:mm:ss[.fff](Z|+hh:mm|-hh:mm), converted to seconds from the first point.
//   Lines in messages are the trkpt element's line in the file.

#include <string>
#include <string_view>
#include <vector>

#include "tirewear/road/gps_track.h"
#include "tirewear/road/route.h"
#include "tirewear/road/route_build.h"

namespace tirewear::io {

/// Drive-cycle CSV -> road::Route (road::RouteFromCycle; name = `name`, source = path).
road::Route ReadDriveCycleCsv(const std::string& path, const std::string& key = "",
                              const std::string& name = "cycle");
road::Route ParseDriveCycleCsv(std::string_view text, const std::string& source,
                               const std::string& name = "cycle");

/// Route CSV -> its samples (SI: curvature 1/m, grade fraction, speed m/s).
road::DistanceProfile ReadRouteCsv(const std::string& path, const std::string& key = "");
road::DistanceProfile ParseRouteCsv(std::string_view text, const std::string& source);
/// Route CSV -> road::Route (road::RouteFromDistanceProfile in `mode` with `limits`).
road::Route ReadRouteCsvAsRoute(const std::string& path, road::SpeedMode mode,
                                const road::DrivingLimits& limits = {}, const std::string& key = "",
                                const std::string& name = "route");

/// GPS CSV -> samples.
std::vector<road::GpsSample> ReadGpsCsv(const std::string& path, const std::string& key = "");
std::vector<road::GpsSample> ParseGpsCsv(std::string_view text, const std::string& source);
/// GPX 1.1 -> samples.
std::vector<road::GpsSample> ReadGpx(const std::string& path, const std::string& key = "");
std::vector<road::GpsSample> ParseGpx(std::string_view text, const std::string& source);

/// ISO 8601 date-time (as in GPX) -> seconds since 1970-01-01T00:00:00Z; false when malformed.
bool ParseIso8601(std::string_view text, double* seconds);

}  // namespace tirewear::io
