#pragma once
// Tabular output shared by curve, loads and power-curve: a list of columns, --format and --columns, and a
// row writer that turns numeric or empty cells into CSV or an aligned text table. Both formats are
// written row by row (column widths come from the header, not the data), so output can be streamed.
#include <CLI/CLI.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hydrobem::cli {

struct Column {
  // The label and unit follow from the CSV name's SI suffix ("power_W": power [W]; "rpm": rpm [rpm]);
  // a name without one is dimensionless ([-]), or a flag or count (no unit) when digits is 0.
  Column(std::string name, int digits);

  std::string name;   // the CSV name, e.g. "power_W"; --columns takes these
  std::string label;  // the table's name, e.g. "power"
  std::string unit;   // shown as "[unit]" under the label; "" for flags and counts
  int digits = 0;     // significant digits in the table; 0: an integer (flag, count, index)
};

enum class OutputFormat { csv, table };

// --format and --columns, added to a subcommand beside its -o.
struct OutputFlags {
  std::optional<std::string> format;  // table | csv; default by where the output goes
  std::optional<std::string> columns;  // a,b,c of CSV names
  void add_to(CLI::App& app);
};

// The default format: a table on a terminal (standard output is a tty and -o is absent or "-"), else CSV.
OutputFormat default_format(const std::string& output, bool stdout_is_tty);

// Indices into `columns` of the --columns names in their order (all columns without the option);
// an unknown or repeated name is an InputError naming the option, the name and the valid names.
std::vector<std::size_t> select_columns(const std::vector<Column>& columns, const std::optional<std::string>& option);

class TableWriter {
 public:
  TableWriter(std::vector<Column> columns, const OutputFlags& flags, const std::string& output);
  TableWriter(std::vector<Column> columns, std::vector<std::size_t> selection, OutputFormat format);

  std::size_t size() const { return columns_.size(); }  // cells per row, all columns
  OutputFormat format() const { return format_; }
  std::string header() const;  // ends with '\n'; CSV: one row of names, table: labels and units
  // Appends one row; `cells` holds every column's value in column order, NaN for an empty cell.
  // CSV cells are the shortest round-trip numbers (integers for digits = 0), so the CSV is full precision.
  // Safe to call from several threads at once.
  void append_row(std::string& out, std::span<const double> cells) const;

 private:
  std::vector<Column> columns_;
  std::vector<std::size_t> selection_;
  std::vector<int> width_;  // per selected column, table format only
  OutputFormat format_;
};

}  // namespace hydrobem::cli
