// TapeDirectory: the lock at the first access, staged writes under temporary names, and the
// commit through pair_commit (a reader sees either the old tapes or the new ones, whole).
#include "tape/tape_directory.hpp"

#include "tape/pair_commit.hpp"

namespace dynalist::tape {

namespace fs = std::filesystem;

namespace {

// Whether the directory holds nothing but its lock file (or nothing).
bool holds_only_lock(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != kLockFileName) return false;
  return !ec;
}

}  // namespace

TapeDirectory::TapeDirectory(fs::path dir, LockOptions lock)
    : dir_(std::move(dir)), lock_options_(std::move(lock)) {}

TapeDirectory::~TapeDirectory() {
  std::error_code ec;
  for (auto* slot : {&component_, &edited_}) {
    if (*slot) fs::remove((*slot)->temporary, ec);
  }
  // A job that created the directory and leaves no tape in it removes it again (its lock file
  // first, while holding it; remove only succeeds on an empty directory).
  const bool remove_directory = created_directory_ && lock_.held() && holds_only_lock(dir_);
  lock_.release(remove_directory);
  if (remove_directory) fs::remove(dir_, ec);
}

void TapeDirectory::mount(const fs::path& for_file, bool writing) {
  if (mounted_) return;
  try {
    // Never acquired twice: closing a second descriptor of the lock file would release it.
    if (!lock_.held()) {
      lock_ = TapeLock::acquire(dir_, lock_options_);
      created_directory_ = created_directory_ || lock_.created_directory();
    }
    if (lock_.held()) detail::recover(dir_);
  } catch (const TapeDirectoryBusy&) {
    throw;
  } catch (const TapeError& e) {
    std::error_code ec;
    // No directory, and none can be made: there is nothing to read; a write says why.
    if (!writing && !fs::exists(dir_, ec)) return;
    throw TapeError(for_file, 0, e.message());  // named by the tape the step wanted
  }
  mounted_ = true;
}

std::optional<Tape> TapeDirectory::load(const std::optional<Pending>& pending, const fs::path& path,
                                        Kind kind) {
  if (pending) return pending->tape;
  mount(path, false);
  std::error_code ec;
  const fs::path file = detail::committed_file(path);
  if (!fs::exists(file, ec)) return std::nullopt;
  if (fs::is_directory(file, ec)) throw TapeError(path, 0, "this is a directory, not a tape");
  Tape t = read_committed_tape(path);
  if (t.kind != kind) {
    throw TapeError(
        path, 0,
        std::string("this is an ") + kind_name(t.kind) + " tape; expected " + kind_name(kind));
  }
  return t;
}

std::optional<Tape> TapeDirectory::component_file() {
  return load(component_, component_path(), Kind::component_data);
}
std::optional<Tape> TapeDirectory::edited_file() {
  return load(edited_, edited_path(), Kind::edited);
}

void TapeDirectory::stage(std::optional<Pending>& slot, Tape tape, Kind kind,
                          const fs::path& final_path) {
  mount(final_path, true);
  tape.kind = kind;
  const fs::path temporary = detail::temporary_for(final_path, ++serial_);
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
  if (created_directory() && lock_.held()) out.push_back(lock_.path());
  return out;
}

void TapeDirectory::commit() {
  std::vector<detail::Rename> renames;
  if (component_) renames.push_back({component_->temporary, component_path()});
  if (edited_) renames.push_back({edited_->temporary, edited_path()});
  detail::commit_renames(dir_, renames, [this] {
    component_.reset();
    edited_.reset();
  });
  committed_ = true;
}

Tape read_committed_tape(const fs::path& path) {
  for (int attempt = 0;; ++attempt) {
    const fs::path file = detail::committed_file(path);
    if (file == path) return read_tape(path);
    try {
      return read_tape(file);
    } catch (const TapeError& e) {
      std::error_code ec;
      // Renamed into place between the look at the record and the open: look again.
      if (attempt < 3 && !fs::exists(file, ec)) continue;
      throw TapeError(path, e.record(), e.message());
    }
  }
}

}  // namespace dynalist::tape
