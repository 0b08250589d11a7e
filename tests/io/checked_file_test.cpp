// io::CheckedFile: every failure is an error with the path, and a failed file is not left behind.
#include "io/checked_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include "scratch.hpp"

namespace fs = std::filesystem;
using dynalist::io::CheckedFile;
using dynalist::io::FileError;
using dynalist::io::testing::contents;
using dynalist::io::testing::scratch;

TEST(CheckedFile, WritesEveryByte) {
  const fs::path p = scratch("whole.txt");
  std::string text(1 << 20, 'x');
  text += "end\n";
  dynalist::io::write_file(p, text);
  EXPECT_EQ(contents(p), text);
}

TEST(CheckedFile, MissingDirectoryNamesThePath) {
  const fs::path p = scratch("no-such-dir") / "out.txt";
  try {
    CheckedFile f(p);
    FAIL() << "created a file in a missing directory";
  } catch (const FileError& e) {
    EXPECT_EQ(e.path(), p);
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos);
    EXPECT_NE(e.message().find("cannot create"), std::string::npos);
  }
}

TEST(CheckedFile, UnfinishedFileIsRemoved) {
  const fs::path p = scratch("unfinished.txt");
  {
    CheckedFile f(p);
    f.write("half");
  }
  EXPECT_FALSE(fs::exists(p));
}

TEST(CheckedFile, DevNullIsWrittenAndNeverRemoved) {
  {
    CheckedFile f("/dev/null");
    f.write("discarded");
  }  // unfinished: must not remove /dev/null
  EXPECT_TRUE(fs::exists("/dev/null"));
  CheckedFile g("/dev/null");
  g.write("discarded");
  EXPECT_NO_THROW(g.finish());
  EXPECT_TRUE(fs::exists("/dev/null"));
}

TEST(CheckedFile, FileSizeLimitIsAnErrorAndLeavesNoShortFile) {
  const fs::path p = scratch("limited.txt");
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    CheckedFile f(p);
    f.write(std::string(10000, 'y'));
    f.finish();
  } catch (const FileError& e) {
    threw = true;
    EXPECT_NE(e.message().find("write failed"), std::string::npos) << e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_TRUE(threw);
  EXPECT_FALSE(fs::exists(p));
}
