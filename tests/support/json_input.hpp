#pragma once
// Tests of the readers of JSON input files that name RM1's blade file (case files, study files): each
// input written into its own fresh directory beside blade.json and read for its InputError, and edits of
// an input by JSON pointer.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "input_files.hpp"

namespace hydrobem::test {

inline constexpr double rpm_to_rad_s = 2.0 * 3.14159265358979323846 / 60.0;

struct JsonInput {
  std::string area, file;                              // temporary area and file name: "study", "study.json"
  std::function<void(const std::string&)> read_file;  // the reader under test

  // A fresh directory holding blade.json (RM1, polars by absolute path; hub 20 m deep in 50 m of water).
  std::filesystem::path dir(const std::string& name) const {
    const std::filesystem::path d = fresh_dir(area, name);
    write_text(d / "blade.json", shipped_blade_json("rm1.json").dump(2));
    return d;
  }
  Outcome read(const std::filesystem::path& p) const {
    return capture([&] { read_file(p.string()); });
  }
  // Writes j as `file` in d and reads it.
  std::pair<std::filesystem::path, Outcome> load_in(const std::filesystem::path& d, const nlohmann::json& j) const {
    const std::filesystem::path p = d / file;
    write_text(p, j.dump(2));
    return {p, read(p)};
  }
  std::pair<std::filesystem::path, Outcome> load(const std::string& name, const nlohmann::json& j) const {
    return load_in(dir(name), j);
  }
};

// j with one value set, or one member removed, by JSON pointer.
inline nlohmann::json with(nlohmann::json j, const std::string& pointer, const nlohmann::json& value) {
  j[nlohmann::json::json_pointer(pointer)] = value;
  return j;
}
inline nlohmann::json without(nlohmann::json j, const std::string& pointer) {
  const nlohmann::json::json_pointer p(pointer);
  j[p.parent_pointer()].erase(p.back());
  return j;
}

}  // namespace hydrobem::test
