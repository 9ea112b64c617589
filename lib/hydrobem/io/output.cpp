#include "hydrobem/io/output.hpp"

#include <charconv>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace hydrobem::io {

OutputFile::OutputFile(const std::string& path) : path_(path) {
  if (path.empty() || path == "-") {
    f_ = stdout;
    return;
  }
  tmp_ = path + ".tmp." + std::to_string(::getpid());
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw std::runtime_error(path + ": cannot create output file");
}

OutputFile::~OutputFile() {
  if (f_ && f_ != stdout) {
    std::fclose(f_);
    if (!committed_) std::remove(tmp_.c_str());
  }
}

void OutputFile::write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size())
    throw std::runtime_error((tmp_.empty() ? std::string("stdout") : path_) + ": write failed");
}

void OutputFile::commit() {
  if (f_ == stdout) {
    std::fflush(stdout);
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

}  // namespace hydrobem::io
