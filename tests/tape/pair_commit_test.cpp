// The two tapes commit as a pair: a job killed at any point of its commit (SIGKILL from the
// test-only hook detail::commit_fault_hook, in a forked child) leaves a directory in which an
// unlocked reader (read_committed_tape, and `dynalist tape dump`) and a later job see both old
// tapes or both new ones, never one of each, and the later job clears what the killed one left.
#include "tape/pair_commit.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "job_process.hpp"
#include "tape/dump.hpp"
#include "tape/tape_directory.hpp"
#include "tape_test_support.hpp"

namespace dynalist::tape {
namespace {

using namespace testing;
namespace fs = std::filesystem;
using detail::CommitPoint;

// For the failure messages, in the order of detail::kCommitPoints.
const char* point_name(CommitPoint p) {
  static const char* const names[] = {"begin",           "record_written", "record_in_place",
                                      "between_renames", "renamed",        "finished"};
  return names[static_cast<int>(p)];
}

CommitPoint g_crash_at = CommitPoint::begin;

// What `dynalist tape dump FILE` prints.
std::string dumped(const fs::path& file, const fs::path& scratch) {
  const fs::path out = scratch / "dump.txt";
  Job dump({"tape", "dump", file.string()}, out);
  EXPECT_EQ(dump.exit_status(), 0) << dump.err();
  return file_bytes(out);
}

class PairCommit : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = scratch.path() / "tapes";
    TapeDirectory first(dir);
    first.stage_component_file(old_component);
    first.stage_edited_file(old_edited);
    first.commit();
  }

  // A job that stages `component` (and `edited`, if given) and is killed at `point` of its
  // commit. False if it was not killed there (it ran to its end: the point never came).
  bool job_killed_at(CommitPoint point, const Tape& component, const Tape* edited) {
    const pid_t child = ::fork();
    if (child == 0) {
      g_crash_at = point;
      detail::commit_fault_hook = [](CommitPoint p) {
        if (p == g_crash_at) ::raise(SIGKILL);
      };
      TapeDirectory job(dir);
      job.stage_component_file(component);
      if (edited) job.stage_edited_file(*edited);
      job.commit();
      ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  }

  // Both readers, then a later job, see exactly this pair; the later job leaves the two tapes
  // and the lock file, nothing else.
  void expect_pair(const Tape& component, const Tape& edited, const std::string& when) {
    SCOPED_TRACE(when);
    EXPECT_EQ(encode_tape(read_committed_tape(dir / kComponentFileName)), encode_tape(component));
    EXPECT_EQ(encode_tape(read_committed_tape(dir / kEditedFileName)), encode_tape(edited));
    EXPECT_EQ(dumped(dir / kComponentFileName, scratch.path()), dump_listing(component));
    EXPECT_EQ(dumped(dir / kEditedFileName, scratch.path()), dump_listing(edited));
    {
      TapeDirectory later(dir);
      EXPECT_EQ(encode_tape(*later.component_file()), encode_tape(component));
      EXPECT_EQ(encode_tape(*later.edited_file()), encode_tape(edited));
    }
    EXPECT_EQ(file_names(dir),
              (std::set<std::string>{kComponentFileName, kEditedFileName, kLockFileName}));
  }

  ScratchDir scratch;
  fs::path dir;
  const Tape old_component = random_tape(51, Kind::component_data, 2);
  const Tape old_edited = random_tape(52, Kind::edited, 2);
  const Tape new_component = random_tape(53, Kind::component_data, 3);
  const Tape new_edited = random_tape(54, Kind::edited, 1);
};

// The torn commit: the first tape renamed into place, the second not. On disk one file is new
// and the other old; the commit record makes both readers and the next job see the new pair.
TEST_F(PairCommit, KilledBetweenTheTwoRenamesShowsTheNewPair) {
  ASSERT_TRUE(job_killed_at(CommitPoint::between_renames, new_component, &new_edited));
  EXPECT_EQ(file_bytes(dir / kComponentFileName), encode_tape(new_component));
  EXPECT_EQ(file_bytes(dir / kEditedFileName), encode_tape(old_edited));  // torn on disk
  EXPECT_TRUE(fs::exists(dir / detail::kCommitRecordName));
  expect_pair(new_component, new_edited, "killed between the renames");
}

TEST_F(PairCommit, KilledAtAnyPointShowsBothOldOrBothNew) {
  for (CommitPoint point : detail::kCommitPoints) {
    SetUp();  // the old pair again
    ASSERT_TRUE(job_killed_at(point, new_component, &new_edited)) << point_name(point);
    // Until the record is in place nothing is committed.
    const bool committed = point != CommitPoint::begin && point != CommitPoint::record_written;
    if (committed)
      expect_pair(new_component, new_edited, point_name(point));
    else
      expect_pair(old_component, old_edited, point_name(point));
  }
}

// One tape alone needs no record: its rename is the commit.
TEST_F(PairCommit, OneTapeAloneIsItsOwnRename) {
  for (CommitPoint point : detail::kCommitPoints) {
    SetUp();
    const bool killed = job_killed_at(point, new_component, nullptr);
    const bool passes = point == CommitPoint::begin || point == CommitPoint::renamed ||
                        point == CommitPoint::finished;
    EXPECT_EQ(killed, passes) << point_name(point);
    if (point == CommitPoint::begin)
      expect_pair(old_component, old_edited, point_name(point));
    else
      expect_pair(new_component, old_edited, point_name(point));
  }
}

TEST_F(PairCommit, DamagedRecordIsAnErrorNamingIt) {
  write_bytes(dir / detail::kCommitRecordName, "DYNALIST-TAPE-COMMIT 1\nmystery.tape x\n");
  try {
    read_committed_tape(dir / kEditedFileName);
    FAIL() << "no error";
  } catch (const TapeError& e) {
    EXPECT_EQ(e.path(), dir / kEditedFileName);
    EXPECT_NE(std::string(e.what()).find("tapes.commit is damaged: line 2"), std::string::npos)
        << e.what();
  }
  TapeDirectory later(dir);
  EXPECT_THROW(later.component_file(), TapeError);
}

}  // namespace
}  // namespace dynalist::tape
