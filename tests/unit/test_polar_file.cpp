// Polar readers against the shipped files (values read by eye from the file text) and against
// malformed files written to a temporary directory.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../support/input_files.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/polar_file.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;
using hydrobem::Polar;
using hydrobem::PolarTable;
using hydrobem::io::read_polar;
using hydrobem::test::deg_to_rad;
using hydrobem::test::first_lines;
using hydrobem::test::Outcome;
using hydrobem::test::replaced;
using hydrobem::test::slurp;
using hydrobem::test::source;

// This file's temporary files: <tmp>/hydrobem-unit-<pid>/polar-<name>/.
fs::path fresh_dir(const std::string& name) { return hydrobem::test::fresh_dir("polar", name); }

fs::path write_temp(const std::string& name, const std::string& filename, const std::string& text) {
  return hydrobem::test::write_temp("polar", name, filename, text);
}

// Index of the row at alpha_deg (exact to 1e-12 rad), or -1.
long row_at(const PolarTable& t, double alpha_deg) {
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::fabs(t.alpha[i] - alpha_deg * deg_to_rad) < 1e-12) return static_cast<long>(i);
  return -1;
}

Outcome try_read(const fs::path& p) {
  return hydrobem::test::capture([&] { read_polar(p.string()); });
}

bool strictly_increasing(const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) return false;
  return true;
}

const std::string csv_ok = "alpha_deg,cl,cd\n-180,0,0.01\n-10,-0.5,0.02\n0,0.2,0.01\n10,1.0,0.02\n180,0,0.01\n";

}  // namespace

// ---------------------------------------------------------------------------------------------
// Shipped files

TEST_CASE("polar: AeroDyn v1.01 file of RM1 (NACA6_0240.dat)", "[io][polar]") {
  const fs::path p = source("blades/rm1/airfoils/NACA6_0240.dat");
  CHECK(hydrobem::io::detect_polar_format(p.string(), slurp(p)) == hydrobem::io::PolarFormat::aerodyn);
  const Polar polar = read_polar(p.string());
  CHECK(polar.name == "NACA6_0240");
  REQUIRE(polar.tables.size() == 7);
  for (std::size_t i = 0; i < 7; ++i) {
    INFO("table " << i + 1);
    CHECK(polar.tables[i].re == Approx(2e6 * static_cast<double>(i + 1)).epsilon(1e-15));
    CHECK(polar.tables[i].has_cp_min());
    CHECK_FALSE(polar.tables[i].has_cm());  // the heading names Alpha Cl Cd Cpmin: no cm
    CHECK(strictly_increasing(polar.tables[i].alpha));
  }
  CHECK(polar.has_cp_min());
  // NumAlf of tables 1 and 3 (file lines 19 and 182).
  CHECK(polar.tables[0].size() == 72);
  const PolarTable& t3 = polar.tables[2];
  REQUIRE(t3.size() == 71);
  // Table 3, line 216: "5   0.8946    0.0084   -1.5586"
  const long i5 = row_at(t3, 5.0);
  REQUIRE(i5 == 31);
  CHECK(t3.cl[i5] == 0.8946);
  CHECK(t3.cd[i5] == 0.0084);
  CHECK(t3.cp_min[i5] == -1.5586);
  // Table 3, first row (line 185): "-180   0.0000    0.0100        -1"
  CHECK(t3.alpha.front() == Approx(-M_PI).epsilon(1e-15));
  CHECK(t3.cd.front() == 0.01);
  CHECK(t3.cp_min.front() == -1.0);
  // Table 1, line 40 (tab separated): "-9	 -0.5703    0.0150   -2.1354"
  const PolarTable& t1 = polar.tables[0];
  const long im9 = row_at(t1, -9.0);
  REQUIRE(im9 >= 0);
  CHECK(t1.cl[im9] == -0.5703);
  CHECK(t1.cd[im9] == 0.0150);
  CHECK(t1.cp_min[im9] == -2.1354);
}

TEST_CASE("polar: every RM1 airfoil file has 7 tables from Re 2e6 to 14e6 with cp_min", "[io][polar]") {
  for (const char* name : {"NACA6_1000", "NACA6_0864", "NACA6_0629", "NACA6_0444", "NACA6_0329", "NACA6_0276",
                           "NACA6_0259", "NACA6_0247", "NACA6_0240"}) {
    INFO(name);
    const Polar polar = read_polar(source(std::string("blades/rm1/airfoils/") + name + ".dat").string());
    REQUIRE(polar.tables.size() == 7);
    CHECK(polar.tables.front().re == Approx(2e6));
    CHECK(polar.tables.back().re == Approx(14e6));
    CHECK(polar.has_cp_min());
  }
}

TEST_CASE("polar: legacy AeroDyn v13 file of the NREL 5-MW (DU21_A17.dat)", "[io][polar]") {
  const fs::path p = source("blades/nrel5mw/airfoils/DU21_A17.dat");
  CHECK(hydrobem::io::detect_polar_format(p.string(), slurp(p)) == hydrobem::io::PolarFormat::aerodyn13);
  const Polar polar = read_polar(p.string());
  REQUIRE(polar.tables.size() == 1);
  const PolarTable& t = polar.tables[0];
  CHECK(t.re == Approx(1e6));
  CHECK(t.has_cm());
  CHECK_FALSE(t.has_cp_min());
  CHECK(t.size() == 140);  // lines 14..153, up to EOT on line 154
  CHECK(t.alpha.front() == Approx(-M_PI).epsilon(1e-15));
  CHECK(t.alpha.back() == Approx(M_PI).epsilon(1e-15));
  // Line 95: "10.00    1.358   0.0255  -0.1103"
  const long i = row_at(t, 10.0);
  REQUIRE(i >= 0);
  CHECK(t.cl[i] == 1.358);
  CHECK(t.cd[i] == 0.0255);
  CHECK(t.cm[i] == -0.1103);
  // Line 15: "-175.00    0.394   0.0332   0.1978"
  CHECK(t.alpha[1] == Approx(-175.0 * deg_to_rad).epsilon(1e-15));
  CHECK(t.cl[1] == 0.394);
  CHECK(t.cm[1] == 0.1978);
}

TEST_CASE("polar: an exact duplicate row (DU25_A17.dat line 57) is tolerated and dropped", "[io][polar]") {
  const std::string text = slurp(source("blades/nrel5mw/airfoils/DU25_A17.dat"));
  // The file really has the repeat.
  REQUIRE(text.find("\n -13.00   -0.985   0.0567  -0.0243\n -13.00   -0.985   0.0567  -0.0243\n") != std::string::npos);
  const Polar polar = read_polar(source("blades/nrel5mw/airfoils/DU25_A17.dat").string());
  REQUIRE(polar.tables.size() == 1);
  const PolarTable& t = polar.tables[0];
  CHECK(t.size() == 140);  // 141 data lines (14..154), one of them a repeat
  CHECK(strictly_increasing(t.alpha));
  const auto n13 = std::count_if(t.alpha.begin(), t.alpha.end(),
                                 [](double a) { return std::fabs(a - (-13.0 * deg_to_rad)) < 1e-12; });
  CHECK(n13 == 1);
  const long i = row_at(t, -13.0);
  REQUIRE(i >= 0);
  CHECK(t.cl[i] == -0.985);
  CHECK(t.cd[i] == 0.0567);
  CHECK(t.cm[i] == -0.0243);
}

TEST_CASE("polar: XFoil-style CSV with cm and cp_min (naca4415_re1.0e6.csv)", "[io][polar]") {
  const fs::path p = source("blades/polars/naca44xx/naca4415_re1.0e6.csv");
  const Polar polar = read_polar(p.string());
  CHECK(polar.name == "naca4415_re1.0e6");
  REQUIRE(polar.tables.size() == 1);
  const PolarTable& t = polar.tables[0];
  CHECK(t.re == 0.0);  // no re column
  CHECK(t.has_cm());
  CHECK(t.has_cp_min());
  CHECK(t.size() == 71);  // -10 to 25 by 0.5
  CHECK(t.alpha.front() == Approx(-10.0 * deg_to_rad).epsilon(1e-15));
  CHECK(t.alpha.back() == Approx(25.0 * deg_to_rad).epsilon(1e-15));
  // Line 3: "-9.50,-0.5696,0.01291,0.00481,-0.1067,-4.8149,0.9259,0.0352" (cdp, xtr_* ignored)
  CHECK(t.alpha[1] == Approx(-9.5 * deg_to_rad).epsilon(1e-15));
  CHECK(t.cl[1] == -0.5696);
  CHECK(t.cd[1] == 0.01291);
  CHECK(t.cm[1] == -0.1067);
  CHECK(t.cp_min[1] == -4.8149);
  // Line 32: "5.00,1.0213,0.00827,0.00144,-0.0995,-1.4871,..."
  const long i = row_at(t, 5.0);
  REQUIRE(i == 30);
  CHECK(t.cl[i] == 1.0213);
  CHECK(t.cp_min[i] == -1.4871);
}

TEST_CASE("polar: CSV with capitalised headers (Bahaj naca63815_re5e5.csv)", "[io][polar]") {
  const Polar polar = read_polar(source("blades/bahaj2007/naca63815_re5e5.csv").string());
  REQUIRE(polar.tables.size() == 1);
  const PolarTable& t = polar.tables[0];
  CHECK(t.size() == 68);
  CHECK_FALSE(t.has_cm());
  CHECK_FALSE(t.has_cp_min());
  CHECK(t.alpha.front() == Approx(-M_PI).epsilon(1e-15));
  CHECK(t.alpha.back() == Approx(M_PI).epsilon(1e-15));
  // Line 3: "-170,0.581100,0.010000"; line 38: "10,1.535492,0.023908"
  CHECK(t.cl[1] == 0.5811);
  CHECK(t.cd[1] == 0.01);
  const long i = row_at(t, 10.0);
  REQUIRE(i >= 0);
  CHECK(t.cl[i] == 1.535492);
  CHECK(t.cd[i] == 0.023908);
}

TEST_CASE("polar: the project's JSON format", "[io][polar]") {
  const nlohmann::json j = {
      {"schema_version", 1},
      {"name", "test foil"},
      {"source", "written by the test"},
      {"tables",
       {{{"re", 1e6}, {"alpha_deg", {-180, 0, 12.5, 180}}, {"cl", {0, 0.2, 1.1, 0}}, {"cd", {0.02, 0.01, 0.03, 0.02}},
         {"cm", {0, -0.05, -0.04, 0}}, {"cp_min", {-1, -0.6, -3.2, -1}}},
        {{"re", 3e6}, {"alpha_deg", {-180, 0, 180}}, {"cl", {0, 0.25, 0}}, {"cd", {0.02, 0.009, 0.02}}}}}};
  const fs::path p = write_temp("json-ok", "foil.json", j.dump(1));
  const Polar polar = read_polar(p.string());
  CHECK(polar.name == "test foil");
  REQUIRE(polar.tables.size() == 2);
  CHECK(polar.tables[0].re == 1e6);
  CHECK(polar.tables[1].re == 3e6);
  REQUIRE(polar.tables[0].size() == 4);
  CHECK(polar.tables[0].alpha[2] == Approx(12.5 * deg_to_rad).epsilon(1e-15));
  CHECK(polar.tables[0].cl[2] == 1.1);
  CHECK(polar.tables[0].cm[1] == -0.05);
  CHECK(polar.tables[0].cp_min[2] == -3.2);
  CHECK_FALSE(polar.tables[1].has_cm());
  CHECK_FALSE(polar.has_cp_min());  // table 2 has none
}

TEST_CASE("polar: a CSV with several re values gives one table per value", "[io][polar]") {
  const fs::path p = write_temp("csv-re", "foil.csv",
                                "alpha_deg,cl,cd,re\n-180,0,0.02,1e6\n0,0.3,0.01,1e6\n180,0,0.02,1e6\n"
                                "-180,0,0.02,2e6\n0,0.35,0.009,2e6\n180,0,0.02,2e6\n");
  const Polar polar = read_polar(p.string());
  REQUIRE(polar.tables.size() == 2);
  CHECK(polar.tables[0].re == 1e6);
  CHECK(polar.tables[1].re == 2e6);
  CHECK(polar.tables[1].cl[1] == 0.35);
}

TEST_CASE("polar: CRLF line ends are accepted in CSV", "[io][polar]") {
  const fs::path p = write_temp("csv-crlf", "foil.csv", "alpha_deg,cl,cd\r\n-180,0,0.01\r\n0,0.4,0.01\r\n180,0,0.01\r\n");
  const Polar polar = read_polar(p.string());
  REQUIRE(polar.tables.size() == 1);
  CHECK(polar.tables[0].size() == 3);
  CHECK(polar.tables[0].cd[2] == 0.01);
}

// ---------------------------------------------------------------------------------------------
// Malformed files

TEST_CASE("polar: alpha not increasing names the line", "[io][polar]") {
  SECTION("CSV") {
    const fs::path p = write_temp("noninc-csv", "foil.csv",
                                  "alpha_deg,cl,cd\n-180,0,0.01\n-10,-0.5,0.02\n10,0.2,0.01\n5,1.0,0.02\n180,0,0.01\n");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 5, column alpha_deg", "strictly increasing");
    CHECK(o.problems.size() == 1);
  }
  SECTION("AeroDyn v1.01: line 40 of NACA6_0240 changed from -9 to -11") {
    const std::string text = slurp(source("blades/rm1/airfoils/NACA6_0240.dat"));
    const fs::path p = write_temp("noninc-ad", "foil.dat", replaced(text, "       -9\t -0.5703", "      -11\t -0.5703"));
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 40 (table 1), alpha_deg", "strictly increasing");
    CHECK(o.problems.size() == 1);
  }
  SECTION("AeroDyn v13: line 95 of DU21_A17 changed from 10 to -10") {
    const std::string text = slurp(source("blades/nrel5mw/airfoils/DU21_A17.dat"));
    const fs::path p = write_temp("noninc-v13", "foil.dat", replaced(text, "  10.00    1.358", " -10.00    1.358"));
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 95 (table 1), alpha_deg", "strictly increasing");
  }
  SECTION("JSON") {
    const fs::path p = write_temp("noninc-json", "foil.json",
                                  R"({"schema_version":1,"tables":[{"alpha_deg":[-180,10,0,180],"cl":[0,1,0.2,0],"cd":[0.01,0.01,0.01,0.01]}]})");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "/tables/0/alpha_deg/2", "strictly increasing");
  }
}

TEST_CASE("polar: a repeated angle with different values is an error", "[io][polar]") {
  const fs::path p = write_temp("repeat-diff", "foil.csv", "alpha_deg,cl,cd\n-180,0,0.01\n0,0.1,0.01\n0,0.2,0.01\n180,0,0.01\n");
  const auto o = try_read(p);
  CHECK_PROBLEM(p, o, "line 4, column alpha_deg", "identical row");
}

TEST_CASE("polar: an exact repeat in a CSV is dropped", "[io][polar]") {
  const fs::path p = write_temp("repeat-same", "foil.csv", "alpha_deg,cl,cd\n-180,0,0.01\n0,0.1,0.01\n0,0.1,0.01\n180,0,0.01\n");
  const Polar polar = read_polar(p.string());
  REQUIRE(polar.tables.size() == 1);
  CHECK(polar.tables[0].size() == 3);
  CHECK(strictly_increasing(polar.tables[0].alpha));
}

TEST_CASE("polar: non-finite numbers in a CSV field", "[io][polar]") {
  for (const std::string bad : {"nan", "NaN", "inf", "-inf", "1e999", "0.2x"}) {
    INFO(bad);
    const fs::path p = write_temp("nonfinite", "foil.csv",
                                  "alpha_deg,cl,cd\n-180,0,0.01\n-10," + bad + ",0.02\n0,0.2,0.01\n180,0,0.01\n");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 3", "field 2 ('" + bad + "') is not a finite number");
  }
}

TEST_CASE("polar: every fault of a CSV is reported together", "[io][polar]") {
  const fs::path p = write_temp("csv-multi", "foil.csv",
                                "alpha_deg,cl,cd\n-180,0,0.01\n-10,nan,0.02\n0,0.2\n10,1.0,abc\n180,0,0.01\n");
  const auto o = try_read(p);
  CHECK_PROBLEM(p, o, "line 3", "field 2 ('nan')");
  CHECK_PROBLEM(p, o, "line 4", "has 2 fields, the header has 3");
  CHECK_PROBLEM(p, o, "line 5", "field 3 ('abc')");
}

TEST_CASE("polar: empty tables", "[io][polar]") {
  SECTION("CSV with the header only") {
    const fs::path p = write_temp("empty-csv", "foil.csv", "alpha_deg,cl,cd\n");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 2", "no data rows");
  }
  SECTION("empty CSV file") {
    const fs::path p = write_temp("empty-csv-file", "foil.csv", "");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 1", "expected a header row");
  }
  SECTION("AeroDyn NumAlf 0 with the rows still there (single table)") {
    std::string text = slurp(source("blades/rm1/airfoils/NACA6_0240.dat"));
    text = replaced(text, "          7               NumTabs", "          1               NumTabs");
    text = replaced(text, "         72               NumAlf", "          0               NumAlf");
    const fs::path p = write_temp("empty-ad", "foil.dat", text);
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 22", "more data rows than NumAlf = 0");
  }
  SECTION("AeroDyn NumAlf 0 and no rows (single table)") {
    std::string text = slurp(source("blades/rm1/airfoils/NACA6_0240.dat"));
    text = replaced(text, "          7               NumTabs", "          1               NumTabs");
    text = replaced(text, "         72               NumAlf", "          0               NumAlf");
    text = text.substr(0, text.find("     -180\t  0.0000"));  // the table's rows and all later tables cut
    const fs::path p = write_temp("empty-ad-norows", "foil.dat", text);
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 14 (table 1), alpha_deg", "at least 2 angles");
  }
  SECTION("CSV with a single row") {
    const fs::path p = write_temp("one-row", "foil.csv", "alpha_deg,cl,cd\n0,0.1,0.01\n");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 2, column alpha_deg", "at least 2 angles");
  }
  SECTION("JSON with no tables") {
    const fs::path p = write_temp("empty-json", "foil.json", R"({"schema_version":1,"tables":[]})");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "/tables", "at least one table");
  }
}

TEST_CASE("polar: CSV header faults", "[io][polar]") {
  SECTION("missing column") {
    const fs::path p = write_temp("csv-missing", "foil.csv", "alpha_deg,cl\n-180,0\n180,0\n");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 1", "missing column 'cd'");
    CHECK(o.problems.size() == 1);
  }
  SECTION("unknown column") {
    const fs::path p = write_temp("csv-unknown", "foil.csv", "alpha_deg,cl,cd,cn\n-180,0,0.01,0\n180,0,0.01,0\n");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 1", "unknown column 'cn'");
    CHECK(o.problems.size() == 1);
  }
  SECTION("duplicated column") {
    const fs::path p = write_temp("csv-twice", "foil.csv", "alpha_deg,cl,cd,CL\n-180,0,0.01,0\n180,0,0.01,0\n");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 1", "column 'cl' appears twice");
  }
}

TEST_CASE("polar: cd must be >= 0", "[io][polar]") {
  const fs::path p = write_temp("cd-negative", "foil.csv", "alpha_deg,cl,cd\n-180,0,0.01\n0,0.1,-0.01\n180,0,0.01\n");
  const auto o = try_read(p);
  CHECK_PROBLEM(p, o, "line 3, column cd", "must be >= 0");
}

TEST_CASE("polar: Reynolds numbers must increase across tables", "[io][polar]") {
  const fs::path p = write_temp("re-order", "foil.csv",
                                "alpha_deg,cl,cd,re\n-180,0,0.01,2e6\n180,0,0.01,2e6\n-180,0,0.01,1e6\n180,0,0.01,1e6\n");
  const auto o = try_read(p);
  CHECK_PROBLEM(p, o, "line 4, column re", "strictly increasing Reynolds");
}

TEST_CASE("polar: JSON faults name the pointer", "[io][polar]") {
  SECTION("mismatched array lengths") {
    const fs::path p = write_temp("json-len", "foil.json",
                                  R"({"schema_version":1,"tables":[{"alpha_deg":[-180,0,180],"cl":[0,0.1],"cd":[0.01,0.01,0.01]}]})");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "/tables/0/cl", "has 2 values but alpha_deg has 3");
  }
  SECTION("optional column of the wrong length") {
    const fs::path p = write_temp("json-cm-len", "foil.json",
                                  R"({"schema_version":1,"tables":[{"alpha_deg":[-180,0,180],"cl":[0,0.1,0],"cd":[0.01,0.01,0.01],"cm":[0]}]})");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "/tables/0/cm", "has 1 values but alpha_deg has 3");
  }
  SECTION("a string inside alpha_deg") {
    const fs::path p = write_temp("json-string", "foil.json",
                                  R"({"schema_version":1,"tables":[{"alpha_deg":[-180,"0",180],"cl":[0,0.1,0],"cd":[0.01,0.01,0.01]}]})");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "/tables/0/alpha_deg/1", "must be a number");
  }
  SECTION("unknown key in a table") {
    const fs::path p = write_temp("json-unknown", "foil.json",
                                  R"({"schema_version":1,"tables":[{"alpha_deg":[-180,180],"cl":[0,0],"cd":[0.01,0.01],"cn":[0,0]}]})");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "/tables/0/cn", "unknown key");
  }
  SECTION("missing re when there are several tables") {
    const fs::path p = write_temp("json-re", "foil.json",
                                  R"({"schema_version":1,"tables":[{"re":1e6,"alpha_deg":[-180,180],"cl":[0,0],"cd":[0.01,0.01]},)"
                                  R"({"alpha_deg":[-180,180],"cl":[0,0],"cd":[0.01,0.01]}]})");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "/tables/1/re", "is required");
  }
  SECTION("schema_version 2") {
    const fs::path p = write_temp("json-schema", "foil.json",
                                  R"({"schema_version":2,"tables":[{"alpha_deg":[-180,180],"cl":[0,0],"cd":[0.01,0.01]}]})");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "/schema_version", "must be 1");
  }
  SECTION("syntax error") {
    const fs::path p = write_temp("json-syntax", "foil.json", "{\"schema_version\": 1,\n \"tables\": [\n");
    const auto o = try_read(p);
    REQUIRE(o.threw);
    CHECK_THAT(o.what, Contains(p.string()) && Contains("line 3, column") && Contains("invalid JSON"));
  }
}

TEST_CASE("polar: AeroDyn file truncated inside a table", "[io][polar]") {
  // Keep lines 1..60: table 1 (NumAlf 72, rows from line 22) stops after 39 rows.
  const std::string text = slurp(source("blades/rm1/airfoils/NACA6_0240.dat"));
  const fs::path p = write_temp("truncated-ad", "foil.dat", first_lines(text, 60));
  const auto o = try_read(p);
  REQUIRE(o.threw);
  CHECK(o.file == p.string());
  CHECK_THAT(o.what, Contains(p.string() + ": line") && Contains("table 1 ends after 39 of NumAlf = 72 rows"));
}

TEST_CASE("polar: AeroDyn non-numeric field names line and field", "[io][polar]") {
  const std::string text = slurp(source("blades/rm1/airfoils/NACA6_0240.dat"));
  const fs::path p = write_temp("bad-field-ad", "foil.dat", replaced(text, "       -9\t -0.5703", "       -9\t -0.5x03"));
  const auto o = try_read(p);
  CHECK_PROBLEM(p, o, "line 40", "field 2 ('-0.5x03') is not a finite number");
}

TEST_CASE("polar: AeroDyn v13 header cut short", "[io][polar]") {
  const std::string text = slurp(source("blades/nrel5mw/airfoils/DU21_A17.dat"));
  const fs::path p = write_temp("truncated-v13", "foil.dat", first_lines(text, 8));
  const auto o = try_read(p);
  REQUIRE(o.threw);
  CHECK_THAT(o.what, Contains(p.string()) && Contains("table 1 header is incomplete"));
}

TEST_CASE("polar: a missing file is an input error naming it", "[io][polar]") {
  const fs::path p = fresh_dir("missing") / "nope.csv";
  const auto o = try_read(p);
  REQUIRE(o.threw);
  CHECK(o.file == p.string());
  CHECK_THAT(o.what, Contains("nope.csv") && Contains("cannot open"));
}

TEST_CASE("polar: AeroDyn NumAlf larger than the rows of a table names that table", "[io][polar]") {
  // Known bug: with NumAlf = 73 for table 1 (72 rows), the reader takes line 97 ("4.0  Re ! ...") as row 73,
  // records a problem, then keeps searching for the next "Re" keyword, runs out of file and throws only
  // "line 561: keyword Re not found", dropping the recorded problem.
  const std::string text = slurp(source("blades/rm1/airfoils/NACA6_0240.dat"));
  const fs::path p = write_temp("numalf-big", "foil.dat", replaced(text, "         72               NumAlf", "         73               NumAlf"));
  const auto o = try_read(p);
  REQUIRE(o.threw);
  INFO(o.what);
  CHECK_THAT(o.what, Contains("line 97") || Contains("NumAlf = 73"));
}

TEST_CASE("polar: AeroDyn NumAlf smaller than the rows of a table is an error", "[io][polar]") {
  // Known bug: with NumAlf = 71 for table 1 (72 rows), the 72nd row (line 93, alpha 180) is skipped
  // silently while looking for the next "Re" keyword; the data loss goes unreported.
  const std::string text = slurp(source("blades/rm1/airfoils/NACA6_0240.dat"));
  const fs::path p = write_temp("numalf-small", "foil.dat", replaced(text, "         72               NumAlf", "         71               NumAlf"));
  const auto o = try_read(p);
  REQUIRE(o.threw);
  CHECK_THAT(o.what, Contains("line 93"));
}

TEST_CASE("polar: a well-formed CSV is the control for the malformed ones", "[io][polar]") {
  const fs::path p = write_temp("control", "foil.csv", csv_ok);
  const Polar polar = read_polar(p.string());
  REQUIRE(polar.tables.size() == 1);
  CHECK(polar.tables[0].size() == 5);
  CHECK(polar.tables[0].cl[3] == 1.0);
  CHECK(polar.name == "foil");
}

TEST_CASE("polar: values beyond their physical range name the line, the column and the value", "[io][polar][ranges]") {
  SECTION("CSV: cl, cd, cm and cp_min, all reported together") {
    const fs::path p = write_temp("ranges-csv", "foil.csv",
                                  "alpha_deg,cl,cd,cm,cp_min\n-180,0,0.01,0,-1\n-10,1e308,0.02,0,-1\n0,0.2,50,0,-1\n"
                                  "10,1.0,0.02,-11,-1\n20,1.0,0.1,0,1.5\n180,0,0.01,0,-1\n");
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 3, column cl", "must lie within [-10, 10] (got 1e+308)");
    CHECK_PROBLEM(p, o, "line 4, column cd", "must lie within [0, 10] (got 50)");
    CHECK_PROBLEM(p, o, "line 5, column cm", "must lie within [-10, 10] (got -11)");
    CHECK_PROBLEM(p, o, "line 6, column cp_min", "must lie within [-1000, 1] (got 1.5)");  // above stagnation
    CHECK(o.problems.size() == 4);
  }
  SECTION("JSON: a Reynolds number beyond 1e10 and a cp_min far below any real one") {
    nlohmann::json j = {{"schema_version", 1},
                        {"tables", {{{"re", 1e12}, {"alpha_deg", {-180, 0, 180}}, {"cl", {0, 0.2, 0}},
                                     {"cd", {0.01, 0.01, 0.01}}, {"cp_min", {-1, -2000, nullptr}}}}}};
    const fs::path p = write_temp("ranges-json", "foil.json", j.dump());
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "/tables/0/re", "must be <= 1e10 (got 1e+12)");
    CHECK_PROBLEM(p, o, "/tables/0/cp_min/1", "must lie within [-1000, 1] (got -2000)");
    CHECK(o.problems.size() == 2);  // null: unavailable, not out of range
  }
  SECTION("AeroDyn: the shipped RM1 file with one cl of 1e308") {
    // Line 22 is table 1's first row, -180 deg (Alpha Cl Cd Cpmin).
    const std::string text = replaced(slurp(source("blades/rm1/airfoils/NACA6_0240.dat")), "-180\t  0.0000", "-180\t  1e308");
    const fs::path p = write_temp("ranges-aerodyn", "foil.dat", text);
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 22 (table 1), cl", "must lie within [-10, 10] (got 1e+308)");
    CHECK(o.problems.size() == 1);
  }
}
