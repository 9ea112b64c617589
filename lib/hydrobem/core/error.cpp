#include "hydrobem/core/error.hpp"

#include <cstdio>

namespace hydrobem {

namespace {
std::vector<Problem> with_file(const std::string& file, std::vector<Problem> problems) {
  for (auto& p : problems)
    if (p.file.empty()) p.file = file;
  return problems;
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

InputError::InputError(std::string file, std::vector<Problem> problems)
    : std::runtime_error(render(with_file(file, problems))), file_(file), problems_(with_file(file, std::move(problems))) {}

std::string message_number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.10g", v);
  return s;
}

}  // namespace hydrobem
