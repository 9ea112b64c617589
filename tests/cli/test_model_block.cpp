// A blade file's "model" block (issue 17 part 3): the switches a rotor was fitted under are every solving
// command's defaults; flags given override them. The reference for the thesis rotor is the thesis' own
// Table 5 (studies/thesis-reproduction/data/table5.csv), not our output.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.hpp"

using namespace hydrobem::test;

namespace {

const std::string snmrec = q(source_path("blades/snmrec-3m.json"));

// tsr → (cp, ct) from a CSV with those columns.
std::map<double, std::pair<double, double>> by_tsr(const std::string& csv) {
  const auto rows = parse_csv(csv);
  REQUIRE(rows.size() > 1);
  REQUIRE(rows[0] == std::vector<std::string>{"tsr", "cp", "ct"});
  std::map<double, std::pair<double, double>> m;
  for (std::size_t i = 1; i < rows.size(); ++i) m[std::stod(rows[i][0])] = {std::stod(rows[i][1]), std::stod(rows[i][2])};
  return m;
}

std::string curve(const std::string& blade, const std::string& flags, const std::string& tsr = "1:8.5:0.25") {
  const CliResult r = run_cli("curve " + blade + " --speed 1.6 --tsr " + tsr + " --columns tsr,cp,ct --format csv " + flags);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return r.out;
}

}  // namespace

TEST_CASE("curve reproduces the thesis' Table 5 on blades/snmrec-3m.json without flags", "[cli][model]") {
  std::ifstream in(source_path("studies/thesis-reproduction/data/table5.csv"));
  REQUIRE(in);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto rows = parse_csv(text);
  REQUIRE(rows[0] == std::vector<std::string>{"tsr", "cp", "ct", "cq"});
  std::string tsrs;  // the table's own TSRs from 1 to 8.5 (0.25 apart, and the design point 4.1)
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (const double t = std::stod(rows[i][0]); t >= 1.0 && t <= 8.5) tsrs += (tsrs.empty() ? "" : ",") + rows[i][0];
  const auto ours = by_tsr(curve(snmrec, "", tsrs));
  int compared = 0;
  double worst = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double tsr = std::stod(rows[i][0]), cp = std::stod(rows[i][1]);
    if (tsr < 1.0 || tsr > 8.5) continue;
    REQUIRE(ours.count(tsr) == 1);
    INFO("TSR " << tsr << ": Cp " << ours.at(tsr).first << ", thesis " << cp);
    CHECK(std::fabs(ours.at(tsr).first - cp) < 0.01);
    worst = std::max(worst, std::fabs(ours.at(tsr).first - cp));
    ++compared;
  }
  CHECK(compared == 32);
  WARN("worst |dCp| against Table 5: " << worst);
}

TEST_CASE("the model block's switches are defaults: flags equal to them change nothing, others override them", "[cli][model]") {
  const std::string plain = curve(snmrec, "");
  // The block says no hub loss and Spera's correction: naming them changes no byte.
  CHECK(curve(snmrec, "--no-hub-loss --high-induction spera") == plain);
  // Overriding either changes the table; overriding both gives the table of a copy without the block.
  const std::string hub = curve(snmrec, "--hub-loss"), buhl = curve(snmrec, "--high-induction buhl");
  CHECK(hub != plain);
  CHECK(buhl != plain);
  const std::string dir = temp_dir("model-block");
  {
    std::ifstream in(source_path("blades/snmrec-3m.json"));
    nlohmann::json j = nlohmann::json::parse(in);
    REQUIRE(j.erase("model") == 1);
    for (auto& [name, airfoil] : j["airfoils"].items())  // the polars stay the shipped ones
      airfoil["file"] = source_path("blades/" + airfoil["file"].get<std::string>());
    std::ofstream(dir + "/bare.json") << j.dump(2);
  }
  const std::string bare = q(dir + "/bare.json");
  CHECK(curve(bare, "") == curve(snmrec, "--hub-loss --high-induction buhl"));
  CHECK(curve(bare, "--no-hub-loss --high-induction spera") == plain);
  // --X and --no-X together are refused.
  const CliResult both = run_cli("curve " + snmrec + " --tip-loss --no-tip-loss");
  CHECK(both.exit_code != 0);
  CHECK(both.err.find("excludes") != std::string::npos);
}

TEST_CASE("--help says where the model switches' defaults come from", "[cli][model]") {
  for (const char* command : {"curve", "loads", "power-curve"}) {
    const CliResult r = run_cli(std::string(command) + " --help");
    INFO(command);
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("the blade file's \"model\" block") != std::string::npos);
    CHECK(r.out.find("--no-hub-loss") != std::string::npos);
    CHECK(r.out.find("--hub-loss") != std::string::npos);
  }
}
