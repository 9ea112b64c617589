#include "hydrobem/io/polar_write.hpp"

#include <cmath>

#include "hydrobem/core/constants.hpp"

namespace hydrobem::io {

using nlohmann::ordered_json;

std::string polar_json(const Polar& polar, const ordered_json& extra) {
  ordered_json j;
  j["schema_version"] = 1;
  j["name"] = polar.name;
  for (const auto& [key, value] : extra.items()) j[key] = value;
  auto tables = ordered_json::array();
  for (const auto& t : polar.tables) {
    ordered_json o;
    o["re"] = t.re;
    auto alpha = ordered_json::array();
    for (double a : t.alpha) alpha.push_back(std::round(a / deg * 1e9) / 1e9 + 0.0);  // + 0.0: no "-0.0"
    o["alpha_deg"] = std::move(alpha);
    o["cl"] = t.cl;
    o["cd"] = t.cd;
    if (t.has_cm()) o["cm"] = t.cm;
    if (t.has_cp_min()) o["cp_min"] = t.cp_min;
    tables.push_back(std::move(o));
  }
  j["tables"] = std::move(tables);
  return j.dump(2) + "\n";
}

}  // namespace hydrobem::io
