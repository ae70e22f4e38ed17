#include "tirewear/io/output_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>  // RENAME_EXCHANGE (glibc >= 2.28)
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <vector>

#ifndef RENAME_EXCHANGE
#define RENAME_EXCHANGE (1 << 1)  // linux/fs.h
#endif

namespace tirewear::io {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& what, const std::string& path, int err) {
  throw std::runtime_error(what + " " + path + ": " + std::strerror(err));
}

/// A file descriptor closed on scope exit.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() { Reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  Fd(Fd&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Fd& operator=(Fd&& o) noexcept {
    if (this != &o) {
      Reset();
      fd_ = o.fd_;
      o.fd_ = -1;
    }
    return *this;
  }
  int get() const { return fd_; }
  /// Gives up ownership: the caller closes the descriptor.
  int Release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  void Reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

/// The folder a target lies in and its own name: "results/x/" -> ("results", "x").
struct Place {
  std::string parent;  ///< "." when the target has no folder part
  std::string name;
};

Place Split(const std::string& target) {
  fs::path p = fs::path(target).lexically_normal();
  if (!p.empty() && p.filename().empty()) p = p.parent_path();  // a trailing '/'
  const std::string name = p.filename().string();
  if (target.empty() || name.empty() || name == "." || name == ".." || p == p.root_path()) {
    throw std::runtime_error("cannot write results to '" + target + "': not a file or folder name");
  }
  std::string parent = p.parent_path().string();
  if (parent.empty()) parent = ".";
  return {parent, name};
}

Fd OpenParent(const std::string& parent) {
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create directory " + parent + ": " + ec.message());
  Fd fd(::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd.get() < 0) Fail("cannot open directory", parent, errno);
  return fd;
}

void SyncFd(int fd, const std::string& path) {
  if (::fsync(fd) != 0) Fail("cannot sync", path, errno);
}

/// Removes `name` in `dirfd` and everything below it without following a symlink (a link is
/// removed, never its target). Missing is fine.
void RemoveTree(int dirfd, const std::string& name, const std::string& shown) {
  struct stat st {};
  if (::fstatat(dirfd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
    if (errno == ENOENT) return;
    Fail("cannot inspect", shown, errno);
  }
  if (S_ISDIR(st.st_mode)) {
    const int fd = ::openat(dirfd, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) Fail("cannot open directory", shown, errno);
    DIR* d = ::fdopendir(fd);
    if (d == nullptr) {
      const int err = errno;
      ::close(fd);
      Fail("cannot read directory", shown, err);
    }
    std::vector<std::string> names;
    while (const dirent* e = ::readdir(d)) {
      const std::string n = e->d_name;
      if (n != "." && n != "..") names.push_back(n);
    }
    try {
      for (const auto& n : names) RemoveTree(::dirfd(d), n, shown + "/" + n);
    } catch (...) {
      ::closedir(d);
      throw;
    }
    ::closedir(d);
    if (::unlinkat(dirfd, name.c_str(), AT_REMOVEDIR) != 0 && errno != ENOENT) {
      Fail("cannot remove", shown, errno);
    }
  } else if (::unlinkat(dirfd, name.c_str(), 0) != 0 && errno != ENOENT) {
    Fail("cannot remove", shown, errno);
  }
}

/// ".<name>.tmp-": the prefix of every temporary name made for `name`; mkdtemp and mkostemp
/// then add six characters.
std::string TempPrefix(const std::string& name) { return "." + name + ".tmp-"; }

/// Removes what a killed writer of `name` left in `dirfd`: entries named TempPrefix + 6 chars.
void RemoveLeftovers(int dirfd, const std::string& parent, const std::string& name) {
  const std::string prefix = TempPrefix(name);
  const int fd = ::openat(dirfd, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) Fail("cannot open directory", parent, errno);
  DIR* d = ::fdopendir(fd);
  if (d == nullptr) {
    const int err = errno;
    ::close(fd);
    Fail("cannot read directory", parent, err);
  }
  std::vector<std::string> found;
  while (const dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n.size() == prefix.size() + 6 && n.compare(0, prefix.size(), prefix) == 0) {
      found.push_back(n);
    }
  }
  ::closedir(d);
  for (const auto& n : found) RemoveTree(dirfd, n, parent + "/" + n);
}

/// An exclusive lock on "<name>.lock" in `dirfd`, released (and the file removed) on scope exit.
class Lock {
 public:
  Lock(int dirfd, const std::string& name, const std::string& target)
      : dirfd_(dirfd), name_(name + ".lock"), shown_(target + ".lock") {
    for (;;) {
      Fd fd(::openat(dirfd, name_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644));
      if (fd.get() < 0) {
        if (errno == ELOOP) {
          throw std::runtime_error("lock file " + shown_ + " is a symlink; refusing to follow it");
        }
        Fail("cannot open lock file", shown_, errno);
      }
      struct stat held {};
      if (::fstat(fd.get(), &held) != 0) Fail("cannot inspect", shown_, errno);
      if (!S_ISREG(held.st_mode)) {
        throw std::runtime_error("lock file " + shown_ + " is not a regular file");
      }
      if (::flock(fd.get(), LOCK_EX | LOCK_NB) != 0) {
        if (errno == EWOULDBLOCK) {
          throw std::runtime_error("another tirewear run is writing " + target + " (lock " +
                                   shown_ + " held)");
        }
        Fail("cannot lock", shown_, errno);
      }
      // The holder before us removes the file before it unlocks: if the name now leads to
      // another file (or none), our lock is on a removed file; take the new one.
      struct stat now {};
      if (::fstatat(dirfd, name_.c_str(), &now, AT_SYMLINK_NOFOLLOW) == 0 &&
          now.st_dev == held.st_dev && now.st_ino == held.st_ino) {
        fd_ = std::move(fd);
        return;
      }
    }
  }
  ~Lock() {
    // Removed while still held, so that nobody locks a file that is about to vanish.
    ::unlinkat(dirfd_, name_.c_str(), 0);
  }
  Lock(const Lock&) = delete;
  Lock& operator=(const Lock&) = delete;

 private:
  int dirfd_;
  std::string name_, shown_;
  Fd fd_;
};

void WriteAll(int fd, std::string_view content, const std::string& shown) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      Fail("error writing", shown, errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

/// Components of a set member's name; refuses absolute names, empty, "." and ".." parts.
std::vector<std::string> Components(const std::string& name) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t slash = name.find('/', start);
    out.push_back(name.substr(start, slash - start));
    const std::string& c = out.back();
    if (c.empty() || c == "." || c == "..") {
      throw std::runtime_error("result file name '" + name + "' is not a plain relative name");
    }
    if (slash == std::string::npos) return out;
    start = slash + 1;
  }
}

/// Whether a run may replace the folder open at `fd` (which this call closes): it is empty,
/// holds the marker, or holds only what runs of earlier versions wrote (summary.json,
/// timeseries.csv, wear_profile.csv, sweep.csv, *_calibrated.toml, their "*.tmp.<pid>"
/// leftovers, and case_<digits>/ folders of such files with scenario.toml), so that a results
/// folder from before the marker is replaced while a folder of other files never is.
bool Replaceable(int fd, const std::string& shown, int depth) {
  DIR* d = ::fdopendir(fd);
  if (d == nullptr) {
    const int err = errno;
    ::close(fd);
    Fail("cannot read directory", shown, err);
  }
  auto digits = [](const std::string& s, std::size_t from) {
    return s.size() > from && s.find_first_not_of("0123456789", from) == std::string::npos;
  };
  auto known_file = [&](std::string n) {
    const std::size_t tmp = n.rfind(".tmp.");
    if (tmp != std::string::npos && digits(n, tmp + 5)) n.resize(tmp);
    const std::string cal = "_calibrated.toml";
    return n == "summary.json" || n == "timeseries.csv" || n == "wear_profile.csv" ||
           (depth == 0 && n == "sweep.csv") || (depth == 1 && n == "scenario.toml") ||
           (depth == 0 && n.size() > cal.size() &&
            n.compare(n.size() - cal.size(), cal.size(), cal) == 0);
  };
  bool marked = false, ok = true;
  while (const dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n == "." || n == "..") continue;
    if (depth == 0 && n == kMarkerName) {
      marked = true;
      continue;
    }
    struct stat st {};
    if (::fstatat(::dirfd(d), n.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
      ok = false;
      continue;
    }
    if (S_ISREG(st.st_mode) && known_file(n)) continue;
    if (S_ISDIR(st.st_mode) && depth == 0 && n.rfind("case_", 0) == 0 && digits(n, 5)) {
      const int sub =
          ::openat(::dirfd(d), n.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
      if (sub >= 0 && Replaceable(sub, shown + "/" + n, 1)) continue;
    }
    ok = false;
  }
  ::closedir(d);
  return marked || ok;
}

int Renameat2(int olddir, const char* oldname, int newdir, const char* newname, unsigned flags) {
  return static_cast<int>(::syscall(SYS_renameat2, olddir, oldname, newdir, newname, flags));
}

}  // namespace

struct ResultSet::State {
  std::string target;
  Place place;
  PublishHook hook;
  Fd parent;
  std::unique_ptr<Lock> lock;
  std::string temp;  ///< the temporary directory's name in the parent; "" once gone
  Fd temp_fd;
  std::mutex mutex;               ///< guards dirs (subdirectories made by Add)
  std::vector<std::string> dirs;  ///< relative names of subdirectories, in creation order
  bool published = false;

  void Stage(std::string_view s) const {
    if (hook) hook(s);
  }
  std::string Shown(const std::string& rel) const { return place.parent + "/" + rel; }

  /// The target, if there is one, must be a directory and either empty or a result set.
  /// Returns whether it exists.
  bool CheckTarget() const {
    struct stat st {};
    if (::fstatat(parent.get(), place.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
      if (errno == ENOENT) return false;
      Fail("cannot inspect", target, errno);
    }
    if (S_ISLNK(st.st_mode)) {
      throw std::runtime_error("result folder " + target +
                               " is a symlink; refusing to follow it (give the real folder)");
    }
    if (!S_ISDIR(st.st_mode)) {
      throw std::runtime_error("result folder " + target + " exists and is not a folder");
    }
    const int fd =
        ::openat(parent.get(), place.name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) Fail("cannot open directory", target, errno);
    if (!Replaceable(fd, target, 0)) {
      throw std::runtime_error("result folder " + target +
                               " exists and is not a tirewear result set (no " + kMarkerName +
                               " in it, and files a run does not write); it would be replaced "
                               "as a whole, so remove it or choose another output folder");
    }
    return true;
  }
};

ResultSet::ResultSet(const std::string& target, PublishHook hook) : st_(std::make_unique<State>()) {
  State& s = *st_;
  s.target = target;
  s.place = Split(target);
  s.hook = std::move(hook);
  s.parent = OpenParent(s.place.parent);
  s.lock = std::make_unique<Lock>(s.parent.get(), s.place.name, target);
  try {
    s.Stage("locked");
    RemoveLeftovers(s.parent.get(), s.place.parent, s.place.name);
    s.CheckTarget();  // refuse early, before a long run, what Publish would refuse
    std::string templ = s.place.parent + "/" + TempPrefix(s.place.name) + "XXXXXX";
    if (::mkdtemp(templ.data()) == nullptr) Fail("cannot create temporary directory", templ, errno);
    s.temp = fs::path(templ).filename().string();
    s.temp_fd = Fd(
        ::openat(s.parent.get(), s.temp.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (s.temp_fd.get() < 0) Fail("cannot open directory", templ, errno);
    if (::fchmod(s.temp_fd.get(), 0755) != 0) Fail("cannot set the mode of", templ, errno);
    s.Stage("temp_created");
  } catch (...) {
    Abandon();
    throw;
  }
}

ResultSet::~ResultSet() { Abandon(); }

void ResultSet::Abandon() noexcept {
  if (!st_ || st_->temp.empty()) return;
  try {
    st_->temp_fd.Reset();
    RemoveTree(st_->parent.get(), st_->temp, st_->Shown(st_->temp));
    st_->temp.clear();
  } catch (...) {
    // Must not throw (a destructor); the next run into this target removes what is left.
  }
}

const std::string& ResultSet::target() const { return st_->target; }

void ResultSet::Add(const std::string& name, std::string_view content) {
  State& s = *st_;
  if (s.published) throw std::logic_error("ResultSet::Add after Publish");
  const std::vector<std::string> comps = Components(name);
  const std::string shown = s.Shown(s.temp + "/" + name);
  Fd dir;
  int dirfd = s.temp_fd.get();
  {
    std::lock_guard<std::mutex> guard(s.mutex);
    std::string rel;
    for (std::size_t i = 0; i + 1 < comps.size(); ++i) {
      rel += (rel.empty() ? "" : "/") + comps[i];
      if (::mkdirat(dirfd, comps[i].c_str(), 0755) == 0) {
        s.dirs.push_back(rel);
      } else if (errno != EEXIST) {
        Fail("cannot create directory", s.Shown(s.temp + "/" + rel), errno);
      }
      Fd next(::openat(dirfd, comps[i].c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
      if (next.get() < 0) Fail("cannot open directory", s.Shown(s.temp + "/" + rel), errno);
      dir = std::move(next);
      dirfd = dir.get();
    }
  }
  Fd fd(::openat(dirfd, comps.back().c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                 0644));
  if (fd.get() < 0) Fail("cannot create", shown, errno);
  WriteAll(fd.get(), content, shown);
  SyncFd(fd.get(), shown);
  if (::close(fd.Release()) != 0) Fail("error closing", shown, errno);
  s.Stage("file_written:" + name);
}

void ResultSet::Publish() {
  State& s = *st_;
  if (s.published) throw std::logic_error("ResultSet::Publish called twice");
  Add(kMarkerName, "tirewear result set: this folder is replaced as a whole by the next run\n");
  for (auto it = s.dirs.rbegin(); it != s.dirs.rend(); ++it) {
    Fd fd(::openat(s.temp_fd.get(), it->c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (fd.get() < 0) Fail("cannot open directory", s.Shown(s.temp + "/" + *it), errno);
    SyncFd(fd.get(), s.Shown(s.temp + "/" + *it));
  }
  SyncFd(s.temp_fd.get(), s.Shown(s.temp));
  s.temp_fd.Reset();
  s.Stage("synced");

  const int pfd = s.parent.get();
  const char* name = s.place.name.c_str();
  if (!s.CheckTarget()) {
    if (::renameat(pfd, s.temp.c_str(), pfd, name) != 0) {
      Fail("cannot rename " + s.Shown(s.temp) + " to", s.target, errno);
    }
    s.temp.clear();  // nothing old to remove
  } else if (Renameat2(pfd, s.temp.c_str(), pfd, name, RENAME_EXCHANGE) != 0) {
    if (errno != EINVAL && errno != ENOTSUP && errno != ENOSYS) {
      Fail("cannot exchange " + s.Shown(s.temp) + " with", s.target, errno);
    }
    // The filesystem cannot exchange: move the old set aside under a temporary name, then
    // the new one into place (see the header: a reader may see no set in between).
    std::string aside = s.place.parent + "/" + TempPrefix(s.place.name) + "XXXXXX";
    if (::mkdtemp(aside.data()) == nullptr) {
      Fail("cannot create temporary directory", aside, errno);
    }
    const std::string aside_name = fs::path(aside).filename().string();
    if (::renameat(pfd, name, pfd, aside_name.c_str()) != 0) {
      Fail("cannot rename " + s.target + " to", aside, errno);
    }
    if (::renameat(pfd, s.temp.c_str(), pfd, name) != 0) {
      Fail("cannot rename " + s.Shown(s.temp) + " to", s.target, errno);
    }
    s.temp = aside_name;
  }
  SyncFd(pfd, s.place.parent);
  s.published = true;
  s.Stage("exchanged");
  if (!s.temp.empty()) {
    RemoveTree(pfd, s.temp, s.Shown(s.temp));
    s.temp.clear();
    SyncFd(pfd, s.place.parent);
  }
  s.Stage("old_removed");
  s.lock.reset();
}

void WriteFileAtomic(const std::string& path, std::string_view content) {
  const Place place = Split(path);
  const Fd parent = OpenParent(place.parent);
  const Lock lock(parent.get(), place.name, path);
  RemoveLeftovers(parent.get(), place.parent, place.name);
  struct stat st {};
  if (::fstatat(parent.get(), place.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0) {
    if (S_ISLNK(st.st_mode)) {
      throw std::runtime_error("output file " + path + " is a symlink; refusing to follow it");
    }
    if (!S_ISREG(st.st_mode)) {
      throw std::runtime_error("output file " + path + " exists and is not a regular file");
    }
  }
  std::string templ = place.parent + "/" + TempPrefix(place.name) + "XXXXXX";
  Fd fd(::mkostemp(templ.data(), O_CLOEXEC));
  if (fd.get() < 0) Fail("cannot create", templ, errno);
  const std::string temp_name = fs::path(templ).filename().string();
  try {
    if (::fchmod(fd.get(), 0644) != 0) Fail("cannot set the mode of", templ, errno);
    WriteAll(fd.get(), content, templ);
    SyncFd(fd.get(), templ);
    if (::close(fd.Release()) != 0) Fail("error closing", templ, errno);
    if (::renameat(parent.get(), temp_name.c_str(), parent.get(), place.name.c_str()) != 0) {
      Fail("cannot rename " + templ + " to", path, errno);
    }
  } catch (...) {
    ::unlinkat(parent.get(), temp_name.c_str(), 0);
    throw;
  }
  SyncFd(parent.get(), place.parent);
}

}  // namespace tirewear::io
