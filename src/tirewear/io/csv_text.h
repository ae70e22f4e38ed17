#pragma once
// Text helpers shared by the CSV readers (io/trace.h and io/road_file.h): walking the lines of a
// file, splitting a line into trimmed fields, parsing a field as a number, and reading a file
// whole (io/input_file.h reads the file). Messages are the readers' own: they are part of what the
// tests check.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace tirewear::io {

/// `s` without leading and trailing blanks (space, \t, \r, \f, \v).
std::string_view Trim(std::string_view s);

/// The comma-separated fields of `line`, each trimmed. Always at least one field.
std::vector<std::string_view> SplitFields(std::string_view line);

/// Parses a whole field as a finite double (a leading '+' is accepted); on failure returns false
/// and sets *why, e.g. "expected a number, got 'abc'" (the field escaped and cut to 40 bytes by
/// io::SafeToken: a message never shows more of a file than that).
bool ParseNumber(std::string_view field, double* value, std::string* why);

/// The data lines of a CSV text: a UTF-8 byte-order mark is skipped, each line is trimmed, and
/// blank lines and '#' comment lines are passed over.
///   CsvLines lines(text);
///   while (lines.Next()) Use(lines.number(), lines.line());
class CsvLines {
 public:
  explicit CsvLines(std::string_view text);

  /// Advances to the next data line; false at the end of the text.
  bool Next();
  /// The current line, trimmed.
  std::string_view line() const { return line_; }
  /// The current line's number in the file, from 1.
  int number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::string_view line_;
  int number_ = 0;
};

}  // namespace tirewear::io
