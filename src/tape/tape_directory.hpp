// A job's view of its tape directory: the component data file and the edited component
// data file, mounted by one job at a time and replaced all or nothing. The job locks the
// directory at its first tape access (tape_lock.hpp) and holds it until it is destroyed.
// Writes go to temporary files in the same directory at once (so a full disk is reported at
// the step that wrote), reads see the job's own pending writes, and commit() puts them in
// place as one step (pair_commit.hpp) only when the whole job succeeded. Without commit(),
// the destructor removes the temporaries and every tape that existed before the job is left
// byte for byte as it was.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "tape/tape_file.hpp"
#include "tape/tape_lock.hpp"

namespace dynalist::tape {

inline constexpr const char* kComponentFileName = "component-data.tape";
inline constexpr const char* kEditedFileName = "edited-component-data.tape";

class TapeDirectory {
 public:
  // Nothing is touched yet: the directory is created if missing, and locked, at the first
  // tape access.
  explicit TapeDirectory(std::filesystem::path dir, LockOptions lock = {});
  ~TapeDirectory();
  TapeDirectory(const TapeDirectory&) = delete;
  TapeDirectory& operator=(const TapeDirectory&) = delete;

  const std::filesystem::path& directory() const { return dir_; }
  std::filesystem::path component_path() const { return dir_ / kComponentFileName; }
  std::filesystem::path edited_path() const { return dir_ / kEditedFileName; }

  // The pending tape if this job staged one, else the one on disk, else nullopt.
  // Throws TapeError if the file on disk is damaged or of the other kind, and
  // TapeDirectoryBusy if the directory is in use and the job must not wait.
  std::optional<Tape> component_file();
  std::optional<Tape> edited_file();

  // Writes the tape under a temporary name now (TapeError on failure; an earlier pending
  // tape of the same kind stays pending then). The tape's kind is set to match the slot.
  void stage_component_file(Tape tape);
  void stage_edited_file(Tape tape);

  // Puts every pending tape in place, both as one step, and syncs the directory. Throws
  // TapeError if that fails; the tapes before the job stand then, unless the message says
  // the new ones were committed (a rename failing after the commit record was in place).
  void commit();

  bool has_pending() const { return component_.has_value() || edited_.has_value(); }
  // The files a process that must stop at once (the CPU time limit, cli/time_limit.hpp)
  // removes itself, since the destructor will not run: the pending tapes' temporaries, and the
  // lock file of a directory this job created (created_directory(), removed after them).
  std::vector<std::filesystem::path> temporaries() const;
  bool created_directory() const { return created_directory_ && !committed_; }

 private:
  struct Pending {
    Tape tape;
    std::filesystem::path temporary;
  };
  std::optional<Tape> load(const std::optional<Pending>& pending, const std::filesystem::path& path,
                           Kind kind);
  void stage(std::optional<Pending>& slot, Tape tape, Kind kind,
             const std::filesystem::path& final_path);
  // The first tape access: create and lock the directory, finish what a killed job left.
  void mount(const std::filesystem::path& for_file, bool writing);

  std::filesystem::path dir_;
  LockOptions lock_options_;
  TapeLock lock_;
  bool mounted_ = false;
  std::optional<Pending> component_;
  std::optional<Pending> edited_;
  bool created_directory_ = false;
  bool committed_ = false;
  unsigned serial_ = 0;
};

// What a tape directory holds under this file name, for a reader that takes no lock
// (`tape dump`): the tape itself, or the one a commit under way (or cut short by a crash) has
// already committed in its place. A whole tape either way. Throws TapeError as read_tape.
Tape read_committed_tape(const std::filesystem::path& path);

}  // namespace dynalist::tape
