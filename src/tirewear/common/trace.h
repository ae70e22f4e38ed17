#pragma once
// Input traces as data: time series with named SI channels, sampled by linear interpolation,
// and the ramp/hold profile composer. The CSV reader is io/trace.h; a trace is read once, when
// the scenario is loaded, and the simulation samples it from memory.
//
// CSV format (io/trace.h): a header line naming channels with their units (`time_s,speed_kmh`); the
// first column must be time in seconds (`time_s`); then one row per sample, comma-separated
// numbers. Blank lines and lines starting with '#' are skipped. Values are converted to SI once,
// here, by the unit suffix of the channel name (see ChannelUnit). Errors name the file, the line,
// the channel and what was expected: an empty file, a header without time_s, a row with the
// wrong number of fields, a non-numeric, NaN or infinite value, a non-increasing time, or a
// negative value in a channel that cannot be negative (speed, load, pressure, distance, time).
//
// Sampling: linear interpolation in time, end values held outside the trace.

#include <string>
#include <string_view>
#include <vector>

namespace tirewear::common {

/// Unit suffix of a channel name and its factor to SI: _s, _kmh (-> m/s), _ms (m/s), _n (N),
/// _kn (N), _kpa (Pa), _pa, _deg (rad), _rad, _arcmin (rad), _c (K, offset), _k, _m, _mm (m),
/// _km (m), _pct (-> fraction), _rpm (rad/s), _rads (rad/s), and none (dimensionless `slip`).
/// The SI name is the name without its last `_suffix` (slip_angle_deg -> slip_angle). Suffixes
/// are lower case. Dimensionless channels are accepted only by the exact names slip,
/// slip_ratio, kappa and mu; a name may contain only letters, digits and '_' (no `_1` suffix: it
/// would clash with indices such as delta_1). non_negative holds when the SI name is, or ends in
/// `_` followed by, one of the words speed, load, pressure, distance or time (wheel_speed_rpm yes,
/// fy_n and slip_angle_deg no).
struct ChannelUnit {
  std::string si_name;  ///< channel name with the SI unit (e.g. "speed" for speed_kmh)
  double scale = 1.0;   ///< SI = scale * value + offset
  double offset = 0.0;
  bool non_negative = false;  ///< speeds, loads, pressures, distances
};
/// Throws std::invalid_argument for a name without a known unit suffix.
ChannelUnit ParseChannelUnit(std::string_view channel);
/// Parses a channel name; on failure returns false and sets *why (without naming the channel).
bool TryParseChannelUnit(std::string_view channel, ChannelUnit* out, std::string* why);

class Trace {
 public:
  Trace() = default;
  /// time [s] strictly increasing, at least 2 samples; each channel the same length as time;
  /// finite SI values; unique non-empty names. Throws std::invalid_argument naming `source`.
  Trace(std::vector<double> time, std::vector<std::string> names,
        std::vector<std::vector<double>> channels, std::string source = "trace");

  /// Index of channel `name` (SI name, e.g. "speed"); throws std::invalid_argument naming the
  /// source and the available channels if absent.
  int Channel(std::string_view name) const;
  bool HasChannel(std::string_view name) const;
  /// Linear interpolation of channel c at time t [s] (end values held). Uses a cached cursor,
  /// so monotone sampling is O(1) per call. The cursor is mutable state: one Trace object must
  /// not be sampled from several threads at once (give each thread its own copy).
  double Sample(int channel, double t) const;
  double start_time() const { return time_.front(); }
  double end_time() const { return time_.back(); }
  double duration() const { return time_.back() - time_.front(); }
  const std::vector<double>& time() const { return time_; }
  const std::vector<double>& channel(int c) const { return channels_[c]; }
  const std::vector<std::string>& names() const { return names_; }  ///< SI names, time excluded
  const std::string& source() const { return source_; }
  bool empty() const { return time_.empty(); }

 private:
  std::vector<double> time_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> channels_;
  std::string source_;
  mutable std::size_t cursor_ = 0;
};

/// Profile composer: a piecewise-linear channel from segments. A segment either ramps to a
/// value over a duration or holds the current value for a duration; the whole list can be
/// repeated. Used for the drum cycle (15 -> 85 -> 15 km/h in about 60 s, repeated to 900 s).
struct ProfileSegment {
  enum class Kind { kRamp, kHold };
  Kind kind = Kind::kHold;
  double duration = 0.0;  ///< [s], > 0
  double target = 0.0;    ///< value at the end of a ramp (SI)
};
/// Builds a trace with channel `name` (SI) starting at `initial` at t = 0, the segments applied
/// `repeat` times (>= 1). Throws std::invalid_argument for a non-positive duration or repeat.
Trace ComposeProfile(const std::string& name, double initial,
                     const std::vector<ProfileSegment>& segments, int repeat,
                     const std::string& source = "profile");

}  // namespace tirewear::common
