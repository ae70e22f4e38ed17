#pragma once
// The one way the readers open an input file (scenario, sweep and its base, vehicle, CSV
// traces, temperature traces, road profiles). Only a regular file is read: a FIFO, a
// directory, a character device (/dev/zero, a terminal) or a socket is refused before a byte
// is read, so a FIFO cannot block and /dev/zero cannot exhaust memory. The file is opened
// with O_NONBLOCK (opening a FIFO returns at once instead of waiting for a writer), O_NOCTTY
// (a terminal never becomes the controlling one) and O_CLOEXEC, and fstat()ed on the same
// descriptor (no check-then-open race). The size is checked against a limit per kind of file
// from st_size before reading, and again while reading, which reads at most limit + 1 bytes:
// a file that grows while it is read is refused too.
//
// Limits (bytes; README "Input limits and guarantees"):
//   kTomlFileLimitBytes = 16 MiB: the shipped scenarios and vehicles are below 20 KiB and a
//     sweep file with thousands of values is below 1 MiB; toml++ builds a node tree of several
//     times the text size, so 16 MiB keeps a hostile file to a few hundred MB of memory.
//   kCsvFileLimitBytes = 512 MiB: a WLTC trace at 100 Hz (1800 s, 180,000 rows of a few
//     channels) is about 6 MB; a 20 km road profile sampled every 5 mm (4 million rows of
//     about 25 bytes) about 100 MB. 512 MiB leaves room for longer measurements while a
//     file of that size parses into at most about the same amount of doubles.
// Errors are InputError naming the file and the scenario key that named it (when there is
// one), e.g. "runs/cycle.csv: key 'phase[0].trace_file': not a regular file (a FIFO): ...".

#include <cstddef>
#include <string>
#include <string_view>

namespace tirewear::io {

inline constexpr std::size_t kMiB = std::size_t{1} << 20;
/// Scenario, sweep (and sweep.base) and vehicle TOML files.
inline constexpr std::size_t kTomlFileLimitBytes = 16 * kMiB;
/// CSV traces (phase traces, temperature traces) and road profile CSV files.
inline constexpr std::size_t kCsvFileLimitBytes = 512 * kMiB;

/// What a reader expects, for the messages: `expected` names the file kind ("a scenario
/// file (TOML)"), `not_found` is the whole message for a missing file.
struct InputFileKind {
  std::string_view expected;
  std::string_view not_found;
  std::size_t limit_bytes = kTomlFileLimitBytes;
};

/// The whole contents of the regular file at `path`, at most kind.limit_bytes long. `key` is
/// the scenario key that named the file ("" for a file named on the command line). Throws
/// InputError(path, 0, key, ...) for a missing file, one that cannot be opened, one that is
/// not a regular file, one larger than the limit, or a read error.
std::string ReadInputFile(const std::string& path, const std::string& key,
                          const InputFileKind& kind);

/// `token` (text taken from an input file) made safe to show in a message: control bytes,
/// DEL, backslash and bytes >= 0x80 written as \xNN, and cut to `max_chars` source
/// bytes with "..." appended when longer. Messages never show more of a file than this.
std::string SafeToken(std::string_view token, std::size_t max_chars = 40);

}  // namespace tirewear::io
