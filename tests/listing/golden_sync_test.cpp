// golden/ must be exactly what tools/golden-from-report writes from tvs14.json: a golden
// edited by hand (or saved from the program) fails here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "report_fixture.hpp"

namespace dynalist::listing {
namespace {

namespace fs = std::filesystem;

TEST(Golden, IsWhatTheScriptWritesFromTheTranscription) {
  if (std::system("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  const fs::path out =
      fs::temp_directory_path() / ("dynalist-golden-" + std::to_string(::getpid()));
  fs::create_directories(out);
  const std::string repo = DYNALIST_SOURCE_DIR;
  const std::string command = "python3 '" + repo + "/tools/golden-from-report' '" + repo +
                              "/tests/data/reference/tvs14.json' --out '" + out.string() +
                              "' > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(testing::read_text(entry.path().string()), testing::golden(name)) << name;
    ++compared;
  }
  EXPECT_EQ(compared, 5);
  fs::remove_all(out);
}

}  // namespace
}  // namespace dynalist::listing
