#pragma once
// Output files written whole or not at all: a temporary beside the target, renamed on commit().
// Devices and pipes (/dev/null, FIFOs) are written in place: they cannot be replaced.
// Numbers are written in the shortest form that reads back to the same double (byte-stable).
#include <cstdio>
#include <string>
#include <string_view>

namespace hydrobem::io {

class OutputFile {
 public:
  // path "-" or empty: standard output. A path the system refuses (a name over 255 bytes, a missing
  // directory) is an InputError naming `option` on the command line, or the file itself when empty.
  explicit OutputFile(const std::string& path, const std::string& option = "");
  ~OutputFile();  // without commit(), the temporary is removed and the target left untouched
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(std::string_view text);
  void commit();

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
  bool committed_ = false;
  bool direct_ = false;  // a device or pipe, written in place
};

// Appends the shortest round-trip representation of v ("0" for −0).
void append_number(std::string& out, double v);

// The degrees to write for an angle of `rad` radians so that the readers' d·deg gives back `rad` exactly:
// the shortest such d within a few ulps of rad/deg (12.86, not 12.860000000000001), else rad/deg.
double degrees_reading_back(double rad);

}  // namespace hydrobem::io
