// The CLI as a user runs it: columns, determinism across thread counts, robustness over wide grids.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli_run.hpp"

using namespace hydrobem::test;

namespace {
const std::string curve_header =
    "speed_mps,tsr,rpm,pitch_deg,yaw_deg,cp,ct,cq,power_W,thrust_N,torque_Nm,fy_N,fz_N,tilt_moment_Nm,yaw_moment_Nm,"
    "root_flap_moment_range_Nm,min_cavitation_margin,cavitating,converged,unconverged_elements,tilt_deg,u_pwa_mps";
constexpr std::size_t n_columns = 22, col_converged = 18, col_unconverged = 19;

bool all_finite(const std::vector<std::string>& row, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    try {
      if (!std::isfinite(std::stod(row[i]))) return false;
    } catch (...) {
      return false;
    }
  }
  return true;
}
}  // namespace

TEST_CASE("curve writes the documented columns - default TSR grid 0.5:12:0.5", "[cli][curve]") {
  const auto r = run_cli("curve '" + source_path("blades/rm1.json") + "'");
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());  // quiet by default
  const auto rows = parse_csv(r.out);
  REQUIRE(rows.size() == 1 + 24);
  CHECK(r.out.substr(0, r.out.find('\n')) == curve_header);
  CHECK(rows[1][0] == "2");
  CHECK(rows[1][1] == "0.5");
  CHECK(rows[24][1] == "12");
}

TEST_CASE("curve output is byte-identical for 1 - 2 and 3 threads", "[cli][curve][threads]") {
  const std::string args = "curve '" + source_path("blades/nrel5mw.json") + "' --speed 10 --tsr 0.5:14:0.25 --pitch -3:6:0.5";
  const auto one = run_cli(args + " --threads 1");
  const auto two = run_cli(args + " --threads 2");
  const auto three = run_cli(args + " --threads 3");
  REQUIRE(one.exit_code == 0);
  CHECK(parse_csv(one.out).size() == 1 + 55 * 19);
  CHECK(one.out == two.out);
  CHECK(one.out == three.out);
}

TEST_CASE("curve with warm starts is byte-identical for 1 - 2 and 3 threads over several chunks - axial and yawed", "[cli][curve][threads][warm]") {
  // 136 x 37 = 5032 points: two chunks of 4096, rows of 37 across warm-start blocks of 64; and a yawed grid.
  for (const std::string grid : {"--tsr 0.5:14:0.1 --pitch -3:6:0.25", "--tsr 1:13:0.5 --yaw 0:30:2.5 --azimuths 8"}) {
    const std::string args = "curve '" + source_path("blades/rm1.json") + "' " + grid;
    const auto one = run_cli(args + " --threads 1");
    const auto two = run_cli(args + " --threads 2");
    const auto three = run_cli(args + " --threads 3");
    INFO(grid << ": " << one.err);
    REQUIRE(one.exit_code == 0);
    CHECK(parse_csv(one.out).size() > 300);
    CHECK(one.out == two.out);
    CHECK(one.out == three.out);
  }
}

TEST_CASE("parked and slow rotors in yawed and tilted flow give finite rows (in-plane speed at round-off level)", "[cli][curve][robustness][off-axis]") {
  // NREL 5-MW at TSR 0, pitch 24, yaw 30: at psi = 90 deg the in-plane speed is 1.7 cos(90 deg) = 1e-16 m/s,
  // which once made a' overflow (an internal error).
  for (const char* blade : {"blades/rm1.json", "blades/nrel5mw.json"}) {
    const auto r = run_cli(std::string("curve '") + source_path(blade) + "' --tsr 0:2:0.25 --pitch -10:40:2 --yaw 0,15,30,60,89 --tilt -30,0,30 --azimuths 16");
    INFO(blade << ": " << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(parse_csv(r.out).size() == 1 + 9 * 26 * 5 * 3);
  }
}

TEST_CASE("reynolds: --reynolds induced changes RM1's table and is accepted by every solving command", "[cli][reynolds]") {
  const std::string blade = "'" + source_path("blades/rm1.json") + "'";
  const auto und = run_cli("curve " + blade + " --tsr 4:10:2");
  const auto ind = run_cli("curve " + blade + " --tsr 4:10:2 --reynolds induced");
  REQUIRE(und.exit_code == 0);
  REQUIRE(ind.exit_code == 0);
  CHECK(und.out != ind.out);
  CHECK(run_cli("curve " + blade + " --tsr 4:10:2 --reynolds undisturbed").out == und.out);
  CHECK(run_cli("loads " + blade + " --speed 2 --tsr 8 --reynolds induced").exit_code == 0);
  CHECK(run_cli("power-curve " + blade + " --speeds 1:3:0.5 --rated-power 5e5 --reynolds induced").exit_code == 0);
  const auto bad = run_cli("curve " + blade + " --reynolds viscous");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("--reynolds"));
}

TEST_CASE("curve over TSR 0:20:0.1 x pitch -10:40:1 finishes with finite rows and honest flags", "[cli][curve][robustness]") {
  for (const char* blade : {"blades/rm1.json", "blades/nrel5mw.json"}) {
    const auto r = run_cli(std::string("curve '") + source_path(blade) + "' --tsr 0:20:0.1 --pitch -10:40:1");
    INFO(blade << ": " << r.err);
    REQUIRE(r.exit_code == 0);
    const auto rows = parse_csv(r.out);
    REQUIRE(rows.size() == 1 + 201 * 51);
    std::size_t flagged = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      REQUIRE(rows[i].size() == n_columns);
      REQUIRE(all_finite(rows[i], 16));
      REQUIRE((rows[i][col_converged] == "1" || rows[i][col_converged] == "0"));
      REQUIRE((rows[i][col_converged] == "1") == (rows[i][col_unconverged] == "0"));
      flagged += rows[i][col_converged] == "0";
    }
    // Unconverged points, if any, are announced on stderr with their count.
    if (flagged > 0) CHECK_THAT(r.err, Catch::Contains(std::to_string(flagged) + " of "));
    else CHECK(r.err.empty());
  }
}

TEST_CASE("curve --rpm echoes the rpm grid and derives the TSR", "[cli][curve]") {
  const auto r = run_cli("curve '" + source_path("blades/rm1.json") + "' --rpm 5,11.5 --speed 2");
  REQUIRE(r.exit_code == 0);
  const auto rows = parse_csv(r.out);
  REQUIRE(rows.size() == 3);
  CHECK(rows[2][2] == "11.5");
  CHECK(std::stod(rows[2][1]) == Approx(11.5 * 2 * M_PI / 60 * 10 / 2).epsilon(1e-14));
}

TEST_CASE("curve with -o writes the file and nothing to stdout", "[cli][curve]") {
  const std::string dir = temp_dir("cli-o");
  const std::string file = dir + "/table.csv";
  const auto r = run_cli("curve '" + source_path("blades/bahaj2007.json") + "' --speed 1.73 --tsr 2:8:1 -o '" + file + "'");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.empty());
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  CHECK(header == curve_header);
  // No temporary is left beside it.
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.is_regular_file();
  CHECK(n == 1);
}

TEST_CASE("loads gives one finite row per element with the documented columns", "[cli][loads]") {
  const auto r = run_cli("loads '" + source_path("blades/rm1.json") + "' --speed 2 --tsr 6");
  REQUIRE(r.exit_code == 0);
  const auto rows = parse_csv(r.out);
  REQUIRE(rows.size() == 1 + 32);
  CHECK(r.out.substr(0, r.out.find('\n')) ==
        "r_m,a,ap,phi_deg,alpha_deg,cl,cd,re,F,normal_force_Npm,tangential_force_Npm,inflow_speed_mps,converged,"
        "sigma,cp_min,cavitation_margin");
  for (std::size_t i = 2; i < 32; ++i) {
    REQUIRE(all_finite(rows[i], 12));
    CHECK(rows[i][12] == "1");
  }
  CHECK(rows[1][0] == "1");     // the hub station
  CHECK(rows[32][0] == "10");   // the tip station carries no load (F = 0); its state cells are empty
  CHECK(std::stod(rows[32][9]) == 0.0);
  CHECK(std::stod(rows[32][8]) == 0.0);
  CHECK(rows[32][12] == "1");
}

TEST_CASE("curve and loads agree: integrating loads' forces gives curve's thrust", "[cli][loads][curve]") {
  const auto c = run_cli("curve '" + source_path("blades/rm1.json") + "' --speed 2 --tsr 6");
  const auto l = run_cli("loads '" + source_path("blades/rm1.json") + "' --speed 2 --tsr 6");
  REQUIRE(c.exit_code == 0);
  REQUIRE(l.exit_code == 0);
  const auto rows = parse_csv(l.out);
  // Trapezoid over [hub, elements, tip], zero at hub and tip, 2 blades (model.md §3).
  std::vector<double> r{1.0}, n{0.0};
  for (std::size_t i = 1; i < rows.size(); ++i) r.push_back(std::stod(rows[i][0])), n.push_back(std::stod(rows[i][9]));
  r.push_back(10.0), n.push_back(0.0);
  double thrust = 0.0;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) thrust += 0.5 * (n[i] + n[i + 1]) * (r[i + 1] - r[i]);
  thrust *= 2.0;
  CHECK(std::stod(parse_csv(c.out)[1][9]) == Approx(thrust).epsilon(1e-12));
}

TEST_CASE("loads without --speed solves curve's default speed of 2 m/s (issue 17)", "[cli][loads][curve][defaults]") {
  const std::string blade = q(source_path("blades/rm1.json"));
  const auto c = run_cli("curve " + blade + " --tsr 7");
  const auto l = run_cli("loads " + blade + " --tsr 7");
  INFO(l.err);
  REQUIRE(c.exit_code == 0);
  REQUIRE(l.exit_code == 0);
  const Table curve = table(c.out), loads = table(l.out);
  REQUIRE(curve.rows.size() == 1);
  CHECK(curve.number(0, "speed_mps") == 2.0);
  // Each loaded element's relative speed from its own induction at U = 2 m/s, Ω = TSR U / R (R = 10 m).
  const double U = 2.0, omega = 7.0 * U / 10.0;
  REQUIRE(loads.rows.size() == 32);
  std::size_t loaded = 0;
  for (std::size_t i = 0; i < loads.rows.size(); ++i) {
    if (loads.number(i, "F") == 0.0) continue;
    const double r = loads.number(i, "r_m"), wx = U * (1.0 - loads.number(i, "a")),
                 wy = omega * r * (1.0 + loads.number(i, "ap"));
    CHECK(loads.number(i, "inflow_speed_mps") == Approx(std::sqrt(wx * wx + wy * wy)).epsilon(1e-12));
    ++loaded;
  }
  CHECK(loaded == 30);
  // And the same point as curve's: its thrust from loads' forces (trapezoid, zero at hub and tip, 2 blades).
  std::vector<double> r{1.0}, n{0.0};
  for (std::size_t i = 0; i < loads.rows.size(); ++i) r.push_back(loads.number(i, "r_m")), n.push_back(loads.number(i, "normal_force_Npm"));
  r.push_back(10.0), n.push_back(0.0);
  double thrust = 0.0;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) thrust += 0.5 * (n[i] + n[i + 1]) * (r[i + 1] - r[i]);
  CHECK(curve.number(0, "thrust_N") == Approx(2.0 * thrust).epsilon(1e-12));
  CHECK_THAT(run_cli("loads --help").out, Catch::Contains("--speed FLOAT=2.0"));
}

TEST_CASE("curve with yaw 0 - tilt 0 and uniform current gives the axial numbers byte for byte", "[cli][curve][off_axis]") {
  const std::string base = "curve '" + source_path("blades/rm1.json") + "' --tsr 1:12:0.5 --pitch -2,0,3";
  const auto plain = run_cli(base);
  const auto explicit_axial = run_cli(base + " --yaw 0 --tilt 0 --shear uniform --azimuths 48 --skew none");
  REQUIRE(plain.exit_code == 0);
  CHECK(plain.out == explicit_axial.out);
}

TEST_CASE("curve grids over yaw and tilt with tilt the fastest index", "[cli][curve][off_axis]") {
  const auto r = run_cli("curve '" + source_path("blades/rm1.json") + "' --tsr 6 --yaw 0,15 --tilt 0,5,10");
  REQUIRE(r.exit_code == 0);
  const auto rows = parse_csv(r.out);
  REQUIRE(rows.size() == 1 + 6);
  CHECK(rows[1][4] == "0");
  CHECK(rows[1][20] == "0");
  CHECK(rows[2][20] == "5");
  CHECK(rows[4][4] == "15");
  CHECK(rows[4][20] == "0");
  for (std::size_t i = 1; i < rows.size(); ++i) CHECK(all_finite(rows[i], 17));  // margin present for RM1
}

TEST_CASE("cavitation margin is empty and explained when the polars lack cp_min", "[cli][curve][cavitation]") {
  const auto quiet = run_cli("curve '" + source_path("blades/nrel5mw.json") + "' --speed 10 --tsr 7");
  REQUIRE(quiet.exit_code == 0);
  CHECK(parse_csv(quiet.out)[1][16].empty());
  CHECK(parse_csv(quiet.out)[1][17].empty());
  CHECK(quiet.err.empty());  // not asked for: no note
  const auto asked = run_cli("curve '" + source_path("blades/nrel5mw.json") + "' --speed 10 --tsr 7 --hub-depth 90 --cavitation-sf 1.2");
  REQUIRE(asked.exit_code == 0);
  CHECK_THAT(asked.err, Catch::Contains("cavitation margin unavailable") && Catch::Contains("cp_min"));
}

TEST_CASE("loads reports sigma - cp_min and the margin at the blade position asked for", "[cli][loads][cavitation]") {
  const auto up = run_cli("loads '" + source_path("blades/rm1.json") + "' --speed 2 --tsr 6 --azimuth 0");
  const auto down = run_cli("loads '" + source_path("blades/rm1.json") + "' --speed 2 --tsr 6 --azimuth 180");
  REQUIRE(up.exit_code == 0);
  REQUIRE(down.exit_code == 0);
  const auto u = parse_csv(up.out), d = parse_csv(down.out);
  REQUIRE(u[0].size() == 16);
  CHECK(u[0][13] == "sigma");
  // Same loads in axial flow, but the outermost loaded element is 2 r deeper when pointing down:
  // σ grows by ρ g 2r / (½ρW²). (The tip node itself, F = 0, has no σ.)
  const std::size_t tip = u.size() - 2;
  const double w = std::stod(u[tip][11]), r = std::stod(u[tip][0]);
  CHECK(u[tip][9] == d[tip][9]);
  CHECK(std::stod(d[tip][13]) - std::stod(u[tip][13]) == Approx(9.81 * 2.0 * r / (0.5 * w * w)).epsilon(1e-9));
}

TEST_CASE("output to a pipe is written in place and the pipe is not replaced", "[cli][output]") {
  const std::string dir = temp_dir("cli-fifo");
  const std::string fifo = dir + "/pipe", got = dir + "/got.csv";
  REQUIRE(std::system(("mkfifo '" + fifo + "'").c_str()) == 0);
  // A reader drains the pipe in the background while the CLI writes to it with -o.
  const auto r = run_cli("curve '" + source_path("blades/rm1.json") + "' --tsr 6 -o '" + fifo + "' & cat '" + fifo + "' > '" + got +
                         "'; wait");
  std::ifstream in(got);
  std::string header;
  std::getline(in, header);
  CHECK(header == curve_header);
  CHECK(std::filesystem::is_fifo(fifo));
}
