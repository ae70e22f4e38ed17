#include "tirewear/io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tirewear/io/errors.h"

namespace tirewear::io {
namespace {

// Closes the descriptor on every path out of ReadInputFile.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string Cat(std::initializer_list<std::string_view> pieces) {
  std::string s;
  for (std::string_view p : pieces) s.append(p);
  return s;
}

// The file type in words, for "not a regular file (...)".
std::string_view TypeWords(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

std::string LimitText(std::size_t limit) {
  std::string s = std::to_string(limit);
  s.append(" bytes");
  if (limit % kMiB == 0) s.append(" (").append(std::to_string(limit / kMiB)).append(" MiB)");
  return s;
}

}  // namespace

std::string ReadInputFile(const std::string& path, const std::string& key,
                          const InputFileKind& kind) {
  const Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0) {
    const int err = errno;
    if (err == ENOENT || err == ENOTDIR || path.empty()) {
      throw InputError(path, 0, key, std::string(kind.not_found));
    }
    throw InputError(path, 0, key, Cat({"cannot open ", kind.expected, ": ", std::strerror(err)}));
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) {
    throw InputError(path, 0, key, Cat({"cannot stat the file: ", std::strerror(errno)}));
  }
  if (!S_ISREG(st.st_mode)) {
    throw InputError(
        path, 0, key,
        Cat({"not a regular file (", TypeWords(st.st_mode), "): expected ", kind.expected}));
  }
  const auto size = static_cast<std::size_t>(st.st_size);
  if (st.st_size < 0 || size > kind.limit_bytes) {
    throw InputError(
        path, 0, key,
        Cat({"file of ", std::to_string(st.st_size), " bytes is larger than the limit of ",
             LimitText(kind.limit_bytes), " for ", kind.expected}));
  }
  // Reads until end of file, never more than limit + 1 bytes in all: the +1 tells a file that
  // grew past the limit after fstat from one that ends exactly at it.
  std::string text;
  text.reserve(size);
  char buffer[1 << 16];
  while (true) {
    const std::size_t room = kind.limit_bytes + 1 - text.size();
    const ssize_t n = ::read(fd.get(), buffer, room < sizeof buffer ? room : sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path, 0, key, Cat({"error while reading the file: ", std::strerror(errno)}));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > kind.limit_bytes) {
      throw InputError(path, 0, key,
                       Cat({"file grew while being read past the limit of ",
                            LimitText(kind.limit_bytes), " for ", kind.expected}));
    }
  }
  return text;
}

std::string SafeToken(std::string_view token, std::size_t max_chars) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s;
  const std::size_t n = token.size() < max_chars ? token.size() : max_chars;
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c < 0x20 || c >= 0x7f || c == '\\') {
      s.append("\\x").push_back(kHex[c >> 4]);
      s.push_back(kHex[c & 0xf]);
    } else {
      s.push_back(static_cast<char>(c));
    }
  }
  if (token.size() > max_chars) s.append("...");
  return s;
}

}  // namespace tirewear::io
