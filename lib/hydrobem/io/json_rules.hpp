#pragma once
// Rules the JSON input files share (the simulate case file, the optimize study file): allowed intervals
// whose violation names the bound, names from a fixed set listed in full, and files named by a file
// (resolved by the caller, their own problems kept under their own names).
#include <array>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "hydrobem/core/error.hpp"
#include "hydrobem/io/file_access.hpp"
#include "hydrobem/io/json_object.hpp"

namespace hydrobem::io {

inline constexpr double unbounded = std::numeric_limits<double>::infinity();

// An allowed interval; a violation names the bound it breaks: "must be > 0 (got -1.2)".
struct Range {
  double lo = -unbounded, hi = unbounded;
  bool lo_open = false, hi_open = false;
};
inline constexpr Range positive{0.0, unbounded, true};
inline constexpr Range non_negative{0.0, unbounded, false};

inline std::optional<std::string> range_problem(double v, const Range& r) {
  const std::string got = " (got " + message_number(v) + ")";
  if (r.lo_open ? !(v > r.lo) : !(v >= r.lo)) return (r.lo_open ? "must be > " : "must be >= ") + message_number(r.lo) + got;
  if (r.hi_open ? !(v < r.hi) : !(v <= r.hi)) return (r.hi_open ? "must be < " : "must be <= ") + message_number(r.hi) + got;
  return std::nullopt;
}

// A value checked against r at `where`; nullopt (reported, with `note` after the rule) when outside.
inline std::optional<double> in_range(std::optional<double> v, const Range& r, const std::string& where, Problems& p,
                                      const std::string& note = "") {
  if (!v) return v;
  if (const auto why = range_problem(*v, r)) {
    p.add(where, *why + note);
    return std::nullopt;
  }
  return v;
}

// [a, b]: exactly two finite numbers; nullopt (reported as "must be <form>") otherwise.
inline std::optional<std::array<double, 2>> read_pair(const nlohmann::json& j, const std::string& where, const std::string& form,
                                                      Problems& p) {
  if (!j.is_array() || j.size() != 2) {
    p.add(where, "must be " + form + " (got " + json_excerpt(j) + ")");
    return std::nullopt;
  }
  const auto a = json_number(j[0], where + "/0", p), b = json_number(j[1], where + "/1", p);
  if (!a || !b) return std::nullopt;
  return std::array{*a, *b};
}

inline std::optional<double> ranged(JsonObject& o, const char* key, bool required, const Range& r) {
  return in_range(o.number(key, required), r, o.at(key), o.problems());
}

inline std::optional<int> ranged_integer(JsonObject& o, const char* key, const Range& r, bool required = false,
                                         const std::string& note = "") {
  const auto v = o.integer(key, required);
  return v && in_range(*v, r, o.at(key), o.problems(), note) ? v : std::nullopt;
}

// One of a fixed set of names; the message lists them all. `note` explains a refusal further.
template <class T>
using Names = std::initializer_list<std::pair<const char*, T>>;

template <class T>
std::optional<T> match(const std::string& s, Names<T> names, const std::string& where, Problems& p, const std::string& note = "") {
  std::string allowed;
  for (std::size_t i = 0; const auto& [name, value] : names) {
    if (s == name) return value;
    allowed += std::string(i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + "\"" + name + "\"";
    ++i;
  }
  p.add(where, "must be " + allowed + " (got \"" + message_excerpt(s, max_quoted_length) + "\")" + note);
  return std::nullopt;
}

template <class T>
std::optional<T> choice(JsonObject& o, const char* key, bool required, Names<T> names) {
  const auto s = o.string(key, required);
  return s ? match(*s, names, o.at(key), o.problems()) : std::nullopt;
}

// Reads a file an input names: a missing or unopenable one (a name the system refuses included) is
// reported at `where`, its own problems keep its name.
template <class Read>
auto referenced(const std::filesystem::path& file, const std::string& where, const char* what, Problems& p, Read&& read)
    -> std::optional<decltype(read(std::string()))> {
  if (const auto why = unreadable(file, what)) p.add(where, *why);
  else
    try {
      return read(file.string());
    } catch (const InputError& e) {
      p.append(e);
    }
  return std::nullopt;
}

}  // namespace hydrobem::io
