#include "hydrobem/io/value_list.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>

#include "hydrobem/io/text.hpp"

namespace hydrobem::io {

namespace {

// Digits after the decimal point of a plain decimal ("0.25" → 2, "3" → 0); −1 with an exponent.
int decimals(std::string_view t) {
  if (t.find_first_of("eE") != std::string_view::npos) return -1;
  const auto dot = t.find('.');
  return dot == std::string_view::npos ? 0 : static_cast<int>(t.size() - dot - 1);
}

ValueList failed(std::string why) { return {{}, std::move(why)}; }

}  // namespace

ValueList parse_value_list(const std::string& text) {
  constexpr std::size_t max_values = 10'000'000;
  const auto number = [&](std::string_view t, std::string& why) {
    const auto v = parse_number(t);
    if (!v && why.empty()) why = "'" + std::string(t) + "' is not a finite number (in '" + text + "')";
    return v.value_or(0.0);
  };
  std::string why;
  if (text.find(':') != std::string::npos) {
    const auto parts = tokens(text, ":");
    if (parts.size() != 3 || text.front() == ':' || text.back() == ':') return failed("a range is start:stop:step (got '" + text + "')");
    const double a = number(parts[0], why), b = number(parts[1], why), h = number(parts[2], why);
    if (!why.empty()) return failed(why);
    if (!(h > 0.0)) return failed("the step of '" + text + "' must be > 0");
    if (b < a) return failed("the stop of '" + text + "' must be >= its start");
    const double n = std::floor((b - a) / h + 1e-9) + 1.0;
    if (n > max_values) return failed("'" + text + "' has more than 10^7 values");
    const int d = std::max(decimals(parts[0]), decimals(parts[2]));
    const double scale = std::pow(10.0, d);
    std::vector<double> v(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double x = a + static_cast<double>(i) * h;
      v[i] = d >= 0 && std::fabs(x) * scale < 1e15 ? std::round(x * scale) / scale : x;
    }
    return {std::move(v), {}};
  }
  std::vector<double> v;
  for (const auto t : tokens(text, ",")) {
    v.push_back(number(t, why));
    if (!why.empty()) return failed(why);
  }
  if (v.empty() || text.back() == ',' || text.front() == ',' || text.find(",,") != std::string::npos)
    return failed("expected start:stop:step, a,b,c or one number (got '" + text + "')");
  return {std::move(v), {}};
}

}  // namespace hydrobem::io
