#pragma once
// A user wave spectrum S(ω) (model.md §8; the case file's "waves": {"spectrum": {"table": "S.csv"}}): CSV with
// the header omega_rad_s,density_m2s (case-insensitive, exactly these two columns), at least 2 rows, ω > 0 in
// rad/s strictly increasing, S ≥ 0 in m²·s/rad. Used as given: linear between the rows, zero outside.
#include <string>
#include <vector>

namespace hydrobem::io {

struct SpectrumTable {
  std::vector<double> omega;    // rad/s
  std::vector<double> density;  // m²·s/rad
};

// InputError names the file and the line of every fault.
SpectrumTable read_spectrum_table(const std::string& path);

}  // namespace hydrobem::io
