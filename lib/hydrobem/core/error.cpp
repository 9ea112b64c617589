#include "hydrobem/core/error.hpp"

namespace hydrobem {

namespace {
std::string render(const std::string& file, const std::vector<Problem>& problems) {
  std::string text;
  for (const auto& p : problems) {
    if (!text.empty()) text += '\n';
    text += file;
    if (!p.where.empty()) text += ": " + p.where;
    text += ": " + p.message;
  }
  return text;
}
}  // namespace

InputError::InputError(std::string file, std::vector<Problem> problems)
    : std::runtime_error(render(file, problems)), file_(std::move(file)), problems_(std::move(problems)) {}

}  // namespace hydrobem
