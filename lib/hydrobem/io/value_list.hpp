#pragma once
// A list of values as a user writes it on the command line or in a file: "start:stop:step" (inclusive),
// "a,b,c" or one number.
#include <string>
#include <vector>

namespace hydrobem::io {

struct ValueList {
  std::vector<double> values;
  std::string problem;  // why the text is not a list ("" when it is)
};

// A range's values are rounded to the decimals written, so 0:1:0.1 gives 0.3, not 0.30000000000000004;
// at most 10^7 of them.
ValueList parse_value_list(const std::string& text);

}  // namespace hydrobem::io
