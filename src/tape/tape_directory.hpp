// A job's view of its tape directory: the component data file and the edited component
// data file, with all-or-nothing replacement. Writes go to temporary files in the same
// directory at once (so a full disk is reported at the step that wrote), reads see the
// job's own pending writes, and commit() renames them into place only when the whole job
// succeeded. Without commit(), the destructor removes the temporaries and every tape that
// existed before the job is left byte for byte as it was.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "tape/tape_file.hpp"

namespace dynalist::tape {

inline constexpr const char* kComponentFileName = "component-data.tape";
inline constexpr const char* kEditedFileName = "edited-component-data.tape";

class TapeDirectory {
 public:
  // The directory is created if missing, at the first staged write.
  explicit TapeDirectory(std::filesystem::path dir);
  ~TapeDirectory();
  TapeDirectory(const TapeDirectory&) = delete;
  TapeDirectory& operator=(const TapeDirectory&) = delete;

  const std::filesystem::path& directory() const { return dir_; }
  std::filesystem::path component_path() const { return dir_ / kComponentFileName; }
  std::filesystem::path edited_path() const { return dir_ / kEditedFileName; }

  // The pending tape if this job staged one, else the one on disk, else nullopt.
  // Throws TapeError if the file on disk is damaged or of the other kind.
  std::optional<Tape> component_file() const;
  std::optional<Tape> edited_file() const;

  // Writes the tape under a temporary name now (TapeError on failure; an earlier pending
  // tape of the same kind stays pending then). The tape's kind is set to match the slot.
  void stage_component_file(Tape tape);
  void stage_edited_file(Tape tape);

  // Renames every pending tape into place and syncs the directory. Throws TapeError if a
  // rename fails (the edited file is renamed last, so a failure leaves at worst a new
  // component data file next to the old edited one).
  void commit();

  bool has_pending() const { return component_.has_value() || edited_.has_value(); }
  // The temporary files of the pending tapes, and whether this job created the directory:
  // what a process that must stop at once (the CPU time limit, cli/time_limit.hpp) removes
  // itself, since the destructor will not run.
  std::vector<std::filesystem::path> temporaries() const;
  bool created_directory() const { return created_directory_ && !committed_; }

 private:
  struct Pending {
    Tape tape;
    std::filesystem::path temporary;
  };
  std::optional<Tape> load(const std::optional<Pending>& pending, const std::filesystem::path& path,
                           Kind kind) const;
  void stage(std::optional<Pending>& slot, Tape tape, Kind kind,
             const std::filesystem::path& final_path);
  void ensure_directory(const std::filesystem::path& for_file);
  std::filesystem::path temporary_name(const std::filesystem::path& final_path);

  std::filesystem::path dir_;
  std::optional<Pending> component_;
  std::optional<Pending> edited_;
  bool created_directory_ = false;
  bool committed_ = false;
  unsigned serial_ = 0;
};

}  // namespace dynalist::tape
