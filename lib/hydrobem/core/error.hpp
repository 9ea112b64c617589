#pragma once
// Errors that reach the user. Only io and validate() throw InputError; the CLI maps it to exit code 2.
#include <stdexcept>
#include <string>
#include <vector>

namespace hydrobem {

// One violated rule: where (JSON pointer or line) and what; `file` when it lies in another file than
// the error's own (a polar named by a blade file).
struct Problem {
  std::string where{};    // e.g. "/stations/3/chord_m" or "line 42"
  std::string message{};  // e.g. "must be > 0 (got -1.2)"
  std::string file{};     // empty: the InputError's file
};

// Every problem found in one input, collected before reporting (style.md, "Errors").
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::vector<Problem> problems);
  InputError(std::string file, std::string where, std::string message)
      : InputError(std::move(file), {Problem{std::move(where), std::move(message), {}}}) {}

  const std::string& file() const { return file_; }
  const std::vector<Problem>& problems() const { return problems_; }  // each with its file set
  // The problems as reported (what() and the CLI): the first max_reported_problems of each file, then one
  // line counting the rest, each message shortened by message_excerpt.
  std::vector<Problem> reported() const;

 private:
  std::string file_;
  std::vector<Problem> problems_;
};

// A valid input the model cannot follow (a physics limit met during a run, e.g. a free rotor too light for
// its time step): `where` is the input's pointer to change. The CLI names its file and exits with code 2.
class ModelLimit : public std::runtime_error {
 public:
  ModelLimit(std::string where, const std::string& message) : std::runtime_error(message), where_(std::move(where)) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

// Collects problems while parsing or validating; throws once at the end.
class Problems {
 public:
  void add(std::string where, std::string message) {
    list_.push_back({std::move(where), std::move(message), {}});
  }
  // Another file's problems (each keeps its own file name).
  void append(const class InputError& e);
  void append(const std::vector<Problem>& more) { list_.insert(list_.end(), more.begin(), more.end()); }
  bool empty() const { return list_.empty(); }
  const std::vector<Problem>& list() const { return list_; }
  void throw_if_any(const std::string& file) const {
    if (!list_.empty()) throw InputError(file, list_);
  }

 private:
  std::vector<Problem> list_;
};

inline void Problems::append(const InputError& e) { append(e.problems()); }

// A value as the messages quote it: up to 10 significant digits ("got 1e+308").
std::string message_number(double v);

// Reports stay readable whatever the input: a 10^5-row table with bad rows printed 99 900 lines, a 10^5-element
// array one 1 MB line (issue 18).
// A quoted input (a pointer, a key, a table header, a JSON value) is cut at max_quoted_length.
inline constexpr std::size_t max_reported_problems = 20, max_message_length = 600, max_quoted_length = 200;

// text, or its head and tail around "... (N more characters) ..." when longer than `max` bytes (cut between
// UTF-8 characters).
std::string message_excerpt(const std::string& text, std::size_t max = max_message_length);

}  // namespace hydrobem
