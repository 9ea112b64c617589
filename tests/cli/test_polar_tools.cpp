// hydrobem polar extend | correct3d | convert | info, and the polars blades/ ships (model.md §2).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.hpp"

using namespace hydrobem::test;
using nlohmann::json;

namespace {

json load(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  return json::parse(in);
}

// α (deg) → value of a column in one JSON table (null → NaN).
double at(const json& table, const char* column, double alpha_deg) {
  const auto& a = table.at("alpha_deg");
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::fabs(a[i].get<double>() - alpha_deg) < 1e-9) {
      const auto& v = table.at(column)[i];
      return v.is_null() ? std::nan("") : v.get<double>();
    }
  FAIL("alpha " << alpha_deg << " not in the table");
  return 0.0;
}

void require_same_polar(const json& a, const json& b) {
  REQUIRE(a.at("tables").size() == b.at("tables").size());
  for (std::size_t t = 0; t < a.at("tables").size(); ++t) {
    const auto &ta = a["tables"][t], &tb = b["tables"][t];
    CHECK(tb.at("re").get<double>() == Approx(ta.at("re").get<double>()).epsilon(1e-15));
    for (const char* col : {"alpha_deg", "cl", "cd", "cm", "cp_min"}) {
      if (!ta.contains(col)) {
        CHECK_FALSE(tb.contains(col));
        continue;
      }
      REQUIRE(tb.contains(col));
      REQUIRE(ta[col].size() == tb[col].size());
      for (std::size_t i = 0; i < ta[col].size(); ++i) {
        if (ta[col][i].is_null()) {
          CHECK(tb[col][i].is_null());
          continue;
        }
        REQUIRE(tb[col][i].get<double>() == ta[col][i].get<double>());  // exact: no loss
      }
    }
  }
}

}  // namespace

TEST_CASE("convert round trips JSON - CSV - AeroDyn - JSON without loss (all tables and cp_min)", "[cli][polar][convert]") {
  const std::string d = temp_dir("polar-convert");
  const std::string src = source_path("blades/rm1/airfoils/NACA6_0240.dat");
  REQUIRE(run_cli("polar convert '" + src + "' -o '" + d + "/a.json'").exit_code == 0);
  REQUIRE(run_cli("polar convert '" + d + "/a.json' -o '" + d + "/b.csv'").exit_code == 0);
  REQUIRE(run_cli("polar convert '" + d + "/b.csv' -o '" + d + "/c.dat'").exit_code == 0);
  REQUIRE(run_cli("polar convert '" + d + "/c.dat' -o '" + d + "/d.json'").exit_code == 0);
  const json a = load(d + "/a.json"), b = load(d + "/d.json");
  REQUIRE(a["tables"].size() == 7);
  CHECK(a["tables"][2]["re"].get<double>() == 6e6);
  // NACA6_0240.dat table 3, 5°: 0.8946 0.0084 −1.5586 (line 216 of the file).
  CHECK(at(a["tables"][2], "cl", 5.0) == 0.8946);
  CHECK(at(a["tables"][2], "cp_min", 5.0) == -1.5586);
  require_same_polar(a, b);
}

TEST_CASE("convert keeps cm of a legacy AeroDyn v13 polar and unavailable cp_min through CSV", "[cli][polar][convert]") {
  const std::string d = temp_dir("polar-convert-v13");
  REQUIRE(run_cli("polar convert '" + source_path("blades/nrel5mw/airfoils/DU21_A17.dat") + "' -o '" + d + "/a.json'").exit_code == 0);
  REQUIRE(run_cli("polar convert '" + d + "/a.json' -o '" + d + "/b.csv'").exit_code == 0);
  REQUIRE(run_cli("polar convert '" + d + "/b.csv' -o '" + d + "/c.json'").exit_code == 0);
  const json a = load(d + "/a.json");
  CHECK(at(a["tables"][0], "cm", 10.0) == -0.1103);  // DU21_A17.dat line 95
  require_same_polar(a, load(d + "/c.json"));
  // An extended XFoil polar has cp_min unavailable beyond the data: null survives CSV and back.
  const std::string x = source_path("blades/polars/naca44xx/naca4415.json");
  REQUIRE(run_cli("polar convert '" + x + "' -o '" + d + "/x.csv'").exit_code == 0);
  REQUIRE(run_cli("polar convert '" + d + "/x.csv' -o '" + d + "/x.json'").exit_code == 0);
  const json xa = load(x), xb = load(d + "/x.json");
  CHECK(std::isnan(at(xa["tables"][0], "cp_min", 60.0)));
  require_same_polar(xa, xb);
  // AeroDyn cannot say "unavailable": the column is left out and stderr says so.
  const auto r = run_cli("polar convert '" + x + "' -o '" + d + "/x.dat'");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("cp_min left out"));
}

TEST_CASE("extend spans 360 deg - keeps the data to cl_max - marks cp_min unavailable beyond it", "[cli][polar][extend]") {
  const std::string d = temp_dir("polar-extend");
  const std::string csv = source_path("blades/polars/naca44xx/naca4415_re1.0e6.csv");
  const auto r = run_cli("polar extend '" + csv + "' --aspect-ratio 8 -o '" + d + "/e.json'");
  REQUIRE(r.exit_code == 0);
  const json e = load(d + "/e.json");
  const auto& t = e["tables"][0];
  const auto& a = t["alpha_deg"];
  CHECK(a.front().get<double>() == -180.0);
  CHECK(a.back().get<double>() == 180.0);
  // Data rows kept up to cl_max (16°, cl 1.6372 in the CSV), values exact.
  CHECK(at(t, "cl", 16.0) == 1.6372);
  CHECK(at(t, "cp_min", 0.0) == Approx(-0.9990).margin(0.5));  // present inside the data
  CHECK(std::isnan(at(t, "cp_min", 40.0)));
  CHECK(at(t, "cl", 180.0) == Approx(0.0).margin(1e-12));
  CHECK(at(t, "cl", -180.0) == Approx(0.0).margin(1e-12));
  CHECK(at(t, "cd", 180.0) == Approx(at(t, "cd", -180.0)).epsilon(1e-12));
  CHECK(at(t, "cd", 90.0) == Approx(1.11 + 0.018 * 8).epsilon(1e-9));
  for (const auto& v : t["cd"]) CHECK(v.get<double>() >= 0.001);
  CHECK_THAT(e["source"].get<std::string>(), Catch::Contains("polar extend") && Catch::Contains("--aspect-ratio 8"));
  // Options that cannot both hold, and a table the extension cannot take.
  CHECK(run_cli("polar extend '" + csv + "' --cd-max 1.3 --aspect-ratio 8 -o '" + d + "/x.json'").exit_code == 2);
  {
    std::ofstream f(d + "/flat.csv");
    f << "alpha_deg,cl,cd\n-5,0,0.01\n0,0,0.01\n5,0,0.01\n";
  }
  const auto bad = run_cli("polar extend '" + d + "/flat.csv' -o '" + d + "/y.json'");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("flat.csv") && Catch::Contains("matching angle"));
}

TEST_CASE("correct3d with Snel moves stalled lift toward the linear line by 3 (c/r)^2", "[cli][polar][correct3d]") {
  const std::string d = temp_dir("polar-c3d");
  const std::string csv = source_path("blades/polars/naca44xx/naca4415_re1.0e6.csv");
  REQUIRE(run_cli("polar correct3d '" + csv + "' --method snel --r-over-R 0.3 --c-over-r 0.2 -o '" + d + "/s.json'").exit_code == 0);
  REQUIRE(run_cli("polar convert '" + csv + "' -o '" + d + "/raw.json'").exit_code == 0);
  const auto info = parse_csv(run_cli("polar info '" + csv + "'").out);
  const double a0 = std::stod(info[1][3]), slope = std::stod(info[1][4]);  // deg, 1/deg
  const json s = load(d + "/s.json"), raw = load(d + "/raw.json");
  for (double a : {5.0, 12.0, 20.0, 25.0}) {
    const double cl = at(raw["tables"][0], "cl", a), cl_lin = slope * (a - a0);
    CHECK(at(s["tables"][0], "cl", a) == Approx(cl + 0.12 * (cl_lin - cl)).epsilon(1e-12));
    CHECK(at(s["tables"][0], "cd", a) == at(raw["tables"][0], "cd", a));
  }
  CHECK(at(s["tables"][0], "cl", -8.0) == at(raw["tables"][0], "cl", -8.0));  // below zero lift: untouched
  const auto bad = run_cli("polar correct3d '" + csv + "' --method snel --r-over-R 1.5 --c-over-r 0.2 -o '" + d + "/x.json'");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("--r-over-R"));
}

TEST_CASE("info reports the polar's figures as read from the data", "[cli][polar][info]") {
  const std::string csv = source_path("blades/polars/naca44xx/naca4415_re1.0e6.csv");
  const auto r = run_cli("polar info '" + csv + "'");
  REQUIRE(r.exit_code == 0);
  const auto rows = parse_csv(r.out);
  REQUIRE(rows.size() == 2);
  // Independent: scan the CSV for cl_max and the best cl/cd.
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  double cl_max = -1, a_cl = 0, ld = -1, a_ld = 0, cp_ld = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string f;
    std::vector<double> v;
    while (std::getline(ls, f, ',')) v.push_back(std::stod(f));
    if (v[1] > cl_max) cl_max = v[1], a_cl = v[0];
    if (v[1] / v[2] > ld) ld = v[1] / v[2], a_ld = v[0], cp_ld = v[5];
  }
  CHECK(std::stod(rows[1][1]) == -10.0);
  CHECK(std::stod(rows[1][2]) == 25.0);
  CHECK(std::stod(rows[1][5]) == cl_max);
  CHECK(std::stod(rows[1][6]) == a_cl);
  CHECK(std::stod(rows[1][7]) == Approx(ld).epsilon(1e-12));
  CHECK(std::stod(rows[1][8]) == a_ld);
  CHECK(std::stod(rows[1][9]) == cp_ld);
  CHECK(std::stod(rows[1][3]) == Approx(-4.26).margin(0.1));  // zero-lift angle of a 4 % camber section
}

TEST_CASE("the shipped NACA 44xx JSON polars hold both Re tables - span 360 deg - and equal the XFoil CSVs on the data", "[cli][polar][blades]") {
  for (const char* n : {"4412", "4415", "4418", "4421"}) {
    const json p = load(source_path(std::string("blades/polars/naca44xx/naca") + n + ".json"));
    REQUIRE(p["tables"].size() == 2);
    CHECK(p["tables"][0]["re"].get<double>() == 1e6);
    CHECK(p["tables"][1]["re"].get<double>() == 3e6);
    CHECK_THAT(p["source"].get<std::string>(), Catch::Contains(std::string("polar xfoil --naca ") + n) && Catch::Contains("polar extend"));
    std::ifstream in(source_path(std::string("blades/polars/naca44xx/naca") + n + "_re1.0e6.csv"));
    std::string line;
    std::getline(in, line);
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::string f;
      std::vector<double> v;
      while (std::getline(ls, f, ',')) v.push_back(std::stod(f));
      rows.push_back(v);
    }
    // The extension keeps the data up to the cl_max point and replaces XFoil's post-stall points.
    double a_clmax = 0.0, clmax = -1.0;
    for (const auto& v : rows)
      if (v[1] > clmax) clmax = v[1], a_clmax = v[0];
    const auto& t = p["tables"][0];
    int compared = 0;
    for (const auto& v : rows) {
      if (v[0] > a_clmax) continue;
      CHECK(at(t, "cl", v[0]) == v[1]);
      CHECK(at(t, "cd", v[0]) == v[2]);
      CHECK(at(t, "cp_min", v[0]) == v[5]);
      ++compared;
    }
    CHECK(compared > 45);
  }
}

TEST_CASE("a blade file can use the shipped polars with a rotational correction", "[cli][polar][blades]") {
  const std::string d = temp_dir("polar-blade");
  json b = load(source_path("blades/bahaj2007.json"));
  b["airfoils"] = {{"NACA4418", {{"file", source_path("blades/polars/naca44xx/naca4418.json")}}}};
  for (auto& s : b["stations"]) s["airfoil"] = "NACA4418";
  b["rotational_correction"] = {{"method", "du-selig"}, {"tsr", 6}};
  {
    std::ofstream f(d + "/b.json");
    f << b.dump(2);
  }
  const auto with = run_cli("curve '" + d + "/b.json' --speed 1.73 --tsr 2,6");
  REQUIRE(with.exit_code == 0);
  b.erase("rotational_correction");
  {
    std::ofstream f(d + "/plain.json");
    f << b.dump(2);
  }
  const auto without = run_cli("curve '" + d + "/plain.json' --speed 1.73 --tsr 2,6");
  REQUIRE(without.exit_code == 0);
  // Stall delay raises Cp where the inner blade is stalled (low TSR).
  CHECK(std::stod(parse_csv(with.out)[1][5]) > std::stod(parse_csv(without.out)[1][5]));
  b["rotational_correction"] = "swirl";
  {
    std::ofstream f(d + "/bad.json");
    f << b.dump(2);
  }
  const auto bad = run_cli("curve '" + d + "/bad.json'");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("/rotational_correction") && Catch::Contains("du-selig"));
}
