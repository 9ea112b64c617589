#include "hydrobem/core/error.hpp"

#include <cstdio>
#include <map>

namespace hydrobem {

namespace {
std::vector<Problem> with_file(const std::string& file, std::vector<Problem> problems) {
  for (auto& p : problems)
    if (p.file.empty()) p.file = file;
  return problems;
}

// The cut nearest `at` that does not split a UTF-8 character, moving towards `step`'s direction.
std::size_t char_boundary(const std::string& s, std::size_t at, int step) {
  while (at > 0 && at < s.size() && (static_cast<unsigned char>(s[at]) & 0xC0) == 0x80) at += step;
  return at;
}

std::string render(const std::vector<Problem>& problems) {
  std::string text;
  for (const auto& p : problems) {
    if (!text.empty()) text += '\n';
    text += p.file;
    if (!p.where.empty()) text += ": " + p.where;
    text += ": " + p.message;
  }
  return text;
}
}  // namespace

std::vector<Problem> reported_of(const std::vector<Problem>& problems) {
  std::map<std::string, std::size_t> total, shown;
  for (const auto& p : problems) ++total[p.file];
  std::vector<Problem> out;
  for (const auto& p : problems) {
    const std::size_t k = ++shown[p.file];
    if (k <= max_reported_problems) out.push_back({message_excerpt(p.where, max_quoted_length), message_excerpt(p.message), p.file});
    else if (k == max_reported_problems + 1)
      out.push_back({"", "... and " + std::to_string(total[p.file] - max_reported_problems) + " more problems (the first " +
                             std::to_string(max_reported_problems) + " are shown)",
                     p.file});
  }
  return out;
}

InputError::InputError(std::string file, std::vector<Problem> problems)
    : std::runtime_error(render(reported_of(with_file(file, problems)))), file_(file), problems_(with_file(file, std::move(problems))) {}

std::vector<Problem> InputError::reported() const { return reported_of(problems_); }

std::string message_excerpt(const std::string& text, std::size_t max) {
  if (text.size() <= max) return text;
  // The head keeps the value's start (and the rule, when it comes first), the tail the rule after a value.
  const std::size_t head = char_boundary(text, max * 2 / 3, -1), tail = char_boundary(text, text.size() - max / 3, 1);
  return text.substr(0, head) + " ... (" + std::to_string(tail - head) + " more characters) ... " + text.substr(tail);
}

std::string message_number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.10g", v);
  return s;
}

}  // namespace hydrobem
