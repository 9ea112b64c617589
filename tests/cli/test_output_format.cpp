// --format table|csv and --columns of curve, loads and power-curve; unloaded elements in loads.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "../support/input_files.hpp"
#include "cli_run.hpp"

using namespace hydrobem::test;

namespace {

const std::string rm1 = q(source_path("blades/rm1.json"));
const std::string curve_header =
    "speed_mps,tsr,rpm,pitch_deg,yaw_deg,cp,ct,cq,power_W,thrust_N,torque_Nm,fy_N,fz_N,tilt_moment_Nm,yaw_moment_Nm,"
    "root_flap_moment_range_Nm,min_cavitation_margin,cavitating,converged,unconverged_elements,tilt_deg,u_pwa_mps";
const std::string loads_header =
    "r_m,a,ap,phi_deg,alpha_deg,cl,cd,re,F,normal_force_Npm,tangential_force_Npm,inflow_speed_mps,converged,"
    "sigma,cp_min,cavitation_margin";
const std::string power_curve_header =
    "speed_mps,rpm,tsr,pitch_deg,power_W,thrust_N,torque_Nm,cp,ct,min_cavitation_margin,region,limits_held,shaft_power_W,"
    "converged";
const std::string power_curve_args = " --speeds 0:3.5:0.25 --rated-power 500e3 --rpm-range 0:11.5 --cut-in 0.5 --cut-out 3.0";

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

struct Token {
  std::string text;
  std::size_t end;  // offset one past the last character
};
// Cells of a table line: columns are at least two blanks apart; a unit may hold one ("[N m]").
std::vector<Token> tokens(const std::string& line) {
  std::vector<Token> out;
  for (std::size_t i = 0; i < line.size();) {
    if (line[i] == ' ') { ++i; continue; }
    const std::size_t j = std::min(line.find("  ", i), line.size());
    out.push_back({line.substr(i, j - i), j});
    i = j;
  }
  return out;
}

double number(const std::string& s) { return s.empty() || s == "-" ? std::nan("") : std::stod(s); }

}  // namespace

TEST_CASE("output off a terminal is CSV by default, byte-identical to --format csv", "[cli][output][format]") {
  const std::string dir = temp_dir("format-default");
  const struct {
    std::string args, header;
  } cases[] = {{"curve " + rm1, curve_header},
               {"curve " + rm1 + " --tsr 4:8:1 --yaw 0,15", curve_header},
               {"loads " + rm1 + " --speed 2 --tsr 8", loads_header},
               {"power-curve " + rm1 + power_curve_args, power_curve_header}};
  for (const auto& c : cases) {
    INFO(c.args);
    const auto csv = run_cli(c.args + " --format csv");
    REQUIRE(csv.exit_code == 0);
    CHECK(first_line(csv.out) == c.header);
    const auto to_file = run_cli(c.args);  // stdout redirected to a file
    REQUIRE(to_file.exit_code == 0);
    CHECK(to_file.out == csv.out);
    const std::string piped = dir + "/piped.csv";
    const std::string pipe = q(HYDROBEM_CLI) + " " + c.args + " </dev/null | cat > " + q(piped);
    REQUIRE(std::system(pipe.c_str()) == 0);
    CHECK(slurp(piped) == csv.out);
    const auto o = run_cli(c.args + " -o '" + dir + "/out.csv'");
    REQUIRE(o.exit_code == 0);
    CHECK(o.out.empty());
    CHECK(slurp(dir + "/out.csv") == csv.out);
  }
}

TEST_CASE("a terminal gets the table by default, -o FILE still gets CSV", "[cli][output][format][tty]") {
  REQUIRE(std::system("command -v script >/dev/null 2>&1") == 0);  // util-linux script(1), bsdutils
  const std::string cli = std::string("'") + HYDROBEM_CLI + "' curve " + rm1 + " --tsr 6,7";
  const auto on_tty = [](const std::string& command) {
    // script(1) runs the command with a pseudo-terminal as its stdout; the terminal turns \n into \r\n.
    std::FILE* p = ::popen(("script -qec \"" + command + "\" /dev/null </dev/null 2>&1").c_str(), "r");
    REQUIRE(p != nullptr);
    std::string out;
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    CHECK(::pclose(p) == 0);
    std::string clean;
    for (char ch : out)
      if (ch != '\r') clean += ch;
    return clean;
  };
  const std::string table = on_tty(cli);
  CHECK_THAT(table, Catch::Contains("[W]") && Catch::Contains("[m/s]"));
  CHECK(table.find(',') == std::string::npos);
  CHECK(lines(table).size() == 2 + 2);
  CHECK(on_tty(cli + " -o -") == table);
  CHECK(on_tty(cli + " --format csv") == run_cli("curve " + rm1 + " --tsr 6,7").out);
  const std::string file = temp_dir("format-tty") + "/out.csv";
  CHECK(on_tty(cli + " -o '" + file + "'").empty());
  CHECK(first_line(slurp(file)) == curve_header);
}

TEST_CASE("output: --columns selects and orders columns in CSV and in the table", "[cli][output][columns]") {
  const std::string args = "curve " + rm1 + " --tsr 2:12:2";
  const auto all = parse_csv(run_cli(args).out);
  const auto csv = run_cli(args + " --columns power_W,tsr,converged");
  REQUIRE(csv.exit_code == 0);
  const auto rows = parse_csv(csv.out);
  REQUIRE(rows.size() == all.size());
  CHECK(first_line(csv.out) == "power_W,tsr,converged");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    REQUIRE(rows[i].size() == 3);
    CHECK(rows[i][0] == all[i][8]);
    CHECK(rows[i][1] == all[i][1]);
    CHECK(rows[i][2] == all[i][18]);
  }
  const auto table = run_cli(args + " --columns power_W,tsr,converged --format table");
  REQUIRE(table.exit_code == 0);
  const auto t = lines(table.out);
  REQUIRE(t.size() == 2 + rows.size() - 1);
  const auto labels = tokens(t[0]), units = tokens(t[1]);
  REQUIRE(labels.size() == 3);
  CHECK(labels[0].text == "power");
  CHECK(labels[1].text == "tsr");
  CHECK(labels[2].text == "converged");
  REQUIRE(units.size() == 2);  // a flag has no unit
  CHECK(units[0].text == "[W]");
  CHECK(units[1].text == "[-]");
  for (std::size_t i = 2; i < t.size(); ++i) {
    const auto cells = tokens(t[i]);
    REQUIRE(cells.size() == 3);
    CHECK(number(cells[0].text) == Approx(std::stod(all[i - 1][8])).epsilon(5e-5));
    CHECK(number(cells[1].text) == Approx(std::stod(all[i - 1][1])).epsilon(5e-4));
    CHECK(cells[2].text == all[i - 1][18]);
  }
  // The same for loads and power-curve.
  CHECK(first_line(run_cli("loads " + rm1 + " --speed 2 --tsr 6 --columns cavitation_margin,r_m").out) == "cavitation_margin,r_m");
  CHECK(first_line(run_cli("power-curve " + rm1 + power_curve_args + " --columns region,speed_mps").out) == "region,speed_mps");
}

TEST_CASE("output: an unknown or repeated --columns name exits 2 naming the option and the valid names", "[cli][output][columns][errors]") {
  const auto r = run_cli("curve " + rm1 + " --columns tsr,powr");
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Contains("--columns") && Catch::Contains("'powr'") && Catch::Contains("power_W") &&
                        Catch::Contains("tilt_deg"));
  const auto l = run_cli("loads " + rm1 + " --speed 2 --tsr 6 --columns a,a --format table");
  CHECK(l.exit_code == 2);
  CHECK_THAT(l.err, Catch::Contains("--columns") && Catch::Contains("'a'"));
  const auto p = run_cli("power-curve " + rm1 + power_curve_args + " --columns region,sigma");
  CHECK(p.exit_code == 2);
  CHECK_THAT(p.err, Catch::Contains("'sigma'") && Catch::Contains("limits_held"));
  const auto f = run_cli("curve " + rm1 + " --format xml");
  CHECK(f.exit_code == 2);
  CHECK_THAT(f.err, Catch::Contains("--format"));
}

TEST_CASE("output: --format table has units in the header, aligned columns and a few significant digits", "[cli][output][format]") {
  const struct {
    std::string args;
    std::vector<std::string> units;
  } cases[] = {{"curve " + rm1 + " --tsr 0.5:12:0.5 --yaw 0,10", {"[m/s]", "[rpm]", "[deg]", "[W]", "[N]", "[N m]"}},
               {"loads " + rm1 + " --speed 2 --tsr 8", {"[m]", "[deg]", "[N/m]", "[m/s]"}},
               {"power-curve " + rm1 + power_curve_args, {"[m/s]", "[rpm]", "[W]", "[N m]"}}};
  for (const auto& c : cases) {
    INFO(c.args);
    const auto csv = run_cli(c.args);
    const auto table = run_cli(c.args + " --format table");
    REQUIRE(table.exit_code == 0);
    CHECK(table.out.find(',') == std::string::npos);
    const auto t = lines(table.out);
    const auto rows = parse_csv(csv.out);
    REQUIRE(t.size() == rows.size() + 1);  // labels, units, then the rows
    for (const auto& u : c.units) CHECK_THAT(t[1], Catch::Contains(u));
    // Every line has the width of the header, and every column ends at its label's offset.
    const auto labels = tokens(t[0]);
    REQUIRE(labels.size() == rows[0].size());
    for (const auto& line : t) CHECK(line.size() == t[0].size());
    for (const auto& u : tokens(t[1])) {
      bool under_a_label = false;
      for (const auto& l : labels) under_a_label = under_a_label || l.end == u.end;
      CHECK(under_a_label);
    }
    for (std::size_t i = 2; i < t.size(); ++i) {
      const auto cells = tokens(t[i]);
      REQUIRE(cells.size() == labels.size());
      for (std::size_t j = 0; j < cells.size(); ++j) {
        INFO(rows[0][j] << " row " << i - 1 << ": '" << cells[j].text << "' vs '" << rows[i - 1][j] << "'");
        CHECK(cells[j].end == labels[j].end);
        CHECK(cells[j].text.size() <= 11);  // 4-6 significant digits, not the CSV's 17
        if (rows[i - 1][j].empty()) {
          CHECK(cells[j].text == "-");
        } else if (rows[i - 1][j].find_first_of(".e") == std::string::npos && cells[j].text.find_first_of(".e") == std::string::npos) {
          CHECK(cells[j].text == rows[i - 1][j]);  // integers, flags and exact grid values as they are
        } else {
          const double v = std::stod(rows[i - 1][j]);
          CHECK(number(cells[j].text) == Approx(v).epsilon(5e-4).margin(1e-300));  // at least 4 significant digits
        }
      }
    }
  }
  // Flags and counts as integers.
  const auto t = lines(run_cli("curve " + rm1 + " --tsr 6,11 --format table --columns cavitating,converged,unconverged_elements").out);
  REQUIRE(t.size() == 4);
  CHECK(tokens(t[2])[0].text == "0");
  CHECK(tokens(t[3])[0].text == "1");  // RM1 cavitates at TSR 11 (margin < 0)
  CHECK(tokens(t[2])[1].text == "1");
  CHECK(tokens(t[2])[2].text == "0");
}

TEST_CASE("loads leaves the induction-derived cells of an unloaded element (F = 0) empty", "[cli][loads][unloaded]") {
  const auto r = run_cli("loads " + rm1 + " --speed 2 --tsr 8");
  REQUIRE(r.exit_code == 0);
  const auto rows = parse_csv(r.out);
  REQUIRE(rows[0].size() == 16);  // no column added
  const auto& tip = rows.back();
  const auto& neighbour = rows[rows.size() - 2];
  REQUIRE(tip.size() == 16);
  CHECK(tip[0] == "10");  // r = R: F_tip = 0 (model.md §3)
  CHECK(tip[8] == "0");
  CHECK(tip[9] == "0");
  CHECK(tip[10] == "0");
  CHECK(tip[12] == "1");
  for (std::size_t c : {1, 2, 3, 4, 5, 6, 7, 11, 13, 14, 15}) {
    INFO(rows[0][c]);
    CHECK(tip[c].empty());
  }
  // The outermost loaded element has every cell, and real induction.
  CHECK(neighbour[0] == "9.85");
  for (std::size_t c = 0; c < 16; ++c) {
    INFO(rows[0][c]);
    CHECK(std::isfinite(number(neighbour[c])));
  }
  CHECK(number(neighbour[1]) > 0.3);
  CHECK(number(neighbour[8]) > 0.0);
  CHECK(number(neighbour[9]) > 0.0);
  // The hub node (r = R_hub, hub loss on) is unloaded too; without the losses both carry load and have every cell.
  CHECK(rows[1][0] == "1");
  CHECK(rows[1][1].empty());
  const auto free_ends = parse_csv(run_cli("loads " + rm1 + " --speed 2 --tsr 8 --no-tip-loss --no-hub-loss").out);
  for (const auto* row : {&free_ends[1], &free_ends.back()})
    for (std::size_t c = 0; c < 16; ++c) CHECK_FALSE((*row)[c].empty());
  CHECK(number(free_ends.back()[8]) == 1.0);
}

TEST_CASE("curve's min_cavitation_margin is the minimum of loads' margins at azimuth 0 in axial flow", "[cli][loads][curve][cavitation]") {
  for (const char* tsr : {"4", "8", "10"}) {
    INFO("TSR " << tsr);
    const auto c = parse_csv(run_cli("curve " + rm1 + " --speed 2 --tsr " + tsr).out);
    const auto l = parse_csv(run_cli("loads " + rm1 + " --speed 2 --tsr " + tsr + " --azimuth 0").out);
    double m = std::numeric_limits<double>::infinity();
    std::size_t counted = 0;
    for (std::size_t i = 1; i < l.size(); ++i)
      if (!l[i][15].empty()) m = std::min(m, std::stod(l[i][15])), ++counted;
    CHECK(counted == l.size() - 1 - 2);  // every element but the hub and tip nodes
    CHECK(std::stod(c[1][16]) == Approx(m).epsilon(1e-12));
    CHECK(c[1][17] == (m < 0.0 ? "1" : "0"));
  }
}
