// Tape faults through the built binary: a truncated tape, a corrupted record (CRC), a tape of
// a newer format version, a tape of the other kind, a tape directory that cannot be created,
// and the disk filling up while a tape is written (a file-size limit). Each must be an error
// naming the tape and the record, at the card of the step that used the tape, with exit
// status 2 -- and every tape that was there before is left byte for byte as it was.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <map>

#include "../cli/process.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

using Snapshot = std::map<std::string, std::string>;

Snapshot snapshot(const fs::path& dir) {
  Snapshot files;
  for (const auto& e : fs::directory_iterator(dir))
    files[e.path().filename().string()] = read_text(e.path());
  return files;
}

fs::path writer_deck() {
  return source_dir() / "legacy" / "table8-two-axle.deck";
}
// Segments 2 and 3 of the same job: reads the component data file; its $START NTYPE=2 is card 11.
fs::path reader_deck() {
  return source_dir() / "tests" / "faults" / "decks" / "tape-reader.deck";
}

// CRC-32 (IEEE 802.3), as docs/tape.md defines the record checksum.
std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

void put_u32(std::string& bytes, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k)
    bytes[at + static_cast<std::size_t>(k)] = static_cast<char>((v >> (8 * k)) & 0xFF);
}

class TapeFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    tapes = dir.path / "tapes";
    const auto r = run_dynalist(
        "run '" + writer_deck().string() + "' --tape-dir '" + tapes.string() + "' -o /dev/null",
        dir.path);
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_EQ(snapshot(tapes).size(), 3u);  // the two tapes and tapes.lock
  }

  fs::path component_tape() const { return tapes / "component-data.tape"; }

  // Runs the reader deck against the damaged tapes and checks the common promises.
  ProcessResult read_back() {
    before = snapshot(tapes);
    listing = dir.path / "listing.txt";
    auto r = run_dynalist("run '" + reader_deck().string() + "' --tape-dir '" + tapes.string() +
                              "' -o '" + listing.string() + "'",
                          dir.path);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(snapshot(tapes), before) << "the failing job changed a tape";
    const std::string out = read_text(listing);
    EXPECT_NE(out.find("JOB STOPPED AT CARD    11"), std::string::npos) << out;
    EXPECT_NE(out.find("JOB STOPPED: INPUT ERROR"), std::string::npos) << out;
    return r;
  }

  // The error line: at the step's card, naming the tape and the record.
  void expect_error(const ProcessResult& r, const std::string& what) {
    const std::string head =
        reader_deck().string() + ":11:2: error: tape " + component_tape().string() + ": " + what;
    EXPECT_NE(r.err.find(head), std::string::npos) << "expected: " << head << "\n" << r.err;
  }

  TempDir dir{"tape-faults"};
  fs::path tapes, listing;
  Snapshot before;
};

TEST_F(TapeFaults, TruncatedTape) {
  fs::resize_file(component_tape(), 700);
  expect_error(read_back(), "record 1: truncated");
}

TEST_F(TapeFaults, TruncatedAtARecordBoundary) {
  // The header record alone (8 + 29 + 4 + 8 bytes): the component records are missing.
  fs::resize_file(component_tape(), 49);
  expect_error(read_back(), "record 1: truncated: the tape ends after 0 of 2 component records");
}

TEST_F(TapeFaults, CorruptedRecordFailsItsCrc) {
  std::string bytes = read_text(component_tape());
  bytes[200] = static_cast<char>(bytes[200] ^ 0x5A);
  write_text(component_tape(), bytes);
  expect_error(read_back(), "record 1: bad CRC");
}

TEST_F(TapeFaults, NewerFormatVersionIsRefused) {
  // Header payload: 13 bytes of magic, then the u32 version; its CRC follows the 29 bytes.
  std::string bytes = read_text(component_tape());
  put_u32(bytes, 8 + 13, 3);
  put_u32(bytes, 8 + 29, crc32(bytes.substr(8, 29)));
  write_text(component_tape(), bytes);
  expect_error(read_back(),
               "header record: tape format version 3 is newer than this program reads (2)");
}

TEST_F(TapeFaults, TapeOfTheOtherKind) {
  fs::copy_file(tapes / "edited-component-data.tape", component_tape(),
                fs::copy_options::overwrite_existing);
  expect_error(read_back(), "header record: this is an edited tape; expected component-data");
}

TEST_F(TapeFaults, DirectoryWhereTheTapeShouldBe) {
  fs::remove(component_tape());
  fs::create_directory(component_tape());
  expect_error(read_back(), "header record: this is a directory, not a tape");
}

// A job whose listing could not be written at the end would fail after committing its tapes:
// the destination is checked first, and another deck's tapes are not written over these.
TEST_F(TapeFaults, UnwritableListingStopsTheJobBeforeItsTapes) {
  before = snapshot(tapes);
  const auto other = source_dir() / "legacy" / "fig1-two-mass.deck";
  const auto r = run_dynalist("run '" + other.string() + "' --tape-dir '" + tapes.string() +
                                  "' -o '" + (dir.path / "no-such-dir" / "l.txt").string() + "'",
                              dir.path);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("no-such-dir/l.txt: error: cannot write the file: the directory"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(snapshot(tapes), before);
}

TEST_F(TapeFaults, TapeDirectoryThatCannotBeCreated) {
  // As root permissions do not stop a write: a tape directory whose parent is a regular file
  // cannot be created by anyone.
  const fs::path file = dir.path / "a-file";
  write_text(file, "not a directory\n");
  const auto r =
      run_dynalist("run '" + writer_deck().string() + "' --tape-dir '" + (file / "tapes").string() +
                       "' -o '" + (dir.path / "l.txt").string() + "'",
                   dir.path);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(writer_deck().string() + ":11:2: error: tape " + (file / "tapes").string() +
                       "/component-data.tape: header record: cannot create the tape directory"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(read_text(file), "not a directory\n");
  EXPECT_NE(read_text(dir.path / "l.txt").find("JOB STOPPED AT CARD    11"), std::string::npos);
}

TEST_F(TapeFaults, ReadOnlyTapeDirectory) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into a read-only directory";
  fs::permissions(tapes, fs::perms::owner_read | fs::perms::owner_exec);
  before = snapshot(tapes);
  const auto r = run_dynalist(
      "run '" + writer_deck().string() + "' --tape-dir '" + tapes.string() + "' -o /dev/null",
      dir.path);
  fs::permissions(tapes, fs::perms::owner_all);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(":11:2: error: tape "), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(tapes), before);
}

// The disk fills up while segment 1 writes (a file-size limit of 1 block, smaller than the
// first tape): the write fails with EFBIG rather than SIGXFSZ killing the job, the error names
// the tape and the record, the temporary is removed, and the old tapes stand.
TEST_F(TapeFaults, DiskFullWhileWriting) {
  before = snapshot(tapes);
  const fs::path out = dir.path / "out.txt";
  // Only dynalist runs under the limit; its output goes through a pipe to a cat that does not.
  const std::string cmd = "sh -c \"(ulimit -f 1; exec '" + std::string(DYNALIST_BINARY) +
                          "' run '" + writer_deck().string() + "' --tape-dir '" + tapes.string() +
                          "' -o /dev/null 2>&1); echo status=\\$?\" </dev/null | cat >'" +
                          out.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string text = read_text(out);
  EXPECT_NE(text.find("status=2"), std::string::npos) << text;  // not 153 (SIGXFSZ)
  EXPECT_NE(text.find(writer_deck().string() + ":11:2: error: tape " + component_tape().string() +
                      ": record 1: write failed: File too large"),
            std::string::npos)
      << text;
  EXPECT_EQ(snapshot(tapes), before) << "a temporary was left or a tape changed";
}

}  // namespace
}  // namespace dynalist::testing
