// io::why_unreadable / why_unwritable / same_file: the reasons a command gives before it works.
#include "io/file_checks.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace dynalist::io;

namespace {

struct Dir {
  fs::path path = fs::temp_directory_path() / ("dynalist-checks-" + std::to_string(::getpid()));
  Dir() {
    fs::remove_all(path);
    fs::create_directories(path);
    std::ofstream(path / "file.txt") << "x";
  }
  ~Dir() {
    std::error_code ec;
    fs::permissions(path / "locked", fs::perms::owner_all, ec);
    fs::remove_all(path, ec);
  }
};

}  // namespace

TEST(FileChecks, WhyUnreadable) {
  Dir d;
  EXPECT_EQ(why_unreadable(d.path / "file.txt"), "");
  EXPECT_EQ(why_unreadable(d.path / "missing.deck"), "it does not exist");
  EXPECT_EQ(why_unreadable(d.path), "it is a directory");
  EXPECT_EQ(why_unreadable(d.path / "missing" / "x.deck"), "it does not exist");
}

TEST(FileChecks, WhyUnwritable) {
  Dir d;
  EXPECT_EQ(why_unwritable("-"), "");
  EXPECT_EQ(why_unwritable("/dev/null"), "");
  EXPECT_EQ(why_unwritable(d.path / "new.txt"), "");
  EXPECT_EQ(why_unwritable(d.path / "file.txt"), "");
  EXPECT_EQ(why_unwritable(d.path), "it is a directory");
  EXPECT_EQ(why_unwritable(d.path / "no" / "x.txt"),
            "the directory " + (d.path / "no").string() + " does not exist");
  EXPECT_EQ(why_unwritable(d.path / "file.txt" / "x.txt"),
            (d.path / "file.txt").string() + " is not a directory");
}

TEST(FileChecks, UnwritableDirectory) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes anywhere";
  Dir d;
  fs::create_directories(d.path / "locked");
  fs::permissions(d.path / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_EQ(why_unwritable(d.path / "locked" / "x.txt"),
            "the directory " + (d.path / "locked").string() + " is not writable");
}

TEST(FileChecks, SameFile) {
  Dir d;
  EXPECT_TRUE(same_file(d.path / "file.txt", d.path / "." / "file.txt"));
  EXPECT_FALSE(same_file(d.path / "file.txt", d.path / "other.txt"));
  EXPECT_FALSE(same_file("/dev/null", "/dev/null"));  // not a regular file: never "the input"
}
