#include "hydrobem/io/file_access.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <fstream>

#include "hydrobem/core/error.hpp"

namespace hydrobem::io {

namespace fs = std::filesystem;

std::string refusal(const fs::path& path, std::error_code ec) {
  std::string why = ec.message();
  if (!why.empty()) why[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(why[0])));
  if (ec == std::errc::filename_too_long) {
    std::size_t longest = 0;
    for (const auto& part : path) longest = std::max(longest, part.native().size());
    const std::string limits = "the system allows " + std::to_string(NAME_MAX) + " a name, " + std::to_string(PATH_MAX - 1) + " a path";
    why += longest > NAME_MAX ? " (a name in the path is " + std::to_string(longest) + " bytes; " + limits + ")"
                              : " (the path is " + std::to_string(path.native().size()) + " bytes; " + limits + ")";
  }
  return why;
}

std::optional<std::string> name_too_long(const fs::path& path) {
  std::size_t longest = 0;
  for (const auto& part : path) longest = std::max(longest, part.native().size());
  if (longest <= NAME_MAX && path.native().size() < PATH_MAX) return std::nullopt;
  return refusal(path, std::make_error_code(std::errc::filename_too_long));
}

std::optional<std::string> unreadable(const fs::path& file, const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) {
    // Not found is the common case; any other refusal (a name too long, no permission) says why.
    if (!ec || ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory) return "no such " + what + " '" + file.string() + "'";
    return "cannot open the " + what + " '" + file.string() + "': " + refusal(file, ec);
  }
  if (fs::is_directory(st)) return "the " + what + " '" + file.string() + "' is a directory";
  if (!fs::is_regular_file(st)) return "the " + what + " '" + file.string() + "' is not a regular file";
  errno = 0;
  if (!std::ifstream(file)) {
    const int err = errno;
    return "cannot open the " + what + " '" + file.string() + "'" +
           (err != 0 ? ": " + refusal(file, std::error_code(err, std::generic_category())) : std::string());
  }
  return std::nullopt;
}

void create_output_directory(const fs::path& dir, const std::string& option) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("command line", option, "cannot create the directory '" + dir.string() + "': " + refusal(dir, ec));
}

}  // namespace hydrobem::io
