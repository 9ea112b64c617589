#include "hydrobem/io/resource_file.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include "hydrobem/core/error.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::io {

Resource read_resource_histogram(const std::string& path) {
  const auto lines = split_lines(read_text_file(path));
  const std::size_t head = first_content_line(lines);
  if (head == lines.size()) throw InputError(path, "line 1", "empty file: expected the header speed_mps,probability");
  const auto h = fields(lines[head]);
  if (h.size() != 2 || lower(h[0]) != "speed_mps" || (lower(h[1]) != "probability" && lower(h[1]) != "hours"))
    throw InputError(path, "line " + std::to_string(head + 1), "the header must be speed_mps,probability or speed_mps,hours");
  Problems p;
  Resource r;
  r.kind = Resource::Kind::histogram;
  double total = 0.0;
  for (std::size_t li = head + 1; li < lines.size(); ++li) {
    if (tokens(lines[li]).empty()) continue;
    const auto f = fields(lines[li]);
    const std::string where = "line " + std::to_string(li + 1);
    const auto u = f.size() == 2 ? parse_number(f[0]) : std::nullopt;
    const auto w = f.size() == 2 ? parse_number(f[1]) : std::nullopt;
    if (!u || !w) {
      p.add(where, "expected two finite numbers");
      continue;
    }
    // Physical ranges (README, "Ranges"): speeds of any current; a probability is a fraction; hours of
    // up to a century of record.
    const bool hours = lower(h[1]) == "hours";
    const double w_max = hours ? 1e6 : 1.0;
    if (*u < 0.0) p.add(where, "speed_mps must be >= 0");
    else if (*u > 100.0) p.add(where, "speed_mps must be <= 100 (got " + message_number(*u) + ")");
    if (*w < 0.0) p.add(where, lower(h[1]) + " must be >= 0");
    else if (*w > w_max) p.add(where, lower(h[1]) + " must be <= " + message_number(w_max) + (hours ? "" : " (a fraction, not a percentage)") + " (got " + message_number(*w) + ")");
    r.speed.push_back(*u);
    r.probability.push_back(*w);
    total += *w;
  }
  if (r.speed.empty() && p.empty()) p.add("line " + std::to_string(head + 2), "no rows");
  else if (p.empty() && !(total > 0.0)) p.add("line " + std::to_string(head + 2), "the " + lower(h[1]) + " must not all be 0");
  p.throw_if_any(path);
  for (double& w : r.probability) w /= total;
  return r;
}

namespace {
[[noreturn]] void refuse(const std::string& option, const std::string& rule) { throw InputError("command line", option, rule); }
}  // namespace

Resource parse_resource_spec(const std::string& text, const std::string& option) {
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  if (colon != std::string::npos && (kind == "weibull" || kind == "rayleigh")) {
    std::vector<double> v;
    const std::string parameters = text.substr(colon + 1);  // named: the tokens view it (ASan's use-after-scope)
    for (const auto t : tokens(parameters, ",")) {
      const auto x = parse_number(t);
      if (!x || !(*x > 0.0)) refuse(option, "parameters must be numbers > 0 (got '" + text + "')");
      v.push_back(*x);
    }
    // Beyond these ranges the density under- or overflows (a NaN energy).
    const auto within = [&](double x, double lo, double hi, const std::string& what) {
      if (!(x >= lo && x <= hi))
        refuse(option, what + " must lie within [" + message_number(lo) + ", " + message_number(hi) + "] (got " + message_number(x) + ")");
    };
    if (kind == "weibull" && v.size() == 2) {
      within(v[0], resource_shape_min, resource_shape_max, "the Weibull shape K");
      within(v[1], resource_speed_min_mps, resource_speed_max_mps, "the Weibull scale C (m/s)");
      return Resource::weibull(v[0], v[1]);
    }
    if (kind == "rayleigh" && v.size() == 1) {
      within(v[0], resource_speed_min_mps, resource_speed_max_mps, "the Rayleigh mean (m/s)");
      return Resource::rayleigh(v[0]);
    }
    refuse(option, "expected weibull:K,C or rayleigh:MEAN (got '" + text + "')");
  }
  return read_resource_histogram(text);
}

std::optional<TideSpec> parse_tide_spec(const std::string& text, const std::string& option) {
  if (text.rfind("tide:", 0) != 0) return std::nullopt;
  TideSpec t;
  const std::string rest = text.substr(5);
  const auto comma = rest.rfind(",step=");
  t.file = rest.substr(0, comma);
  if (comma != std::string::npos) {
    const auto step = parse_number(std::string_view(rest).substr(comma + 6));
    // A minute resolves the fastest constituent (M6, 4.1 h) finely and keeps a year's record at 526 000 samples.
    if (!step || !(*step >= 60.0 && *step <= 86400.0))
      refuse(option, "a tide's step=S must be a number of seconds in [60, 86400] (got '" + text + "')");
    t.step = *step;
  }
  if (t.file.empty()) refuse(option, "expected tide:FILE[,step=S] (got '" + text + "')");
  return t;
}

}  // namespace hydrobem::io
