#include "hydrobem/io/text.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "hydrobem/core/error.hpp"
#include "hydrobem/io/file_access.hpp"

namespace hydrobem::io {

std::string read_text_file(const std::string& path) {
  // A device never ends (/dev/zero read until memory ran out) and a directory reads as empty text: refuse
  // both; a pipe (a shell's <(...)) is read, up to the size no input of hydrobem's comes near.
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(st)) throw InputError(path, "", "is a directory, not a file");
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st) && !std::filesystem::is_fifo(st))
    throw InputError(path, "", "is not a regular file (a device or a socket): inputs are files or pipes");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;  // the system's reason, e.g. a name over 255 bytes
    throw InputError(path, "", "cannot open file" + (err != 0 ? ": " + refusal(path, std::error_code(err, std::generic_category())) : std::string()));
  }
  std::string text;
  std::vector<char> chunk(1 << 20);
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_input_bytes)
      throw InputError(path, "", "is larger than " + std::to_string(max_input_bytes >> 20) +
                                     " MiB: no input hydrobem reads comes near that (the wrong file?)");
  }
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 byte-order mark
  return text;
}

std::vector<std::string_view> fields(std::string_view line, char separator) {
  std::vector<std::string_view> out;
  const auto trim = [](std::string_view f) {
    while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
    while (!f.empty() && (f.back() == ' ' || f.back() == '\t' || f.back() == '\r')) f.remove_suffix(1);
    return f;
  };
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i)
    if (i == line.size() || line[i] == separator) {
      out.push_back(trim(line.substr(start, i - start)));
      start = i + 1;
    }
  return out;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string cur;
  for (char c : text) {
    if (c == '\n') {
      if (!cur.empty() && cur.back() == '\r') cur.pop_back();
      lines.push_back(std::move(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) lines.push_back(std::move(cur));
  return lines;
}

std::vector<std::string_view> tokens(std::string_view line, std::string_view sep) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && sep.find(line[i]) != std::string_view::npos) ++i;
    std::size_t j = i;
    while (j < line.size() && sep.find(line[j]) == std::string_view::npos) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

std::optional<double> parse_number(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::size_t first_content_line(const std::vector<std::string>& lines) {
  std::size_t head = 0;
  while (head < lines.size() && tokens(lines[head]).empty()) ++head;
  return head;
}

}  // namespace hydrobem::io
