#pragma once
// Result files that a reader sees whole or not at all, and that no planted symlink redirects.
//
// A result set (the files of one run or one sweep, io/results.h, jobs/sweep.h) is published as
// a whole: ResultSet takes a lock file beside the target, "<target>.lock" (flock LOCK_EX |
// LOCK_NB, held until the set is published or abandoned; a second run into the same target
// fails at once with the message "another tirewear run is writing <target> (lock <target>.lock
// held)"); removes the temporary directories that a killed run left, ".<name>.tmp-XXXXXX" beside
// the target (safe: we hold the lock); creates a fresh one with mkdtemp; Add() writes each file
// into it (openat O_CREAT|O_EXCL|O_NOFOLLOW, 0644); Publish() fsyncs every file and directory,
// then swaps the temporary directory with the target (renameat2 RENAME_EXCHANGE; rename(2) when
// there is no target yet), removes the old set (now under the temporary name) and fsyncs the
// parent. A reader of the target sees the old set or the new one, never a mix.
//
// Fallback: where the filesystem refuses RENAME_EXCHANGE (EINVAL or ENOTSUP, e.g. some network
// and FUSE filesystems), the old set is first renamed to a temporary name and the new one renamed
// into place. A reader then sees the old set, no set, or the new set (never a mix); a kill
// between the two renames leaves no target, and the next run removes the old set.
//
// Refused (std::runtime_error naming the path): a target, lock or file name that is a symlink;
// a target that exists but is not a directory; an existing non-empty directory that is not a
// tirewear result set (it lacks the marker file kMarkerName, which every set holds, and holds
// files other than those earlier versions wrote: summary.json, timeseries.csv,
// wear_profile.csv, sweep.csv, *_calibrated.toml, case_NNN/), so that `-o $HOME` cannot
// replace a folder of other files. Parent directories of the target are
// created when missing (and stay). The lock file is removed when the set is published or
// abandoned; one left by a killed run is harmless (an flock dies with its process).

#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace tirewear::io {

/// Called at each stage of publishing, for fault-injection tests: "locked", "temp_created",
/// "file_written:<name>" (after each Add), "synced", "exchanged" (the new set is in place; the
/// old one under the temporary name, or nothing), "old_removed". A hook may throw (the set is
/// then abandoned as on any error) or end the process.
using PublishHook = std::function<void(std::string_view stage)>;

/// The marker file in every result set: its presence lets a later run replace the folder.
inline constexpr const char* kMarkerName = ".tirewear-result-set";

class ResultSet {
 public:
  /// Takes the lock and creates the temporary directory (hook stages "locked", "temp_created").
  explicit ResultSet(const std::string& target, PublishHook hook = {});
  /// An unpublished set is abandoned: its temporary directory removed, the lock released.
  ~ResultSet();
  ResultSet(const ResultSet&) = delete;
  ResultSet& operator=(const ResultSet&) = delete;

  /// Writes `content` to `name` in the set now. `name` is relative, components separated by '/',
  /// none empty, "." or ".."; missing subdirectories are created. A name added twice is an error.
  /// Safe to call from several threads at once (sweep cases).
  void Add(const std::string& name, std::string_view content);
  /// Syncs and swaps the set into place (stages "synced", "exchanged", "old_removed"), then
  /// releases the lock. Called once.
  void Publish();

  const std::string& target() const;

 private:
  void Abandon() noexcept;  ///< removes the temporary directory, if any
  struct State;
  std::unique_ptr<State> st_;
};

/// Writes one file atomically: a temporary ".<name>.tmp-XXXXXX" beside it (mkostemp, so
/// O_CREAT|O_EXCL: never an existing name or a symlink), written, fsynced, renamed over `path`,
/// and the directory fsynced, under the lock "<path>.lock" (which also removes the temporary
/// files of a killed writer). Refuses a `path` that is a symlink. Creates missing parent
/// directories. Throws std::runtime_error naming the path and the system error.
void WriteFileAtomic(const std::string& path, std::string_view content);

}  // namespace tirewear::io
