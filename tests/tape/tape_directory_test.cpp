// A job's tapes: pending writes visible to the job, all-or-nothing commit, clean failure.
#include "tape/tape_directory.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tape_test_support.hpp"

namespace dynalist::tape {
namespace {

using namespace testing;
namespace fs = std::filesystem;

const std::set<std::string> kBothTapes = {kComponentFileName, kEditedFileName, kLockFileName};

TEST(TapeDirectory, NothingOnDiskMeansNoTapes) {
  ScratchDir scratch;
  {
    TapeDirectory tapes(scratch.path() / "tapes");
    EXPECT_FALSE(tapes.component_file().has_value());
    EXPECT_FALSE(tapes.edited_file().has_value());
    // The job holds the directory it looked into, created for its lock file...
    EXPECT_EQ(file_names(scratch.path() / "tapes"), std::set<std::string>{kLockFileName});
  }
  EXPECT_FALSE(fs::exists(scratch.path() / "tapes"));  // ...and leaves nothing behind
}

TEST(TapeDirectory, StagedTapesAreVisibleAndCommittedUnderTheDocumentedNames) {
  ScratchDir scratch;
  const fs::path dir = scratch.path() / "tapes";
  const Tape comp = random_tape(21, Kind::component_data, 2);
  const Tape edited = random_tape(22, Kind::edited, 2);
  {
    TapeDirectory tapes(dir);
    tapes.stage_component_file(comp);
    tapes.stage_edited_file(edited);
    ASSERT_TRUE(tapes.component_file().has_value());
    EXPECT_EQ(encode_tape(*tapes.component_file()), encode_tape(comp));
    EXPECT_EQ(encode_tape(*tapes.edited_file()), encode_tape(edited));
    EXPECT_FALSE(fs::exists(dir / "component-data.tape"));  // not before commit
    tapes.commit();
  }
  EXPECT_EQ(file_bytes(dir / "component-data.tape"), encode_tape(comp));
  EXPECT_EQ(file_bytes(dir / "edited-component-data.tape"), encode_tape(edited));
  EXPECT_EQ(file_names(dir), kBothTapes);  // no temporaries left

  // A later job sees the earlier job's tapes.
  TapeDirectory later(dir);
  EXPECT_EQ(encode_tape(*later.component_file()), encode_tape(comp));
  EXPECT_EQ(encode_tape(*later.edited_file()), encode_tape(edited));
}

TEST(TapeDirectory, AppendingStagesAgainAndKeepsOneTemporary) {
  ScratchDir scratch;
  TapeDirectory tapes(scratch.path());
  Tape t = random_tape(23, Kind::component_data, 1);
  tapes.stage_component_file(t);
  Tape more = *tapes.component_file();
  more.components.push_back(random_tape(24, Kind::component_data, 1).components[0]);
  tapes.stage_component_file(more);
  EXPECT_EQ(tapes.component_file()->components.size(), 2u);
  EXPECT_EQ(file_names(scratch.path()).size(), 2u);  // one temporary and the lock file
  tapes.commit();
  EXPECT_EQ(read_tape(scratch.path() / kComponentFileName).components.size(), 2u);
}

TEST(TapeDirectory, FailedJobLeavesExistingTapesByteIdentical) {
  ScratchDir scratch;
  {
    TapeDirectory first(scratch.path());
    first.stage_component_file(random_tape(31, Kind::component_data, 2));
    first.stage_edited_file(random_tape(32, Kind::edited, 2));
    first.commit();
  }
  const std::string comp_before = file_bytes(scratch.path() / kComponentFileName);
  const std::string edited_before = file_bytes(scratch.path() / kEditedFileName);
  {
    TapeDirectory failing(scratch.path());
    failing.stage_component_file(random_tape(33, Kind::component_data, 4));
    failing.stage_edited_file(random_tape(34, Kind::edited, 1));
    EXPECT_EQ(failing.component_file()->components.size(), 4u);
    // the job stops here: no commit
  }
  EXPECT_EQ(file_bytes(scratch.path() / kComponentFileName), comp_before);
  EXPECT_EQ(file_bytes(scratch.path() / kEditedFileName), edited_before);
  EXPECT_EQ(file_names(scratch.path()), kBothTapes);
}

TEST(TapeDirectory, FailedJobRemovesTheDirectoryItCreated) {
  ScratchDir scratch;
  const fs::path dir = scratch.path() / "new" / "tapes";
  {
    TapeDirectory tapes(dir);
    tapes.stage_component_file(random_tape(35));
    EXPECT_TRUE(fs::is_directory(dir));
  }
  EXPECT_FALSE(fs::exists(dir));
}

TEST(TapeDirectory, KindMismatchOnDiskIsAnError) {
  ScratchDir scratch;
  write_tape_file(scratch.path() / kComponentFileName, random_tape(36, Kind::edited, 1));
  TapeDirectory tapes(scratch.path());
  try {
    tapes.component_file();
    FAIL() << "no error";
  } catch (const TapeError& e) {
    EXPECT_EQ(e.record(), 0);
    EXPECT_NE(e.message().find("expected component-data"), std::string::npos) << e.what();
  }
}

TEST(TapeDirectory, DamagedTapeOnDiskIsReportedWhenRead) {
  ScratchDir scratch;
  std::string bytes = encode_tape(random_tape(37, Kind::component_data, 1));
  write_bytes(scratch.path() / kComponentFileName, bytes.substr(0, bytes.size() - 5));
  TapeDirectory tapes(scratch.path());
  EXPECT_THROW(tapes.component_file(), TapeError);
}

// A tape directory as every version before the lock wrote it: the two tapes alone (the golden
// ones of tests/tape/golden/). A job reads them, appends, and commits; the tape it did not
// replace stays byte for byte.
TEST(TapeDirectory, ADirectoryWrittenBeforeTheLockStillWorks) {
  ScratchDir scratch;
  const fs::path golden = golden_dir();
  for (const char* name : {kComponentFileName, kEditedFileName})
    fs::copy_file(golden / name, scratch.path() / name);
  {
    TapeDirectory tapes(scratch.path());
    Tape t = *tapes.component_file();
    EXPECT_EQ(encode_tape(t), file_bytes(golden / kComponentFileName));
    EXPECT_EQ(encode_tape(*tapes.edited_file()), file_bytes(golden / kEditedFileName));
    t.components.push_back(random_tape(42, Kind::component_data, 1).components[0]);
    tapes.stage_component_file(t);
    tapes.commit();
  }
  EXPECT_EQ(read_tape(scratch.path() / kComponentFileName).components.size(), 3u);
  EXPECT_EQ(file_bytes(scratch.path() / kEditedFileName), file_bytes(golden / kEditedFileName));
  EXPECT_EQ(file_names(scratch.path()), kBothTapes);
}

// Root ignores permissions, so the unwritable directory is one whose parent is a file.
TEST(TapeDirectory, UnwritableDirectoryIsATapeErrorNamingTheTape) {
  ScratchDir scratch;
  write_bytes(scratch.path() / "plain-file", "not a directory");
  TapeDirectory tapes(scratch.path() / "plain-file" / "tapes");
  try {
    tapes.stage_component_file(random_tape(38));
    FAIL() << "no error";
  } catch (const TapeError& e) {
    EXPECT_EQ(e.path(), scratch.path() / "plain-file" / "tapes" / kComponentFileName);
    EXPECT_NE(std::string(e.what()).find("component-data.tape"), std::string::npos) << e.what();
  }
}

TEST(TapeDirectory, DirectoryPathThatIsAFileIsAnError) {
  ScratchDir scratch;
  write_bytes(scratch.path() / "plain-file", "x");
  TapeDirectory tapes(scratch.path() / "plain-file");
  EXPECT_THROW(tapes.stage_edited_file(random_tape(39, Kind::edited)), TapeError);
}

// Disk full, simulated by a file-size limit in a child process (SIGXFSZ ignored, so the
// write fails with EFBIG). The child reports through its exit status.
TEST(TapeDirectory, DiskFullIsATapeErrorAndLeavesNoTemporary) {
  ScratchDir scratch;
  write_tape_file(scratch.path() / kComponentFileName, random_tape(40, Kind::component_data, 1));
  const std::string before = file_bytes(scratch.path() / kComponentFileName);
  std::mt19937_64 rng(41);
  Tape big{Kind::component_data, {random_component(rng, 60, 0, 0, 60, 120)}};  // ~300 kB

  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{64 * 1024, 64 * 1024};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(10);
    int status = 11;  // no error seen
    {
      TapeDirectory tapes(scratch.path());
      try {
        tapes.stage_component_file(big);
      } catch (const TapeError& e) {
        const std::string what = e.what();
        const bool good = e.record() == 1 &&
                          what.find("component-data.tape") != std::string::npos &&
                          what.find("write failed") != std::string::npos;
        status = good ? 0 : 12;
      } catch (...) {
        status = 13;
      }
    }
    ::_exit(status);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0)
      << "10 setrlimit failed, 11 no error, 12 wrong message, 13 other";
  EXPECT_EQ(file_bytes(scratch.path() / kComponentFileName), before);
  EXPECT_EQ(file_names(scratch.path()), (std::set<std::string>{kComponentFileName, kLockFileName}))
      << "the partial temporary was left";
}

}  // namespace
}  // namespace dynalist::tape
