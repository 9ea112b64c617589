#include "table_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unistd.h>

#include "cli_common.hpp"
#include "hydrobem/io/output.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::cli {

Column::Column(std::string n, int d) : name(std::move(n)), label(name), digits(d) {
  static const std::pair<const char*, const char*> suffixes[] = {
      {"_mps", "m/s"}, {"_deg", "deg"}, {"_Npm", "N/m"}, {"_Nm", "N m"}, {"_W", "W"}, {"_N", "N"}, {"_m", "m"}};
  if (name == "rpm") {
    unit = "rpm";
    return;
  }
  for (const auto& [suffix, u] : suffixes) {
    const std::string_view sv(suffix);
    if (name.size() > sv.size() && name.compare(name.size() - sv.size(), sv.size(), sv) == 0) {
      label = name.substr(0, name.size() - sv.size());
      unit = u;
      return;
    }
  }
  unit = digits == 0 ? "" : "-";
}

void OutputFlags::add_to(CLI::App& app) {
  app.add_option("--format", format, "Output format: table (aligned, units in the header) or csv (full precision); "
                                     "default table on a terminal, csv otherwise")
      ->check(CLI::IsMember({"table", "csv"}));
  app.add_option("--columns", columns, "Columns to write, in this order: a,b,c of the CSV column names");
}

OutputFormat default_format(const std::string& output, bool stdout_is_tty) {
  return (output.empty() || output == "-") && stdout_is_tty ? OutputFormat::table : OutputFormat::csv;
}

std::vector<std::size_t> select_columns(const std::vector<Column>& columns, const std::optional<std::string>& option) {
  std::vector<std::size_t> out;
  if (!option) {
    for (std::size_t i = 0; i < columns.size(); ++i) out.push_back(i);
    return out;
  }
  std::string valid;
  for (const auto& c : columns) valid += (valid.empty() ? "" : ",") + c.name;
  for (const auto field : io::fields(*option)) {
    const auto it = std::find_if(columns.begin(), columns.end(), [&](const Column& c) { return c.name == field; });
    if (it == columns.end())
      bad("--columns", "unknown column '" + std::string(field) + "' (valid: " + valid + ")");
    const auto k = static_cast<std::size_t>(it - columns.begin());
    if (std::find(out.begin(), out.end(), k) != out.end()) bad("--columns", "column '" + it->name + "' is listed twice");
    out.push_back(k);
  }
  return out;
}

TableWriter::TableWriter(std::vector<Column> columns, const OutputFlags& flags, const std::string& output)
    : TableWriter(columns, select_columns(columns, flags.columns),
                  flags.format ? (*flags.format == "table" ? OutputFormat::table : OutputFormat::csv)
                               : default_format(output, ::isatty(1))) {}

TableWriter::TableWriter(std::vector<Column> columns, std::vector<std::size_t> selection, OutputFormat format)
    : columns_(std::move(columns)), selection_(std::move(selection)), format_(format) {
  for (std::size_t k : selection_) {
    const Column& c = columns_[k];
    // Numbers take at most digits + 6 characters ("-1.234e-05", "-0.0001234") for exponents of two digits.
    const int number = c.digits > 0 ? c.digits + 6 : 6;
    const int unit = c.unit.empty() ? 0 : static_cast<int>(c.unit.size()) + 2;
    width_.push_back(std::max({number, unit, static_cast<int>(c.label.size())}));
  }
}

namespace {

constexpr const char* gap = "  ";

// `digits` significant digits (more for large numbers): plain decimals for 1e-4 <= |v| < 10^(digits + 2),
// trailing zeros dropped, else scientific; at most digits + 6 characters either way.
std::string table_number(double v, int digits) {
  char buf[48];
  if (v == 0.0) return "0";  // no "-0"
  if (!std::isfinite(v)) return v > 0.0 ? "inf" : "-inf";
  const int e = static_cast<int>(std::floor(std::log10(std::fabs(v))));
  if (e < -4 || e >= digits + 2) {
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, digits - 1 - e), v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

void pad(std::string& out, const std::string& cell, int width) {
  out.append(static_cast<std::size_t>(std::max(0, width - static_cast<int>(cell.size()))), ' ');
  out += cell;
}

}  // namespace

std::string TableWriter::header() const {
  std::string out;
  if (format_ == OutputFormat::csv) {
    for (std::size_t j = 0; j < selection_.size(); ++j) out += (j ? "," : "") + columns_[selection_[j]].name;
    return out + '\n';
  }
  for (std::size_t j = 0; j < selection_.size(); ++j) {
    if (j) out += gap;
    pad(out, columns_[selection_[j]].label, width_[j]);
  }
  out += '\n';
  for (std::size_t j = 0; j < selection_.size(); ++j) {
    if (j) out += gap;
    const std::string& unit = columns_[selection_[j]].unit;
    pad(out, unit.empty() ? "" : "[" + unit + "]", width_[j]);
  }
  return out + '\n';
}

void TableWriter::append_row(std::string& out, std::span<const double> cells) const {
  if (cells.size() != columns_.size()) throw std::logic_error("internal error: a row has the wrong number of cells");
  for (std::size_t j = 0; j < selection_.size(); ++j) {
    const Column& c = columns_[selection_[j]];
    const double v = cells[selection_[j]];
    if (format_ == OutputFormat::csv) {
      if (j) out += ',';
      if (std::isnan(v)) continue;
      if (c.digits == 0) out += std::to_string(static_cast<long long>(v));
      else io::append_number(out, v);
      continue;
    }
    if (j) out += gap;
    const std::string cell = std::isnan(v)     ? "-"
                             : c.digits == 0 ? std::to_string(static_cast<long long>(v))
                                             : table_number(v, c.digits);
    pad(out, cell, width_[j]);
  }
  out += '\n';
}

}  // namespace hydrobem::cli
