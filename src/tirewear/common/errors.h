#pragma once
// Input errors: everything that reads a file throws InputError, whose message names the file,
// the line (when there is one), the key and what was expected:
//   "scenarios/x.toml:12: key 'tire.load_n': expected a positive number, got -5"

#include <stdexcept>
#include <string>

namespace tirewear::common {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, int line, const std::string& key, const std::string& what)
      : std::runtime_error(Format(file, line, key, what)),
        file_(file),
        line_(line),
        key_(key),
        detail_(what) {}

  /// The parts of the message, for callers that report them apart (the Python module's
  /// tirewear.InputError carries them as attributes).
  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }                     ///< 0 when there is none
  const std::string& key() const noexcept { return key_; }        ///< "" when there is none
  const std::string& detail() const noexcept { return detail_; }  ///< what was expected

  static std::string Format(const std::string& file, int line, const std::string& key,
                            const std::string& what) {
    // Appends only: GCC 12 at -O3 warns falsely (-Wrestrict) on chains of operator+.
    std::string s = file;
    if (line > 0) s.append(":").append(std::to_string(line));
    s.append(": ");
    if (!key.empty()) s.append("key '").append(key).append("': ");
    s.append(what);
    return s;
  }

 private:
  std::string file_;
  int line_ = 0;
  std::string key_;
  std::string detail_;
};

}  // namespace tirewear::common
