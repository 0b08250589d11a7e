// io::CheckedStream and standard output ("-"): every byte streamed reaches the file in order,
// a failed write is a FileError thrown from the output operation, what follows a commit is
// held back from a pipe until the next one, and standard output is written, never closed.
#include "io/checked_stream.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>

#include "scratch.hpp"

namespace fs = std::filesystem;
using dynalist::io::CheckedFile;
using dynalist::io::CheckedStream;
using dynalist::io::FileError;
using dynalist::io::testing::contents;
using dynalist::io::testing::scratch;

namespace {

// What can be read from a non-blocking descriptor now.
std::string drain(int fd) {
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;)
    out.append(buf, static_cast<std::size_t>(n));
  return out;
}

}  // namespace

// Property: pieces of random sizes (empty, single characters, larger than the buffer), with
// commits at random between them, make exactly their concatenation.
TEST(CheckedStream, EveryPieceArrivesInOrder) {
  std::mt19937 rng(7);
  for (int round = 0; round < 20; ++round) {
    const fs::path p = scratch("pieces.txt");
    std::string expected;
    {
      CheckedStream out(p);
      const int pieces = std::uniform_int_distribution<int>(0, 200)(rng);
      for (int i = 0; i < pieces; ++i) {
        const int kind = std::uniform_int_distribution<int>(0, 9)(rng);
        const std::size_t size =
            kind == 0 ? 200000 : std::uniform_int_distribution<std::size_t>(0, 300)(rng);
        std::string piece(size, static_cast<char>('a' + i % 26));
        if (kind == 1) {
          out.put('\n');
          piece = "\n";
        } else {
          out << piece;
        }
        expected += piece;
        if (kind == 2) {
          const long long at = out.commit();
          EXPECT_EQ(at, static_cast<long long>(expected.size()));
        }
      }
      out.finish();
    }
    EXPECT_EQ(contents(p), expected) << "round " << round;
  }
}

TEST(CheckedStream, UnfinishedFileIsRemoved) {
  const fs::path p = scratch("unfinished-stream.txt");
  {
    CheckedStream out(p);
    out << std::string(100000, 'x');
  }
  EXPECT_FALSE(fs::exists(p));
}

TEST(CheckedStream, AFailedWriteThrowsFileErrorFromTheOperation) {
  const fs::path p = scratch("limited-stream.txt");
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string caught;
  try {
    CheckedStream out(p);
    for (int i = 0; i < 100000; ++i) out << "a line of the listing\n";
    out.finish();
  } catch (const FileError& e) {
    caught = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_NE(caught.find(p.string() + ": write failed: File too large"), std::string::npos)
      << caught;
  EXPECT_FALSE(fs::exists(p));
}

// A pipe cannot be cut back: what follows a commit reaches it only at the next commit.
TEST(CheckedStream, APipeGetsNothingBetweenCommits) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ASSERT_EQ(::fcntl(fds[0], F_SETFL, O_NONBLOCK), 0);
  // Room for all of it: the test reads only after each commit.
  ASSERT_GE(::fcntl(fds[1], F_SETPIPE_SZ, 1 << 20), 150000);
  {
    CheckedStream out("/proc/self/fd/" + std::to_string(fds[1]));
    EXPECT_FALSE(out.file().seekable());
    out << "step one\n";
    EXPECT_EQ(out.commit(), -1);
    EXPECT_EQ(drain(fds[0]), "step one\n");
    out << std::string(150000, 'x');  // more than the stream's buffer: still held
    EXPECT_EQ(drain(fds[0]), "");
    out.commit();
    EXPECT_EQ(drain(fds[0]).size(), 150000u);
    out << "tail\n";
    out.finish();
  }
  EXPECT_EQ(drain(fds[0]), "tail\n");
  ::close(fds[0]);
  ::close(fds[1]);
}

// "-" is standard output: written (after what std::cout holds), and left open by finish().
TEST(CheckedFile, DashIsStandardOutputAndStaysOpen) {
  const fs::path p = scratch("stdout.txt");
  std::cout.flush();
  std::fflush(stdout);  // nothing of this process's own output is written twice
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || ::dup2(fd, STDOUT_FILENO) < 0) ::_exit(10);
    std::cout << "first ";
    try {
      CheckedFile out("-");
      if (out.name() != "standard output") ::_exit(11);
      out.write("second ");
      out.finish();
      dynalist::io::write_file("-", "third ");
    } catch (...) {
      ::_exit(12);
    }
    const bool open = ::write(STDOUT_FILENO, "fourth", 6) == 6;
    ::_exit(open ? 0 : 13);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(contents(p), "first second third fourth");
}

TEST(CheckedFile, StandardOutputErrorsNameIt) {
  const FileError e("-", "write failed: Broken pipe");
  EXPECT_STREQ(e.what(), "standard output: write failed: Broken pipe");
}
