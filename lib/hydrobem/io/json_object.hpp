#pragma once
// Strict reading of one JSON object: typed fields by name, every problem collected with its JSON
// pointer, keys that were never asked for reported as unknown (typos must not pass silently).
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "hydrobem/core/error.hpp"

namespace hydrobem::io {

std::string pointer_join(const std::string& base, const std::string& key);

class JsonObject {
 public:
  // Reports a problem (and holds nothing) when j is not an object.
  JsonObject(const nlohmann::json& j, std::string pointer, Problems& problems);

  std::optional<double> number(const std::string& key, bool required);
  std::optional<int> integer(const std::string& key, bool required);
  std::optional<std::string> string(const std::string& key, bool required);
  std::optional<bool> boolean(const std::string& key, bool required);
  // The raw member (marked as known); nullptr when absent (reported if required).
  const nlohmann::json* member(const std::string& key, bool required);
  // Reports every key that no accessor asked for.
  void reject_unknown();

  const std::string& pointer() const { return pointer_; }
  std::string at(const std::string& key) const { return pointer_join(pointer_, key); }
  bool valid() const { return json_ != nullptr; }
  Problems& problems() { return problems_; }

 private:
  const nlohmann::json* json_ = nullptr;
  std::string pointer_;
  Problems& problems_;
  std::set<std::string> known_;
};

// A JSON value as a message quotes it: an array or object beyond 8 members shows its first 8 and counts the
// rest ("[1,2,3,4,5,6,7,8, ... (99992 more elements)]"), and the text is cut to 200 characters.
std::string json_excerpt(const nlohmann::json& j);

// A finite number at j, or a problem at `where`.
std::optional<double> json_number(const nlohmann::json& j, const std::string& where, Problems& problems);

// Parses text as JSON; a syntax error becomes an InputError naming the file, line and column.
nlohmann::json parse_json_file(const std::string& path);

}  // namespace hydrobem::io
