#include "hydrobem/io/json_object.hpp"

#include <algorithm>
#include <cmath>

#include "hydrobem/io/text.hpp"

namespace hydrobem::io {

using nlohmann::json;

std::string pointer_join(const std::string& base, const std::string& key) {
  std::string k;
  for (char c : key) {  // RFC 6901 escapes
    if (c == '~') k += "~0";
    else if (c == '/') k += "~1";
    else k += c;
  }
  return base + "/" + k;
}

namespace {
std::string type_name(const json& j) { return j.type_name(); }
}  // namespace

JsonObject::JsonObject(const json& j, std::string pointer, Problems& problems)
    : pointer_(std::move(pointer)), problems_(problems) {
  if (!j.is_object()) {
    problems_.add(pointer_.empty() ? "/" : pointer_, "must be an object (got " + type_name(j) + ")");
    return;
  }
  json_ = &j;
}

const json* JsonObject::member(const std::string& key, bool required) {
  if (!json_) return nullptr;
  known_.insert(key);
  const auto it = json_->find(key);
  if (it == json_->end()) {
    if (required) problems_.add(at(key), "is required");
    return nullptr;
  }
  return &*it;
}

std::string json_excerpt(const json& j) {
  constexpr std::size_t members = 8, length = 200;
  if (!(j.is_array() || j.is_object()) || j.size() <= members) return message_excerpt(j.dump(), length);
  std::string s = j.is_array() ? "[" : "{";
  std::size_t k = 0;
  for (auto it = j.begin(); k < members; ++it, ++k) {
    if (k) s += ',';
    if (j.is_object()) s += json(it.key()).dump() + ':';
    s += it->dump();
  }
  s += ", ... (" + std::to_string(j.size() - members) + (j.is_array() ? " more elements)]" : " more members)}");
  return message_excerpt(s, length);
}

std::optional<double> json_number(const json& j, const std::string& where, Problems& problems) {
  if (!j.is_number()) {
    problems.add(where, "must be a number (got " + type_name(j) + ")");
    return std::nullopt;
  }
  const double v = j.get<double>();
  if (!std::isfinite(v)) {
    problems.add(where, "must be finite");
    return std::nullopt;
  }
  return v;
}

std::optional<double> JsonObject::number(const std::string& key, bool required) {
  const json* m = member(key, required);
  return m ? json_number(*m, at(key), problems_) : std::nullopt;
}

std::optional<int> JsonObject::integer(const std::string& key, bool required) {
  const json* m = member(key, required);
  if (!m) return std::nullopt;
  if (!m->is_number_integer()) {
    problems_.add(at(key), "must be an integer (got " + (m->is_number() ? json_excerpt(*m) : type_name(*m)) + ")");
    return std::nullopt;
  }
  const auto v = m->get<long long>();
  if (v < -1000000000LL || v > 1000000000LL) {
    problems_.add(at(key), "is out of range (got " + json_excerpt(*m) + ")");
    return std::nullopt;
  }
  return static_cast<int>(v);
}

std::optional<std::string> JsonObject::string(const std::string& key, bool required) {
  const json* m = member(key, required);
  if (!m) return std::nullopt;
  if (!m->is_string()) {
    problems_.add(at(key), "must be a string (got " + type_name(*m) + ")");
    return std::nullopt;
  }
  return m->get<std::string>();
}

std::optional<bool> JsonObject::boolean(const std::string& key, bool required) {
  const json* m = member(key, required);
  if (!m) return std::nullopt;
  if (!m->is_boolean()) {
    problems_.add(at(key), "must be true or false (got " + type_name(*m) + ")");
    return std::nullopt;
  }
  return m->get<bool>();
}

void JsonObject::reject_unknown() {
  if (!json_) return;
  for (auto it = json_->begin(); it != json_->end(); ++it)
    if (!known_.count(it.key()))
      problems_.add(at(it.key()), "unknown key (allowed: " + [&] {
        std::string s;
        for (const auto& k : known_) s += (s.empty() ? "" : ", ") + k;
        return s;
      }() + ")");
}

json parse_json_file(const std::string& path) {
  const std::string text = read_text_file(path);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // Byte offset → line:column for the message.
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') { ++line; col = 1; }
      else ++col;
    }
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    throw InputError(path, "line " + std::to_string(line) + ", column " + std::to_string(col),
                     "invalid JSON: " + (pos == std::string::npos ? what : what.substr(pos)));
  } catch (const json::exception& e) {  // e.g. a number beyond the range of a double: no position given
    std::string what = e.what();
    const auto pos = what.find("] ");
    what = pos == std::string::npos ? what : what.substr(pos + 2);
    std::string where;
    const auto q0 = what.find('\''), q1 = what.rfind('\'');
    if (q0 != std::string::npos && q1 > q0) {  // locate the quoted token in the text
      const auto at = text.find(what.substr(q0 + 1, q1 - q0 - 1));
      if (at != std::string::npos) where = "line " + std::to_string(1 + std::count(text.begin(), text.begin() + at, '\n'));
    }
    throw InputError(path, where, "invalid JSON: " + what);
  }
}

}  // namespace hydrobem::io
