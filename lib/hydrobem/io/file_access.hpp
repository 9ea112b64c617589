#pragma once
// Paths the system refuses (a name over 255 bytes, a missing directory, no permission), said as the
// messages say them: which file, why, and the system's limit where one was broken. Never throws
// std::filesystem_error: every refusal is a bad input naming the file and the input that gave it.
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

namespace hydrobem::io {

// Why the system refused `path` (ec from the failed call), e.g. "file name too long (a name in the path is
// 300 bytes; the system allows 255 a name, 4095 a path)".
std::string refusal(const std::filesystem::path& path, std::error_code ec);

// "file name too long (...)" as refusal() says it, when a name in `path` or the path itself is longer
// than the system allows; nullopt otherwise. For outputs, whose temporary has a name of its own.
std::optional<std::string> name_too_long(const std::filesystem::path& path);

// Why the file an input names cannot be read, or nullopt when it is a regular file that opens:
// "no such polar file 'x.csv'", "cannot open the polar file 'x.csv': file name too long (...)".
std::optional<std::string> unreadable(const std::filesystem::path& file, const std::string& what);

// Creates `dir` (and its parents) for output files; a refusal is an InputError naming `option` on the
// command line (the option whose path it derives from).
void create_output_directory(const std::filesystem::path& dir, const std::string& option);

}  // namespace hydrobem::io
