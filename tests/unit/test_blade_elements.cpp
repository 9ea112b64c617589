// The blade file's "elements": "stations" (declared), no key (stations by default) or a spec, read,
// rejected and written back (model.md §2).
#include <catch2/catch.hpp>

#include "hydrobem/geometry/rotor.hpp"
#include "hydrobem/io/blade_file.hpp"
#include "../support/input_files.hpp"

using hydrobem::Elements;
using hydrobem::io::read_blade_file;
using namespace hydrobem::test;
using nlohmann::json;

namespace {

// blades/bahaj2007.json with absolute polar paths and the given "elements" (null: no key), read back.
std::pair<std::filesystem::path, Outcome> load_with(const std::string& name, const json& elements) {
  json j = shipped_blade_json("bahaj2007.json");
  j.erase("elements");
  if (!elements.is_null()) j["elements"] = elements;
  const auto path = write_temp("blade-elements", name, "blade.json", j.dump(2));
  return {path, capture([&] { read_blade_file(path.string()); })};
}

hydrobem::io::BladeFile read_with(const std::string& name, const json& elements) {
  json j = shipped_blade_json("bahaj2007.json");
  j.erase("elements");
  if (!elements.is_null()) j["elements"] = elements;
  return read_blade_file(write_temp("blade-elements", name, "blade.json", j.dump(2)).string());
}

}  // namespace

TEST_CASE("blade file: \"elements\" says stations by declaration - by default - or a spec", "[io][blade_file][elements]") {
  const auto declared = read_with("stations", "stations");
  CHECK(declared.blade.elements.source == Elements::Source::stations);
  CHECK(declared.blade.elements.stated());
  CHECK_FALSE(declared.blade.elements.interpolated());
  const auto by_default = read_with("default", nullptr);
  CHECK(by_default.blade.elements.source == Elements::Source::stations_by_default);
  CHECK_FALSE(by_default.blade.elements.stated());
  const auto spec = read_with("spec", {{"count", 24}, {"spacing", "cosine"}});
  REQUIRE(spec.blade.elements.interpolated());
  CHECK(spec.blade.elements.spec.count == 24);
  CHECK(spec.blade.elements.spec.spacing == hydrobem::Spacing::cosine);
  // Either way of saying "stations" gives the stations as elements.
  CHECK(hydrobem::make_rotor(declared.blade).elements.size() == 9);
  CHECK(hydrobem::make_rotor(by_default.blade).elements.size() == 9);
  CHECK(hydrobem::make_rotor(spec.blade).elements.size() == 24);
}

TEST_CASE("blade file: bad \"elements\" values name /elements and the rule", "[io][blade_file][elements]") {
  SECTION("another string") {
    const auto [path, o] = load_with("bad-string", "nodes");
    CHECK_PROBLEM(path, o, "/elements", "must be \"stations\" or an object");
    CHECK_THAT(o.what, Catch::Contains("nodes"));
  }
  SECTION("a number") {
    const auto [path, o] = load_with("bad-number", 40);
    CHECK_PROBLEM(path, o, "/elements", "must be \"stations\" or an object");
  }
  SECTION("an unknown key in the spec") {
    const auto [path, o] = load_with("bad-key", {{"count", 40}, {"kind", "uniform"}});
    REQUIRE(o.threw);
    CHECK_THAT(o.what, Catch::Contains("/elements/kind"));
  }
  SECTION("count beyond 10000") {
    const auto [path, o] = load_with("bad-count", {{"count", 10001}});
    CHECK_PROBLEM(path, o, "/elements/count", "must lie within [1, 10000]");
  }
}

TEST_CASE("blade file: blade_file_json writes \"elements\" as it was read", "[io][blade_file][elements]") {
  for (const json& e : {json("stations"), json(nullptr), json({{"count", 24}, {"spacing", "cosine"}})}) {
    INFO(e.dump());
    const auto a = read_with("write", e);
    const json written = json::parse(hydrobem::io::blade_file_json(a));
    if (e.is_null()) CHECK_FALSE(written.contains("elements"));
    else CHECK(written.at("elements") == e);
  }
}
