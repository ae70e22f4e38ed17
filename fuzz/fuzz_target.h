#pragma once
// Shared by the libFuzzer targets in fuzz/ (README "Fuzzing"): each target feeds the bytes to
// one reader, treats InputError as the expected answer to bad input and lets anything else
// (another exception, a sanitizer report, a leak) crash the process, which libFuzzer reports.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

namespace tirewear::fuzz {

/// The bytes as text (a reader takes std::string_view).
inline std::string_view Text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// An empty directory made once per process (mkdtemp under $TMPDIR or /tmp) that relative
/// file keys resolve against, so that a trace_file, vehicle.file or sweep.base in the input
/// names a missing file and fails cleanly. Removed when the process exits.
class EmptyDirectory {
 public:
  EmptyDirectory() {
    const char* tmp = std::getenv("TMPDIR");
    path_ = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/tirewear_fuzz_XXXXXX";
    if (::mkdtemp(path_.data()) == nullptr) std::abort();
  }
  ~EmptyDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  EmptyDirectory(const EmptyDirectory&) = delete;
  EmptyDirectory& operator=(const EmptyDirectory&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

inline const std::string& EmptyDir() {
  static const EmptyDirectory dir;
  return dir.path();
}

}  // namespace tirewear::fuzz
