// The commit record (DIR/tapes.commit) and the renames of a commit: see pair_commit.hpp.
// The record is text: the line "DYNALIST-TAPE-COMMIT 1", then one line per tape, its final
// name and its temporary's name (file names in the tape directory).
#include "tape/pair_commit.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fstream>
#include <optional>
#include <sstream>

#include "io/checked_file.hpp"
#include "tape/tape_directory.hpp"

namespace dynalist::tape::detail {

namespace fs = std::filesystem;

namespace {

constexpr const char* kRecordHeading = "DYNALIST-TAPE-COMMIT 1";

void fault(CommitPoint point) {
  if (commit_fault_hook) commit_fault_hook(point);
}

// The directory as a path the system calls take ("" is the current directory).
fs::path usable(const fs::path& dir) {
  return dir.empty() ? fs::path(".") : dir;
}

fs::path record_path(const fs::path& dir) {
  return dir / kCommitRecordName;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.size() > prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

bool is_temporary_name(const std::string& name) {
  for (const char* base : {kComponentFileName, kEditedFileName, kCommitRecordName})
    if (starts_with(name, std::string(base) + ".tmp-")) return true;
  return false;
}

std::string record_text(const std::vector<Rename>& renames) {
  std::string text = std::string(kRecordHeading) + "\n";
  for (const auto& r : renames)
    text += r.final_path.filename().string() + " " + r.temporary.filename().string() + "\n";
  return text;
}

// The renames the record of `dir` names, nullopt when there is none (the usual case). Errors
// name `tape`, the tape being read or written when the record was found.
std::optional<std::vector<Rename>> read_record(const fs::path& dir, const fs::path& tape) {
  const fs::path path = record_path(dir);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  auto damaged = [&](const std::string& why) {
    return TapeError(tape, 0, "the commit record " + path.string() + " is damaged: " + why);
  };
  std::string line;
  if (!std::getline(in, line) || line != kRecordHeading)
    throw damaged(std::string("its first line is not ") + kRecordHeading);
  std::vector<Rename> renames;
  for (int n = 2; std::getline(in, line); ++n) {
    std::istringstream fields(line);
    std::string final_name, temporary, rest;
    if (!(fields >> final_name >> temporary) || (fields >> rest) ||
        !(final_name == kComponentFileName || final_name == kEditedFileName) ||
        !starts_with(temporary, final_name + ".tmp-") || temporary.find('/') != std::string::npos) {
      throw damaged("line " + std::to_string(n) + " is not a tape name and its temporary");
    }
    renames.push_back({dir / temporary, dir / final_name});
  }
  return renames;
}

void rename_into_place(const Rename& r, bool pair) {
  std::error_code ec;
  fs::rename(r.temporary, r.final_path, ec);
  if (ec) {
    throw TapeError(r.final_path, 0,
                    "cannot rename the new tape into place: " + ec.message() +
                        (pair ? "; the new pair is committed by " + std::string(kCommitRecordName) +
                                    ", and the next job finishes the renames"
                              : std::string()));
  }
}

}  // namespace

fs::path temporary_for(const fs::path& final_path, unsigned serial) {
  return fs::path(final_path.string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                  std::to_string(serial));
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(usable(dir).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

void commit_renames(const fs::path& dir, const std::vector<Rename>& renames,
                    const std::function<void()>& on_committed) {
  fault(CommitPoint::begin);
  const bool pair = renames.size() > 1;
  if (pair) {
    // The record is written and synced under a temporary name, renamed into place (the commit
    // point), and the directory synced, before any tape is renamed.
    const fs::path temporary = temporary_for(record_path(dir), 0);
    try {
      io::write_file(temporary, record_text(renames));
    } catch (const io::FileError& e) {
      throw TapeError(renames.front().final_path, 0,
                      "cannot write the commit record: " + e.message());
    }
    fault(CommitPoint::record_written);
    std::error_code ec;
    fs::rename(temporary, record_path(dir), ec);
    if (ec) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw TapeError(renames.front().final_path, 0,
                      "cannot put the commit record in place: " + ec.message());
    }
    sync_directory(dir);
    on_committed();
    fault(CommitPoint::record_in_place);
  }
  for (std::size_t i = 0; i < renames.size(); ++i) {
    if (i > 0) fault(CommitPoint::between_renames);
    rename_into_place(renames[i], pair);
  }
  sync_directory(dir);
  if (!pair) on_committed();
  fault(CommitPoint::renamed);
  if (pair) {
    std::error_code ec;
    fs::remove(record_path(dir), ec);  // a record left here names no temporary: harmless
  }
  fault(CommitPoint::finished);
}

void recover(const fs::path& dir) {
  if (auto renames = read_record(dir, dir / kCommitRecordName)) {
    for (const auto& r : *renames) {
      std::error_code ec;
      if (fs::exists(r.temporary, ec)) rename_into_place(r, true);  // else renamed already
    }
    sync_directory(dir);
    std::error_code ec;
    fs::remove(record_path(dir), ec);
  }
  // Every temporary left now is a killed job's: only the lock's holder writes them.
  std::vector<fs::path> stale;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(usable(dir), ec))
    if (is_temporary_name(entry.path().filename().string())) stale.push_back(entry.path());
  for (const auto& p : stale) fs::remove(p, ec);
}

fs::path committed_file(const fs::path& path) {
  if (auto renames = read_record(path.parent_path(), path)) {
    for (const auto& r : *renames) {
      std::error_code ec;
      if (r.final_path.filename() == path.filename() && fs::exists(r.temporary, ec))
        return r.temporary;
    }
  }
  return path;
}

}  // namespace dynalist::tape::detail
