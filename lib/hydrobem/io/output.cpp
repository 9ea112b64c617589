#include "hydrobem/io/output.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

#include "hydrobem/core/constants.hpp"

namespace hydrobem::io {

OutputFile::OutputFile(const std::string& path) : path_(path) {
  std::error_code link_ec;
  if (std::filesystem::is_symlink(path, link_ec)) path_ = std::filesystem::weakly_canonical(path).string();  // replace the target
  if (path.empty() || path == "-") {
    f_ = stdout;
    return;
  }
  std::error_code ec;
  const auto status = std::filesystem::status(path_, ec);
  if (std::filesystem::is_directory(status)) throw std::runtime_error(path + ": is a directory");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    // A device or pipe (/dev/null, a FIFO): written in place, never replaced by a rename.
    f_ = std::fopen(path_.c_str(), "wb");
    if (!f_) throw std::runtime_error(path + ": cannot open for writing");
    direct_ = true;
    return;
  }
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw std::runtime_error(path + ": cannot create output file");
}

OutputFile::~OutputFile() {
  if (f_ && f_ != stdout) {
    std::fclose(f_);
    if (!committed_ && !direct_) std::remove(tmp_.c_str());
  }
}

void OutputFile::write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size())
    throw std::runtime_error((tmp_.empty() ? std::string("stdout") : path_) + ": write failed");
}

void OutputFile::commit() {
  if (f_ == stdout || direct_) {
    if (std::fflush(f_) != 0) throw std::runtime_error(path_ + ": write failed");
    committed_ = true;
    return;
  }
  if (std::fclose(f_) != 0) {
    f_ = nullptr;
    std::remove(tmp_.c_str());
    throw std::runtime_error(path_ + ": write failed");
  }
  f_ = nullptr;
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    std::remove(tmp_.c_str());
    throw std::runtime_error(path_ + ": cannot write output file (" + ec.message() + ")");
  }
  committed_ = true;
}

void append_number(std::string& out, double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

double degrees_reading_back(double rad) {
  const double guess = rad / deg;
  if (!std::isfinite(guess)) return guess;
  double best = guess;
  std::size_t best_len = 0;
  double d = guess;
  for (int k = 0; k < 4; ++k) d = std::nextafter(d, -HUGE_VAL);
  for (int k = 0; k <= 8; ++k, d = std::nextafter(d, HUGE_VAL)) {
    if (d * deg != rad) continue;
    std::string s;
    append_number(s, d);
    if (best_len == 0 || s.size() < best_len || (s.size() == best_len && std::fabs(d - guess) < std::fabs(best - guess)))
      best = d, best_len = s.size();
  }
  return best + 0.0;  // no -0
}

}  // namespace hydrobem::io
