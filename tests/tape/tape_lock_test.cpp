// TapeLock between processes (forked children, each its own lock owner): a second process is
// refused with the holder's pid or waits, is told once, and takes the lock as soon as the
// holder releases it or is killed. Every step is synchronised on a pipe or on the lock.
#include "tape/tape_lock.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tape_test_support.hpp"

namespace dynalist::tape {
namespace {

using namespace testing;
namespace fs = std::filesystem;

// A pipe from a forked child to the test.
struct Pipe {
  int fds[2] = {-1, -1};
  Pipe() { EXPECT_EQ(::pipe(fds), 0); }
  ~Pipe() {
    for (int fd : fds)
      if (fd >= 0) ::close(fd);
  }
  // In the test after the fork: only the child writes, so a child that dies unheard ends the
  // test's read instead of blocking it.
  void listen() {
    ::close(fds[1]);
    fds[1] = -1;
  }
  void say(const std::string& text) const {
    [[maybe_unused]] const ssize_t n = ::write(fds[1], text.data(), text.size());
  }
  // Reads until `n` bytes or the end; what arrived.
  std::string hear(std::size_t n) const {
    std::string out;
    char c = 0;
    while (out.size() < n && ::read(fds[0], &c, 1) == 1) out.push_back(c);
    return out;
  }
};

int exit_status_of(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

std::string in_use(const fs::path& dir, pid_t pid) {
  return "tape directory " + dir.string() + ", in use by process " + std::to_string(pid);
}

TEST(TapeLock, CreatesTheDirectoryAndItsLockFile) {
  ScratchDir scratch;
  const fs::path dir = scratch.path() / "new" / "tapes";
  TapeLock lock = TapeLock::acquire(dir, {});
  EXPECT_TRUE(lock.held());
  EXPECT_TRUE(lock.created_directory());
  EXPECT_TRUE(fs::is_regular_file(dir / kLockFileName));
  lock.release(true);
  EXPECT_FALSE(fs::exists(dir / kLockFileName));
}

TEST(TapeLock, SecondProcessIsRefusedNamingTheHolder) {
  ScratchDir scratch;
  const TapeLock lock = TapeLock::acquire(scratch.path(), {});
  ASSERT_TRUE(lock.held());
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    int status = 1;  // not refused
    try {
      TapeLock::acquire(scratch.path(), {false, nullptr});
    } catch (const TapeDirectoryBusy& e) {
      status =
          e.holder() == ::getppid() &&
                  std::string(e.what()) == "not waiting for " + in_use(scratch.path(), ::getppid())
              ? 0
              : 2;
    } catch (...) {
      status = 3;
    }
    ::_exit(status);
  }
  EXPECT_EQ(exit_status_of(child), 0) << "1 not refused, 2 wrong holder or message, 3 other";
}

TEST(TapeLock, WaiterIsToldOnceAndTakesTheLockWhenReleased) {
  ScratchDir scratch;
  TapeLock lock = TapeLock::acquire(scratch.path(), {});
  const std::string expected = "waiting for " + in_use(scratch.path(), ::getpid()) + "\n";
  Pipe channel;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    int told = 0;
    const TapeLock mine = TapeLock::acquire(scratch.path(), {true, [&](const std::string& m) {
                                                               ++told;
                                                               channel.say(m + "\n");
                                                             }});
    channel.say(mine.held() ? "held\n" : "none\n");
    ::_exit(told == 1 ? 0 : 1);
  }
  channel.listen();
  // The child says it waits (it cannot hold the lock yet), and takes it once released.
  EXPECT_EQ(channel.hear(expected.size()), expected);
  lock.release();
  EXPECT_EQ(channel.hear(5), "held\n");
  EXPECT_EQ(exit_status_of(child), 0) << "told more than once";
}

TEST(TapeLock, KilledHolderLeavesNothingThatBlocks) {
  ScratchDir scratch;
  Pipe held, never;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const TapeLock lock = TapeLock::acquire(scratch.path(), {});
    held.say(lock.held() ? "held\n" : "none\n");
    never.hear(1);  // blocks until killed
    ::_exit(0);
  }
  held.listen();
  ASSERT_EQ(held.hear(5), "held\n");
  ::kill(child, SIGKILL);
  EXPECT_EQ(exit_status_of(child), 100 + SIGKILL);
  const TapeLock lock = TapeLock::acquire(scratch.path(), {false, nullptr});  // no wait at all
  EXPECT_TRUE(lock.held());
}

// The holder created the directory and gives it up (its lock file removed while held, then the
// directory): a process that waited on the old lock file must not believe it holds the lock
// of a file no longer there.
TEST(TapeLock, WaiterOnARemovedLockFileStartsOver) {
  ScratchDir scratch;
  const fs::path dir = scratch.path() / "tapes";
  TapeLock lock = TapeLock::acquire(dir, {});
  ASSERT_TRUE(lock.created_directory());
  Pipe channel;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const TapeLock mine =
        TapeLock::acquire(dir, {true, [&](const std::string&) { channel.say("w"); }});
    // Its lock file is the one named now, whoever recreated the directory.
    ::_exit(mine.held() && fs::exists(mine.path()) ? 0 : 1);
  }
  channel.listen();
  ASSERT_EQ(channel.hear(1), "w");
  lock.release(true);
  std::error_code ec;
  fs::remove(dir, ec);  // fails if the child has made its new lock file already: fine
  EXPECT_EQ(exit_status_of(child), 0);
}

}  // namespace
}  // namespace dynalist::tape
