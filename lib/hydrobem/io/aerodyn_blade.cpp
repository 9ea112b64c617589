#include "hydrobem/io/aerodyn_blade.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/output.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::io {

std::vector<AeroDynNode> read_aerodyn_blade(const std::string& path) {
  const auto lines = split_lines(read_text_file(path));
  // "N  NumBlNds ..." then a column-name line, a units line and N rows.
  std::size_t li = 0;
  int n = -1;
  for (; li < lines.size(); ++li) {
    const auto t = tokens(lines[li]);
    if (t.size() >= 2 && lower(t[1]) == "numblnds") {
      const auto v = parse_number(t[0]);
      if (!v || !(*v >= 1 && *v <= 100000) || *v != std::floor(*v))
        throw InputError(path, "line " + std::to_string(li + 1), "NumBlNds must be an integer >= 1 (and at most 100000)");
      n = static_cast<int>(*v);
      ++li;
      break;
    }
  }
  if (n < 0) throw InputError(path, "", "keyword NumBlNds not found (is this an AeroDyn v15 blade file?)");
  if (li >= lines.size()) throw InputError(path, "line " + std::to_string(li), "missing the column-name line");
  const auto names = tokens(lines[li]);
  int c_span = -1, c_twist = -1, c_chord = -1, c_af = -1;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string nm = lower(names[i]);
    if (nm == "blspn") c_span = static_cast<int>(i);
    else if (nm == "bltwist") c_twist = static_cast<int>(i);
    else if (nm == "blchord") c_chord = static_cast<int>(i);
    else if (nm == "blafid") c_af = static_cast<int>(i);
  }
  if (c_span < 0 || c_twist < 0 || c_chord < 0 || c_af < 0)
    throw InputError(path, "line " + std::to_string(li + 1), "expected columns BlSpn, BlTwist, BlChord and BlAFID");
  li += 2;  // names and units
  Problems p;
  std::vector<AeroDynNode> nodes;
  for (int k = 0; k < n; ++k, ++li) {
    const std::string where = "line " + std::to_string(li + 1);
    if (li >= lines.size()) {
      p.add(where, "file ends after " + std::to_string(k) + " of NumBlNds = " + std::to_string(n) + " nodes");
      break;
    }
    const auto t = tokens(lines[li]);
    const auto num = [&](int c, const char* name) {
      const auto v = c < static_cast<int>(t.size()) ? parse_number(t[c]) : std::nullopt;
      if (!v) p.add(where, std::string(name) + " is missing or not a finite number");
      return v;
    };
    // Physical ranges as for blade files (README, "Ranges"): a blade up to 500 m, a twist within a turn.
    const auto ranged = [&](std::optional<double> v, const char* name, double lo, double hi, bool open_low) {
      if (v && !((open_low ? *v > lo : *v >= lo) && *v <= hi))
        p.add(where, std::string(name) + " must lie within " + (open_low ? "(" : "[") + message_number(lo) + ", " + message_number(hi) + "] (got " + message_number(*v) + ")");
      return v.value_or(0.0);
    };
    AeroDynNode node;
    node.span = ranged(num(c_span, "BlSpn"), "BlSpn (m)", 0.0, 500.0, false);
    node.twist = ranged(num(c_twist, "BlTwist"), "BlTwist (deg)", -180.0, 180.0, false) * deg;
    node.chord = ranged(num(c_chord, "BlChord"), "BlChord (m)", 0.0, 500.0, true);
    const double af = num(c_af, "BlAFID").value_or(0.0);
    const bool af_ok = af >= 1 && af <= 10000 && af == std::floor(af);
    if (!af_ok) p.add(where, "BlAFID must be an integer >= 1 (and at most 10000; got " + message_number(af) + ")");
    node.airfoil_id = af_ok ? static_cast<int>(af) : 0;
    node.line = static_cast<int>(li + 1);
    nodes.push_back(node);
  }
  p.throw_if_any(path);
  return nodes;
}

std::string aerodyn_blade_text(const std::vector<AeroDynNode>& nodes, const std::string& description) {
  std::string o = "------- AERODYN v15.00.* BLADE DEFINITION INPUT FILE -------------------------------------\n";
  o += description + "\n";
  o += "======  Blade Properties =================================================================\n";
  o += "  " + std::to_string(nodes.size()) + "   NumBlNds    - Number of blade nodes used in the analysis (-)\n";
  o += "  BlSpn   BlCrvAC   BlSwpAC   BlCrvAng   BlTwist   BlChord   BlAFID\n";
  o += "  (m)     (m)       (m)       (deg)      (deg)     (m)       (-)\n";
  for (const auto& n : nodes) {
    std::string row = "  ";
    append_number(row, n.span);
    row += "  0  0  0  ";
    append_number(row, degrees_reading_back(n.twist));
    row += "  ";
    append_number(row, n.chord);
    o += row + "  " + std::to_string(n.airfoil_id) + "\n";
  }
  return o;
}

double span_reading_back(double h, double r) {
  // The spans near r − h are no coarser than the radii near r (0 <= h <= r), so some of them add to r;
  // of those the shortest is written (1.3667, not 1.3666999999999998).
  const double guess = r - h;
  double best = guess;
  std::size_t best_len = 0;
  double s = guess;
  for (int k = 0; k < 8; ++k) s = std::nextafter(s, -HUGE_VAL);
  for (int k = 0; k <= 16; ++k, s = std::nextafter(s, HUGE_VAL)) {
    if (!(s >= 0.0) || h + s != r) continue;
    std::string text;
    append_number(text, s);
    if (best_len == 0 || text.size() < best_len || (text.size() == best_len && std::fabs(s - guess) < std::fabs(best - guess)))
      best = s, best_len = text.size();
  }
  return best + 0.0;
}

}  // namespace hydrobem::io
