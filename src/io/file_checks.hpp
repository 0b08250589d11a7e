// Why a command could not read or write a file, found before it does any work (so that a
// sweep or a job does not run to the end and then fail on its output). Each answer is the
// reason as a user reads it after "cannot read the file: " or "cannot write the file: ", or
// empty when the file looks usable.
#pragma once

#include <filesystem>
#include <string>

namespace dynalist::io {

// "it does not exist", "it is a directory", "permission denied".
std::string why_unreadable(const std::filesystem::path& path);

// "it is a directory", "permission denied", "the directory D does not exist", "D is not a
// directory", "the directory D is not writable". Standard output ("-") and /dev/null are fine.
std::string why_unwritable(const std::filesystem::path& path);

// Whether two paths name one existing regular file (an output that would overwrite an input).
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace dynalist::io
