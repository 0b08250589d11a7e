// The pair commit of a tape directory (internal to the tape module; docs/tape.md, "The two
// tapes commit as a pair"). A job that replaces both tapes first writes the commit record
// DIR/tapes.commit naming each tape's temporary, then renames the temporaries into place, then
// removes the record: once the record is in place the new pair is committed, and whoever finds
// the record (a later job under the lock, or a reader) sees the tapes it names, so a crash
// between the two renames shows both new tapes, never one new and one old.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

namespace dynalist::tape::detail {

inline constexpr const char* kCommitRecordName = "tapes.commit";

// One tape of a commit: its temporary and its final name, both in the tape directory.
struct Rename {
  std::filesystem::path temporary;
  std::filesystem::path final_path;
};

// The points of a commit at which tests/tape/pair_commit_test.cpp simulates a crash: before
// anything; the record written under its temporary name; the record in place (the commit
// point); the first tape renamed and not the second; every tape renamed; the record removed.
enum class CommitPoint {
  begin,
  record_written,
  record_in_place,
  between_renames,
  renamed,
  finished
};
inline constexpr CommitPoint kCommitPoints[] = {
    CommitPoint::begin,           CommitPoint::record_written, CommitPoint::record_in_place,
    CommitPoint::between_renames, CommitPoint::renamed,        CommitPoint::finished};
// Test-only: called at each point when set (tests set it to kill the process there); the
// program never sets it.
inline void (*commit_fault_hook)(CommitPoint) = nullptr;

// Renames every tape into place as one step (through the commit record when there are two),
// with the directory synced. on_committed is called the moment the new tapes are committed
// (the record in place, or the one rename done): from then on the temporaries are the
// record's, not the job's to remove. Throws TapeError naming the tape; nothing has changed if
// it throws before on_committed.
void commit_renames(const std::filesystem::path& dir, const std::vector<Rename>& renames,
                    const std::function<void()>& on_committed);

// Under the lock, at a job's first tape access: finishes a commit that a killed job left
// half-done (its record is there), then removes every temporary a killed job left behind.
void recover(const std::filesystem::path& dir);

// For a reader (no lock): the file holding the committed tape of this name, the temporary that
// a commit record names for it while that commit is under way, else the name itself.
std::filesystem::path committed_file(const std::filesystem::path& path);

// A job's temporary for a tape (or the record): "<final name>.tmp-<pid>-<serial>".
std::filesystem::path temporary_for(const std::filesystem::path& final_path, unsigned serial);

// Durable renames in `dir`; a directory that cannot be synced is not worth failing a job.
void sync_directory(const std::filesystem::path& dir);

}  // namespace dynalist::tape::detail
