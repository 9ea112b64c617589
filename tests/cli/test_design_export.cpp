// hydrobem design (a blade file every command accepts; bad options exit 2) and hydrobem export aerodyn
// (the round trip export → import aerodyn reproduces curve's output byte for byte).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/input_files.hpp"
#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;
using hydrobem::test::parse_csv;
using hydrobem::test::run_cli;
using hydrobem::test::slurp;
using hydrobem::test::source_path;
using hydrobem::test::temp_dir;

using hydrobem::test::q;

// The import command an export's README gives (its ```sh block, continuation lines joined), without
// the leading "hydrobem "; empty when there is none.
std::string readme_import(const std::string& note) {
  const auto start = note.find("```sh\nhydrobem ");
  if (start == std::string::npos) return "";
  std::string cmd = note.substr(start + 15, note.find("\n```", start + 6) - start - 15);
  for (std::size_t p; (p = cmd.find("\\\n")) != std::string::npos;) cmd.replace(p, 2, " ");
  return cmd;
}

// Polars relative to blades/ (design runs there): a JSON polar spanning ±180° and a CSV one that does not.
const std::string spec = "0.2:polars/naca44xx/naca4412.json,1.0:polars/naca44xx/naca4421_re1.0e6.csv";
const std::string base = "design --tsr 6 --blades 3 --tip-radius 5 --hub-radius 0.5 --airfoils " + spec;

}  // namespace

TEST_CASE("cli design: writes a blade file that loads and runs, polars relative to the output", "[cli][design]") {
  const std::string dir = temp_dir("design-ok");
  const auto r = run_cli(base + " --elements 25 -o " + q(dir + "/rotor.json"), source_path("blades"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  const auto j = nlohmann::json::parse(slurp(dir + "/rotor.json"));
  CHECK(j["schema_version"] == 1);
  CHECK(j["name"] == "rotor");
  CHECK(j["elements"] == "stations");
  CHECK_THAT(j["source"].get<std::string>(), Contains("hydrobem design --tsr 6 --blades 3") && Contains("--method schmitz"));
  CHECK(j["rotor"]["blades"] == 3);
  REQUIRE(j["stations"].size() == 25);
  CHECK(j["stations"][0]["r_m"] == 0.5);
  CHECK(j["stations"][24]["r_m"] == 5.0);
  CHECK(j["stations"][0]["airfoil"] == "naca4412");
  CHECK(j["stations"][24]["airfoil"] == "naca4421_re1.0e6");
  CHECK(j["airfoils"]["naca4412"]["file"] ==
        fs::relative(source_path("blades/polars/naca44xx/naca4412.json"), fs::canonical(dir)).generic_string());
  // Stations between r/R 0.2 and 1.0 carry blends of the two, written beside the blade file.
  int blends = 0;
  for (const auto& st : j["stations"]) {
    const std::string af = st["airfoil"];
    const double x = st["r_m"].get<double>() / 5.0;
    if (x <= 0.2) CHECK(af == "naca4412");
    if (x > 0.2 && x < 1.0) {
      ++blends;
      CHECK_THAT(af, Catch::StartsWith("naca4412_naca4421_re1.0e6_w"));
      const std::string file = j["airfoils"][af]["file"];
      CHECK(file == "rotor_airfoils/" + af + ".json");
      const auto p = nlohmann::json::parse(slurp(dir + "/" + file));
      CHECK_THAT(p["source"].get<std::string>(), Contains("hydrobem design: (1 - w) naca4412 + w naca4421_re1.0e6"));
    }
  }
  CHECK(blends == 18);  // of 25 cosine-spaced stations, 6 lie at r/R <= 0.2 and one at the tip

  // Every command that reads blade files takes it, from any working directory.
  const auto c = run_cli("curve " + q(dir + "/rotor.json") + " --tsr 4:8:1 --speed 2", "/");
  INFO(c.err);
  REQUIRE(c.exit_code == 0);
  const auto rows = parse_csv(c.out);
  REQUIRE(rows.size() == 6);
  const double cp6 = std::stod(rows[3][5]);
  CHECK(cp6 > 0.45);  // with tip loss and drag, below the ideal 0.576
  for (std::size_t i = 1; i < rows.size(); ++i) CHECK(rows[i][18] == "1");  // converged
  const auto l = run_cli("loads " + q(dir + "/rotor.json") + " --tsr 6 --speed 2", "/");
  CHECK(l.exit_code == 0);
}

TEST_CASE("cli design: a rotational correction is written to the blade, lambda the design TSR unless given", "[cli][design]") {
  const std::string dir = temp_dir("design-rc");
  REQUIRE(run_cli(base + " --rotational-correction du-selig -o " + q(dir + "/a.json"), source_path("blades")).exit_code == 0);
  REQUIRE(run_cli(base + " --rotational-correction snel --rotational-tsr 5 -o " + q(dir + "/b.json"), source_path("blades")).exit_code == 0);
  const auto a = nlohmann::json::parse(slurp(dir + "/a.json")), b = nlohmann::json::parse(slurp(dir + "/b.json"));
  CHECK(a["rotational_correction"]["method"] == "du-selig");
  CHECK(a["rotational_correction"]["tsr"] == 6.0);
  CHECK(b["rotational_correction"]["method"] == "snel");
  CHECK(b["rotational_correction"]["tsr"] == 5.0);
  CHECK_THAT(a["source"].get<std::string>(), Contains("--rotational-correction du-selig --rotational-tsr 6"));
  CHECK(run_cli("curve " + q(dir + "/a.json") + " --tsr 6").exit_code == 0);
  const auto bad = run_cli(base + " --rotational-correction airfoilprep -o " + q(dir + "/c.json"), source_path("blades"));
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("--rotational-correction"));
}

TEST_CASE("cli design: betz, a given design angle and fresh water", "[cli][design]") {
  const std::string dir = temp_dir("design-betz");
  const auto r = run_cli(base + " --method betz --alpha-design 5 --fluid freshwater --name 'Betz rotor' -o " + q(dir + "/b.json"),
                         source_path("blades"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(slurp(dir + "/b.json"));
  CHECK(j["name"] == "Betz rotor");
  CHECK(j["fluid"]["density_kgpm3"] == 998.0);
  REQUIRE(j["stations"].size() == 20);
  // θ = φ − α_d with tanφ = 2/(3 λ_r): at the tip λ_r = 6.
  const double tip_twist = j["stations"][19]["twist_deg"].get<double>();
  CHECK(tip_twist == Approx(std::atan(2.0 / 18.0) * 180.0 / M_PI - 5.0).margin(1e-9));
  CHECK(run_cli("curve " + q(dir + "/b.json") + " --tsr 6").exit_code == 0);
}

TEST_CASE("cli design: bad options exit 2 naming the option and the rule, no file written", "[cli][design][errors]") {
  const std::string dir = temp_dir("design-bad");
  const std::string out = " -o " + q(dir + "/out.json");
  const auto fails = [&](const std::string& args, const std::string& option, const std::string& rule) {
    const auto r = run_cli(args + out, source_path("blades"));
    INFO(args << "\n" << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(option) && Contains(rule));
    CHECK_FALSE(fs::exists(dir + "/out.json"));
  };
  const std::string geo = " --blades 3 --tip-radius 5 --hub-radius 0.5 --airfoils " + spec;
  fails("design --tsr 0" + geo, "command line: --tsr", "must lie within (0, 100] (got 0)");
  fails("design --tsr 6 --blades 0 --tip-radius 5 --hub-radius 0.5 --airfoils " + spec, "--blades", "[1, 100]");
  fails("design --tsr 6 --blades 3 --tip-radius 5 --hub-radius 5 --airfoils " + spec, "--hub-radius", "< the tip radius 5 m");
  fails("design --tsr 6 --blades 3 --tip-radius 5 --hub-radius 0 --airfoils " + spec, "--hub-radius", "must be > 0");
  fails("design --tsr 6 --blades 3 --tip-radius 600 --hub-radius 0.5 --airfoils " + spec, "--tip-radius", "(0, 500]");
  fails(base + " --elements 2", "--elements", "[3, 1000]");
  fails(base + " --alpha-design steep", "--alpha-design", "best-ld or an angle");
  fails(base + " --alpha-design 95", "--alpha-design", "(-90, 90)");
  fails(base + " --alpha-design -8", "--airfoils", "must be > 0");
  fails(base + " --method glauert", "--method", "glauert");
  fails(base + " --fluid mud", "--fluid", "mud");
  const std::string head = "design --tsr 6 --blades 3 --tip-radius 5 --hub-radius 0.5 --airfoils ";
  fails(head + "polars/naca44xx/naca4412.json", "--airfoils", "expected r/R:polar-file");
  fails(head + "0.5:polars/naca44xx/naca4412.json,", "--airfoils", "expected r/R:polar-file");
  fails(head + "0.5:no_such.json", "--airfoils", "no such polar file 'no_such.json'");
  fails(head + "0.8:polars/naca44xx/naca4412.json,0.3:polars/naca44xx/naca4421.json", "--airfoils",
        "r/R must be strictly increasing (got 0.3) (polars/naca44xx/naca4421.json)");
  fails(head + "1.5:polars/naca44xx/naca4412.json", "--airfoils", "r/R must lie within [0, 1]");
  fails("design --tsr 0.3 --blades 1 --tip-radius 5 --hub-radius 0.5 --airfoils " + spec, "--tsr", "exceeds the tip radius");
  fails("design --blades 3 --tip-radius 5 --hub-radius 0.5 --airfoils " + spec, "--tsr", "required");
  {  // blends are written beside the blade file, so it cannot go to standard output
    const auto r = run_cli(base + " -o -", source_path("blades"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--output") && Contains("give a file"));
    CHECK(r.out.empty());
  }

  {  // every problem at once
    const auto r = run_cli("design --tsr -1 --blades 0 --tip-radius 5 --hub-radius 0.5 --elements 1 --airfoils " + spec + out,
                           source_path("blades"));
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 3);
  }
}

TEST_CASE("cli export aerodyn: the round trip through import aerodyn reproduces curve byte for byte", "[cli][export]") {
  for (const std::string b : {"rm1", "nrel5mw"}) {
    INFO(b);
    const std::string dir = temp_dir("export-" + b);
    const auto e = run_cli("export aerodyn " + q(source_path("blades/" + b + ".json")) + " -o " + q(dir + "/ad"));
    INFO(e.err);
    REQUIRE(e.exit_code == 0);
    CHECK(e.err.empty());
    const std::string dat = slurp(dir + "/ad/" + b + "_AeroDyn_Blade.dat");
    CHECK(dat.rfind("------- AERODYN v15", 0) == 0);
    CHECK_THAT(dat, Contains("BlSpn   BlCrvAC   BlSwpAC   BlCrvAng   BlTwist   BlChord   BlAFID"));
    const std::string note = slurp(dir + "/ad/" + b + "_README.md");
    CHECK_THAT(note, Contains(b == "rm1" ? "- blades: 2" : "- blades: 3"));
    CHECK_THAT(note, Contains(b == "rm1" ? "- hub radius: 1 m" : "- hub radius: 1.5 m"));
    CHECK_THAT(note, Contains("- precone: 0 deg"));
    // The NREL 5-MW stations are element centres: AeroDyn's root and tip nodes are added.
    CHECK_THAT(dat, Contains(b == "rm1" ? "  32   NumBlNds" : "  19   NumBlNds"));

    // The note's own import command, run in the export directory.
    const std::string cmd = readme_import(note);
    REQUIRE_FALSE(cmd.empty());
    const auto imp = run_cli(cmd, dir + "/ad");
    INFO(cmd << "\n" << imp.err);
    REQUIRE(imp.exit_code == 0);

    for (const std::string flags : {"", " --speed 1.7 --tsr 2:11:0.25 --pitch -2:6:2", " --tsr 4,7 --yaw 0,20 --high-induction spera"}) {
      INFO(flags);
      const auto orig = run_cli("curve " + q(source_path("blades/" + b + ".json")) + flags);
      const auto back = run_cli("curve " + q(dir + "/ad/" + b + ".json") + flags);
      REQUIRE(orig.exit_code == 0);
      REQUIRE(back.exit_code == 0);
      CHECK(parse_csv(orig.out).size() > 2);
      CHECK(back.out == orig.out);
    }
  }
}

TEST_CASE("cli export aerodyn: a designed blade round-trips too - and what AeroDyn cannot carry is said", "[cli][export]") {
  const std::string dir = temp_dir("export-design");
  REQUIRE(run_cli(base + " -o " + q(dir + "/d.json"), source_path("blades")).exit_code == 0);
  const auto e = run_cli("export aerodyn d.json -o ad", dir);
  INFO(e.err);
  REQUIRE(e.exit_code == 0);
  CHECK(fs::exists(dir + "/ad/naca4412.dat"));
  CHECK(fs::exists(dir + "/ad/naca4421_re1.0e6.dat"));
  const auto blade = nlohmann::json::parse(slurp(dir + "/d.json"));
  std::size_t dat = 0;
  for (const auto& f : fs::directory_iterator(dir + "/ad")) dat += f.path().extension() == ".dat";
  CHECK(dat == blade["airfoils"].size() + 1);  // every airfoil (blends included) and the blade file
  const std::string cmd = readme_import(slurp(dir + "/ad/d_README.md"));
  REQUIRE_FALSE(cmd.empty());
  const auto imp = run_cli(cmd, dir + "/ad");
  INFO(imp.err);
  REQUIRE(imp.exit_code == 0);
  const auto a = run_cli("curve d.json --tsr 3:9:0.5", dir), b = run_cli("curve ad/d.json --tsr 3:9:0.5", dir);
  REQUIRE(a.exit_code == 0);
  CHECK(b.out == a.out);

  // bahaj2007.json has interpolated elements and one polar: exported, with a warning that the stations
  // become AeroDyn's elements.
  const auto w = run_cli("export aerodyn " + q(source_path("blades/bahaj2007.json")) + " -o " + q(dir + "/bahaj"));
  CHECK(w.exit_code == 0);
  CHECK_THAT(w.err, Contains("not carried over: the interpolated analysis elements (50)"));
  CHECK_THAT(slurp(dir + "/bahaj/bahaj2007_README.md"), Contains("not carried over: the interpolated"));

  {  // bad input exits 2
    const auto r = run_cli("export aerodyn no_such.json -o ad2", dir);
    CHECK(r.exit_code == 2);
    CHECK_FALSE(fs::exists(dir + "/ad2"));
    hydrobem::test::write_text(dir + "/file", "x");
    const auto f = run_cli("export aerodyn d.json -o file", dir);
    CHECK(f.exit_code == 2);
    CHECK_THAT(f.err, Contains("-o") && Contains("not a directory"));
    CHECK(run_cli("export", dir).exit_code != 0);
  }
}
