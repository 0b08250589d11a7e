// TapeDirectory: staged writes under temporary names, renamed at commit (rename(2) within
// one directory is atomic, so a reader sees either the old tape or the new one, whole).
#include "tape/tape_directory.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace dynalist::tape {

namespace fs = std::filesystem;

TapeDirectory::TapeDirectory(fs::path dir) : dir_(std::move(dir)) {}

TapeDirectory::~TapeDirectory() {
  std::error_code ec;
  for (auto* slot : {&component_, &edited_}) {
    if (*slot) fs::remove((*slot)->temporary, ec);
  }
  // A failed job that created the directory leaves nothing behind (remove only succeeds
  // on an empty directory, so nothing else is touched).
  if (created_directory_ && !committed_) fs::remove(dir_, ec);
}

std::optional<Tape> TapeDirectory::load(const std::optional<Pending>& pending, const fs::path& path,
                                        Kind kind) const {
  if (pending) return pending->tape;
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  if (fs::is_directory(path, ec)) throw TapeError(path, 0, "this is a directory, not a tape");
  Tape t = read_tape(path);
  if (t.kind != kind) {
    throw TapeError(
        path, 0,
        std::string("this is an ") + kind_name(t.kind) + " tape; expected " + kind_name(kind));
  }
  return t;
}

std::optional<Tape> TapeDirectory::component_file() const {
  return load(component_, component_path(), Kind::component_data);
}
std::optional<Tape> TapeDirectory::edited_file() const {
  return load(edited_, edited_path(), Kind::edited);
}

void TapeDirectory::ensure_directory(const fs::path& for_file) {
  std::error_code ec;
  if (dir_.empty() || fs::is_directory(dir_, ec)) return;  // empty: the current directory
  // create_directories reports a regular file in the way as an error, as it should.
  const bool created = fs::create_directories(dir_, ec);
  if (ec) throw TapeError(for_file, 0, "cannot create the tape directory: " + ec.message());
  if (created) created_directory_ = true;
}

fs::path TapeDirectory::temporary_name(const fs::path& final_path) {
  return fs::path(final_path.string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                  std::to_string(++serial_));
}

void TapeDirectory::stage(std::optional<Pending>& slot, Tape tape, Kind kind,
                          const fs::path& final_path) {
  ensure_directory(final_path);
  tape.kind = kind;
  const fs::path temporary = temporary_name(final_path);
  try {
    write_tape_file(temporary, tape);
  } catch (const TapeError& e) {
    // Name the tape the user knows, not the temporary.
    throw TapeError(final_path, e.record(), e.message());
  }
  if (slot) {
    std::error_code ec;
    fs::remove(slot->temporary, ec);
  }
  slot = Pending{std::move(tape), temporary};
}

void TapeDirectory::stage_component_file(Tape tape) {
  stage(component_, std::move(tape), Kind::component_data, component_path());
}
void TapeDirectory::stage_edited_file(Tape tape) {
  stage(edited_, std::move(tape), Kind::edited, edited_path());
}

std::vector<fs::path> TapeDirectory::temporaries() const {
  std::vector<fs::path> out;
  for (const auto* slot : {&component_, &edited_})
    if (*slot) out.push_back((*slot)->temporary);
  return out;
}

void TapeDirectory::commit() {
  for (auto [slot, final_path] :
       {std::pair{&component_, component_path()}, std::pair{&edited_, edited_path()}}) {
    if (!*slot) continue;
    std::error_code ec;
    fs::rename((*slot)->temporary, final_path, ec);
    if (ec)
      throw TapeError(final_path, 0, "cannot rename the new tape into place: " + ec.message());
    slot->reset();
  }
  committed_ = true;
  // Make the renames durable; failure to sync a directory is not worth failing the job.
  const int fd = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace dynalist::tape
