#pragma once
// CSV traces: reads a time series (common/trace.h) from a CSV file, once, at load time.
//
// Format: a header line naming channels with their units (`time_s,speed_kmh`); the first
// column must be time in seconds (`time_s`); then one row per sample, comma-separated numbers.
// Blank lines and lines starting with '#' are skipped. Values are converted to SI here by the
// unit suffix of the channel name (common::ChannelUnit). Errors name the file, the line, the
// channel and what was expected: an empty file, a header without time_s, a row with the wrong
// number of fields, a non-numeric, NaN or infinite value, a non-increasing time, or a negative
// value in a channel that cannot be negative (speed, load, pressure, distance, time). Header
// errors name the column by position ("column 3 of the header"); a channel name or field
// shown in a message is escaped and cut to 40 bytes (io::SafeToken), and a first line that is
// not a trace header is not quoted at all.

#include <string>
#include <string_view>

#include "tirewear/common/trace.h"

namespace tirewear::io {

using common::ChannelUnit;
using common::ComposeProfile;
using common::ParseChannelUnit;
using common::ProfileSegment;
using common::Trace;

/// Reads a CSV trace (io::ReadInputFile: a regular file of at most kCsvFileLimitBytes). `key`
/// is the scenario key that named it ("phase[0].trace_file"), "" when none. Throws
/// io::InputError (see io/errors.h) naming file, line, column and channel.
Trace ReadTraceCsv(const std::string& path, const std::string& key = "");
/// Parses CSV text; `source` names it in messages.
Trace ParseTraceCsv(std::string_view text, const std::string& source);

}  // namespace tirewear::io
