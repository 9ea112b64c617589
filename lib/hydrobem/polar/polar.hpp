#pragma once
// Airfoil polars as read from a file: one or more Reynolds-number tables (model.md §2).
#include <string>
#include <vector>

namespace hydrobem {

// One table at one Reynolds number. Angles in radians, strictly increasing.
// cm and cp_min are empty when the source has none; cp_min may hold NaN where it is unavailable
// (for example beyond the data after a 360° extension).
struct PolarTable {
  double re = 0.0;  // 0 when the source does not say (a single table is then Re-independent)
  std::vector<double> alpha, cl, cd, cm, cp_min;

  std::size_t size() const { return alpha.size(); }
  bool has_cm() const { return !cm.empty(); }
  bool has_cp_min() const { return !cp_min.empty(); }
};

struct Polar {
  std::string name;
  std::vector<PolarTable> tables;  // sorted by increasing re
  std::string source{};            // provenance, as the file states it (may be empty)

  bool has_cp_min() const;  // every table carries cp_min
};

// A broken rule inside a polar; table/row index the data so that a reader can name a line or pointer.
struct PolarFault {
  int table = -1;  // -1: the polar as a whole
  int row = -1;    // -1: the table as a whole
  std::string field;
  std::string message;
};

// Every fault: empty polar/table, mismatched column lengths, non-finite values (NaN in cm and cp_min
// means "unavailable" and is allowed), alpha not strictly
// increasing (an exact repeat of the previous row is tolerated), cd < 0, duplicate or unsorted Re.
std::vector<PolarFault> validate(const Polar& polar);

// Row i repeats row i − 1 exactly (published tables contain such rows; they carry no information).
bool duplicate_row(const PolarTable& table, std::size_t i);

// Removes exact repeats so that α is strictly increasing; call after validate().
void drop_duplicate_rows(Polar& polar);

}  // namespace hydrobem
