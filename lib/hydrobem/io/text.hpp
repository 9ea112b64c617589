#pragma once
// Plain-text helpers for the legacy readers: whole-file reading, tokenising, strict numbers.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hydrobem::io {

// The file's bytes (without a UTF-8 byte-order mark); InputError (naming the file) if it cannot be opened,
// is a directory or a device, or holds more than max_input_bytes.
inline constexpr std::size_t max_input_bytes = std::size_t{512} << 20;
std::string read_text_file(const std::string& path);

std::vector<std::string> split_lines(const std::string& text);
// The index of the first line with a token (a table's header), lines.size() when every line is blank.
std::size_t first_content_line(const std::vector<std::string>& lines);
std::vector<std::string_view> tokens(std::string_view line, std::string_view separators = " \t\r,");

// Separated fields, empty ones kept, blanks around each trimmed (CSV without quoting).
std::vector<std::string_view> fields(std::string_view line, char separator = ',');

// A finite number spelled exactly by the token (no trailing characters), else nullopt.
std::optional<double> parse_number(std::string_view token);

std::string lower(std::string_view s);

}  // namespace hydrobem::io
