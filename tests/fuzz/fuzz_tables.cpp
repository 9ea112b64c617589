// The CSV tables a case, a study or a command line names: motion, current profile, resource histogram,
// wave spectrum, fit target, tidal constituents. Built once per table: HYDROBEM_FUZZ_TABLE selects it.
#include "harness.hpp"
#include "hydrobem/io/coefficient_table.hpp"
#include "hydrobem/io/constituent_file.hpp"
#include "hydrobem/io/motion_table.hpp"
#include "hydrobem/io/profile_file.hpp"
#include "hydrobem/io/resource_file.hpp"
#include "hydrobem/io/spectrum_table.hpp"

namespace {
using namespace hydrobem;

void read_table(const std::string& path) {
  const std::string table = HYDROBEM_FUZZ_TABLE;
  if (table == "motion") {
    const MotionTable m = io::read_motion_table(path);
    fuzz::require_finite(m.time, "time_s");
    for (const auto& d : m.dof) fuzz::require_finite(d, "motion");
  } else if (table == "profile") {
    const CurrentProfile p = io::read_profile_table(path);
    fuzz::require_finite(p.height, "height");
    fuzz::require_finite(p.speed, "speed");
  } else if (table == "resource") {
    const Resource r = io::read_resource_histogram(path);
    fuzz::require_finite(r.speed, "speed");
    fuzz::require_finite(r.probability, "probability");
  } else if (table == "spectrum") {
    const io::SpectrumTable s = io::read_spectrum_table(path);
    fuzz::require_finite(s.omega, "omega");
    fuzz::require_finite(s.density, "density");
  } else if (table == "fit") {
    const FitTarget f = io::read_coefficient_table(path);
    for (const auto* v : {&f.tsr, &f.cp, &f.ct, &f.cq}) fuzz::require_finite(*v, "coefficient");
  } else if (table == "constituent") {
    const TidalCurrent t = io::read_constituents(path);
    fuzz::require_finite(t.residual.real(), "residual");
    fuzz::require_finite(t.residual.imag(), "residual");
    for (const Constituent& c : t.constituents)
      for (double v : {c.speed, c.major, c.minor, c.inclination, c.phase}) fuzz::require_finite(v, "constituent");
  } else {
    fuzz::finding("unknown table " + table);
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hydrobem::fuzz::run_reader(data, size, std::string(HYDROBEM_FUZZ_TABLE) + ".csv", read_table);
}
