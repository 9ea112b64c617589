#include "hydrobem/io/json_object.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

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
  constexpr std::size_t members = 8, length = max_quoted_length;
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

namespace {

std::string line_at(const std::string& text, std::size_t pos) {
  return "line " + std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

// Keys repeated within one object of (valid) JSON text, each at its pointer with both lines: nlohmann keeps
// the last silently, so a typo's duplicate would pass. A scan of the text, which the parser does not expose.
std::vector<Problem> duplicate_keys(const std::string& text) {
  struct Frame {
    bool object = false;
    std::map<std::string, std::size_t> lines;  // key → its line
    std::string segment;                       // the current key, or the current index of an array
    std::size_t index = 0;
  };
  std::vector<Frame> stack;
  std::vector<Problem> found;
  bool expect_key = false;
  std::size_t line = 1;
  const auto pointer = [&](const std::string& key) {
    std::string p;
    for (std::size_t k = 0; k + 1 < stack.size(); ++k)
      p = stack[k].object ? pointer_join(p, stack[k].segment) : p + "/" + std::to_string(stack[k].index);
    return pointer_join(p, key);
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    else if (c == '{' || c == '[') {
      stack.push_back({c == '{', {}, {}, 0});
      expect_key = c == '{';
    } else if ((c == '}' || c == ']') && !stack.empty()) stack.pop_back();
    else if (c == ',' && !stack.empty()) {
      if (stack.back().object) expect_key = true;
      else ++stack.back().index;
    } else if (c == '"') {
      std::size_t j = i + 1;
      while (j < text.size() && text[j] != '"') j += text[j] == '\\' ? 2 : 1;
      if (expect_key && !stack.empty() && stack.back().object) {
        const std::string key = json::parse(text.substr(i, j - i + 1)).get<std::string>();  // escapes decoded
        Frame& f = stack.back();
        if (const auto it = f.lines.find(key); it != f.lines.end())
          found.push_back({pointer(key), "duplicate key '" + message_excerpt(key, max_quoted_length) + "' on line " + std::to_string(line) +
                                             " (also on line " + std::to_string(it->second) + "): a key may appear once in an object",
                           {}});
        else f.lines.emplace(key, line);
        f.segment = key;
        expect_key = false;
      }
      i = j;
    }
  }
  return found;
}

}  // namespace

json parse_json_file(const std::string& path) {
  const std::string text = read_text_file(path);
  // nlohmann ends its input at a NUL byte, so a NUL and whatever follows it would pass unread.
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw InputError(path, line_at(text, nul), "a NUL byte (JSON text holds none: a binary file, or one padded or cut short)");
  try {
    json j = json::parse(text);
    if (auto repeated = duplicate_keys(text); !repeated.empty()) throw InputError(path, std::move(repeated));
    return j;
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
      if (at != std::string::npos) where = line_at(text, at);
    }
    throw InputError(path, where, "invalid JSON: " + what);
  }
}

}  // namespace hydrobem::io
