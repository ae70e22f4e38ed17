#include "tirewear/io/csv_text.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "tirewear/io/input_file.h"

namespace tirewear::io {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// `prefix` + the field made safe (SafeToken) + "'" (appends only: GCC 12 at -O3 warns falsely,
// -Wrestrict, on chains of operator+).
std::string QuoteField(std::string_view prefix, std::string_view field) {
  std::string s(prefix);
  s.append(SafeToken(field)).append("'");
  return s;
}

}  // namespace

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(Trim(line.substr(start)));
      return fields;
    }
    fields.push_back(Trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

bool ParseNumber(std::string_view field, double* value, std::string* why) {
  if (field.empty()) {
    *why = "expected a number, got an empty field";
    return false;
  }
  std::string_view digits = field;
  if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-' && digits[1] != '+') {
    digits.remove_prefix(1);
  }
  const char* const end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, *value);
  if (ec == std::errc::result_out_of_range) {
    *why = QuoteField("expected a number within the range of double, got '", field);
    return false;
  }
  if (ec != std::errc() || ptr != end) {
    *why = QuoteField("expected a number, got '", field);
    return false;
  }
  if (!std::isfinite(*value)) {
    *why = QuoteField("expected a finite number, got '", field);
    return false;
  }
  return true;
}

CsvLines::CsvLines(std::string_view text) : text_(text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text_.starts_with(kBom)) text_.remove_prefix(kBom.size());
}

bool CsvLines::Next() {
  while (pos_ < text_.size()) {
    std::size_t newline = text_.find('\n', pos_);
    if (newline == std::string_view::npos) newline = text_.size();
    line_ = Trim(text_.substr(pos_, newline - pos_));
    pos_ = newline + 1;
    ++number_;
    if (!line_.empty() && line_.front() != '#') return true;
  }
  line_ = {};
  return false;
}

}  // namespace tirewear::io
