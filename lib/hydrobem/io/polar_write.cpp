#include "hydrobem/io/polar_write.hpp"

#include <cmath>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/output.hpp"

namespace hydrobem::io {

using nlohmann::ordered_json;

std::string polar_json(const Polar& polar, const ordered_json& extra) {
  ordered_json j;
  j["schema_version"] = 1;
  j["name"] = polar.name;
  if (!polar.source.empty()) j["source"] = polar.source;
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
    const auto column = [](const std::vector<double>& v) {
      auto a = ordered_json::array();
      for (double x : v) a.push_back(std::isnan(x) ? ordered_json(nullptr) : ordered_json(x));
      return a;
    };
    if (t.has_cm()) o["cm"] = column(t.cm);
    if (t.has_cp_min()) o["cp_min"] = column(t.cp_min);
    tables.push_back(std::move(o));
  }
  j["tables"] = std::move(tables);
  return j.dump(2) + "\n";
}

namespace {

double alpha_deg(double a) { return std::round(a / deg * 1e9) / 1e9 + 0.0; }

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

std::string polar_csv(const Polar& polar) {
  bool cm = !polar.tables.empty(), cp = polar.has_cp_min();
  for (const auto& t : polar.tables) cm = cm && t.has_cm();
  std::string out = std::string("alpha_deg,cl,cd") + (cm ? ",cm" : "") + (cp ? ",cp_min" : "") + ",re\n";
  for (const auto& t : polar.tables)
    for (std::size_t i = 0; i < t.size(); ++i) {
      append_number(out, alpha_deg(t.alpha[i]));
      for (double v : {t.cl[i], t.cd[i]}) out += ',', append_number(out, v);
      if (cm) out += ',', std::isnan(t.cm[i]) ? void() : append_number(out, t.cm[i]);
      if (cp) out += ',', std::isnan(t.cp_min[i]) ? void() : append_number(out, t.cp_min[i]);
      out += ',', append_number(out, t.re), out += '\n';
    }
  return out;
}

std::string polar_aerodyn(const Polar& polar, const std::string& description, std::vector<std::string>& dropped) {
  bool cm = !polar.tables.empty(), cp = polar.has_cp_min();
  for (const auto& t : polar.tables) cm = cm && t.has_cm() && all_finite(t.cm), cp = cp && all_finite(t.cp_min);
  dropped.clear();
  for (const auto& t : polar.tables) {
    if (t.has_cm() && !cm && dropped.empty()) dropped.push_back("cm");
    if (t.has_cp_min() && !cp && (dropped.empty() || dropped.back() != "cp_min")) dropped.push_back("cp_min");
  }
  std::string o = "! ------------ AirfoilInfo v1.01.x Input File ----------------------------------\n";
  o += "! " + (polar.name.empty() ? std::string("airfoil") : polar.name) + "\n! " + description + "\n";
  o += "! ------------------------------------------------------------------------------\n";
  o += "\"default\"     InterpOrd   ! Interpolation order {1=linear; 3=cubic spline; \"default\"}\n";
  o += "          1   NonDimArea  ! The non-dimensional area of the airfoil\n";
  o += "          0   NumCoords   ! The number of coordinates in the airfoil shape file\n";
  o += "     " + std::to_string(polar.tables.size()) + "   NumTabs     ! Number of airfoil tables in this file\n";
  for (std::size_t k = 0; k < polar.tables.size(); ++k) {
    const auto& t = polar.tables[k];
    o += "! ------------------------------------------------------------------------------\n";
    o += "! data for table " + std::to_string(k + 1) + "\n";
    std::string re;
    append_number(re, t.re / 1e6);
    o += "  " + re + "   Re          ! Reynolds number in millions\n";
    o += "          0   UserProp    ! User property (control) setting\n";
    o += "False         InclUAdata  ! Is unsteady aerodynamics data included in this table?\n";
    o += "  " + std::to_string(t.size()) + "   NumAlf      ! Number of data lines in the following table\n";
    o += std::string("!   Alpha   Cl   Cd") + (cm ? "   Cm" : "") + (cp ? "   Cpmin" : "") + "\n";
    for (std::size_t i = 0; i < t.size(); ++i) {
      std::string row = "  ";
      append_number(row, alpha_deg(t.alpha[i]));
      for (double v : {t.cl[i], t.cd[i]}) row += "  ", append_number(row, v);
      if (cm) row += "  ", append_number(row, t.cm[i]);
      if (cp) row += "  ", append_number(row, t.cp_min[i]);
      o += row + "\n";
    }
  }
  return o;
}

}  // namespace hydrobem::io
