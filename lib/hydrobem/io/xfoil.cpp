#include "hydrobem/io/xfoil.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/subprocess.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::io {

namespace fs = std::filesystem;

// Columns are located by the dashed line under the header (XFoil writes fixed-width fields) and named by
// the header.
std::vector<XfoilRow> parse_polar_save(const std::string& text) {
  const auto lines = split_lines(text);
  std::size_t dash = lines.size();
  for (std::size_t i = 1; i < lines.size() && dash == lines.size(); ++i)
    if (lines[i].find("------") != std::string::npos && lines[i].find_first_not_of(" -") == std::string::npos) dash = i;
  if (dash == lines.size()) return {};
  std::vector<std::size_t> ends;  // last column of each dash group
  for (std::size_t c = 0; c < lines[dash].size(); ++c)
    if (lines[dash][c] == '-' && (c + 1 == lines[dash].size() || lines[dash][c + 1] != '-')) ends.push_back(c);
  const auto names = tokens(lines[dash - 1]);
  if (names.size() != ends.size()) throw std::runtime_error("xfoil: unexpected polar file header: " + lines[dash - 1]);
  std::map<std::string, std::size_t> col;
  for (std::size_t j = 0; j < names.size(); ++j) col[lower(names[j])] = j;
  for (const char* need : {"alpha", "cl", "cd", "cm", "cpmin"})
    if (!col.count(need)) throw std::runtime_error(std::string("xfoil: polar file has no ") + need + " column");
  std::vector<XfoilRow> rows;
  for (std::size_t i = dash + 1; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    const auto field = [&](const char* name) -> std::optional<double> {
      const std::size_t j = col.at(name), from = j == 0 ? 0 : ends[j - 1] + 1;
      if (from >= l.size()) return std::nullopt;
      const auto t = tokens(std::string_view(l).substr(from, ends[j] + 1 - from));
      return t.size() == 1 ? parse_number(t[0]) : std::nullopt;
    };
    const auto a = field("alpha"), cl = field("cl"), cd = field("cd"), cm = field("cm"), cp = field("cpmin");
    if (a && cl && cd && cm && cp && *cd > 0.0) rows.push_back({*a, *cl, *cd, *cm, *cp});
  }
  return rows;
}

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string tail(const std::string& text, std::size_t lines) {
  std::size_t pos = text.size();
  for (std::size_t n = 0; pos > 0 && n <= lines; ) if (text[--pos] == '\n') ++n;
  return text.substr(pos == 0 ? 0 : pos + 1);
}

// The end of XFoil's output for an error message; after a crash, what preceded the backtrace.
std::string log_excerpt(const std::string& log) {
  const auto crash = log.find("Program received signal");
  if (crash == std::string::npos) return tail(log, 12);
  return tail(log.substr(0, crash), 8) + "XFoil crashed: " + log.substr(crash, log.find('\n', crash) - crash);
}

// One stretch of the polar: optional boundary-layer re-initialisation, then ALFA at each angle.
struct Segment {
  bool reinit = false;
  std::vector<double> alpha_deg;
};

// What a missing or broken X display looks like in XFoil's log, as the cause and the command that
// fixes it; "" when the log shows none. Debian's XFoil draws with X11 even headless: PPAR opens a window
// and its core fonts, which a minimal Xvfb does not have without xfonts-base.
std::string display_problem(const std::string& log, bool under_xvfb) {
  const std::string l = lower(log);
  const auto has = [&](const char* s) { return l.find(s) != std::string::npos; };
  const std::string install = "`apt-get install xvfb xauth xfonts-base`";
  const auto x_error = l.find("x error of failed request");
  const std::string said = x_error == std::string::npos ? "" : " (" + log.substr(x_error, log.find('\n', x_error) - x_error) + ")";
  if (has("x_openfont") || (x_error != std::string::npos && has("badname")))
    return "XFoil could not open the X fonts it draws with" + said + ": install them with `apt-get install xfonts-base`";
  if (has("xauth command not found")) return "xvfb-run needs xauth: install it with `apt-get install xauth`";
  if (has("xvfb failed to start"))
    return "the virtual X display did not start (xvfb-run: Xvfb failed to start, 3 tries): install or repair it with " + install;
  if (has("cannot open display")) {
    if (under_xvfb) return "XFoil could not open the virtual X display of xvfb-run: install or repair it with " + install;
    const char* d = std::getenv("DISPLAY");
    return std::string("XFoil could not open the X display DISPLAY='") + (d ? d : "") +
           "': start an X server there, or install Xvfb (hydrobem then runs XFoil under xvfb-run) with " + install;
  }
  if (x_error != std::string::npos) return "XFoil's X display failed" + said + "; XFoil under Xvfb needs " + install;
  return "";
}

std::atomic<int> display_counter{0};

// Runs the segments in as many XFoil processes as it takes: after a crash (Debian's XFoil traps
// floating-point exceptions) the segments after the one that was running go to a fresh process.
// Returns the rows of each segment; `log` receives the last process's output. Running out of time is
// an error unless `timed_out` is given: it is then set, and the segments not reached give no rows.
std::vector<std::vector<XfoilRow>> run_segments(const XfoilRequest& rq, const std::string& airfoil_cmd,
                                           const std::string& airfoil_file, const std::vector<Segment>& segs,
                                           std::string& log, std::string& version, bool* timed_out = nullptr) {
  const std::string xfoil = find_on_path("xfoil"), xvfb = find_on_path("xvfb-run");
  std::vector<std::vector<XfoilRow>> out(segs.size());
  std::size_t first = 0;
  int xvfb_failures = 0, crashes = 0;
  while (first < segs.size()) {
    TempDir dir("hydrobem-xfoil");
    if (!airfoil_file.empty()) std::ofstream(dir.path / "airfoil.dat") << airfoil_file;
    std::string s = airfoil_cmd + "\nPPAR\nN " + std::to_string(rq.panels) + "\n\n\nOPER\nVISC " + num(rq.re) +
                    "\nMACH " + num(rq.mach) + "\nVPAR\nN " + num(rq.ncrit) + "\n\nITER " +
                    std::to_string(rq.iterations) + "\nCINC\n";
    for (std::size_t k = first; k < segs.size(); ++k) {
      if (segs[k].reinit && k > first) s += "INIT\n";  // a fresh process starts initialised anyway
      s += "PACC\nseg" + std::to_string(k) + ".txt\n\n";
      for (double a : segs[k].alpha_deg) s += "ALFA " + num(std::round(a * 1e6) / 1e6) + "\n";
      s += "PACC\nPDEL 0\n";  // close this segment's file; no stored-polar limit
    }
    s += "\nQUIT\n";
    std::ofstream(dir.path / "script.txt") << s;
    std::vector<std::string> argv;
    if (!xvfb.empty()) {
      // Distinct starting display numbers: concurrent `xvfb-run -a` may otherwise pick the same one.
      const int n = 100 + static_cast<int>(::getpid() % 500) * 32 + display_counter++ % 32;
      argv = {xvfb, "-a", "-n", std::to_string(n), xfoil};
    } else {
      argv = {xfoil};
    }
    const ProcessEnd end = run_process(argv, dir.path, dir.path / "script.txt", dir.path / "log.txt", rq.timeout_s);
    log = slurp(dir.path / "log.txt");
    if (const auto v = log.find("Version "); v != std::string::npos) version = tokens(log.substr(v + 8, 16), " \t\r\n").at(0);
    const std::string what = (rq.naca.empty() ? rq.coords_file : "NACA " + rq.naca) + " at Re = " + num(rq.re);
    if (end.timed_out && !timed_out)
      throw std::runtime_error("xfoil: " + what + ": no result within the time limit of " + num(rq.timeout_s) +
                               " s; the XFoil process group was killed");
    if (end.log_overflow) throw std::runtime_error("xfoil: " + what + ": runaway output (script out of step?):\n" + log_excerpt(log));
    if (!end.ok && log.find("Xvfb failed to start") != std::string::npos && ++xvfb_failures < 3) continue;
    if (!end.ok)
      if (const std::string why = display_problem(log, !xvfb.empty()); !why.empty())
        throw std::runtime_error("xfoil: " + what + ": " + why);
    std::size_t last = first;  // the last segment that was reached
    for (std::size_t k = first; k < segs.size(); ++k)
      if (fs::exists(dir.path / ("seg" + std::to_string(k) + ".txt"))) {
        out[k] = parse_polar_save(slurp(dir.path / ("seg" + std::to_string(k) + ".txt")));
        last = k;
      }
    if (end.timed_out) {
      *timed_out = true;
      break;
    }
    if (!fs::exists(dir.path / ("seg" + std::to_string(first) + ".txt")))
      throw std::runtime_error("xfoil: " + what + ": XFoil stopped before computing any point:\n" + log_excerpt(log));
    // A few crashes cost a segment each; more mean the airfoil itself is the trouble.
    first = end.ok || ++crashes > 4 ? segs.size() : last + 1;
  }
  return out;
}

}  // namespace

bool valid_naca4(const std::string& d) {
  if (d.size() != 4 || !std::all_of(d.begin(), d.end(), [](char c) { return c >= '0' && c <= '9'; })) return false;
  return d.substr(2) != "00" && (d[0] == '0' || d[1] != '0');  // thickness > 0; camber needs its position
}

std::vector<Problem> validate(const XfoilRequest& r) {
  std::vector<Problem> p;
  const auto add = [&](const char* where, std::string m) { p.push_back({where, std::move(m), {}}); };
  const auto range = [&](const char* where, double v, double lo, double hi) {
    if (!(std::isfinite(v) && v >= lo && v <= hi))
      add(where, "must be in [" + num(lo) + ", " + num(hi) + "] (got " + num(v) + ")");
  };
  if (r.naca.empty() == r.coords_file.empty()) add("naca", "give exactly one of a NACA designation and a coordinates file");
  if (!r.naca.empty() && !valid_naca4(r.naca))
    add("naca", "must be a NACA four-digit designation such as 4415 (got '" + r.naca +
                    "'; camber position 1-9 when cambered, thickness > 0); use a coordinates file otherwise");
  if (!(std::isfinite(r.re) && r.re >= 1e3 && r.re <= 1e9)) add("re", "must be in [1000, 1e9] (got " + num(r.re) + ")");
  range("ncrit", r.ncrit, 0.01, 30.0);
  if (r.panels < 40 || r.panels > 364) add("panels", "must be in [40, 364], XFoil's array limit (got " + std::to_string(r.panels) + ")");
  range("mach", r.mach, 0.0, 0.9);
  if (r.iterations < 1 || r.iterations > 10000) add("iterations", "must be in [1, 10000]");
  if (!(r.timeout_s > 0.0 && r.timeout_s <= 1e6)) add("timeout", "must be > 0 s and at most 1e6 s (got " + num(r.timeout_s) + ")");
  if (r.alpha.empty()) add("alpha", "needs at least one angle");
  for (std::size_t i = 0; i < r.alpha.size(); ++i) {  // the first offence only
    const double a = r.alpha[i] / deg;
    if (!(std::isfinite(a) && std::fabs(a) <= 90.0)) {
      add("alpha", "angles must be within ±90° (got " + num(a) + ")");
      break;
    }
    // XFoil writes α with three decimals: closer angles could not be told apart in its output.
    if (i > 0 && !(r.alpha[i] - r.alpha[i - 1] >= 0.01 * deg * (1 - 1e-9))) {
      add("alpha", "angles must increase by at least 0.01° (" + num(r.alpha[i - 1] / deg) + ", " + num(a) + ")");
      break;
    }
  }
  return p;
}

std::vector<std::pair<double, double>> read_airfoil_coordinates(const std::string& path) {
  const auto lines = split_lines(read_text_file(path));
  Problems problems;
  std::vector<std::pair<double, double>> xy;
  bool seen_first = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto t = tokens(lines[i], " \t\r,");
    if (t.empty()) continue;
    std::vector<double> v;
    for (const auto s : t)
      if (const auto d = parse_number(s)) v.push_back(*d);
    const bool numeric = v.size() == t.size();
    const bool first = !seen_first;
    seen_first = true;
    if (first && !numeric) continue;                             // the airfoil's name
    if (xy.empty() && numeric && v.size() == 4 && i > 0) continue;  // MSES domain line after the name
    // Coordinates in chords (0..1) or any length unit, within ±1000 (README, "Ranges").
    if (numeric && v.size() == 2 && !(std::fabs(v[0]) <= 1e3 && std::fabs(v[1]) <= 1e3)) {
      if (problems.list().size() < 5)
        problems.add("line " + std::to_string(i + 1), "x and y must lie within [-1000, 1000] (got " + num(v[0]) + " " + num(v[1]) + ")");
      xy.emplace_back(0.0, 0.0);
    } else if (numeric && v.size() == 2) {
      xy.emplace_back(v[0], v[1]);
    } else if (problems.list().size() < 5) {
      problems.add("line " + std::to_string(i + 1), "expected two numbers x y (got '" + lines[i].substr(0, 60) + "')");
    }
  }
  if (problems.empty() && xy.size() < 10) problems.add("", "needs at least 10 coordinate points (got " + std::to_string(xy.size()) + ")");
  if (problems.empty()) {
    double xmin = xy[0].first, xmax = xmin;
    for (std::size_t i = 0; i < xy.size(); ++i) {
      xmin = std::min(xmin, xy[i].first);
      xmax = std::max(xmax, xy[i].first);
      if (i > 0 && xy[i] == xy[i - 1] && problems.list().size() < 5)
        problems.add("point " + std::to_string(i + 1), "repeats the previous point (XFoil cannot spline it)");
    }
    double area = 0.0;  // shoelace: a contour with no thickness crashes XFoil's paneling
    for (std::size_t i = 0; i < xy.size(); ++i) {
      const auto& [x0, y0] = xy[i];
      const auto& [x1, y1] = xy[(i + 1) % xy.size()];
      area += 0.5 * (x0 * y1 - x1 * y0);
    }
    if (!(xmax - xmin > 0.0)) problems.add("", "the points have no chord (all x equal)");
    else if (std::fabs(area) < 1e-4 * (xmax - xmin) * (xmax - xmin))
      problems.add("", "the points enclose no area (an airfoil contour needs thickness)");
  }
  problems.throw_if_any(path);
  return xy;
}

void require_xfoil() {
  if (find_on_path("xfoil").empty())
    throw InputError("xfoil", "", "the XFoil program was not found on PATH; install it with `apt-get install xfoil xvfb`");
  const char* display = std::getenv("DISPLAY");
  if (find_on_path("xvfb-run").empty() && !(display && *display))
    throw InputError("xvfb-run", "", "not found and DISPLAY is not set; Debian's XFoil needs an X display for its "
                                     "graphics: install it with `apt-get install xvfb` (or set DISPLAY)");
}

namespace {

// The requested grid in degrees, what has converged so far, and how to reach a missing point.
struct Grid {
  std::vector<double> deg;
  std::vector<std::optional<XfoilRow>> got;

  // The requested angle that XFoil's three-decimal α denotes, if any.
  std::optional<std::size_t> index(double a) const {
    const auto it = std::lower_bound(deg.begin(), deg.end(), a - 6e-4);
    if (it != deg.end() && std::fabs(*it - a) <= 6e-4) return static_cast<std::size_t>(it - deg.begin());
    return std::nullopt;
  }
  void collect(const std::vector<std::vector<XfoilRow>>& segments) {  // the first converged value wins
    for (const auto& seg : segments)
      for (const auto& r : seg)
        if (const auto i = index(r.alpha); i && !got[*i]) got[*i] = r;
  }
  // The nearest converged point on the side of f toward 0° (near) or away from it.
  std::optional<std::size_t> converged_neighbour(std::size_t f, bool near) const {
    const bool down = (deg[f] >= 0.0) == near;
    for (std::size_t i = f; down ? i-- > 0 : ++i < deg.size();)
      if (got[i]) return i;
    return std::nullopt;
  }
  double spacing(std::size_t f) const {
    const bool pos = deg[f] >= 0.0;
    const std::size_t lo = f > 0 ? f - 1 : f, hi = f + 1 < deg.size() ? f + 1 : f;
    const double toward = pos ? deg[f] - deg[lo] : deg[hi] - deg[f], away = pos ? deg[hi] - deg[f] : deg[f] - deg[lo];
    return toward > 0.0 ? toward : away > 0.0 ? away : 1.0;
  }
  // A march out along one side of 0°, after a lead-in from 0° when the side starts far from it. As a
  // retry (q > 0) it ends at the last missing point, takes steps of spacing/q before each missing one,
  // and starts at the nearest converged point across 0° when the side's first point is missing.
  Segment march(bool up, int q) const {
    std::vector<std::size_t> side;
    for (std::size_t i = 0; i < deg.size(); ++i)
      if ((deg[i] >= 0.0) == up) side.push_back(i);
    if (!up) std::reverse(side.begin(), side.end());
    std::size_t end = q == 0 ? side.size() : 0;
    for (std::size_t k = 0; q > 0 && k < side.size(); ++k)
      if (!got[side[k]]) end = k + 1;
    Segment s{true, {}};
    if (end == 0) return s;
    std::optional<double> prev;
    if (q > 0 && !got[side[0]])
      if (const auto o = converged_neighbour(side[0], true)) s.alpha_deg.push_back(*(prev = deg[*o]));
    const double h = side.size() > 1 ? std::fabs(deg[side[1]] - deg[side[0]]) : 1.0, start = std::fabs(deg[side[0]]);
    for (int k = up ? 0 : 1; start > h && k * h < start - h * 1e-6; ++k) s.alpha_deg.push_back(*(prev = (up ? k : -k) * h));
    for (std::size_t k = 0; k < end; ++k) {
      const std::size_t i = side[k];
      if (q > 0 && !got[i] && prev) append_steps(s, *prev, i, q);
      else s.alpha_deg.push_back(deg[i]);
      prev = deg[i];
    }
    return s;
  }
  // From `from` (exclusive) to point f (inclusive) in steps of at most spacing(f)/q.
  void append_steps(Segment& s, double from, std::size_t f, int q) const {
    const double d = deg[f] - from;
    const int n = std::clamp(static_cast<int>(std::ceil(std::fabs(d) / (spacing(f) / q) - 1e-9)), 1, 64);
    for (int k = 1; k <= n; ++k) s.alpha_deg.push_back(k == n ? deg[f] : from + d * k / n);
  }
};

enum class Approach { direct, march, beyond };

}  // namespace

std::vector<Problem> validate(const XfoilRequest& r, const std::vector<double>& re_list) {
  XfoilRequest q = r;
  if (!re_list.empty()) q.re = 1e6;
  std::vector<Problem> p = validate(q);
  for (std::size_t i = 0; i < re_list.size(); ++i) {
    q.re = re_list[i];
    for (auto& e : validate(q))
      if (e.where == "re") p.push_back(e);
    for (std::size_t j = 0; j < i; ++j)
      if (re_list[j] == re_list[i]) p.push_back({"re", "lists " + num(re_list[i]) + " twice", {}});
  }
  return p;
}

XfoilRun run_xfoil(const XfoilRequest& rq) {
  if (auto p = validate(rq); !p.empty()) throw InputError("XFoil request", p);
  require_xfoil();
  std::string airfoil_cmd = "NACA " + rq.naca, airfoil_file;
  if (!rq.coords_file.empty()) {
    // A clean labelled copy: an unlabelled file would make XFoil ask for a name and the script slip.
    airfoil_file = "hydrobem_coordinates\n";
    for (const auto& [x, y] : read_airfoil_coordinates(rq.coords_file)) airfoil_file += num(x) + " " + num(y) + "\n";
    airfoil_cmd = "LOAD airfoil.dat";
  }
  Grid g;
  for (double a : rq.alpha) g.deg.push_back(std::round(a / deg * 1e9) / 1e9);
  g.got.resize(g.deg.size());
  // Pass 1: 0 → max, then re-initialised, 0 → min.
  std::vector<Segment> pass1;
  for (bool up : {true, false})
    if (Segment s = g.march(up, 0); !s.alpha_deg.empty()) pass1.push_back(std::move(s));
  XfoilRun run;
  g.collect(run_segments(rq, airfoil_cmd, airfoil_file, pass1, run.log_tail, run.version));
  const bool none = std::none_of(g.got.begin(), g.got.end(), [](const auto& r) { return r.has_value(); });

  // Retries: each missing point re-initialised and computed directly; then marches out again with
  // quarter, then sixteenth steps before each missing point; then each approached from the converged
  // point beyond it. A retry process that runs out of time leaves its points missing.
  const std::pair<Approach, int> levels[] = {{Approach::direct, 1}, {Approach::march, 4}, {Approach::beyond, 4},
                                             {Approach::march, 16}, {Approach::beyond, 16}};
  for (const auto& [how, q] : levels) {
    if (none || run.retry_timed_out) break;  // nothing converged on either march: retries will not help
    std::vector<Segment> segs;
    if (how == Approach::march) {
      for (bool up : {true, false})
        if (Segment s = g.march(up, q); !s.alpha_deg.empty()) segs.push_back(std::move(s));
    } else {
      for (std::size_t f = 0; f < g.deg.size(); ++f) {
        if (g.got[f]) continue;
        Segment s{true, {g.deg[f]}};
        if (how == Approach::beyond) {
          const auto from = g.converged_neighbour(f, false);
          if (!from) continue;
          s.alpha_deg = {g.deg[*from]};
          g.append_steps(s, g.deg[*from], f, q);
        }
        segs.push_back(std::move(s));
      }
    }
    if (segs.empty()) continue;
    std::string log;
    g.collect(run_segments(rq, airfoil_cmd, airfoil_file, segs, log, run.version, &run.retry_timed_out));
    run.log_tail = log;
  }

  PolarTable& t = run.table;
  t.re = rq.re;
  for (std::size_t i = 0; i < g.deg.size(); ++i) {
    if (!g.got[i]) {
      run.failed_alpha.push_back(rq.alpha[i]);
      continue;
    }
    t.alpha.push_back(rq.alpha[i]);
    t.cl.push_back(g.got[i]->cl);
    t.cd.push_back(g.got[i]->cd);
    t.cm.push_back(g.got[i]->cm);
    t.cp_min.push_back(g.got[i]->cp_min);
  }
  if (t.alpha.empty())
    throw std::runtime_error("xfoil: " + (rq.naca.empty() ? rq.coords_file : "NACA " + rq.naca) + " at Re = " +
                             num(rq.re) + ": XFoil converged at none of the " + std::to_string(g.deg.size()) +
                             " angles of attack:\n" + log_excerpt(run.log_tail));
  run.log_tail = tail(run.log_tail, 20);
  return run;
}

std::vector<XfoilRun> xfoil_polar(const XfoilRequest& rq, const std::vector<double>& re, int jobs) {
  if (re.empty()) throw InputError("XFoil request", "re", "needs at least one Reynolds number");
  if (auto p = validate(rq, re); !p.empty()) throw InputError("XFoil request", p);
  if (!rq.coords_file.empty()) read_airfoil_coordinates(rq.coords_file);  // bad input before any process
  require_xfoil();
  std::vector<XfoilRun> runs(re.size());
  std::vector<std::exception_ptr> errors(re.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  const auto worker = [&] {
    for (std::size_t i; !stop && (i = next++) < re.size();) {
      try {
        XfoilRequest q = rq;
        q.re = re[i];
        runs[i] = run_xfoil(q);
      } catch (...) {
        errors[i] = std::current_exception();
        stop = true;  // start no further runs; the running ones end within their time limit
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::clamp(jobs, 1, static_cast<int>(re.size())); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return runs;
}

}  // namespace hydrobem::io
