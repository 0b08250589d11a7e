// The checks of file_checks.hpp: std::filesystem for what is there, access(2) for the rights.
#include "io/file_checks.hpp"

#include <unistd.h>

#include <system_error>

#include "io/checked_file.hpp"

namespace dynalist::io {

namespace fs = std::filesystem;

std::string why_unreadable(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) return "it does not exist";
  if (fs::is_directory(st)) return "it is a directory";
  if (::access(path.c_str(), R_OK) != 0) return "permission denied";
  return {};
}

std::string why_unwritable(const fs::path& path) {
  if (is_standard_output(path)) return {};
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "it is a directory";
  if (fs::exists(path, ec)) return ::access(path.c_str(), W_OK) == 0 ? "" : "permission denied";
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  if (fs::exists(parent, ec) && !fs::is_directory(parent, ec))
    return parent.string() + " is not a directory";
  if (!fs::is_directory(parent, ec)) return "the directory " + parent.string() + " does not exist";
  if (::access(parent.c_str(), W_OK) != 0)
    return "the directory " + parent.string() + " is not writable";
  return {};
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::is_regular_file(a, ec) && fs::equivalent(a, b, ec) && !ec;
}

}  // namespace dynalist::io
