// The project's JSON polar: {"schema_version": 1, "name", "source", "tables": [{"re", "alpha_deg", "cl",
// "cd", "cm"?, "cp_min"?}]}, and an optional "xfoil" object (how XFoil computed it; not read).
#include <cmath>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/json_object.hpp"
#include "hydrobem/io/polar_readers.hpp"

namespace hydrobem::io::detail {

using nlohmann::json;

namespace {

// `nullable`: null entries mean "unavailable" (NaN), as in cm and cp_min beyond the data.
std::vector<double> number_array(JsonObject& obj, const std::string& key, bool required, double scale,
                                 bool nullable = false) {
  std::vector<double> out;
  const json* m = obj.member(key, required);
  if (!m) return out;
  if (!m->is_array()) {
    obj.problems().add(obj.at(key), "must be an array of numbers");
    return out;
  }
  out.reserve(m->size());
  for (std::size_t i = 0; i < m->size(); ++i) {
    if (nullable && (*m)[i].is_null()) {
      out.push_back(std::nan(""));
      continue;
    }
    const auto v = json_number((*m)[i], obj.at(key) + "/" + std::to_string(i), obj.problems());
    out.push_back(v.value_or(0.0) * scale);
  }
  return out;
}

}  // namespace

ParsedPolar read_polar_json(const std::string& path, const std::string&) {
  const json j = parse_json_file(path);
  Problems problems;
  ParsedPolar out;
  JsonObject root(j, "", problems);
  if (const auto v = root.integer("schema_version", true); v && *v != 1)
    problems.add("/schema_version", "must be 1 (got " + std::to_string(*v) + ")");
  out.polar.name = root.string("name", false).value_or("");
  out.polar.source = root.string("source", false).value_or("");
  if (const json* x = root.member("xfoil", false); x && !x->is_object()) problems.add("/xfoil", "must be an object");
  if (const json* tables = root.member("tables", true)) {
    if (!tables->is_array()) problems.add("/tables", "must be an array of tables");
    else
      for (std::size_t i = 0; i < tables->size(); ++i) {
        JsonObject t((*tables)[i], "/tables/" + std::to_string(i), problems);
        PolarTable table;
        table.re = t.number("re", tables->size() > 1).value_or(0.0);
        table.alpha = number_array(t, "alpha_deg", true, deg);
        table.cl = number_array(t, "cl", true, 1.0);
        table.cd = number_array(t, "cd", true, 1.0);
        table.cm = number_array(t, "cm", false, 1.0, true);
        table.cp_min = number_array(t, "cp_min", false, 1.0, true);
        t.reject_unknown();
        out.polar.tables.push_back(std::move(table));
      }
  }
  root.reject_unknown();
  problems.throw_if_any(path);
  out.where = [](int table, int row, const std::string& field) {
    if (table < 0) return std::string("/tables");
    std::string p = "/tables/" + std::to_string(table) + "/" + field;
    if (row >= 0) p += "/" + std::to_string(row);
    return p;
  };
  return out;
}

}  // namespace hydrobem::io::detail
