// Reports of bad input stay readable whatever the input (issue 18): a 10^5-row table with bad rows printed
// 99 900 lines, a 10^5-element array one 1 MB line. At most 20 problems a file are reported, then a count of
// the rest; a long message keeps its head and tail around a count of what was left out.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "hydrobem/core/error.hpp"

using Catch::Contains;
using hydrobem::InputError;
using hydrobem::message_excerpt;
using hydrobem::Problem;

TEST_CASE("message_excerpt: short text unchanged, long text cut in the middle with the count", "[core][error]") {
  CHECK(message_excerpt("must be > 0 (got -1)") == "must be > 0 (got -1)");
  const std::string exact(600, 'a');
  CHECK(message_excerpt(exact) == exact);
  const std::string text = "must be [lower, upper] (got " + std::string(100000, '7') + ") the end";
  const std::string cut = message_excerpt(text);
  CHECK(cut.size() < 650);
  CHECK(cut.rfind("must be [lower, upper] (got 777", 0) == 0);  // the rule and the value's start
  CHECK_THAT(cut, Contains("7 ... (" + std::to_string(text.size() - 400 - 200) + " more characters) ... 7"));
  CHECK(cut.substr(cut.size() - 9) == ") the end");
  // Cut between characters: after one ASCII byte every "é" (two bytes) starts at an odd offset, so the plain
  // cut at 400 would split one.
  std::string utf8 = "a";
  for (int k = 0; k < 500; ++k) utf8 += "\xC3\xA9";
  const std::string u = message_excerpt(utf8);
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto c = static_cast<unsigned char>(u[i]);
    if (c == 0xC3) CHECK((i + 1 < u.size() && static_cast<unsigned char>(u[i + 1]) == 0xA9));
    if (c == 0xA9) CHECK((i > 0 && static_cast<unsigned char>(u[i - 1]) == 0xC3));
  }
  CHECK_THAT(u, Contains(" ... (") && Contains(" more characters) ... "));
}

TEST_CASE("InputError: at most 20 problems a file are reported, then how many more; problems() keeps them all", "[core][error]") {
  std::vector<Problem> list;
  for (int k = 1; k <= 99900; ++k) list.push_back({"line " + std::to_string(k + 1), "cp must be a finite number (got 'x')", {}});
  for (int k = 1; k <= 3; ++k) list.push_back({"/airfoils/" + std::to_string(k), "no such polar file", "blade.json"});
  const InputError e("fit.csv", list);
  CHECK(e.problems().size() == 99903);
  const auto r = e.reported();
  REQUIRE(r.size() == 24);  // 20 of fit.csv, its count, blade.json's 3
  CHECK(r[19].where == "line 21");
  CHECK(r[20].file == "fit.csv");
  CHECK(r[20].where.empty());
  CHECK(r[20].message == "... and 99880 more problems (the first 20 are shown)");
  CHECK(r[21].file == "blade.json");
  const std::string what = e.what();
  CHECK(std::count(what.begin(), what.end(), '\n') == 23);
  CHECK_THAT(what, Contains("fit.csv: ... and 99880 more problems (the first 20 are shown)\nblade.json: /airfoils/1: no such polar file"));
  CHECK(what.size() < 2000);
}

TEST_CASE("InputError: each reported message and pointer is shortened, the problem itself kept whole", "[core][error]") {
  const InputError e("case.json", "/" + std::string(5000, 'k'), "unknown key (got " + std::string(100000, 'v') + ")");
  CHECK(e.problems().front().message.size() > 100000);
  const auto r = e.reported();
  REQUIRE(r.size() == 1);
  CHECK(r[0].where.size() < 250);
  CHECK(r[0].message.size() < 650);
  CHECK_THAT(r[0].message, Contains("more characters) ... vvv"));
  CHECK(std::string(e.what()).size() < 1000);
}
