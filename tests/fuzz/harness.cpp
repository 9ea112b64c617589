#include "harness.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>

#include "hydrobem/core/error.hpp"

namespace hydrobem::fuzz {

namespace fs = std::filesystem;

namespace {

// The scratch directory: in /dev/shm when there is one (each execution writes a file), removed at exit.
// Held by a pointer never freed, so the exit handler does not outlive it.
const fs::path* scratch_dir = nullptr;

const fs::path& scratch() {
  if (scratch_dir == nullptr) {
    const fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    const fs::path d = base / ("hydrobem-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    for (const char* sub : {"blades", "studies", "tests"})
      fs::create_directory_symlink(fs::path(HYDROBEM_SOURCE_DIR) / sub, d / sub);
    scratch_dir = new fs::path(d);
    std::atexit([] { std::error_code ec; fs::remove_all(*scratch_dir, ec); });  // the links, not their targets
  }
  return *scratch_dir;
}

// InputError's promise: every problem names its file and says what is wrong.
void check_error(const InputError& e) {
  const auto problems = e.reported();
  if (problems.empty()) finding("InputError without a problem: " + std::string(e.what()));
  for (const auto& p : problems) {
    if (p.file.empty()) finding("a problem without its file: '" + p.where + ": " + p.message + "'");
    if (p.message.empty()) finding("a problem without a message in " + p.file + " at '" + p.where + "'");
  }
}

int guarded(const std::function<void()>& body) {
  try {
    body();
  } catch (const InputError& e) {
    check_error(e);
    if (std::getenv("HYDROBEM_FUZZ_SHOW")) std::fprintf(stderr, "InputError: %s\n", e.what());  // to check seeds
  } catch (const std::exception& e) {
    finding(std::string("an exception other than InputError: ") + e.what());
  } catch (...) {
    finding("a non-standard exception");
  }
  return 0;
}

}  // namespace

void finding(const std::string& what) {
  std::fprintf(stderr, "\nhydrobem fuzz finding: %s\n", what.c_str());
  std::abort();
}

int run_reader(const std::uint8_t* data, std::size_t size, const std::string& name,
               const std::function<void(const std::string& path)>& read) {
  const fs::path file = scratch() / name;
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  return guarded([&] { read(file.string()); });
}

int run_text(const std::uint8_t* data, std::size_t size, const std::function<void(const std::string& text)>& read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return guarded([&] { read(text); });
}

void require_not_nan(double v, const char* what) {
  if (std::isnan(v)) finding(std::string("NaN in a parsed value: ") + what);
}

void require_finite(double v, const char* what) {
  if (!std::isfinite(v)) finding(std::string("a non-finite parsed value: ") + what);
}

void require_finite(const std::vector<double>& v, const char* what) {
  for (double x : v) require_finite(x, what);
}

void check(const Polar& polar) {
  for (const auto& t : polar.tables) {
    require_finite(t.re, "polar re");
    require_finite(t.alpha, "polar alpha");
    require_finite(t.cl, "polar cl");
    require_finite(t.cd, "polar cd");
    // cm and cp_min hold NaN where unavailable (polar.hpp), never an infinity.
    for (const auto* v : {&t.cm, &t.cp_min})
      for (double x : *v)
        if (std::isinf(x)) finding("an infinite cm or cp_min");
  }
}

void check(const Blade& b) {
  require_finite(b.tip_radius, "tip radius");
  require_finite(b.hub_radius, "hub radius");
  require_finite(b.precone, "precone");
  require_finite(b.tilt, "tilt");
  require_finite(b.rotational_tsr, "rotational tsr");
  for (const auto& s : b.stations) {
    require_finite(s.r, "station r");
    require_finite(s.chord, "station chord");
    require_finite(s.twist, "station twist");
  }
  for (const auto& p : b.airfoils) check(p);
}

void check(const Fluid& f, const Site& site) {
  require_finite(f.density, "density");
  require_finite(f.kinematic_viscosity, "kinematic viscosity");
  require_finite(f.vapor_pressure, "vapour pressure");
  require_finite(f.atmospheric_pressure, "atmospheric pressure");
  require_finite(f.gravity, "gravity");
  if (site.hub_depth) require_finite(*site.hub_depth, "hub depth");
  if (site.water_depth) require_finite(*site.water_depth, "water depth");
}

}  // namespace hydrobem::fuzz
