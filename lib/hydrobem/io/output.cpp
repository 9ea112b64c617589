#include "hydrobem/io/output.hpp"

#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/file_access.hpp"

namespace hydrobem::io {

namespace {
// The temporary's name beside the target, shortened so that it fits where the target's name fits.
std::string temporary_name(const std::string& target) {
  const std::filesystem::path p(target);
  const std::string suffix = ".tmp." + std::to_string(::getpid());
  std::string name = p.filename().string();
  if (name.size() + suffix.size() > NAME_MAX) name.resize(NAME_MAX > suffix.size() ? NAME_MAX - suffix.size() : 0);
  return (p.parent_path() / (name + suffix)).string();
}
}  // namespace

OutputFile::OutputFile(const std::string& path, const std::string& option) : path_(path) {
  if (path.empty() || path == "-") {
    f_ = stdout;
    return;
  }
  const auto refuse = [&](const std::string& why) {
    if (option.empty()) throw InputError(path, "", why);
    throw InputError("command line", option, "'" + path + "': " + why);
  };
  const auto errno_refusal = [&](int err) {
    return refusal(path, std::error_code(err != 0 ? err : EIO, std::generic_category()));
  };
  std::error_code ec;
  if (std::filesystem::is_symlink(path, ec)) {
    const auto target = std::filesystem::weakly_canonical(path, ec);  // replace the link's target
    if (ec) refuse("cannot resolve the link: " + refusal(path, ec));
    path_ = target.string();
  }
  const auto status = std::filesystem::status(path_, ec);
  if (std::filesystem::is_directory(status)) refuse("is a directory");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    // A device or pipe (/dev/null, a FIFO): written in place, never replaced by a rename.
    errno = 0;
    f_ = std::fopen(path_.c_str(), "wb");
    if (!f_) refuse("cannot open for writing: " + errno_refusal(errno));
    direct_ = true;
    return;
  }
  // The temporary's name is shortened to fit, so the target's own length is checked here, not at the rename.
  if (const auto why = name_too_long(path_)) refuse("cannot create the output file: " + *why);
  tmp_ = temporary_name(path_);
  errno = 0;
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) refuse("cannot create the output file: " + errno_refusal(errno));  // nothing was created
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
